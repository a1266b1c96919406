//! The `spinlab` binary: parses the command line and maps errors to exit codes
//! (2 = bad input, 1 = anything else).

mod cli;

use clap::Parser;

fn main() {
    let cli = cli::Cli::parse();
    if let Err(error) = cli::run(cli) {
        eprintln!("spinlab: {error:#}");
        std::process::exit(if cli::is_usage_error(&error) { 2 } else { 1 });
    }
}
