//! `spinlab sweep`: any output against any two inputs, as the "Tables" sheet of Alan Nathan's
//! trajectory calculator.

use std::path::PathBuf;

use clap::Args;

use super::ServeArgs;
use spinlab::analysis::sweep::{sweep, SweepAxis, SweepError, SweepOutput};
use spinlab::analysis::window::default_threads;
use spinlab::charts::sweep_map;
use spinlab::snapshot::png::write_rgba_png_atomic;
use strum::VariantNames;

fn output(text: &str) -> Result<SweepOutput, String> {
    text.parse()
        .map_err(|_| format!("'{text}': accepted {}", SweepOutput::VARIANTS.join(", ")))
}

/// Flags of `spinlab sweep`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    #[command(flatten)]
    pub serve: ServeArgs,
    /// The first input: a serve file's key and its values, KEY=LO:HI:N (N from 2 to 401), e.g.
    /// speed_kmh=150:230:41; a model's field (e_y, mu, …) as under [model].
    #[arg(long = "x", value_name = "KEY=LO:HI:N", allow_hyphen_values = true,
          value_parser = |t: &str| SweepAxis::parse(t, "--x"))]
    pub x: SweepAxis,
    /// The second input, as --x.
    #[arg(long = "y", value_name = "KEY=LO:HI:N", allow_hyphen_values = true,
          value_parser = |t: &str| SweepAxis::parse(t, "--y"))]
    pub y: SweepAxis,
    /// What each cell reports: net_clearance_m, landing_x_m, landing_y_m, margin_mm, call
    /// (1 in, 0 out, -1 net), bounce_speed_kmh, bounce_angle_deg, height_at_receiver_m (as
    /// the ball passes the far baseline after the bounce), flight_time_s.
    #[arg(long, value_name = "NAME", value_parser = output)]
    pub output: SweepOutput,
    /// Print every cell as CSV (x, y, output) instead of the table.
    #[arg(long)]
    pub csv: bool,
    /// Also draw the heatmap as a PNG (labelled axes, a colour scale, the serve marked).
    #[arg(long, value_name = "FILE.png")]
    pub out: Option<PathBuf>,
}

pub fn run(args: &SweepArgs) -> anyhow::Result<()> {
    super::require_png(args.out.as_deref())?;
    if args.x.key == args.y.key {
        return Err(super::usage(format!(
            "--y {}: the same input as --x; accepted two different keys",
            args.y.key
        )));
    }
    let layers = args.serve.single_layers()?;
    let result = match sweep(&layers, &args.x, &args.y, args.output, default_threads()) {
        Ok(result) => result,
        // A key or value no serve file takes is the user's to change: exit 2, named.
        Err(SweepError::Serve(e)) => {
            return Err(super::usage(format!("--x/--y: {e}")));
        }
        Err(e) => return Err(e.into()),
    };
    if let Some(out) = &args.out {
        let canvas = sweep_map::draw(&result);
        write_rgba_png_atomic(out, canvas.size_px, &canvas.rgba)
            .map_err(|error| super::unwritable("--out", error))?;
    }
    let cell = |v: Option<f64>| v.map_or_else(|| "-".to_string(), |v| format!("{v:.4}"));
    if args.csv {
        say!("{},{},{}", result.x.key, result.y.key, result.output.name())?;
        for row in 0..result.y.steps {
            for column in 0..result.x.steps {
                let v = result.values[row * result.x.steps + column];
                say!(
                    "{},{},{}",
                    result.x.value(column),
                    result.y.value(row),
                    v.map_or_else(String::new, |v| v.to_string())
                )?;
            }
        }
        return Ok(());
    }
    say!(
        "{}: {} ({}) against {} (columns) and {} (rows)",
        result.serve,
        result.output.name(),
        result.output.unit(),
        result.x.key,
        result.y.key
    )?;
    let mut header = format!("{:>12}", format!("{} \\ {}", result.y.key, result.x.key));
    for column in 0..result.x.steps {
        header += &format!(" {:>10}", format!("{:.4}", result.x.value(column)));
    }
    say!("{header}")?;
    for row in (0..result.y.steps).rev() {
        let mut line = format!("{:>12}", format!("{:.4}", result.y.value(row)));
        for column in 0..result.x.steps {
            line += &format!(
                " {:>10}",
                cell(result.values[row * result.x.steps + column])
            );
        }
        say!("{line}")?;
    }
    if let Some(out) = &args.out {
        say!("heatmap written to {}", out.display())?;
    }
    Ok(())
}
