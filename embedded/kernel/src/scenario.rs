//! The kernel's scenarios as constants, for targets that cannot read a
//! file: the default scenario (`scenarios/multi-obstacle-3d.json`) at the
//! top level, the body scenario in [`body`], the docking scenario in
//! [`docking`]. The numbers are the files' decimal literals, so they round
//! to the same `f64` as the host's JSON reader; a test compares every one
//! with its file.

/// Lower corner of the translation box (m).
pub const BOUNDS_MIN: [f64; 3] = [0.0, 0.0, 0.0];
/// Upper corner of the translation box (m).
pub const BOUNDS_MAX: [f64; 3] = [100.0, 100.0, 100.0];
/// Start position (m).
pub const START_POSITION: [f64; 3] = [5.0, 5.0, 5.0];
/// Start attitude `[w, x, y, z]`.
pub const START_ORIENTATION: [f64; 4] = [1.0, 0.0, 0.0, 0.0];
/// Goal position (m).
pub const GOAL_POSITION: [f64; 3] = [95.0, 95.0, 95.0];
/// Goal attitude `[w, x, y, z]` (as written: the planner normalises it).
// the file's 7-digit literal, not FRAC_1_SQRT_2: the same input as the host's
#[allow(clippy::approx_constant)]
pub const GOAL_ORIENTATION: [f64; 4] = [0.7071068, 0.0, 0.0, 0.7071068];
/// Goal region: translation (m).
pub const GOAL_TOL_TRANSLATION: f64 = 1.0;
/// Goal region: full rotation angle (rad).
pub const GOAL_TOL_ROTATION: f64 = 0.05;

/// The keep-out spheres: `(center, radius)` in metres.
pub const KEEP_OUT: [([f64; 3], f64); 30] = [
    ([13.4364, 84.7434, 76.3775], 6.7855),
    ([49.5435, 44.9491, 65.1593], 10.5211),
    ([9.386, 2.8347, 83.5765], 8.0294),
    ([76.228, 0.2106, 44.5387], 10.0508),
    ([22.8762, 94.5271, 90.1427], 5.2141),
    ([2.5446, 54.1412, 93.9149], 7.6684),
    ([21.6599, 42.2117, 2.9041], 6.5518),
    ([43.7888, 49.5812, 23.3084], 6.6161),
    ([21.8781, 45.9603, 28.9782], 5.1504),
    ([83.7578, 55.6454, 64.2294], 6.3013),
    ([99.2543, 85.9947, 12.089], 7.3289),
    ([72.1484, 71.1192, 93.6441], 7.9547),
    ([83.0036, 67.0306, 30.3369], 9.1131),
    ([88.2479, 84.6197, 50.5284], 9.123),
    ([3.4526, 24.274, 79.7404], 7.9002),
    ([17.3007, 54.8799, 70.3041], 9.7214),
    ([37.4703, 43.8962, 50.8426], 10.4491),
    ([52.0938, 39.3255, 48.9694], 5.207),
    ([4.3487, 70.3382, 98.3188], 9.1523),
    ([39.36, 17.0349, 50.2239], 11.8745),
    ([77.0523, 53.9617, 86.029], 6.6252),
    ([51.3772, 95.2467, 57.7795], 8.2139),
    ([26.9279, 54.7996, 95.7116], 5.04),
    ([78.3655, 82.0486, 88.618], 10.1835),
    ([80.914, 51.8678, 56.1358], 7.9826),
    ([5.6123, 87.001, 56.9999], 6.3989),
    ([50.472, 48.4925, 35.679], 7.4225),
    ([53.8479, 62.3489, 61.2452], 8.207),
    ([2.7975, 22.9605, 17.7211], 9.0912),
    ([86.1009, 79.8439, 79.7098], 10.7151),
];

/// The file's `planner` block.
pub mod planner {
    /// Node capacity.
    pub const MAX_NODES: usize = 4096;
    /// Iteration budget.
    pub const MAX_ITERATIONS: u32 = 4000;
    /// PRNG seed.
    pub const SEED: u64 = 1;
    /// Longest extension (metric units).
    pub const MAX_STEP: f64 = 8.0;
    /// Probability of sampling the goal.
    pub const GOAL_BIAS: f64 = 0.05;
    /// Translation weight of the metric.
    pub const W_T: f64 = 1.0;
    /// Rotation weight of the metric.
    pub const W_R: f64 = 10.0;
    /// Longest arc length between collision checks (m).
    pub const EDGE_RESOLUTION: f64 = 0.5;
    /// Fixed rewire radius (metric units).
    pub const REWIRE_RADIUS: f64 = 20.0;
    /// Neighbour cap (the scenario reader's fixed choice, = the planner's `K`).
    pub const MAX_NEIGHBOURS: u32 = 64;
}

/// The body scenario (`scenarios/body-multi-obstacle-3d.json`): the default
/// scene (the bounds, start, goal, goal region and keep-out spheres above;
/// the test checks that the file's are the same) with a chaser that has a
/// body, and the file's own `planner` block.
pub mod body {
    /// The file's `name`.
    pub const NAME: &str = "body-multi-obstacle-3d";

    /// The body spheres: `(center in the body frame, radius)` in metres. A
    /// 1.2 m bus at the origin and two solar-array wings of three 0.8 m
    /// spheres along body y, tip to tip 10 m.
    pub const SPHERES: [([f64; 3], f64); 7] = [
        ([0.0, 0.0, 0.0], 1.2),
        ([0.0, 2.0, 0.0], 0.8),
        ([0.0, 3.0, 0.0], 0.8),
        ([0.0, 4.2, 0.0], 0.8),
        ([0.0, -2.0, 0.0], 0.8),
        ([0.0, -3.0, 0.0], 0.8),
        ([0.0, -4.2, 0.0], 0.8),
    ];

    /// The file's `planner` block.
    pub mod planner {
        /// Node capacity (at most the default scenario's: the firmware
        /// plans both in the same arena).
        pub const MAX_NODES: usize = 4096;
        /// Iteration budget.
        pub const MAX_ITERATIONS: u32 = 4000;
        /// PRNG seed.
        pub const SEED: u64 = 1;
        /// Longest extension (metric units).
        pub const MAX_STEP: f64 = 8.0;
        /// Probability of sampling the goal.
        pub const GOAL_BIAS: f64 = 0.05;
        /// Translation weight of the metric.
        pub const W_T: f64 = 1.0;
        /// Rotation weight of the metric.
        pub const W_R: f64 = 10.0;
        /// Longest arc length between collision checks (m).
        pub const EDGE_RESOLUTION: f64 = 0.5;
        /// Fixed rewire radius (metric units).
        pub const REWIRE_RADIUS: f64 = 20.0;
        /// Neighbour cap (the scenario reader's fixed choice, = the planner's `K`).
        pub const MAX_NEIGHBOURS: u32 = 64;
    }

    // the firmware plans both scenarios in one arena and one grid storage
    const _: () = assert!(planner::MAX_NODES <= super::planner::MAX_NODES);
}

/// The docking scenario (`scenarios/docking-approach.json`): a final
/// approach in the target's Hill frame from a hold point 250 m behind it to
/// a pre-contact pose 2 m out of its port, among the target's seven
/// keep-out spheres, with the body scenario's 7-sphere chaser, a docking
/// corridor with an alignment cone, a camera keep-in cone on the target
/// and a star-tracker keep-out cone from the Sun. Its own bounds, start,
/// goal, goal region and `planner` block; the test compares every number
/// with the file.
pub mod docking {
    /// The file's `name`.
    pub const NAME: &str = "docking-approach";

    /// Lower corner of the translation box (m).
    pub const BOUNDS_MIN: [f64; 3] = [-20.0, -270.0, -20.0];
    /// Upper corner of the translation box (m).
    pub const BOUNDS_MAX: [f64; 3] = [20.0, 10.0, 20.0];
    /// Start position (m): the hold point on the along-track axis.
    pub const START_POSITION: [f64; 3] = [0.0, -250.0, 0.0];
    /// Start attitude `[w, x, y, z]` (an arbitrary roll; as written).
    pub const START_ORIENTATION: [f64; 4] = [0.1349223, 0.6941152, 0.6685826, 0.2302114];
    /// Goal position (m): 2 m out of the port (the bus radius plus 2 m).
    pub const GOAL_POSITION: [f64; 3] = [0.0, -8.2, 0.0];
    /// Goal attitude `[w, x, y, z]`: a quarter turn about z, body +x along
    /// the world +y, into the port (as written: the planner normalises it).
    // the file's 7-digit literal, not FRAC_1_SQRT_2: the same input as the host's
    #[allow(clippy::approx_constant)]
    pub const GOAL_ORIENTATION: [f64; 4] = [0.7071068, 0.0, 0.0, 0.7071068];
    /// Goal region: translation (m).
    pub const GOAL_TOL_TRANSLATION: f64 = 0.5;
    /// Goal region: full rotation angle (rad).
    pub const GOAL_TOL_ROTATION: f64 = 0.05;

    /// The target's keep-out spheres: `(center, radius)` in metres (core,
    /// forward module, two solar arrays of two spheres, radiator).
    pub const KEEP_OUT: [([f64; 3], f64); 7] = [
        ([0.0, 0.0, 0.0], 4.5),
        ([0.0, 8.5, 0.0], 3.5),
        ([0.0, 0.0, 10.5], 3.5),
        ([0.0, 0.0, 16.5], 3.5),
        ([0.0, 0.0, -10.5], 3.5),
        ([0.0, 0.0, -16.5], 3.5),
        ([3.5, 4.5, 0.0], 2.0),
    ];

    /// The chaser's body spheres: the file gives the body scenario's
    /// (the test compares them with this file's `body` block).
    pub const BODY_SPHERES: [([f64; 3], f64); 7] = super::body::SPHERES;

    /// The file's `approach` block: the docking corridor and its
    /// alignment cone.
    pub mod approach {
        /// The docking port (m): the corridor cone's apex.
        pub const PORT: [f64; 3] = [0.0, -5.0, 0.0];
        /// The port's outward axis.
        pub const AXIS: [f64; 3] = [0.0, -1.0, 0.0];
        /// The corridor's half-angle (rad, 15 deg).
        pub const HALF_ANGLE: f64 = 0.2618;
        /// The corridor and alignment apply within this distance of the
        /// port (m).
        pub const RADIUS: f64 = 60.0;
        /// The chaser's docking point (body frame, m): the front of its bus.
        pub const BODY_POINT: [f64; 3] = [1.2, 0.0, 0.0];
        /// The chaser's docking axis (body frame).
        pub const BODY_AXIS: [f64; 3] = [1.0, 0.0, 0.0];
        /// The alignment cone's half-angle (rad, 5 deg).
        pub const ALIGNMENT_HALF_ANGLE: f64 = 0.0873;
    }

    /// `attitude.keep_in`: `(body axis, target point (m), half-angle
    /// (rad))`: the camera (body +x) within 20 deg of the target's centre.
    pub const KEEP_IN: [([f64; 3], [f64; 3], f64); 1] =
        [([1.0, 0.0, 0.0], [0.0, 0.0, 0.0], 0.3491)];

    /// `attitude.keep_out`: `(body axis, direction, half-angle (rad))`: the
    /// star tracker (body +z) at least 30 deg from the Sun.
    // the file's 4-digit literal, not FRAC_PI_6: the same input as the host's
    #[allow(clippy::approx_constant)]
    pub const KEEP_OUT_CONES: [([f64; 3], [f64; 3], f64); 1] =
        [([0.0, 0.0, 1.0], [0.9645, 0.0335, 0.2618], 0.5236)];

    /// The file's `planner` block.
    pub mod planner {
        /// Node capacity (at most the default scenario's: the firmware
        /// plans all three in the same arena).
        pub const MAX_NODES: usize = 2048;
        /// Iteration budget.
        pub const MAX_ITERATIONS: u32 = 2000;
        /// PRNG seed.
        pub const SEED: u64 = 1;
        /// Longest extension (metric units).
        pub const MAX_STEP: f64 = 20.0;
        /// Probability of sampling the goal.
        pub const GOAL_BIAS: f64 = 0.05;
        /// Translation weight of the metric.
        pub const W_T: f64 = 1.0;
        /// Rotation weight of the metric.
        pub const W_R: f64 = 10.0;
        /// Longest arc length between collision checks (m).
        pub const EDGE_RESOLUTION: f64 = 0.5;
        /// Fixed rewire radius (metric units).
        pub const REWIRE_RADIUS: f64 = 50.0;
        /// Neighbour cap (the scenario reader's fixed choice, = the planner's `K`).
        pub const MAX_NEIGHBOURS: u32 = 64;
    }

    // the firmware plans all three scenarios in one arena and one grid storage
    const _: () = assert!(planner::MAX_NODES <= super::planner::MAX_NODES);
}
