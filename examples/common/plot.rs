//! SVG pictures of planning runs, drawn with `plotters` (SVG backend only):
//! shared by `plan --svg` and `compare`.
//!
//! A *scene* is one run: the tree (thin grey, every edge drawn as the actual
//! interpolated motion), the best path (thick), body-axis arrows along the
//! path (x red, y green, z blue), start and goal, and the keep-out zones to
//! scale, in three orthogonal views (equal scale on both axes) and one
//! oblique view (orthographic, so a sphere's outline is the great circle
//! facing the viewer, drawn exactly). Keep-out ellipsoids are drawn as the
//! outlines of their projections (exact ellipses), and a chaser with a body
//! as its body spheres, to scale, at every path pose (node) and at the
//! body-axis arrows between them. A scenario with an approach corridor
//! gets the corridor cone (eight generators from the port and the circle at
//! its radius, dark green), and one with keep-out cones gets each cone's
//! direction (the Sun) as an orange ray from every body-axis arrow's
//! origin, so the angle to the arrow of the guarded axis can be read.

#![allow(dead_code)]

use super::scenario::{Scenario, steering_name};
use dqrrt::{Edge, Node, Pose, Steering, Vec3};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The colour of each steering mode in every picture.
pub fn mode_colour(s: Steering) -> RGBColor {
    match s {
        Steering::Screw => RGBColor(31, 119, 180),
        Steering::Decoupled => RGBColor(214, 96, 0),
    }
}

const AXIS_COLOURS: [RGBColor; 3] = [
    RGBColor(220, 30, 30),
    RGBColor(20, 150, 40),
    RGBColor(30, 60, 230),
];
const ZONE_FILL: RGBAColor = RGBAColor(200, 70, 70, 0.22);
const ZONE_EDGE: RGBAColor = RGBAColor(160, 40, 40, 0.7);
const TREE: RGBColor = RGBColor(200, 200, 200);
/// The approach corridor's cone.
const CORRIDOR: RGBColor = RGBColor(0, 110, 60);
/// The keep-out cones' directions (the Sun).
const SUN: RGBColor = RGBColor(240, 150, 0);
/// Opacity of the body spheres drawn along the path (in the mode colour).
const BODY_ALPHA: f64 = 0.35;
const FONT: &str = "sans-serif";

/// One planning run to draw.
pub struct Scene<'a> {
    pub scenario: &'a Scenario,
    pub steering: Steering,
    pub seed: u64,
    /// The final tree (may be empty: then only the path is drawn).
    pub tree: &'a [Node<f64>],
    /// The best path's node poses, start first (may be empty).
    pub path: &'a [Pose<f64>],
    pub cost: Option<f64>,
}

fn err<E: std::fmt::Debug>(e: E) -> String {
    format!("drawing failed: {e:?}")
}

/// A cube around the bounds (every view gets the same scale on every axis;
/// a fixed axis of a planar scenario gets the largest extent).
fn cube(s: &Scenario) -> ([f64; 3], f64) {
    let c = [0, 1, 2].map(|i| 0.5 * (s.bounds_min[i] + s.bounds_max[i]));
    let half = (0..3)
        .map(|i| 0.5 * (s.bounds_max[i] - s.bounds_min[i]))
        .fold(0.0, f64::max);
    (c, if half > 0.0 { half * 1.02 } else { 1.0 })
}

fn v(p: Vec3<f64>) -> [f64; 3] {
    p.to_array()
}

/// Samples an edge's translation: `pieces` segments.
fn edge_points(
    steering: Steering,
    a: &Pose<f64>,
    b: &Pose<f64>,
    pieces: u32,
) -> impl Iterator<Item = [f64; 3]> {
    let e = Edge::new(steering, a, b);
    (0..=pieces).map(move |k| v(e.at(f64::from(k) / f64::from(pieces)).translation))
}

/// How finely a tree edge is drawn: a line needs no interior point; a helix
/// one per 0.8 rad of rotation (its translation turns by at most that, so
/// a piece of up to 4 m strays less than about 0.4 m, one pixel, from its chord).
fn tree_pieces(steering: Steering, a: &Pose<f64>, b: &Pose<f64>) -> u32 {
    match steering {
        Steering::Decoupled => 1,
        Steering::Screw => {
            let ang = Edge::new(steering, a, b).angle();
            ((ang / 0.8).ceil() as u32).clamp(1, 3)
        }
    }
}

/// The tree as one polyline: an Euler tour (down each edge and back up it),
/// walked with an explicit stack. One SVG element instead of thousands.
fn tree_tour(steering: Steering, nodes: &[Node<f64>]) -> Vec<[f64; 3]> {
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); nodes.len()];
    for (i, n) in nodes.iter().enumerate() {
        if let Some(p) = n.parent()
            && let Some(c) = children.get_mut(p as usize)
        {
            c.push(i);
        }
    }
    let mut out = Vec::new();
    let Some(root) = nodes.first() else {
        return out;
    };
    out.push(v(root.pose().translation));
    let mut stack: Vec<(usize, usize)> = vec![(0, 0)];
    while let Some(&mut (node, ref mut next)) = stack.last_mut() {
        if let Some(&child) = children[node].get(*next) {
            *next += 1;
            let (a, b) = (nodes[node].pose(), nodes[child].pose());
            let pts: Vec<[f64; 3]> =
                edge_points(steering, a, b, tree_pieces(steering, a, b)).collect();
            out.extend(pts.iter().skip(1));
            stack.push((child, 0));
        } else {
            stack.pop();
            if let Some(&(parent, _)) = stack.last() {
                let (a, b) = (nodes[parent].pose(), nodes[node].pose());
                let pts: Vec<[f64; 3]> =
                    edge_points(steering, a, b, tree_pieces(steering, a, b)).collect();
                out.extend(pts.iter().rev().skip(1));
            }
        }
    }
    out
}

/// The best path sampled along its edges, at most `spacing` metres apart.
fn dense(steering: Steering, path: &[Pose<f64>], spacing: f64) -> Vec<Pose<f64>> {
    let mut out = Vec::new();
    if let Some(p) = path.first() {
        out.push(*p);
    }
    for w in path.windows(2) {
        let e = Edge::new(steering, &w[0], &w[1]);
        let n = ((e.translation_length() / spacing).ceil() as u32).max(1);
        for k in 1..=n {
            out.push(e.at(f64::from(k) / f64::from(n)));
        }
    }
    out
}

/// Poses for the body-axis arrows: the start, the goal, and about `count`
/// more evenly spaced in arc length.
fn frames(dense: &[Pose<f64>], count: usize) -> Vec<Pose<f64>> {
    let mut total = 0.0;
    for w in dense.windows(2) {
        total += (w[1].translation - w[0].translation).norm();
    }
    let mut out: Vec<Pose<f64>> = dense.first().copied().into_iter().collect();
    if total <= 0.0 {
        return out;
    }
    let step = total / (count + 1) as f64;
    let (mut run, mut next) = (0.0, step);
    for w in dense.windows(2) {
        run += (w[1].translation - w[0].translation).norm();
        if run >= next && next < total - 0.5 * step {
            out.push(w[1]);
            next += step;
        }
    }
    if let Some(p) = dense.last() {
        out.push(*p);
    }
    out
}

/// A body-axis arrow (shaft and two head strokes) in 3-D: axis `k` of `pose`,
/// `len` long; the head lies in the plane of the axis and the next body axis.
fn arrow(pose: &Pose<f64>, k: usize, len: f64) -> Vec<[f64; 3]> {
    let unit = |i: usize| {
        let mut a = [0.0; 3];
        a[i % 3] = 1.0;
        pose.rotation.rotate(Vec3::from_array(a))
    };
    let (d, side) = (unit(k), unit(k + 1));
    let o = pose.translation;
    let tip = o + d.scale(len);
    let back = tip - d.scale(0.3 * len);
    let w1 = back + side.scale(0.15 * len);
    let w2 = back - side.scale(0.15 * len);
    vec![v(o), v(tip), v(w1), v(tip), v(w2)]
}

/// A circle of radius `r` about `c` in the plane spanned by unit `u`, `w`.
fn circle(c: [f64; 3], r: f64, u: [f64; 3], w: [f64; 3]) -> Vec<[f64; 3]> {
    polygon(c, r, u, w, 40)
}

/// A regular polygon of `n` sides inscribed in that circle (closed: the
/// first point repeated).
fn polygon(c: [f64; 3], r: f64, u: [f64; 3], w: [f64; 3], n: u32) -> Vec<[f64; 3]> {
    (0..=n)
        .map(|k| {
            let a = std::f64::consts::TAU * f64::from(k) / f64::from(n);
            let (s, co) = (a.sin(), a.cos());
            [0, 1, 2].map(|i| c[i] + r * (co * u[i] + s * w[i]))
        })
        .collect()
}

/// The outline of the orthographic projection of an ellipsoid onto the
/// plane spanned by unit `u` and `w` (perpendicular), as 3-D points in the
/// plane through its centre. The ellipsoid is `{c + M s : |s| <= 1}` with
/// `M`'s columns `axes` (semi-axis times the rotated unit axis); its shadow
/// is the ellipse with shape matrix `S = P M M^T P^T` (`P` the rows `u`,
/// `w`), drawn as `L (cos a, sin a)` with `L L^T = S` (Cholesky).
fn ellipse(c: [f64; 3], axes: [Vec3<f64>; 3], u: [f64; 3], w: [f64; 3]) -> Vec<[f64; 3]> {
    let (u, w) = (Vec3::from_array(u), Vec3::from_array(w));
    let (mut s11, mut s12, mut s22) = (0.0, 0.0, 0.0);
    for a in axes {
        let (pu, pw) = (a.dot(u), a.dot(w));
        s11 += pu * pu;
        s12 += pu * pw;
        s22 += pw * pw;
    }
    let l11 = s11.sqrt();
    let l21 = if l11 > 0.0 { s12 / l11 } else { 0.0 };
    let l22 = (s22 - l21 * l21).max(0.0).sqrt();
    let (u, w) = (u.to_array(), w.to_array());
    (0..=60)
        .map(|k| {
            let t = std::f64::consts::TAU * f64::from(k) / 60.0;
            let (x, y) = (l11 * t.cos(), l21 * t.cos() + l22 * t.sin());
            [0, 1, 2].map(|i| c[i] + x * u[i] + y * w[i])
        })
        .collect()
}

/// The scenario's ellipsoids as `(centre, M's columns)` (see [`ellipse`]).
fn ellipsoid_axes(s: &Scenario) -> Vec<([f64; 3], [Vec3<f64>; 3])> {
    s.ellipsoids::<f64>()
        .iter()
        .map(|e| {
            let q = e
                .orientation
                .try_normalize()
                .unwrap_or(dqrrt::Quat::IDENTITY);
            let a = e.semi_axes;
            let col = |k: usize, len: f64| {
                let mut d = [0.0; 3];
                d[k] = 1.0;
                q.rotate(Vec3::from_array(d)).scale(len)
            };
            (e.center.to_array(), [col(0, a.x), col(1, a.y), col(2, a.z)])
        })
        .collect()
}

/// Everything a view draws, already in 3-D world coordinates.
struct Layers {
    tour: Vec<[f64; 3]>,
    path: Vec<[f64; 3]>,
    arrows: [Vec<Vec<[f64; 3]>>; 3],
    start: [f64; 3],
    goal: [f64; 3],
    /// The body spheres `(world centre, radius)` at every path pose (node)
    /// and at the body-axis arrows' poses between them (none for a point
    /// chaser).
    bodies: Vec<([f64; 3], f64)>,
    /// The keep-out ellipsoids (see [`ellipsoid_axes`]).
    ellipsoids: Vec<([f64; 3], [Vec3<f64>; 3])>,
    /// The approach corridor's cone as polylines (none without one).
    corridor: Vec<Vec<[f64; 3]>>,
    /// The keep-out cones' directions as rays from the arrows' origins.
    sun: Vec<Vec<[f64; 3]>>,
}

/// Two unit vectors perpendicular to unit `a` and to each other.
fn perpendiculars(a: Vec3<f64>) -> (Vec3<f64>, Vec3<f64>) {
    let helper = if a.x.abs() < 0.9 {
        Vec3::new(1.0, 0.0, 0.0)
    } else {
        Vec3::new(0.0, 1.0, 0.0)
    };
    let u = a.cross(helper);
    let u = u.scale(1.0 / u.norm());
    (u, a.cross(u))
}

/// The corridor cone of `s`: generators from the port to the radius and
/// the circle where the cone meets the sphere of that radius.
fn corridor_lines(s: &Scenario) -> Vec<Vec<[f64; 3]>> {
    let Some(a) = s.approach else {
        return Vec::new();
    };
    let axis = Vec3::from_array(a.axis);
    let axis = axis.scale(1.0 / axis.norm());
    let (u, w) = perpendiculars(axis);
    let port = Vec3::from_array(a.port);
    let (c, r) = (a.radius * a.half_angle.cos(), a.radius * a.half_angle.sin());
    let rim = |phi: f64| port + axis.scale(c) + (u.scale(phi.cos()) + w.scale(phi.sin())).scale(r);
    let mut out: Vec<Vec<[f64; 3]>> = (0..8)
        .map(|k| vec![v(port), v(rim(f64::from(k) * core::f64::consts::FRAC_PI_4))])
        .collect();
    out.push(
        (0..=40)
            .map(|k| v(rim(f64::from(k) * core::f64::consts::TAU / 40.0)))
            .collect(),
    );
    out
}

fn layers(s: &Scene) -> Layers {
    let (_, half) = cube(s.scenario);
    let d = dense(s.steering, s.path, 0.25);
    let fr = frames(&d, 10);
    let len = 0.07 * half;
    let arrows = [0, 1, 2].map(|k| fr.iter().map(|p| arrow(p, k, len)).collect());
    // the body at every node of the path and at the arrows' poses between
    let bodies = s
        .path
        .iter()
        .chain(fr.iter().skip(1).take(fr.len().saturating_sub(2)))
        .flat_map(|p| {
            s.scenario.body.iter().map(|(c, r)| {
                (
                    v(p.rotation.rotate(Vec3::from_array(*c)) + p.translation),
                    *r,
                )
            })
        })
        .collect();
    Layers {
        tour: tree_tour(s.steering, s.tree),
        path: d.iter().map(|p| v(p.translation)).collect(),
        arrows,
        start: s.scenario.start.0,
        goal: s.scenario.goal.0,
        bodies,
        ellipsoids: ellipsoid_axes(s.scenario),
        corridor: corridor_lines(s.scenario),
        sun: s
            .scenario
            .keep_out_cones
            .iter()
            .flat_map(|k| {
                let d = Vec3::from_array(k.direction);
                let d = d.scale(1.5 * len / d.norm());
                fr.iter()
                    .map(move |p| vec![v(p.translation), v(p.translation + d)])
            })
            .collect(),
    }
}

/// The keep-out zones (spheres and ellipsoids) as outlines in the plane of
/// unit `u`, `w` (the view plane, perpendicular to the viewing direction).
fn zone_outlines(s: &Scene, l: &Layers, u: [f64; 3], w: [f64; 3]) -> Vec<Vec<[f64; 3]>> {
    let spheres = s
        .scenario
        .keep_out
        .iter()
        .map(|(c, r)| circle(*c, *r, u, w));
    let ellipsoids = l.ellipsoids.iter().map(|(c, a)| ellipse(*c, *a, u, w));
    spheres.chain(ellipsoids).collect()
}

/// Draws the zones' outlines, filled.
fn draw_zones<DB: DrawingBackend, CT: CoordTranslate, F: Fn(&[f64; 3]) -> CT::From>(
    chart: &mut ChartContext<'_, DB, CT>,
    outlines: &[Vec<[f64; 3]>],
    proj: F,
) -> Result<(), String>
where
    CT::From: Clone + 'static,
{
    for o in outlines {
        let pts: Vec<CT::From> = o.iter().map(&proj).collect();
        chart
            .draw_series(std::iter::once(Polygon::new(
                pts.clone(),
                ZONE_FILL.filled(),
            )))
            .map_err(err)?;
        chart
            .draw_series(std::iter::once(PathElement::new(
                pts,
                ZONE_EDGE.stroke_width(1),
            )))
            .map_err(err)?;
    }
    Ok(())
}

/// Draws the body spheres along the path (disks of their radius in the
/// view plane of `u`, `w`), in the mode colour.
fn draw_bodies<DB: DrawingBackend, CT: CoordTranslate, F: Fn(&[f64; 3]) -> CT::From>(
    chart: &mut ChartContext<'_, DB, CT>,
    s: &Scene,
    l: &Layers,
    (u, w): ([f64; 3], [f64; 3]),
    proj: F,
) -> Result<(), String>
where
    CT::From: Clone + 'static,
{
    let colour = mode_colour(s.steering);
    for (c, r) in &l.bodies {
        // a few pixels across: 16 sides are a circle
        let pts: Vec<CT::From> = polygon(*c, *r, u, w, 16).iter().map(&proj).collect();
        chart
            .draw_series(std::iter::once(Polygon::new(
                pts.clone(),
                colour.mix(BODY_ALPHA).filled(),
            )))
            .map_err(err)?;
        chart
            .draw_series(std::iter::once(PathElement::new(
                pts,
                colour.mix(0.8).stroke_width(1),
            )))
            .map_err(err)?;
    }
    Ok(())
}

/// One orthogonal view: horizontal axis `h`, vertical axis `vv` (0 x, 1 y, 2 z).
fn draw_ortho<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    s: &Scene,
    l: &Layers,
    h: usize,
    vv: usize,
    caption: &str,
) -> Result<(), String> {
    const NAMES: [&str; 3] = ["x (m)", "y (m)", "z (m)"];
    let (c, half) = cube(s.scenario);
    let area = area.titled(caption, (FONT, 17)).map_err(err)?;
    let build = |xr: std::ops::Range<f64>, yr: std::ops::Range<f64>| {
        ChartBuilder::on(&area)
            .margin(8)
            .margin_right(16)
            .x_label_area_size(38)
            .y_label_area_size(48)
            .build_cartesian_2d(xr, yr)
            .map_err(err)
    };
    // equal scale on both axes: widen the range of the longer pixel side
    let probe = build(c[h] - half..c[h] + half, c[vv] - half..c[vv] + half)?;
    let (pw, ph) = probe.plotting_area().dim_in_pixel();
    let k = (2.0 * half) / f64::from(pw.min(ph).max(1));
    let (hx, hy) = (0.5 * k * f64::from(pw), 0.5 * k * f64::from(ph));
    let mut chart = build(c[h] - hx..c[h] + hx, c[vv] - hy..c[vv] + hy)?;
    chart
        .configure_mesh()
        .x_desc(NAMES[h])
        .y_desc(NAMES[vv])
        .x_label_formatter(&|x: &f64| format!("{x:.0}"))
        .y_label_formatter(&|y: &f64| format!("{y:.0}"))
        .max_light_lines(1)
        .light_line_style(BLACK.mix(0.05))
        .bold_line_style(BLACK.mix(0.12))
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 14))
        .draw()
        .map_err(err)?;
    let p2 = |p: &[f64; 3]| (p[h], p[vv]);
    // a sphere's orthographic image is a disk of the same radius
    let (mut u, mut w) = ([0.0; 3], [0.0; 3]);
    u[h] = 1.0;
    w[vv] = 1.0;
    draw_tree(&mut chart, l, p2)?;
    draw_zones(&mut chart, &zone_outlines(s, l, u, w), p2)?;
    draw_bodies(&mut chart, s, l, (u, w), p2)?;
    draw_common(&mut chart, s, l, p2)?;
    Ok(())
}

/// The tree, drawn first (under the zones) in every view.
fn draw_tree<DB: DrawingBackend, CT: CoordTranslate, F: Fn(&[f64; 3]) -> CT::From>(
    chart: &mut ChartContext<'_, DB, CT>,
    l: &Layers,
    proj: F,
) -> Result<(), String>
where
    CT::From: Clone + 'static,
{
    if l.tour.len() > 1 {
        chart
            .draw_series(std::iter::once(PathElement::new(
                l.tour.iter().map(&proj).collect::<Vec<_>>(),
                TREE.stroke_width(1),
            )))
            .map_err(err)?;
    }
    Ok(())
}

/// The path, its body axes, start and goal, drawn last in every view.
fn draw_common<DB: DrawingBackend, CT: CoordTranslate, F: Fn(&[f64; 3]) -> CT::From>(
    chart: &mut ChartContext<'_, DB, CT>,
    s: &Scene,
    l: &Layers,
    proj: F,
) -> Result<(), String>
where
    CT::From: Clone + 'static,
{
    let colour = mode_colour(s.steering);
    for (lines, c) in [(&l.corridor, CORRIDOR), (&l.sun, SUN)] {
        chart
            .draw_series(lines.iter().map(|p| {
                PathElement::new(p.iter().map(&proj).collect::<Vec<_>>(), c.stroke_width(2))
            }))
            .map_err(err)?;
    }
    if l.path.len() > 1 {
        chart
            .draw_series(std::iter::once(PathElement::new(
                l.path.iter().map(&proj).collect::<Vec<_>>(),
                colour.stroke_width(3),
            )))
            .map_err(err)?;
    }
    for (k, &c) in AXIS_COLOURS.iter().enumerate() {
        let arrows: Vec<Vec<CT::From>> = l.arrows[k]
            .iter()
            .map(|a| a.iter().map(&proj).collect())
            .collect();
        if arrows.is_empty() {
            continue;
        }
        chart
            .draw_series(
                arrows
                    .into_iter()
                    .map(|a| PathElement::new(a, c.stroke_width(2))),
            )
            .map_err(err)?;
    }
    chart
        .draw_series(std::iter::once(Circle::new(
            proj(&l.start),
            6,
            BLACK.filled(),
        )))
        .map_err(err)?;
    chart
        .draw_series(std::iter::once(Circle::new(
            proj(&l.goal),
            7,
            BLACK.stroke_width(2),
        )))
        .map_err(err)?;
    Ok(())
}

/// The oblique view: plotters' 3-D chart, world z drawn upwards (the chart's
/// vertical axis is its second one, so a point is passed as `(x, z, y)`).
fn draw_oblique<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    s: &Scene,
    l: &Layers,
) -> Result<(), String> {
    let (c, half) = cube(s.scenario);
    let area = area.titled("oblique view", (FONT, 17)).map_err(err)?;
    let r = |i: usize| c[i] - half..c[i] + half;
    // plotters' 3-D frame (x, vertical, depth) is left-handed on screen, so
    // the depth axis carries -y: the picture is then right-handed
    let neg_y = -(c[1] + half)..-(c[1] - half);
    let mut chart = ChartBuilder::on(&area)
        .margin(6)
        .build_cartesian_3d(r(0), r(2), neg_y)
        .map_err(err)?;
    chart.with_projection(|mut pb| {
        pb.yaw = 0.7;
        pb.pitch = 0.45;
        pb.scale = 0.78;
        pb.into_matrix()
    });
    chart
        .configure_axes()
        .light_grid_style(BLACK.mix(0.06))
        .bold_grid_style(BLACK.mix(0.15))
        .max_light_lines(1)
        .z_formatter(&|v: &f64| format!("{:.0}", -v))
        .x_formatter(&|v: &f64| format!("{v:.0}"))
        .y_formatter(&|v: &f64| format!("{v:.0}"))
        .label_style((FONT, 12))
        .draw()
        .map_err(err)?;
    let p3 = |p: &[f64; 3]| (p[0], p[2], -p[1]);
    // the direction the viewer looks along, in world coordinates: the null
    // vector of the projection's linear part
    let spec = chart.as_coord_spec();
    let o = spec.translate(&p3(&c));
    let img = |i: usize| {
        let mut p = c;
        p[i] += half;
        let q = spec.translate(&p3(&p));
        [f64::from(q.0 - o.0), f64::from(q.1 - o.1)]
    };
    let (a, b, cc) = (img(0), img(1), img(2));
    let n = Vec3::new(a[0], b[0], cc[0]).cross(Vec3::new(a[1], b[1], cc[1]));
    let n = n.try_normalize().unwrap_or(Vec3::new(0.0, 0.0, 1.0));
    let helper = if n.x.abs() < 0.9 {
        Vec3::new(1.0, 0.0, 0.0)
    } else {
        Vec3::new(0.0, 1.0, 0.0)
    };
    let u = n.cross(helper).try_normalize().unwrap_or(helper);
    let w = n.cross(u);
    draw_tree(&mut chart, l, p3)?;
    draw_zones(&mut chart, &zone_outlines(s, l, v(u), v(w)), p3)?;
    draw_bodies(&mut chart, s, l, (v(u), v(w)), p3)?;
    draw_common(&mut chart, s, l, p3)?;
    // axis names just outside the edges that carry the tick labels
    let lo = |i: usize| c[i] - half;
    let hi = |i: usize| c[i] + half;
    let out = 0.32 * half;
    let names = [
        ("x (m)", [c[0], lo(1) - out, lo(2)]),
        ("y (m)", [hi(0) + out, c[1], lo(2)]),
        ("z (m)", [lo(0), lo(1), hi(2) + 0.12 * half]),
    ];
    let style = TextStyle::from((FONT, 14).into_font()).pos(Pos::new(HPos::Center, VPos::Center));
    for (t, p) in names {
        chart
            .draw_series(std::iter::once(Text::new(t, p3(&p), style.clone())))
            .map_err(err)?;
    }
    Ok(())
}

/// The title line of a scene.
pub fn scene_title(s: &Scene) -> String {
    let mode = match s.steering {
        Steering::Screw => "screw (ScLERP) steering",
        Steering::Decoupled => "decoupled steering (line + SLERP)",
    };
    let cost = s
        .cost
        .map_or("no solution".to_string(), |c| format!("cost {c:.1}"));
    format!(
        "{mode} - {} seed {} - {cost}, {} path poses",
        s.scenario.name,
        s.seed,
        s.path.len()
    )
}

/// Height (px) of the legend strip under a scene.
const LEGEND: u32 = 30;

/// The legend of a scene, laid out in one row along the strip `area`.
fn draw_legend<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, s: &Scene) -> Result<(), String> {
    let colour = mode_colour(s.steering);
    let y = (LEGEND / 2) as i32;
    let text = TextStyle::from((FONT, 14).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
    let mut x = 12;
    let mut entries: Vec<(String, u8)> = vec![
        (format!("tree ({} nodes)", s.tree.len()), 0),
        ("best path".into(), 1),
        ("keep-out zone (to scale)".into(), 2),
        ("body x".into(), 3),
        ("body y".into(), 4),
        ("body z".into(), 5),
        ("start".into(), 6),
        ("goal".into(), 7),
    ];
    if !s.scenario.body.is_empty() {
        // one entry for the three axes, to make room for the body's
        entries.splice(3..6, [("body x, y, z".into(), 3)]);
        entries.insert(3, ("chaser body".into(), 8));
    }
    if s.scenario.approach.is_some() {
        entries.push(("corridor".into(), 9));
    }
    if !s.scenario.keep_out_cones.is_empty() {
        entries.push(("Sun".into(), 10));
    }
    for (label, kind) in entries {
        let line = |c: ShapeStyle| PathElement::new(vec![(x, y), (x + 22, y)], c);
        match kind {
            0 => area.draw(&line(TREE.stroke_width(2))),
            1 => area.draw(&line(colour.stroke_width(3))),
            2 => area
                .draw(&Rectangle::new(
                    [(x, y - 7), (x + 22, y + 7)],
                    ZONE_FILL.filled(),
                ))
                .and_then(|_| {
                    area.draw(&Rectangle::new(
                        [(x, y - 7), (x + 22, y + 7)],
                        ZONE_EDGE.stroke_width(1),
                    ))
                }),
            3 if !s.scenario.body.is_empty() => {
                AXIS_COLOURS.iter().enumerate().try_for_each(|(i, c)| {
                    let x0 = x + 8 * i as i32;
                    area.draw(&PathElement::new(
                        vec![(x0, y + 6), (x0 + 6, y - 6)],
                        c.stroke_width(2),
                    ))
                })
            }
            3..=5 => area.draw(&line(AXIS_COLOURS[usize::from(kind - 3)].stroke_width(2))),
            6 => area.draw(&Circle::new((x + 11, y), 6, BLACK.filled())),
            7 => area.draw(&Circle::new((x + 11, y), 7, BLACK.stroke_width(2))),
            9 => area.draw(&line(CORRIDOR.stroke_width(2))),
            10 => area.draw(&line(SUN.stroke_width(2))),
            _ => area.draw(&Circle::new(
                (x + 11, y),
                7,
                colour.mix(BODY_ALPHA).filled(),
            )),
        }
        .map_err(err)?;
        area.draw(&Text::new(label.clone(), (x + 28, y), text.clone()))
            .map_err(err)?;
        let w = area
            .estimate_text_size(&label, &text)
            .map_or(8 * label.len() as u32, |d| d.0);
        x += 28 + w as i32 + 24;
    }
    Ok(())
}

/// Draws one scene into `area`: title, the 2 x 2 views, the legend.
pub fn draw_scene<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    s: &Scene,
) -> Result<(), String> {
    let area = area
        .titled(
            &scene_title(s),
            (FONT, 22).into_font().color(&mode_colour(s.steering)),
        )
        .map_err(err)?;
    let h = area.dim_in_pixel().1;
    let (views, legend) = area.split_vertically(h.saturating_sub(LEGEND));
    draw_legend(&legend, s)?;
    let l = layers(s);
    let panels = views.split_evenly((2, 2));
    let views = [
        (0, 1, "top view (x-y)"),
        (0, 2, "front view (x-z)"),
        (1, 2, "side view (y-z)"),
    ];
    for (panel, (h, vv, cap)) in panels.iter().zip(views) {
        draw_ortho(panel, s, &l, h, vv, cap)?;
    }
    if let Some(p) = panels.get(3) {
        draw_oblique(p, s, &l)?;
    }
    Ok(())
}

/// Side length (px) of one view panel.
const PANEL: u32 = 520;

/// Writes the scenes side by side into one SVG file.
pub fn write_scenes_svg(file: &str, scenes: &[Scene]) -> Result<(), String> {
    let cols = scenes.len().max(1) as u32;
    let size = (cols * 2 * PANEL, 2 * PANEL + 40 + LEGEND);
    let root = SVGBackend::new(file, size).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let cells = root.split_evenly((1, scenes.len().max(1)));
    for (cell, s) in cells.iter().zip(scenes) {
        draw_scene(&cell.margin(0, 0, 6, 6), s)?;
    }
    root.present().map_err(|e| format!("{file}: {e:?}"))?;
    Ok(())
}

/// Best cost after each iteration, one trace per seed, for one mode.
pub struct CostTraces {
    pub steering: Steering,
    pub traces: Vec<Vec<f64>>,
}

/// The points of a step function that changes at `i` from `y[i-1]` to `y[i]`
/// (only the corners; the infinite part before the first solution is left out).
fn steps(y: &[f64]) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for (i, &c) in y.iter().enumerate() {
        if !c.is_finite() {
            continue;
        }
        let x = (i + 1) as f64;
        match out.last() {
            None => out.push((x, c)),
            Some(&(_, prev)) if prev != c => {
                out.push((x, prev));
                out.push((x, c));
            }
            _ => {}
        }
    }
    if let (Some(&(_, c)), Some(_)) = (out.last(), y.last()) {
        out.push((y.len() as f64, c));
    }
    out
}

/// The per-iteration median over the traces (infinite while fewer than half
/// of them are solved).
fn median_trace(traces: &[Vec<f64>]) -> Vec<f64> {
    let n = traces.iter().map(Vec::len).max().unwrap_or(0);
    let mut col = Vec::with_capacity(traces.len());
    (0..n)
        .map(|i| {
            col.clear();
            col.extend(
                traces
                    .iter()
                    .map(|t| t.get(i).copied().unwrap_or(f64::INFINITY)),
            );
            col.sort_by(f64::total_cmp);
            median_sorted(&col)
        })
        .collect()
}

/// Median of a sorted slice (the mean of the two middle values when even).
pub fn median_sorted(sorted: &[f64]) -> f64 {
    let n = sorted.len();
    if n == 0 {
        return f64::NAN;
    }
    if n % 2 == 1 {
        sorted[n / 2]
    } else {
        0.5 * (sorted[n / 2 - 1] + sorted[n / 2])
    }
}

/// Writes the plot of best cost against iterations: every seed thin, the
/// median over seeds thick, one colour per mode.
pub fn write_cost_svg(file: &str, title: &str, modes: &[CostTraces]) -> Result<(), String> {
    let root = SVGBackend::new(file, (1000, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let iters = modes
        .iter()
        .flat_map(|m| m.traces.iter().map(Vec::len))
        .max()
        .unwrap_or(1)
        .max(1);
    let finite = modes
        .iter()
        .flat_map(|m| m.traces.iter().flatten())
        .copied()
        .filter(|c| c.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), c| {
        (a.min(c), b.max(c))
    });
    let (lo, hi) = if lo.is_finite() {
        (lo, hi.max(lo + 1.0))
    } else {
        (0.0, 1.0)
    };
    let pad = 0.05 * (hi - lo);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, (FONT, 20))
        .margin(12)
        .margin_right(24)
        .x_label_area_size(45)
        .y_label_area_size(65)
        .build_cartesian_2d(0.0..iters as f64, (lo - pad)..(hi + pad))
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("iteration")
        .y_desc("best path cost (metric units)")
        .x_label_formatter(&|x: &f64| format!("{x:.0}"))
        .y_label_formatter(&|y: &f64| format!("{y:.0}"))
        .max_light_lines(2)
        .light_line_style(BLACK.mix(0.05))
        .label_style((FONT, 13))
        .axis_desc_style((FONT, 15))
        .draw()
        .map_err(err)?;
    for m in modes {
        let c = mode_colour(m.steering);
        let name = steering_name(m.steering);
        let solved = m
            .traces
            .iter()
            .filter(|t| t.last().is_some_and(|x| x.is_finite()))
            .count();
        let thin = c.mix(0.45);
        let mut first = true;
        for t in &m.traces {
            let s = chart
                .draw_series(LineSeries::new(steps(t), thin.stroke_width(1)))
                .map_err(err)?;
            if first {
                s.label(format!(
                    "{name}: one seed ({solved} of {} solved)",
                    m.traces.len()
                ))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], thin.stroke_width(1))
                });
                first = false;
            }
        }
        chart
            .draw_series(LineSeries::new(
                steps(&median_trace(&m.traces)),
                c.stroke_width(3),
            ))
            .map_err(err)?
            .label(format!("{name}: median over seeds"))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(3)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK.mix(0.5))
        .label_font((FONT, 14))
        .draw()
        .map_err(err)?;
    root.present().map_err(|e| format!("{file}: {e:?}"))?;
    Ok(())
}
