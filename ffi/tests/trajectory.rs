//! The C API times, samples and costs a path exactly as the Rust API does:
//! every number the `dqrrt_trajectory_*`, `dqrrt_orbit_*`,
//! `dqrrt_rate_limits_*` and `dqrrt_cw_*` calls write has the bits of the
//! `dqrrt::Trajectory` (and `Orbit`, `cw_transfer`, `cw_propagate`) answer,
//! in both precisions and both steering modes: on the default scene's
//! planned path, on the rendezvous scene's with its orbit (400 km), and on
//! hundreds of extreme inputs, where every refusal is the Rust error's
//! status with its index. Field by field on both sides (`traj/mod.rs`).

#[path = "../../examples/common/scenario.rs"]
mod scenario;
mod traj;

use dqrrt::trajectory::{cw_propagate, cw_transfer};
use dqrrt::{
    EdgeEffort, EdgeTiming, Linear, Node, Orbit, Planner, Pose, Problem, Quat, RateLimits, Real,
    Sample, Steering, Trajectory, TrajectoryError, TwoImpulse, Vec3,
};
use dqrrt_ffi::*;
use scenario::Scenario;
use std::ffi::CStr;
use std::ptr::{null, null_mut};
use traj::*;

const STEERINGS: [Steering; 2] = [Steering::Screw, Steering::Decoupled];

fn load(name: &str) -> Scenario {
    let text = scenario::ALL
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| *t)
        .unwrap_or_else(|| panic!("no scenario {name}"));
    Scenario::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The best path of `sc` after its scenario's iterations (Rust API, linear
/// index; the C planner gives the same bits, `parity.rs`).
fn plan<R: Real>(sc: &Scenario, steering: Steering, seed: u64) -> Vec<Pose<R>> {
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
    let mut p: Planner<'_, R, Linear> =
        Planner::new(problem, config, &mut nodes, Linear).unwrap_or_else(|e| panic!("{e}"));
    p.run(sc.planner.max_iterations);
    assert!(p.progress().solved, "{}: unsolved", sc.name);
    let mut path = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
    let n = p.path(&mut path).unwrap_or_else(|e| panic!("{e}"));
    path.truncate(n);
    path
}

/// The C status name of a library error (the same name, screaming snake
/// case) and the index the C call reports with it.
fn expected(e: TrajectoryError) -> (String, Option<usize>) {
    let debug = format!("{e:?}");
    let variant = debug.split([' ', '{']).next().unwrap_or("");
    let mut name = String::new();
    for (i, c) in variant.chars().enumerate() {
        if c.is_ascii_uppercase() && i > 0 {
            name.push('_');
        }
        name.push(c.to_ascii_uppercase());
    }
    let index = match e {
        TrajectoryError::PoseInvalid { index } => Some(index),
        TrajectoryError::TimingOverflow { edge } | TrajectoryError::TransferSingular { edge } => {
            Some(edge)
        }
        _ => None,
    };
    (name, index)
}

fn status_name(s: dqrrt_status) -> String {
    unsafe { CStr::from_ptr(dqrrt_status_name(s as i32)) }
        .to_str()
        .expect("ASCII")
        .to_string()
}

/// `index_out` before a call: no index is ever this.
const NO_INDEX: usize = usize::MAX;

/// Asserts that a C call's status and `index_out` are the Rust error's.
fn same_error(label: &str, got: dqrrt_status, index: usize, want: TrajectoryError) {
    let (name, want_index) = expected(want);
    assert_eq!(status_name(got), name, "{label}: {want:?}");
    assert_eq!(
        index,
        want_index.unwrap_or(NO_INDEX),
        "{label}: index of {want:?}"
    );
}

/// A path and how it is timed, as the C calls take it.
struct CPath<A: TApi> {
    path: Vec<A::Pose>,
    steering: u32,
    limits: A::Limits,
    edges: Vec<A::Edge>,
}

impl<A: TApi> CPath<A> {
    fn new(path: &[Pose<A::R>], steering: Steering, limits: &RateLimits<A::R>) -> Self {
        Self {
            path: path.iter().map(A::pose).collect(),
            steering: steering_c(steering),
            limits: A::limits(limits),
            edges: filled(path.len().saturating_sub(1)),
        }
    }

    /// The path pointer: NULL for an empty path (allowed then).
    fn p(&self) -> *const A::Pose {
        if self.path.is_empty() {
            null()
        } else {
            self.path.as_ptr()
        }
    }

    fn e(&mut self) -> *mut A::Edge {
        if self.edges.is_empty() {
            null_mut()
        } else {
            self.edges.as_mut_ptr()
        }
    }
}

/// Everything the C API writes for this path against the Rust API, bit for
/// bit: the timing, the sample counts and samples for each `dt` with and
/// without `orbit`, the states at a set of times, the effort and the
/// transfer reference. The edge buffer holds the timing after every call.
fn compare<A: TApi>(
    label: &str,
    path: &[Pose<A::R>],
    steering: Steering,
    limits: RateLimits<A::R>,
    orbit: Orbit<A::R>,
    dts: &[f64],
) {
    let label = format!("{label} {} {steering:?}", A::NAME);
    let mut rust_edges = vec![EdgeTiming::<A::R>::default(); path.len() - 1];
    let tr = Trajectory::new(path, steering, limits, &mut rust_edges)
        .unwrap_or_else(|e| panic!("{label}: {e}"));
    let mut c = CPath::<A>::new(path, steering, &limits);
    let n = path.len();
    let timing: Vec<Vec<u64>> = tr.edges().iter().map(rust_edge_bits).collect();
    let edges_now = |c: &CPath<A>| c.edges.iter().map(A::edge_bits).collect::<Vec<_>>();

    // the timing
    let mut duration = A::R::from_f64(-1.0);
    let mut index = NO_INDEX;
    let st = unsafe {
        A::time(
            c.p(),
            n,
            c.steering,
            &c.limits,
            c.e(),
            n - 1,
            &mut duration,
            &mut index,
        )
    };
    assert_eq!(st, dqrrt_status::Ok, "{label}: time");
    assert_eq!(index, NO_INDEX, "{label}: no index on success");
    assert_eq!(
        duration.to_bits_u64(),
        tr.duration().to_bits_u64(),
        "{label}"
    );
    assert_eq!(edges_now(&c), timing, "{label}: edge timings");

    let c_orbit = A::orbit(&orbit);
    for dt in dts {
        let dt = A::R::from_f64(*dt);
        // the count
        let mut count = 0usize;
        let st = unsafe {
            A::sample_len(
                c.p(),
                n,
                c.steering,
                &c.limits,
                c.e(),
                n - 1,
                dt,
                &mut count,
                null_mut(),
            )
        };
        assert_eq!(st, dqrrt_status::Ok, "{label}: sample_len");
        let want = tr.sample_len(dt).unwrap_or_else(|e| panic!("{label}: {e}"));
        assert_eq!(count, want, "{label}: sample count, dt {dt:?}");
        for o in [None, Some(orbit)] {
            let co = o.map(|_| c_orbit);
            let op = co.as_ref().map_or(null(), |x| x as *const A::Orbit);
            // the length query, then the samples into a longer buffer
            let mut needed = 0usize;
            let st = unsafe {
                A::sample(
                    c.p(),
                    n,
                    c.steering,
                    &c.limits,
                    c.e(),
                    n - 1,
                    dt,
                    op,
                    null_mut(),
                    0,
                    &mut needed,
                    null_mut(),
                )
            };
            assert_eq!(st, dqrrt_status::BufferTooSmall, "{label}: sample query");
            assert_eq!(needed, want, "{label}: sample query");
            let mut buf = filled::<A::Sample>(want + 2);
            let mut written = 0usize;
            let st = unsafe {
                A::sample(
                    c.p(),
                    n,
                    c.steering,
                    &c.limits,
                    c.e(),
                    n - 1,
                    dt,
                    op,
                    buf.as_mut_ptr(),
                    buf.len(),
                    &mut written,
                    null_mut(),
                )
            };
            assert_eq!(st, dqrrt_status::Ok, "{label}: sample");
            assert_eq!(written, want, "{label}: samples written");
            let mut rs = vec![Sample::<A::R>::default(); want];
            assert_eq!(tr.sample(dt, o.as_ref(), &mut rs), Ok(want));
            for (k, (cs, r)) in buf.iter().zip(&rs).enumerate() {
                assert_eq!(
                    A::sample_bits(cs),
                    rust_sample_bits(r),
                    "{label}: sample {k}, dt {dt:?}, orbit {o:?}"
                );
            }
            assert_eq!(
                bytes(&buf[want..]),
                bytes(&filled::<A::Sample>(2)),
                "{label}: nothing past the samples"
            );
        }
    }
    assert_eq!(edges_now(&c), timing, "{label}: edges after sampling");

    // states: the ends, inside, every edge's end and middle, outside, NaN
    let d = tr.duration();
    let mut times = vec![
        A::R::ZERO,
        d / A::R::from_f64(3.0),
        d,
        -A::R::ONE,
        d + A::R::from_f64(5.0),
        A::R::from_f64(f64::NAN),
    ];
    for e in tr.edges() {
        times.push(e.end());
        times.push(e.start + e.duration * A::R::HALF);
    }
    for t in times {
        for o in [None, Some(orbit)] {
            let co = o.map(|_| c_orbit);
            let op = co.as_ref().map_or(null(), |x| x as *const A::Orbit);
            let mut out = filled_one::<A::Sample>();
            let st = unsafe {
                A::state_at(
                    c.p(),
                    n,
                    c.steering,
                    &c.limits,
                    c.e(),
                    n - 1,
                    t,
                    op,
                    &mut out,
                    null_mut(),
                )
            };
            let r = tr
                .state_at(t, o.as_ref())
                .unwrap_or_else(|e| panic!("{label}: {e}"));
            assert_eq!(st, dqrrt_status::Ok, "{label}: state_at");
            assert_eq!(
                A::sample_bits(&out),
                rust_sample_bits(&r),
                "{label}: state at {t:?}, orbit {o:?}"
            );
        }
    }

    // the effort
    let mut per_edge = filled::<A::EdgeEffort>(n - 1);
    let mut total = filled_one::<A::Effort>();
    let st = unsafe {
        A::effort(
            c.p(),
            n,
            c.steering,
            &c.limits,
            c.e(),
            n - 1,
            &c_orbit,
            per_edge.as_mut_ptr(),
            n - 1,
            &mut total,
            null_mut(),
        )
    };
    let mut rust_per_edge = vec![EdgeEffort::<A::R>::default(); n - 1];
    let rust_total = tr
        .effort(&orbit, &mut rust_per_edge)
        .unwrap_or_else(|e| panic!("{label}: {e}"));
    assert_eq!(st, dqrrt_status::Ok, "{label}: effort");
    assert_eq!(
        A::effort_bits(&total),
        rust_effort_bits(&rust_total),
        "{label}"
    );
    for (k, (ce, r)) in per_edge.iter().zip(&rust_per_edge).enumerate() {
        assert_eq!(
            A::edge_effort_bits(ce),
            rust_edge_effort_bits(r),
            "{label}: effort of edge {k}"
        );
    }

    // the transfer reference
    let mut impulses = filled::<A::Impulse>(n - 1);
    let mut dv = A::R::from_f64(-1.0);
    let mut index = NO_INDEX;
    let st = unsafe {
        A::cw_reference(
            c.p(),
            n,
            c.steering,
            &c.limits,
            c.e(),
            n - 1,
            &c_orbit,
            impulses.as_mut_ptr(),
            n - 1,
            &mut dv,
            &mut index,
        )
    };
    let mut rust_impulses = vec![TwoImpulse::<A::R>::default(); n - 1];
    match tr.cw_reference(&orbit, &mut rust_impulses) {
        Ok(v) => {
            assert_eq!(st, dqrrt_status::Ok, "{label}: cw_reference");
            assert_eq!(dv.to_bits_u64(), v.to_bits_u64(), "{label}: reference dv");
            for (k, (ci, r)) in impulses.iter().zip(&rust_impulses).enumerate() {
                assert_eq!(
                    A::impulse_bits(ci),
                    rust_impulse_bits(r),
                    "{label}: impulses of edge {k}"
                );
            }
        }
        Err(e) => same_error(&label, st, index, e),
    }
    assert_eq!(edges_now(&c), timing, "{label}: edges after costing");
}

fn orbit_400km<R: Real>() -> Orbit<R> {
    Orbit::circular_at_altitude(R::from_f64(400e3)).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_default_scene_is_timed_sampled_and_costed_as_in_rust() {
    let sc = load("multi-obstacle-3d");
    for steering in STEERINGS {
        let p64 = plan::<f64>(&sc, steering, 1);
        compare::<T64>(
            &sc.name,
            &p64,
            steering,
            sc.rate_limits(),
            orbit_400km(),
            &[1.0, 7.5],
        );
        let p32 = plan::<f32>(&sc, steering, 1);
        compare::<T32>(
            &sc.name,
            &p32,
            steering,
            sc.rate_limits(),
            orbit_400km(),
            &[1.0, 7.5],
        );
    }
}

#[test]
fn the_rendezvous_scene_with_its_orbit_is_as_in_rust() {
    let sc = load("rendezvous-hold-point");
    for steering in STEERINGS {
        let o64 = sc
            .orbit_of::<f64>()
            .ok()
            .flatten()
            .expect("the scene has an orbit");
        compare::<T64>(
            &sc.name,
            &plan::<f64>(&sc, steering, 3),
            steering,
            sc.rate_limits(),
            o64,
            &[0.5, 10.0],
        );
        let o32 = sc
            .orbit_of::<f32>()
            .ok()
            .flatten()
            .expect("the scene has an orbit");
        compare::<T32>(
            &sc.name,
            &plan::<f32>(&sc, steering, 3),
            steering,
            sc.rate_limits(),
            o32,
            &[0.5, 10.0],
        );
    }
}

fn limits_orbit_and_cw<A: TApi>() {
    let l = A::NAME;
    // the default limits
    let mut lim = filled_one::<A::Limits>();
    assert_eq!(unsafe { A::limits_default(&mut lim) }, dqrrt_status::Ok);
    assert_eq!(
        A::limits_bits(&lim),
        rust_limits_bits(&RateLimits::<A::R>::scenario_defaults()),
        "{l}"
    );
    assert_eq!(unsafe { A::limits_validate(&lim) }, dqrrt_status::Ok);
    // orbits
    for n in [1e-3, 1.1e-3, 0.5, 7.0] {
        let n = A::R::from_f64(n);
        let mut o = filled_one::<A::Orbit>();
        assert_eq!(unsafe { A::orbit_init(n, &mut o) }, dqrrt_status::Ok);
        let want = Orbit::new(n).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(A::orbit_bits(&o), vec![want.mean_motion.to_bits_u64()]);
    }
    for h in [0.0, 400e3, 35_786e3, 1e9] {
        let h = A::R::from_f64(h);
        let mut o = filled_one::<A::Orbit>();
        assert_eq!(unsafe { A::orbit_at_altitude(h, &mut o) }, dqrrt_status::Ok);
        let want = Orbit::circular_at_altitude(h).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            A::orbit_bits(&o),
            vec![want.mean_motion.to_bits_u64()],
            "{l}"
        );
    }
    // natural motion and transfers
    let orbit = orbit_400km::<A::R>();
    let co = A::orbit(&orbit);
    let v =
        |x: f64, y: f64, z: f64| Vec3::new(A::R::from_f64(x), A::R::from_f64(y), A::R::from_f64(z));
    let states = [
        (v(10.0, -20.0, 5.0), v(0.01, 0.0, -0.02)),
        (v(-30.0, 40.0, 2.0), v(0.0, 0.0, 0.0)),
        (v(0.0, 100.0, 0.0), v(-0.1, 0.2, 0.3)),
    ];
    for (r0, v0) in states {
        for t in [-500.0, 0.0, 1.0, 600.0, 5000.0] {
            let t = A::R::from_f64(t);
            let s = A::state(r0, v0);
            let mut out = filled_one::<A::State>();
            assert_eq!(
                unsafe { A::cw_propagate(&co, &s, t, &mut out) },
                dqrrt_status::Ok
            );
            let (r, vv) = cw_propagate(&orbit, r0, v0, t).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(A::state_bits(&out), rust_state_bits(r, vv), "{l} t {t:?}");
            // in place
            let mut same = s;
            assert_eq!(
                unsafe { A::cw_propagate(&co, &same, t, &mut same) },
                dqrrt_status::Ok
            );
            assert_eq!(same, out, "{l}: propagated in place");
        }
        for (rf, vf) in states {
            for d in [100.0, 1000.0, 4000.0] {
                let d = A::R::from_f64(d);
                let mut out = filled_one::<A::Impulse>();
                let st = unsafe {
                    A::cw_transfer(&co, &A::state(r0, v0), &A::state(rf, vf), d, &mut out)
                };
                match cw_transfer(&orbit, r0, v0, rf, vf, d) {
                    Ok(i) => {
                        assert_eq!(st, dqrrt_status::Ok, "{l}");
                        assert_eq!(A::impulse_bits(&out), rust_impulse_bits(&i), "{l}");
                    }
                    Err(e) => same_error(l, st, NO_INDEX, e),
                }
            }
        }
    }
}

#[test]
fn limits_orbits_and_the_cw_calls_are_as_in_rust() {
    limits_orbit_and_cw::<T64>();
    limits_orbit_and_cw::<T32>();
}

/// One C call of each kind on `path` against the Rust API, whatever the
/// inputs: equal bits on success, and on a refusal the status named after
/// the Rust error with its index. Returns whether the timing succeeded.
fn any_input<A: TApi>(
    label: &str,
    path: &[Pose<A::R>],
    steering: Steering,
    limits: RateLimits<A::R>,
    orbit: Orbit<A::R>,
    dt: A::R,
) -> bool {
    let n = path.len();
    let m = n.saturating_sub(1);
    let mut rust_edges = vec![EdgeTiming::<A::R>::default(); m];
    let rust = Trajectory::new(path, steering, limits, &mut rust_edges);
    let mut c = CPath::<A>::new(path, steering, &limits);
    let sentinel = bytes(&c.edges);
    let mut duration = A::R::from_f64(-1.0);
    let mut index = NO_INDEX;
    let st = unsafe {
        A::time(
            c.p(),
            n,
            c.steering,
            &c.limits,
            c.e(),
            m,
            &mut duration,
            &mut index,
        )
    };
    let tr = match rust {
        Err(e) => {
            same_error(label, st, index, e);
            assert_eq!(bytes(&c.edges), sentinel, "{label}: edges untouched");
            assert_eq!(duration, A::R::from_f64(-1.0), "{label}: no duration");
            return false;
        }
        Ok(tr) => tr,
    };
    assert_eq!(st, dqrrt_status::Ok, "{label}");
    assert_eq!(
        duration.to_bits_u64(),
        tr.duration().to_bits_u64(),
        "{label}"
    );
    let co = A::orbit(&orbit);

    // samples (only when few)
    let mut count = 0usize;
    let st = unsafe {
        A::sample_len(
            c.p(),
            n,
            c.steering,
            &c.limits,
            c.e(),
            m,
            dt,
            &mut count,
            null_mut(),
        )
    };
    match tr.sample_len(dt) {
        Ok(k) => {
            assert_eq!((st, count), (dqrrt_status::Ok, k), "{label}");
            if k <= 2000 {
                let mut buf = filled::<A::Sample>(k);
                let mut w = 0usize;
                let mut index = NO_INDEX;
                let st = unsafe {
                    A::sample(
                        c.p(),
                        n,
                        c.steering,
                        &c.limits,
                        c.e(),
                        m,
                        dt,
                        &co,
                        buf.as_mut_ptr(),
                        k,
                        &mut w,
                        &mut index,
                    )
                };
                let mut rs = vec![Sample::<A::R>::default(); k];
                match tr.sample(dt, Some(&orbit), &mut rs) {
                    Ok(w_rust) => {
                        assert_eq!((st, w), (dqrrt_status::Ok, w_rust), "{label}");
                        for (cs, r) in buf.iter().zip(&rs) {
                            assert_eq!(A::sample_bits(cs), rust_sample_bits(r), "{label}");
                        }
                    }
                    Err(e) => {
                        same_error(label, st, index, e);
                        assert_eq!(bytes(&buf), bytes(&filled::<A::Sample>(k)), "{label}");
                    }
                }
            }
        }
        Err(e) => same_error(label, st, NO_INDEX, e),
    }

    // a state in the middle
    let t = tr.duration() * A::R::HALF;
    let mut out = filled_one::<A::Sample>();
    let st = unsafe {
        A::state_at(
            c.p(),
            n,
            c.steering,
            &c.limits,
            c.e(),
            m,
            t,
            &co,
            &mut out,
            null_mut(),
        )
    };
    match tr.state_at(t, Some(&orbit)) {
        Ok(s) => {
            assert_eq!(st, dqrrt_status::Ok, "{label}");
            assert_eq!(A::sample_bits(&out), rust_sample_bits(&s), "{label}");
        }
        Err(e) => {
            same_error(label, st, NO_INDEX, e);
            assert_eq!(bytes_of(&out), bytes_of(&filled_one::<A::Sample>()));
        }
    }

    // the effort
    let mut per_edge = filled::<A::EdgeEffort>(m);
    let mut total = filled_one::<A::Effort>();
    let st = unsafe {
        A::effort(
            c.p(),
            n,
            c.steering,
            &c.limits,
            c.e(),
            m,
            &co,
            per_edge.as_mut_ptr(),
            m,
            &mut total,
            null_mut(),
        )
    };
    let mut rp = vec![EdgeEffort::<A::R>::default(); m];
    match tr.effort(&orbit, &mut rp) {
        Ok(e) => {
            assert_eq!(st, dqrrt_status::Ok, "{label}");
            assert_eq!(A::effort_bits(&total), rust_effort_bits(&e), "{label}");
            for (ce, r) in per_edge.iter().zip(&rp) {
                assert_eq!(A::edge_effort_bits(ce), rust_edge_effort_bits(r), "{label}");
            }
        }
        Err(e) => {
            same_error(label, st, NO_INDEX, e);
            assert_eq!(
                bytes(&per_edge),
                bytes(&filled::<A::EdgeEffort>(m)),
                "{label}"
            );
            assert_eq!(bytes_of(&total), bytes_of(&filled_one::<A::Effort>()));
        }
    }

    // the transfer reference
    let mut impulses = filled::<A::Impulse>(m);
    let mut dv = A::R::from_f64(-1.0);
    let mut index = NO_INDEX;
    let st = unsafe {
        A::cw_reference(
            c.p(),
            n,
            c.steering,
            &c.limits,
            c.e(),
            m,
            &co,
            impulses.as_mut_ptr(),
            m,
            &mut dv,
            &mut index,
        )
    };
    let mut ri = vec![TwoImpulse::<A::R>::default(); m];
    match tr.cw_reference(&orbit, &mut ri) {
        Ok(v) => {
            assert_eq!(st, dqrrt_status::Ok, "{label}");
            assert_eq!(dv.to_bits_u64(), v.to_bits_u64(), "{label}");
            for (ci, r) in impulses.iter().zip(&ri) {
                assert_eq!(A::impulse_bits(ci), rust_impulse_bits(r), "{label}");
            }
        }
        Err(e) => {
            same_error(label, st, index, e);
            assert_eq!(bytes(&impulses), bytes(&filled::<A::Impulse>(m)), "{label}");
            assert_eq!(dv, A::R::from_f64(-1.0), "{label}");
        }
    }
    true
}

/// Random paths, limits, orbits and steps with magnitudes log-uniform over
/// most of the format's range (as `tests/trajectory.rs` draws them), and a
/// few paths built to overflow in each way the timing can: an edge's
/// profile, the running total, the path's extent (alone, and before a
/// later edge's profile).
fn any_inputs<A: TApi>(range: f64) -> (usize, usize) {
    let mut rng = dqrrt::Rng::new(7);
    let mut rng2 = dqrrt::Rng::new(8);
    let mut mag = |lo: f64, hi: f64| -> A::R {
        let u: f64 = rng.unit();
        A::R::from_f64(10f64.powf(lo + (hi - lo) * u))
    };
    let one = A::R::ONE;
    let (mut timed, mut refused) = (0, 0);
    for case in 0..300 {
        let scale = mag(-range, range);
        let mut path = Vec::new();
        for _ in 0..case % 5 {
            let t = rng2.point_in_box(Vec3::new(-one, -one, -one), Vec3::new(one, one, one));
            path.push(Pose {
                translation: t.scale(scale),
                rotation: rng2.rotation(),
            });
        }
        if case % 7 == 0 && path.len() > 1 {
            path[1] = path[0];
        }
        let r = 0.75 * range;
        let limits = RateLimits {
            v_max: mag(-r, r),
            w_max: mag(-r, r),
            a_max: mag(-r, r),
            alpha_max: mag(-r, r),
        };
        let orbit = Orbit {
            mean_motion: mag(-range / 2.0, range / 2.0),
        };
        let dt = mag(-3.0, 6.0);
        let label = format!("{} case {case}", A::NAME);
        if any_input::<A>(&label, &path, STEERINGS[case % 2], limits, orbit, dt) {
            timed += 1;
        } else {
            refused += 1;
        }
    }
    (timed, refused)
}

/// Paths that overflow the timing in each way, next to the Rust answer:
/// `big` is finite with an infinite square (a pose there has an infinite
/// norm), `far` has a finite square, `max` is the format's largest number.
fn overflowing<A: TApi>(big: f64, far: f64, max: f64) {
    let at = |x: f64| Pose {
        translation: Vec3::new(A::R::from_f64(x), A::R::ZERO, A::R::ZERO),
        rotation: Quat::IDENTITY,
    };
    let default = RateLimits::scenario_defaults();
    // (name, path, limits, the edge the library names; MAX: any)
    type Case<R> = (&'static str, Vec<Pose<R>>, RateLimits<R>, usize);
    let cases: [Case<A::R>; 4] = [
        // still edges far out: only the extent overflows, named at the
        // last edge (not at the first edge that is refused on its own)
        ("extent", vec![at(big), at(big), at(big)], default, 1),
        // the extent, then an edge whose own timing overflows (its length)
        (
            "extent then profile",
            vec![at(big), at(big), at(big), at(0.0), at(1.0)],
            default,
            2,
        ),
        // each edge times, their running total does not
        (
            "total",
            vec![at(0.0), at(far), at(0.0), at(far), at(0.0)],
            RateLimits {
                v_max: A::R::from_f64(far / (0.6 * max)),
                ..default
            },
            usize::MAX,
        ),
        ("profile", vec![at(0.0), at(1.0), at(big)], default, 1),
    ];
    for (name, path, limits, edge) in cases {
        let label = format!("{} {name}", A::NAME);
        let orbit = Orbit::new(A::R::from_f64(1e-3)).unwrap_or_else(|e| panic!("{e}"));
        let mut edges = vec![EdgeTiming::default(); path.len()];
        let got = Trajectory::new(&path, Steering::Decoupled, limits, &mut edges).map(|_| ());
        if edge != usize::MAX {
            assert_eq!(
                got,
                Err(TrajectoryError::TimingOverflow { edge }),
                "{label}: the case is what it says"
            );
        } else {
            assert!(
                matches!(got, Err(TrajectoryError::TimingOverflow { edge }) if edge > 0),
                "{label}: {got:?}"
            );
        }
        for steering in STEERINGS {
            let timed = any_input::<A>(&label, &path, steering, limits, orbit, A::R::ONE);
            assert!(!timed, "{label}");
        }
    }
}

#[test]
fn any_input_gets_the_rust_answer() {
    for (timed, refused) in [any_inputs::<T64>(200.0), any_inputs::<T32>(25.0)] {
        assert!(
            timed > 40 && refused > 40,
            "{timed} timed, {refused} refused: the cases exercise little"
        );
    }
    overflowing::<T64>(1e200, 1e150, f64::MAX);
    overflowing::<T32>(1e25, 1e15, f32::MAX as f64);
}
