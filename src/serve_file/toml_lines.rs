//! Where in a TOML file a problem is, in the user's words: the key a line sets, the line a
//! key is set on, and a parser message that names its key.

/// The key a TOML line sets (`key = …`), if it sets one: for a dotted key (`model.mu`) its
/// last part, without quotes (`"speed_kmh"` is `speed_kmh`).
pub fn key_of(line: &str) -> Option<&str> {
    let t = line.trim_start();
    if t.starts_with('#') || t.starts_with('[') {
        return None;
    }
    let (key, _) = t.split_once('=')?;
    let last = key.rsplit('.').next()?.trim();
    let last = last.trim_matches(|c| c == '"' || c == '\'');
    (!last.is_empty()).then_some(last)
}

/// The 1-based line where `key = …` is first written in `text`: as a line of its own, or
/// else inside an inline table (`model = { dt_ms = 0.5 }`).
pub fn line_of_key(text: &str, key: &str) -> Option<usize> {
    let inline = |line: &str| {
        line.match_indices(key).any(|(at, _)| {
            let before = line[..at].trim_end();
            let after = line[at + key.len()..].trim_start();
            (before.ends_with('{') || before.ends_with(',')) && after.starts_with('=')
        })
    };
    text.lines()
        .position(|line| key_of(line) == Some(key))
        .or_else(|| text.lines().position(inline))
        .map(|i| i + 1)
}

/// The 1-based line of byte `offset` in `text` (a TOML error's span start).
pub fn line_at(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// The file key an [`crate::physics::InputError`]'s field names: `position_m[1]` and
/// `dt_ms (seed model)` are set as `position_m` and `dt_ms`.
pub fn key_of_field(field: &str) -> &str {
    field.split(['[', ' ']).next().unwrap_or_default()
}

/// The first line of a TOML parser's `message` about line `line_text`: with the key written
/// on that line in front where the message does not name it (a wrong type, a wrong array
/// length, a repeated key), and the parser's type names in words.
pub fn message_on_line(message: &str, line_text: Option<&str>) -> String {
    let first = message.lines().next().unwrap_or("invalid TOML");
    let words = first
        .replace("expected f64", "expected a number")
        .replace("expected u32", "expected a whole number")
        .replace("expected usize", "expected a whole number");
    match line_text.and_then(key_of) {
        Some(key) if !words.contains(key) => format!("{key}: {words}"),
        _ => words,
    }
}

/// For a parse error `message` about a number on `line` of `text` beyond what a float holds
/// (`1e999`, which TOML refuses before any range is checked): the message `reparse` gives for
/// the text with that number at the largest float, reworded for the number written
/// ("speed_kmh: 1e999 overflows a number; accepted 1 to 300 km/h"). `None` for any other
/// error, or where the reparse names no range.
pub fn overflow_reworded(
    message: &str,
    text: &str,
    line: usize,
    reparse: impl Fn(&str) -> Option<String>,
) -> Option<String> {
    if !message.contains("overflowed") {
        return None;
    }
    let line_text = text.lines().nth(line.checked_sub(1)?)?;
    let number = line_text
        .split(|c: char| c.is_whitespace() || "=,[]{}".contains(c))
        .find(|word| word.parse::<f64>().is_ok_and(f64::is_infinite))?;
    let largest = if number.starts_with('-') {
        "-1e308"
    } else {
        "1e308"
    };
    let fixed: Vec<String> = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i + 1 == line {
                l.replacen(number, largest, 1)
            } else {
                l.to_string()
            }
        })
        .collect();
    let said = reparse(&fixed.join("\n"))?;
    let out_of_range = format!("{largest} is out of range");
    said.contains(&out_of_range)
        .then(|| said.replacen(&out_of_range, &format!("{number} overflows a number"), 1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_lines_and_messages() {
        assert_eq!(key_of("  speed_kmh = 190 # fast"), Some("speed_kmh"));
        assert_eq!(key_of("[model]"), None);
        assert_eq!(key_of("# a = 1"), None);
        assert_eq!(
            line_of_key("a = 1\n[model]\ndt_ms = 0.5\n", "dt_ms"),
            Some(3)
        );
        assert_eq!(key_of_field("dt_ms (seed model)"), "dt_ms");
        assert_eq!(key_of_field("position_m[1]"), "position_m");
        assert_eq!(
            message_on_line(
                "invalid type: string \"fast\", expected f64\nmore",
                Some("speed_kmh = \"fast\"")
            ),
            "speed_kmh: invalid type: string \"fast\", expected a number"
        );
        assert_eq!(
            message_on_line("unknown field `sped_kmh`", Some("sped_kmh = 1")),
            "unknown field `sped_kmh`"
        );
    }
}
