//! A slider that shows its value and unit and can be typed into (click the number). Its rail
//! spans the values one drags through; typed values may go as far as the model accepts (as
//! serve files do: 1–300 km/h on a 54–270 km/h rail), and a value beyond the rail is kept with
//! a note under the slider saying so. A typed value beyond what the model accepts is set to
//! the nearer end, with a note; typed text that is not a number keeps the value, with a note
//! naming the slider and the range it takes. Showing a serve never changes it.

use std::cell::RefCell;
use std::ops::RangeInclusive;

use egui::{Color32, Response, RichText, Slider, SliderClamping, Ui};

/// How long a clamp note stays under its slider (s).
pub const CLAMP_NOTE_S: f64 = 4.0;

#[derive(Clone, Debug)]
struct ClampNote {
    text: String,
    until_s: f64,
}

/// Draws a labelled slider for `value` in `unit` with its rail over `range`, typed values
/// taken over `accepted` (which holds `range`), `decimals` shown. Returns the slider's
/// response (`changed()` when the value changed, clamping included).
pub fn value_slider(
    ui: &mut Ui,
    label: &str,
    value: &mut f64,
    range: RangeInclusive<f64>,
    accepted: RangeInclusive<f64>,
    unit: &str,
    decimals: usize,
) -> Response {
    let (lo, hi) = (*range.start(), *range.end());
    let (min, max) = (*accepted.start(), *accepted.end());
    let suffix = if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    };
    // Never clamp inside the widget, so a typed value out of range reaches us and the user
    // is told what happened to it; the rail itself always stays inside the range.
    let before = *value;
    // egui keeps the value when the typed text does not parse, and says nothing, and rounds
    // a number it reads to the slider's decimals: the parser keeps what was typed, for the
    // notes below.
    let typed = Typed::default();
    let mut response = ui.add(
        Slider::new(value, range)
            .text(label)
            .suffix(suffix)
            .fixed_decimals(decimals)
            .clamping(SliderClamping::Never)
            .update_while_editing(false)
            .custom_parser(|text| typed.parse(text, unit)),
    );
    let typed = typed.0.into_inner();
    // Not the response's id: that is the number field's while it has focus (the frame a
    // typed value is applied) and the slider's after, and the note must outlive the switch.
    let note_id = ui.scope_id().with(("clamp note", label));
    if escaped(ui, note_id) {
        // Escape cancels the typing: egui still applies the text a frame later.
        *value = before;
    } else if let Some(Err(text)) = &typed {
        let [min, max, kept] = [min, max, *value].map(|v| tidy(v, decimals));
        set_note(
            ui,
            note_id,
            not_a_number(text, label, [min, max, kept], unit),
        );
    }
    let edited = value.to_bits() != before.to_bits();
    if value.is_finite() && !(lo..=hi).contains(value) && (!edited || accepted.contains(value)) {
        // Beyond the rail but taken (typed, or loaded from a file): kept, and said.
        ui.label(
            RichText::new(format!(
                "{:.decimals$} {unit}: beyond this slider's {lo:.decimals$}–{hi:.decimals$}; kept",
                *value
            ))
            .color(Color32::from_rgb(0x56, 0xB4, 0xE9)),
        );
    } else if !(lo..=hi).contains(value) {
        let out = *value;
        *value = if out.is_nan() {
            lo
        } else {
            out.clamp(min, max)
        };
        let bound = if *value == max { "maximum" } else { "minimum" };
        let text = format!(
            "{} {unit} is out of range: {label} takes {} to {} {unit}; set to the {bound}, {} {unit}",
            // As typed (0.5 mph, not "0 mph" at the slider's decimals).
            crate::physics::error::readable(match typed {
                Some(Ok(number)) => number,
                _ => out,
            }),
            tidy(min, decimals),
            tidy(max, decimals),
            tidy(*value, decimals)
        );
        set_note(ui, note_id, text);
        response.mark_changed();
    }
    show_note(ui, note_id);
    response
}

/// A box for a whole number in `unit` over `range` (a screenshot's side), typed into or
/// dragged, named `label` in its notes: a typed value beyond the range is set to the nearer
/// end and text that is not a number keeps the value, each with a note stored under
/// `note_id` for [`show_note`] to draw (a row of boxes shares one note line below it).
pub fn count_box(
    ui: &mut Ui,
    label: &str,
    value: &mut u32,
    range: RangeInclusive<u32>,
    unit: &str,
    note_id: egui::Id,
) -> Response {
    let (lo, hi) = (*range.start(), *range.end());
    // What was typed, read or not: egui clamps a typed number to the range without a word.
    let typed = Typed::default();
    let before = *value;
    let response = ui.add(
        egui::DragValue::new(value)
            .range(range)
            .suffix(format!(" {unit}"))
            .update_while_editing(false)
            .custom_parser(|text| typed.parse(text, unit)),
    );
    if escaped(ui, note_id.with(label)) {
        // Escape cancels the typing: egui still applies the text a frame later.
        *value = before;
        return response;
    }
    let note = match typed.0.into_inner() {
        Some(Err(text)) => Some(not_a_number(
            &text,
            label,
            [lo, hi, *value].map(|v| v.to_string()),
            unit,
        )),
        Some(Ok(number)) if !(f64::from(lo)..=f64::from(hi)).contains(&number) => {
            let bound = if *value == hi { "maximum" } else { "minimum" };
            Some(format!(
                "{number} {unit} is out of range: {label} is set to the {bound}, {value} {unit}"
            ))
        }
        _ => None,
    };
    if let Some(text) = note {
        set_note(ui, note_id, text);
    }
    response
}

/// `v` at `decimals` places, or more where those would round it (a range's 0.6214 mph end
/// shown as "0.6214", not "1"), without trailing zeros past `decimals`.
fn tidy(v: f64, decimals: usize) -> String {
    let shown = format!("{v:.decimals$}");
    match shown.parse::<f64>() {
        Ok(back) if (back - v).abs() <= 1e-9 * v.abs().max(1.0) => shown,
        _ => crate::physics::error::readable(v),
    }
}

/// What was typed into a number box this frame, as its parser saw it: the number read, or
/// the text that is not one (the parser is called only when typing is applied).
#[derive(Default)]
struct Typed(RefCell<Option<Result<f64, String>>>);

impl Typed {
    /// The box's parser: [`parse_typed`], keeping what it read.
    fn parse(&self, text: &str, unit: &str) -> Option<f64> {
        let number = parse_typed(text, unit);
        *self.0.borrow_mut() = Some(number.ok_or_else(|| text.trim().to_owned()));
        number
    }
}

/// The note for `text` typed where a number was wanted: the box, its range and the value
/// kept (`[lo, hi, kept]`, formatted as the box shows them).
fn not_a_number(text: &str, label: &str, [lo, hi, kept]: [String; 3], unit: &str) -> String {
    format!("'{text}' is not a number: {label} takes {lo} to {hi} {unit}; kept {kept} {unit}")
}

/// Whether Escape was pressed in this frame or the one before (remembered under `id`): egui
/// applies a number box's text in the frame after the box lost its focus, even when Escape
/// took the focus, so the widgets undo that (and say nothing) to make Escape cancel.
fn escaped(ui: &Ui, id: egui::Id) -> bool {
    let frame = ui.ctx().cumulative_frame_nr();
    let key = id.with("escape frame");
    if ui.input(|i| i.key_pressed(egui::Key::Escape)) {
        ui.data_mut(|d| d.insert_temp(key, frame));
        return true;
    }
    ui.data(|d| d.get_temp::<u64>(key))
        .is_some_and(|pressed| frame <= pressed + 1)
}

/// Keeps `text` under `note_id` for [`CLAMP_NOTE_S`] seconds.
fn set_note(ui: &Ui, note_id: egui::Id, text: String) {
    let until_s = ui.input(|i| i.time) + CLAMP_NOTE_S;
    ui.data_mut(|d| d.insert_temp(note_id, ClampNote { text, until_s }));
}

/// Draws the note stored under `note_id` while it lasts (and forgets it after).
pub fn show_note(ui: &mut Ui, note_id: egui::Id) {
    let now_s = ui.input(|i| i.time);
    if let Some(note) = ui.data(|d| d.get_temp::<ClampNote>(note_id)) {
        if now_s < note.until_s {
            ui.label(RichText::new(note.text.clone()).color(Color32::from_rgb(0xE6, 0x9F, 0x00)));
            ui.ctx()
                .request_repaint_after(std::time::Duration::from_secs_f64(note.until_s - now_s));
        } else {
            ui.data_mut(|d| d.remove::<ClampNote>(note_id));
        }
    }
}

/// A number typed into a slider's box, as egui reads one (spaces anywhere ignored, the minus
/// sign U+2212 taken for a hyphen), with the slider's own unit allowed after it ("190 km/h").
/// `None` for anything else.
fn parse_typed(text: &str, unit: &str) -> Option<f64> {
    let text = text.trim();
    let number = match text.strip_suffix(unit) {
        Some(number) if !unit.is_empty() => number,
        _ => text,
    };
    let number: String = number
        .chars()
        .filter(|c| !c.is_whitespace())
        .map(|c| if c == '\u{2212}' { '-' } else { c })
        .collect();
    number.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::parse_typed;

    #[test]
    fn a_typed_number_reads_as_egui_reads_it_with_the_unit_allowed() {
        assert_eq!(parse_typed(" 190 ", "km/h"), Some(190.0));
        assert_eq!(parse_typed("190 km/h", "km/h"), Some(190.0));
        assert_eq!(parse_typed("\u{2212}3.5", "°"), Some(-3.5));
        assert_eq!(parse_typed("2 800", "rpm"), Some(2800.0));
        assert_eq!(parse_typed("abc", "km/h"), None);
        assert_eq!(parse_typed("190 mph", "km/h"), None);
        assert_eq!(parse_typed("", ""), None);
    }
}
