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
//! has the patch radius across it (about 10–15 cm by 5 cm for a serve, as docs/physics.md §6
//! describes). The margin is the signed distance in mm: for a ball that is in, how far the
//! footprint reaches past the outer edge of the nearest line (0 = just touching); for a ball
//! that is out, minus the gap between the footprint and the box.

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

use super::ball::Ball;
use super::bounce::Bounce;
use super::court::{CourtRect, AD_BOX, DEUCE_BOX, NET_Y_M};
use super::vector::unit_or_zero;

/// Ball–court contact time assumed by the footprint model (s).
pub const CONTACT_TIME_S: f64 = 4.5e-3;

/// Which service box the serve must land in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[derive(strum::IntoStaticStr, strum::EnumString, strum::VariantNames)]
#[strum(serialize_all = "lowercase")]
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
        self.into()
    }
}

/// In, out or net.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[derive(strum::IntoStaticStr, strum::EnumString, strum::VariantNames)]
#[strum(serialize_all = "lowercase")]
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
        self.into()
    }
}

/// The line a call's margin is measured to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CallLine {
    /// The service line, the box's far end.
    ServiceLine,
    /// The centre service line, between the two boxes.
    CentreLine,
    /// The singles sideline.
    Sideline,
    /// The net: a ball that bounced short of it.
    Net,
}

impl CallLine {
    /// In words, for readouts ("service line").
    pub fn words(self) -> &'static str {
        match self {
            CallLine::ServiceLine => "service line",
            CallLine::CentreLine => "centre line",
            CallLine::Sideline => "sideline",
            CallLine::Net => "net",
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

impl Miss {
    /// In words, for readouts ("long and wide", "short of the net").
    pub fn words(self) -> &'static str {
        match self {
            Miss::Long => "long",
            Miss::Wide => "wide",
            Miss::LongAndWide => "long and wide",
            Miss::Short => "short of the net",
            Miss::NoBounce => "no bounce",
        }
    }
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
    #[cfg(test)]
    fn boundary_point(&self, theta: f64) -> DVec2 {
        let across = DVec2::new(-self.heading.y, self.heading.x);
        self.centre_m
            + self.heading * self.half_length_m * theta.cos()
            + across * self.half_width_m * theta.sin()
    }

    /// The point of the ellipse farthest along unit direction `n`, relative to its centre.
    fn support_point(&self, n: DVec2) -> DVec2 {
        let across = DVec2::new(-self.heading.y, self.heading.x);
        let (a, b) = (self.half_length_m, self.half_width_m);
        let (nh, nu) = (n.dot(self.heading), n.dot(across));
        let norm = (a * a * nh * nh + b * b * nu * nu).sqrt().max(1e-300);
        (self.heading * (a * a * nh) + across * (b * b * nu)) / norm
    }

    /// Distance from a point outside the ellipse to the ellipse (Eberly's method: the
    /// nearest point's parameter is the root of a monotone function, found by bisection).
    fn distance_to_point(&self, p: DVec2) -> f64 {
        let across = DVec2::new(-self.heading.y, self.heading.x);
        let d = p - self.centre_m;
        // Major axis first; by symmetry, work in the first quadrant.
        let (mut e0, mut e1) = (self.half_length_m, self.half_width_m);
        let (mut y0, mut y1) = (d.dot(self.heading).abs(), d.dot(across).abs());
        if e0 < e1 {
            std::mem::swap(&mut e0, &mut e1);
            std::mem::swap(&mut y0, &mut y1);
        }
        if e1 <= 0.0 {
            // A segment along the major axis.
            let dx = (y0 - e0).max(0.0);
            return (dx * dx + y1 * y1).sqrt();
        }
        if y1 > 0.0 {
            if y0 > 0.0 {
                let f = |t: f64| {
                    let r0 = e0 * y0 / (t + e0 * e0);
                    let r1 = e1 * y1 / (t + e1 * e1);
                    r0 * r0 + r1 * r1 - 1.0
                };
                let mut lo = -e1 * e1 + e1 * y1;
                let mut hi = -e1 * e1 + (e0 * e0 * y0 * y0 + e1 * e1 * y1 * y1).sqrt();
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if mid <= lo || mid >= hi {
                        break;
                    }
                    if f(mid) > 0.0 {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                let t = 0.5 * (lo + hi);
                let x0 = e0 * e0 * y0 / (t + e0 * e0);
                let x1 = e1 * e1 * y1 / (t + e1 * e1);
                return ((x0 - y0).powi(2) + (x1 - y1).powi(2)).sqrt();
            }
            return (y1 - e1).abs();
        }
        if y0 < (e0 * e0 - e1 * e1) / e0 {
            let x0 = e0 * e0 * y0 / (e0 * e0 - e1 * e1);
            let x1 = e1 * (1.0 - (x0 / e0).powi(2)).max(0.0).sqrt();
            return ((x0 - y0).powi(2) + x1 * x1).sqrt();
        }
        (y0 - e0).abs()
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
    /// The line `margin_mm` is measured to: the nearest for a ball in, the one it is farthest
    /// beyond for a ball out (the service line for one long and wide).
    #[serde(default)]
    pub line: Option<CallLine>,
    /// Signed margin from the footprint to the service line alone (mm; positive = short of
    /// its outer edge): how deep the serve went, whichever line is nearer.
    #[serde(default)]
    pub service_line_mm: Option<f64>,
}

/// The call of a ball that hit the net.
pub fn call_net(box_side: BoxSide) -> Call {
    Call {
        box_side,
        result: CallResult::Net,
        margin_mm: None,
        miss: None,
        footprint: None,
        line: None,
        service_line_mm: None,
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
        line: None,
        service_line_mm: None,
    }
}

/// The call of a first bounce into `box_side`.
pub fn call_bounce(box_side: BoxSide, bounce: &Bounce, ball: &Ball) -> Call {
    let footprint = Footprint::of_bounce(bounce, ball);
    let rect = box_side.rect();
    let contact_y = bounce.position_m.y;
    // The three lines of the box: far service line, and the two sides (the sideline, and the
    // centre service line at x = 0). Per line, how far the footprint reaches past the line's
    // outer edge (negative: beyond it).
    let side_line = |x_m: f64| {
        if x_m.abs() < rect.x_max_m.abs().min(rect.x_min_m.abs()) + 1e-9 {
            CallLine::CentreLine
        } else {
            CallLine::Sideline
        }
    };
    let edges = [
        (
            DVec2::new(0.0, -1.0),
            -rect.y_max_m,
            Miss::Long,
            CallLine::ServiceLine,
        ),
        (
            DVec2::new(1.0, 0.0),
            rect.x_min_m,
            Miss::Wide,
            side_line(rect.x_min_m),
        ),
        (
            DVec2::new(-1.0, 0.0),
            -rect.x_max_m,
            Miss::Wide,
            side_line(rect.x_max_m),
        ),
    ];
    let reach =
        |n: DVec2, offset: f64| n.dot(footprint.centre_m) + footprint.reach_along(n) - offset;
    let reaches: Vec<(f64, Miss, CallLine)> = edges
        .iter()
        .map(|&(n, c, miss, line)| (reach(n, c), miss, line))
        .collect();
    let service_line_mm = Some(reaches[0].0 * 1e3);
    if contact_y < NET_Y_M {
        return Call {
            box_side,
            result: CallResult::Out,
            margin_mm: Some(-(NET_Y_M - contact_y) * 1e3),
            miss: Some(Miss::Short),
            footprint: Some(footprint),
            line: Some(CallLine::Net),
            service_line_mm,
        };
    }
    let gap = gap_to_rect(&footprint, &rect);
    // The nearest line for a ball in; for one out, the line it is farthest beyond (the
    // smallest reach either way).
    let nearest = || {
        reaches
            .iter()
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map(|r| (r.0, r.2))
    };
    if gap <= 0.0 {
        let (margin, line) = nearest().map_or((0.0, None), |(m, l)| (m, Some(l)));
        Call {
            box_side,
            result: CallResult::In,
            margin_mm: Some(margin.max(0.0) * 1e3),
            miss: None,
            footprint: Some(footprint),
            line,
            service_line_mm,
        }
    } else {
        let long = reaches[0].0 < 0.0;
        let wide = reaches[1].0 < 0.0 || reaches[2].0 < 0.0;
        let miss = match (long, wide) {
            (true, true) => Miss::LongAndWide,
            (false, true) => Miss::Wide,
            _ => Miss::Long,
        };
        let line = if long {
            Some(CallLine::ServiceLine)
        } else {
            nearest().map(|(_, l)| l)
        };
        Call {
            box_side,
            result: CallResult::Out,
            margin_mm: Some(-gap * 1e3),
            miss: Some(miss),
            footprint: Some(footprint),
            line,
            service_line_mm,
        }
    }
}

/// Gap between the footprint and the rectangle (m), 0 when they touch or overlap.
///
/// Exact. Touching: the affine map that takes the ellipse to the unit disc takes the
/// rectangle to a parallelogram, and they touch when the parallelogram comes within 1 of the
/// disc's centre. Apart, the nearest points are a rectangle corner and its nearest ellipse
/// point, or a point inside an edge facing the ellipse point whose normal is the edge's: the
/// gap is the smallest of those candidates.
fn gap_to_rect(footprint: &Footprint, rect: &CourtRect) -> f64 {
    let inside = |p: DVec2| {
        p.x >= rect.x_min_m && p.x <= rect.x_max_m && p.y >= rect.y_min_m && p.y <= rect.y_max_m
    };
    if inside(footprint.centre_m) || touches(footprint, rect) {
        return 0.0;
    }
    let mut gap = f64::INFINITY;
    // Edges: outward normal, the line's offset along it, and the span along the edge.
    let edges = [
        (DVec2::X, rect.x_max_m, (rect.y_min_m, rect.y_max_m)),
        (DVec2::NEG_X, -rect.x_min_m, (rect.y_min_m, rect.y_max_m)),
        (DVec2::Y, rect.y_max_m, (rect.x_min_m, rect.x_max_m)),
        (DVec2::NEG_Y, -rect.y_min_m, (rect.x_min_m, rect.x_max_m)),
    ];
    for (m, offset, (lo, hi)) in edges {
        let nearest = footprint.centre_m - footprint.support_point(m);
        let along = if m.x != 0.0 { nearest.y } else { nearest.x };
        let distance = m.dot(nearest) - offset;
        if distance > 0.0 && (lo..=hi).contains(&along) {
            gap = gap.min(distance);
        }
    }
    // Corners, skipping those that cannot come nearer than the gap found: no point of the
    // ellipse is nearer to a corner than its distance to the centre less the half length.
    for corner in [
        DVec2::new(rect.x_min_m, rect.y_min_m),
        DVec2::new(rect.x_max_m, rect.y_min_m),
        DVec2::new(rect.x_max_m, rect.y_max_m),
        DVec2::new(rect.x_min_m, rect.y_max_m),
    ] {
        let reach = footprint.half_length_m.max(footprint.half_width_m);
        if (corner - footprint.centre_m).length() - reach < gap {
            gap = gap.min(footprint.distance_to_point(corner));
        }
    }
    gap
}

/// Whether the footprint ellipse touches or overlaps the rectangle (exact, see
/// [`gap_to_rect`]).
fn touches(footprint: &Footprint, rect: &CourtRect) -> bool {
    let across = DVec2::new(-footprint.heading.y, footprint.heading.x);
    let to_disc = |p: DVec2| {
        let d = p - footprint.centre_m;
        DVec2::new(
            d.dot(footprint.heading) / footprint.half_length_m.max(1e-12),
            d.dot(across) / footprint.half_width_m.max(1e-12),
        )
    };
    let corners = [
        to_disc(DVec2::new(rect.x_min_m, rect.y_min_m)),
        to_disc(DVec2::new(rect.x_max_m, rect.y_min_m)),
        to_disc(DVec2::new(rect.x_max_m, rect.y_max_m)),
        to_disc(DVec2::new(rect.x_min_m, rect.y_max_m)),
    ];
    (0..4).any(|i| {
        let (p, q) = (corners[i], corners[(i + 1) % 4]);
        let edge = q - p;
        let t = (-p.dot(edge) / edge.length_squared().max(1e-300)).clamp(0.0, 1.0);
        (p + edge * t).length_squared() <= 1.0
    })
}

#[cfg(test)]
mod tests;
