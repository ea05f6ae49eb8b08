//! Micro-benchmarks: ScLERP, the metric, one edge check, a nearest query
//! at 1k / 10k / 50k nodes (grid and linear), timing a planned path
//! against planning it, one keep-out cone checked exactly against
//! sampled, and the docking scene planned with and without its
//! constraints, in f64.
//!
//! `cargo bench --bench micro` (add `-- --quick` for a short run; `--
//! trajectory` for the last group alone).

#[path = "../examples/common/scenario.rs"]
mod scenario;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use dqrrt::nn::Grid;
use dqrrt::{
    EdgeEffort, EdgeQuery, EdgeTiming, Limits, Linear, Metric, NearestIndex, Node, Orbit, Planner,
    Pose, Problem, Quat, RateLimits, Rng, Scope, Sphere, SphereWorld, Steering, Trajectory,
    UnitDualQuat, Vec3, World,
};
use scenario::Scenario;
use std::hint::black_box;

fn poses(n: usize, seed: u64, lo: f64, hi: f64) -> Vec<Pose<f64>> {
    let mut rng = Rng::new(seed);
    let (lo, hi) = (Vec3::new(lo, lo, lo), Vec3::new(hi, hi, hi));
    (0..n)
        .map(|_| Pose {
            translation: rng.point_in_box(lo, hi),
            rotation: rng.rotation(),
        })
        .collect()
}

fn sclerp(c: &mut Criterion) {
    let p = poses(2, 1, 0.0, 10.0);
    let (a, b) = (p[0].to_dual_quat(), p[1].to_dual_quat());
    c.bench_function("sclerp", |bn| {
        bn.iter(|| black_box(a).sclerp(black_box(b), black_box(0.37)))
    });
    let path = dqrrt::ScrewPath::new(a, b);
    c.bench_function("screw_path_at", |bn| {
        bn.iter(|| black_box(&path).at(black_box(0.37)))
    });
    let _: UnitDualQuat<f64> = a;
}

fn metric(c: &mut Criterion) {
    let m = Metric::new(1.0, 10.0);
    let p = poses(2, 2, 0.0, 10.0);
    c.bench_function("metric_distance", |bn| {
        bn.iter(|| m.distance(black_box(&p[0]), black_box(&p[1])))
    });
    // the bounded evaluation the indexes use, when the bound decides
    c.bench_function("distance_within_pruned", |bn| {
        bn.iter(|| {
            dqrrt::nn::distance_within(&m, black_box(&p[0]), black_box(&p[1]), black_box(1.0))
        })
    });
}

fn edge(c: &mut Criterion) {
    let s = Scenario::default_scenario();
    let zones = s.spheres::<f64>();
    let (bounds, ..) = s.parts::<f64>();
    let limits = Limits {
        resolution: 0.5,
        bounds,
        planar_tol: 1e-12,
    };
    let world = SphereWorld::new(&zones);
    let check = |steering, from: &Pose<f64>, to: &Pose<f64>| {
        world.edge_free(
            &limits,
            &EdgeQuery {
                steering,
                from,
                to,
                from_checked: true,
                scope: Scope::Anywhere,
            },
        )
    };
    // an 8 m edge grazing the first sphere (points are computed), and one in
    // open space (the broad phase decides alone)
    let z = zones[0];
    let dir = Vec3::new(1.0, 0.0, 0.0);
    let side = Vec3::new(0.0, 1.0, 0.0).scale(z.radius + 0.6);
    let q = Quat::from_axis_angle(Vec3::new(0.0, 0.0, 1.0), 0.4);
    let a = Pose {
        translation: z.center + side - dir.scale(4.0),
        rotation: Quat::IDENTITY,
    };
    let b = Pose {
        translation: z.center + side + dir.scale(4.0),
        rotation: q,
    };
    // an 8 m edge with no sphere within 20 m of its midpoint, inside the box
    let mut rng = Rng::new(3);
    let (far, far2) = loop {
        let m = rng.point_in_box(Vec3::new(20.0, 20.0, 20.0), Vec3::new(80.0, 80.0, 80.0));
        if zones.iter().all(|s| s.center.distance(m) > s.radius + 20.0) {
            let d = Vec3::new(4.0, 0.0, 0.0);
            break (
                Pose {
                    translation: m - d,
                    rotation: Quat::IDENTITY,
                },
                Pose {
                    translation: m + d,
                    rotation: q,
                },
            );
        }
    };
    for (name, st) in [
        ("screw", Steering::Screw),
        ("decoupled", Steering::Decoupled),
    ] {
        c.bench_function(&format!("edge_check_near_sphere_{name}"), |bn| {
            bn.iter(|| check(st, black_box(&a), black_box(&b)))
        });
        c.bench_function(&format!("edge_check_open_{name}"), |bn| {
            bn.iter(|| check(st, black_box(&far), black_box(&far2)))
        });
    }
}

/// A tree grown on scale-50k (the planner's own node distribution).
fn scale_tree() -> (Scenario, Vec<Node<f64>>) {
    let s = Scenario::parse(scenario::ALL[5].1).unwrap_or_else(|e| panic!("{e}"));
    let zones = s.spheres::<f64>();
    let (bounds, start, goal, goal_tolerance) = s.parts::<f64>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let config = s.config::<f64>(Steering::Screw, 1);
    let cap = s.planner.max_nodes;
    let mut nodes = vec![Node::EMPTY; cap];
    let mut heads = vec![0u32; Grid::required_cells(&bounds, config.neighbour_reach(), cap)];
    let mut next = vec![0u32; cap];
    let grid = Grid::new(config.neighbour_reach(), &mut heads, &mut next);
    let mut p: Planner<'_, f64, Grid<'_, f64>> =
        Planner::new(problem, config, &mut nodes, grid).unwrap_or_else(|e| panic!("{e}"));
    while (p.progress().nodes as usize) < cap && p.progress().iterations < 200_000 {
        p.run(1000);
    }
    let tree = p.nodes().to_vec();
    (s, tree)
}

fn nearest(c: &mut Criterion) {
    let (s, tree) = scale_tree();
    let (bounds, ..) = s.parts::<f64>();
    let config = s.config::<f64>(Steering::Screw, 1);
    let metric = config.metric();
    // many distinct queries: a few dozen, repeated, would let the branch
    // predictor learn their walks, which the planner's fresh samples never do
    let queries = poses(8192, 7, 0.0, 1000.0);
    let mut g = c.benchmark_group("nearest");
    for n in [1_000usize, 10_000, 50_000] {
        let nodes = &tree[..n.min(tree.len())];
        let mut heads =
            vec![
                0u32;
                Grid::required_cells(&bounds, config.neighbour_reach(), s.planner.max_nodes)
            ];
        let mut next = vec![0u32; nodes.len()];
        let mut grid = Grid::new(config.neighbour_reach(), &mut heads, &mut next);
        if grid.reset(&bounds, &metric, nodes.len()).is_err() {
            panic!("grid storage");
        }
        // as the planner does: insert, then let the grid lay its cells out
        // again as the tree grows (without `grow` it keeps its first 64)
        for (i, nd) in nodes.iter().enumerate() {
            grid.insert(i as u32, nd.pose());
            grid.grow(nodes);
        }
        let mut k = 0;
        g.bench_with_input(BenchmarkId::new("grid", n), &n, |bn, _| {
            bn.iter(|| {
                k = (k + 1) % queries.len();
                grid.nearest(nodes, &metric, &queries[k])
            })
        });
        g.bench_with_input(BenchmarkId::new("linear", n), &n, |bn, _| {
            bn.iter(|| {
                k = (k + 1) % queries.len();
                Linear.nearest(nodes, &metric, &queries[k])
            })
        });
    }
    g.finish();
}

/// The default scene planned with its own settings (grid index): the path.
fn plan_default(s: &Scenario, zones: &[Sphere<f64>], steering: Steering) -> Vec<Pose<f64>> {
    let (bounds, start, goal, goal_tolerance) = s.parts::<f64>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: zones,
    };
    let config = s.config::<f64>(steering, 1);
    let cap = s.planner.max_nodes;
    let mut nodes = vec![Node::EMPTY; cap];
    let mut heads = vec![0u32; Grid::required_cells(&bounds, config.neighbour_reach(), cap)];
    let mut next = vec![0u32; cap];
    let grid = Grid::new(config.neighbour_reach(), &mut heads, &mut next);
    let mut p: Planner<'_, f64, Grid<'_, f64>> =
        Planner::new(problem, config, &mut nodes, grid).unwrap_or_else(|e| panic!("{e}"));
    p.run(s.planner.max_iterations);
    let mut path = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
    let n = p.path(&mut path).unwrap_or_else(|e| panic!("{e}"));
    path.truncate(n);
    path
}

/// Timing a planned path (and costing it at 400 km) against planning it:
/// the default scene, seed 1, both steerings.
fn trajectory(c: &mut Criterion) {
    let s = Scenario::default_scenario();
    let zones = s.spheres::<f64>();
    let limits = RateLimits::<f64>::scenario_defaults();
    let orbit = Orbit::circular_at_altitude(400e3).unwrap_or_else(|e| panic!("{e}"));
    let mut g = c.benchmark_group("trajectory");
    for (name, st) in [
        ("screw", Steering::Screw),
        ("decoupled", Steering::Decoupled),
    ] {
        let path = plan_default(&s, &zones, st);
        let mut edges = vec![EdgeTiming::default(); path.len() - 1];
        let mut eff = vec![EdgeEffort::default(); path.len() - 1];
        g.bench_function(format!("time_path_{name}"), |bn| {
            bn.iter(|| {
                Trajectory::new(black_box(&path), st, limits, &mut edges).map(|t| t.duration())
            })
        });
        g.bench_function(format!("time_and_cost_path_{name}"), |bn| {
            bn.iter(|| {
                let t = Trajectory::new(black_box(&path), st, limits, &mut edges)
                    .unwrap_or_else(|e| panic!("{e}"));
                t.effort(&orbit, &mut eff).map(|e| e.delta_v)
            })
        });
    }
    g.sample_size(10);
    for (name, st) in [
        ("screw", Steering::Screw),
        ("decoupled", Steering::Decoupled),
    ] {
        g.bench_function(format!("plan_default_{name}"), |bn| {
            bn.iter(|| plan_default(black_box(&s), &zones, st).len())
        });
    }
    g.finish();
}

/// One keep-out cone (a star tracker 30 deg from the Sun) on one 8 m edge
/// turning 1 rad past the cone (it clears it by about 0.1 rad): the exact
/// closed form (`ConstrainedWorld::edge_free`, with an empty inner world,
/// whose own check is `cone_inner_only`) against the sampled check of the
/// same edge at the edge resolution (`sampled_edge_free` on the world's
/// clearance: 16 poses and their margins).
fn cone(c: &mut Criterion) {
    let bounds = dqrrt::Bounds {
        min: Vec3::new(-100.0, -100.0, -100.0),
        max: Vec3::new(100.0, 100.0, 100.0),
    };
    let limits = Limits::new(bounds, 0.5);
    let cones = [dqrrt::KeepOutCone {
        body_axis: Vec3::new(0.0, 0.0, 1.0),
        direction: Vec3::new(1.0, 0.0, 0.0),
        half_angle: 30f64.to_radians(),
    }];
    let inner = SphereWorld::new(&[]);
    let world = dqrrt::ConstrainedWorld::new(
        inner,
        dqrrt::Constraints {
            approach: None,
            keep_in: &[],
            keep_out: &cones,
        },
    );
    // the tracker swings from +z toward +x by 1 rad, ending 0.07 rad outside the cone
    let a = Pose {
        translation: Vec3::new(0.0, 0.0, 0.0),
        rotation: Quat::IDENTITY,
    };
    let b = Pose {
        translation: Vec3::new(8.0, 0.0, 0.0),
        rotation: Quat::from_axis_angle(Vec3::new(0.0, 1.0, 0.0), 1.0),
    };
    let q = EdgeQuery {
        steering: Steering::Decoupled,
        from: &a,
        to: &b,
        from_checked: true,
        scope: Scope::Anywhere,
    };
    assert!(world.edge_free(&limits, &q));
    assert!(dqrrt::world::sampled_edge_free(&limits, &q, |p| world.clearance(p)));
    let mut g = c.benchmark_group("cone");
    g.bench_function("cone_exact", |bn| {
        bn.iter(|| world.edge_free(black_box(&limits), black_box(&q)))
    });
    g.bench_function("cone_inner_only", |bn| {
        bn.iter(|| inner.edge_free(black_box(&limits), black_box(&q)))
    });
    g.bench_function("cone_sampled", |bn| {
        bn.iter(|| {
            dqrrt::world::sampled_edge_free(black_box(&limits), black_box(&q), |p| {
                world.clearance(p)
            })
        })
    });
    g.finish();
}

/// The docking test scene of tests/constraints_props.rs (corridor 15 deg
/// within 60 m, alignment 5 deg, camera keep-in 20 deg, Sun keep-out 30 deg,
/// start 250 m out rolled 170 deg), 6000 iterations, seed 1: the whole plan,
/// and the same problem with no constraint (the inner world alone).
fn docking(c: &mut Criterion) {
    let v = Vec3::new;
    let zones = [
        Sphere {
            center: v(0.0, 0.0, 0.0),
            radius: 4.0,
        },
        Sphere {
            center: v(9.0, 0.0, 0.0),
            radius: 3.5,
        },
        Sphere {
            center: v(-9.0, 0.0, 0.0),
            radius: 3.5,
        },
    ];
    let approach = dqrrt::Approach {
        port: v(0.0, -5.0, 0.0),
        axis: v(0.0, -1.0, 0.0),
        half_angle: 15f64.to_radians(),
        radius: 60.0,
        body_point: v(0.0, 1.0, 0.0),
        alignment: Some(dqrrt::Alignment {
            body_axis: v(0.0, 1.0, 0.0),
            half_angle: 5f64.to_radians(),
        }),
    };
    let keep_in = [dqrrt::KeepIn {
        body_axis: v(0.0, 1.0, 0.0),
        target: v(0.0, 0.0, 0.0),
        half_angle: 20f64.to_radians(),
    }];
    let keep_out = [dqrrt::KeepOutCone {
        body_axis: v(0.0, 0.0, 1.0),
        direction: v(1.0, 0.0, 0.0),
        half_angle: 30f64.to_radians(),
    }];
    let full = dqrrt::Constraints {
        approach: Some(approach),
        keep_in: &keep_in,
        keep_out: &keep_out,
    };
    let st = v(20.0, -250.0, 15.0);
    let look = (v(0.0, 0.0, 0.0) - st)
        .try_normalize()
        .unwrap_or(v(0.0, 1.0, 0.0));
    let y = v(0.0, 1.0, 0.0);
    let cr = y.cross(look);
    let onto = Quat::new(1.0 + y.dot(look), cr.x, cr.y, cr.z)
        .try_normalize()
        .unwrap_or(Quat::IDENTITY);
    let problem = Problem {
        bounds: dqrrt::Bounds {
            min: v(-40.0, -260.0, -40.0),
            max: v(40.0, 20.0, 40.0),
        },
        start: Pose {
            translation: st,
            rotation: onto * Quat::from_axis_angle(y, 170f64.to_radians()),
        },
        goal: Pose {
            translation: v(0.0, -8.0, 0.0),
            rotation: Quat::IDENTITY,
        },
        goal_tolerance: dqrrt::GoalTolerance {
            translation: 1.0,
            rotation: 0.1,
        },
        keep_out: &[],
    };
    let plan = |c: dqrrt::Constraints<'_, f64>, steering| {
        let mut nodes = vec![Node::EMPTY; 6000];
        let mut p = Planner::<f64, Linear, 64, _>::with_world(
            problem,
            dqrrt::Config {
                steering,
                seed: 1,
                ..dqrrt::Config::scenario_defaults()
            },
            &mut nodes,
            Linear,
            dqrrt::ConstrainedWorld::new(SphereWorld::new(&zones), c),
        )
        .expect("the docking problem is valid");
        p.run(6000).best_cost
    };
    let mut g = c.benchmark_group("docking");
    g.sample_size(10);
    for (name, st) in [
        ("screw", Steering::Screw),
        ("decoupled", Steering::Decoupled),
    ] {
        g.bench_function(format!("docking_constrained_{name}"), |bn| {
            bn.iter(|| plan(black_box(full), st))
        });
        g.bench_function(format!("docking_unconstrained_{name}"), |bn| {
            bn.iter(|| plan(black_box(dqrrt::Constraints::default()), st))
        });
    }
    g.finish();
}

criterion_group!(
    benches, sclerp, metric, edge, nearest, trajectory, cone, docking
);
criterion_main!(benches);
