//! Names of edits for the notice of an Undo or Redo ("undid elevation −6.475° to −6.80°"):
//! what differs between two serve lists, in the editor's words and units.

use super::{ServeEdit, SpeedUnit};

/// How many changed fields a name lists before "and N more".
const MAX_NAMED: usize = 2;

/// The edit that turned `before` into `after`, named for a person.
pub fn describe(before: &[ServeEdit], after: &[ServeEdit], units: SpeedUnit) -> String {
    let name_of =
        |serves: &[ServeEdit]| -> Vec<String> { serves.iter().map(|s| s.name.clone()).collect() };
    if after.len() == before.len() + 1 {
        let added = after
            .iter()
            .find(|s| !before.contains(s))
            .map_or("a serve", |s| s.name.as_str());
        return format!("adding {added}");
    }
    if before.len() == after.len() + 1 {
        let deleted = before
            .iter()
            .find(|s| !after.contains(s))
            .map_or("a serve", |s| s.name.as_str());
        return format!("deleting {deleted}");
    }
    if before.len() != after.len() {
        return format!(
            "the list of {} serves replaced by {}",
            before.len(),
            after.len()
        );
    }
    let changed: Vec<usize> = (0..after.len())
        .filter(|&i| before[i] != after[i])
        .collect();
    // The same serves in another order: a move (the serve that came first among the changed).
    let (mut sorted_before, mut sorted_after) = (name_of(before), name_of(after));
    sorted_before.sort();
    sorted_after.sort();
    if changed.len() > 1 && sorted_before == sorted_after && name_of(before) != name_of(after) {
        return format!("moving {}", after[changed[0]].name);
    }
    match changed.as_slice() {
        [] => "nothing".into(),
        [i] => {
            let fields = field_changes(&before[*i], &after[*i], units);
            let serve = &after[*i].name;
            if fields.is_empty() {
                format!("an edit of {serve}")
            } else {
                list(&fields)
            }
        }
        many => {
            let fields = field_changes(&before[many[0]], &after[many[0]], units);
            let what = fields
                .first()
                .map_or_else(|| "an edit".to_string(), |f| field_word(f).to_string());
            format!("{what} of {} serves", many.len())
        }
    }
}

/// "elevation −6.475° to −6.80°, azimuth … and 3 more".
fn list(fields: &[String]) -> String {
    let mut text = fields
        .iter()
        .take(MAX_NAMED)
        .cloned()
        .collect::<Vec<_>>()
        .join(", ");
    if fields.len() > MAX_NAMED {
        text += &format!(" and {} more", fields.len() - MAX_NAMED);
    }
    text
}

/// The field's word of a change ("elevation" of "elevation −6.475° to −6.80°").
fn field_word(change: &str) -> &str {
    change.split(' ').next().unwrap_or(change)
}

/// Each field of one serve that changed, as "field before to after".
fn field_changes(before: &ServeEdit, after: &ServeEdit, units: SpeedUnit) -> Vec<String> {
    let mut changes = Vec::new();
    let mut number = |word: &str, a: f64, b: f64, show: &dyn Fn(f64) -> String| {
        if a.to_bits() != b.to_bits() {
            changes.push(format!("{word} from {} to {}", show(a), show(b)));
        }
    };
    let speed = |v: f64| format!("{:.1} {}", units.from_mps(v), units.symbol());
    let degrees = |v: f64| signed(v, 2, "°");
    let metres = |v: f64| format!("{v:.2} m");
    let rpm = |v: f64| format!("{v:.0} rpm");
    number("speed", before.speed_mps, after.speed_mps, &speed);
    number(
        "elevation",
        before.elevation_deg,
        after.elevation_deg,
        &degrees,
    );
    number("azimuth", before.azimuth_deg, after.azimuth_deg, &degrees);
    number(
        "contact height",
        before.contact_height_m,
        after.contact_height_m,
        &metres,
    );
    number(
        "lateral position",
        before.lateral_m,
        after.lateral_m,
        &metres,
    );
    number(
        "contact distance",
        before.forward_m,
        after.forward_m,
        &metres,
    );
    number("topspin", before.topspin_rpm, after.topspin_rpm, &rpm);
    number("sidespin", before.sidespin_rpm, after.sidespin_rpm, &rpm);
    number("gyro spin", before.gyro_rpm, after.gyro_rpm, &rpm);
    let c = (&before.conditions, &after.conditions);
    number("temperature", c.0.temperature_c, c.1.temperature_c, &|v| {
        format!("{v:.0} °C")
    });
    number("altitude", c.0.altitude_m, c.1.altitude_m, &|v| {
        format!("{v:.0} m")
    });
    number("wind", c.0.wind_speed_mps, c.1.wind_speed_mps, &|v| {
        format!("{v:.1} m/s")
    });
    number(
        "wind direction",
        c.0.wind_toward_deg,
        c.1.wind_toward_deg,
        &|v| format!("{v:.0}°"),
    );
    // A preset picked renames the serve and moves its launch: say it that way.
    if before.name != after.name
        && !changes.is_empty()
        && ServeEdit::from_preset(&after.name).is_ok()
    {
        return vec![format!("preset from {} to {}", before.name, after.name)];
    }
    let mut word = |word: &str, a: String, b: String| {
        if a != b {
            changes.push(format!("{word} from {a} to {b}"));
        }
    };
    word(
        "name",
        format!("'{}'", before.name),
        format!("'{}'", after.name),
    );
    word(
        "aero model",
        before.aero.name().into(),
        after.aero.name().into(),
    );
    word(
        "bounce model",
        before.bounce.name().into(),
        after.bounce.name().into(),
    );
    let base = |seed: bool| if seed { "seed" } else { "validated" }.to_string();
    word(
        "base model",
        base(before.seed_stepping),
        base(after.seed_stepping),
    );
    let wear =
        |cd: Option<f64>| cd.map_or_else(|| "the model's C_D".into(), |cd| format!("C_D {cd:.3}"));
    word(
        "ball wear",
        wear(before.drag_coefficient),
        wear(after.drag_coefficient),
    );
    let surface = |c: &super::Conditions| match &c.custom_surface {
        Some(s) => format!("custom ({})", s.describe()),
        None => c.surface.name().to_string(),
    };
    word("surface", surface(c.0), surface(c.1));
    let air = |c: &super::Conditions| {
        if c.standard_air {
            "standard".to_string()
        } else {
            format!("{:.3} kg/m³", c.air_density_kg_m3())
        }
    };
    if c.0.standard_air != c.1.standard_air {
        word("air", air(c.0), air(c.1));
    }
    let shown = |v: bool| if v { "shown" } else { "hidden" }.to_string();
    word("visibility", shown(before.visible), shown(after.visible));
    word(
        "colour",
        format!("#{:06X}", before.colour_srgb),
        format!("#{:06X}", after.colour_srgb),
    );
    changes
}

/// `v` with its sign always shown, a true minus for negatives ("−6.80°", "+1.50°"), at
/// `decimals` places or as many more (up to four) as it needs: a preset's −6.475° is not
/// shown as the −6.47° it never was.
fn signed(v: f64, decimals: usize, unit: &str) -> String {
    let text = (decimals..=4)
        .map(|places| format!("{v:+.places$}"))
        .find(|text| {
            text.parse::<f64>()
                .is_ok_and(|back| (back - v).abs() < 1e-9)
        })
        .unwrap_or_else(|| format!("{v:+.4}"));
    format!("{}{unit}", text.replacen('-', "\u{2212}", 1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_slider_step_is_named_with_its_values() {
        let before = vec![ServeEdit::default()];
        let mut after = before.clone();
        after[0].elevation_deg = -6.8;
        assert_eq!(
            describe(&before, &after, SpeedUnit::Kmh),
            "elevation from \u{2212}6.475° to \u{2212}6.80°"
        );
        after[0].speed_mps = 50.0;
        after[0].topspin_rpm = 900.0;
        assert_eq!(
            describe(&before, &after, SpeedUnit::Kmh),
            "speed from 190.0 km/h to 180.0 km/h, elevation from \u{2212}6.475° to \u{2212}6.80° and 1 more"
        );
    }

    #[test]
    fn list_changes_name_the_serve() {
        let one = vec![ServeEdit::default()];
        let mut two = one.clone();
        two.push(ServeEdit::from_preset("kick").expect("the kick preset"));
        assert_eq!(describe(&one, &two, SpeedUnit::Kmh), "adding kick");
        assert_eq!(describe(&two, &one, SpeedUnit::Kmh), "deleting kick");
        let swapped = vec![two[1].clone(), two[0].clone()];
        assert_eq!(describe(&two, &swapped, SpeedUnit::Kmh), "moving kick");
    }

    #[test]
    fn a_preset_picked_is_named_as_one() {
        let before = vec![ServeEdit::default()];
        let after = vec![ServeEdit::from_preset("kick").expect("the kick preset")];
        assert_eq!(
            describe(&before, &after, SpeedUnit::Kmh),
            "preset from flat to kick"
        );
    }
}
