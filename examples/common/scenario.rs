//! Reader of the scenario JSON format (see `scenarios/README.md`), shared by
//! the examples, the tests and the fuzz targets. Uses std and serde_json;
//! the library itself does not.

#![allow(dead_code)]

use dqrrt::{
    Alignment, Approach, Bounds, Config, Ellipsoid, GoalTolerance, KeepIn, KeepOutCone, Orbit,
    Pose, Quat, RateLimits, Real, Rewire, Sphere, Steering, TrajectoryError, Vec3,
};
use serde_json::{Map, Value};

/// The built-in default scenario: the seed paper's multi-obstacle scene.
pub const DEFAULT_SCENARIO: &str = include_str!("../../scenarios/multi-obstacle-3d.json");

/// Every point-chaser scenario file shipped with the crate, by name (no
/// `body`, no `keep_out_ellipsoids`: `Planner::new` plans them as written).
/// The files with a body or ellipsoids are [`WITH_BODY`]; [`builtin`] is
/// both.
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

/// The scenario files with a chaser body or keep-out ellipsoids, by name:
/// planned in a `BodyWorld` (see `runner.rs`).
pub const WITH_BODY: [(&str, &str); 2] = [
    (
        "body-multi-obstacle-3d",
        include_str!("../../scenarios/body-multi-obstacle-3d.json"),
    ),
    (
        "ellipsoid-keep-out",
        include_str!("../../scenarios/ellipsoid-keep-out.json"),
    ),
];

/// The scenario files with rendezvous constraints (`approach`,
/// `attitude`), by name: planned in a `ConstrainedWorld` around their body
/// or sphere world (see `runner.rs`).
pub const WITH_CONSTRAINTS: [(&str, &str); 1] = [(
    "docking-approach",
    include_str!("../../scenarios/docking-approach.json"),
)];

/// Every scenario file shipped with the crate, by name: [`ALL`], then
/// [`WITH_BODY`], then [`WITH_CONSTRAINTS`].
pub fn builtin() -> impl Iterator<Item = (&'static str, &'static str)> {
    ALL.into_iter().chain(WITH_BODY).chain(WITH_CONSTRAINTS)
}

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
    /// The chaser's body: spheres `(center, radius)` in the body frame (m).
    /// Empty (no `body` key): a point chaser.
    pub body: Vec<([f64; 3], f64)>,
    /// Keep-out ellipsoids (scenario frame); empty without the key.
    pub keep_out_ellipsoids: Vec<EllipsoidSpec>,
    /// The optional `approach` block: a docking corridor (and alignment).
    pub approach: Option<ApproachSpec>,
    /// `attitude.keep_in`: boresights that must point at a target.
    pub keep_in: Vec<KeepInSpec>,
    /// `attitude.keep_out`: body axes that must stay away from a direction.
    pub keep_out_cones: Vec<KeepOutConeSpec>,
}

/// The `approach` block as the file writes it (angles in radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ApproachSpec {
    /// The docking port (m), scenario frame: the cone's apex.
    pub port: [f64; 3],
    /// The corridor's axis, pointing out of the port (not zero).
    pub axis: [f64; 3],
    /// The corridor cone's half-angle, in `(0, pi)`.
    pub half_angle: f64,
    /// The corridor holds within this distance (m) of the port (positive).
    pub radius: f64,
    /// The chaser's docking point (m), body frame.
    pub body_point: [f64; 3],
    /// `(body_axis, alignment_half_angle)`: within `radius`, the body axis
    /// must point within the angle of `-axis` (into the port).
    pub alignment: Option<([f64; 3], f64)>,
}

/// One `attitude.keep_in` item: `body_axis` within `half_angle` of the
/// direction from the chaser to `target`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KeepInSpec {
    pub body_axis: [f64; 3],
    pub target: [f64; 3],
    pub half_angle: f64,
}

/// One `attitude.keep_out` item: `body_axis` at least `half_angle` from
/// `direction` (a fixed direction of the scenario frame, e.g. the Sun).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KeepOutConeSpec {
    pub body_axis: [f64; 3],
    pub direction: [f64; 3],
    pub half_angle: f64,
}

/// The chaser a run plans for (the `--chaser` flag of `bench` and
/// `compare`): to see what the body's shape, and its attitude, change on the
/// same scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Chaser {
    /// The file's `body` (a point without one).
    File,
    /// A point: the file's `body` left out (ellipsoids stay). On a file
    /// whose only addition is the body this is the point-chaser scenario,
    /// planned by `Planner::new`, bit for bit.
    Point,
    /// One sphere at the body origin enclosing the file's body (radius
    /// `max_j (|c_j| + rho_j)`): the same reach in every attitude, so
    /// attitude decides nothing.
    EnclosingSphere,
}

impl Chaser {
    /// Parses `file`, `point` or `enclosing-sphere`.
    pub fn parse(s: &str) -> Result<Self, String> {
        match s {
            "file" => Ok(Self::File),
            "point" => Ok(Self::Point),
            "enclosing-sphere" => Ok(Self::EnclosingSphere),
            _ => Err(format!(
                "unknown chaser `{s}` (file|point|enclosing-sphere)"
            )),
        }
    }

    /// The name used in flags and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Self::File => "file",
            Self::Point => "point",
            Self::EnclosingSphere => "enclosing-sphere",
        }
    }
}

/// A keep-out ellipsoid as the file writes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EllipsoidSpec {
    /// Centre (m), scenario frame.
    pub center: [f64; 3],
    /// Semi-axes (m) along the ellipsoid's own x, y, z axes, all positive.
    pub semi_axes: [f64; 3],
    /// `[w, x, y, z]`: rotates the ellipsoid's axes into the scenario frame
    /// (not zero; the planner normalises it).
    pub orientation: [f64; 4],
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
        check_known_keys(&v)?;
        let name = field(&v, "name", "scenario")?
            .as_str()
            .ok_or("name: expected a string")?
            .to_string();
        let description = match v.get("description") {
            None => String::new(),
            Some(d) => d
                .as_str()
                .ok_or("description: expected a string")?
                .to_string(),
        };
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
        let keep_out_ellipsoids = parse_ellipsoids(&v)?;
        let approach = parse_approach(&v)?;
        if let Some(a) = &approach {
            port_outside_zones(a.port, &keep_out, &keep_out_ellipsoids)?;
        }
        let (keep_in, keep_out_cones) = parse_attitude(&v)?;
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
            body: parse_body(&v)?,
            keep_out_ellipsoids,
            approach,
            keep_in,
            keep_out_cones,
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

    /// The scenario planned for another chaser (see [`Chaser`]); the name,
    /// zones and settings stay.
    pub fn with_chaser(&self, chaser: Chaser) -> Self {
        let mut s = self.clone();
        match chaser {
            Chaser::File => {}
            Chaser::Point => s.body.clear(),
            Chaser::EnclosingSphere => {
                if !s.body.is_empty() {
                    let extent = s
                        .body
                        .iter()
                        .map(|(c, r)| (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt() + r)
                        .fold(0.0, f64::max);
                    s.body = vec![([0.0; 3], extent)];
                }
            }
        }
        s
    }

    /// `true` when the scenario needs a `BodyWorld`: it has a body or
    /// keep-out ellipsoids (else it is a point among spheres, as before
    /// both keys existed).
    pub fn has_body_world(&self) -> bool {
        !self.body.is_empty() || !self.keep_out_ellipsoids.is_empty()
    }

    /// The body spheres (body frame) in precision `R`; empty: a point.
    pub fn body_spheres<R: Real>(&self) -> Vec<Sphere<R>> {
        self.body
            .iter()
            .map(|(c, r)| Sphere {
                center: v3(*c),
                radius: R::from_f64(*r),
            })
            .collect()
    }

    /// The keep-out ellipsoids in precision `R` (orientations as written;
    /// the library normalises them).
    pub fn ellipsoids<R: Real>(&self) -> Vec<Ellipsoid<R>> {
        self.keep_out_ellipsoids
            .iter()
            .map(|e| Ellipsoid {
                center: v3(e.center),
                semi_axes: v3(e.semi_axes),
                orientation: quat_of(e.orientation),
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

/// A quaternion from the file's `[w, x, y, z]` (as written, not normalised).
pub fn quat_of<R: Real>(q: [f64; 4]) -> Quat<R> {
    Quat::new(
        R::from_f64(q[0]),
        R::from_f64(q[1]),
        R::from_f64(q[2]),
        R::from_f64(q[3]),
    )
}

/// A pose from the file's position and `[w, x, y, z]` orientation.
pub fn pose_of<R: Real>(p: ([f64; 3], [f64; 4])) -> Pose<R> {
    Pose {
        translation: v3(p.0),
        rotation: quat_of(p.1),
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

// ---------------------------------------------------------------------------
// Known keys. A key the reader does not know is an error naming it: a
// misspelt constraint (`keep_out_ellipsoid`) must not be dropped silently.

/// The keys of the top level.
const TOP_KEYS: &[&str] = &[
    "name",
    "description",
    "bounds",
    "start",
    "goal",
    "goal_tolerance",
    "keep_out",
    "planner",
    "body",
    "keep_out_ellipsoids",
    "limits",
    "orbit",
    "approach",
    "attitude",
];
const BOUNDS_KEYS: &[&str] = &["min", "max"];
const POSE_KEYS: &[&str] = &["position", "orientation"];
const TOLERANCE_KEYS: &[&str] = &["translation", "rotation"];
const SPHERE_KEYS: &[&str] = &["center", "radius"];
const PLANNER_KEYS: &[&str] = &[
    "max_nodes",
    "max_iterations",
    "seed",
    "max_step",
    "goal_bias",
    "w_t",
    "w_r",
    "edge_resolution",
    "rewire_radius",
];
const BODY_KEYS: &[&str] = &["spheres"];
const ELLIPSOID_KEYS: &[&str] = &["center", "semi_axes", "orientation"];
/// The trajectory keys (read by the trajectory code; here only their
/// names are checked).
const LIMITS_KEYS: &[&str] = &["v_max", "w_max", "a_max", "alpha_max"];
const ORBIT_KEYS: &[&str] = &["mean_motion", "altitude_km"];
const APPROACH_KEYS: &[&str] = &[
    "port",
    "axis",
    "half_angle",
    "radius",
    "body_point",
    "body_axis",
    "alignment_half_angle",
];
const ATTITUDE_KEYS: &[&str] = &["keep_in", "keep_out"];
const KEEP_IN_KEYS: &[&str] = &["body_axis", "target", "half_angle"];
const KEEP_OUT_CONE_KEYS: &[&str] = &["body_axis", "direction", "half_angle"];

/// Edit distance (insert, delete, substitute, swap of neighbours) between
/// two short keys, for the "did you mean" hint.
fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, x) in d[0].iter_mut().enumerate() {
        *x = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let sub = usize::from(a[i - 1] != b[j - 1]);
            let mut best = (d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1)
                .min(d[i - 1][j - 1] + sub);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = best;
        }
    }
    d[a.len()][b.len()]
}

/// `v` as an object whose keys are all in `known`. `place` names it in the
/// messages: `the scenario` for the top level, else the quoted path
/// (`"planner"`, `"keep_out[2]"`).
fn known_object<'a>(
    v: &'a Value,
    known: &[&str],
    place: &str,
) -> Result<&'a Map<String, Value>, String> {
    let what = place.trim_matches('"');
    let m = v
        .as_object()
        .ok_or_else(|| format!("{what}: expected an object"))?;
    for k in m.keys() {
        if !known.contains(&k.as_str()) {
            let close = known
                .iter()
                .map(|c| (edit_distance(k, c), *c))
                .filter(|(d, _)| *d <= 2)
                .min();
            return Err(match close {
                Some((_, c)) => format!("unknown key \"{k}\" in {place} (did you mean \"{c}\"?)"),
                None => format!("unknown key \"{k}\" in {place}"),
            });
        }
    }
    Ok(m)
}

/// Checks the optional array `key` of `v` (named `path` in messages):
/// each element an object with keys in `known` (named `path[i]`).
fn known_items(v: &Value, key: &str, path: &str, known: &[&str]) -> Result<(), String> {
    let Some(a) = v.get(key) else {
        return Ok(());
    };
    let a = a
        .as_array()
        .ok_or_else(|| format!("{path}: expected an array"))?;
    for (i, z) in a.iter().enumerate() {
        known_object(z, known, &format!("\"{path}[{i}]\""))?;
    }
    Ok(())
}

/// Checks every object of the file against its known keys: the top level,
/// bounds, start, goal, goal_tolerance, the keep_out items, planner, body
/// and its spheres, the ellipsoid items, approach, attitude and its
/// keep_in and keep_out items, limits and orbit. A missing or
/// mistyped known key is left to the field readers.
fn check_known_keys(v: &Value) -> Result<(), String> {
    let top = known_object(v, TOP_KEYS, "the scenario")?;
    for (key, known) in [
        ("bounds", BOUNDS_KEYS),
        ("start", POSE_KEYS),
        ("goal", POSE_KEYS),
        ("goal_tolerance", TOLERANCE_KEYS),
        ("planner", PLANNER_KEYS),
        ("body", BODY_KEYS),
        ("approach", APPROACH_KEYS),
        ("attitude", ATTITUDE_KEYS),
    ] {
        if let Some(x) = top.get(key) {
            known_object(x, known, &format!("\"{key}\""))?;
        }
    }
    known_items(v, "keep_out", "keep_out", SPHERE_KEYS)?;
    if let Some(b) = top.get("body") {
        known_items(b, "spheres", "body.spheres", SPHERE_KEYS)?;
    }
    known_items(
        v,
        "keep_out_ellipsoids",
        "keep_out_ellipsoids",
        ELLIPSOID_KEYS,
    )?;
    if let Some(a) = top.get("attitude") {
        known_items(a, "keep_in", "attitude.keep_in", KEEP_IN_KEYS)?;
        known_items(a, "keep_out", "attitude.keep_out", KEEP_OUT_CONE_KEYS)?;
    }
    check_trajectory_keys(top)
}

/// `limits` and `orbit`: objects with known keys (their values are the
/// trajectory code's to read).
fn check_trajectory_keys(top: &Map<String, Value>) -> Result<(), String> {
    for (key, known) in [("limits", LIMITS_KEYS), ("orbit", ORBIT_KEYS)] {
        if let Some(x) = top.get(key) {
            known_object(x, known, &format!("\"{key}\""))?;
        }
    }
    Ok(())
}

/// A finite number, named `what` in the error.
fn finite(v: &Value, what: &str) -> Result<f64, String> {
    let x = num(v, what)?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("{what}: not a finite number"))
    }
}

/// `N` finite numbers, named `what` in the error.
fn finite_arr<const N: usize>(v: &Value, what: &str) -> Result<[f64; N], String> {
    let a = arr::<N>(v, what)?;
    if a.iter().all(|x| x.is_finite()) {
        Ok(a)
    } else {
        Err(format!("{what}: not all finite"))
    }
}

/// A positive finite number, named `what` in the error.
fn positive(x: f64, what: &str) -> Result<f64, String> {
    if x > 0.0 && x.is_finite() {
        Ok(x)
    } else {
        Err(format!("{what}: must be positive (got {x})"))
    }
}

/// The optional `body`: `{"spheres": [{"center", "radius"}, ...]}`, at
/// least one sphere, each radius positive.
fn parse_body(v: &Value) -> Result<Vec<([f64; 3], f64)>, String> {
    let Some(b) = v.get("body") else {
        return Ok(Vec::new());
    };
    let spheres = field(b, "spheres", "body")?
        .as_array()
        .ok_or("body.spheres: expected an array")?;
    if spheres.is_empty() {
        return Err(
            "body.spheres: expected at least one sphere (leave out `body` for a point \
                    chaser)"
                .into(),
        );
    }
    spheres
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let ctx = format!("body.spheres[{i}]");
            let center = finite_arr::<3>(field(s, "center", &ctx)?, &format!("{ctx}.center"))?;
            let what = format!("{ctx}.radius");
            let radius = positive(finite(field(s, "radius", &ctx)?, &what)?, &what)?;
            Ok((center, radius))
        })
        .collect()
}

/// The optional `keep_out_ellipsoids`: each with a finite centre, three
/// positive semi-axes and an orientation that can be normalised.
fn parse_ellipsoids(v: &Value) -> Result<Vec<EllipsoidSpec>, String> {
    let Some(a) = v.get("keep_out_ellipsoids") else {
        return Ok(Vec::new());
    };
    let a = a
        .as_array()
        .ok_or("keep_out_ellipsoids: expected an array")?;
    a.iter()
        .enumerate()
        .map(|(i, e)| {
            let ctx = format!("keep_out_ellipsoids[{i}]");
            let center = finite_arr::<3>(field(e, "center", &ctx)?, &format!("{ctx}.center"))?;
            let what = format!("{ctx}.semi_axes");
            let semi_axes = finite_arr::<3>(field(e, "semi_axes", &ctx)?, &what)?;
            for x in semi_axes {
                positive(x, &what)?;
            }
            let what = format!("{ctx}.orientation");
            let orientation = finite_arr::<4>(field(e, "orientation", &ctx)?, &what)?;
            if quat_of::<f64>(orientation).try_normalize().is_none() {
                return Err(format!("{what}: zero norm (cannot be normalised)"));
            }
            Ok(EllipsoidSpec {
                center,
                semi_axes,
                orientation,
            })
        })
        .collect()
}

// ---------------------------------------------------------------------------
// Rendezvous constraints: `approach` and `attitude`.

/// A direction: three finite numbers, not all zero.
fn direction(v: &Value, what: &str) -> Result<[f64; 3], String> {
    let a = finite_arr::<3>(v, what)?;
    if a.iter().all(|x| *x == 0.0) {
        Err(format!("{what}: zero vector (not a direction)"))
    } else {
        Ok(a)
    }
}

/// A cone half-angle (rad): finite and strictly between 0 and pi.
fn cone_angle(v: &Value, what: &str) -> Result<f64, String> {
    let x = finite(v, what)?;
    if x > 0.0 && x < core::f64::consts::PI {
        Ok(x)
    } else {
        Err(format!(
            "{what}: must be an angle in (0, pi) radians (got {x})"
        ))
    }
}

/// The optional `approach` block: `port`, `axis`, `half_angle`, `radius`,
/// `body_point`, and `body_axis` with `alignment_half_angle` (both or
/// neither).
fn parse_approach(v: &Value) -> Result<Option<ApproachSpec>, String> {
    let Some(a) = v.get("approach") else {
        return Ok(None);
    };
    let ctx = "approach";
    let port = finite_arr::<3>(field(a, "port", ctx)?, "approach.port")?;
    let axis = direction(field(a, "axis", ctx)?, "approach.axis")?;
    let half_angle = cone_angle(field(a, "half_angle", ctx)?, "approach.half_angle")?;
    let what = "approach.radius";
    let radius = positive(finite(field(a, "radius", ctx)?, what)?, what)?;
    let body_point = finite_arr::<3>(field(a, "body_point", ctx)?, "approach.body_point")?;
    let alignment = match (a.get("body_axis"), a.get("alignment_half_angle")) {
        (None, None) => None,
        (Some(b), Some(h)) => Some((
            direction(b, "approach.body_axis")?,
            cone_angle(h, "approach.alignment_half_angle")?,
        )),
        _ => {
            return Err(
                "approach: `body_axis` and `alignment_half_angle` go together \
                        (both or neither)"
                    .into(),
            );
        }
    };
    Ok(Some(ApproachSpec {
        port,
        axis,
        half_angle,
        radius,
        body_point,
        alignment,
    }))
}

/// The optional `attitude` block: its `keep_in` and `keep_out` arrays (each
/// optional, empty without the key).
fn parse_attitude(v: &Value) -> Result<(Vec<KeepInSpec>, Vec<KeepOutConeSpec>), String> {
    let Some(a) = v.get("attitude") else {
        return Ok((Vec::new(), Vec::new()));
    };
    let items = |key: &str| -> Result<Vec<Value>, String> {
        match a.get(key) {
            None => Ok(Vec::new()),
            Some(x) => x
                .as_array()
                .cloned()
                .ok_or_else(|| format!("attitude.{key}: expected an array")),
        }
    };
    let mut keep_in = Vec::new();
    for (i, k) in items("keep_in")?.iter().enumerate() {
        let ctx = format!("attitude.keep_in[{i}]");
        keep_in.push(KeepInSpec {
            body_axis: direction(field(k, "body_axis", &ctx)?, &format!("{ctx}.body_axis"))?,
            target: finite_arr::<3>(field(k, "target", &ctx)?, &format!("{ctx}.target"))?,
            half_angle: cone_angle(field(k, "half_angle", &ctx)?, &format!("{ctx}.half_angle"))?,
        });
    }
    let mut keep_out = Vec::new();
    for (i, k) in items("keep_out")?.iter().enumerate() {
        let ctx = format!("attitude.keep_out[{i}]");
        keep_out.push(KeepOutConeSpec {
            body_axis: direction(field(k, "body_axis", &ctx)?, &format!("{ctx}.body_axis"))?,
            direction: direction(field(k, "direction", &ctx)?, &format!("{ctx}.direction"))?,
            half_angle: cone_angle(field(k, "half_angle", &ctx)?, &format!("{ctx}.half_angle"))?,
        });
    }
    if keep_in.len() > dqrrt::world::MAX_CONES || keep_out.len() > dqrrt::world::MAX_CONES {
        return Err(format!(
            "attitude: more than {} keep_in or keep_out cones (the planner's bound)",
            dqrrt::world::MAX_CONES
        ));
    }
    Ok((keep_in, keep_out))
}

/// The port must not lie strictly inside a keep-out sphere or ellipsoid:
/// the corridor's apex would be in a volume the chaser may never enter. On
/// a zone's surface is allowed (a port on the module a sphere models).
fn port_outside_zones(
    port: [f64; 3],
    spheres: &[([f64; 3], f64)],
    ellipsoids: &[EllipsoidSpec],
) -> Result<(), String> {
    let d = |a: [f64; 3], b: [f64; 3]| {
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    };
    for (i, (c, r)) in spheres.iter().enumerate() {
        if d(port, *c) < *r {
            return Err(format!(
                "approach.port: inside keep_out[{i}] ({} m from its centre, radius {r})",
                d(port, *c)
            ));
        }
    }
    for (i, e) in ellipsoids.iter().enumerate() {
        // the port in the ellipsoid's own axes: R(q)^T (p - c)
        let q = quat_of::<f64>(e.orientation)
            .try_normalize()
            .unwrap_or(Quat::IDENTITY);
        let rel = v3::<f64>([
            port[0] - e.center[0],
            port[1] - e.center[1],
            port[2] - e.center[2],
        ]);
        let l = q.conjugate().rotate(rel);
        let s = e.semi_axes;
        let k = (l.x / s[0]).powi(2) + (l.y / s[1]).powi(2) + (l.z / s[2]).powi(2);
        if k < 1.0 {
            return Err(format!("approach.port: inside keep_out_ellipsoids[{i}]"));
        }
    }
    Ok(())
}

impl Scenario {
    /// `true` when the file has an `approach` or any attitude cone: then it
    /// plans in a `ConstrainedWorld` around its sphere or body world.
    pub fn has_constraints(&self) -> bool {
        self.approach.is_some() || !self.keep_in.is_empty() || !self.keep_out_cones.is_empty()
    }

    /// The approach corridor in precision `R` (axes as written; the library
    /// normalises them).
    pub fn approach_of<R: Real>(&self) -> Option<Approach<R>> {
        self.approach.map(|a| Approach {
            port: v3(a.port),
            axis: v3(a.axis),
            half_angle: R::from_f64(a.half_angle),
            radius: R::from_f64(a.radius),
            body_point: v3(a.body_point),
            alignment: a.alignment.map(|(b, h)| Alignment {
                body_axis: v3(b),
                half_angle: R::from_f64(h),
            }),
        })
    }

    /// The keep-in cones in precision `R`.
    pub fn keep_in_of<R: Real>(&self) -> Vec<KeepIn<R>> {
        self.keep_in
            .iter()
            .map(|k| KeepIn {
                body_axis: v3(k.body_axis),
                target: v3(k.target),
                half_angle: R::from_f64(k.half_angle),
            })
            .collect()
    }

    /// The keep-out cones in precision `R`.
    pub fn keep_out_cones_of<R: Real>(&self) -> Vec<KeepOutCone<R>> {
        self.keep_out_cones
            .iter()
            .map(|k| KeepOutCone {
                body_axis: v3(k.body_axis),
                direction: v3(k.direction),
                half_angle: R::from_f64(k.half_angle),
            })
            .collect()
    }
}
