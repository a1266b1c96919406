//! The command line: subcommands run headless; no subcommand opens the window.

/// Writes a line of a command's output to stdout (`println!`'s arguments), giving a closed
/// pipe or a full disk back as an error ([`output_error`]) instead of `println!`'s panic.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout().lock(), $($arg)*).map_err($crate::cli::output_error)
    }};
}

/// [`say!`] without the newline (`print!`'s arguments).
macro_rules! say_part {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        write!(std::io::stdout().lock(), $($arg)*).map_err($crate::cli::output_error)
    }};
}

mod bench;
mod calibrate;
mod cpr;
mod fit;
mod import;
mod placement;
mod progress;
mod scatter;
mod serve_args;
mod service_window;
mod simulate;
mod snapshot;
mod solve;
mod sweep;
mod trajectory;
mod validate;

use clap::{Parser, Subcommand};

pub use serve_args::ServeArgs;

/// SpinLab: tennis-serve physics, validated against published measurements.
#[derive(Parser, Debug)]
#[command(name = "spinlab", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// With no subcommand: print the time to the first frame and per-frame times to stderr
    /// (also SPINLAB_FRAME_STATS=1).
    #[arg(long)]
    pub frame_stats: bool,
    /// With no subcommand: MSAA samples for the 3D view, 1 or 4 (also SPINLAB_MSAA). Default:
    /// 4 where supported; on a CPU adapter 1 while anything moves and 4 once it is still.
    #[arg(long, value_parser = ["1", "4"])]
    pub msaa: Option<String>,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Simulate one serve and print its summary (net, bounces, call).
    Simulate(simulate::SimulateArgs),
    /// Print one serve's trajectory as CSV: t,x,y,z,vx,vy,vz,wx,wy,wz,phase (SI; phase 1
    /// before the first bounce, 2 after it; it ends where the serve does: the second
    /// bounce's contact, the net, or the 10 s cap; the seed model's own cap is 5,000 states
    /// a phase).
    Trajectory(trajectory::TrajectoryArgs),
    /// Run the published validation cases and compare (exit 1 on a failure).
    Validate(validate::ValidateArgs),
    /// Simulate the ITF Court Pace Rating test on a surface: a ball at 30 m/s and 16° meets
    /// the court after a 1 m flight, so the air options barely move e and μ.
    Cpr(cpr::CprArgs),
    /// Draw serves offscreen to a PNG (no window needed).
    Snapshot(snapshot::SnapshotArgs),
    /// Find the elevation and azimuth that land the serve on a target point.
    Solve(solve::SolveArgs),
    /// Reconstruct tracked serves: the launch angles and spins whose path passes through
    /// Hawk-Eye's net crossing, bounce and return contact (flags, or every row of a CSV).
    Fit(fit::FitArgs),
    /// Import a tracked match as a serve set: every chosen serve fitted to its net crossing and
    /// bounce, with its tracked points, for the window and `snapshot --set`.
    Import(import::ImportArgs),
    /// Fit a surface's bounce parameters to tracked serves (least squares on the height and
    /// lateral position at the returner's contact, held-out half and bootstrap errors).
    Calibrate(calibrate::CalibrateArgs),
    /// Map the launch angles that clear the net and land in the box (and the aim's margin).
    ServiceWindow(service_window::ServiceWindowArgs),
    /// How often the serve goes in when its launch varies: launches sampled around it (normal
    /// spreads of elevation, azimuth, speed and spin, from a seed), their shares in, long,
    /// wide and net, and the landing ellipse.
    Scatter(scatter::ScatterArgs),
    /// Any output against any two inputs a serve file takes (the "Tables" of Nathan's
    /// trajectory calculator): a table, CSV or a heatmap.
    Sweep(sweep::SweepArgs),
    /// Measure simulation throughput on this machine.
    Bench(bench::BenchArgs),
    /// List the shipped serve presets.
    Presets,
}

/// An error in what the user asked for: exit code 2.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct UsageError(pub String);

/// A [`UsageError`] as an `anyhow::Error`.
pub fn usage(message: impl Into<String>) -> anyhow::Error {
    UsageError(message.into()).into()
}

/// A whole number from `min` to `max` (`unit` after the range), for integer flags: "-1",
/// "1.5" or "many" get the accepted range, not the parser's own words.
pub fn whole_number(text: &str, min: u32, max: u32, unit: &str) -> Result<u32, String> {
    match text.trim().parse::<u32>() {
        Ok(n) if (min..=max).contains(&n) => Ok(n),
        _ => Err(format!(
            "'{text}': accepted a whole number from {min} to {max}{unit}"
        )),
    }
}

/// Refuses an `--out` file name that does not end in `.png` (the command writes PNG), or
/// whose folder does not exist ([`require_folder_of`]).
pub fn require_png(out: Option<&std::path::Path>) -> anyhow::Result<()> {
    match out {
        Some(out)
            if out
                .extension()
                .is_none_or(|e| !e.eq_ignore_ascii_case("png")) =>
        {
            Err(usage(format!(
                "--out {}: the picture is a PNG; accepted a file name ending in .png",
                out.display()
            )))
        }
        Some(out) => require_folder_of("--out", out),
        None => Ok(()),
    }
}

/// The folder that `path` (given as `flag`) is written into must exist and be a folder: a
/// mistyped folder is refused before any work (exit 2), instead of failing once the picture
/// is drawn, or of creating a tree the user did not ask for.
pub fn require_folder_of(flag: &str, path: &std::path::Path) -> anyhow::Result<()> {
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => std::path::Path::new("."),
    };
    let problem = if folder.is_dir() {
        return Ok(());
    } else if folder.exists() {
        "is not a folder"
    } else {
        "does not exist"
    };
    Err(usage(format!(
        "{flag} {}: {} {problem}; accepted a path in an existing folder",
        path.display(),
        folder.display()
    )))
}

/// The file `flag` names could not be written: the flag, why, and what it accepts.
pub fn unwritable(flag: &str, error: impl std::fmt::Display) -> anyhow::Error {
    anyhow::anyhow!("{flag}: {error}; accepted a path where this user may write")
}

/// `value`, or +0.0 where it prints as zero at `decimals` places: a readout never shows
/// "-0.0" for a value that is zero to the digits shown.
pub fn tidy(value: f64, decimals: usize) -> f64 {
    let text = format!("{value:.decimals$}");
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        0.0
    } else {
        value
    }
}

/// Writing a command's output to stdout failed.
pub fn output_error(error: std::io::Error) -> anyhow::Error {
    anyhow::Error::new(error).context("writing the output")
}

/// Whether an error is stdout closed by its reader (`spinlab … | head`): the reader has what
/// it wanted, so the command stops quietly, as Unix tools do.
pub fn is_closed_pipe(error: &anyhow::Error) -> bool {
    error.chain().any(|cause| {
        cause
            .downcast_ref::<std::io::Error>()
            .is_some_and(|e| e.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

/// Whether a long command stopped because the user asked it to (Ctrl+C, SIGTERM).
pub fn is_stopped(error: &anyhow::Error) -> bool {
    error.chain().any(|cause| {
        matches!(
            cause.downcast_ref::<spinlab::physics::SimError>(),
            Some(spinlab::physics::SimError::Stopped)
        )
    })
}

/// Whether an error is the user's input (exit 2) rather than the program's or the system's.
pub fn is_usage_error(error: &anyhow::Error) -> bool {
    use spinlab::physics::{InputError, SimError};
    use spinlab::serve_file::ServeFileError;
    error.chain().any(|cause| {
        cause.is::<UsageError>()
            || cause.is::<InputError>()
            || matches!(cause.downcast_ref::<SimError>(), Some(SimError::Input(_)))
            // A serve file the user named that cannot be read (missing, a directory, not
            // UTF-8) is their input as much as a misspelt field in it.
            || cause.is::<ServeFileError>()
    })
}

/// Runs a parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    if cli.command.is_some() {
        // A command's Ctrl+C ends it at once, but never in the middle of a file it writes;
        // the window handles its signals itself (it saves first).
        spinlab::interrupt::install()?;
        if cli.msaa.is_some() {
            return Err(usage("--msaa: only for the window (spinlab with no subcommand); bench takes its own --msaa"));
        }
        if cli.frame_stats {
            return Err(usage(
                "--frame-stats: only for the window (spinlab with no subcommand)",
            ));
        }
    }
    match cli.command {
        None => {
            let env_flag =
                |name: &str| std::env::var(name).is_ok_and(|v| !v.is_empty() && v != "0");
            let msaa = cli
                .msaa
                .or_else(|| std::env::var("SPINLAB_MSAA").ok())
                .map(|m| match m.as_str() {
                    "1" => Ok(1),
                    "4" => Ok(4),
                    other => Err(usage(format!("SPINLAB_MSAA: '{other}'; accepted 1 or 4"))),
                })
                .transpose()?;
            let ran = spinlab::app::run(spinlab::app::AppOptions {
                frame_stats: cli.frame_stats || env_flag(spinlab::app::FRAME_STATS_ENV),
                msaa_samples: msaa,
            });
            if let Err(spinlab::app::AppError::Signal(signal)) = ran {
                // Saved and closed; the exit status a shell expects of a signal, 128 + n.
                eprintln!("spinlab: ended by signal {signal}; the window's state was saved");
                std::process::exit(128 + signal);
            }
            ran?;
            Ok(())
        }
        Some(Command::Simulate(args)) => simulate::run(&args),
        Some(Command::Trajectory(args)) => trajectory::run(&args),
        Some(Command::Validate(args)) => validate::run(&args),
        Some(Command::Cpr(args)) => cpr::run(&args),
        Some(Command::Snapshot(args)) => snapshot::run(&args),
        Some(Command::Solve(args)) => solve::run(&args),
        Some(Command::Fit(args)) => fit::run(&args),
        Some(Command::Import(args)) => import::run(&args),
        Some(Command::Calibrate(args)) => calibrate::run(&args),
        Some(Command::ServiceWindow(args)) => service_window::run(&args),
        Some(Command::Scatter(args)) => scatter::run(&args),
        Some(Command::Sweep(args)) => sweep::run(&args),
        Some(Command::Bench(args)) => bench::run(&args),
        Some(Command::Presets) => {
            for name in spinlab::serve_file::presets::names() {
                let serve = spinlab::serve_file::presets::layer(name)?;
                say!("{name:<22} {}", serve.description.unwrap_or_default())?;
            }
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn no_subcommand_has_a_flag_twice() {
        // clap's own check of this runs only in debug builds (the tests run in release): a
        // flag defined twice, as `fit --bounce` once was for its point and for the bounce
        // model, leaves the second unreachable.
        use clap::CommandFactory;
        let cli = super::Cli::command();
        let mut commands = vec![&cli];
        let mut i = 0;
        while i < commands.len() {
            commands.extend(commands[i].get_subcommands());
            i += 1;
        }
        for command in commands {
            let mut seen = std::collections::BTreeSet::new();
            for long in command.get_arguments().filter_map(|a| a.get_long()) {
                assert!(
                    seen.insert(long),
                    "`{}` defines --{long} twice",
                    command.get_name()
                );
            }
        }
    }
}
