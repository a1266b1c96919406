//! Serve-set files: TOML with one `[[serve]]` table per serve. Parsing checks everything
//! before returning, so a caller that keeps its old set on an error changes nothing; every
//! error names the file, the line and the field.

use std::path::Path;

use thiserror::Error;

use super::{colour, ServeSet, SetServe, MAX_SET_SERVES};
use crate::atomic_file::write_atomic;
use crate::serve_file::toml_lines::{
    key_of, key_of_field, line_at, message_on_line, overflow_reworded,
};
use crate::serve_file::{Naming, ServeFileError, ServeLayer};

/// Why a serve-set file could not be read, parsed or written.
#[derive(Debug, Error)]
pub enum SetFileError {
    /// The file could not be read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The error.
        source: std::io::Error,
    },
    /// Not a valid serve set: what is wrong, where.
    #[error("{path}:{line}: {message}")]
    Invalid {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// The field and what is wrong with it.
        message: String,
    },
    /// The file could not be written.
    #[error(transparent)]
    Write(#[from] crate::atomic_file::WriteError),
}

/// Reads and checks the serve set in `path`.
pub fn load(path: &Path) -> Result<ServeSet, SetFileError> {
    let text = crate::bounded_read::read_text(path, crate::bounded_read::SETTINGS_FILE_MAX_BYTES)
        .map_err(|source| SetFileError::Io {
        path: path.display().to_string(),
        source,
    })?;
    parse(&text, &path.display().to_string())
}

/// Writes `set` to `path` atomically (a temporary file in the same directory, then a rename).
pub fn save(path: &Path, set: &ServeSet) -> Result<(), SetFileError> {
    let text = to_toml(set);
    write_atomic(path, |w| w.write_all(text.as_bytes()))?;
    Ok(())
}

/// The set as the TOML text [`save`] writes and [`parse`] reads back equal.
pub fn to_toml(set: &ServeSet) -> String {
    let mut out =
        String::from("# SpinLab serve set: one [[serve]] table per serve (see the README).\n");
    for serve in &set.serves {
        out.push_str("\n[[serve]]\n");
        if let Some(name) = &serve.layer.name {
            out.push_str(&format!("name = {}\n", toml::Value::String(name.clone())));
        }
        out.push_str(&format!(
            "colour = \"{}\"\nvisible = {}\n",
            colour::format_colour(serve.colour_srgb),
            serve.visible
        ));
        let rest = ServeLayer {
            name: None,
            ..serve.layer.clone()
        };
        // A struct of options serializes its set fields in order, sub-tables last.
        let body = toml::to_string(&rest).unwrap_or_default();
        for line in body.lines() {
            if line.trim() == "[model]" {
                out.push_str("\n[serve.model]\n");
            } else if !line.trim().is_empty() {
                out.push_str(line);
                out.push('\n');
            }
        }
        if let Some(tracked) = &serve.tracked {
            out.push_str("\n[serve.tracked]\n");
            out.push_str(&toml::to_string(tracked).unwrap_or_default());
        }
    }
    out
}

/// A `[[serve]]` table's lines: from its header to the next header (exclusive), 0-based.
#[derive(Clone, Copy, Debug)]
struct Section {
    header: usize,
    end: usize,
}

fn header_of(line: &str) -> Option<String> {
    let t = line.trim();
    t.starts_with('[').then(|| {
        t.split('#')
            .next()
            .unwrap_or_default()
            .chars()
            .filter(|c| !c.is_whitespace())
            .collect()
    })
}

/// Parses and checks a serve set's text; `path` names it in errors.
pub fn parse(text: &str, path: &str) -> Result<ServeSet, SetFileError> {
    let invalid = |line: usize, message: String| SetFileError::Invalid {
        path: path.to_string(),
        line,
        message,
    };
    let document: toml::Table = toml::from_str(text).map_err(|e| {
        let line = e.span().map_or(1, |s| line_at(text, s.start));
        let message = message_on_line(e.message(), text.lines().nth(line - 1));
        let reworded = overflow_reworded(&message, text, line, |fixed| {
            parse(fixed, path).err().map(|e| match e {
                SetFileError::Invalid { message, .. } => message,
                other => other.to_string(),
            })
        });
        invalid(line, reworded.unwrap_or(message))
    })?;

    let lines: Vec<&str> = text.lines().collect();
    let mut sections: Vec<Section> = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        match header_of(line).as_deref() {
            Some("[[serve]]") => {
                if let Some(last) = sections.last_mut() {
                    last.end = i;
                }
                sections.push(Section {
                    header: i,
                    end: lines.len(),
                });
            }
            Some("[serve.model]" | "[serve.tracked]") if !sections.is_empty() => {}
            Some(other) => {
                return Err(invalid(
                    i + 1,
                    format!(
                        "table {other}: a serve set has only [[serve]] tables (each with an \
                         optional [serve.model] and [serve.tracked])"
                    ),
                ))
            }
            None if sections.is_empty() => {
                if let Some(key) = key_of(line) {
                    return Err(invalid(
                        i + 1,
                        format!(
                            "{key}: outside any [[serve]] table; every field belongs to a serve"
                        ),
                    ));
                }
            }
            None => {}
        }
    }
    if let Some(key) = document.keys().find(|k| *k != "serve") {
        return Err(invalid(
            1,
            format!("{key}: not a serve-set field; accepted [[serve]] tables"),
        ));
    }
    let tables = match document.get("serve") {
        Some(toml::Value::Array(tables)) => tables,
        _ => {
            return Err(invalid(
                lines.len().max(1),
                format!("no [[serve]] table: a serve set holds 1 to {MAX_SET_SERVES} serves"),
            ))
        }
    };
    if tables.len() != sections.len() {
        // Only [[serve]] headers make serve tables here; anything else is unusual syntax.
        return Err(invalid(
            1,
            "serve: write each serve as a [[serve]] table on its own line".into(),
        ));
    }
    if tables.len() > MAX_SET_SERVES {
        return Err(invalid(
            sections[MAX_SET_SERVES].header + 1,
            format!(
                "serve {}: a serve set holds 1 to {MAX_SET_SERVES} serves",
                MAX_SET_SERVES + 1
            ),
        ));
    }

    let mut serves = Vec::with_capacity(tables.len());
    for (index, (table, section)) in tables.iter().zip(&sections).enumerate() {
        serves.push(parse_serve(&lines, index, table, *section, &invalid)?);
    }
    Ok(ServeSet { serves })
}

fn parse_serve(
    lines: &[&str],
    index: usize,
    table: &toml::Value,
    section: Section,
    invalid: &dyn Fn(usize, String) -> SetFileError,
) -> Result<SetServe, SetFileError> {
    let number = index + 1;
    // The 1-based line of `key` in this serve's table (its header's if not written).
    let line_of = |key: &str| {
        (section.header..section.end)
            .find(|&i| key_of(lines[i]) == Some(key))
            .map_or(section.header + 1, |i| i + 1)
    };
    let colour_srgb = match table.get("colour") {
        None => {
            return Err(invalid(
                section.header + 1,
                format!("serve {number}: colour: missing; accepted \"#RRGGBB\" (sRGB hex)"),
            ))
        }
        Some(toml::Value::String(s)) => colour::parse_colour(s).ok_or_else(|| {
            invalid(
                line_of("colour"),
                format!("serve {number}: colour: '{s}' is not a colour; accepted \"#RRGGBB\" (sRGB hex)"),
            )
        })?,
        Some(other) => {
            return Err(invalid(
                line_of("colour"),
                format!("serve {number}: colour: {other} is not a colour; accepted \"#RRGGBB\" (sRGB hex)"),
            ))
        }
    };
    let visible = match table.get("visible") {
        None => true,
        Some(toml::Value::Boolean(b)) => *b,
        Some(other) => {
            return Err(invalid(
                line_of("visible"),
                format!("serve {number}: visible: {other}; accepted true or false"),
            ))
        }
    };

    // The serve's own lines, at their own line numbers, as a `--serve` file: the header and
    // the set's own keys blanked, `[serve.model]` read as `[model]`. Parsing that text gives
    // the serve-file errors (unknown fields, wrong types) with their true lines.
    let mut local = "\n".repeat(section.header + 1);
    let mut in_model = false;
    let mut in_tracked = false;
    let mut tracked_header = section.header;
    for (i, line) in lines[section.header + 1..section.end].iter().enumerate() {
        match header_of(line).as_deref() {
            Some("[serve.model]") => {
                (in_model, in_tracked) = (true, false);
                local.push_str("[model]");
            }
            Some("[serve.tracked]") => {
                (in_model, in_tracked) = (false, true);
                tracked_header = section.header + 1 + i;
            }
            // The tracked points are read on their own below.
            _ if in_tracked => {}
            _ if !in_model && matches!(key_of(line), Some("colour" | "visible")) => {}
            _ => local.push_str(line),
        }
        local.push('\n');
    }
    let tracked = match table.get("tracked") {
        None => None,
        Some(value) => Some(tracked_of(value).map_err(|message| {
            invalid(
                tracked_header + 1,
                format!("serve {number}: tracked: {message}"),
            )
        })?),
    };
    let layer: ServeLayer = toml::from_str(&local).map_err(|e| {
        let line = e
            .span()
            .map_or(section.header + 1, |s| line_at(&local, s.start));
        // A type error names no field: name the key written on its line.
        let mut message = message_on_line(e.message(), lines.get(line.wrapping_sub(1)).copied());
        // The serve-file parser lists its own fields; a set's serve also takes these two (in
        // its own table, not in [serve.model]).
        let in_model_table = lines
            [section.header + 1..line.saturating_sub(1).max(section.header + 1)]
            .iter()
            .any(|l| header_of(l).as_deref() == Some("[serve.model]"));
        if !in_model_table
            && message.starts_with("unknown field")
            && message.contains("expected one of")
        {
            message.push_str(", `colour`, `visible`");
        }
        invalid(line, format!("serve {number}: {message}"))
    })?;
    let field_error = |source: crate::physics::InputError| {
        let key = key_of_field(&source.field);
        invalid(line_of(key), format!("serve {number}: {source}"))
    };
    layer.check(Naming::FileKey).map_err(field_error)?;
    let serve = SetServe {
        layer,
        colour_srgb,
        visible,
        tracked,
    };
    match serve.resolve() {
        Ok(_) => Ok(serve),
        Err(ServeFileError::Input(source)) => Err(field_error(source)),
        Err(other) => Err(invalid(
            section.header + 1,
            format!("serve {number}: {other}"),
        )),
    }
}

/// A serve's `[serve.tracked]` table, checked: every key known, every point within
/// [`crate::tracking::POINT_RANGES_M`], the speed a serve file accepts.
fn tracked_of(value: &toml::Value) -> Result<crate::tracking::TrackedServe, String> {
    use serde::Deserialize;
    let tracked = crate::tracking::TrackedServe::deserialize(value.clone())
        .map_err(|e| e.message().to_string())?;
    tracked.check()?;
    Ok(tracked)
}
