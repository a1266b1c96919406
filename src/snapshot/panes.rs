//! A picture's panes: which serves each shows and whose court it draws (planned by
//! [`crate::compose`]), and what a pane's legend says of its court and must not cover.

use crate::render::ball::ball_states;
use crate::render::{Camera, Layout, Scene, SurfaceLook, MAX_SPLIT_PANES};

use super::{SimulatedServe, SnapshotError};

/// Where a pane's balls are drawn ([`ball_states`]) and where they bounced by the scene's
/// time, in the picture's pixels: what its legend must not cover.
pub(super) fn keep_clear_px(
    scene: &Scene<'_>,
    rect_px: [u32; 4],
    camera: &Camera,
) -> Vec<[f32; 2]> {
    let [x, y, w, h] = rect_px;
    let balls = ball_states(scene).into_iter().map(|(s, _)| s.position_m);
    let bounces = scene.serves.iter().flat_map(|serve| {
        serve
            .trajectory
            .bounces
            .iter()
            .filter(|b| scene.time_s.is_none_or(|t| b.t_s <= t))
            .map(|b| b.position_m)
    });
    balls
        .chain(bounces)
        .filter_map(|p| camera.pixel_of(p.as_vec3(), [w, h]))
        .map(|px| [px.x + x as f32, px.y + y as f32])
        .collect()
}

/// The legend's line on whose court a pane draws ([`crate::compose::court_note`]).
pub(super) fn court_note(serves: &[SimulatedServe], plan: &PanePlan) -> Option<String> {
    let court = plan.court_serve?;
    let owner = serves.get(court)?;
    let look = |i: usize| serves.get(i).map(|s| SurfaceLook::of_preset(s.court));
    crate::compose::court_note(&plan.serves, court, look, owner.court.name(), &owner.name)
}

/// One pane of a picture: the serves it shows and whose court it draws (indices into the
/// picture's serves, as [`crate::compose`] plans them), and its camera.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PanePlan {
    /// The serves it shows.
    pub serves: Vec<usize>,
    /// Whose court it draws (`None`: a hard court).
    pub court_serve: Option<usize>,
    /// Its camera; `None`: the options' view, framed to every serve of the picture.
    pub camera: Option<Camera>,
}

impl PanePlan {
    /// The serve the pane is about (its close-up, its server): the one whose court it draws,
    /// else its first.
    pub fn main_serve(&self) -> Option<usize> {
        self.court_serve.or(self.serves.first().copied())
    }
}

/// The panes `spinlab snapshot` draws `count` serves in under `layout`: every serve shown,
/// none selected (each pane draws its first serve's court).
pub fn plan_panes(count: usize, layout: Layout) -> Result<Vec<PanePlan>, SnapshotError> {
    if layout == Layout::Split && count > MAX_SPLIT_PANES {
        return Err(SnapshotError::Serve(format!(
            "--split: {count} serves; a split view shows 1 to {MAX_SPLIT_PANES} (hide some with \
             visible = false)"
        )));
    }
    let all: Vec<usize> = (0..count).collect();
    Ok(crate::compose::pane_groups(layout, &all, None)
        .into_iter()
        .map(|serves| PanePlan {
            court_serve: crate::compose::court_serve(&serves, None),
            serves,
            camera: None,
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::snapshot::simulate_serves;

    fn on(court: &str, name: &str) -> SimulatedServe {
        let mut serve = crate::serve_file::presets::serve("kick").expect("shipped preset");
        serve.court = court.parse().expect("a preset's name");
        serve.name = name.into();
        simulate_serves(&[serve])
            .expect("serve simulates")
            .remove(0)
    }

    /// The panes `spinlab snapshot` draws: every serve, none selected, so each pane's
    /// first serve owns its court.
    fn note(serves: &[SimulatedServe], group: &[usize]) -> Option<String> {
        let plan = PanePlan {
            serves: group.to_vec(),
            court_serve: crate::compose::court_serve(group, None),
            camera: None,
        };
        court_note(serves, &plan)
    }

    #[test]
    fn a_legend_says_whose_court_is_drawn_only_where_the_courts_look_different() {
        let serves = [
            on("clay", "kick"),
            on("grass", "flat"),
            on("itf-lab", "lab"),
        ];
        assert_eq!(
            note(&serves, &[0, 1]).as_deref(),
            Some("court drawn: clay, kick's (each serve bounces on its own)")
        );
        // The pane's first serve owns the court.
        assert_eq!(
            note(&serves, &[1, 0]).as_deref(),
            Some("court drawn: grass, flat's (each serve bounces on its own)")
        );
        // One serve, or courts that look alike (itf-lab is drawn as hard): no line.
        assert_eq!(note(&serves, &[0]), None);
        let hard_and_lab = [on("hard", "flat"), on("itf-lab", "lab")];
        assert_eq!(note(&hard_and_lab, &[0, 1]), None);
    }

    #[test]
    fn the_command_line_refuses_more_split_panes_than_fit_and_plans_one_per_serve() {
        assert!(plan_panes(MAX_SPLIT_PANES + 1, Layout::Split).is_err());
        let plans = plan_panes(3, Layout::Split).unwrap();
        assert_eq!(plans.len(), 3);
        assert_eq!(plans[2].serves, vec![2]);
        assert_eq!(plans[2].court_serve, Some(2));
        let overlay = plan_panes(3, Layout::Overlay).unwrap();
        assert_eq!(overlay.len(), 1);
        assert_eq!(overlay[0].court_serve, Some(0));
    }
}
