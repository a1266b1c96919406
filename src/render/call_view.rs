//! The call close-up, as Hawk-Eye shows a line call: the camera flies down to a serve's first
//! bounce and frames its footprint (drawn at true size, `marks.rs`) against the edge of the
//! box line it is nearest, from a little above and behind, so the gap or the overlap between
//! the mark and the line reads at a glance.

use glam::{DVec2, Vec3};

use super::camera::Camera;
use crate::physics::{CallResult, Trajectory};

/// What the close-up frames: a footprint and the nearest line's edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CallFocus {
    /// The footprint's centre on the court (m).
    pub footprint_m: Vec3,
    /// The point of the nearest box line's outer edge nearest the footprint (m).
    pub line_edge_m: Vec3,
    /// In or out (a net ball has no close-up).
    pub result: CallResult,
    /// Its margin (mm; positive in).
    pub margin_mm: f64,
    /// The bounce's time (s since contact): when the ball rests on the mark.
    pub bounce_t_s: f64,
}

impl CallFocus {
    /// The close-up of `trajectory`'s first bounce; `None` for a ball that never landed.
    pub fn of(trajectory: &Trajectory) -> Option<Self> {
        let call = &trajectory.call;
        let footprint = call.footprint?;
        let bounce = trajectory.first_bounce()?;
        let margin_mm = call.margin_mm?;
        let rect = call.box_side.rect();
        let c = footprint.centre_m;
        // The box's three lines (its outer edges): the service line and the two sides.
        let edges = [
            (rect.y_max_m - c.y, DVec2::new(c.x, rect.y_max_m)),
            (c.x - rect.x_min_m, DVec2::new(rect.x_min_m, c.y)),
            (rect.x_max_m - c.x, DVec2::new(rect.x_max_m, c.y)),
        ];
        let (_, edge) = edges
            .into_iter()
            .min_by(|a, b| a.0.abs().total_cmp(&b.0.abs()))?;
        Some(Self {
            footprint_m: c.as_vec2().extend(0.0),
            line_edge_m: edge.as_vec2().extend(0.0),
            result: call.result,
            margin_mm,
            bounce_t_s: bounce.t_s,
        })
    }

    /// The close-up's camera for a picture of `size_px`: above and a little behind the
    /// mark (toward the server), looking down at the midpoint of the mark and the line's edge,
    /// near enough that the true-size footprint is large, far enough that both are in view.
    pub fn camera(&self, size_px: [u32; 2]) -> Camera {
        let target = (self.footprint_m + self.line_edge_m) * 0.5;
        // The span to show: the mark (a ball's width or two) and the gap or overlap.
        let span_m = (self.footprint_m - self.line_edge_m).length() + 0.35;
        let aspect = size_px[0].max(1) as f32 / size_px[1].max(1) as f32;
        let fov_y_rad = 30f32.to_radians();
        // Far enough that the span fits the picture's narrower side with room to spare.
        let half_view = (fov_y_rad * 0.5).tan() * aspect.min(1.0);
        let distance_m = (span_m * 0.75 / half_view).max(0.9);
        let direction = Vec3::new(0.0, -0.45, 1.0).normalize();
        Camera {
            eye_m: target + direction * distance_m,
            target_m: target,
            up: Vec3::Z,
            fov_y_rad,
            near_m: 0.05,
            far_m: 200.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_close_up_of_the_flat_serve_frames_its_mark_and_the_nearest_line() {
        let serve = crate::serve_file::presets::serve("flat").unwrap();
        let t = crate::physics::simulate(&serve.spec, &serve.model).unwrap();
        let focus = CallFocus::of(&t).unwrap();
        assert_eq!(focus.result, CallResult::In);
        // The flat serve lands 404 mm inside its box (README), nearest the service line or
        // the centre line: the edge lies within 0.5 m of the mark, on one of the box's lines.
        let gap = (focus.footprint_m - focus.line_edge_m).length();
        assert!(gap < 0.5, "{gap}");
        let camera = focus.camera([1280, 720]);
        let size = [1280, 720];
        let mark = camera.pixel_of(focus.footprint_m, size).unwrap();
        let edge = camera.pixel_of(focus.line_edge_m, size).unwrap();
        for p in [mark, edge] {
            assert!(p.x > 0.0 && p.x < 1280.0 && p.y > 0.0 && p.y < 720.0, "{p}");
        }
        // Close: the 6.7 cm ball spans tens of pixels.
        let ball_edge = camera
            .pixel_of(focus.footprint_m + Vec3::new(0.0335, 0.0, 0.0), size)
            .unwrap();
        assert!(
            (ball_edge - mark).length() > 15.0,
            "{}",
            (ball_edge - mark).length()
        );
    }
}
