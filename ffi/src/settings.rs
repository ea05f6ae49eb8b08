//! The caller's configuration and problem in the library's terms: a raw C
//! config checked into [`Settings`], a start, goal, zones, body spheres and
//! ellipsoids checked against them, each with the library's own validation
//! (no planner is built to check), and every library error named as a C
//! status and field.

use crate::types::{K, dqrrt_config_field as Field, dqrrt_status as Status};
use dqrrt::error::ConfigInput;
use dqrrt::{
    Bounds, Config, ConfigError, GoalTolerance, Pose, Problem, Real, Rewire, Sphere, Steering,
    World, validate_capacity,
};

/// A C config with its enumerations still raw.
#[derive(Clone, Copy, Debug)]
pub(crate) struct RawConfig<R> {
    pub bounds: Bounds<R>,
    pub max_step: R,
    pub goal_bias: R,
    pub w_t: R,
    pub w_r: R,
    pub edge_resolution: R,
    pub rewire_radius: R,
    pub rewire_gamma: R,
    pub seed: u64,
    pub max_nodes: u32,
    pub max_keep_out: u32,
    pub max_neighbours: u32,
    pub steering: u32,
    pub rewire: u32,
    pub max_body_spheres: u32,
    pub max_ellipsoids: u32,
}

impl<R: Real> RawConfig<R> {
    /// The defaults of `dqrrt_config_default`: the scenario files' planner
    /// block and their 100 m cube.
    pub fn defaults() -> Self {
        let c = Config::<R>::scenario_defaults();
        let r20 = match c.rewire {
            Rewire::Fixed(r) => r,
            Rewire::Shrinking { gamma } => gamma,
        };
        let hundred = R::from_f64(100.0);
        Self {
            bounds: Bounds::new(
                dqrrt::Vec3::new(R::ZERO, R::ZERO, R::ZERO),
                dqrrt::Vec3::new(hundred, hundred, hundred),
            ),
            max_step: c.max_step,
            goal_bias: c.goal_bias,
            w_t: c.w_t,
            w_r: c.w_r,
            edge_resolution: c.edge_resolution,
            rewire_radius: r20,
            rewire_gamma: r20,
            seed: c.seed,
            max_nodes: 4096,
            max_keep_out: 64,
            max_neighbours: c.max_neighbours,
            steering: crate::types::dqrrt_steering::Screw as u32,
            rewire: crate::types::dqrrt_rewire::Fixed as u32,
            max_body_spheres: 0,
            max_ellipsoids: 0,
        }
    }
}

/// A validated configuration. The body and ellipsoid capacities are not
/// here: they are the body block's (`block.rs`), so that a block without
/// them keeps its size.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Settings<R> {
    pub config: Config<R>,
    pub bounds: Bounds<R>,
    pub max_nodes: u32,
    pub max_keep_out: u32,
}

/// The start, goal and tolerance exactly as the caller gave them (the
/// planner normalises them; a rebuild starts again from these bits).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Ends<R> {
    pub start: Pose<R>,
    pub goal: Pose<R>,
    pub tol: GoalTolerance<R>,
}

/// The C field of a library input. `rewire` says which radius the
/// configuration checks; `attitude` names the end a
/// [`ConfigError::NotPlanar`] is about (asked only for that input). An
/// exhaustive match: an input the library adds does not compile here until
/// it has a field.
fn field_of<R>(input: ConfigInput, rewire: &Rewire<R>, attitude: impl FnOnce() -> Field) -> Field {
    use ConfigInput as I;
    match input {
        I::Capacity => Field::MaxNodes,
        I::Bounds => Field::Bounds,
        I::Start => Field::Start,
        I::Goal => Field::Goal,
        I::StartOrGoalAttitude => attitude(),
        I::GoalTolerance => Field::GoalTolerance,
        I::KeepOut => Field::KeepOut,
        I::MaxStep => Field::MaxStep,
        I::GoalBias => Field::GoalBias,
        I::TranslationWeight => Field::W_T,
        I::RotationWeight => Field::W_R,
        I::EdgeResolution => Field::EdgeResolution,
        I::RewireRadius => match rewire {
            Rewire::Fixed(_) => Field::RewireRadius,
            Rewire::Shrinking { .. } => Field::RewireGamma,
        },
        I::MaxNeighbours => Field::MaxNeighbours,
        I::Index => Field::Index,
        I::Body => Field::Body,
        I::Ellipsoid => Field::Ellipsoid,
        I::Approach => Field::ApproachInvalid,
        I::Alignment => Field::AlignmentInvalid,
        I::KeepIn => Field::KeepInInvalid,
        I::KeepOutCone => Field::KeepOutConeInvalid,
    }
}

/// Classifies a library error as a status and a field: a start or goal in
/// a keep-out zone has its own status, every other error is
/// `INVALID_CONFIG`; the field is [`field_of`] the error's input.
fn classify<R>(
    e: ConfigError,
    rewire: &Rewire<R>,
    attitude: impl FnOnce() -> Field,
) -> (Status, Field) {
    let st = match e {
        ConfigError::StartInCollision => Status::StartInCollision,
        ConfigError::GoalInCollision => Status::GoalInCollision,
        _ => Status::InvalidConfig,
    };
    (st, field_of(e.input(), rewire, attitude))
}

/// The end a `NotPlanar` error is about: the start unless the bounds admit
/// its (normalised) rotation, then the goal.
fn not_planar_end<R: Real>(bounds: &Bounds<R>, start: &Pose<R>) -> Field {
    match Pose::try_new(start.translation, start.rotation) {
        Some(s) if bounds.admits_rotation(&s.rotation) => Field::Goal,
        _ => Field::Start,
    }
}

/// Checks a raw config; `Ok` holds the settings.
pub(crate) fn settings<R: Real>(c: &RawConfig<R>) -> Result<Settings<R>, Field> {
    let steering = match c.steering {
        0 => Steering::Screw,
        1 => Steering::Decoupled,
        _ => return Err(Field::Steering),
    };
    let rewire = match c.rewire {
        0 => Rewire::Fixed(c.rewire_radius),
        1 => Rewire::Shrinking {
            gamma: c.rewire_gamma,
        },
        _ => return Err(Field::Rewire),
    };
    let config = Config {
        max_step: c.max_step,
        goal_bias: c.goal_bias,
        w_t: c.w_t,
        w_r: c.w_r,
        edge_resolution: c.edge_resolution,
        rewire,
        max_neighbours: c.max_neighbours,
        seed: c.seed,
        steering,
    };
    // no problem yet, so no start or goal to name
    let named = |e: ConfigError| classify(e, &rewire, || Field::Start).1;
    validate_capacity(c.max_nodes as usize).map_err(named)?;
    config.validate(&c.bounds, K).map_err(named)?;
    Ok(Settings {
        config,
        bounds: c.bounds,
        max_nodes: c.max_nodes,
        max_keep_out: c.max_keep_out,
    })
}

impl<R: Real> Settings<R> {
    /// The problem of these ends among `zones`, in these bounds.
    pub fn problem<'a>(&self, zones: &'a [Sphere<R>], e: &Ends<R>) -> Problem<'a, R> {
        Problem {
            bounds: self.bounds,
            start: e.start,
            goal: e.goal,
            goal_tolerance: e.tol,
            keep_out: zones,
        }
    }

    /// Validates the problem with the library's checks in the world the
    /// planner will have ([`Problem::validate_in`]; the problem itself
    /// holds no zone), building nothing.
    pub fn check_in<W: World<R>>(&self, e: &Ends<R>, world: &W) -> Result<(), (Status, Field)> {
        self.problem(&[], e)
            .validate_in(&self.config, K, world)
            .map_err(|err| self.name(err, e))
    }

    /// The field of a library error about a value that is neither the
    /// start nor the goal (an approach, a cone).
    pub fn value_field(&self, err: ConfigError) -> Field {
        classify(err, &self.config.rewire, || Field::Start).1
    }

    /// A library error about a problem of these settings, as a C status and
    /// field.
    pub fn name(&self, err: ConfigError, e: &Ends<R>) -> (Status, Field) {
        classify(err, &self.config.rewire, || {
            not_planar_end(&self.bounds, &e.start)
        })
    }
}
