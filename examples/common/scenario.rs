//! Reader of the scenario JSON format (see `scenarios/README.md`), shared by
//! the examples, the tests and the fuzz targets. Uses std and serde_json;
//! the library itself does not.

#![allow(dead_code)]

use dqrrt::{
    Bounds, Config, GoalTolerance, Orbit, Pose, Quat, RateLimits, Real, Rewire, Sphere, Steering,
    TrajectoryError, Vec3,
};
use serde_json::Value;

/// The built-in default scenario: the seed paper's multi-obstacle scene.
pub const DEFAULT_SCENARIO: &str = include_str!("../../scenarios/multi-obstacle-3d.json");

/// Every scenario file shipped with the crate, by name.
pub const ALL: [(&str, &str); 6] = [
    (
        "multi-obstacle-3d",
        include_str!("../../scenarios/multi-obstacle-3d.json"),
    ),
    ("planar-2d", include_str!("../../scenarios/planar-2d.json")),
    (
        "rendezvous-hold-point",
        include_str!("../../scenarios/rendezvous-hold-point.json"),
    ),
    (
        "narrow-gap",
        include_str!("../../scenarios/narrow-gap.json"),
    ),
    (
        "clutter-300",
        include_str!("../../scenarios/clutter-300.json"),
    ),
    ("scale-50k", include_str!("../../scenarios/scale-50k.json")),
];

/// The `planner` block of a scenario.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlannerBlock {
    pub max_nodes: usize,
    pub max_iterations: u32,
    pub seed: u64,
    pub max_step: f64,
    pub goal_bias: f64,
    pub w_t: f64,
    pub w_r: f64,
    pub edge_resolution: f64,
    pub rewire_radius: f64,
}

/// A parsed scenario, in f64 as written in the file.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    pub name: String,
    pub description: String,
    pub bounds_min: [f64; 3],
    pub bounds_max: [f64; 3],
    pub start: ([f64; 3], [f64; 4]),
    pub goal: ([f64; 3], [f64; 4]),
    pub tol_translation: f64,
    pub tol_rotation: f64,
    pub keep_out: Vec<([f64; 3], f64)>,
    pub planner: PlannerBlock,
    /// The optional `limits` block (trajectory timing).
    pub limits: Option<LimitsBlock>,
    /// The optional `orbit` block (the frame is the target's Hill frame).
    pub orbit: Option<OrbitBlock>,
}

fn num(v: &Value, what: &str) -> Result<f64, String> {
    v.as_f64()
        .ok_or_else(|| format!("{what}: expected a number"))
}

fn field<'a>(v: &'a Value, key: &str, ctx: &str) -> Result<&'a Value, String> {
    v.get(key)
        .ok_or_else(|| format!("{ctx}: missing field `{key}`"))
}

fn arr<const N: usize>(v: &Value, what: &str) -> Result<[f64; N], String> {
    let a = v
        .as_array()
        .ok_or_else(|| format!("{what}: expected an array"))?;
    if a.len() != N {
        return Err(format!("{what}: expected {N} numbers, got {}", a.len()));
    }
    let mut out = [0.0; N];
    for (o, x) in out.iter_mut().zip(a) {
        *o = num(x, what)?;
    }
    Ok(out)
}

fn pose(v: &Value, what: &str) -> Result<([f64; 3], [f64; 4]), String> {
    Ok((
        arr::<3>(field(v, "position", what)?, &format!("{what}.position"))?,
        arr::<4>(
            field(v, "orientation", what)?,
            &format!("{what}.orientation"),
        )?,
    ))
}

fn uint(v: &Value, what: &str) -> Result<u64, String> {
    v.as_u64()
        .ok_or_else(|| format!("{what}: expected a non-negative integer"))
}

impl Scenario {
    /// Parses the JSON text of a scenario file. Never panics: any problem is
    /// an error message naming the field.
    pub fn parse(text: &str) -> Result<Self, String> {
        let v: Value = serde_json::from_str(text).map_err(|e| format!("not JSON: {e}"))?;
        let name = field(&v, "name", "scenario")?
            .as_str()
            .ok_or("name: expected a string")?
            .to_string();
        let description = v
            .get("description")
            .and_then(Value::as_str)
            .unwrap_or("")
            .to_string();
        let b = field(&v, "bounds", "scenario")?;
        let tol = field(&v, "goal_tolerance", "scenario")?;
        let zones = field(&v, "keep_out", "scenario")?
            .as_array()
            .ok_or("keep_out: expected an array")?;
        let mut keep_out = Vec::with_capacity(zones.len());
        for (i, z) in zones.iter().enumerate() {
            let ctx = format!("keep_out[{i}]");
            keep_out.push((
                arr::<3>(field(z, "center", &ctx)?, &ctx)?,
                num(field(z, "radius", &ctx)?, &ctx)?,
            ));
        }
        let p = field(&v, "planner", "scenario")?;
        let f = |k: &str| -> Result<f64, String> {
            num(field(p, k, "planner")?, &format!("planner.{k}"))
        };
        let max_nodes = uint(field(p, "max_nodes", "planner")?, "planner.max_nodes")?;
        let max_iterations = uint(
            field(p, "max_iterations", "planner")?,
            "planner.max_iterations",
        )?;
        let planner = PlannerBlock {
            max_nodes: usize::try_from(max_nodes).map_err(|_| "planner.max_nodes: too large")?,
            max_iterations: u32::try_from(max_iterations)
                .map_err(|_| "planner.max_iterations: too large")?,
            seed: uint(field(p, "seed", "planner")?, "planner.seed")?,
            max_step: f("max_step")?,
            goal_bias: f("goal_bias")?,
            w_t: f("w_t")?,
            w_r: f("w_r")?,
            edge_resolution: f("edge_resolution")?,
            rewire_radius: f("rewire_radius")?,
        };
        Ok(Self {
            name,
            description,
            bounds_min: arr::<3>(field(b, "min", "bounds")?, "bounds.min")?,
            bounds_max: arr::<3>(field(b, "max", "bounds")?, "bounds.max")?,
            start: pose(field(&v, "start", "scenario")?, "start")?,
            goal: pose(field(&v, "goal", "scenario")?, "goal")?,
            tol_translation: num(
                field(tol, "translation", "goal_tolerance")?,
                "goal_tolerance.translation",
            )?,
            tol_rotation: num(
                field(tol, "rotation", "goal_tolerance")?,
                "goal_tolerance.rotation",
            )?,
            keep_out,
            planner,
            limits: limits_block(&v)?,
            orbit: orbit_block(&v)?,
        })
    }

    /// The built-in default scenario.
    pub fn default_scenario() -> Self {
        match Self::parse(DEFAULT_SCENARIO) {
            Ok(s) => s,
            Err(e) => unreachable!("the built-in scenario parses: {e}"),
        }
    }

    /// Reads and parses a file.
    pub fn load(path: &str) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
        Self::parse(&text).map_err(|e| format!("{path}: {e}"))
    }

    /// The keep-out zones in precision `R`.
    pub fn spheres<R: Real>(&self) -> Vec<Sphere<R>> {
        self.keep_out
            .iter()
            .map(|(c, r)| Sphere {
                center: v3(*c),
                radius: R::from_f64(*r),
            })
            .collect()
    }

    /// Bounds, start, goal and tolerance in precision `R` (the start and goal
    /// quaternions as written; the planner normalises them).
    pub fn parts<R: Real>(&self) -> (Bounds<R>, Pose<R>, Pose<R>, GoalTolerance<R>) {
        (
            Bounds::new(v3(self.bounds_min), v3(self.bounds_max)),
            pose_of(self.start),
            pose_of(self.goal),
            GoalTolerance {
                translation: R::from_f64(self.tol_translation),
                rotation: R::from_f64(self.tol_rotation),
            },
        )
    }

    /// The planner configuration of the file's `planner` block.
    pub fn config<R: Real>(&self, steering: Steering, seed: u64) -> Config<R> {
        let p = &self.planner;
        Config {
            max_step: R::from_f64(p.max_step),
            goal_bias: R::from_f64(p.goal_bias),
            w_t: R::from_f64(p.w_t),
            w_r: R::from_f64(p.w_r),
            edge_resolution: R::from_f64(p.edge_resolution),
            rewire: Rewire::Fixed(R::from_f64(p.rewire_radius)),
            max_neighbours: 64,
            seed,
            steering,
        }
    }
}

/// A vector from three f64.
pub fn v3<R: Real>(a: [f64; 3]) -> Vec3<R> {
    Vec3::new(R::from_f64(a[0]), R::from_f64(a[1]), R::from_f64(a[2]))
}

/// A pose from the file's position and `[w, x, y, z]` orientation.
pub fn pose_of<R: Real>(p: ([f64; 3], [f64; 4])) -> Pose<R> {
    let q = p.1;
    Pose {
        translation: v3(p.0),
        rotation: Quat::new(
            R::from_f64(q[0]),
            R::from_f64(q[1]),
            R::from_f64(q[2]),
            R::from_f64(q[3]),
        ),
    }
}

/// Parses `screw` or `decoupled`.
pub fn parse_steering(s: &str) -> Result<Steering, String> {
    match s {
        "screw" => Ok(Steering::Screw),
        "decoupled" => Ok(Steering::Decoupled),
        _ => Err(format!("unknown steering `{s}` (screw|decoupled)")),
    }
}

/// The name used in flags and JSON.
pub fn steering_name(s: Steering) -> &'static str {
    match s {
        Steering::Screw => "screw",
        Steering::Decoupled => "decoupled",
    }
}

/// The `limits` block: the rate limits of the timed trajectory (SI units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LimitsBlock {
    pub v_max: f64,
    pub w_max: f64,
    pub a_max: f64,
    pub alpha_max: f64,
}

/// The `orbit` block: the target's circular orbit, by one of two keys.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OrbitBlock {
    /// `mean_motion` (rad/s).
    MeanMotion(f64),
    /// `altitude_km` above a spherical Earth (km).
    AltitudeKm(f64),
}

/// Reads the optional `limits` object: keys `v_max` (m/s), `w_max`
/// (rad/s), `a_max` (m/s^2), `alpha_max` (rad/s^2), each optional (a
/// missing one takes its value of `RateLimits::scenario_defaults`); any
/// other key is an error (a typo would otherwise be silently ignored).
fn limits_block(v: &Value) -> Result<Option<LimitsBlock>, String> {
    let Some(b) = v.get("limits") else {
        return Ok(None);
    };
    let o = b.as_object().ok_or("limits: expected an object")?;
    let d = RateLimits::<f64>::scenario_defaults();
    let mut out = LimitsBlock {
        v_max: d.v_max,
        w_max: d.w_max,
        a_max: d.a_max,
        alpha_max: d.alpha_max,
    };
    for (k, x) in o {
        let slot = match k.as_str() {
            "v_max" => &mut out.v_max,
            "w_max" => &mut out.w_max,
            "a_max" => &mut out.a_max,
            "alpha_max" => &mut out.alpha_max,
            _ => {
                return Err(format!(
                    "limits: unknown key `{k}` (v_max, w_max, a_max, alpha_max)"
                ));
            }
        };
        *slot = num(x, &format!("limits.{k}"))?;
    }
    Ok(Some(out))
}

/// Reads the optional `orbit` object: exactly one of `mean_motion` (rad/s)
/// and `altitude_km` (km).
fn orbit_block(v: &Value) -> Result<Option<OrbitBlock>, String> {
    let Some(b) = v.get("orbit") else {
        return Ok(None);
    };
    let o = b.as_object().ok_or("orbit: expected an object")?;
    let one_of = "orbit: expected exactly one of `mean_motion`, `altitude_km`";
    if o.len() != 1 {
        return Err(one_of.into());
    }
    match o.iter().next() {
        Some((k, x)) if k == "mean_motion" => {
            Ok(Some(OrbitBlock::MeanMotion(num(x, "orbit.mean_motion")?)))
        }
        Some((k, x)) if k == "altitude_km" => {
            Ok(Some(OrbitBlock::AltitudeKm(num(x, "orbit.altitude_km")?)))
        }
        _ => Err(one_of.into()),
    }
}

impl Scenario {
    /// The trajectory's rate limits in precision `R`: the file's `limits`
    /// block, or `RateLimits::scenario_defaults` without one (not checked
    /// here: `RateLimits::validate` names a bad value).
    pub fn rate_limits<R: Real>(&self) -> RateLimits<R> {
        match self.limits {
            Some(l) => RateLimits {
                v_max: R::from_f64(l.v_max),
                w_max: R::from_f64(l.w_max),
                a_max: R::from_f64(l.a_max),
                alpha_max: R::from_f64(l.alpha_max),
            },
            None => RateLimits::scenario_defaults(),
        }
    }

    /// The file's orbit in precision `R` (`None` without an `orbit` block),
    /// checked by the library (`Orbit::new`, `Orbit::circular_at_altitude`).
    pub fn orbit_of<R: Real>(&self) -> Result<Option<Orbit<R>>, TrajectoryError> {
        match self.orbit {
            None => Ok(None),
            Some(OrbitBlock::MeanMotion(n)) => Orbit::new(R::from_f64(n)).map(Some),
            Some(OrbitBlock::AltitudeKm(km)) => {
                Orbit::circular_at_altitude(R::from_f64(km * 1e3)).map(Some)
            }
        }
    }
}
