//! A slider that shows its value and unit and can be typed into (click the number), made for
//! shaping a serve to the hundredth of a degree:
//! - its rail spans the panel's width, under a row with the label and the number;
//! - dragging with Shift held moves a tenth as fast, or slower where a tenth would still move
//!   more than one step of the slider's resolution a pixel ([`fine_factor`]);
//! - with the slider focused (clicked), the arrow keys and the mouse wheel step by its
//!   resolution, one unit in its last shown place ([`resolution`]: 0.01° at two decimals);
//! - a double-click on the rail resets the value to its preset's.
//!
//! The rail spans the values one drags through; typed values may go as far as the model
//! accepts (as serve files do: 1–300 km/h on a 54–270 km/h rail), and a value beyond the rail
//! is kept with a note under the slider saying so. A typed value beyond what the model accepts
//! is set to the nearer end, with a note; typed text that is not a number keeps the value, with
//! a note naming the slider and the range it takes. Showing a serve never changes it.

use std::cell::RefCell;
use std::ops::RangeInclusive;

use egui::{Color32, Response, RichText, Sense, Ui};

/// How long a clamp note stays under its slider (s).
pub const CLAMP_NOTE_S: f64 = 4.0;

/// How much slower a Shift-drag moves than a plain one, at most.
pub const FINE_DRAG: f64 = 0.1;

#[derive(Clone, Debug)]
struct ClampNote {
    text: String,
    until_s: f64,
}

/// What one slider edits and how: its label, rail, accepted range, unit, shown decimals and
/// the value a double-click resets it to.
#[derive(Clone, Debug)]
pub struct SliderSpec<'a> {
    /// The label, also the slider's name in its notes and for screen readers.
    pub label: &'a str,
    /// The values the rail spans.
    pub rail: RangeInclusive<f64>,
    /// The values a typed number may take (holds the rail).
    pub accepted: RangeInclusive<f64>,
    /// The unit shown after the number ("" for none).
    pub unit: &'a str,
    /// Decimals shown; the resolution is one unit in the last of them ([`resolution`]).
    pub decimals: usize,
    /// What a double-click on the rail sets (the preset's value), if anything.
    pub reset_to: Option<f64>,
}

impl<'a> SliderSpec<'a> {
    /// A slider `label` over `rail` that takes typed values over `accepted`, in `unit` at
    /// `decimals` places, with no reset.
    pub fn new(
        label: &'a str,
        rail: RangeInclusive<f64>,
        accepted: RangeInclusive<f64>,
        unit: &'a str,
        decimals: usize,
    ) -> Self {
        Self {
            label,
            rail,
            accepted,
            unit,
            decimals,
            reset_to: None,
        }
    }

    /// The same slider, reset to `value` by a double-click.
    pub fn reset_to(self, value: f64) -> Self {
        Self {
            reset_to: Some(value),
            ..self
        }
    }
}

/// A slider's resolution: one unit in the last of `decimals` places (0.01 at two).
pub fn resolution(decimals: usize) -> f64 {
    10f64.powi(-i32::try_from(decimals).unwrap_or(0))
}

/// The factor a Shift-drag applies to a plain drag's `per_px` (value per pixel):
/// [`FINE_DRAG`], or less where a tenth of `per_px` is still more than `resolution`, so that
/// one pixel of a Shift-drag never moves the value by more than one step.
pub fn fine_factor(per_px: f64, resolution: f64) -> f64 {
    if per_px <= 0.0 {
        return FINE_DRAG;
    }
    FINE_DRAG.min(resolution / per_px)
}

/// `value` on the grid of `resolution` (cleaned of the binary fraction's tail: 0.3, not
/// 0.30000000000000004).
fn snap(value: f64, resolution: f64, decimals: usize) -> f64 {
    let on_grid = (value / resolution).round() * resolution;
    format!("{on_grid:.decimals$}").parse().unwrap_or(on_grid)
}

/// `value` to twelve significant digits: a step's sum without the binary fraction's tail
/// (−3.288, not −3.2880000000000003).
fn clean(value: f64) -> f64 {
    format!("{value:.11e}").parse().unwrap_or(value)
}

/// Draws the slider `spec` for `value`: a row with the label and the number box, and the
/// rail under it, as wide as the panel. Returns the rail's response joined with the number's
/// (`changed()` when the value changed, clamping included).
pub fn value_slider(ui: &mut Ui, spec: &SliderSpec, value: &mut f64) -> Response {
    let SliderSpec {
        label,
        unit,
        decimals,
        ..
    } = *spec;
    let (lo, hi) = (*spec.rail.start(), *spec.rail.end());
    let (min, max) = (*spec.accepted.start(), *spec.accepted.end());
    let suffix = if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    };
    // Never clamp inside the widget, so a typed value out of range reaches us and the user
    // is told what happened to it; the rail itself always stays inside the range.
    let before = *value;
    // egui keeps the value when the typed text does not parse, and says nothing, and rounds
    // a number it reads to the box's decimals: the parser keeps what was typed, for the
    // notes below.
    let typed = Typed::default();
    let step = resolution(decimals);
    let (label_response, number) = ui
        .horizontal(|ui| {
            let label_response = ui.label(label);
            let number = ui
                .with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                    ui.add(
                        egui::DragValue::new(value)
                            .speed(step)
                            .fixed_decimals(decimals)
                            .suffix(suffix)
                            .update_while_editing(false)
                            .custom_parser(|text| typed.parse(text, unit)),
                    )
                })
                .inner;
            (label_response, number)
        })
        .inner;
    let number = number.labelled_by(label_response.id);
    let mut response = rail(ui, spec, value);
    let typed = typed.0.into_inner();
    // Not the response's id: the note must outlive the number box's focus.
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
    if value.is_finite() && !(lo..=hi).contains(value) && (!edited || spec.accepted.contains(value))
    {
        // Beyond the rail but taken (typed, or loaded from a file): kept, and said.
        ui.label(
            RichText::new(format!(
                "{} {unit}: beyond this slider's {}–{}; kept",
                tidy(*value, decimals),
                tidy(lo, decimals),
                tidy(hi, decimals)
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
    }
    show_note(ui, note_id);
    if value.to_bits() != before.to_bits() {
        response.mark_changed();
    }
    let shown = *value;
    response.widget_info(|| egui::WidgetInfo::slider(true, shown, label));
    response.union(number)
}

/// The rail of `spec` under the pointer, the keys and the wheel; returns its response.
fn rail(ui: &mut Ui, spec: &SliderSpec, value: &mut f64) -> Response {
    let (lo, hi) = (*spec.rail.start(), *spec.rail.end());
    let step = resolution(spec.decimals);
    let height = ui.spacing().interact_size.y;
    let width = ui.available_width().max(4.0 * height);
    let (rect, response) =
        ui.allocate_exact_size(egui::vec2(width, height), Sense::click_and_drag());
    let id = response.id;
    let handle_r = height * 0.4;
    let (x0, x1) = (rect.left() + handle_r, rect.right() - handle_r);
    let span_px = (x1 - x0).max(1.0);
    let per_px = (hi - lo) / f64::from(span_px);
    let x_of = |v: f64| x0 + (((v.clamp(lo, hi) - lo) / (hi - lo)) as f32) * span_px;
    let value_at = |x: f32| lo + f64::from(((x - x0) / span_px).clamp(0.0, 1.0)) * (hi - lo);

    // A drag: from the value where the press began (at the handle: the value; elsewhere: the
    // point pressed, on the grid), each frame's pointer motion times the speed is summed,
    // unrounded, and the value moves by that sum in whole steps of the resolution: a value
    // off the grid (a preset's −3.298°) keeps its digits, and a step is never more than one.
    let drag_key = id.with("drag");
    let pointer = ui.input(|i| i.pointer.interact_pos());
    let held = response.is_pointer_button_down_on();
    match (held, pointer) {
        (true, Some(at)) => {
            let prior: Option<(f64, f64, f32)> = ui.data(|d| d.get_temp(drag_key));
            let (start, moved_by, last_x) = match prior {
                Some(drag) => drag,
                None => {
                    response.request_focus();
                    let start = if (at.x - x_of(*value)).abs() <= handle_r + 2.0 {
                        *value
                    } else {
                        snap(value_at(at.x), step, spec.decimals)
                    };
                    (start, 0.0, at.x)
                }
            };
            let fine = ui.input(|i| i.modifiers.shift);
            let factor = if fine { fine_factor(per_px, step) } else { 1.0 };
            let moved_by = moved_by + f64::from(at.x - last_x) * per_px * factor;
            ui.data_mut(|d| d.insert_temp(drag_key, (start, moved_by, at.x)));
            let target =
                clean(start + (moved_by / step).round() * step).clamp(lo.min(start), hi.max(start));
            if target.to_bits() != value.to_bits() && (prior.is_some() || start != *value) {
                *value = target;
            }
        }
        _ => ui.data_mut(|d| d.remove::<(f64, f64, f32)>(drag_key)),
    }

    // Keys, the wheel and a screen reader's steps, by the resolution.
    let mut steps = ui.input(|i| {
        use egui::accesskit::Action;
        i.num_accesskit_action_requests(id, Action::Increment) as i64
            - i.num_accesskit_action_requests(id, Action::Decrement) as i64
    });
    if response.has_focus() {
        ui.memory_mut(|m| {
            m.set_focus_lock_filter(
                id,
                egui::EventFilter {
                    horizontal_arrows: true,
                    vertical_arrows: true,
                    ..Default::default()
                },
            );
        });
        steps += ui.input(|i| {
            use egui::Key;
            (i.num_presses(Key::ArrowRight) + i.num_presses(Key::ArrowUp)) as i64
                - (i.num_presses(Key::ArrowLeft) + i.num_presses(Key::ArrowDown)) as i64
        });
        if response.hovered() {
            let notches = ui.input(|i| {
                i.events
                    .iter()
                    .map(|e| match e {
                        egui::Event::MouseWheel { delta, .. } if delta.y > 0.0 => 1,
                        egui::Event::MouseWheel { delta, .. } if delta.y < 0.0 => -1,
                        _ => 0,
                    })
                    .sum::<i64>()
            });
            if notches != 0 {
                steps += notches;
                // The wheel moved the value: the panel must not scroll as well.
                ui.ctx()
                    .input_mut(|i| i.smooth_scroll_delta = egui::Vec2::ZERO);
            }
        }
    }
    if steps != 0 {
        let (min, max) = (*spec.accepted.start(), *spec.accepted.end());
        *value = clean(*value + steps as f64 * step).clamp(min, max);
    }
    if let Some(asked) = ui.input(|i| {
        use egui::accesskit::{Action, ActionData};
        i.accesskit_action_requests(id, Action::SetValue)
            .filter_map(|r| match r.data {
                Some(ActionData::NumericValue(v)) => Some(v),
                _ => None,
            })
            .last()
    }) {
        *value = asked;
    }
    if response.double_clicked() {
        if let Some(reset) = spec.reset_to {
            *value = reset;
        }
    }
    ui.ctx().accesskit_node_builder(id, |builder| {
        use egui::accesskit::Action;
        builder.set_min_numeric_value(lo);
        builder.set_max_numeric_value(hi);
        builder.set_numeric_value_step(step);
        builder.add_action(Action::SetValue);
        builder.add_action(Action::Increment);
        builder.add_action(Action::Decrement);
    });

    if ui.is_rect_visible(rect) {
        let visuals = ui.style().interact(&response);
        let painter = ui.painter();
        let y = rect.center().y;
        let rail_rect = egui::Rect::from_min_max(egui::pos2(x0, y - 2.0), egui::pos2(x1, y + 2.0));
        painter.rect_filled(rail_rect, 2.0, ui.visuals().widgets.inactive.bg_fill);
        let at = x_of(*value);
        let filled = egui::Rect::from_min_max(rail_rect.min, egui::pos2(at, rail_rect.max.y));
        painter.rect_filled(filled, 2.0, ui.visuals().selection.bg_fill);
        let centre = egui::pos2(at, y);
        painter.circle(centre, handle_r, visuals.bg_fill, visuals.fg_stroke);
        if response.has_focus() {
            painter.circle_stroke(centre, handle_r + 2.0, ui.visuals().selection.stroke);
        }
    }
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
/// shown as "0.6214", not "1"), without trailing zeros ("300 km/h", not "300.0 km/h").
fn tidy(v: f64, decimals: usize) -> String {
    let shown = format!("{v:.decimals$}");
    match shown.parse::<f64>() {
        Ok(back) if (back - v).abs() <= 1e-9 * v.abs().max(1.0) => {
            if shown.contains('.') {
                shown.trim_end_matches('0').trim_end_matches('.').to_owned()
            } else {
                shown
            }
        }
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
