//! The line call of a serve: which box, in / out / net, and the margin to the nearest line.
//!
//! Footprint model. A ball is in when its contact footprint touches the box, lines included
//! (ITF rules; Hawk-Eye calls the same way). The footprint is the mark the ball leaves while
//! it compresses and skids. SpinLab models the impact as a linear spring with a fixed contact
//! time τ = 4.5 ms (measured tennis-ball contact times on court are 4–5 ms), so the peak
//! compression is δ = |v_n|·τ/π and the contact patch radius is √(2Rδ − δ²), about 25 mm for
//! a first serve. The patch centre travels with the mean of the tangential speeds before and
//! after the bounce for τ, so the footprint is the union of growing and shrinking discs along
//! a line: SpinLab approximates it by the ellipse that spans its length along the heading and
//! has the patch radius across it (about 10–15 cm by 5 cm for a serve, as PHYSICS.md §5
//! describes). The margin is the signed distance in mm: for a ball that is in, how far the
//! footprint reaches past the outer edge of the nearest line (0 = just touching); for a ball
//! that is out, minus the gap between the footprint and the box.

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

use super::ball::Ball;
use super::court::{CourtRect, AD_BOX, DEUCE_BOX, NET_Y_M};
use super::trajectory::Bounce;
use super::vector::unit_or_zero;

/// Ball–court contact time assumed by the footprint model (s).
pub const CONTACT_TIME_S: f64 = 4.5e-3;

/// Which service box the serve must land in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum BoxSide {
    /// The receiver's deuce box, diagonal to a server right of the centre mark (x ≥ 0).
    Deuce,
    /// The receiver's ad box, diagonal to a server left of the centre mark.
    Ad,
}

impl BoxSide {
    /// The box a server standing at lateral position `x_m` serves into.
    pub fn for_server_x(x_m: f64) -> Self {
        if x_m >= 0.0 {
            BoxSide::Deuce
        } else {
            BoxSide::Ad
        }
    }

    /// The box's rectangle, to the outer edges of its lines.
    pub fn rect(self) -> CourtRect {
        match self {
            BoxSide::Deuce => DEUCE_BOX,
            BoxSide::Ad => AD_BOX,
        }
    }

    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            BoxSide::Deuce => "deuce",
            BoxSide::Ad => "ad",
        }
    }
}

/// In, out or net.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CallResult {
    /// The footprint touches the box.
    In,
    /// It lands outside the box, or never lands.
    Out,
    /// It hits the net or a post.
    Net,
}

impl CallResult {
    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            CallResult::In => "in",
            CallResult::Out => "out",
            CallResult::Net => "net",
        }
    }
}

/// Where an out serve missed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Miss {
    /// Beyond the service line.
    Long,
    /// Beyond the sideline or on the far side of the centre service line.
    Wide,
    /// Beyond the service line and wide.
    LongAndWide,
    /// It bounced before reaching the net.
    Short,
    /// It never landed (time cap).
    NoBounce,
}

/// The footprint ellipse on the court.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Footprint {
    /// Centre on the court (m).
    pub centre_m: DVec2,
    /// Unit heading of the long axis.
    pub heading: DVec2,
    /// Half length along the heading (m).
    pub half_length_m: f64,
    /// Half width across the heading (m).
    pub half_width_m: f64,
}

impl Footprint {
    /// The footprint of a bounce (see the module documentation for the model).
    pub fn of_bounce(bounce: &Bounce, ball: &Ball) -> Self {
        let r = ball.radius_m;
        let v_n = bounce.velocity_in_mps.z.abs();
        let delta_max = (v_n * CONTACT_TIME_S / std::f64::consts::PI).min(r);
        let radius_at = |delta: f64| (2.0 * r * delta - delta * delta).max(0.0).sqrt();
        let v_t_in = bounce.velocity_in_mps.truncate();
        let v_t_out = bounce.velocity_out_mps.truncate();
        let v_mean = 0.5 * (v_t_in + v_t_out);
        let heading3 = unit_or_zero(DVec3::new(v_mean.x, v_mean.y, 0.0));
        let heading = if heading3 == DVec3::ZERO {
            DVec2::Y
        } else {
            heading3.truncate()
        };
        let travel_m = v_mean.length() * CONTACT_TIME_S;
        // Extent of the union of discs along the heading, sampled over the contact.
        // sin(πf) on the sample grid by rotation, so a call costs two sines, not sixty-five.
        let (mut front, mut back) = (0.0_f64, 0.0_f64);
        const N: usize = 64;
        let (step_sin, step_cos) = (std::f64::consts::PI / N as f64).sin_cos();
        let (mut sin, mut cos) = (0.0_f64, 1.0_f64);
        for i in 0..=N {
            let centre = travel_m * (i as f64 / N as f64);
            let radius = radius_at(delta_max * sin.max(0.0));
            front = front.max(centre + radius);
            back = back.min(centre - radius);
            (sin, cos) = (
                sin * step_cos + cos * step_sin,
                cos * step_cos - sin * step_sin,
            );
        }
        let contact = bounce.position_m.truncate();
        Self {
            centre_m: contact + heading * 0.5 * (front + back),
            heading,
            half_length_m: 0.5 * (front - back),
            half_width_m: radius_at(delta_max),
        }
    }

    /// A point on the ellipse's boundary at parameter angle `theta`.
    fn boundary_point(&self, theta: f64) -> DVec2 {
        let across = DVec2::new(-self.heading.y, self.heading.x);
        self.centre_m
            + self.heading * self.half_length_m * theta.cos()
            + across * self.half_width_m * theta.sin()
    }

    /// How far the ellipse reaches from its centre along unit direction `n` (support).
    fn reach_along(&self, n: DVec2) -> f64 {
        let across = DVec2::new(-self.heading.y, self.heading.x);
        ((self.half_length_m * n.dot(self.heading)).powi(2)
            + (self.half_width_m * n.dot(across)).powi(2))
        .sqrt()
    }
}

/// The line call of a serve.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Call {
    /// The box it must land in.
    #[serde(rename = "box")]
    pub box_side: BoxSide,
    /// In, out or net.
    pub result: CallResult,
    /// Signed margin from the footprint to the nearest box line (mm; positive = in). `None`
    /// when the ball never landed.
    pub margin_mm: Option<f64>,
    /// Where an out serve missed.
    pub miss: Option<Miss>,
    /// The footprint of the first bounce.
    pub footprint: Option<Footprint>,
}

/// The call of a ball that hit the net.
pub fn call_net(box_side: BoxSide) -> Call {
    Call {
        box_side,
        result: CallResult::Net,
        margin_mm: None,
        miss: None,
        footprint: None,
    }
}

/// The call of a ball that never landed.
pub fn call_no_bounce(box_side: BoxSide) -> Call {
    Call {
        box_side,
        result: CallResult::Out,
        margin_mm: None,
        miss: Some(Miss::NoBounce),
        footprint: None,
    }
}

/// The call of a first bounce into `box_side`.
pub fn call_bounce(box_side: BoxSide, bounce: &Bounce, ball: &Ball) -> Call {
    let footprint = Footprint::of_bounce(bounce, ball);
    let rect = box_side.rect();
    let contact_y = bounce.position_m.y;
    if contact_y < NET_Y_M {
        return Call {
            box_side,
            result: CallResult::Out,
            margin_mm: Some(-(NET_Y_M - contact_y) * 1e3),
            miss: Some(Miss::Short),
            footprint: Some(footprint),
        };
    }
    // The three lines of the box: far service line, and the two sides (sideline and centre
    // service line). Per line, how far the footprint reaches past the line's outer edge.
    let edges = [
        (DVec2::new(0.0, -1.0), -rect.y_max_m, Miss::Long),
        (DVec2::new(1.0, 0.0), rect.x_min_m, Miss::Wide),
        (DVec2::new(-1.0, 0.0), -rect.x_max_m, Miss::Wide),
    ];
    let reach =
        |n: DVec2, offset: f64| n.dot(footprint.centre_m) + footprint.reach_along(n) - offset;
    let reaches: Vec<(f64, Miss)> = edges
        .iter()
        .map(|&(n, c, miss)| (reach(n, c), miss))
        .collect();
    let gap = gap_to_rect(&footprint, &rect);
    if gap <= 0.0 {
        let margin = reaches
            .iter()
            .map(|r| r.0)
            .fold(f64::INFINITY, f64::min)
            .max(0.0);
        Call {
            box_side,
            result: CallResult::In,
            margin_mm: Some(margin * 1e3),
            miss: None,
            footprint: Some(footprint),
        }
    } else {
        let long = reaches[0].0 < 0.0;
        let wide = reaches[1].0 < 0.0 || reaches[2].0 < 0.0;
        let miss = match (long, wide) {
            (true, true) => Miss::LongAndWide,
            (false, true) => Miss::Wide,
            _ => Miss::Long,
        };
        Call {
            box_side,
            result: CallResult::Out,
            margin_mm: Some(-gap * 1e3),
            miss: Some(miss),
            footprint: Some(footprint),
        }
    }
}

/// Gap between the footprint and the rectangle (m), 0 when they touch or overlap. Sampled
/// on 720 boundary points: the error is below a(1 − cos(π/720)) ≈ 0.001 mm.
fn gap_to_rect(footprint: &Footprint, rect: &CourtRect) -> f64 {
    let inside = |p: DVec2| {
        p.x >= rect.x_min_m && p.x <= rect.x_max_m && p.y >= rect.y_min_m && p.y <= rect.y_max_m
    };
    if inside(footprint.centre_m) {
        return 0.0;
    }
    let mut gap = f64::INFINITY;
    const N: usize = 720;
    for i in 0..N {
        let p = footprint.boundary_point(i as f64 * std::f64::consts::TAU / N as f64);
        let dx = (rect.x_min_m - p.x).max(0.0).max(p.x - rect.x_max_m);
        let dy = (rect.y_min_m - p.y).max(0.0).max(p.y - rect.y_max_m);
        gap = gap.min((dx * dx + dy * dy).sqrt());
        if gap == 0.0 {
            break;
        }
    }
    gap
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::trajectory::BounceRegime;

    fn bounce_at(x: f64, y: f64) -> Bounce {
        Bounce {
            t_s: 0.4,
            position_m: DVec3::new(x, y, 0.0335),
            velocity_in_mps: DVec3::new(0.0, 30.0, -8.0),
            velocity_out_mps: DVec3::new(0.0, 20.0, 6.5),
            spin_in_rad_s: DVec3::ZERO,
            spin_out_rad_s: DVec3::ZERO,
            regime: BounceRegime::Slide,
        }
    }

    #[test]
    fn footprint_of_a_serve_is_about_ten_centimetres_long() {
        let f = Footprint::of_bounce(&bounce_at(-1.0, 16.0), &Ball::default());
        // δ = 8·4.5e-3/π = 11.5 mm, radius √(2·33.5·11.5 − 11.5²) = 25.4 mm; travel 25·4.5e-3.
        assert!((f.half_width_m - 0.0254).abs() < 0.001, "{f:?}");
        assert!(
            f.half_length_m * 2.0 > 0.10 && f.half_length_m * 2.0 < 0.20,
            "{f:?}"
        );
    }

    #[test]
    fn a_ball_touching_the_service_line_is_in_and_one_beyond_is_out() {
        let ball = Ball::default();
        let f = Footprint::of_bounce(&bounce_at(-1.0, 16.0), &ball);
        // Place the footprint's back edge exactly on the outer edge of the service line.
        let offset = f.centre_m.y - 16.0;
        let y_touch = DEUCE_BOX.y_max_m - offset + f.half_length_m;
        let touching = call_bounce(BoxSide::Deuce, &bounce_at(-1.0, y_touch - 0.001), &ball);
        assert_eq!(touching.result, CallResult::In);
        assert!(
            (touching.margin_mm.unwrap() - 1.0).abs() < 0.01,
            "{touching:?}"
        );
        let out = call_bounce(BoxSide::Deuce, &bounce_at(-1.0, y_touch + 0.004), &ball);
        assert_eq!(out.result, CallResult::Out);
        assert_eq!(out.miss, Some(Miss::Long));
        assert!((out.margin_mm.unwrap() + 4.0).abs() < 0.01, "{out:?}");
    }

    #[test]
    fn the_centre_service_line_belongs_to_both_boxes() {
        let ball = Ball::default();
        // Centre of the ball 2 cm on the ad side of the centre: the footprint still touches
        // the deuce box's half of the 5 cm centre line.
        let call = call_bounce(BoxSide::Deuce, &bounce_at(0.02, 16.0), &ball);
        assert_eq!(call.result, CallResult::In, "{call:?}");
        let wide = call_bounce(BoxSide::Deuce, &bounce_at(0.2, 16.0), &ball);
        assert_eq!(
            (wide.result, wide.miss),
            (CallResult::Out, Some(Miss::Wide))
        );
    }
}
