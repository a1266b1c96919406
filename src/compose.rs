//! How a picture of several serves is composed: which serves each pane shows and whose court
//! each pane draws. One rule for the window's frames, its screenshots (with or without the
//! panels) and `spinlab snapshot`; each caller passes its own policy (the window: its
//! visible serves and its selection; the command line: every serve, no selection).

use crate::render::layout::{Layout, MAX_SPLIT_PANES};

/// The serves (indices into the caller's list) each pane shows: one pane with every serve in
/// `shown`, or in split one pane per serve, the first [`MAX_SPLIT_PANES`], the last of them
/// given to `selected` when it is shown and later in the list (the serve being edited is
/// always on screen). A split of nothing is one empty pane.
pub fn pane_groups(layout: Layout, shown: &[usize], selected: Option<usize>) -> Vec<Vec<usize>> {
    match layout {
        Layout::Overlay => vec![shown.to_vec()],
        Layout::Split if shown.is_empty() => vec![Vec::new()],
        Layout::Split => {
            let mut panes: Vec<usize> = shown.iter().copied().take(MAX_SPLIT_PANES).collect();
            if let Some(selected) = selected.filter(|s| shown.contains(s)) {
                if !panes.contains(&selected) {
                    if let Some(last) = panes.last_mut() {
                        *last = selected;
                    }
                }
            }
            panes.into_iter().map(|i| vec![i]).collect()
        }
    }
}

/// The serve whose court a pane showing `group` draws: `selected` when the pane shows it,
/// else the pane's first serve (one court per pane; the scene and the legend's note on whose
/// court it is both ask here).
pub fn court_serve(group: &[usize], selected: Option<usize>) -> Option<usize> {
    match selected {
        Some(s) if group.contains(&s) => Some(s),
        _ => group.first().copied(),
    }
}

/// A pane draws one court, `court`'s: where the serves of `group` are on courts that look
/// different (`look`), the legend's line saying whose court it is (`surface`, `owner`'s).
/// The window's legends and the snapshot's both say it this way.
pub fn court_note<L: PartialEq>(
    group: &[usize],
    court: usize,
    look: impl Fn(usize) -> L,
    surface: &str,
    owner: &str,
) -> Option<String> {
    let drawn = look(court);
    group
        .iter()
        .any(|&i| look(i) != drawn)
        .then(|| format!("court drawn: {surface}, {owner}'s (each serve bounces on its own)"))
}

/// The call as a line-calling replay writes it ("IN", "OUT", "NET") and its colour (sRGB):
/// green in, vermillion out or net (the Hawk-Eye convention, with the Okabe–Ito colours, so
/// colour-blind viewers tell them apart). One rule for the window and the pictures.
pub fn verdict(result: crate::physics::CallResult) -> (&'static str, [u8; 3]) {
    use crate::physics::CallResult;
    match result {
        CallResult::In => ("IN", [0x00, 0x9E, 0x73]),
        CallResult::Out => ("OUT", [0xD5, 0x5E, 0x00]),
        CallResult::Net => ("NET", [0xD5, 0x5E, 0x00]),
    }
}

/// A call with its margin as a replay graphic writes it: "IN +37 mm", "OUT -3.19 m"
/// ([`crate::lengths::LengthUnits::margin`]).
pub fn verdict_line(
    result: crate::physics::CallResult,
    margin_mm: f64,
    lengths: crate::lengths::LengthUnits,
) -> String {
    format!("{} {}", verdict(result).0, lengths.margin(margin_mm))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pane_draws_the_selected_serves_court_when_it_shows_it() {
        assert_eq!(court_serve(&[0, 1, 2], Some(1)), Some(1));
        assert_eq!(court_serve(&[0, 2], Some(1)), Some(0));
        assert_eq!(court_serve(&[3, 2], None), Some(3));
        assert_eq!(court_serve(&[], Some(1)), None);
    }

    #[test]
    fn split_panes_keep_the_selected_serve_on_screen() {
        let shown: Vec<usize> = (0..6).collect();
        assert_eq!(
            pane_groups(Layout::Split, &shown, Some(5)),
            vec![vec![0], vec![1], vec![2], vec![5]]
        );
        assert_eq!(
            pane_groups(Layout::Split, &shown, None),
            vec![vec![0], vec![1], vec![2], vec![3]]
        );
        assert_eq!(
            pane_groups(Layout::Split, &[], None),
            vec![Vec::<usize>::new()]
        );
        assert_eq!(
            pane_groups(Layout::Overlay, &[1, 4], Some(4)),
            vec![vec![1, 4]]
        );
    }
}
