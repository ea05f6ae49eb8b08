//! Reader of the scenario JSON format (see `scenarios/README.md`), shared by
//! the examples, the tests and the fuzz targets. Uses std and serde_json;
//! the library itself does not.

#![allow(dead_code)]

use dqrrt::{Bounds, Config, GoalTolerance, Pose, Quat, Real, Rewire, Sphere, Steering, Vec3};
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
