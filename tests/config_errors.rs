//! Every invalid input that `Planner::new` can see gets its own
//! `ConfigError` value, in f32 and f64, and a rejected call leaves the node
//! storage exactly as it was (nothing half-initialised). Valid corner cases
//! next to each rule are accepted.
//!
//! The cases are two tables: [`Rejected::TABLE`] (a mutation of a valid
//! problem, the indices and values it is tried at, the error it must give)
//! and [`Accepted::TABLE`]; each case's label is in every assertion message.
//!
//! Not covered: `ConfigError::CapacityTooLarge` needs a node slice of
//! `u32::MAX` slots (189 GB in f32), which a test cannot allocate.

use dqrrt::{
    Bounds, Config, ConfigError, GoalTolerance, Linear, NearestIndex, Neighbour, Neighbours, Node,
    Planner, Pose, Problem, Quat, Real, Rewire, Sphere, Vec3,
};
use std::collections::BTreeSet;

mod common;
use ConfigError as E;
use Over::{Axes, Components, Once};
use Valid::{Planar, Space};
use Values::{Fixed, Negative, NonFinite, NotPositive, NotProbability};
use common::{q4, v3};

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

fn about<R: Real>(axis: [f64; 3], angle: f64) -> Quat<R> {
    Quat::from_axis_angle(v3(axis), r(angle))
}

/// A valid 3-D problem: box [0, 100]^3, two zones, the scenario defaults.
fn base<R: Real>() -> Case<R> {
    Case {
        bounds: Bounds::new(v3([0.0, 0.0, 0.0]), v3([100.0, 100.0, 100.0])),
        start: Pose {
            translation: v3([5.0, 5.0, 5.0]),
            rotation: Quat::IDENTITY,
        },
        goal: Pose {
            translation: v3([95.0, 95.0, 95.0]),
            rotation: about([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2),
        },
        tol: GoalTolerance {
            translation: r(1.0),
            rotation: r(0.05),
        },
        zones: vec![
            Sphere {
                center: v3([50.0, 50.0, 50.0]),
                radius: r(10.0),
            },
            Sphere {
                center: v3([20.0, 70.0, 30.0]),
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
    c.bounds = Bounds::new(v3([0.0, 0.0, 0.0]), v3([100.0, 100.0, 0.0]));
    c.start.translation = v3([5.0, 5.0, 0.0]);
    c.goal.translation = v3([95.0, 95.0, 0.0]);
    c.zones = vec![Sphere {
        center: v3([50.0, 50.0, 0.0]),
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
    c.start.translation = v3([7.0, 9.0, 11.0]);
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
/// `label` names the case in the assertion messages.
fn try_new_with<R: Real, I: NearestIndex<R>, const K: usize>(
    label: &str,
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
        assert_eq!(p.nodes().len(), 1, "{label}: tree of the new planner");
        assert_eq!(
            p.progress().nodes,
            1,
            "{label}: progress of the new planner"
        );
    });
    if result.is_err() {
        let after: Vec<Vec<u64>> = nodes.iter().map(node_bits).collect();
        assert!(
            before == after,
            "{label}: a rejected Planner::new changed the storage"
        );
    }
    result
}

fn try_new<R: Real>(label: &str, c: &Case<R>) -> Result<(), ConfigError> {
    try_new_with::<R, Linear, 64>(label, c, Linear)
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

/// A quaternion with four equal components.
fn all4<R: Real>(s: f64) -> Quat<R> {
    q4([s; 4])
}

/// The valid problem a table row starts from.
#[derive(Clone, Copy)]
enum Valid {
    /// [`base`]: a 3-D box with two zones
    Space,
    /// [`planar`]: z fixed at 0 (the row's label starts with "planar: ")
    Planar,
}

/// The indices a row's mutation is tried at, each a case of its own.
#[derive(Clone, Copy)]
enum Over {
    /// once (the mutation is passed index 0)
    Once,
    /// each axis of a vector: 0, 1, 2 (x, y, z)
    Axes,
    /// each component of a quaternion: 0 to 3 (w, x, y, z)
    Components,
}

/// The values a row's mutation is tried with (in the precision under
/// test), each a case of its own.
#[derive(Clone, Copy)]
enum Values {
    /// none: the mutation sets a fixed value (it is passed 0)
    Fixed,
    /// NaN, +inf, -inf
    NonFinite,
    /// the non-finite values, 0 and -1: for a number that must be positive
    NotPositive,
    /// the non-finite values and -1: for a number that must be at least 0
    Negative,
    /// the non-finite values, -0.01 and 1.01: for a probability
    NotProbability,
}

impl Valid {
    fn case<R: Real>(self) -> Case<R> {
        match self {
            Space => base(),
            Planar => planar(),
        }
    }
    fn prefix(self) -> &'static str {
        match self {
            Space => "",
            Planar => "planar: ",
        }
    }
}

impl Over {
    fn indices(self) -> std::ops::Range<usize> {
        match self {
            Once => 0..1,
            Axes => 0..3,
            Components => 0..4,
        }
    }
}

impl Values {
    fn of<R: Real>(self) -> Vec<R> {
        let more: &[f64] = match self {
            Fixed => return vec![R::ZERO],
            NonFinite => &[],
            NotPositive => &[0.0, -1.0],
            Negative => &[-1.0],
            NotProbability => &[-0.01, 1.01],
        };
        let non_finite = [r(f64::NAN), R::INFINITY, -R::INFINITY];
        non_finite
            .into_iter()
            .chain(more.iter().map(|&x| r(x)))
            .collect()
    }
}

/// One row of [`Rejected::TABLE`]: a mutation of a valid problem that
/// breaks one rule of `Planner::new`, and the error it must give. A row is
/// one case per index in `over` and value in `values`, labelled
/// "`what`[k] = x", "`what` x", "`what` on axis k" or "`what`".
struct Rejected<R: Real> {
    what: &'static str,
    from: Valid,
    over: Over,
    values: Values,
    /// the mutation, given the index and the value of the case
    set: fn(&mut Case<R>, usize, R),
    want: ConfigError,
}

impl<R: Real> Rejected<R> {
    const TABLE: &'static [Self] = &[
        Rejected {
            what: "capacity 0",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.capacity = 0,
            want: E::ZeroCapacity,
        },
        // bounds
        Rejected {
            what: "bounds.min",
            from: Space,
            over: Axes,
            values: NonFinite,
            set: |c, k, x| set_axis(&mut c.bounds.min, k, x),
            want: E::BoundsNotFinite,
        },
        Rejected {
            what: "bounds.max",
            from: Space,
            over: Axes,
            values: NonFinite,
            set: |c, k, x| set_axis(&mut c.bounds.max, k, x),
            want: E::BoundsNotFinite,
        },
        Rejected {
            what: "bounds inverted",
            from: Space,
            over: Axes,
            values: Fixed,
            set: |c, k, _| set_axis(&mut c.bounds.min, k, r(100.5)),
            want: E::BoundsInverted,
        },
        // start and goal poses
        Rejected {
            what: "start.translation",
            from: Space,
            over: Axes,
            values: NonFinite,
            set: |c, k, x| set_axis(&mut c.start.translation, k, x),
            want: E::StartInvalid,
        },
        Rejected {
            what: "goal.translation",
            from: Space,
            over: Axes,
            values: NonFinite,
            set: |c, k, x| set_axis(&mut c.goal.translation, k, x),
            want: E::GoalInvalid,
        },
        Rejected {
            what: "start.rotation",
            from: Space,
            over: Components,
            values: NonFinite,
            set: |c, k, x| set_q(&mut c.start.rotation, k, x),
            want: E::StartInvalid,
        },
        Rejected {
            what: "goal.rotation",
            from: Space,
            over: Components,
            values: NonFinite,
            set: |c, k, x| set_q(&mut c.goal.rotation, k, x),
            want: E::GoalInvalid,
        },
        // zero, and too small / too large to normalise (the norm under- or
        // overflows)
        Rejected {
            what: "start rotation zero",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.start.rotation = all4(0.0),
            want: E::StartInvalid,
        },
        Rejected {
            what: "goal rotation zero",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.goal.rotation = all4(0.0),
            want: E::GoalInvalid,
        },
        Rejected {
            what: "start rotation tiny",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.start.rotation = all4(tiny::<R>()),
            want: E::StartInvalid,
        },
        Rejected {
            what: "goal rotation tiny",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.goal.rotation = all4(tiny::<R>()),
            want: E::GoalInvalid,
        },
        Rejected {
            what: "start rotation huge",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.start.rotation = all4(huge::<R>()),
            want: E::StartInvalid,
        },
        Rejected {
            what: "goal rotation huge",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.goal.rotation = all4(huge::<R>()),
            want: E::GoalInvalid,
        },
        Rejected {
            what: "start below bounds",
            from: Space,
            over: Axes,
            values: Fixed,
            set: |c, k, _| set_axis(&mut c.start.translation, k, r(-0.001)),
            want: E::StartOutOfBounds,
        },
        Rejected {
            what: "start above bounds",
            from: Space,
            over: Axes,
            values: Fixed,
            set: |c, k, _| set_axis(&mut c.start.translation, k, r(100.001)),
            want: E::StartOutOfBounds,
        },
        Rejected {
            what: "goal below bounds",
            from: Space,
            over: Axes,
            values: Fixed,
            set: |c, k, _| set_axis(&mut c.goal.translation, k, r(-0.001)),
            want: E::GoalOutOfBounds,
        },
        Rejected {
            what: "goal above bounds",
            from: Space,
            over: Axes,
            values: Fixed,
            set: |c, k, _| set_axis(&mut c.goal.translation, k, r(100.001)),
            want: E::GoalOutOfBounds,
        },
        // in the first zone (centre (50, 50, 50), radius 10)
        Rejected {
            what: "start at the zone's center",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.start.translation = v3([50.0, 50.0, 50.0]),
            want: E::StartInCollision,
        },
        Rejected {
            what: "goal at the zone's center",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.goal.translation = v3([50.0, 50.0, 50.0]),
            want: E::GoalInCollision,
        },
        Rejected {
            what: "start at the zone's surface",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.start.translation = v3([60.0, 50.0, 50.0]),
            want: E::StartInCollision,
        },
        Rejected {
            what: "goal at the zone's surface",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.goal.translation = v3([60.0, 50.0, 50.0]),
            want: E::GoalInCollision,
        },
        Rejected {
            what: "start at the zone's inside",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.start.translation = v3([52.0, 47.0, 55.0]),
            want: E::StartInCollision,
        },
        Rejected {
            what: "goal at the zone's inside",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.goal.translation = v3([52.0, 47.0, 55.0]),
            want: E::GoalInCollision,
        },
        // goal tolerance
        Rejected {
            what: "goal tolerance translation",
            from: Space,
            over: Once,
            values: NonFinite,
            set: |c, _, x| c.tol.translation = x,
            want: E::GoalToleranceInvalid,
        },
        Rejected {
            what: "goal tolerance rotation",
            from: Space,
            over: Once,
            values: NonFinite,
            set: |c, _, x| c.tol.rotation = x,
            want: E::GoalToleranceInvalid,
        },
        Rejected {
            what: "goal tolerance translation -1",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.tol.translation = r(-1.0),
            want: E::GoalToleranceInvalid,
        },
        Rejected {
            what: "goal tolerance rotation -1e-9",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.tol.rotation = r(-1e-9),
            want: E::GoalToleranceInvalid,
        },
        // keep-out zones
        Rejected {
            what: "zone center",
            from: Space,
            over: Axes,
            values: NonFinite,
            set: |c, k, x| set_axis(&mut c.zones[1].center, k, x),
            want: E::KeepOutInvalid,
        },
        Rejected {
            what: "zone radius",
            from: Space,
            over: Once,
            values: NonFinite,
            set: |c, _, x| c.zones[1].radius = x,
            want: E::KeepOutInvalid,
        },
        Rejected {
            what: "zone radius 0",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.zones[0].radius = R::ZERO,
            want: E::KeepOutInvalid,
        },
        Rejected {
            what: "zone radius -1",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.zones[0].radius = r(-1.0),
            want: E::KeepOutInvalid,
        },
        // configuration
        Rejected {
            what: "max_step",
            from: Space,
            over: Once,
            values: NotPositive,
            set: |c, _, x| c.config.max_step = x,
            want: E::MaxStepInvalid,
        },
        Rejected {
            what: "w_t",
            from: Space,
            over: Once,
            values: NotPositive,
            set: |c, _, x| c.config.w_t = x,
            want: E::TranslationWeightInvalid,
        },
        Rejected {
            what: "edge_resolution",
            from: Space,
            over: Once,
            values: NotPositive,
            set: |c, _, x| c.config.edge_resolution = x,
            want: E::EdgeResolutionInvalid,
        },
        Rejected {
            what: "goal_bias",
            from: Space,
            over: Once,
            values: NotProbability,
            set: |c, _, x| c.config.goal_bias = x,
            want: E::GoalBiasInvalid,
        },
        Rejected {
            what: "w_r",
            from: Space,
            over: Once,
            values: Negative,
            set: |c, _, x| c.config.w_r = x,
            want: E::RotationWeightInvalid,
        },
        Rejected {
            what: "rewire Fixed",
            from: Space,
            over: Once,
            values: Negative,
            set: |c, _, x| c.config.rewire = Rewire::Fixed(x),
            want: E::RewireRadiusInvalid,
        },
        Rejected {
            what: "rewire Shrinking gamma",
            from: Space,
            over: Once,
            values: Negative,
            set: |c, _, x| c.config.rewire = Rewire::Shrinking { gamma: x },
            want: E::RewireRadiusInvalid,
        },
        Rejected {
            what: "max_neighbours 0",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.config.max_neighbours = 0,
            want: E::NeighbourCapInvalid,
        },
        Rejected {
            what: "max_neighbours K + 1",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.config.max_neighbours = 65,
            want: E::NeighbourCapInvalid,
        },
        Rejected {
            what: "max_neighbours u32::MAX",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.config.max_neighbours = u32::MAX,
            want: E::NeighbourCapInvalid,
        },
        // more than 4e9 checks per longest edge; and a diagonal that overflows
        Rejected {
            what: "edge_resolution 1e-9 in a 100 m box",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.config.edge_resolution = r(1e-9),
            want: E::ResolutionTooFine,
        },
        Rejected {
            what: "bounds whose diagonal overflows",
            from: Space,
            over: Once,
            values: Fixed,
            set: |c, _, _| {
                let big = if R::BYTES == 4 { 3e38 } else { 1.7e308 };
                c.bounds = Bounds::new(v3([-big; 3]), v3([big; 3]))
            },
            want: E::ResolutionTooFine,
        },
        // planar problems
        Rejected {
            what: "start rotated about x",
            from: Planar,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.start.rotation = about([1.0, 0.0, 0.0], 0.1),
            want: E::NotPlanar,
        },
        Rejected {
            what: "goal rotated about y",
            from: Planar,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.goal.rotation = about([0.0, 1.0, 0.0], 0.1),
            want: E::NotPlanar,
        },
        Rejected {
            what: "goal rotated about a tilted axis",
            from: Planar,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.goal.rotation = about([0.0, 0.1, 0.995], 1.0),
            want: E::NotPlanar,
        },
        Rejected {
            what: "start off the plane",
            from: Planar,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.start.translation.z = r(0.1),
            want: E::StartOutOfBounds,
        },
        Rejected {
            what: "goal off the plane",
            from: Planar,
            over: Once,
            values: Fixed,
            set: |c, _, _| c.goal.translation.z = r(-0.1),
            want: E::GoalOutOfBounds,
        },
    ];
}

/// A component too small to normalise (its square underflows).
fn tiny<R: Real>() -> f64 {
    if R::BYTES == 4 { 1e-30 } else { 1e-300 }
}

/// A component too large to normalise (its square overflows).
fn huge<R: Real>() -> f64 {
    if R::BYTES == 4 { 1e30 } else { 1e300 }
}

/// Every rejected case of [`Rejected::TABLE`]: (label, case, expected error).
fn rejected<R: Real>() -> Vec<(String, Case<R>, ConfigError)> {
    let mut out = Vec::new();
    for row in Rejected::<R>::TABLE {
        for k in row.over.indices() {
            for x in row.values.of::<R>() {
                let mut c = row.from.case::<R>();
                (row.set)(&mut c, k, x);
                let what = row.what;
                let label = match (row.over, row.values) {
                    (Once, Fixed) => what.to_string(),
                    (Once, _) => format!("{what} {x}"),
                    (_, Fixed) => format!("{what} on axis {k}"),
                    (_, _) => format!("{what}[{k}] = {x}"),
                };
                out.push((format!("{}{label}", row.from.prefix()), c, row.want));
            }
        }
    }
    out
}

/// One row of [`Accepted::TABLE`]: a valid corner case next to the rules
/// above, as a mutation of a valid problem; `Planner::new` must accept it.
struct Accepted<R: Real> {
    what: &'static str,
    from: Valid,
    set: fn(&mut Case<R>),
}

impl<R: Real> Accepted<R> {
    const TABLE: &'static [Self] = &[
        Accepted {
            what: "baseline",
            from: Space,
            set: |_| {},
        },
        Accepted {
            what: "capacity 1",
            from: Space,
            set: |c| c.capacity = 1,
        },
        Accepted {
            what: "w_r 0",
            from: Space,
            set: |c| c.config.w_r = R::ZERO,
        },
        Accepted {
            what: "goal_bias 0",
            from: Space,
            set: |c| c.config.goal_bias = R::ZERO,
        },
        Accepted {
            what: "goal_bias 1",
            from: Space,
            set: |c| c.config.goal_bias = R::ONE,
        },
        Accepted {
            what: "zero goal tolerances",
            from: Space,
            set: |c| {
                c.tol = GoalTolerance {
                    translation: R::ZERO,
                    rotation: R::ZERO,
                }
            },
        },
        Accepted {
            what: "rewire Fixed(0)",
            from: Space,
            set: |c| c.config.rewire = Rewire::Fixed(R::ZERO),
        },
        Accepted {
            what: "rewire Shrinking { gamma: 0 }",
            from: Space,
            set: |c| c.config.rewire = Rewire::Shrinking { gamma: R::ZERO },
        },
        Accepted {
            what: "rewire Shrinking { gamma: 50 }",
            from: Space,
            set: |c| c.config.rewire = Rewire::Shrinking { gamma: r(50.0) },
        },
        Accepted {
            what: "max_neighbours 1",
            from: Space,
            set: |c| c.config.max_neighbours = 1,
        },
        Accepted {
            what: "max_neighbours K",
            from: Space,
            set: |c| c.config.max_neighbours = 64,
        },
        Accepted {
            what: "unnormalised start and goal quaternions",
            from: Space,
            set: |c| {
                c.start.rotation = q4([2.0, 0.0, 0.0, 0.0]);
                c.goal.rotation = q4([0.3, 0.0, 0.0, 0.3]);
            },
        },
        Accepted {
            what: "start and goal on the box's corners",
            from: Space,
            set: |c| {
                c.start.translation = v3([0.0, 0.0, 0.0]);
                c.goal.translation = v3([100.0, 100.0, 100.0]);
            },
        },
        Accepted {
            what: "start just outside a zone",
            from: Space,
            set: |c| c.start.translation = v3([60.01, 50.0, 50.0]),
        },
        Accepted {
            what: "no zones",
            from: Space,
            set: |c| c.zones.clear(),
        },
        Accepted {
            what: "a degenerate (point) box holding start and goal",
            from: Space,
            set: |c| {
                c.bounds = Bounds::new(v3([5.0, 5.0, 5.0]), v3([5.0, 5.0, 5.0]));
                c.goal.translation = v3([5.0, 5.0, 5.0]);
                c.zones.clear();
            },
        },
        Accepted {
            what: "with rotations about +-z",
            from: Planar,
            set: |c| {
                c.start.rotation = about([0.0, 0.0, 1.0], 2.0);
                c.goal.rotation = about([0.0, 0.0, -1.0], 1.0);
            },
        },
    ];
}

/// Every case of [`Accepted::TABLE`]: (label, case).
fn accepted<R: Real>() -> Vec<(String, Case<R>)> {
    Accepted::<R>::TABLE
        .iter()
        .map(|row| {
            let mut c = row.from.case::<R>();
            (row.set)(&mut c);
            (format!("{}{}", row.from.prefix(), row.what), c)
        })
        .collect()
}

fn all_rejected_cases<R: Real>() -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    for (label, case, want) in rejected::<R>() {
        let label = format!("{}: {label}", core::any::type_name::<R>());
        let got = try_new(&label, &case);
        assert_eq!(got, Err(want), "{label}");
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
        let label = format!("f64: {label}");
        assert_eq!(try_new(&label, &case), Ok(()), "{label}");
    }
    for (label, case) in accepted::<f32>() {
        let label = format!("f32: {label}");
        assert_eq!(try_new(&label, &case), Ok(()), "{label}");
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
        try_new_with::<f64, Refusing, 64>("f64, Refusing", &base(), Refusing),
        Err(ConfigError::IndexSetup)
    );
    assert_eq!(
        try_new_with::<f32, Refusing, 64>("f32, Refusing", &base(), Refusing),
        Err(ConfigError::IndexSetup)
    );
}

#[test]
fn neighbour_cap_follows_the_planners_scratch_capacity() {
    let mut c = base::<f64>();
    c.config.max_neighbours = 8;
    assert_eq!(
        try_new_with::<f64, Linear, 8>("K 8, cap 8", &c, Linear),
        Ok(())
    );
    c.config.max_neighbours = 9;
    assert_eq!(
        try_new_with::<f64, Linear, 8>("K 8, cap 9", &c, Linear),
        Err(ConfigError::NeighbourCapInvalid)
    );
}

#[test]
fn every_reachable_error_variant_is_produced_and_displays_distinctly() {
    let mut seen = all_rejected_cases::<f64>();
    seen.insert(format!("{:?}", ConfigError::IndexSetup)); // see the test above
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

// ---------------------------------------------------------------------------
// Rendezvous constraints: every bad input of a `ConstrainedWorld`, through
// `Planner::with_world`, gives its own error and leaves the storage as it was

/// The base problem with constraints that its start and goal satisfy: a
/// corridor and alignment about the goal (port 4 m beyond it along +y, axis
/// -y, the goal's body x along +y), a keep-in on body z toward a point high
/// above the box, and a keep-out of body z from +x.
#[derive(Clone, Debug)]
struct Constrained<R: Real> {
    case: Case<R>,
    approach: Option<dqrrt::Approach<R>>,
    keep_in: Vec<dqrrt::KeepIn<R>>,
    keep_out: Vec<dqrrt::KeepOutCone<R>>,
}

fn constrained<R: Real>() -> Constrained<R> {
    Constrained {
        case: base::<R>(),
        approach: Some(dqrrt::Approach {
            port: v3([95.0, 99.0, 95.0]),
            axis: v3([0.0, -1.0, 0.0]),
            half_angle: r(0.26),
            radius: r(10.0),
            body_point: v3([0.0, 0.0, 0.0]),
            alignment: Some(dqrrt::Alignment {
                body_axis: v3([1.0, 0.0, 0.0]),
                half_angle: r(0.2),
            }),
        }),
        keep_in: vec![dqrrt::KeepIn {
            body_axis: v3([0.0, 0.0, 1.0]),
            target: v3([50.0, 50.0, 1000.0]),
            half_angle: r(0.3),
        }],
        keep_out: vec![dqrrt::KeepOutCone {
            body_axis: v3([0.0, 0.0, 1.0]),
            direction: v3([1.0, 0.0, 0.0]),
            half_angle: r(0.5),
        }],
    }
}

/// `Planner::with_world` on dirty storage with a `ConstrainedWorld` around
/// the case's spheres; on error the storage must be bit-for-bit unchanged.
fn try_constrained<R: Real>(label: &str, c: &Constrained<R>) -> Result<(), ConfigError> {
    let mut nodes = dirty_storage::<R>(c.case.capacity);
    let before: Vec<Vec<u64>> = nodes.iter().map(node_bits).collect();
    let problem = Problem {
        bounds: c.case.bounds,
        start: c.case.start,
        goal: c.case.goal,
        goal_tolerance: c.case.tol,
        keep_out: &[],
    };
    let world = dqrrt::ConstrainedWorld::new(
        dqrrt::SphereWorld::new(&c.case.zones),
        dqrrt::Constraints {
            approach: c.approach,
            keep_in: &c.keep_in,
            keep_out: &c.keep_out,
        },
    );
    let result = Planner::<'_, R, Linear, 64, _>::with_world(
        problem,
        c.case.config,
        &mut nodes,
        Linear,
        world,
    )
    .map(|p| assert_eq!(p.nodes().len(), 1, "{label}: tree of the new planner"));
    if result.is_err() {
        let after: Vec<Vec<u64>> = nodes.iter().map(node_bits).collect();
        assert!(
            before == after,
            "{label}: a rejected constrained planner changed the storage"
        );
    }
    result
}

/// A mutation of a [`Constrained`] case.
type ConstrainedEdit<R> = Box<dyn Fn(&mut Constrained<R>)>;

/// A mutation of [`constrained`], the error it must give.
type ConstrainedRow<R> = (String, ConstrainedEdit<R>, ConfigError);

/// Every rejected constrained case: zero and non-finite axes, angles outside
/// `(0, pi)` (0, `-0.0`, negative, pi, above pi, NaN, inf), radii that are not
/// positive and finite, a non-finite port or target, too many cones, and
/// starts and goals that break each constraint.
fn constrained_rejected<R: Real>() -> Vec<ConstrainedRow<R>> {
    use dqrrt::Constraint as C;
    let bad_angles = [
        0.0,
        -0.0,
        -0.1,
        std::f64::consts::PI,
        4.0,
        f64::NAN,
        f64::INFINITY,
    ];
    let bad_radii = [0.0, -0.0, -1.0, f64::NAN, f64::INFINITY];
    let bad_axes = [
        [0.0, 0.0, 0.0],
        [f64::NAN, 1.0, 0.0],
        [f64::INFINITY, 0.0, 0.0],
    ];
    let mut rows: Vec<ConstrainedRow<R>> = Vec::new();
    let mut push = |what: String, f: ConstrainedEdit<R>, e: ConfigError| {
        rows.push((what, f, e));
    };
    fn ap<R: Real>(c: &mut Constrained<R>) -> &mut dqrrt::Approach<R> {
        c.approach.as_mut().expect("the base case has an approach")
    }
    fn al<R: Real>(c: &mut Constrained<R>) -> &mut dqrrt::Alignment<R> {
        ap(c)
            .alignment
            .as_mut()
            .expect("the base case has an alignment")
    }
    for x in bad_angles {
        push(
            format!("approach half_angle {x}"),
            Box::new(move |c| ap(c).half_angle = r(x)),
            E::ApproachInvalid,
        );
        push(
            format!("alignment half_angle {x}"),
            Box::new(move |c| al(c).half_angle = r(x)),
            E::AlignmentInvalid,
        );
        push(
            format!("keep-in half_angle {x}"),
            Box::new(move |c| c.keep_in[0].half_angle = r(x)),
            E::KeepInInvalid,
        );
        push(
            format!("keep-out half_angle {x}"),
            Box::new(move |c| c.keep_out[0].half_angle = r(x)),
            E::KeepOutConeInvalid,
        );
    }
    for x in bad_radii {
        push(
            format!("approach radius {x}"),
            Box::new(move |c| ap(c).radius = r(x)),
            E::ApproachInvalid,
        );
    }
    for a in bad_axes {
        push(
            format!("approach axis {a:?}"),
            Box::new(move |c| ap(c).axis = v3(a)),
            E::ApproachInvalid,
        );
        push(
            format!("alignment body_axis {a:?}"),
            Box::new(move |c| al(c).body_axis = v3(a)),
            E::AlignmentInvalid,
        );
        push(
            format!("keep-in body_axis {a:?}"),
            Box::new(move |c| c.keep_in[0].body_axis = v3(a)),
            E::KeepInInvalid,
        );
        push(
            format!("keep-out body_axis {a:?}"),
            Box::new(move |c| c.keep_out[0].body_axis = v3(a)),
            E::KeepOutConeInvalid,
        );
        push(
            format!("keep-out direction {a:?}"),
            Box::new(move |c| c.keep_out[0].direction = v3(a)),
            E::KeepOutConeInvalid,
        );
    }
    for x in [f64::NAN, f64::INFINITY] {
        push(
            format!("approach port {x}"),
            Box::new(move |c| ap(c).port = v3([x, 99.0, 95.0])),
            E::ApproachInvalid,
        );
        push(
            format!("approach body_point {x}"),
            Box::new(move |c| ap(c).body_point = v3([0.0, x, 0.0])),
            E::ApproachInvalid,
        );
        push(
            format!("keep-in target {x}"),
            Box::new(move |c| c.keep_in[0].target = v3([50.0, 50.0, x])),
            E::KeepInInvalid,
        );
    }
    push(
        "17 keep-in cones".into(),
        Box::new(|c| c.keep_in = vec![c.keep_in[0]; 17]),
        E::KeepInInvalid,
    );
    push(
        "17 keep-out cones".into(),
        Box::new(|c| c.keep_out = vec![c.keep_out[0]; 17]),
        E::KeepOutConeInvalid,
    );
    // start and goal that break one constraint each
    push(
        "start's star tracker (body z) on the Sun (+x)".into(),
        Box::new(|c| {
            // without the keep-in on body z, which this start breaks first
            c.keep_in.clear();
            c.case.start.rotation = about([0.0, 1.0, 0.0], std::f64::consts::FRAC_PI_2);
        }),
        E::StartViolatesConstraint(C::KeepOut(0)),
    );
    push(
        "keep-in target below the start".into(),
        Box::new(|c| c.keep_in[0].target = v3([5.0, 5.0, -1000.0])),
        E::StartViolatesConstraint(C::KeepIn(0)),
    );
    push(
        "goal off the corridor's axis".into(),
        Box::new(|c| ap(c).port = v3([95.0, 99.0, 99.0])),
        E::GoalViolatesConstraint(C::Corridor),
    );
    push(
        "goal's docking axis turned away from the port".into(),
        Box::new(|c| c.case.goal.rotation = Quat::IDENTITY),
        E::GoalViolatesConstraint(C::Alignment),
    );
    rows
}

fn constrained_cases_are_refused<R: Real>() {
    let ok = constrained::<R>();
    assert_eq!(
        try_constrained("baseline", &ok),
        Ok(()),
        "the base case is valid"
    );
    let mut seen = BTreeSet::new();
    for (what, set, want) in constrained_rejected::<R>() {
        let label = format!("{}: {what}", core::any::type_name::<R>());
        let mut c = constrained::<R>();
        set(&mut c);
        assert_eq!(try_constrained(&label, &c), Err(want), "{label}");
        seen.insert(format!("{want:?}"));
    }
    // every constraint error of the API is among them
    assert_eq!(seen.len(), 8, "{seen:?}");
}

#[test]
fn each_invalid_constraint_gives_its_own_error_and_touches_nothing() {
    constrained_cases_are_refused::<f64>();
    constrained_cases_are_refused::<f32>();
}

/// Valid corner cases next to the rules: non-unit axes (normalised), no
/// alignment, no constraint at all, a half-angle just below pi, and 16
/// cones of each kind (the bound).
#[test]
fn valid_constraint_corner_cases_are_accepted() {
    fn check<R: Real>() {
        type Edit<R> = (&'static str, fn(&mut Constrained<R>));
        let rows: [Edit<R>; 5] = [
            ("non-unit axes", |c| {
                let a = c.approach.as_mut().expect("approach");
                a.axis = v3([0.0, -7.0, 0.0]);
                c.keep_out[0].direction = v3([1e-3, 0.0, 0.0]);
            }),
            ("no alignment", |c| {
                c.approach.as_mut().expect("approach").alignment = None
            }),
            ("no constraint", |c| {
                c.approach = None;
                c.keep_in.clear();
                c.keep_out.clear();
            }),
            ("keep-in half_angle just below pi", |c| {
                c.keep_in[0].half_angle = r(std::f64::consts::PI - 1e-3)
            }),
            ("16 cones of each kind", |c| {
                c.keep_in = vec![c.keep_in[0]; 16];
                c.keep_out = vec![c.keep_out[0]; 16];
            }),
        ];
        for (what, set) in rows {
            let mut c = constrained::<R>();
            set(&mut c);
            let label = format!("{}: {what}", core::any::type_name::<R>());
            assert_eq!(try_constrained(&label, &c), Ok(()), "{label}");
        }
    }
    check::<f64>();
    check::<f32>();
}
