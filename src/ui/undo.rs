//! Undo for the serve list: earlier lists (and selections), newest last.

use super::{ServeEdit, UiState};

/// The most changes remembered.
pub const MAX_UNDO: usize = 50;

/// Earlier serve lists and their selections, for Undo (Ctrl+Z).
#[derive(Clone, Debug, Default)]
pub struct UndoStack {
    earlier: Vec<(Vec<ServeEdit>, usize)>,
}

impl UndoStack {
    /// Remembers `state`'s serve list before a change to it (the oldest is forgotten past
    /// [`MAX_UNDO`]).
    pub fn remember(&mut self, state: &UiState) {
        self.earlier.push((state.serves.clone(), state.selected));
        if self.earlier.len() > MAX_UNDO {
            self.earlier.remove(0);
        }
    }

    /// Puts `state`'s serve list back as it was before the last change; false if there is
    /// none.
    pub fn undo(&mut self, state: &mut UiState) -> bool {
        match self.earlier.pop() {
            Some((serves, selected)) => {
                state.serves = serves;
                state.selected = selected.min(state.serves.len().saturating_sub(1));
                true
            }
            None => false,
        }
    }

    /// Whether there is nothing to undo.
    pub fn is_empty(&self) -> bool {
        self.earlier.is_empty()
    }
}
