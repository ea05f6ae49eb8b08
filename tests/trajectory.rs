//! The timed trajectory, checked from the outside: the library's timing,
//! samples, control and transfers against closed forms, finite differences
//! of the sampled poses, and numerical integration written here (RK4 of the
//! Hill equations, quaternion differences in `f64`), never against the
//! library's own formulas.

#[path = "../examples/common/scenario.rs"]
mod scenario;

use dqrrt::trajectory::{MAX_SAMPLES, cw_propagate, cw_transfer};
use dqrrt::{
    EdgeEffort, EdgeTiming, Linear, Node, Orbit, Planner, Pose, Problem, Quat, RateLimits, Real,
    Sample, Steering, Trajectory, TrajectoryError, TwoImpulse, Vec3,
};
use scenario::Scenario;

const STEERINGS: [Steering; 2] = [Steering::Screw, Steering::Decoupled];

fn load(name: &str) -> Scenario {
    let text = scenario::ALL
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| *t)
        .unwrap_or_else(|| panic!("no scenario {name}"));
    Scenario::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The best path of `sc` after `iterations` (linear index, seed `seed`).
fn plan<R: Real>(sc: &Scenario, steering: Steering, seed: u64, iterations: u32) -> Vec<Pose<R>> {
    let zones = sc.spheres::<R>();
    let (bounds, start, goal, goal_tolerance) = sc.parts::<R>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let mut nodes = vec![Node::<R>::EMPTY; sc.planner.max_nodes];
    let config = sc.config::<R>(steering, seed);
    let mut p: Planner<'_, R, Linear> = Planner::new(problem, config, &mut nodes, Linear)
        .unwrap_or_else(|e| panic!("{}: {e}", sc.name));
    let mut done = 0;
    while done < iterations || !p.progress().solved {
        p.run(100);
        done += 100;
        assert!(done < 20 * iterations.max(1000), "{}: unsolved", sc.name);
    }
    let mut path = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
    let n = p
        .path(&mut path)
        .unwrap_or_else(|e| panic!("{}: {e}", sc.name));
    path.truncate(n);
    path
}

fn timed<'a, R: Real>(
    path: &'a [Pose<R>],
    steering: Steering,
    limits: RateLimits<R>,
    edges: &'a mut Vec<EdgeTiming<R>>,
) -> Trajectory<'a, R> {
    edges.clear();
    edges.resize(path.len().saturating_sub(1), EdgeTiming::default());
    Trajectory::new(path, steering, limits, edges).unwrap_or_else(|e| panic!("{e}"))
}

fn pose(t: [f64; 3], q: [f64; 4]) -> Pose<f64> {
    Pose::try_new(Vec3::from_array(t), Quat::from_array(q)).unwrap_or(Pose::IDENTITY)
}

fn about_z(angle: f64) -> [f64; 4] {
    [(angle / 2.0).cos(), 0.0, 0.0, (angle / 2.0).sin()]
}

fn orbit_400km() -> Orbit<f64> {
    // n = sqrt(mu / a^3), computed here
    let a: f64 = 6_378_137.0 + 400e3;
    Orbit::new((3.986004418e14 / (a * a * a)).sqrt()).unwrap_or_else(|e| panic!("{e}"))
}

// --- quaternion arithmetic of the tests' own, in f64 ---------------------

fn v64<R: Real>(v: Vec3<R>) -> [f64; 3] {
    [v.x.to_f64(), v.y.to_f64(), v.z.to_f64()]
}

fn q64<R: Real>(q: Quat<R>) -> [f64; 4] {
    [q.w.to_f64(), q.x.to_f64(), q.y.to_f64(), q.z.to_f64()]
}

fn qmul(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}

fn qconj(a: [f64; 4]) -> [f64; 4] {
    [a[0], -a[1], -a[2], -a[3]]
}

/// The world-frame rotation vector (axis times angle) taking `a` to `b`:
/// `log(b a*)`, on the short way.
fn rotvec(a: [f64; 4], b: [f64; 4]) -> [f64; 3] {
    let mut r = qmul(b, qconj(a));
    if r[0] < 0.0 {
        r = [-r[0], -r[1], -r[2], -r[3]];
    }
    let s = norm([r[1], r[2], r[3]]);
    if s == 0.0 {
        return [0.0; 3];
    }
    let angle = 2.0 * s.atan2(r[0]);
    [r[1] / s * angle, r[2] / s * angle, r[3] / s * angle]
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn axpy(k: f64, x: [f64; 3], y: [f64; 3]) -> [f64; 3] {
    [k * x[0] + y[0], k * x[1] + y[1], k * x[2] + y[2]]
}

// --- finite differences of sampled poses ----------------------------------

/// The largest of `speed / v_max`, `rate / w_max`, `accel / a_max` and
/// `angular accel / alpha_max` estimated by finite differences of the poses
/// at `t = k h` (the samples of `state_at`), each minus its rounding noise
/// (`noise` m of position error per sample), as `[v, w, a, alpha]`.
///
/// A first difference is the mean of the velocity over its interval and a
/// second difference a weighted mean (unit mass, non-negative kernel) of the
/// acceleration over two intervals, for any C1 motion with a piecewise
/// continuous second derivative, so neither exceeds the largest true value.
/// Each edge turns about one fixed axis, so the rotation vector between two
/// samples is the integral of the angular velocity (around a node, where
/// the axis changes, the body is at rest and the error is second order).
fn fd_ratios<R: Real>(tr: &Trajectory<'_, R>, h: f64, noise: f64) -> [f64; 4] {
    let l = tr.limits();
    let (vm, wm, am, alm) = (
        l.v_max.to_f64(),
        l.w_max.to_f64(),
        l.a_max.to_f64(),
        l.alpha_max.to_f64(),
    );
    let steps = (tr.duration().to_f64() / h).floor() as usize;
    let mut p: Vec<[f64; 3]> = Vec::with_capacity(steps + 1);
    let mut q: Vec<[f64; 4]> = Vec::with_capacity(steps + 1);
    for k in 0..=steps {
        let s = tr
            .state_at(R::from_f64(k as f64 * h), None)
            .unwrap_or_else(|e| panic!("{e}"));
        p.push(v64(s.pose.translation));
        q.push(q64(s.pose.rotation));
    }
    let mut worst = [0.0f64; 4];
    let mut prev_w: Option<[f64; 3]> = None;
    for k in 0..steps {
        let v = norm(sub(p[k + 1], p[k])) / h;
        worst[0] = worst[0].max((v - 2.0 * noise / h) / vm);
        let w = rotvec(q[k], q[k + 1]).map(|x| x / h);
        worst[1] = worst[1].max(norm(w) / wm);
        if k >= 1 {
            let a = norm(axpy(
                -2.0,
                p[k],
                [
                    p[k + 1][0] + p[k - 1][0],
                    p[k + 1][1] + p[k - 1][1],
                    p[k + 1][2] + p[k - 1][2],
                ],
            )) / (h * h);
            worst[2] = worst[2].max((a - 4.0 * noise / (h * h)) / am);
        }
        if let Some(pw) = prev_w {
            let alpha = norm(sub(w, pw)) / h;
            worst[3] = worst[3].max(alpha / alm);
        }
        prev_w = Some(w);
    }
    worst
}

// --- timing ------------------------------------------------------------------

/// The closed-form rest-to-rest trapezoid: distance `d` at peak rate `v`
/// and acceleration `a` takes `d/v + v/a`, or `2 sqrt(d/a)` when it never
/// reaches `v` (`d < v^2/a`); the position at `t` is the integral of the
/// speed.
fn trapezoid(d: f64, v: f64, a: f64) -> (f64, impl Fn(f64) -> f64) {
    let peak = v.min((a * d).sqrt());
    let ramp = peak / a;
    let total = if d >= v * v / a {
        d / v + v / a
    } else {
        2.0 * (d / a).sqrt()
    };
    let at = move |t: f64| {
        if t <= ramp {
            0.5 * a * t * t
        } else if t <= total - ramp {
            0.5 * a * ramp * ramp + peak * (t - ramp)
        } else {
            let r = total - t;
            d - 0.5 * a * r * r
        }
    };
    (total, at)
}

#[test]
fn a_straight_edge_is_the_closed_form_trapezoid() {
    let lim = RateLimits {
        v_max: 0.1,
        w_max: 0.02,
        a_max: 0.01,
        alpha_max: 0.002,
    };
    let dir = [0.6, -0.48, 0.64];
    // v^2 / a = 1 m: triangles below, trapezoids above
    for d in [0.05, 0.5, 0.999, 1.0, 1.5, 8.0, 120.0] {
        for steering in STEERINGS {
            let q = [0.9, 0.1, -0.3, 0.2];
            let path = [
                pose([1.0, 2.0, 3.0], q),
                pose([1.0 + d * dir[0], 2.0 + d * dir[1], 3.0 + d * dir[2]], q),
            ];
            let mut edges = Vec::new();
            let tr = timed(&path, steering, lim, &mut edges);
            let (total, at) = trapezoid(d, lim.v_max, lim.a_max);
            let err = (tr.duration() - total).abs() / total;
            assert!(
                err < 1e-12,
                "d={d} {steering:?}: {} vs {total}",
                tr.duration()
            );
            for k in 0..=200 {
                let t = total * f64::from(k) / 200.0;
                let s = tr.state_at(t, None).unwrap_or_else(|e| panic!("{e}"));
                let moved = norm(sub(v64(s.pose.translation), [1.0, 2.0, 3.0]));
                assert!((moved - at(t)).abs() < 1e-9 * (1.0 + d), "d={d} t={t}");
            }
        }
    }
    // a turn in place: the same profile in the angle, under w_max, alpha_max
    for angle in [0.1, 0.2, 1.0, 3.0] {
        for steering in STEERINGS {
            let path = [
                pose([5.0, 5.0, 5.0], about_z(0.3)),
                pose([5.0, 5.0, 5.0], about_z(0.3 + angle)),
            ];
            let mut edges = Vec::new();
            let tr = timed(&path, steering, lim, &mut edges);
            let (total, _) = trapezoid(angle, lim.w_max, lim.alpha_max);
            assert!((tr.duration() - total).abs() < 1e-12 * total, "{angle}");
        }
    }
    // and in f32 (to its precision)
    let path32 = [
        Pose::<f32> {
            translation: Vec3::new(0.0, 0.0, 0.0),
            rotation: Quat::IDENTITY,
        },
        Pose {
            translation: Vec3::new(8.0, 0.0, 0.0),
            rotation: Quat::IDENTITY,
        },
    ];
    let lim32 = RateLimits::<f32>::scenario_defaults();
    let mut edges = Vec::new();
    let tr = timed(&path32, Steering::Screw, lim32, &mut edges);
    // 8 m at 0.1 m/s and 0.01 m/s^2: 8/0.1 + 0.1/0.01 = 90 s (the timing
    // is 64 eps slower than the limits, 8e-6 relative in f32)
    assert!(
        (f64::from(tr.duration()) - 90.0).abs() < 2e-5 * 90.0,
        "{}",
        tr.duration()
    );
}

#[test]
fn every_scenario_trajectory_respects_the_four_limits() {
    for (name, _) in scenario::ALL {
        let sc = load(name);
        let iterations = if name == "scale-50k" { 1500 } else { 1000 };
        for steering in STEERINGS {
            let path = plan::<f64>(&sc, steering, 1, iterations);
            let mut edges = Vec::new();
            let tr = timed(&path, steering, sc.rate_limits(), &mut edges);
            let far = path
                .iter()
                .map(|p| norm(v64(p.translation)))
                .fold(0.0, f64::max);
            let r = fd_ratios(&tr, 0.05, 4.0 * f64::EPSILON * (1.0 + far));
            for (k, what) in ["v", "w", "a", "alpha"].iter().enumerate() {
                assert!(
                    r[k] <= 1.0 + 1e-7,
                    "{name} {steering:?}: {what} at {}",
                    r[k]
                );
            }
            // the timing is not needlessly slow: some limit is reached
            let top = r.iter().copied().fold(0.0, f64::max);
            assert!(top > 0.99, "{name} {steering:?}: {r:?}");
        }
    }
    // f32 poses round to about 1e-5 m here: differences over 2 s
    let sc = load("multi-obstacle-3d");
    for steering in STEERINGS {
        let path = plan::<f32>(&sc, steering, 2, 1000);
        let mut edges = Vec::new();
        let tr = timed(&path, steering, sc.rate_limits(), &mut edges);
        let r = fd_ratios(&tr, 2.0, 1e-4);
        assert!(
            r.iter().all(|&x| x <= 1.0 + 1e-4),
            "f32 {steering:?}: {r:?}"
        );
    }
}

/// A quarter turn about an axis 10 m from the body origin: the origin moves
/// on a circle of radius 10 m, and with a generous speed limit the
/// acceleration limit binds through the centripetal term `v^2 / rho`.
#[test]
fn a_circle_edge_is_held_by_its_centripetal_acceleration() {
    let rho = 10.0;
    let theta = std::f64::consts::FRAC_PI_2;
    // rotate about z through (rho, 0, 0): the origin goes to (rho, -rho, 0)
    let end = [rho - rho * theta.cos(), -rho * theta.sin(), 0.0];
    let path = [
        pose([0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0]),
        pose(end, about_z(theta)),
    ];
    let lim = RateLimits {
        v_max: 1.0,
        w_max: 1.0,
        a_max: 0.01,
        alpha_max: 1.0,
    };
    let mut edges = Vec::new();
    let tr = timed(&path, Steering::Screw, lim, &mut edges);
    let h = 0.01;
    let steps = (tr.duration() / h) as usize;
    let mut top_speed: f64 = 0.0;
    let mut prev = [0.0; 3];
    for k in 0..=steps {
        let s = tr
            .state_at(k as f64 * h, None)
            .unwrap_or_else(|e| panic!("{e}"));
        let p = v64(s.pose.translation);
        // on the circle about (rho, 0, 0)
        assert!((norm(sub(p, [rho, 0.0, 0.0])) - rho).abs() < 1e-9);
        if k > 0 {
            top_speed = top_speed.max(norm(sub(p, prev)) / h);
        }
        prev = p;
    }
    // cruising on the circle needs v^2 / rho <= a_max
    let bound = (lim.a_max * rho).sqrt();
    assert!(top_speed <= bound * (1.0 + 1e-9), "{top_speed} > {bound}");
    assert!(top_speed > 0.5 * bound, "{top_speed}");
    let r = fd_ratios(&tr, 0.01, 1e-14);
    assert!(r[2] <= 1.0 + 1e-7 && r[2] > 0.99, "{r:?}");
    assert!(r[0] < 0.5, "the speed limit is not what binds: {r:?}");
}

/// The fastest feasible trapezoid, by brute force over the peak rate: the
/// largest ramp rate `A` at peak rate `V` keeps `theta A <= alpha_max` and
/// `sqrt(kappa^2 V^4 + L^2 A^2) <= a_max`, with `L`, `theta` and `kappa`
/// measured here by finite differences of the edge's poses in `s`.
#[test]
fn a_screw_timing_is_the_fastest_trapezoid_within_the_limits() {
    let lim = RateLimits {
        v_max: 0.1,
        w_max: 0.02,
        a_max: 0.01,
        alpha_max: 0.002,
    };
    let mut rng = dqrrt::Rng::new(11);
    let (lo, hi) = (Vec3::new(-10.0, -10.0, -10.0), Vec3::new(10.0, 10.0, 10.0));
    for case in 0..40 {
        let a = Pose {
            translation: rng.point_in_box(lo, hi),
            rotation: rng.rotation(),
        };
        let b = Pose {
            translation: rng.point_in_box(lo, hi),
            rotation: rng.rotation(),
        };
        let path = [a, b];
        let edge = dqrrt::Edge::new(Steering::Screw, &a, &b);
        let ds = 1e-4;
        let at = |s: f64| v64(edge.at(s).translation);
        let len = norm(sub(at(0.5 + ds), at(0.5 - ds))) / (2.0 * ds);
        let kappa = norm(axpy(-2.0, at(0.5), axpy(1.0, at(0.5 + ds), at(0.5 - ds)))) / (ds * ds);
        let theta = norm(rotvec(
            q64(edge.at(0.0).rotation),
            q64(edge.at(1.0).rotation),
        ));
        let vcap = (lim.v_max / len)
            .min(lim.w_max / theta)
            .min((lim.a_max / kappa).sqrt());
        let best = (1..100_000)
            .map(|i| {
                let v = vcap * f64::from(i) / 100_000.0;
                let root = (lim.a_max.powi(2) - kappa.powi(2) * v.powi(4))
                    .max(0.0)
                    .sqrt();
                let acc = (lim.alpha_max / theta).min(root / len);
                if v * v <= acc {
                    1.0 / v + v / acc
                } else {
                    2.0 / acc.sqrt()
                }
            })
            .fold(f64::INFINITY, f64::min);
        let mut edges = Vec::new();
        let tr = timed(&path, Steering::Screw, lim, &mut edges);
        let t = tr.duration();
        assert!(t <= best * (1.0 + 1e-6), "case {case}: {t} vs {best}");
        assert!(t >= best * (1.0 - 1e-4), "case {case}: {t} vs {best}");
        let r = fd_ratios(&tr, 0.02, 1e-14);
        assert!(r.iter().all(|&x| x <= 1.0 + 1e-6), "case {case}: {r:?}");
    }
}

// --- samples -----------------------------------------------------------------

#[test]
fn samples_are_the_grid_plus_every_edge_end() {
    let sc = load("rendezvous-hold-point");
    let orbit = sc.orbit_of::<f64>().unwrap_or_else(|e| panic!("{e}"));
    for steering in STEERINGS {
        let path = plan::<f64>(&sc, steering, 3, 600);
        let mut edges = Vec::new();
        let tr = timed(&path, steering, sc.rate_limits(), &mut edges);
        for dt in [0.7, 5.0, 1e4] {
            let n = tr.sample_len(dt).unwrap_or_else(|e| panic!("{e}"));
            let mut out = vec![Sample::default(); n + 3];
            assert_eq!(tr.sample(dt, orbit.as_ref(), &mut out), Ok(n));
            // the count: t = 0, the multiples of dt inside each edge, its end
            let mut want = 1;
            let mut t0 = 0.0;
            for e in tr.edges() {
                let t1 = t0 + e.duration;
                want += (0..)
                    .map(|k| f64::from(k) * dt)
                    .take_while(|&t| t < t1)
                    .filter(|&t| t > t0)
                    .count()
                    + 1;
                t0 = t1;
            }
            assert_eq!(n, want, "dt={dt}");
            assert_eq!(out[n], Sample::default(), "nothing past n");
            assert_eq!(out[0].t, 0.0);
            assert_eq!(out[0].pose, path[0]);
            assert_eq!(out[n - 1].t, tr.duration());
            let mut node = 1;
            for (i, w) in out[..n].windows(2).enumerate() {
                assert!(w[1].t >= w[0].t, "time order at {i}");
                // no jump from q to -q
                assert!(
                    w[0].pose.rotation.dot(w[1].pose.rotation) > 0.0,
                    "sign at {i}"
                );
            }
            for s in &out[..n] {
                // rows at the nodes are the nodes, at rest
                if node < path.len()
                    && s.t == tr.edges()[node - 1].start + tr.edges()[node - 1].duration
                {
                    let p = path[node];
                    if s.pose.translation == p.translation {
                        let q = s.pose.rotation;
                        assert!(q == p.rotation || q == -p.rotation, "node {node}");
                        assert_eq!(norm(v64(s.velocity)), 0.0);
                        assert_eq!(norm(v64(s.angular_velocity)), 0.0);
                        node += 1;
                    }
                }
            }
            assert_eq!(node, path.len(), "dt={dt}: every node is a row");
        }
    }
}

// --- dynamics ------------------------------------------------------------------

/// `x'' = 3 n^2 x + 2 n y' + u_x`, `y'' = -2 n x' + u_y`,
/// `z'' = -n^2 z + u_z`: the derivative of the state `(r, v)`.
fn hill(n: f64, r: [f64; 3], v: [f64; 3], u: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    (
        v,
        [
            3.0 * n * n * r[0] + 2.0 * n * v[1] + u[0],
            -2.0 * n * v[0] + u[1],
            -n * n * r[2] + u[2],
        ],
    )
}

/// One RK4 step of the Hill equations with control `u(t)`.
fn rk4(
    n: f64,
    r: [f64; 3],
    v: [f64; 3],
    t: f64,
    h: f64,
    u: impl Fn(f64) -> [f64; 3],
) -> ([f64; 3], [f64; 3]) {
    let (k1r, k1v) = hill(n, r, v, u(t));
    let (k2r, k2v) = hill(
        n,
        axpy(h / 2.0, k1r, r),
        axpy(h / 2.0, k1v, v),
        u(t + h / 2.0),
    );
    let (k3r, k3v) = hill(
        n,
        axpy(h / 2.0, k2r, r),
        axpy(h / 2.0, k2v, v),
        u(t + h / 2.0),
    );
    let (k4r, k4v) = hill(n, axpy(h, k3r, r), axpy(h, k3v, v), u(t + h));
    let comb = |x: [f64; 3], a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3]| {
        let mut o = x;
        for i in 0..3 {
            o[i] += h / 6.0 * (a[i] + 2.0 * b[i] + 2.0 * c[i] + d[i]);
        }
        o
    };
    (comb(r, k1r, k2r, k3r, k4r), comb(v, k1v, k2v, k3v, k4v))
}

/// Integrating the Hill equations with the trajectory's control from its
/// start state (at rest) flies the trajectory: positions within 1e-6 m
/// over the whole path (RK4 steps of at most 0.5 s, restarted at every
/// phase boundary, where the control jumps; the control at a boundary is
/// taken 1e-9 s inside the step).
#[test]
fn rk4_with_the_control_reproduces_the_positions() {
    let orbit = orbit_400km();
    let n = orbit.mean_motion;
    for name in ["multi-obstacle-3d", "rendezvous-hold-point"] {
        let sc = load(name);
        for steering in STEERINGS {
            let path = plan::<f64>(&sc, steering, 1, 1000);
            let mut edges = Vec::new();
            let tr = timed(&path, steering, sc.rate_limits(), &mut edges);
            let u_at = |t: f64| {
                v64(tr
                    .state_at(t, Some(&orbit))
                    .map(|s| s.control)
                    .unwrap_or(Vec3::ZERO))
            };
            let mut breaks = vec![0.0];
            for e in tr.edges() {
                breaks.extend([
                    e.start + e.ramp,
                    e.start + e.ramp + e.cruise,
                    e.start + e.duration,
                ]);
            }
            let mut r = v64(path[0].translation);
            let mut v = [0.0; 3];
            let mut worst: f64 = 0.0;
            for w in breaks.windows(2) {
                let (a, b) = (w[0], w[1]);
                if !(b > a) {
                    continue;
                }
                let steps = ((b - a) / 0.5).ceil().max(1.0) as usize;
                let h = (b - a) / steps as f64;
                for k in 0..steps {
                    let t = a + h * k as f64;
                    let eps = 1e-9;
                    let u = |x: f64| u_at(x.clamp(a + eps, b - eps));
                    (r, v) = rk4(n, r, v, t, h, u);
                    let want = tr.state_at(t + h, None).unwrap_or_else(|e| panic!("{e}"));
                    worst = worst.max(norm(sub(r, v64(want.pose.translation))));
                }
            }
            assert!(worst < 1e-6, "{name} {steering:?}: {worst} m");
            let end = v64(path[path.len() - 1].translation);
            assert!(
                norm(sub(r, end)) < 1e-6 && norm(v) < 1e-9,
                "{name} {steering:?}"
            );
        }
    }
}

/// The Hill frame's conventions, on motions whose control is known: a
/// body turning in place on V-bar needs none, on R-bar `-3 n^2 x`, across
/// track `+n^2 z`, for as long as the turn takes.
#[test]
fn holding_a_point_costs_what_the_hill_frame_says() {
    let orbit = orbit_400km();
    let n = orbit.mean_motion;
    let lim = RateLimits::scenario_defaults();
    for (at, want) in [
        ([0.0, 50.0, 0.0], [0.0, 0.0, 0.0]),
        ([10.0, 0.0, 0.0], [-3.0 * n * n * 10.0, 0.0, 0.0]),
        ([0.0, 0.0, 5.0], [0.0, 0.0, n * n * 5.0]),
    ] {
        for steering in STEERINGS {
            let path = [pose(at, about_z(0.0)), pose(at, about_z(2.0))];
            let mut edges = Vec::new();
            let tr = timed(&path, steering, lim, &mut edges);
            for k in 0..=50 {
                let s = tr
                    .state_at(tr.duration() * f64::from(k) / 50.0, Some(&orbit))
                    .unwrap_or_else(|e| panic!("{e}"));
                assert!(norm(sub(v64(s.control), want)) < 1e-15, "{at:?}");
            }
            let mut out = [EdgeEffort::default()];
            let e = tr
                .effort(&orbit, &mut out)
                .unwrap_or_else(|e| panic!("{e}"));
            let dv = norm(want) * tr.duration();
            assert!(
                (e.delta_v - dv).abs() <= 1e-12 * (1.0 + dv),
                "{} vs {dv}",
                e.delta_v
            );
            assert!((e.peak_control - norm(want)).abs() < 1e-15);
            assert_eq!(out[0].delta_v, e.delta_v);
        }
    }
}

/// The effort's quadrature against a fine trapezoid rule of `|u|` over
/// the trajectory's states (0.01 s, each phase on its own, since `u` jumps
/// where the profile switches), and its peak against theirs.
#[test]
fn delta_v_is_the_integral_of_the_control() {
    let orbit = orbit_400km();
    for name in ["multi-obstacle-3d", "rendezvous-hold-point"] {
        let sc = load(name);
        for steering in STEERINGS {
            let path = plan::<f64>(&sc, steering, 4, 800);
            let mut edges = Vec::new();
            let tr = timed(&path, steering, sc.rate_limits(), &mut edges);
            let mut per = vec![EdgeEffort::default(); tr.edges().len()];
            let e = tr
                .effort(&orbit, &mut per)
                .unwrap_or_else(|e| panic!("{e}"));
            let sum: f64 = per.iter().map(|x| x.delta_v).sum();
            assert!((sum - e.delta_v).abs() < 1e-12 * e.delta_v);
            let (mut dv, mut peak) = (0.0, 0.0f64);
            for (i, edge) in tr.edges().iter().enumerate() {
                // the control jumps where the profile switches: one rule per
                // phase, its ends taken 1e-9 s inside
                let (r, c, d) = (edge.ramp, edge.cruise, edge.duration);
                let mut edge_dv = 0.0;
                for (a, b) in [(0.0, r), (r, r + c), (r + c, d)] {
                    if !(b > a) {
                        continue;
                    }
                    let steps = ((b - a) / 0.01).ceil() as usize;
                    let h = (b - a) / steps as f64;
                    for k in 0..=steps {
                        let t = edge.start + (a + h * k as f64).clamp(a + 1e-9, b - 1e-9);
                        let s = tr
                            .state_at(t, Some(&orbit))
                            .unwrap_or_else(|e| panic!("{e}"));
                        let u = norm(v64(s.control));
                        let w = if k == 0 || k == steps { 0.5 } else { 1.0 };
                        edge_dv += w * h * u;
                        peak = peak.max(u);
                    }
                }
                let rel = (edge_dv - per[i].delta_v).abs() / per[i].delta_v;
                assert!(rel < 1e-8, "{name} {steering:?} edge {i}: {rel}");
                dv += edge_dv;
            }
            assert!((dv - e.delta_v).abs() < 1e-8 * dv, "{name} {steering:?}");
            assert!(
                e.peak_control >= peak * (1.0 - 1e-9),
                "{} vs {peak}",
                e.peak_control
            );
            assert!(
                e.peak_control <= peak * (1.0 + 1e-9),
                "{} vs {peak}",
                e.peak_control
            );
        }
    }
}

// --- the Clohessy-Wiltshire reference -------------------------------------------

/// RK4 of the unforced Hill equations for `t` seconds in `steps` steps.
fn coast(n: f64, r: [f64; 3], v: [f64; 3], t: f64, steps: usize) -> ([f64; 3], [f64; 3]) {
    let h = t / steps as f64;
    let (mut r, mut v) = (r, v);
    for k in 0..steps {
        (r, v) = rk4(n, r, v, h * k as f64, h, |_| [0.0; 3]);
    }
    (r, v)
}

#[test]
fn the_cw_transfer_matches_a_numerically_integrated_one() {
    let orbit = orbit_400km();
    let n = orbit.mean_motion;
    let period = 2.0 * std::f64::consts::PI / n;
    let mut rng = dqrrt::Rng::new(5);
    let (lo, hi) = (
        Vec3::new(-200.0, -200.0, -200.0),
        Vec3::new(200.0, 200.0, 200.0),
    );
    let (vlo, vhi) = (Vec3::new(-0.2, -0.2, -0.2), Vec3::new(0.2, 0.2, 0.2));
    for case in 0..60 {
        let (r0, rf) = (rng.point_in_box(lo, hi), rng.point_in_box(lo, hi));
        let (v0, vf) = if case % 2 == 0 {
            (Vec3::ZERO, Vec3::ZERO)
        } else {
            (rng.point_in_box(vlo, vhi), rng.point_in_box(vlo, vhi))
        };
        // from a minute to 1.3 periods, past the first singular durations
        let t = 60.0 + rng.unit::<f64>() * 1.3 * period;
        let Ok(imp) = cw_transfer(&orbit, r0, v0, rf, vf, t) else {
            continue;
        };
        let (r, v) = coast(n, v64(r0), v64(v0 + imp.dv1), t, 20_000);
        let scale = 1.0 + norm(v64(r0)) + norm(v64(rf));
        assert!(
            norm(sub(r, v64(rf))) < 1e-7 * scale,
            "case {case}: {:?}",
            sub(r, v64(rf))
        );
        let arrive = axpy(1.0, v, v64(imp.dv2));
        assert!(norm(sub(arrive, v64(vf))) < 1e-9, "case {case}");
        // the closed-form propagation agrees with the integration too
        let (pr, pv) = cw_propagate(&orbit, r0, v0, t).unwrap_or_else(|e| panic!("{e}"));
        let (ir, iv) = coast(n, v64(r0), v64(v0), t, 20_000);
        assert!(norm(sub(v64(pr), ir)) < 1e-7 * scale && norm(sub(v64(pv), iv)) < 1e-10);
    }
    // the path-level reference: rest to rest between nodes, edge durations
    let sc = load("rendezvous-hold-point");
    let path = plan::<f64>(&sc, Steering::Screw, 1, 800);
    let mut edges = Vec::new();
    let tr = timed(&path, Steering::Screw, sc.rate_limits(), &mut edges);
    let mut imps = vec![TwoImpulse::default(); tr.edges().len()];
    let total = tr
        .cw_reference(&orbit, &mut imps)
        .unwrap_or_else(|e| panic!("{e}"));
    let mut sum = 0.0;
    for (i, (e, imp)) in tr.edges().iter().zip(&imps).enumerate() {
        let (r, v) = coast(n, v64(path[i].translation), v64(imp.dv1), e.duration, 5_000);
        assert!(
            norm(sub(r, v64(path[i + 1].translation))) < 1e-7,
            "edge {i}"
        );
        assert!(norm(axpy(1.0, v, v64(imp.dv2))) < 1e-10, "edge {i}");
        sum += norm(v64(imp.dv1)) + norm(v64(imp.dv2));
    }
    assert!((sum - total).abs() < 1e-12 * total);
}

/// `8 - 8 cos x - 3 x sin x`, the in-plane determinant of `n Phi_rv`.
fn in_plane_det(x: f64) -> f64 {
    8.0 - 8.0 * x.cos() - 3.0 * x * x.sin()
}

#[test]
fn singular_transfer_durations_are_refused() {
    let orbit = orbit_400km();
    let n = orbit.mean_motion;
    // the in-plane root between 8 and 9.5 rad, by bisection
    let (mut a, mut b) = (8.0, 9.5);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if in_plane_det(a) * in_plane_det(m) <= 0.0 {
            b = m;
        } else {
            a = m;
        }
    }
    let root = 0.5 * (a + b);
    let pi = std::f64::consts::PI;
    let r0 = Vec3::new(10.0, -20.0, 5.0);
    let rf = Vec3::new(-30.0, 40.0, 2.0);
    let z = Vec3::ZERO;
    for x in [pi, 2.0 * pi, root, 4.0 * pi] {
        let got = cw_transfer(&orbit, r0, z, rf, z, x / n);
        assert_eq!(
            got,
            Err(TrajectoryError::TransferSingular { edge: 0 }),
            "nT = {x}"
        );
    }
    for t in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(cw_transfer(&orbit, r0, z, rf, z, t).is_err(), "T = {t}");
    }
    // a little way off, the transfer is computed (and is large)
    for x in [
        pi * (1.0 + 1e-3),
        2.0 * pi * (1.0 - 1e-3),
        root * (1.0 + 1e-3),
    ] {
        let got = cw_transfer(&orbit, r0, z, rf, z, x / n).unwrap_or_else(|e| panic!("{x}: {e}"));
        assert!(got.delta_v().is_finite());
    }
    assert_eq!(
        cw_transfer(&orbit, Vec3::new(f64::NAN, 0.0, 0.0), z, rf, z, 100.0),
        Err(TrajectoryError::StateInvalid)
    );
}

#[test]
fn the_orbit_at_400_km() {
    let o = Orbit::<f64>::circular_at_altitude(400e3).unwrap_or_else(|e| panic!("{e}"));
    assert!((o.mean_motion - orbit_400km().mean_motion).abs() < 1e-18);
    // 92.6 minutes
    assert!(
        (o.period() / 60.0 - 92.56).abs() < 0.01,
        "{}",
        o.period() / 60.0
    );
    let o32 = Orbit::<f32>::circular_at_altitude(400e3).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(o32.mean_motion, o.mean_motion as f32);
}

// --- bad inputs: a clear error, nothing written ------------------------------------

fn two_poses() -> [Pose<f64>; 2] {
    [
        pose([0.0, 0.0, 0.0], about_z(0.0)),
        pose([5.0, 1.0, 0.0], about_z(1.0)),
    ]
}

const SENTINEL: EdgeTiming<f64> = EdgeTiming {
    start: -7.0,
    duration: -7.0,
    ramp: -7.0,
    cruise: -7.0,
    peak_rate: -7.0,
    accel: -7.0,
    length: -7.0,
    angle: -7.0,
    curvature: -7.0,
    orientation_sign: -7.0,
    peak_speed: -7.0,
};

#[test]
fn non_positive_or_non_finite_limits_are_refused() {
    let path = two_poses();
    let good = RateLimits::<f64>::scenario_defaults();
    for bad in [0.0, -0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for (k, want) in [
            TrajectoryError::SpeedLimitInvalid,
            TrajectoryError::RateLimitInvalid,
            TrajectoryError::AccelerationLimitInvalid,
            TrajectoryError::AngularAccelerationLimitInvalid,
        ]
        .into_iter()
        .enumerate()
        {
            let mut lim = good;
            match k {
                0 => lim.v_max = bad,
                1 => lim.w_max = bad,
                2 => lim.a_max = bad,
                _ => lim.alpha_max = bad,
            }
            let mut edges = [SENTINEL; 2];
            let got =
                Trajectory::new(&path, Steering::Screw, lim, &mut edges).map(|t| t.duration());
            assert_eq!(got, Err(want), "{bad}");
            assert_eq!(edges, [SENTINEL; 2], "nothing written");
        }
    }
    // the same limits, valid, then work on the same buffer
    let mut edges = [SENTINEL; 2];
    assert!(Trajectory::new(&path, Steering::Screw, good, &mut edges).is_ok());
    assert!(edges[0].duration > 0.0 && edges[1] == SENTINEL);
    // limits so far from the path's scale that the duration overflows
    let tiny = RateLimits {
        v_max: 1e-300,
        w_max: 1e-300,
        a_max: 1e-300,
        alpha_max: 1e-300,
    };
    let far = [
        pose([0.0; 3], about_z(0.0)),
        pose([1e300, 0.0, 0.0], about_z(0.0)),
    ];
    let mut edges = [SENTINEL; 1];
    let got = Trajectory::new(&far, Steering::Decoupled, tiny, &mut edges).map(|t| t.duration());
    assert_eq!(got, Err(TrajectoryError::TimingOverflow { edge: 0 }));
    assert_eq!(edges, [SENTINEL; 1]);
}

#[test]
fn an_orbit_with_non_positive_mean_motion_is_refused() {
    for bad in [0.0, -0.0, -1e-3, f64::NAN, f64::INFINITY, 1e-170, 1e160] {
        assert_eq!(
            Orbit::new(bad),
            Err(TrajectoryError::MeanMotionInvalid),
            "{bad}"
        );
    }
    for bad in [-1.0, f64::NAN, f64::INFINITY, 1e300] {
        assert_eq!(
            Orbit::<f64>::circular_at_altitude(bad),
            Err(TrajectoryError::AltitudeInvalid),
            "{bad}"
        );
    }
    // an orbit made by hand bypasses `new`: the trajectory's calls check it
    let path = two_poses();
    let mut edges = [EdgeTiming::default(); 1];
    let tr = Trajectory::new(
        &path,
        Steering::Screw,
        RateLimits::scenario_defaults(),
        &mut edges,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let n = tr.sample_len(1.0).unwrap_or(0);
    for bad in [-1e-3, 0.0, f64::NAN, 1e154] {
        let o = Orbit { mean_motion: bad };
        let mut out = vec![Sample::default(); n];
        assert_eq!(
            tr.sample(1.0, Some(&o), &mut out),
            Err(TrajectoryError::MeanMotionInvalid)
        );
        assert!(
            out.iter().all(|s| *s == Sample::default()),
            "nothing written"
        );
        let mut eff = [EdgeEffort {
            delta_v: -1.0,
            peak_control: -1.0,
        }];
        assert_eq!(
            tr.effort(&o, &mut eff),
            Err(TrajectoryError::MeanMotionInvalid)
        );
        assert_eq!(eff[0].delta_v, -1.0);
        let mut imp = [TwoImpulse::default()];
        assert_eq!(
            tr.cw_reference(&o, &mut imp),
            Err(TrajectoryError::MeanMotionInvalid)
        );
        assert_eq!(
            tr.state_at(1.0, Some(&o)),
            Err(TrajectoryError::MeanMotionInvalid)
        );
        if !(bad > 0.0) {
            assert!(cw_propagate(&o, Vec3::ZERO, Vec3::ZERO, 1.0).is_err());
        }
    }
}

#[test]
fn a_path_with_one_pose_is_refused() {
    let lim = RateLimits::<f64>::scenario_defaults();
    let one = [two_poses()[0]];
    for path in [&one[..], &[][..]] {
        let mut edges = [SENTINEL; 2];
        let got = Trajectory::new(path, Steering::Screw, lim, &mut edges).map(|t| t.duration());
        assert_eq!(got, Err(TrajectoryError::PathTooShort));
        assert_eq!(edges, [SENTINEL; 2]);
    }
    // a bad pose is named by its index
    let mut path = [two_poses()[0], two_poses()[1], two_poses()[1]];
    path[2].translation.y = f64::NAN;
    let mut edges = [SENTINEL; 2];
    let got = Trajectory::new(&path, Steering::Screw, lim, &mut edges).map(|t| t.duration());
    assert_eq!(got, Err(TrajectoryError::PoseInvalid { index: 2 }));
    path[2] = two_poses()[1];
    path[1].rotation = Quat::new(0.5, 0.0, 0.0, 0.0);
    let got = Trajectory::new(&path, Steering::Screw, lim, &mut edges).map(|t| t.duration());
    assert_eq!(got, Err(TrajectoryError::PoseInvalid { index: 1 }));
    assert_eq!(edges, [SENTINEL; 2]);
}

#[test]
fn a_non_positive_time_step_is_refused() {
    let path = two_poses();
    let mut edges = [EdgeTiming::default(); 1];
    let tr = Trajectory::new(
        &path,
        Steering::Screw,
        RateLimits::scenario_defaults(),
        &mut edges,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let mut out = vec![Sample::default(); 64];
    for dt in [0.0, -0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(
            tr.sample_len(dt),
            Err(TrajectoryError::TimeStepInvalid),
            "{dt}"
        );
        assert_eq!(
            tr.sample(dt, None, &mut out),
            Err(TrajectoryError::TimeStepInvalid)
        );
        assert_eq!(
            dqrrt::trajectory::validate_time_step(dt),
            Err(TrajectoryError::TimeStepInvalid)
        );
    }
    // a step so small that the samples would not fit the count
    let dt = tr.duration() / (MAX_SAMPLES as f64 * 2.0);
    assert_eq!(
        tr.sample(dt, None, &mut out),
        Err(TrajectoryError::TooManySamples)
    );
    assert!(
        out.iter().all(|s| *s == Sample::default()),
        "nothing written"
    );
}

#[test]
fn too_small_buffers_report_the_needed_length() {
    let sc = load("rendezvous-hold-point");
    let path = plan::<f64>(&sc, Steering::Screw, 1, 400);
    let edges_needed = path.len() - 1;
    let lim = sc.rate_limits();
    for len in [0, 1, edges_needed - 1] {
        let mut edges = vec![SENTINEL; len];
        let got = Trajectory::new(&path, Steering::Screw, lim, &mut edges).map(|t| t.duration());
        assert_eq!(
            got,
            Err(TrajectoryError::BufferTooSmall {
                needed: edges_needed
            })
        );
        assert!(edges.iter().all(|e| *e == SENTINEL));
    }
    let mut edges = vec![EdgeTiming::default(); edges_needed];
    let tr =
        Trajectory::new(&path, Steering::Screw, lim, &mut edges).unwrap_or_else(|e| panic!("{e}"));
    let orbit = orbit_400km();
    let needed = tr.sample_len(2.0).unwrap_or(0);
    for len in [0, 1, needed - 1] {
        let mut out = vec![Sample::default(); len];
        assert_eq!(
            tr.sample(2.0, Some(&orbit), &mut out),
            Err(TrajectoryError::BufferTooSmall { needed })
        );
        assert!(out.iter().all(|s| *s == Sample::default()));
    }
    let mut out = vec![Sample::default(); needed];
    assert_eq!(tr.sample(2.0, Some(&orbit), &mut out), Ok(needed));
    let n = tr.edges().len();
    let mut eff = vec![
        EdgeEffort {
            delta_v: -1.0,
            peak_control: -1.0
        };
        n - 1
    ];
    assert_eq!(
        tr.effort(&orbit, &mut eff),
        Err(TrajectoryError::BufferTooSmall { needed: n })
    );
    assert!(eff.iter().all(|e| e.delta_v == -1.0));
    let mut imp = vec![TwoImpulse::default(); n - 1];
    assert_eq!(
        tr.cw_reference(&orbit, &mut imp),
        Err(TrajectoryError::BufferTooSmall { needed: n })
    );
    assert!(imp.iter().all(|e| *e == TwoImpulse::default()));
}

/// The scenario reader's timing keys: defaults per missing limit, unknown
/// keys and ambiguous orbits refused, bad values left to the library.
#[test]
fn the_scenario_timing_keys() {
    let base = scenario::DEFAULT_SCENARIO.trim_end().trim_end_matches('}');
    let with = |extra: &str| Scenario::parse(&format!("{base}, {extra} }}"));
    let sc = with(r#""limits": {"v_max": 0.3}"#).unwrap_or_else(|e| panic!("{e}"));
    let d = RateLimits::<f64>::scenario_defaults();
    assert_eq!(sc.rate_limits::<f64>(), RateLimits { v_max: 0.3, ..d });
    assert_eq!(load("multi-obstacle-3d").rate_limits::<f64>(), d);
    assert!(with(r#""limits": {"vmax": 0.3}"#).is_err());
    assert!(with(r#""limits": 3"#).is_err());
    let sc = with(r#""orbit": {"mean_motion": 0.001}"#).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(sc.orbit_of::<f64>(), Ok(Some(Orbit { mean_motion: 0.001 })));
    assert!(with(r#""orbit": {"mean_motion": 0.001, "altitude_km": 400}"#).is_err());
    assert!(with(r#""orbit": {}"#).is_err());
    let sc = with(r#""orbit": {"mean_motion": -1}"#).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        sc.orbit_of::<f64>(),
        Err(TrajectoryError::MeanMotionInvalid)
    );
    let sc = with(r#""limits": {"a_max": 0}"#).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        sc.rate_limits::<f64>().validate(),
        Err(TrajectoryError::AccelerationLimitInvalid)
    );
    let rv = load("rendezvous-hold-point");
    let n = rv
        .orbit_of::<f64>()
        .ok()
        .flatten()
        .map_or(0.0, |o| o.mean_motion);
    assert!((n - orbit_400km().mean_motion).abs() < 1e-18, "{n}");
    assert!(rv.limits.is_some());
}

/// Any input, however extreme: every call either refuses it or returns
/// finite numbers (no NaN, no infinity, no panic). Magnitudes log-uniform
/// over most of each format's range, for the path, the limits, the orbit
/// and the step.
fn extreme_inputs<R: Real>(range: f64) -> usize {
    let mut rng = dqrrt::Rng::new(99);
    let mut mag = |lo: f64, hi: f64| -> R {
        let u: f64 = rng.unit();
        R::from_f64(10f64.powf(lo + (hi - lo) * u))
    };
    let mut rng2 = dqrrt::Rng::new(100);
    let mut accepted = 0;
    let one = R::ONE;
    for case in 0..400 {
        let scale = mag(-range, range);
        let mut path = Vec::new();
        for _ in 0..1 + case % 4 {
            let t = rng2.point_in_box(Vec3::new(-one, -one, -one), Vec3::new(one, one, one));
            path.push(Pose {
                translation: t.scale(scale),
                rotation: rng2.rotation(),
            });
        }
        if case % 7 == 0 && path.len() > 1 {
            path[1] = path[0]; // an edge that does not move
        }
        let r = 0.75 * range;
        let lim = RateLimits {
            v_max: mag(-r, r),
            w_max: mag(-r, r),
            a_max: mag(-r, r),
            alpha_max: mag(-r, r),
        };
        let orbit = Orbit::new(mag(-range / 2.0, range / 2.0)).ok();
        let mut edges = vec![EdgeTiming::default(); path.len()];
        let steering = STEERINGS[case % 2];
        let Ok(tr) = Trajectory::new(&path, steering, lim, &mut edges) else {
            continue;
        };
        accepted += 1;
        assert!(
            tr.duration().is_finite() && tr.duration() >= R::ZERO,
            "case {case}"
        );
        for e in tr.edges() {
            let all = [e.start, e.duration, e.ramp, e.cruise, e.peak_rate, e.accel];
            assert!(all.iter().all(|x| x.is_finite()), "case {case}: {e:?}");
        }
        let finite = |s: &Sample<R>| {
            s.t.is_finite()
                && s.pose.is_finite()
                && s.velocity.is_finite()
                && s.angular_velocity.is_finite()
                && s.control.is_finite()
        };
        for k in 0..=8u32 {
            let t = tr.duration() * R::from_u32(k) / R::from_f64(8.0);
            if let Ok(s) = tr.state_at(t, orbit.as_ref()) {
                assert!(finite(&s), "case {case}: {s:?}");
            }
        }
        let dt = tr.duration().max(R::MIN_POSITIVE) / mag(0.0, 3.0);
        if let Ok(n) = tr.sample_len(dt)
            && n <= 2000
        {
            let mut out = vec![Sample::default(); n];
            if let Ok(w) = tr.sample(dt, orbit.as_ref(), &mut out) {
                let bad = out[..w].iter().find(|s| !finite(s));
                assert!(bad.is_none(), "case {case}: {bad:?}");
            }
        }
        if let Some(o) = orbit.as_ref() {
            let mut eff = vec![EdgeEffort::default(); tr.edges().len()];
            if let Ok(e) = tr.effort(o, &mut eff) {
                assert!(
                    e.delta_v.is_finite() && e.peak_control.is_finite(),
                    "case {case}"
                );
            }
            let mut imp = vec![TwoImpulse::default(); tr.edges().len()];
            if let Ok(v) = tr.cw_reference(o, &mut imp) {
                assert!(v.is_finite(), "case {case}");
            }
        }
    }
    accepted
}

#[test]
fn extreme_inputs_are_refused_or_give_finite_numbers() {
    for accepted in [extreme_inputs::<f64>(200.0), extreme_inputs::<f32>(25.0)] {
        assert!(
            accepted > 50,
            "{accepted} of 400 accepted: the cases exercise little"
        );
    }
}
