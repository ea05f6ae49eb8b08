//! The grid index against the linear scan (the oracle): same nearest node
//! (same tie rule), same radius set in the same order, on random clouds and
//! on trees grown from the scenario files; and the same seed gives the same
//! path, bit for bit, with either index.

#[path = "../examples/common/scenario.rs"]
mod scenario;

use dqrrt::nn::{Grid, distance_within};
use dqrrt::{
    Bounds, Linear, Metric, NearestIndex, Neighbours, Node, Planner, Pose, Problem, Quat, Real,
    Steering, Vec3,
};
use proptest::prelude::*;
use scenario::{ALL, Scenario};

/// A unit quaternion from four numbers (a fixed one when they are all ~0).
fn quat<R: Real>(q: [f64; 4]) -> Quat<R> {
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    let q = if n > 1e-6 {
        q.map(|x| x / n)
    } else {
        [1.0, 0.0, 0.0, 0.0]
    };
    Quat::new(
        R::from_f64(q[0]),
        R::from_f64(q[1]),
        R::from_f64(q[2]),
        R::from_f64(q[3]),
    )
}

fn pose<R: Real>(t: [f64; 3], q: [f64; 4]) -> Pose<R> {
    Pose {
        translation: Vec3::new(R::from_f64(t[0]), R::from_f64(t[1]), R::from_f64(t[2])),
        rotation: quat(q),
    }
}

/// The two indexes must give identical answers for every query.
fn assert_agree<R: Real>(
    nodes: &[Node<R>],
    grid: &Grid<'_, R>,
    metric: &Metric<R>,
    queries: &[Pose<R>],
    radii: &[(R, usize)],
) -> Result<(), TestCaseError> {
    for (k, q) in queries.iter().enumerate() {
        let lin = Linear.nearest(nodes, metric, q);
        let grd = grid.nearest(nodes, metric, q);
        prop_assert_eq!(grd, lin, "nearest, query {}", k);
        for &(radius, cap) in radii {
            let mut a: Neighbours<R, 64> = Neighbours::new(cap);
            let mut b: Neighbours<R, 64> = Neighbours::new(cap);
            grid.within(nodes, metric, q, radius, &mut a);
            Linear.within(nodes, metric, q, radius, &mut b);
            // before `finish`: every entry is in the radius, with its exact
            // distance or a lower bound of it (as the flag says)
            for list in [&a, &b] {
                for (i, n) in list.as_slice().iter().enumerate() {
                    let exact = metric.distance(nodes[n.id as usize].pose(), q);
                    prop_assert!(exact <= radius, "query {} entry {} outside", k, n.id);
                    if list.is_exact(i) {
                        prop_assert_eq!(n.distance.to_f64().to_bits(), exact.to_f64().to_bits());
                    } else {
                        prop_assert!(
                            n.distance <= exact,
                            "query {} bound of {} too high",
                            k,
                            n.id
                        );
                    }
                }
            }
            a.finish(nodes, metric, q);
            b.finish(nodes, metric, q);
            prop_assert_eq!(
                a.as_slice(),
                b.as_slice(),
                "within, query {} radius {:?} cap {}",
                k,
                radius,
                cap
            );
            // and the canonical form is the brute-force answer: the `cap`
            // nearest in the radius by (distance, id), all exact
            let mut all: Vec<(R, u32)> = nodes
                .iter()
                .enumerate()
                .map(|(i, n)| (metric.distance(n.pose(), q), i as u32))
                .filter(|&(d, _)| d <= radius)
                .collect();
            all.sort_by(|x, y| x.0.to_f64().total_cmp(&y.0.to_f64()).then(x.1.cmp(&y.1)));
            all.truncate(cap.min(64));
            let got: Vec<(R, u32)> = a.as_slice().iter().map(|n| (n.distance, n.id)).collect();
            prop_assert_eq!(
                got,
                all,
                "within vs brute force, query {} radius {:?}",
                k,
                radius
            );
        }
    }
    Ok(())
}

/// Node clouds: translations mostly in a 100 m box (planar or not), some
/// beyond it, some exact duplicates (ties); rotations uniform-ish or about z.
/// Translation and `[w, x, y, z]` rotation of one node or query.
type RawPose = ([f64; 3], [f64; 4]);

fn cloud_strategy() -> impl Strategy<Value = (bool, Vec<RawPose>, Vec<RawPose>)> {
    let point = (
        0.0..100.0f64,
        0.0..100.0f64,
        0.0..100.0f64,
        -1.0..1.0f64,
        prop::bool::weighted(0.05),
    );
    let quat = prop::array::uniform4(-1.0..1.0f64);
    (
        any::<bool>(),
        prop::collection::vec(
            (point.clone(), quat.clone(), prop::bool::weighted(0.1)),
            1..300,
        ),
        prop::collection::vec((point, quat), 1..40),
    )
        .prop_map(|(planar, nodes, queries)| {
            let fix = |(x, y, z, off, out): (f64, f64, f64, f64, bool), q: [f64; 4]| {
                let mut t = [x, y, if planar { 0.0 } else { z }];
                if out {
                    t[0] += 150.0 * off; // beyond the bounds, on either side
                }
                let q = if planar { [q[0], 0.0, 0.0, q[3]] } else { q };
                (t, q)
            };
            let mut out: Vec<([f64; 3], [f64; 4])> = Vec::new();
            for (p, q, dup) in nodes {
                match out.last() {
                    Some(&last) if dup => out.push(last),
                    _ => out.push(fix(p, q)),
                }
            }
            let queries = queries.into_iter().map(|(p, q)| fix(p, q)).collect();
            (planar, out, queries)
        })
}

fn check_cloud<R: Real>(
    planar: bool,
    pts: &[([f64; 3], [f64; 4])],
    qs: &[([f64; 3], [f64; 4])],
    heads_len: usize,
) -> Result<(), TestCaseError> {
    check_cloud_scaled::<R>(planar, pts, qs, heads_len, 1.0)
}

/// [`check_cloud`] with every fifth node's rotation scaled by `scale` (a
/// quaternion that is not unit: the grid then leaves its unit-norm bounds).
fn check_cloud_scaled<R: Real>(
    planar: bool,
    pts: &[([f64; 3], [f64; 4])],
    qs: &[([f64; 3], [f64; 4])],
    heads_len: usize,
    scale: f64,
) -> Result<(), TestCaseError> {
    let bounds = Bounds::new(
        Vec3::new(R::ZERO, R::ZERO, R::ZERO),
        Vec3::new(
            R::from_f64(100.0),
            R::from_f64(100.0),
            R::from_f64(if planar { 0.0 } else { 100.0 }),
        ),
    );
    let config = dqrrt::Config::<R>::scenario_defaults();
    let metric = config.metric();
    let nodes: Vec<Node<R>> = pts
        .iter()
        .enumerate()
        .map(|(i, &(t, q))| {
            let mut p = pose(t, q);
            if i % 5 == 4 {
                p.rotation = p.rotation.scale(R::from_f64(scale));
            }
            Node::new(p, R::ZERO)
        })
        .collect();
    let mut heads = vec![0u32; heads_len];
    let mut next = vec![0u32; nodes.len()];
    let mut grid = Grid::new(config.neighbour_reach(), &mut heads, &mut next);
    prop_assert!(grid.reset(&bounds, &metric, nodes.len()).is_ok());
    for (i, n) in nodes.iter().enumerate() {
        grid.insert(i as u32, n.pose());
    }
    let mut queries: Vec<Pose<R>> = qs.iter().map(|&(t, q)| pose(t, q)).collect();
    // node poses themselves: distance 0, and the duplicates tie
    queries.extend(nodes.iter().step_by(7).map(|n| *n.pose()));
    let radii = [
        (R::from_f64(20.0), 64),
        (R::from_f64(8.0), 3),
        (R::from_f64(60.0), 64),
        (R::ZERO, 2),
        (R::INFINITY, 5),
    ];
    assert_agree(&nodes, &grid, &metric, &queries, &radii)
}

/// Removal and slot reuse, as the planner does them: half the cloud is
/// inserted, then each op either removes a node (the last node takes its id,
/// [`NearestIndex::swap_remove`], mirrored by `Vec::swap_remove`) or inserts
/// the next pose of the cloud under the next id (with the re-layouts of
/// `grow`); every few ops, and at the end, the grid answers exactly as the
/// brute force over the live nodes, without falling back to the scan.
fn check_removals<R: Real>(
    planar: bool,
    pts: &[([f64; 3], [f64; 4])],
    qs: &[([f64; 3], [f64; 4])],
    heads_len: usize,
    ops: &[(bool, usize)],
) -> Result<(), TestCaseError> {
    let bounds = Bounds::new(
        Vec3::new(R::ZERO, R::ZERO, R::ZERO),
        Vec3::new(
            R::from_f64(100.0),
            R::from_f64(100.0),
            R::from_f64(if planar { 0.0 } else { 100.0 }),
        ),
    );
    let config = dqrrt::Config::<R>::scenario_defaults();
    let metric = config.metric();
    let cloud: Vec<Node<R>> = pts
        .iter()
        .map(|&(t, q)| Node::new(pose(t, q), R::ZERO))
        .collect();
    let mut heads = vec![0u32; heads_len];
    let mut next = vec![0u32; cloud.len()];
    let mut grid = Grid::new(config.neighbour_reach(), &mut heads, &mut next);
    prop_assert!(grid.reset(&bounds, &metric, cloud.len()).is_ok());
    let half = cloud.len().div_ceil(2);
    let mut nodes: Vec<Node<R>> = Vec::new();
    for n in &cloud[..half] {
        grid.insert(nodes.len() as u32, n.pose());
        nodes.push(*n);
        grid.grow(&nodes);
    }
    let mut fresh = cloud[half..].iter();
    let queries: Vec<Pose<R>> = qs.iter().map(|&(t, q)| pose(t, q)).collect();
    let radii = [
        (R::from_f64(20.0), 64),
        (R::from_f64(8.0), 3),
        (R::from_f64(60.0), 64),
        (R::INFINITY, 5),
    ];
    for (k, &(remove, pick)) in ops.iter().enumerate() {
        if remove && nodes.len() > 1 {
            let id = pick % nodes.len();
            prop_assert!(grid.swap_remove(id as u32, &nodes), "op {}", k);
            nodes.swap_remove(id);
        } else if let Some(n) = fresh.next() {
            grid.insert(nodes.len() as u32, n.pose());
            nodes.push(*n);
            grid.grow(&nodes);
        }
        prop_assert!(
            grid.lists_intact(),
            "op {}: the grid fell back to the scan",
            k
        );
        if k % 8 == 7 {
            let mut q = queries.clone();
            q.extend(nodes.iter().step_by(11).map(|n| *n.pose()));
            assert_agree(&nodes, &grid, &metric, &q, &radii)?;
        }
    }
    let mut q = queries.clone();
    q.extend(nodes.iter().step_by(5).map(|n| *n.pose()));
    assert_agree(&nodes, &grid, &metric, &q, &radii)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn grid_equals_linear_under_removal_and_slot_reuse(
        (planar, pts, qs) in cloud_strategy(),
        heads in 1usize..3000,
        ops in prop::collection::vec((prop::bool::weighted(0.6), 0usize..10_000), 1..200),
    ) {
        check_removals::<f64>(planar, &pts, &qs, heads, &ops)?;
        check_removals::<f32>(planar, &pts, &qs, pts.len() / 8 + 1, &ops)?;
    }

    #[test]
    fn grid_equals_linear_on_random_clouds_f64((planar, pts, qs) in cloud_strategy(), heads in 1usize..3000) {
        // below 1/8 node per cell the grid scans linearly; small `heads`
        // forces large cells, large `heads` small ones
        check_cloud::<f64>(planar, &pts, &qs, heads)?;
        check_cloud::<f64>(planar, &pts, &qs, pts.len() / 8 + 1)?;
    }

    #[test]
    fn grid_equals_linear_on_random_clouds_f32((planar, pts, qs) in cloud_strategy(), heads in 1usize..3000) {
        check_cloud::<f32>(planar, &pts, &qs, heads)?;
    }

    /// Nodes whose rotations are not unit (the grid's bounds for unit nodes
    /// must not be used then): the answers stay the linear scan's.
    #[test]
    fn grid_equals_linear_with_non_unit_rotations(
        (planar, pts, qs) in cloud_strategy(),
        heads in 1usize..3000,
        scale in prop_oneof![0.6..0.999f64, 1.001..1.6f64],
    ) {
        check_cloud_scaled::<f64>(planar, &pts, &qs, heads, scale)?;
        check_cloud_scaled::<f32>(planar, &pts, &qs, heads, scale)?;
    }

    /// The shared evaluation either gives the metric's exact bits or proves
    /// the distance is above the limit.
    #[test]
    fn distance_within_is_exact_or_a_proof(
        a in (prop::array::uniform3(-100.0..100.0f64), prop::array::uniform4(-1.0..1.0f64)),
        b in (prop::array::uniform3(-100.0..100.0f64), prop::array::uniform4(-1.0..1.0f64)),
        near in prop::array::uniform4(-1e-3..1e-3f64),
        limit in 0.0..200.0f64,
        w_r in 0.0..20.0f64,
    ) {
        let m = Metric::new(1.0, w_r);
        let pa: Pose<f64> = pose(a.0, a.1);
        // also a rotation very close to the first: small angles, c near 1
        let close = [a.1[0] + near[0], a.1[1] + near[1], a.1[2] + near[2], a.1[3] + near[3]];
        for pb in [pose(b.0, b.1), pose(b.0, close), pose(a.0, close)] {
            let d = m.distance(&pa, &pb);
            match distance_within(&m, &pa, &pb, limit) {
                Some(x) => prop_assert_eq!(x.to_bits(), d.to_bits()),
                None => prop_assert!(d > limit || d.is_nan(), "pruned {} <= {}", d, limit),
            }
            // at the exact distance nothing may be pruned
            prop_assert_eq!(distance_within(&m, &pa, &pb, d).map(f64::to_bits), Some(d.to_bits()));
        }
    }
}

/// Grows the scenario's tree with the grid index for `iterations`.
fn grow<R: Real>(s: &Scenario, steering: Steering, iterations: u32) -> Vec<Node<R>> {
    let zones = s.spheres::<R>();
    let (bounds, start, goal, goal_tolerance) = s.parts::<R>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let config = s.config::<R>(steering, 3);
    let cap = s.planner.max_nodes;
    let mut nodes = vec![Node::<R>::EMPTY; cap];
    let mut heads = vec![0u32; Grid::required_cells(&bounds, config.neighbour_reach(), cap)];
    let mut next = vec![0u32; cap];
    let grid = Grid::new(config.neighbour_reach(), &mut heads, &mut next);
    let mut p: Planner<'_, R, Grid<'_, R>> = Planner::new(problem, config, &mut nodes, grid)
        .unwrap_or_else(|e| panic!("{}: {e}", s.name));
    p.run(iterations);
    p.nodes().to_vec()
}

#[test]
fn grid_equals_linear_on_trees_grown_from_the_scenarios() {
    for (name, text) in ALL {
        let s = Scenario::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"));
        let iterations = if name == "scale-50k" { 1500 } else { 800 };
        let nodes = grow::<f64>(&s, Steering::Screw, iterations);
        let (bounds, ..) = s.parts::<f64>();
        let config = s.config::<f64>(Steering::Screw, 3);
        let metric = config.metric();
        let mut heads =
            vec![0u32; Grid::required_cells(&bounds, config.neighbour_reach(), nodes.len())];
        let mut next = vec![0u32; nodes.len()];
        let mut grid = Grid::new(config.neighbour_reach(), &mut heads, &mut next);
        assert!(grid.reset(&bounds, &metric, nodes.len()).is_ok());
        for (i, n) in nodes.iter().enumerate() {
            grid.insert(i as u32, n.pose());
        }
        // queries: samples the planner could draw, and the tree's own poses
        let mut rng = dqrrt::Rng::new(99);
        let mut queries: Vec<Pose<f64>> = (0..200)
            .map(|_| Pose {
                translation: rng.point_in_box(bounds.min, bounds.max),
                rotation: match bounds.planar_normal() {
                    Some(n) => rng.rotation_about(n),
                    None => rng.rotation(),
                },
            })
            .collect();
        queries.extend(nodes.iter().step_by(13).map(|n| *n.pose()));
        let r = s.planner.rewire_radius;
        let radii = [(r, 64), (r, 8), (s.planner.max_step, 64)];
        if let Err(e) = assert_agree(&nodes, &grid, &metric, &queries, &radii) {
            panic!("{name}: {e}");
        }
    }
}

/// The bits of a run: node count, best cost, path poses.
fn run_bits<R: Real, I: NearestIndex<R>>(
    s: &Scenario,
    steering: Steering,
    index: I,
    iterations: u32,
) -> Vec<u64> {
    run_bits_with(s, steering, index, iterations, false)
}

/// [`run_bits`], with the keep-out zones put in order first when
/// `order_zones` (which must then take).
fn run_bits_with<R: Real, I: NearestIndex<R>>(
    s: &Scenario,
    steering: Steering,
    index: I,
    iterations: u32,
    order_zones: bool,
) -> Vec<u64> {
    let zones = s.spheres::<R>();
    let (bounds, start, goal, goal_tolerance) = s.parts::<R>();
    let problem = Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out: &zones,
    };
    let config = s.config::<R>(steering, 11);
    let mut nodes = vec![Node::<R>::EMPTY; s.planner.max_nodes];
    let mut order = vec![0u16; zones.len()];
    let mut p: Planner<'_, R, I> = Planner::new(problem, config, &mut nodes, index)
        .unwrap_or_else(|e| panic!("{}: {e}", s.name));
    if order_zones {
        assert!(p.order_zones(&mut order), "{}: zones not ordered", s.name);
    }
    let prog = p.run(iterations);
    let mut bits = vec![u64::from(prog.nodes), prog.best_cost.to_bits_u64()];
    let mut path = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
    let _ = p.path(&mut path);
    for q in &path {
        for x in q
            .translation
            .to_array()
            .into_iter()
            .chain(q.rotation.to_array())
        {
            bits.push(x.to_bits_u64());
        }
    }
    bits
}

#[test]
fn same_seed_gives_the_same_path_bits_with_either_index() {
    for (name, text) in ALL {
        if name == "scale-50k" {
            continue; // the linear scan over a 50k tree is too slow for a debug test
        }
        let s = Scenario::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"));
        for steering in [Steering::Screw, Steering::Decoupled] {
            let cap = s.planner.max_nodes;
            let config = s.config::<f64>(steering, 11);
            let (bounds, ..) = s.parts::<f64>();
            let mut heads =
                vec![0u32; Grid::required_cells(&bounds, config.neighbour_reach(), cap)];
            let mut next = vec![0u32; cap];
            let lin = run_bits::<f64, _>(&s, steering, Linear, 700);
            let grd = run_bits::<f64, _>(
                &s,
                steering,
                Grid::new(config.neighbour_reach(), &mut heads, &mut next),
                700,
            );
            assert_eq!(lin, grd, "{name} {steering:?}");
            assert!(
                lin.len() > 2 || lin[1] == f64::INFINITY.to_bits(),
                "{name}: no path and a finite cost"
            );
        }
    }
}

#[test]
fn ordering_the_zones_changes_no_bit_of_the_plan() {
    fn check<R: Real>(s: &Scenario, steering: Steering, iterations: u32) {
        let cap = s.planner.max_nodes;
        let config = s.config::<R>(steering, 11);
        let (bounds, ..) = s.parts::<R>();
        let cells = Grid::required_cells(&bounds, config.neighbour_reach(), cap);
        let (mut h1, mut n1) = (vec![0u32; cells], vec![0u32; cap]);
        let (mut h2, mut n2) = (vec![0u32; cells], vec![0u32; cap]);
        let plain = run_bits_with::<R, _>(
            s,
            steering,
            Grid::new(config.neighbour_reach(), &mut h1, &mut n1),
            iterations,
            false,
        );
        let ordered = run_bits_with::<R, _>(
            s,
            steering,
            Grid::new(config.neighbour_reach(), &mut h2, &mut n2),
            iterations,
            true,
        );
        assert_eq!(plain, ordered, "{} {steering:?}", s.name);
        assert!(plain.len() > 2, "{}: no path to compare", s.name);
    }
    for (name, text) in ALL {
        let s = Scenario::parse(text).unwrap_or_else(|e| panic!("{name}: {e}"));
        if s.keep_out.len() < dqrrt::world::ZoneOrder::<f64>::MIN_ZONES {
            continue;
        }
        let iterations = if name == "scale-50k" { 3000 } else { 1500 };
        for steering in [Steering::Screw, Steering::Decoupled] {
            check::<f64>(&s, steering, iterations);
            check::<f32>(&s, steering, iterations);
        }
    }
}
