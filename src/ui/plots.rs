//! The plots: height against distance down the court, and speed against time, for every
//! serve in its trail colour, with the playback time marked.

use egui::Ui;
use egui_plot::{uniform_grid_spacer, GridInput, GridMark, Line, Plot, PlotPoints, Points, VLine};

use crate::physics::court::{NET_CENTRE_HEIGHT_M, NET_Y_M};

use super::view_state::Seen;

/// At most this many points per curve (the trajectories hold one sample per ms).
pub const MAX_POINTS_PER_CURVE: usize = 400;

/// The smallest of 1, 2 and 5 times a power of ten that is at least `x` (> 0).
fn nice_step(x: f64) -> f64 {
    let power = 10f64.powf(x.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * power)
        .find(|&s| s >= x * (1.0 - 1e-12))
        .unwrap_or(10.0 * power)
}

/// Grid lines every 1, 2 or 5 × 10ⁿ, the labelled ones at least `label_px` apart (what
/// egui_plot needs to print a tick label: 20 px on y, 60 px on x). Its own powers of ten
/// left a short plot with one label, "0", when 1 m was too dense and 10 m too sparse.
fn labelled_spacer(label_px: f64) -> impl Fn(GridInput) -> Vec<egui_plot::GridMark> {
    // egui_plot's base step is the data distance of its minimum grid spacing, 8 px.
    const MIN_GRID_PX: f64 = 8.0;
    uniform_grid_spacer(move |input: GridInput| {
        let per_px = input.base_step_size / MIN_GRID_PX;
        let labelled = nice_step(per_px * label_px);
        [nice_step(input.base_step_size), labelled, labelled * 5.0]
    })
}

/// A tick's label with the decimals its step needs: egui_plot's own rounds the step's power
/// of ten, so a 0.5 s step printed "0" for 0.5.
fn tick_label(mark: GridMark, _range: &std::ops::RangeInclusive<f64>) -> String {
    let decimals = (-mark.step_size.log10().floor()).max(0.0) as usize;
    // The zero tick can come out of the step arithmetic as −1e-17.
    let value = if (mark.value / mark.step_size).abs() < 1e-9 {
        0.0
    } else {
        mark.value
    };
    format!("{value:.decimals$}")
}

/// Draws both plots side by side.
pub fn plots_ui(ui: &mut Ui, seen: Seen<'_>) {
    let t_s = seen.state.playback.time_s;
    let units = seen.state.units;
    // Distances and heights in the lengths that go with the speed unit (feet with mph).
    let (per_m, _, length_unit) = units.lengths().position_scale();
    let trajectories = seen.trajectories();
    let height = ui.available_height();
    let width = (ui.available_width() - ui.spacing().item_spacing.x) / 2.0;
    ui.horizontal(|ui| {
        ui.vertical(|ui| {
            ui.set_width(width);
            Plot::new("height against distance")
                .height(height - 4.0)
                .x_axis_label(format!("distance down the court ({length_unit})"))
                .y_axis_label(format!("height ({length_unit})"))
                .x_grid_spacer(labelled_spacer(60.0))
                .y_grid_spacer(labelled_spacer(20.0))
                .x_axis_formatter(tick_label)
                .y_axis_formatter(tick_label)
                .include_x(0.0)
                .include_x(24.0 * per_m)
                .include_y(0.0)
                .include_y(3.0 * per_m)
                .allow_scroll(false)
                .show(ui, |plot| {
                    plot.line(
                        Line::new(
                            "net",
                            PlotPoints::new(vec![
                                [NET_Y_M * per_m, 0.0],
                                [NET_Y_M * per_m, NET_CENTRE_HEIGHT_M * per_m],
                            ]),
                        )
                        .color(egui::Color32::GRAY)
                        .width(3.0),
                    );
                    for &(i, trajectory) in &trajectories {
                        let name = seen.state.serves[i].name.clone();
                        let points = decimated(trajectory, |s| {
                            [s.position_m.y * per_m, s.position_m.z * per_m]
                        });
                        plot.line(
                            Line::new(name.clone(), PlotPoints::new(points))
                                .color(seen.colour_of(i)),
                        );
                        if let Some(s) = trajectory.state_at(t_s) {
                            plot.points(
                                // No name: the ball's dot stays out of the legend.
                                Points::new(
                                    "",
                                    PlotPoints::new(vec![[
                                        s.position_m.y * per_m,
                                        s.position_m.z * per_m,
                                    ]]),
                                )
                                .radius(4.0)
                                .color(seen.colour_of(i)),
                            );
                        }
                    }
                });
        });
        ui.vertical(|ui| {
            ui.set_width(width);
            Plot::new("speed against time")
                .height(height - 4.0)
                .x_axis_label("time (s)")
                // As short as "height (m)": a longer title is cut by the plot's top.
                .y_axis_label(format!("speed {}", units.symbol()))
                .x_grid_spacer(labelled_spacer(60.0))
                .y_grid_spacer(labelled_spacer(20.0))
                .x_axis_formatter(tick_label)
                .y_axis_formatter(tick_label)
                .include_x(0.0)
                .include_y(0.0)
                .allow_scroll(false)
                .show(ui, |plot| {
                    for &(i, trajectory) in &trajectories {
                        let points = decimated(trajectory, |s| {
                            [s.t_s, units.from_mps(s.velocity_mps.length())]
                        });
                        plot.line(
                            Line::new(seen.state.serves[i].name.clone(), PlotPoints::new(points))
                                .color(seen.colour_of(i)),
                        );
                    }
                    plot.vline(VLine::new("playback time", t_s).color(egui::Color32::WHITE));
                });
        });
    });
}

fn decimated(
    trajectory: &crate::physics::Trajectory,
    point: impl Fn(&crate::physics::Sample) -> [f64; 2],
) -> Vec<[f64; 2]> {
    let samples = &trajectory.samples;
    let step = samples.len().div_ceil(MAX_POINTS_PER_CURVE).max(1);
    let mut points: Vec<[f64; 2]> = samples.iter().step_by(step).map(&point).collect();
    // Keep every event row (net plane, bounce in and out) so the kink at the bounce is sharp.
    points.extend(samples.iter().filter(|s| s.event).map(&point));
    if let Some(last) = samples.last() {
        points.push(point(last));
    }
    points.sort_by(|a, b| a[0].total_cmp(&b[0]));
    points
}

#[cfg(test)]
mod tests {
    use super::nice_step;
    use egui_plot::GridMark;

    #[test]
    fn tick_labels_have_the_decimals_of_their_step() {
        let label =
            |value, step_size| super::tick_label(GridMark { value, step_size }, &(0.0..=1.0));
        assert_eq!(label(0.5, 0.5), "0.5");
        assert_eq!(label(20.0, 20.0), "20");
        assert_eq!(label(0.25, 0.05), "0.25");
        assert_eq!(label(-1e-17, 0.2), "0.0");
    }

    #[test]
    fn steps_round_up_to_one_two_or_five() {
        for (x, step) in [
            (0.7, 1.0),
            (1.0, 1.0),
            (1.3, 2.0),
            (2.5, 5.0),
            (6.0, 10.0),
            (0.03, 0.05),
        ] {
            assert!((nice_step(x) - step).abs() < 1e-12, "{x}: {}", nice_step(x));
        }
    }
}
