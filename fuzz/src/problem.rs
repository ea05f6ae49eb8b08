//! The planner target's input: a whole problem and configuration decoded
//! from bytes, and the run with its invariant checks.
//!
//! Layout (see [`crate::bytes`] for numbers): flags byte (bit 0 f32, bit 1
//! shrinking radius, bit 2 decoupled steering), capacity byte (`% 65`),
//! iterations byte, `max_neighbours` byte, seed `u64`, then 29 floats
//! (bounds min, max; start t, q; goal t, q; tolerances; `max_step`,
//! `goal_bias`, `w_t`, `w_r`, `edge_resolution`, rewire value), then a zone
//! count byte (`% 65`) and 4 floats per zone. Then, optionally, the body
//! section: a mode byte (odd: plan in a `BodyWorld`), a body-sphere count
//! byte (`% 9`) and 4 floats per sphere (body-frame centre, radius), an
//! ellipsoid count byte (`% 5`) and 10 floats per ellipsoid (centre,
//! semi-axes, orientation `w, x, y, z`). Then, optionally, the constraints
//! section (after the body section, or after a mode byte of 0): a mode byte
//! (odd: plan in a `ConstrainedWorld` around the keep-out spheres, the body
//! ignored), an approach byte (odd: 11 floats, port, axis, half-angle,
//! radius, docking point), an alignment byte (odd: 4 floats, axis,
//! half-angle), a keep-in count byte (`% 4`) and 7 floats each (axis,
//! target, half-angle), a keep-out count byte (`% 4`) and 7 floats each
//! (axis, direction, half-angle). Truncated input reads zeros, so an
//! input that ends after its zones (every input of the point chaser's
//! format) plans with the point chaser as before.

#![allow(dead_code)] // also included by the library's tests, which use a part

use crate::bytes::{Bytes, Writer};
use crate::check::{
    BodySpec, PathSpec, Violation, check_body_path, check_constraints_path, check_path, check_tree,
};
use dqrrt::nn::Grid;
use dqrrt::{
    Alignment, Approach, BodyWorld, Bounds, Config, ConstrainedWorld, Constraints, Ellipsoid,
    GoalTolerance, KeepIn, KeepOutCone, Linear, NearestIndex, Node, Planner, Pose, Problem, Quat,
    Real, Rewire, Sphere, SphereWorld, Steering, Vec3, World,
};

/// The planner's neighbour scratch capacity in the target (small, fast).
pub const K: usize = 16;
/// Most nodes.
pub const MAX_CAPACITY: usize = 64;
/// Most keep-out zones.
pub const MAX_ZONES: usize = 64;
/// Most checked poses per edge for which the planner is run (beyond it only
/// construction is exercised, so that every input stays fast).
pub const MAX_EDGE_SAMPLES: f64 = 2000.0;
/// Most body spheres.
pub const MAX_BODY: usize = 8;
/// Most keep-out ellipsoids.
pub const MAX_ELLIPSOIDS: usize = 4;
/// [`MAX_EDGE_SAMPLES`] with a body: every checked pose tests every body
/// sphere, and the re-check samples by the body's sweep too.
pub const MAX_BODY_EDGE_SAMPLES: f64 = 800.0;

/// Most keep-in cones, and most keep-out cones.
pub const MAX_CONES: usize = 3;

/// Decoded rendezvous constraints, in f64.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FuzzConstraints {
    /// Port, axis, half-angle, radius, docking point.
    pub approach: Option<[f64; 11]>,
    /// Body axis, half-angle.
    pub alignment: Option<[f64; 4]>,
    /// Body axis, target, half-angle.
    pub keep_in: Vec<[f64; 7]>,
    /// Body axis, direction, half-angle.
    pub keep_out: Vec<[f64; 7]>,
}

/// A decoded problem, in f64 (converted to the run's precision).
#[derive(Clone, Debug, PartialEq)]
pub struct FuzzProblem {
    pub f32: bool,
    pub shrinking: bool,
    pub decoupled: bool,
    pub capacity: usize,
    pub iterations: u32,
    pub max_neighbours: u32,
    pub seed: u64,
    pub bounds: [f64; 6],
    pub start: [f64; 7],
    pub goal: [f64; 7],
    pub tolerance: [f64; 2],
    pub max_step: f64,
    pub goal_bias: f64,
    pub w_t: f64,
    pub w_r: f64,
    pub edge_resolution: f64,
    pub rewire: f64,
    pub zones: Vec<[f64; 4]>,
    /// Plan in a `BodyWorld` (with the body and ellipsoids below, either
    /// possibly empty) instead of the point chaser's `SphereWorld`.
    pub body_world: bool,
    /// Body spheres: body-frame centre, radius.
    pub body: Vec<[f64; 4]>,
    /// Keep-out ellipsoids: centre, semi-axes, orientation `w, x, y, z`.
    pub ellipsoids: Vec<[f64; 10]>,
    /// Plan in a `ConstrainedWorld` with these (the body then ignored).
    pub constraints: Option<FuzzConstraints>,
}

impl FuzzProblem {
    /// Decodes any byte string.
    pub fn decode(data: &[u8]) -> Self {
        let mut b = Bytes::new(data);
        let flags = b.u8();
        let capacity = usize::from(b.u8()) % (MAX_CAPACITY + 1);
        let iterations = u32::from(b.u8());
        let max_neighbours = u32::from(b.u8());
        let seed = b.u64();
        let bounds = b.floats();
        let start = b.floats();
        let goal = b.floats();
        let tolerance = b.floats();
        let [max_step, goal_bias, w_t, w_r, edge_resolution, rewire] = b.floats();
        let n = usize::from(b.u8()) % (MAX_ZONES + 1);
        let mut zones = Vec::with_capacity(n);
        for _ in 0..n {
            if !b.has_more() {
                break;
            }
            zones.push(b.floats());
        }
        let body_world = b.u8() % 2 == 1;
        let (mut body, mut ellipsoids) = (Vec::new(), Vec::new());
        if body_world {
            let n = usize::from(b.u8()) % (MAX_BODY + 1);
            for _ in 0..n {
                if !b.has_more() {
                    break;
                }
                body.push(b.floats());
            }
            let n = usize::from(b.u8()) % (MAX_ELLIPSOIDS + 1);
            for _ in 0..n {
                if !b.has_more() {
                    break;
                }
                ellipsoids.push(b.floats());
            }
        }
        let constraints = (b.u8() % 2 == 1).then(|| {
            let approach = (b.u8() % 2 == 1).then(|| b.floats());
            let alignment = (b.u8() % 2 == 1).then(|| b.floats());
            let mut c = FuzzConstraints {
                approach,
                alignment,
                ..FuzzConstraints::default()
            };
            let n = usize::from(b.u8()) % (MAX_CONES + 1);
            for _ in 0..n {
                c.keep_in.push(b.floats());
            }
            let n = usize::from(b.u8()) % (MAX_CONES + 1);
            for _ in 0..n {
                c.keep_out.push(b.floats());
            }
            c
        });
        Self {
            f32: flags & 1 != 0,
            shrinking: flags & 2 != 0,
            decoupled: flags & 4 != 0,
            capacity,
            iterations,
            max_neighbours,
            seed,
            bounds,
            start,
            goal,
            tolerance,
            max_step,
            goal_bias,
            w_t,
            w_r,
            edge_resolution,
            rewire,
            zones,
            body_world,
            body,
            ellipsoids,
            constraints,
        }
    }

    /// Encodes so that [`decode`](Self::decode) gives `self` back (capacity,
    /// iterations, neighbours and zones clipped to what the format holds).
    pub fn encode(&self) -> Vec<u8> {
        let mut w = Writer::default();
        w.u8(u8::from(self.f32) | u8::from(self.shrinking) << 1 | u8::from(self.decoupled) << 2);
        w.u8(self.capacity.min(MAX_CAPACITY) as u8);
        w.u8(self.iterations.min(255) as u8);
        w.u8(self.max_neighbours.min(255) as u8);
        w.u64(self.seed);
        w.floats(&self.bounds);
        w.floats(&self.start);
        w.floats(&self.goal);
        w.floats(&self.tolerance);
        w.floats(&[
            self.max_step,
            self.goal_bias,
            self.w_t,
            self.w_r,
            self.edge_resolution,
            self.rewire,
        ]);
        let zones = &self.zones[..self.zones.len().min(MAX_ZONES)];
        w.u8(zones.len() as u8);
        for z in zones {
            w.floats(z);
        }
        if self.body_world {
            w.u8(1);
            let body = &self.body[..self.body.len().min(MAX_BODY)];
            w.u8(body.len() as u8);
            for s in body {
                w.floats(s);
            }
            let ells = &self.ellipsoids[..self.ellipsoids.len().min(MAX_ELLIPSOIDS)];
            w.u8(ells.len() as u8);
            for e in ells {
                w.floats(e);
            }
        } else if self.constraints.is_some() {
            w.u8(0);
        }
        if let Some(c) = &self.constraints {
            w.u8(1);
            w.u8(u8::from(c.approach.is_some()));
            if let Some(a) = &c.approach {
                w.floats(a);
            }
            w.u8(u8::from(c.alignment.is_some()));
            if let Some(a) = &c.alignment {
                w.floats(a);
            }
            let ki = &c.keep_in[..c.keep_in.len().min(MAX_CONES)];
            w.u8(ki.len() as u8);
            for k in ki {
                w.floats(k);
            }
            let ko = &c.keep_out[..c.keep_out.len().min(MAX_CONES)];
            w.u8(ko.len() as u8);
            for k in ko {
                w.floats(k);
            }
        }
        w.out
    }

    /// Runs in the decoded precision.
    pub fn exercise(&self) {
        if self.f32 {
            exercise::<f32>(self)
        } else {
            exercise::<f64>(self)
        }
    }
}

fn v3<R: Real>(a: &[f64]) -> Vec3<R> {
    let g = |i: usize| R::from_f64(a.get(i).copied().unwrap_or(0.0));
    Vec3::new(g(0), g(1), g(2))
}

fn pose<R: Real>(a: &[f64; 7]) -> Pose<R> {
    let f = |i: usize| R::from_f64(a[i]);
    Pose {
        translation: v3(&a[..3]),
        rotation: Quat::new(f(3), f(4), f(5), f(6)),
    }
}

/// The longest translation any edge can have (m): the diagonal of the box
/// widened, on each fixed axis, by the tolerance the planner's bounds test
/// accepts there (`64 eps (1 + diagonal)`, `planar_tolerance` in the
/// planner). Start, goal and every node lie in that box, so every edge's
/// chord is at most this, and its helix at most `pi/2` times more.
pub fn longest_edge<R: Real>(b: &Bounds<R>) -> f64 {
    let tol = 64.0 * R::EPSILON.to_f64() * (1.0 + b.diagonal().to_f64());
    let ext = |lo: R, hi: R| {
        let (lo, hi) = (lo.to_f64(), hi.to_f64());
        if lo == hi { 2.0 * tol } else { hi - lo }
    };
    let e = [
        ext(b.min.x, b.max.x),
        ext(b.min.y, b.max.y),
        ext(b.min.z, b.max.z),
    ];
    (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt()
}

/// The most checked poses any edge can need (the bound of the planner's
/// module docs): translation at most `max(pi/2 max_step, radius) / w_t`
/// (a screw step can exceed `max_step` in the metric by up to `pi/2`) and at
/// most [`longest_edge`], a helix at most `pi/2` its chord.
pub fn edge_samples_bound<R: Real>(c: &Config<R>, b: &Bounds<R>) -> f64 {
    let r = match c.rewire {
        Rewire::Fixed(r) => r.to_f64(),
        Rewire::Shrinking { gamma } => gamma.to_f64().min(c.max_step.to_f64()),
    };
    let step = core::f64::consts::FRAC_PI_2 * c.max_step.to_f64();
    let reach = (step.max(r) / c.w_t.to_f64()).min(longest_edge(b));
    core::f64::consts::FRAC_PI_2 * reach / c.edge_resolution.to_f64()
}

fn exercise<R: Real>(p: &FuzzProblem) {
    let zones: Vec<Sphere<R>> = p
        .zones
        .iter()
        .map(|z| Sphere {
            center: v3(&z[..3]),
            radius: R::from_f64(z[3]),
        })
        .collect();
    let problem = Problem {
        bounds: Bounds::new(v3(&p.bounds[..3]), v3(&p.bounds[3..])),
        start: pose(&p.start),
        goal: pose(&p.goal),
        goal_tolerance: GoalTolerance {
            translation: R::from_f64(p.tolerance[0]),
            rotation: R::from_f64(p.tolerance[1]),
        },
        keep_out: &zones,
    };
    let f = R::from_f64;
    let config = Config {
        max_step: f(p.max_step),
        goal_bias: f(p.goal_bias),
        w_t: f(p.w_t),
        w_r: f(p.w_r),
        edge_resolution: f(p.edge_resolution),
        rewire: if p.shrinking {
            Rewire::Shrinking { gamma: f(p.rewire) }
        } else {
            Rewire::Fixed(f(p.rewire))
        },
        max_neighbours: p.max_neighbours,
        seed: p.seed,
        steering: if p.decoupled {
            Steering::Decoupled
        } else {
            Steering::Screw
        },
    };
    if let Some(c) = &p.constraints {
        exercise_constrained(p, c, problem, config, &zones);
        return;
    }
    if p.body_world {
        exercise_body(p, problem, config, &zones);
        return;
    }
    let mut nodes = vec![Node::<R>::EMPTY; p.capacity];
    let before = nodes.clone();
    let mut planner = match Planner::<R, Linear, K>::new(problem, config, &mut nodes, Linear) {
        Ok(pl) => pl,
        Err(_) => {
            // an error leaves the storage untouched
            assert!(
                nodes == before,
                "Planner::new failed but wrote to the storage"
            );
            return;
        }
    };
    assert!(p.capacity >= 1, "accepted a zero capacity");
    assert!(
        problem.bounds.min.is_finite() && problem.bounds.max.is_finite(),
        "accepted non-finite bounds"
    );
    assert!(
        zones.iter().all(|z| z.radius > R::ZERO),
        "accepted a non-positive radius"
    );
    // the validation's promise: every edge's checks fit in u32 (beyond, the
    // count saturates, the spacing exceeds the resolution and one step is
    // billions of checks)
    let worst = core::f64::consts::FRAC_PI_2 * longest_edge(&problem.bounds)
        / config.edge_resolution.to_f64();
    assert!(
        worst < f64::from(u32::MAX),
        "accepted edge_resolution {:e} for bounds whose edges can be {:e} m long: up to {worst:e} checks per edge",
        config.edge_resolution.to_f64(),
        longest_edge(&problem.bounds)
    );
    if !(edge_samples_bound(&config, &problem.bounds) <= MAX_EDGE_SAMPLES) {
        return;
    }
    let norm = *planner.problem();
    let spec = PathSpec {
        bounds: norm.bounds,
        spheres: &zones,
        steering: config.steering,
        resolution: config.edge_resolution,
        start: norm.start,
        goal: norm.goal,
        tolerance: norm.goal_tolerance,
    };
    let (costs, snapshot) = run_checked(&mut planner, p, &config, |path| check_path(&spec, path));
    // the grid index gives the same tree, bit for bit
    let mut grid_nodes = vec![Node::<R>::EMPTY; p.capacity];
    let mut words =
        vec![0u32; Grid::required_words(&problem.bounds, config.neighbour_reach(), p.capacity)];
    let grid = match Grid::from_block(config.neighbour_reach(), p.capacity, &mut words) {
        Ok(g) => g,
        Err(e) => panic!("grid storage of required_words refused: {e:?}"),
    };
    let mut gp = match Planner::<R, Grid<'_, R>, K>::new(problem, config, &mut grid_nodes, grid) {
        Ok(g) => g,
        Err(e) => panic!("accepted with the linear index, rejected with the grid: {e:?}"),
    };
    replay(&mut gp, &costs, &snapshot, "with the grid");
    // the zones repeated until there are enough to put in order (the free
    // space is the same), in order: the same tree, bit for bit
    if zones.is_empty() {
        return;
    }
    let min = dqrrt::world::ZoneOrder::<R>::MIN_ZONES;
    let many: Vec<Sphere<R>> = zones
        .iter()
        .cycle()
        .take(min.max(zones.len()))
        .copied()
        .collect();
    let mut order = vec![0u16; many.len()];
    let mut o_nodes = vec![Node::<R>::EMPTY; p.capacity];
    let again = Problem {
        keep_out: &many,
        ..problem
    };
    let mut op = match Planner::<R, Linear, K>::new(again, config, &mut o_nodes, Linear) {
        Ok(o) => o,
        Err(e) => panic!("accepted, rejected with the zones repeated: {e:?}"),
    };
    assert!(
        op.order_zones(&mut order),
        "{} zones not put in order",
        many.len()
    );
    replay(
        &mut op,
        &costs,
        &snapshot,
        "with the zones repeated and ordered",
    );
}

/// The body world's run: `Planner::with_world` with a `BodyWorld` of the
/// decoded body (possibly empty: the point), keep-out spheres and
/// ellipsoids either rejects (storage untouched) or the run is checked as
/// the point chaser's is, with the path re-checked for the body
/// ([`check_body_path`]), and the grid index gives the same tree.
fn exercise_body<R: Real>(
    p: &FuzzProblem,
    problem: Problem<'_, R>,
    config: Config<R>,
    zones: &[Sphere<R>],
) {
    let f = R::from_f64;
    let body: Vec<Sphere<R>> = p
        .body
        .iter()
        .map(|b| Sphere {
            center: v3(&b[..3]),
            radius: f(b[3]),
        })
        .collect();
    let ellipsoids: Vec<Ellipsoid<R>> = p
        .ellipsoids
        .iter()
        .map(|e| Ellipsoid {
            center: v3(&e[..3]),
            semi_axes: v3(&e[3..6]),
            orientation: Quat::new(f(e[6]), f(e[7]), f(e[8]), f(e[9])),
        })
        .collect();
    // the world holds every constraint
    let problem = Problem {
        keep_out: &[],
        ..problem
    };
    let world = || BodyWorld::new(&body, zones, &ellipsoids);
    let mut nodes = vec![Node::<R>::EMPTY; p.capacity];
    let before = nodes.clone();
    type BodyPlanner<'a, R, I> = Planner<'a, R, I, K, BodyWorld<'a, R>>;
    let mut planner =
        match BodyPlanner::<R, Linear>::with_world(problem, config, &mut nodes, Linear, world()) {
            Ok(pl) => pl,
            Err(_) => {
                assert!(
                    nodes == before,
                    "Planner::with_world failed but wrote to the storage"
                );
                return;
            }
        };
    assert!(p.capacity >= 1, "accepted a zero capacity");
    assert!(
        problem.bounds.min.is_finite() && problem.bounds.max.is_finite(),
        "accepted non-finite bounds"
    );
    assert!(
        zones
            .iter()
            .all(|z| z.radius > R::ZERO && z.center.is_finite()),
        "accepted a bad keep-out sphere"
    );
    assert!(
        body.iter()
            .all(|b| b.radius > R::ZERO && b.radius.is_finite() && b.center.is_finite()),
        "accepted a bad body sphere"
    );
    assert!(
        ellipsoids.iter().all(|e| {
            let a = e.semi_axes;
            let q = e.orientation.to_array().map(Real::to_f64);
            let n2: f64 = q.iter().map(|x| x * x).sum();
            e.center.is_finite()
                && a.is_finite()
                && a.x > R::ZERO
                && a.y > R::ZERO
                && a.z > R::ZERO
                && n2 > 0.0
                && n2.is_finite()
        }),
        "accepted a bad ellipsoid"
    );
    // the validation's promise with a body too: every edge's checks fit in
    // u32. A body centre at rho from the origin moves up to `pi rho` more
    // than the origin along an edge (a half turn), and the edge check
    // spaces its poses by that sweep.
    let rho_max = body
        .iter()
        .map(|b| {
            let c = [b.center.x, b.center.y, b.center.z].map(Real::to_f64);
            (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt()
        })
        .fold(0.0, f64::max);
    let res = config.edge_resolution.to_f64();
    let worst = (core::f64::consts::FRAC_PI_2 * longest_edge(&problem.bounds)
        + core::f64::consts::PI * rho_max)
        / res;
    assert!(
        worst < f64::from(u32::MAX),
        "accepted edge_resolution {res:e} for a body centre {rho_max:e} m from the body origin in bounds whose edges can be {:e} m long: up to {worst:e} checks per edge",
        longest_edge(&problem.bounds)
    );
    let samples =
        edge_samples_bound(&config, &problem.bounds) + core::f64::consts::PI * rho_max / res;
    if !(samples <= MAX_BODY_EDGE_SAMPLES) {
        return;
    }
    let norm = *planner.problem();
    let spec = PathSpec {
        bounds: norm.bounds,
        spheres: zones,
        steering: config.steering,
        resolution: config.edge_resolution,
        start: norm.start,
        goal: norm.goal,
        tolerance: norm.goal_tolerance,
    };
    let shapes = BodySpec {
        body: &body,
        spheres: zones,
        ellipsoids: &ellipsoids,
    };
    let (costs, snapshot) = run_checked(&mut planner, p, &config, |path| {
        check_body_path(&spec, &shapes, path)
    });
    // the grid index gives the same tree, bit for bit
    let mut grid_nodes = vec![Node::<R>::EMPTY; p.capacity];
    let mut words =
        vec![0u32; Grid::required_words(&problem.bounds, config.neighbour_reach(), p.capacity)];
    let grid = match Grid::from_block(config.neighbour_reach(), p.capacity, &mut words) {
        Ok(g) => g,
        Err(e) => panic!("grid storage of required_words refused: {e:?}"),
    };
    let mut gp = match BodyPlanner::<R, Grid<'_, R>>::with_world(
        problem,
        config,
        &mut grid_nodes,
        grid,
        world(),
    ) {
        Ok(g) => g,
        Err(e) => panic!("accepted with the linear index, rejected with the grid: {e:?}"),
    };
    replay(&mut gp, &costs, &snapshot, "with the grid");
}

/// `true` for a vector the library can normalise (finite, not tiny).
fn normalisable<R: Real>(v: Vec3<R>) -> bool {
    v.try_normalize().is_some()
}

/// The constrained world's run: `Planner::with_world` with a
/// `ConstrainedWorld` around the keep-out spheres either rejects (storage
/// untouched) or every accepted constraint has valid numbers and the run is
/// checked as the point chaser's is, the path also re-sampled against every
/// constraint with the checker's own geometry
/// ([`check_constraints_path`]); the grid index gives the same tree.
fn exercise_constrained<R: Real>(
    p: &FuzzProblem,
    fc: &FuzzConstraints,
    problem: Problem<'_, R>,
    config: Config<R>,
    zones: &[Sphere<R>],
) {
    let f = R::from_f64;
    let approach = fc.approach.map(|a| Approach {
        port: v3(&a[..3]),
        axis: v3(&a[3..6]),
        half_angle: f(a[6]),
        radius: f(a[7]),
        body_point: v3(&a[8..]),
        alignment: fc.alignment.map(|al| Alignment {
            body_axis: v3(&al[..3]),
            half_angle: f(al[3]),
        }),
    });
    let keep_in: Vec<KeepIn<R>> = fc
        .keep_in
        .iter()
        .map(|k| KeepIn {
            body_axis: v3(&k[..3]),
            target: v3(&k[3..6]),
            half_angle: f(k[6]),
        })
        .collect();
    let keep_out: Vec<KeepOutCone<R>> = fc
        .keep_out
        .iter()
        .map(|k| KeepOutCone {
            body_axis: v3(&k[..3]),
            direction: v3(&k[3..6]),
            half_angle: f(k[6]),
        })
        .collect();
    let c = Constraints {
        approach,
        keep_in: &keep_in,
        keep_out: &keep_out,
    };
    let problem = Problem {
        keep_out: &[],
        ..problem
    };
    let world = || ConstrainedWorld::new(SphereWorld::new(zones), c);
    type CPlanner<'a, R, I> = Planner<'a, R, I, K, ConstrainedWorld<'a, R, SphereWorld<'a, R>>>;
    let mut nodes = vec![Node::<R>::EMPTY; p.capacity];
    let before = nodes.clone();
    let mut planner =
        match CPlanner::<R, Linear>::with_world(problem, config, &mut nodes, Linear, world()) {
            Ok(pl) => pl,
            Err(_) => {
                assert!(
                    nodes == before,
                    "Planner::with_world failed but wrote to the storage"
                );
                return;
            }
        };
    let angle_ok = |a: R| a > R::ZERO && a < R::PI;
    if let Some(a) = &approach {
        assert!(
            a.port.is_finite()
                && a.body_point.is_finite()
                && normalisable(a.axis)
                && angle_ok(a.half_angle)
                && a.radius > R::ZERO
                && a.radius.is_finite(),
            "accepted a bad approach"
        );
        if let Some(al) = &a.alignment {
            assert!(
                normalisable(al.body_axis) && angle_ok(al.half_angle),
                "accepted a bad alignment"
            );
        }
    }
    assert!(
        keep_in
            .iter()
            .all(|k| normalisable(k.body_axis) && k.target.is_finite() && angle_ok(k.half_angle)),
        "accepted a bad keep-in cone"
    );
    assert!(
        keep_out.iter().all(|k| normalisable(k.body_axis)
            && normalisable(k.direction)
            && angle_ok(k.half_angle)),
        "accepted a bad keep-out cone"
    );
    if !(edge_samples_bound(&config, &problem.bounds) <= MAX_EDGE_SAMPLES) {
        return;
    }
    let norm = *planner.problem();
    let spec = PathSpec {
        bounds: norm.bounds,
        spheres: zones,
        steering: config.steering,
        resolution: config.edge_resolution,
        start: norm.start,
        goal: norm.goal,
        tolerance: norm.goal_tolerance,
    };
    // rounding room of the re-check: the pose math's interpolation in R
    // against the checker's f64 margins
    let room = 1e4 * R::EPSILON.to_f64();
    let (costs, snapshot) = run_checked(&mut planner, p, &config, |path| {
        check_path(&spec, path)?;
        check_constraints_path(config.steering, &c, path, 256, room)
    });
    let mut grid_nodes = vec![Node::<R>::EMPTY; p.capacity];
    let mut words =
        vec![0u32; Grid::required_words(&problem.bounds, config.neighbour_reach(), p.capacity)];
    let grid = match Grid::from_block(config.neighbour_reach(), p.capacity, &mut words) {
        Ok(g) => g,
        Err(e) => panic!("grid storage of required_words refused: {e:?}"),
    };
    let mut gp = match CPlanner::<R, Grid<'_, R>>::with_world(
        problem,
        config,
        &mut grid_nodes,
        grid,
        world(),
    ) {
        Ok(g) => g,
        Err(e) => panic!("accepted with the linear index, rejected with the grid: {e:?}"),
    };
    replay(&mut gp, &costs, &snapshot, "with the grid");
}

/// Steps `planner` once per entry of `costs` and requires the same best
/// cost at every step and then the same tree, bit for bit, as the first run.
fn replay<R: Real, I: NearestIndex<R>, W: World<R>>(
    planner: &mut Planner<'_, R, I, K, W>,
    costs: &[u64],
    snapshot: &[Node<R>],
    how: &str,
) {
    for (i, &c) in costs.iter().enumerate() {
        let pr = planner.step();
        assert!(pr.best_cost.to_bits_u64() == c, "{how}: step {i} differs");
    }
    assert!(planner.nodes() == snapshot, "{how}: the tree differs");
}

/// The run of an accepted planner and its checks, whatever its world: step
/// by step (counters sane, best cost never NaN and never rising), then the
/// tree's consistency, the path (copied out, refused for a buffer one
/// short, `check` passes, costs exactly the best cost; the dense path), and
/// a reset that repeats the run. Returns the best cost's bits after each
/// step and the tree, for the replays.
fn run_checked<R: Real, W: World<R>>(
    planner: &mut Planner<'_, R, Linear, K, W>,
    p: &FuzzProblem,
    config: &Config<R>,
    check: impl Fn(&[Pose<R>]) -> Result<(), Violation>,
) -> (Vec<u64>, Vec<Node<R>>) {
    let metric = config.metric();
    // step by step: the best cost never rises, the counters are sane
    let mut best = planner.progress().best_cost;
    let mut costs = Vec::with_capacity(p.iterations as usize);
    for i in 0..p.iterations {
        let pr = planner.step();
        assert!(
            pr.iterations == i + 1,
            "iteration counter {} after {} steps",
            pr.iterations,
            i + 1
        );
        assert!(
            pr.nodes as usize <= p.capacity && pr.nodes >= 1,
            "node count {}",
            pr.nodes
        );
        assert!(
            pr.full == (pr.nodes as usize == p.capacity),
            "full flag wrong"
        );
        assert!(!pr.best_cost.is_nan(), "best cost is NaN");
        assert!(
            pr.solved == pr.best_cost.is_finite(),
            "solved flag and cost disagree"
        );
        assert!(
            !(pr.best_cost > best),
            "best cost rose from {:?} to {:?}",
            best.to_f64(),
            pr.best_cost.to_f64()
        );
        best = pr.best_cost;
        costs.push(pr.best_cost.to_bits_u64());
    }
    if let Err(v) = check_tree(planner.nodes(), &metric) {
        panic!("tree inconsistent: {v:?}");
    }
    // the path: copied out, re-checked independently
    match planner.path_len() {
        None => {
            let mut out = [Pose::IDENTITY; 1];
            assert!(planner.path(&mut out).is_err(), "path without a solution");
        }
        Some(n) => {
            assert!(n >= 1 && n <= planner.nodes().len(), "path length {n}");
            let mut short = vec![Pose::IDENTITY; n - 1];
            assert!(
                planner.path(&mut short).is_err(),
                "path fit a buffer one short"
            );
            let mut out = vec![Pose::IDENTITY; n];
            let w = planner
                .path(&mut out)
                .unwrap_or_else(|e| panic!("path: {e:?}"));
            assert!(w == n, "path wrote {w} of {n}");
            if let Err(v) = check(&out) {
                panic!("returned path fails the independent re-check: {v:?}");
            }
            // its cost is the best cost (summed along the path, as the tree does)
            let mut c = R::ZERO;
            for e in out.windows(2) {
                c += metric.distance(&e[0], &e[1]);
            }
            let bc = planner.best_cost().unwrap_or(R::INFINITY);
            assert!(
                c.to_bits_u64() == bc.to_bits_u64(),
                "path cost {:?} vs best {:?}",
                c.to_f64(),
                bc.to_f64()
            );
            // dense path at the edge resolution: finite, counted right
            let sp = config.edge_resolution;
            if let Ok(m) = planner.dense_path_len(sp)
                && m <= 1 << 16
            {
                let mut dense = vec![Pose::IDENTITY; m];
                let got = planner
                    .dense_path(sp, &mut dense)
                    .unwrap_or_else(|e| panic!("dense: {e:?}"));
                assert!(got == m, "dense path wrote {got} of {m}");
                assert!(dense.iter().all(|q| q.is_finite()), "dense path not finite");
                assert!(
                    dense.first() == out.first() && dense.last() == out.last(),
                    "dense ends differ"
                );
            }
        }
    }
    // determinism: a reset repeats the run bit for bit
    let snapshot: Vec<Node<R>> = planner.nodes().to_vec();
    planner.reset();
    replay(planner, &costs, &snapshot, "after a reset");
    (costs, snapshot)
}
