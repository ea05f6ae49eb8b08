//! SVG pictures of timed trajectories, drawn with `plotters` (SVG backend
//! only): speed, angular rate and control acceleration against time, one
//! curve per steering mode, the limits dashed. Used by the `trajectory`
//! example; include it next to `plot.rs` (it takes the mode colours there).

#![allow(dead_code)]

use super::plot::mode_colour;
use super::scenario::steering_name;
use dqrrt::{RateLimits, Sample, Steering};
use plotters::prelude::*;

const FONT: &str = "sans-serif";

fn err<E: std::fmt::Debug>(e: E) -> String {
    format!("plot: {e:?}")
}

/// One mode's samples for the picture.
pub struct Flown<'a> {
    pub steering: Steering,
    pub samples: &'a [Sample<f64>],
}

fn norm(v: dqrrt::Vec3<f64>) -> f64 {
    v.norm()
}

/// Writes three stacked panels against time (s): `|v|` (m/s), `|w|`
/// (rad/s) and `|u|` (m/s^2), one line per mode; the limits dashed (the
/// control panel dashes `a_max`, which `|u|` exceeds by the orbit's part).
pub fn write_trajectory_svg(
    file: &str,
    title: &str,
    limits: &RateLimits<f64>,
    flown: &[Flown<'_>],
    orbit_note: &str,
) -> Result<(), String> {
    let root = SVGBackend::new(file, (1000, 900)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let (head, body) = root.split_vertically(40);
    head.draw(&Text::new(
        title.to_string(),
        (12, 12),
        (FONT, 20).into_font(),
    ))
    .map_err(err)?;
    let panels = body.split_evenly((3, 1));
    // room on the right for the legend
    let t_end = flown
        .iter()
        .filter_map(|f| f.samples.last().map(|s| s.t))
        .fold(1.0, f64::max)
        * 1.22;
    type Get = fn(&Sample<f64>) -> f64;
    let rows: [(&str, Get, f64, &str); 3] = [
        (
            "speed |v| (m/s)",
            |s| norm(s.velocity),
            limits.v_max,
            "v_max",
        ),
        (
            "angular rate |w| (rad/s)",
            |s| norm(s.angular_velocity),
            limits.w_max,
            "w_max",
        ),
        (
            "control |u| (m/s^2)",
            |s| norm(s.control),
            limits.a_max,
            "a_max",
        ),
    ];
    for (k, (area, (label, get, limit, limit_name))) in panels.iter().zip(rows).enumerate() {
        let top = flown
            .iter()
            .flat_map(|f| f.samples.iter().map(get))
            .fold(limit, f64::max)
            * 1.08;
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .margin_right(24)
            .x_label_area_size(if k == 2 { 40 } else { 25 })
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..t_end, 0.0..top)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(if k == 2 { "time (s)" } else { "" })
            .y_desc(label)
            .x_label_formatter(&|x: &f64| format!("{x:.0}"))
            .y_label_formatter(&|y: &f64| format!("{y:.3}"))
            .max_light_lines(2)
            .light_line_style(BLACK.mix(0.05))
            .label_style((FONT, 12))
            .axis_desc_style((FONT, 14))
            .draw()
            .map_err(err)?;
        let grey = BLACK.mix(0.6);
        chart
            .draw_series(DashedLineSeries::new(
                vec![(0.0, limit), (t_end, limit)],
                6,
                4,
                grey.stroke_width(1),
            ))
            .map_err(err)?
            .label(format!("{limit_name} = {limit}"))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], grey.stroke_width(1))
            });
        for f in flown {
            let c = mode_colour(f.steering);
            let pts: Vec<(f64, f64)> = f.samples.iter().map(|s| (s.t, get(s))).collect();
            let end = f.samples.last().map(|s| s.t).unwrap_or(0.0);
            chart
                .draw_series(LineSeries::new(pts, c.stroke_width(2)))
                .map_err(err)?
                .label(format!("{} ({end:.0} s)", steering_name(f.steering)))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
        }
        if k == 2 && !orbit_note.is_empty() {
            area.draw(&Text::new(
                orbit_note.to_string(),
                (95, 14),
                (FONT, 12).into_font(),
            ))
            .map_err(err)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK.mix(0.5))
            .label_font((FONT, 12))
            .draw()
            .map_err(err)?;
    }
    root.present().map_err(|e| format!("{file}: {e:?}"))?;
    Ok(())
}
