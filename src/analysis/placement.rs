//! Where serves land: each serve's first bounce on the service boxes (the tracked one for a
//! real serve, else the simulated one), chosen by server, serve number and side, and the
//! summary an analyst reads off a placement chart: how many, their median speed, and the share
//! that went wide, to the body and down the T in each box.
//!
//! Plain data: the window's placement panel and `spinlab snapshot --placement` draw it.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::physics::court::{FAR_SERVICE_LINE_Y_M, NET_Y_M, SINGLES_HALF_WIDTH_M};

/// A service box's width (m): the singles half-width.
const BOX_WIDTH_M: f64 = SINGLES_HALF_WIDTH_M;
use crate::tracking::{CourtSide, TrackedServe};

/// Which serves to show (each `None` shows every one). A serve made by hand has no server,
/// number or side: it is shown only while the filter is empty.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct ServeFilter {
    /// Only this server's serves.
    pub server: Option<String>,
    /// Only first (1) or second (2) serves.
    pub serve_number: Option<u8>,
    /// Only serves into this court.
    pub side: Option<CourtSide>,
}

impl ServeFilter {
    /// Whether the filter chooses nothing (every serve passes).
    pub fn is_empty(&self) -> bool {
        self == &Self::default()
    }

    /// Whether a serve with these tracked points passes (`None`: a serve made by hand).
    pub fn admits(&self, tracked: Option<&TrackedServe>) -> bool {
        let Some(t) = tracked else {
            return self.is_empty();
        };
        self.server
            .as_ref()
            .is_none_or(|s| t.server.as_ref() == Some(s))
            && self.serve_number.is_none_or(|n| t.serve_number == Some(n))
            && self.side.is_none_or(|side| t.side == Some(side))
    }
}

/// One serve on the chart.
#[derive(Clone, Debug, PartialEq)]
pub struct Placed {
    /// The serve's place in its list.
    pub index: usize,
    /// Where it bounced (m, court frame).
    pub bounce_m: DVec2,
    /// Its launch (radar) speed (m/s).
    pub speed_mps: f64,
    /// 1 or 2 where known.
    pub serve_number: Option<u8>,
}

impl Placed {
    /// Serve `index` on the chart: at its tracked bounce if it has one, else at its
    /// `simulated_bounce_m`; `None` with neither.
    pub fn of_serve(
        index: usize,
        tracked: Option<&TrackedServe>,
        simulated_bounce_m: Option<DVec2>,
        speed_mps: f64,
    ) -> Option<Self> {
        let bounce_m = tracked
            .and_then(|t| t.bounce_m.map(|b| b.truncate()))
            .or(simulated_bounce_m)?;
        Some(Self {
            index,
            bounce_m,
            speed_mps: tracked.map_or(speed_mps, |t| t.speed_mps),
            serve_number: tracked.and_then(|t| t.serve_number),
        })
    }
}

/// A third of a service box across its width, from the centre line out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Third {
    /// Nearest the centre service line.
    T,
    /// The middle third: at the returner's body.
    Body,
    /// Nearest the singles sideline.
    Wide,
}

impl Third {
    /// The three, from the centre line out.
    pub const ALL: [Third; 3] = [Third::T, Third::Body, Third::Wide];

    /// "T", "body", "wide".
    pub fn name(self) -> &'static str {
        match self {
            Third::T => "T",
            Third::Body => "body",
            Third::Wide => "wide",
        }
    }

    /// The third a bounce `x_m` across the court falls in (the centre line is x = 0; beyond
    /// the sideline counts as wide).
    pub fn of(x_m: f64) -> Self {
        let from_centre = x_m.abs() / BOX_WIDTH_M;
        if from_centre < 1.0 / 3.0 {
            Third::T
        } else if from_centre < 2.0 / 3.0 {
            Third::Body
        } else {
            Third::Wide
        }
    }
}

/// The box a bounce at `x_m` is in: the deuce box is at negative x (diagonal to a server right
/// of the centre mark).
pub fn box_of(x_m: f64) -> CourtSide {
    if x_m < 0.0 {
        CourtSide::Deuce
    } else {
        CourtSide::Ad
    }
}

/// What the chart's caption says.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Summary {
    /// Serves on the chart.
    pub count: usize,
    /// Their median speed (m/s), if any.
    pub median_speed_mps: Option<f64>,
    /// Serves in each third of the deuce box (T, body, wide).
    pub deuce: [usize; 3],
    /// Serves in each third of the ad box.
    pub ad: [usize; 3],
}

impl Summary {
    /// The summary of `placed`.
    pub fn of(placed: &[Placed]) -> Self {
        let mut speeds: Vec<f64> = placed.iter().map(|p| p.speed_mps).collect();
        speeds.sort_by(f64::total_cmp);
        let median_speed_mps = match speeds.len() {
            0 => None,
            n if n % 2 == 1 => Some(speeds[n / 2]),
            n => Some((speeds[n / 2 - 1] + speeds[n / 2]) / 2.0),
        };
        let mut summary = Self {
            count: placed.len(),
            median_speed_mps,
            ..Self::default()
        };
        for p in placed {
            let third = Third::ALL
                .iter()
                .position(|t| *t == Third::of(p.bounce_m.x))
                .unwrap_or(0);
            match box_of(p.bounce_m.x) {
                CourtSide::Deuce => summary.deuce[third] += 1,
                CourtSide::Ad => summary.ad[third] += 1,
            }
        }
        summary
    }

    /// "deuce box: T 40 %, body 35 %, wide 25 % (20)".
    pub fn box_line(&self, side: CourtSide) -> String {
        let counts = match side {
            CourtSide::Deuce => self.deuce,
            CourtSide::Ad => self.ad,
        };
        let total: usize = counts.iter().sum();
        let shares: Vec<String> = Third::ALL
            .iter()
            .zip(counts)
            .map(|(t, n)| {
                let percent = if total == 0 {
                    0.0
                } else {
                    100.0 * n as f64 / total as f64
                };
                format!("{} {percent:.0} %", t.name())
            })
            .collect();
        format!("{} box: {} ({total})", side.name(), shares.join(", "))
    }
}

/// The part of the court a placement chart shows (m): both service boxes and a margin for
/// the serves that land long or wide.
pub const CHART_X_M: (f64, f64) = (-SINGLES_HALF_WIDTH_M - 1.0, SINGLES_HALF_WIDTH_M + 1.0);
/// The chart's extent down the court (m): from the net to beyond the service line.
pub const CHART_Y_M: (f64, f64) = (NET_Y_M, FAR_SERVICE_LINE_Y_M + 1.5);

/// A court point as a fraction of the chart (0..1 each way; y = 0 at the chart's top, the
/// service line's side, as the receiver's end is drawn at the top of a broadcast view).
pub fn chart_fraction(point_m: DVec2) -> DVec2 {
    DVec2::new(
        (point_m.x - CHART_X_M.0) / (CHART_X_M.1 - CHART_X_M.0),
        (CHART_Y_M.1 - point_m.y) / (CHART_Y_M.1 - CHART_Y_M.0),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(x: f64, speed_kmh: f64) -> Placed {
        Placed {
            index: 0,
            bounce_m: DVec2::new(x, 16.0),
            speed_mps: speed_kmh / 3.6,
            serve_number: Some(1),
        }
    }

    #[test]
    fn thirds_run_from_the_centre_line_out_in_each_box() {
        // The singles box is 4.115 m wide: thirds of 1.372 m.
        assert_eq!(Third::of(-0.5), Third::T);
        assert_eq!(Third::of(2.0), Third::Body);
        assert_eq!(Third::of(-3.9), Third::Wide);
        assert_eq!(Third::of(4.5), Third::Wide);
        let summary = Summary::of(&[at(-0.5, 200.0), at(-3.9, 180.0), at(2.0, 150.0)]);
        assert_eq!(summary.count, 3);
        assert_eq!(summary.deuce, [1, 0, 1]);
        assert_eq!(summary.ad, [0, 1, 0]);
        assert!((summary.median_speed_mps.unwrap() - 180.0 / 3.6).abs() < 1e-12);
        assert_eq!(
            summary.box_line(CourtSide::Deuce),
            "deuce box: T 50 %, body 0 %, wide 50 % (2)"
        );
    }

    #[test]
    fn the_chart_puts_the_service_line_near_its_top_and_the_net_at_its_foot() {
        let corner = chart_fraction(DVec2::new(-SINGLES_HALF_WIDTH_M, FAR_SERVICE_LINE_Y_M));
        assert!((corner.x - 1.0 / 10.23).abs() < 1e-3, "{corner}");
        assert!((corner.y - 1.5 / 7.9).abs() < 1e-9, "{corner}");
        assert_eq!(chart_fraction(DVec2::new(0.0, NET_Y_M)).y, 1.0);
    }

    #[test]
    fn a_filter_admits_a_hand_made_serve_only_when_empty() {
        let filter = ServeFilter {
            serve_number: Some(2),
            ..ServeFilter::default()
        };
        assert!(!filter.admits(None));
        assert!(ServeFilter::default().admits(None));
    }
}
