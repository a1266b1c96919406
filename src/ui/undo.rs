//! Undo and redo for every edit of the serve list: a slider's drag (one step however long),
//! a typed value, a preset, a model or a court picked, a serve added, copied, deleted or
//! moved, an aim, a Load.
//!
//! The history watches the list instead of being told: at the end of each frame in which no
//! pointer button is held and no text is being typed ([`History::observe`]'s `settled`), a
//! list that differs from the last one seen becomes one step, named from what differs
//! ([`super::edit_names`]). So no control can forget to make its edit undoable, and a drag
//! through a hundred values is one step.

use super::edit_names::describe;
use super::{ServeEdit, SpeedUnit, UiState};

/// The most steps remembered each way (each step keeps the whole list, a match's tracked
/// points included, so the history is bounded).
pub const MAX_UNDO: usize = 50;

/// The serve list and its selection at one moment.
#[derive(Clone, Debug, Default, PartialEq)]
struct Snapshot {
    serves: Vec<ServeEdit>,
    selected: usize,
}

impl Snapshot {
    fn of(state: &UiState) -> Self {
        Self {
            serves: state.serves.clone(),
            selected: state.selected,
        }
    }

    fn put_back(&self, state: &mut UiState) {
        state.serves = self.serves.clone();
        state.selected = self.selected.min(state.serves.len().saturating_sub(1));
    }
}

/// One edit: the list before and after it, and its name ("elevation −6.48° → −6.80°").
#[derive(Clone, Debug)]
struct Step {
    before: Snapshot,
    after: Snapshot,
    what: String,
}

/// Earlier and undone edits of the serve list, for Undo (Ctrl+Z) and Redo (Ctrl+Shift+Z,
/// Ctrl+Y).
#[derive(Clone, Debug, Default)]
pub struct History {
    /// The list as last seen settled: edits are measured from it.
    seen: Option<Snapshot>,
    undo: Vec<Step>,
    redo: Vec<Step>,
    /// The name the next step takes instead of one made from its difference (an aim, a Load).
    named: Option<String>,
}

/// The former name of [`History`].
pub type UndoStack = History;

impl History {
    /// Takes note of `state`'s list at the end of a frame: if it differs from the last one
    /// seen and the frame is `settled` (no button held, no text being typed), the difference
    /// becomes one step (and the steps undone are forgotten). `units` names speeds.
    pub fn observe(&mut self, state: &UiState, settled: bool, units: SpeedUnit) {
        let Some(seen) = &self.seen else {
            self.seen = Some(Snapshot::of(state));
            return;
        };
        if !settled || seen.serves == state.serves {
            if let Some(seen) = &mut self.seen {
                // Picking another serve is no edit, but an undo should come back to it.
                seen.selected = state.selected;
            }
            return;
        }
        let after = Snapshot::of(state);
        let what = self
            .named
            .take()
            .unwrap_or_else(|| describe(&seen.serves, &after.serves, units));
        let before = seen.clone();
        self.undo.push(Step {
            before,
            after: after.clone(),
            what,
        });
        if self.undo.len() > MAX_UNDO {
            self.undo.remove(0);
        }
        self.redo.clear();
        self.seen = Some(after);
    }

    /// Names the next step `what` (an aim, a Load) instead of describing its difference.
    pub fn name_next(&mut self, what: impl Into<String>) {
        self.named = Some(what.into());
    }

    /// Puts `state`'s list back as it was before the last step; returns that step's name, or
    /// `None` if there is nothing to undo.
    pub fn undo(&mut self, state: &mut UiState) -> Option<String> {
        let step = self.undo.pop()?;
        step.before.put_back(state);
        self.seen = Some(Snapshot::of(state));
        let what = step.what.clone();
        self.redo.push(step);
        Some(what)
    }

    /// Makes again the last step undone; returns its name, or `None` if there is none.
    pub fn redo(&mut self, state: &mut UiState) -> Option<String> {
        let step = self.redo.pop()?;
        step.after.put_back(state);
        self.seen = Some(Snapshot::of(state));
        let what = step.what.clone();
        self.undo.push(step);
        Some(what)
    }

    /// Whether there is nothing to undo.
    pub fn is_empty(&self) -> bool {
        self.undo.is_empty()
    }

    /// The name of the step Undo would take back.
    pub fn next_undo(&self) -> Option<&str> {
        self.undo.last().map(|s| s.what.as_str())
    }

    /// The name of the step Redo would make again.
    pub fn next_redo(&self) -> Option<&str> {
        self.redo.last().map(|s| s.what.as_str())
    }
}
