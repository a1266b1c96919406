//! `spinlab validate`: the published cases, measured against ours.

use clap::Args;

use spinlab::validation::all_cases;

/// Flags of `spinlab validate`.
#[derive(Args, Debug)]
pub struct ValidateArgs {
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &ValidateArgs) -> anyhow::Result<()> {
    let cases = all_cases()?;
    let failed = cases.iter().filter(|c| !c.pass).count();
    if args.json {
        say!("{}", serde_json::to_string_pretty(&cases)?)?;
    } else {
        say!(
            "{:<4} {:<78} {:>14} {:>12} {:>16}",
            "",
            "case",
            "measured",
            "SpinLab",
            "tolerance"
        )?;
        for c in &cases {
            say!(
                "{:<4} {:<78} {:>14} {:>12} {:>16}",
                if c.pass { "pass" } else { "FAIL" },
                c.name,
                c.measured,
                c.ours,
                c.tolerance
            )?;
            say!("     source: {}", c.source)?;
        }
        say!("{} passed, {} failed", cases.len() - failed, failed)?;
    }
    if failed > 0 {
        anyhow::bail!("{failed} validation case(s) outside their tolerance");
    }
    Ok(())
}
