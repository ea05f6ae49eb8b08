//! The subject of the no-recursion check and the stack measurement
//! (`.ci/no_recursion.sh`, method in docs/robustness.md): every public entry
//! point of the library (the trajectory module's behind `fly_*`),
//! instantiated for `f32` and `f64`, behind
//! `#[inline(never)]` wrappers whose names the check finds in the release
//! binary's disassembly. The check builds the call graph of everything these
//! wrappers reach and fails on any cycle; the measurement sums frame sizes
//! along the deepest call chain below `step_f32` / `step_f64`.
//!
//! The test here only runs the wrappers (so the binary is what it claims:
//! a solved plan through each of them).

use dqrrt::nn::Grid;
use dqrrt::trajectory::{cw_propagate, cw_transfer};
use dqrrt::{
    Bounds, Config, ConfigError, DecoupledPath, EdgeEffort, EdgeTiming, GoalTolerance, Linear,
    Metric, Node, Orbit, PathError, Planner, Pose, Problem, Progress, Quat, RateLimits, Real,
    Rewire, Sample, ScrewPath, Sphere, Steering, Trajectory, TrajectoryError, TwoImpulse,
    UnitDualQuat, Vec3,
};
use std::hint::black_box;

type P<'a, R> = Planner<'a, R, Linear>;
type G<'a, R> = Planner<'a, R, Grid<'a, R>>;

macro_rules! grid_wrappers {
    ($r:ty, $new:ident, $step:ident) => {
        #[inline(never)]
        fn $new<'a>(
            problem: Problem<'a, $r>,
            config: Config<$r>,
            nodes: &'a mut [Node<$r>],
            words: &'a mut [u32],
        ) -> Result<G<'a, $r>, ConfigError> {
            let grid = Grid::from_block(config.neighbour_reach(), nodes.len(), words)?;
            Planner::new(problem, config, nodes, grid)
        }

        /// One planning step with the grid index: a root of the stack measurement.
        #[inline(never)]
        fn $step(p: &mut G<'_, $r>) -> Progress<$r> {
            p.step()
        }
    };
}

grid_wrappers!(f32, new_grid_f32, step_grid_f32);
grid_wrappers!(f64, new_grid_f64, step_grid_f64);

macro_rules! wrappers {
    ($r:ty, $new:ident, $step:ident, $run:ident, $reset:ident, $path:ident, $dense:ident, $math:ident) => {
        #[inline(never)]
        fn $new<'a>(
            problem: Problem<'a, $r>,
            config: Config<$r>,
            nodes: &'a mut [Node<$r>],
        ) -> Result<P<'a, $r>, ConfigError> {
            P::new(problem, config, nodes, Linear)
        }

        /// One planning step: the root of the stack measurement.
        #[inline(never)]
        fn $step(p: &mut P<'_, $r>) -> Progress<$r> {
            p.step()
        }

        #[inline(never)]
        fn $run(p: &mut P<'_, $r>, n: u32) -> Progress<$r> {
            p.run(n)
        }

        #[inline(never)]
        fn $reset(p: &mut P<'_, $r>) {
            p.reset()
        }

        #[inline(never)]
        fn $path(p: &P<'_, $r>, out: &mut [Pose<$r>]) -> Result<usize, PathError> {
            let _ = (
                p.path_len(),
                p.best_cost(),
                p.best_node(),
                p.first_solution_iteration(),
                p.progress(),
            );
            p.path(out)
        }

        #[inline(never)]
        fn $dense(p: &P<'_, $r>, spacing: $r, out: &mut [Pose<$r>]) -> Result<usize, PathError> {
            p.dense_path_len(spacing)?;
            p.dense_path(spacing, out)
        }

        /// The pose math users call directly.
        #[inline(never)]
        fn $math(a: Pose<$r>, b: Pose<$r>, s: $r) -> [$r; 8] {
            let (da, db) = (a.to_dual_quat(), b.to_dual_quat());
            let m = Metric::new(1.0, 10.0).distance(&a, &b);
            let sc = da.sclerp(db, s);
            let l = UnitDualQuat::exp(da.log()).powf(s);
            let sp = ScrewPath::new(da, db).at(s).to_pose();
            let dp = DecoupledPath::new(a, b).at(s);
            let q = a.rotation.slerp(b.rotation, s);
            let scr = da.screw(1e-3).map_or(0.0, |x| x.angle);
            let t = Pose::try_new(a.translation, a.rotation).map_or(0.0, |p| p.translation.x);
            let d =
                UnitDualQuat::try_from_dual_quat(sc.as_dual_quat()).map_or(0.0, |x| x.rotation().w);
            [
                m,
                l.rotation().w,
                sp.translation.x,
                dp.translation.y,
                q.w,
                scr,
                t,
                d,
            ]
        }
    };
}

macro_rules! fly_wrapper {
    ($r:ty, $fly:ident) => {
        /// Every trajectory entry point: timing, samples, a state, the
        /// effort, the CW reference and transfer, the orbit constructors.
        #[inline(never)]
        #[allow(clippy::too_many_arguments)]
        fn $fly(
            path: &[Pose<$r>],
            steering: Steering,
            limits: RateLimits<$r>,
            edges: &mut [EdgeTiming<$r>],
            samples: &mut [Sample<$r>],
            effort: &mut [EdgeEffort<$r>],
            impulses: &mut [TwoImpulse<$r>],
        ) -> Result<[$r; 4], TrajectoryError> {
            let orbit = Orbit::<$r>::circular_at_altitude(400e3)?;
            let orbit = Orbit::new(orbit.mean_motion)?;
            let tr = Trajectory::new(path, steering, limits, edges)?;
            tr.sample_len(1.0)?;
            let n = tr.sample(1.0, Some(&orbit), samples)?;
            let s = tr.state_at(tr.duration() * 0.5, Some(&orbit))?;
            let e = tr.effort(&orbit, effort)?;
            let cw = tr.cw_reference(&orbit, impulses)?;
            let r = Vec3::new(1.0, 2.0, 3.0);
            let (p, _) = cw_propagate(&orbit, r, Vec3::ZERO, 100.0)?;
            let t = cw_transfer(&orbit, r, Vec3::ZERO, p, Vec3::ZERO, 100.0)?;
            Ok([n as $r + s.t, e.delta_v, cw, t.delta_v()])
        }
    };
}

fly_wrapper!(f32, fly_f32);
fly_wrapper!(f64, fly_f64);

wrappers!(
    f32, new_f32, step_f32, run_f32, reset_f32, path_f32, dense_f32, math_f32
);
wrappers!(
    f64, new_f64, step_f64, run_f64, reset_f64, path_f64, dense_f64, math_f64
);

fn v<R: Real>(x: f64, y: f64, z: f64) -> Vec3<R> {
    Vec3::new(R::from_f64(x), R::from_f64(y), R::from_f64(z))
}

fn problem<R: Real>(zones: &[Sphere<R>]) -> Problem<'_, R> {
    Problem {
        bounds: Bounds::new(v(-10.0, -10.0, -10.0), v(10.0, 10.0, 10.0)),
        start: Pose {
            translation: v(-6.0, 0.0, 0.0),
            rotation: Quat::IDENTITY,
        },
        goal: Pose {
            translation: v(6.0, 0.0, 0.0),
            rotation: Quat::IDENTITY,
        },
        goal_tolerance: GoalTolerance {
            translation: R::ONE,
            rotation: R::from_f64(0.2),
        },
        keep_out: zones,
    }
}

fn config<R: Real>(steering: Steering) -> Config<R> {
    Config {
        max_step: R::from_f64(4.0),
        goal_bias: R::from_f64(0.1),
        w_t: R::ONE,
        w_r: R::ONE,
        edge_resolution: R::from_f64(0.25),
        rewire: Rewire::Fixed(R::from_f64(6.0)),
        max_neighbours: 16,
        seed: 7,
        steering,
    }
}

macro_rules! drive {
    ($r:ty, $new:ident, $step:ident, $run:ident, $reset:ident, $path:ident, $dense:ident, $math:ident, $fly:ident) => {{
        for steering in [Steering::Screw, Steering::Decoupled] {
            let zones = [Sphere {
                center: v::<$r>(0.0, 0.0, 0.0),
                radius: 2.0,
            }];
            let mut nodes = vec![Node::<$r>::EMPTY; 300];
            let mut p =
                $new(problem(&zones), black_box(config(steering)), &mut nodes).expect("accepted");
            let mut solved = false;
            for _ in 0..600 {
                solved = $step(black_box(&mut p)).solved;
                if solved {
                    break;
                }
            }
            assert!(solved, "{steering:?}: not solved");
            $run(&mut p, 20);
            let mut out = vec![Pose::IDENTITY; 300];
            let n = $path(&p, &mut out).expect("path");
            assert!(n >= 3);
            let mut dense = vec![Pose::IDENTITY; 100_000];
            assert!($dense(&p, 0.5, &mut dense).expect("dense") >= n);
            $reset(&mut p);
            assert_eq!(p.progress().nodes, 1);
            let m = $math(out[0], out[1], black_box(0.5));
            assert!(m.iter().all(|x| x.is_finite()));
            let path = &out[..n];
            let mut edges = vec![EdgeTiming::default(); n];
            let mut samples = vec![Sample::default(); 10_000];
            let mut effort = vec![EdgeEffort::default(); n];
            let mut impulses = vec![TwoImpulse::default(); n];
            let f = $fly(
                path,
                steering,
                black_box(RateLimits::scenario_defaults()),
                &mut edges,
                &mut samples,
                &mut effort,
                &mut impulses,
            )
            .expect("flown");
            assert!(f.iter().all(|x| x.is_finite() && *x > 0.0));
        }
    }};
}

macro_rules! drive_grid {
    ($r:ty, $new:ident, $step:ident) => {{
        let zones = [Sphere {
            center: v::<$r>(0.0, 0.0, 0.0),
            radius: 2.0,
        }];
        let cfg = black_box(config::<$r>(Steering::Screw));
        let pr = problem(&zones);
        let mut nodes = vec![Node::<$r>::EMPTY; 300];
        let mut words = vec![0u32; Grid::required_words(&pr.bounds, cfg.neighbour_reach(), 300)];
        let mut p = $new(pr, cfg, &mut nodes, &mut words).expect("accepted");
        let mut solved = false;
        for _ in 0..600 {
            solved = $step(black_box(&mut p)).solved;
            if solved {
                break;
            }
        }
        assert!(solved, "grid: not solved");
    }};
}

#[test]
fn every_wrapped_entry_point_runs() {
    drive_grid!(f32, new_grid_f32, step_grid_f32);
    drive_grid!(f64, new_grid_f64, step_grid_f64);
    drive!(
        f32, new_f32, step_f32, run_f32, reset_f32, path_f32, dense_f32, math_f32, fly_f32
    );
    drive!(
        f64, new_f64, step_f64, run_f64, reset_f64, path_f64, dense_f64, math_f64, fly_f64
    );
}
