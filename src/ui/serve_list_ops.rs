//! What the window does with a serve list as a whole: Undo, and Load (read off the UI
//! thread, [`super::set_loading`]).

use super::{set_loading, ServeEdit, SpinLabUi};

impl SpinLabUi {
    /// Takes back the last edit of the serve list; false if there is none.
    pub fn undo_last(&mut self) -> bool {
        self.undo.undo(&mut self.state).is_some()
    }

    /// Starts loading the serve set in `path` (read on a thread of its own; see
    /// [`set_loading`]): its serves replace the list when it comes, with a notice.
    pub fn start_load(&mut self, path: std::path::PathBuf) {
        self.notice
            .say(format!("loading {} …", crate::user_folder::shown(&path)));
        self.loading = Some(set_loading::PendingLoad::start(path));
        self.finish_load();
    }

    /// Takes a Load's serves if they have come: the list is replaced (Undo brings the old one
    /// back) or, on any error, kept as it was; the notice says which.
    pub fn finish_load(&mut self) {
        let Some(pending) = &mut self.loading else {
            return;
        };
        let loaded = match pending.look() {
            // Still reading (an import counts its fits in the list's progress bar).
            set_loading::LoadState::Reading => return,
            set_loading::LoadState::Done(loaded) => loaded,
        };
        let path = pending.path().to_path_buf();
        self.loading = None;
        let said = match loaded.and_then(|l| Ok((self.take_set(&path, &l.set)?, l.note))) {
            Ok((n, None)) => Ok(format!("loaded {n} serves from {}", path.display())),
            Ok((n, Some(note))) => Ok(format!("loaded {n} serves from {}; {note}", path.display())),
            Err(e) => Err(format!("not loaded, the list is unchanged: {e}")),
        };
        self.notice.report(said);
    }

    /// Replaces the list by `set`, read from `path`; on any error the list is kept as it was
    /// and the error (file, line, field) is returned. Undo brings the old list back.
    fn take_set(
        &mut self,
        path: &std::path::Path,
        set: &crate::serve_set::ServeSet,
    ) -> Result<usize, String> {
        let serves: Vec<ServeEdit> = set
            .serves
            .iter()
            .map(ServeEdit::from_set_serve)
            .collect::<Result<_, _>>()
            .map_err(|e| format!("{}: {e}", path.display()))?;
        self.undo
            .name_next(format!("the Load of {}", path.display()));
        let count = serves.len();
        self.state.serves = serves;
        self.state.selected = 0;
        Ok(count)
    }
}
