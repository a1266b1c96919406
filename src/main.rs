//! The `spinlab` binary: parses the command line and maps errors to exit codes
//! (2 = bad input, 1 = anything else).

mod cli;

/// mimalloc keeps freed pages for reuse: simulating a serve set allocates and frees ~100 KB of
/// samples per serve, and glibc's allocator hands those pages back to the kernel and faults
/// them in again every time (a third of the simulation time in `spinlab bench`).
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

use clap::Parser;

fn main() {
    let cli = cli::Cli::parse();
    if let Err(error) = cli::run(cli) {
        eprintln!("spinlab: {error:#}");
        std::process::exit(if cli::is_usage_error(&error) { 2 } else { 1 });
    }
}
