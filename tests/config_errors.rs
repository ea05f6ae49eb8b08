//! Every invalid input that `Planner::new` can see gets its own
//! `ConfigError` value, in f32 and f64, and a rejected call leaves the node
//! storage exactly as it was (nothing half-initialised). Valid corner cases
//! next to each rule are accepted.
//!
//! Not covered: `ConfigError::CapacityTooLarge` needs a node slice of
//! `u32::MAX` slots (189 GB in f32), which a test cannot allocate.

use dqrrt::{
    Bounds, Config, ConfigError, GoalTolerance, Linear, NearestIndex, Neighbour, Neighbours, Node,
    Planner, Pose, Problem, Quat, Real, Rewire, Sphere, Vec3,
};
use std::collections::BTreeSet;

/// One problem and configuration, owned (the planner borrows the zones).
#[derive(Clone, Debug)]
struct Case<R: Real> {
    bounds: Bounds<R>,
    start: Pose<R>,
    goal: Pose<R>,
    tol: GoalTolerance<R>,
    zones: Vec<Sphere<R>>,
    config: Config<R>,
    capacity: usize,
}

fn r<R: Real>(x: f64) -> R {
    R::from_f64(x)
}

fn v<R: Real>(x: f64, y: f64, z: f64) -> Vec3<R> {
    Vec3::new(r(x), r(y), r(z))
}

fn about<R: Real>(axis: [f64; 3], angle: f64) -> Quat<R> {
    Quat::from_axis_angle(v(axis[0], axis[1], axis[2]), r(angle))
}

/// A valid 3-D problem: box [0, 100]^3, two zones, the scenario defaults.
fn base<R: Real>() -> Case<R> {
    Case {
        bounds: Bounds::new(v(0.0, 0.0, 0.0), v(100.0, 100.0, 100.0)),
        start: Pose {
            translation: v(5.0, 5.0, 5.0),
            rotation: Quat::IDENTITY,
        },
        goal: Pose {
            translation: v(95.0, 95.0, 95.0),
            rotation: about([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2),
        },
        tol: GoalTolerance {
            translation: r(1.0),
            rotation: r(0.05),
        },
        zones: vec![
            Sphere {
                center: v(50.0, 50.0, 50.0),
                radius: r(10.0),
            },
            Sphere {
                center: v(20.0, 70.0, 30.0),
                radius: r(5.0),
            },
        ],
        config: Config::scenario_defaults(),
        capacity: 64,
    }
}

/// A valid planar problem (z fixed at 0).
fn planar<R: Real>() -> Case<R> {
    let mut c = base::<R>();
    c.bounds = Bounds::new(v(0.0, 0.0, 0.0), v(100.0, 100.0, 0.0));
    c.start.translation = v(5.0, 5.0, 0.0);
    c.goal.translation = v(95.0, 95.0, 0.0);
    c.zones = vec![Sphere {
        center: v(50.0, 50.0, 0.0),
        radius: r(10.0),
    }];
    c
}

/// The bits of every number of a node (pose, cost) and its parent link.
fn node_bits<R: Real>(n: &Node<R>) -> Vec<u64> {
    let p = n.pose();
    let t = p.translation;
    let q = p.rotation;
    let mut b: Vec<u64> = [t.x, t.y, t.z, q.w, q.x, q.y, q.z, n.cost()]
        .iter()
        .map(|x| x.to_bits_u64())
        .collect();
    b.push(n.parent().map_or(u64::MAX, u64::from));
    b
}

/// Storage that is not blank: the tree of a real planning run on another
/// problem, so a half-initialised rejection (e.g. a root written) shows.
fn dirty_storage<R: Real>(capacity: usize) -> Vec<Node<R>> {
    let mut nodes = vec![Node::<R>::EMPTY; capacity.max(1)];
    let mut c = base::<R>();
    c.start.translation = v(7.0, 9.0, 11.0);
    c.config.seed = 99;
    let problem = Problem {
        bounds: c.bounds,
        start: c.start,
        goal: c.goal,
        goal_tolerance: c.tol,
        keep_out: &c.zones,
    };
    if let Ok(mut p) = Planner::<'_, R>::new(problem, c.config, &mut nodes, Linear) {
        p.run(200);
    }
    nodes.truncate(capacity);
    nodes
}

/// Runs `Planner::new` on dirty storage with index `I` and neighbour
/// capacity `K`; on error, checks that the storage is bit-for-bit unchanged.
fn try_new_with<R: Real, I: NearestIndex<R>, const K: usize>(
    c: &Case<R>,
    index: I,
) -> Result<(), ConfigError> {
    let mut nodes = dirty_storage::<R>(c.capacity);
    let before: Vec<Vec<u64>> = nodes.iter().map(node_bits).collect();
    let problem = Problem {
        bounds: c.bounds,
        start: c.start,
        goal: c.goal,
        goal_tolerance: c.tol,
        keep_out: &c.zones,
    };
    let result = Planner::<'_, R, I, K>::new(problem, c.config, &mut nodes, index).map(|p| {
        // a valid planner holds the start as its root
        assert_eq!(p.nodes().len(), 1);
        assert_eq!(p.progress().nodes, 1);
    });
    if result.is_err() {
        let after: Vec<Vec<u64>> = nodes.iter().map(node_bits).collect();
        assert!(
            before == after,
            "a rejected Planner::new changed the storage"
        );
    }
    result
}

fn try_new<R: Real>(c: &Case<R>) -> Result<(), ConfigError> {
    try_new_with::<R, Linear, 64>(c, Linear)
}

/// The non-finite values every number is tried with.
fn non_finite<R: Real>() -> [R; 3] {
    [r(f64::NAN), R::INFINITY, -R::INFINITY]
}

fn set_axis<R: Real>(p: &mut Vec3<R>, k: usize, x: R) {
    match k {
        0 => p.x = x,
        1 => p.y = x,
        _ => p.z = x,
    }
}

fn set_q<R: Real>(q: &mut Quat<R>, k: usize, x: R) {
    match k {
        0 => q.w = x,
        1 => q.x = x,
        2 => q.y = x,
        _ => q.z = x,
    }
}

/// Every rejected case: (label, case, expected error).
fn rejected<R: Real>() -> Vec<(String, Case<R>, ConfigError)> {
    use ConfigError as E;
    let mut out: Vec<(String, Case<R>, ConfigError)> = Vec::new();
    let mut add = |label: String, f: &dyn Fn(&mut Case<R>), e: ConfigError| {
        let mut c = base::<R>();
        f(&mut c);
        out.push((label, c, e));
    };

    add("capacity 0".into(), &|c| c.capacity = 0, E::ZeroCapacity);

    for x in non_finite::<R>() {
        for k in 0..3 {
            add(
                format!("bounds.min[{k}] = {x}"),
                &|c| set_axis(&mut c.bounds.min, k, x),
                E::BoundsNotFinite,
            );
            add(
                format!("bounds.max[{k}] = {x}"),
                &|c| set_axis(&mut c.bounds.max, k, x),
                E::BoundsNotFinite,
            );
        }
    }
    for k in 0..3 {
        add(
            format!("bounds inverted on axis {k}"),
            &|c| set_axis(&mut c.bounds.min, k, r(100.5)),
            E::BoundsInverted,
        );
    }

    for x in non_finite::<R>() {
        for k in 0..3 {
            add(
                format!("start.translation[{k}] = {x}"),
                &|c| set_axis(&mut c.start.translation, k, x),
                E::StartInvalid,
            );
            add(
                format!("goal.translation[{k}] = {x}"),
                &|c| set_axis(&mut c.goal.translation, k, x),
                E::GoalInvalid,
            );
        }
        for k in 0..4 {
            add(
                format!("start.rotation[{k}] = {x}"),
                &|c| set_q(&mut c.start.rotation, k, x),
                E::StartInvalid,
            );
            add(
                format!("goal.rotation[{k}] = {x}"),
                &|c| set_q(&mut c.goal.rotation, k, x),
                E::GoalInvalid,
            );
        }
    }
    // zero, and too small / too large to normalise (the norm under- or overflows)
    let (tiny, huge) = if R::BYTES == 4 {
        (1e-30, 1e30)
    } else {
        (1e-300, 1e300)
    };
    for (name, s) in [("zero", 0.0), ("tiny", tiny), ("huge", huge)] {
        let q = Quat::new(r(s), r(s), r(s), r(s));
        add(
            format!("start rotation {name}"),
            &|c| c.start.rotation = q,
            E::StartInvalid,
        );
        add(
            format!("goal rotation {name}"),
            &|c| c.goal.rotation = q,
            E::GoalInvalid,
        );
    }

    for k in 0..3 {
        add(
            format!("start below bounds on axis {k}"),
            &|c| set_axis(&mut c.start.translation, k, r(-0.001)),
            E::StartOutOfBounds,
        );
        add(
            format!("start above bounds on axis {k}"),
            &|c| set_axis(&mut c.start.translation, k, r(100.001)),
            E::StartOutOfBounds,
        );
        add(
            format!("goal below bounds on axis {k}"),
            &|c| set_axis(&mut c.goal.translation, k, r(-0.001)),
            E::GoalOutOfBounds,
        );
        add(
            format!("goal above bounds on axis {k}"),
            &|c| set_axis(&mut c.goal.translation, k, r(100.001)),
            E::GoalOutOfBounds,
        );
    }

    for (name, p) in [
        ("center", [50.0, 50.0, 50.0]),
        ("surface", [60.0, 50.0, 50.0]),
        ("inside", [52.0, 47.0, 55.0]),
    ] {
        let t = v::<R>(p[0], p[1], p[2]);
        add(
            format!("start at the zone's {name}"),
            &|c| c.start.translation = t,
            E::StartInCollision,
        );
        add(
            format!("goal at the zone's {name}"),
            &|c| c.goal.translation = t,
            E::GoalInCollision,
        );
    }

    for x in non_finite::<R>() {
        add(
            format!("goal tolerance translation {x}"),
            &|c| c.tol.translation = x,
            E::GoalToleranceInvalid,
        );
        add(
            format!("goal tolerance rotation {x}"),
            &|c| c.tol.rotation = x,
            E::GoalToleranceInvalid,
        );
    }
    add(
        "goal tolerance translation -1".into(),
        &|c| c.tol.translation = r(-1.0),
        E::GoalToleranceInvalid,
    );
    add(
        "goal tolerance rotation -1e-9".into(),
        &|c| c.tol.rotation = r(-1e-9),
        E::GoalToleranceInvalid,
    );

    for x in non_finite::<R>() {
        for k in 0..3 {
            add(
                format!("zone center[{k}] = {x}"),
                &|c| set_axis(&mut c.zones[1].center, k, x),
                E::KeepOutInvalid,
            );
        }
        add(
            format!("zone radius {x}"),
            &|c| c.zones[1].radius = x,
            E::KeepOutInvalid,
        );
    }
    add(
        "zone radius 0".into(),
        &|c| c.zones[0].radius = R::ZERO,
        E::KeepOutInvalid,
    );
    add(
        "zone radius -1".into(),
        &|c| c.zones[0].radius = r(-1.0),
        E::KeepOutInvalid,
    );

    let bad_positive = || {
        let mut xs = non_finite::<R>().to_vec();
        xs.extend([R::ZERO, r(-1.0)]);
        xs
    };
    for x in bad_positive() {
        add(
            format!("max_step {x}"),
            &|c| c.config.max_step = x,
            E::MaxStepInvalid,
        );
        add(
            format!("w_t {x}"),
            &|c| c.config.w_t = x,
            E::TranslationWeightInvalid,
        );
        add(
            format!("edge_resolution {x}"),
            &|c| c.config.edge_resolution = x,
            E::EdgeResolutionInvalid,
        );
    }
    for x in [r(f64::NAN), R::INFINITY, -R::INFINITY, r(-0.01), r(1.01)] {
        add(
            format!("goal_bias {x}"),
            &|c| c.config.goal_bias = x,
            E::GoalBiasInvalid,
        );
    }
    for x in [r(f64::NAN), R::INFINITY, -R::INFINITY, r(-1.0)] {
        add(
            format!("w_r {x}"),
            &|c| c.config.w_r = x,
            E::RotationWeightInvalid,
        );
        add(
            format!("rewire Fixed({x})"),
            &|c| c.config.rewire = Rewire::Fixed(x),
            E::RewireRadiusInvalid,
        );
        add(
            format!("rewire Shrinking {{ gamma: {x} }}"),
            &|c| c.config.rewire = Rewire::Shrinking { gamma: x },
            E::RewireRadiusInvalid,
        );
    }
    add(
        "max_neighbours 0".into(),
        &|c| c.config.max_neighbours = 0,
        E::NeighbourCapInvalid,
    );
    add(
        "max_neighbours K + 1".into(),
        &|c| c.config.max_neighbours = 65,
        E::NeighbourCapInvalid,
    );
    add(
        "max_neighbours u32::MAX".into(),
        &|c| c.config.max_neighbours = u32::MAX,
        E::NeighbourCapInvalid,
    );

    // more than 4e9 checks per longest edge; and a diagonal that overflows
    add(
        "edge_resolution 1e-9 in a 100 m box".into(),
        &|c| c.config.edge_resolution = r(1e-9),
        E::ResolutionTooFine,
    );
    let big = if R::BYTES == 4 { 3e38 } else { 1.7e308 };
    add(
        "bounds whose diagonal overflows".into(),
        &|c| c.bounds = Bounds::new(v(-big, -big, -big), v(big, big, big)),
        E::ResolutionTooFine,
    );

    // planar problems
    let mut addp = |label: &str, f: &dyn Fn(&mut Case<R>), e: ConfigError| {
        let mut c = planar::<R>();
        f(&mut c);
        out.push((format!("planar: {label}"), c, e));
    };
    addp(
        "start rotated about x",
        &|c| c.start.rotation = about([1.0, 0.0, 0.0], 0.1),
        E::NotPlanar,
    );
    addp(
        "goal rotated about y",
        &|c| c.goal.rotation = about([0.0, 1.0, 0.0], 0.1),
        E::NotPlanar,
    );
    addp(
        "goal rotated about a tilted axis",
        &|c| c.goal.rotation = about([0.0, 0.1, 0.995], 1.0),
        E::NotPlanar,
    );
    addp(
        "start off the plane",
        &|c| c.start.translation.z = r(0.1),
        E::StartOutOfBounds,
    );
    addp(
        "goal off the plane",
        &|c| c.goal.translation.z = r(-0.1),
        E::GoalOutOfBounds,
    );
    out
}

/// Valid corner cases next to the rules above.
fn accepted<R: Real>() -> Vec<(String, Case<R>)> {
    let mut out: Vec<(String, Case<R>)> = Vec::new();
    let mut add = |label: &str, f: &dyn Fn(&mut Case<R>)| {
        let mut c = base::<R>();
        f(&mut c);
        out.push((label.to_string(), c));
    };
    add("baseline", &|_| {});
    add("capacity 1", &|c| c.capacity = 1);
    add("w_r 0", &|c| c.config.w_r = R::ZERO);
    add("goal_bias 0", &|c| c.config.goal_bias = R::ZERO);
    add("goal_bias 1", &|c| c.config.goal_bias = R::ONE);
    add("zero goal tolerances", &|c| {
        c.tol = GoalTolerance {
            translation: R::ZERO,
            rotation: R::ZERO,
        }
    });
    add("rewire Fixed(0)", &|c| {
        c.config.rewire = Rewire::Fixed(R::ZERO)
    });
    add("rewire Shrinking { gamma: 0 }", &|c| {
        c.config.rewire = Rewire::Shrinking { gamma: R::ZERO }
    });
    add("rewire Shrinking { gamma: 50 }", &|c| {
        c.config.rewire = Rewire::Shrinking { gamma: r(50.0) }
    });
    add("max_neighbours 1", &|c| c.config.max_neighbours = 1);
    add("max_neighbours K", &|c| c.config.max_neighbours = 64);
    add("unnormalised start and goal quaternions", &|c| {
        c.start.rotation = Quat::new(r(2.0), R::ZERO, R::ZERO, R::ZERO);
        c.goal.rotation = Quat::new(r(0.3), r(0.0), r(0.0), r(0.3));
    });
    add("start and goal on the box's corners", &|c| {
        c.start.translation = v(0.0, 0.0, 0.0);
        c.goal.translation = v(100.0, 100.0, 100.0);
    });
    add("start just outside a zone", &|c| {
        c.start.translation = v(60.01, 50.0, 50.0)
    });
    add("no zones", &|c| c.zones.clear());
    add("a degenerate (point) box holding start and goal", &|c| {
        c.bounds = Bounds::new(v(5.0, 5.0, 5.0), v(5.0, 5.0, 5.0));
        c.goal.translation = v(5.0, 5.0, 5.0);
        c.zones.clear();
    });
    let mut p = planar::<R>();
    p.start.rotation = about([0.0, 0.0, 1.0], 2.0);
    p.goal.rotation = about([0.0, 0.0, -1.0], 1.0);
    out.push(("planar with rotations about +-z".into(), p));
    out
}

fn all_rejected_cases<R: Real>() -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    for (label, case, want) in rejected::<R>() {
        let got = try_new(&case);
        assert_eq!(got, Err(want), "{}: {label}", core::any::type_name::<R>());
        seen.insert(format!("{want:?}"));
    }
    seen
}

#[test]
fn each_invalid_input_gives_its_own_error_f64() {
    let seen = all_rejected_cases::<f64>();
    eprintln!("f64: {} distinct errors: {seen:?}", seen.len());
}

#[test]
fn each_invalid_input_gives_its_own_error_f32() {
    let seen = all_rejected_cases::<f32>();
    eprintln!("f32: {} distinct errors: {seen:?}", seen.len());
}

#[test]
fn valid_corner_cases_are_accepted() {
    for (label, case) in accepted::<f64>() {
        assert_eq!(try_new(&case), Ok(()), "f64: {label}");
    }
    for (label, case) in accepted::<f32>() {
        assert_eq!(try_new(&case), Ok(()), "f32: {label}");
    }
}

/// An index that refuses every set-up: the only way to reach `IndexSetup`
/// with the shipped index, which never fails.
struct Refusing;

impl<R: Real> NearestIndex<R> for Refusing {
    fn reset(&mut self, _: &Bounds<R>, _: &dqrrt::Metric<R>, _: usize) -> Result<(), ConfigError> {
        Err(ConfigError::IndexSetup)
    }
    fn insert(&mut self, _: u32, _: &Pose<R>) {}
    fn nearest(
        &self,
        nodes: &[Node<R>],
        m: &dqrrt::Metric<R>,
        q: &Pose<R>,
    ) -> Option<Neighbour<R>> {
        NearestIndex::<R>::nearest(&Linear, nodes, m, q)
    }
    fn within<const K: usize>(
        &self,
        nodes: &[Node<R>],
        m: &dqrrt::Metric<R>,
        q: &Pose<R>,
        radius: R,
        out: &mut Neighbours<R, K>,
    ) {
        NearestIndex::<R>::within(&Linear, nodes, m, q, radius, out)
    }
}

#[test]
fn index_set_up_failure_is_reported_and_touches_nothing() {
    assert_eq!(
        try_new_with::<f64, Refusing, 64>(&base(), Refusing),
        Err(ConfigError::IndexSetup)
    );
    assert_eq!(
        try_new_with::<f32, Refusing, 64>(&base(), Refusing),
        Err(ConfigError::IndexSetup)
    );
}

#[test]
fn neighbour_cap_follows_the_planners_scratch_capacity() {
    let mut c = base::<f64>();
    c.config.max_neighbours = 8;
    assert_eq!(try_new_with::<f64, Linear, 8>(&c, Linear), Ok(()));
    c.config.max_neighbours = 9;
    assert_eq!(
        try_new_with::<f64, Linear, 8>(&c, Linear),
        Err(ConfigError::NeighbourCapInvalid)
    );
}

#[test]
fn every_reachable_error_variant_is_produced_and_displays_distinctly() {
    let mut seen = all_rejected_cases::<f64>();
    seen.insert(format!("{:?}", ConfigError::IndexSetup)); // see the test above
    use ConfigError as E;
    let all = [
        E::ZeroCapacity,
        E::CapacityTooLarge,
        E::BoundsNotFinite,
        E::BoundsInverted,
        E::StartInvalid,
        E::GoalInvalid,
        E::StartOutOfBounds,
        E::GoalOutOfBounds,
        E::StartInCollision,
        E::GoalInCollision,
        E::NotPlanar,
        E::GoalToleranceInvalid,
        E::KeepOutInvalid,
        E::MaxStepInvalid,
        E::GoalBiasInvalid,
        E::TranslationWeightInvalid,
        E::RotationWeightInvalid,
        E::EdgeResolutionInvalid,
        E::RewireRadiusInvalid,
        E::NeighbourCapInvalid,
        E::ResolutionTooFine,
        E::IndexSetup,
    ];
    let unreached: Vec<String> = all
        .iter()
        .map(|e| format!("{e:?}"))
        .filter(|e| !seen.contains(e))
        .collect();
    // CapacityTooLarge cannot be reached by a test (see the module docs)
    assert_eq!(unreached, vec!["CapacityTooLarge".to_string()]);
    let texts: BTreeSet<String> = all.iter().map(|e| e.to_string()).collect();
    assert_eq!(texts.len(), all.len(), "two errors display the same text");
    assert!(texts.iter().all(|t| !t.is_empty()));
}
