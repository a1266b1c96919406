//! `spinlab import courtvision FILE.csv --out SET.toml`: a tracked match as a serve set (see
//! [`spinlab::import`]): the chosen serves fitted, each with its tracked points; the serves
//! left out are listed with their reasons.

use std::path::PathBuf;

use clap::{Args, Subcommand};
use spinlab::bounded_read::{read_text, TRACKING_FILE_MAX_BYTES};
use spinlab::import::{import, Choice};
use spinlab::tracking::CourtSide;

use super::usage;

/// Flags of `spinlab import`.
#[derive(Args, Debug)]
pub struct ImportArgs {
    #[command(subcommand)]
    pub format: ImportFormat,
}

/// The file formats `spinlab import` reads.
#[derive(Subcommand, Debug)]
pub enum ImportFormat {
    /// A CourtVision play-by-play CSV (Hawk-Eye's points of every serve; columns read by
    /// name, others ignored), as the Grand Slams publish.
    Courtvision(CourtvisionArgs),
}

/// Flags of `spinlab import courtvision`.
#[derive(Args, Debug)]
pub struct CourtvisionArgs {
    /// The match file (CSV).
    #[arg(value_name = "FILE.csv")]
    pub file: PathBuf,
    /// Only this server's serves (the file's `server_id`).
    #[arg(long, value_name = "ID")]
    pub server: Option<String>,
    /// Only first (1) or second (2) serves.
    #[arg(long, value_name = "1|2", value_parser = |t: &str| super::whole_number(t, 1, 2, " (first or second serve)"))]
    pub serve: Option<u32>,
    /// Only serves into this court.
    #[arg(long, value_name = "deuce|ad", value_parser = side)]
    pub side: Option<CourtSide>,
    /// At most this many serves (the first the choice takes).
    #[arg(long, value_name = "N", value_parser = |t: &str| super::whole_number(t, 1, spinlab::serve_set::MAX_SET_SERVES as u32, " serves"))]
    pub limit: Option<u32>,
    /// The serve set to write (TOML; written whole or not at all).
    #[arg(long, value_name = "SET.toml")]
    pub out: PathBuf,
    /// Print JSON (the serves written and those left out) instead of lines.
    #[arg(long)]
    pub json: bool,
}

/// A court side from a flag: `deuce` or `ad`.
pub(super) fn side(text: &str) -> Result<CourtSide, String> {
    text.parse()
        .map_err(|_| format!("'{text}': accepted deuce or ad"))
}

pub fn run(args: &ImportArgs) -> anyhow::Result<()> {
    match &args.format {
        ImportFormat::Courtvision(args) => run_courtvision(args),
    }
}

fn run_courtvision(args: &CourtvisionArgs) -> anyhow::Result<()> {
    super::require_folder_of("--out", &args.out)?;
    if args
        .out
        .extension()
        .is_none_or(|e| !e.eq_ignore_ascii_case("toml"))
    {
        return Err(usage(format!(
            "--out {}: a serve set is TOML; accepted a file name ending in .toml",
            args.out.display()
        )));
    }
    let text = read_text(&args.file, TRACKING_FILE_MAX_BYTES)
        .map_err(|e| usage(format!("{}: {e}", args.file.display())))?;
    let source = args
        .file
        .file_stem()
        .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    let choice = Choice {
        server: args.server.clone(),
        serve_number: args.serve.map(|n| n as u8),
        side: args.side,
        limit: args.limit.map(|n| n as usize),
    };
    let started = std::time::Instant::now();
    let imported = {
        let progress = super::progress::Progress::start("serves fitted");
        let imported = import(&text, &source, &choice, &progress);
        if spinlab::interrupt::requested() {
            return Err(spinlab::physics::SimError::Stopped.into());
        }
        imported
    }
    .map_err(|e| usage(format!("{}: {e}", args.file.display())))?;
    let elapsed_s = started.elapsed().as_secs_f64();
    if imported.set.serves.is_empty() {
        for left in &imported.left {
            eprintln!("spinlab: {}: not imported: {}", left.id, left.reason);
        }
        anyhow::bail!(
            "{}: none of the {} serves chosen could be fitted; nothing was written",
            args.file.display(),
            imported.chosen
        );
    }
    spinlab::serve_set::save(&args.out, &imported.set)
        .map_err(|error| super::unwritable("--out", error))?;
    if args.json {
        let left: Vec<serde_json::Value> = imported
            .left
            .iter()
            .map(|l| serde_json::json!({ "id": l.id, "reason": l.reason }))
            .collect();
        let written: Vec<&str> = imported.set.serves.iter().map(|s| s.name()).collect();
        say!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({
                "out": args.out.display().to_string(),
                "serves": written,
                "not_imported": left,
                "chosen": imported.chosen,
                "seconds": elapsed_s,
            }))?
        )?;
    } else {
        for left in &imported.left {
            say!("{}: not imported: {}", left.id, left.reason)?;
        }
        say!(
            "{} serves written to {} ({} chosen, fitted to the net crossing and the bounce in {:.2} s); {} rows or serves not imported",
            imported.set.serves.len(),
            args.out.display(),
            imported.chosen,
            elapsed_s,
            imported.left.len()
        )?;
    }
    Ok(())
}
