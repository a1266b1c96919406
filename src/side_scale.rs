//! The side view's reading aids, painted with egui over a pane, the same in the window and in
//! `spinlab snapshot --view side`: a height scale in metres standing just before the net, as
//! far from the camera as the serves cross it, and each serve's net crossing marked with its
//! clearance, so that the first
//! thing a coach reads from the side (how far over the net) reads at a glance.

use egui::{Align2, Color32, FontId, Pos2, Stroke};
use glam::Vec3;

use crate::physics::court::{net_cord_height_m, NET_Y_M};
use crate::physics::Trajectory;

/// The scale's height (m): above any serve's net crossing.
pub const SCALE_TOP_M: f32 = 3.0;
/// How far before the net the scale stands (m), clear of the net and the paths over it.
pub const SCALE_BEFORE_NET_M: f32 = 1.5;
/// A labelled tick every this many metres, a short one every fifth of it.
pub const SCALE_STEP_M: f32 = 0.5;

/// One serve's net crossing as the side view marks it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CrossingMark {
    /// Where the ball's centre crossed the net plane (m).
    pub centre_m: Vec3,
    /// The cord's height under it (m).
    pub cord_m: f32,
    /// The bottom of the ball above the cord (m).
    pub clearance_m: f32,
    /// The serve's colour (sRGB 0xRRGGBB).
    pub colour_srgb: u32,
}

impl CrossingMark {
    /// The mark of a serve that crossed the net between the posts before bouncing.
    pub fn of(trajectory: &Trajectory, colour_srgb: u32) -> Option<Self> {
        let net = trajectory.serve_net()?;
        let clearance_m = net.clearance_m? as f32;
        Some(Self {
            centre_m: Vec3::new(net.x_m as f32, NET_Y_M as f32, net.z_m as f32),
            cord_m: net_cord_height_m(net.x_m)? as f32,
            clearance_m,
            colour_srgb,
        })
    }
}

/// Paints the height scale and the net crossings through `to_screen` (world to the painter's
/// points). The scale stands as far from the camera as the crossings (at their mean x, the
/// middle of the net without any), a little before the net, so that in perspective its
/// metres are the crossings' metres. Its clearance labels keep clear of `taken` (what the
/// picture has placed already: legend, balls, marks), and the scale and those labels are
/// added to it, so that labels placed later keep clear of them too.
pub fn paint(
    painter: &egui::Painter,
    to_screen: &dyn Fn(Vec3) -> Option<Pos2>,
    crossings: &[CrossingMark],
    taken: &mut Vec<egui::Rect>,
    lengths: crate::lengths::LengthUnits,
) {
    let scale_x = if crossings.is_empty() {
        0.0
    } else {
        crossings.iter().map(|c| c.centre_m.x).sum::<f32>() / crossings.len() as f32
    };
    let scale_y = NET_Y_M as f32 - SCALE_BEFORE_NET_M;
    let at = |z: f32| to_screen(Vec3::new(scale_x, scale_y, z));
    let ink = Color32::from_rgb(0xF0, 0xE4, 0x42);
    let shadow = Stroke::new(4.0, Color32::from_black_alpha(150));
    let (Some(foot), Some(top)) = (at(0.0), at(SCALE_TOP_M)) else {
        return;
    };
    painter.line_segment([foot, top], shadow);
    painter.line_segment([foot, top], Stroke::new(2.0, ink));

    // Major ticks every SCALE_STEP_M with five minor steps, or with feet every foot and a
    // minor tick every 3 inches.
    let (step_m, minors) = match lengths {
        crate::lengths::LengthUnits::Metric => (SCALE_STEP_M, 5),
        crate::lengths::LengthUnits::Imperial => (0.3048, 4),
    };
    let steps = (SCALE_TOP_M / step_m * minors as f32).floor() as i32;
    // Labels at every major tick while they are 14 points apart; fewer when the scale is
    // small on screen (a far camera), so they never run into each other.
    let major_pt = (foot.y - top.y).abs() * step_m / SCALE_TOP_M;
    let label_every = (1..=6).find(|k| *k as f32 * major_pt >= 14.0).unwrap_or(6);
    for i in 0..=steps {
        let z = i as f32 * step_m / minors as f32;
        let Some(p) = at(z) else { continue };
        let major = i % minors == 0;
        let length = if major { 10.0 } else { 5.0 };
        if major || major_pt >= 20.0 {
            painter.line_segment(
                [p, p - egui::vec2(length, 0.0)],
                Stroke::new(if major { 2.0 } else { 1.0 }, ink),
            );
        }
        if major && i > 0 && (i / minors) % label_every == 0 {
            let label = match lengths {
                crate::lengths::LengthUnits::Metric => format!("{z:.1} m"),
                crate::lengths::LengthUnits::Imperial => format!("{} ft", i / minors),
            };
            painter.text(
                p - egui::vec2(13.0, 0.0),
                Align2::RIGHT_CENTER,
                label,
                FontId::proportional(12.0),
                ink,
            );
        }
    }
    // Each clearance's label clear of what is placed (two serves cross close together).
    for mark in crossings {
        let cord = Vec3::new(mark.centre_m.x, mark.centre_m.y, mark.cord_m);
        let (Some(from), Some(to)) = (to_screen(cord), to_screen(mark.centre_m)) else {
            continue;
        };
        let [r, g, b] = crate::render::palette::srgb_bytes(mark.colour_srgb);
        let colour = Color32::from_rgb(r, g, b);
        painter.line_segment([from, to], shadow);
        painter.line_segment([from, to], Stroke::new(2.0, colour));
        painter.circle_filled(from, 3.0, Color32::WHITE);
        let galley = painter.layout_no_wrap(
            format!(
                "{} over the net",
                lengths.clearance(f64::from(mark.clearance_m))
            ),
            FontId::proportional(13.0),
            Color32::WHITE,
        );
        let mut rect = Align2::LEFT_BOTTOM.anchor_size(to + egui::vec2(6.0, -6.0), galley.size());
        // Upward past whatever it meets (the picture's top is the only limit: a label above
        // the view is cut, never moved onto the path it names).
        while let Some(over) = taken.iter().find(|t| t.intersects(rect.expand(2.0))) {
            rect = rect.translate(egui::vec2(0.0, over.min.y - 4.0 - rect.max.y));
        }
        taken.push(rect.expand(2.0));
        painter.rect_filled(rect.expand(2.0), 3.0, Color32::from_black_alpha(150));
        painter.galley(rect.min, galley, Color32::WHITE);
    }
    // The scale with its labels ("2.5 m", about 40 points left of the ticks, away from the
    // crossings' labels on their right), for the labels placed after it.
    taken.push(egui::Rect::from_two_pos(top - egui::vec2(55.0, 0.0), foot).expand(4.0));
}
