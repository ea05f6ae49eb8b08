//! Differential test of the pose math against the shared reference vectors
//! (`tests/data/dq_vectors.json`, described in `shared/vectors/README.md`),
//! in both `f64` and `f32`.
//!
//! For every pose pair it checks `rel_body`, `rel_world`, the shortest-path
//! sign rule and `rel_shortest`, `log(rel_shortest)`, the screw parameters,
//! ScLERP and the decoupled path at every `s`, the metric and the point
//! transforms; for every exp case `exp` and, where the file says so, the
//! `log(exp(xi)) = xi` round trip.
//!
//! The same generic harness ([`run`]) serves both precisions; the inputs are
//! rounded to the precision under test and the results compared in `f64`.
//! Each quantity has a named tolerance per precision ([`TOL_F64`],
//! [`TOL_F32`]); the harness keeps the largest error per quantity and the
//! pair where it occurred, and the tests print that table (run with
//! `cargo test --test dq_vectors -- --nocapture` to see it).
//!
//! Sign conventions of the comparisons:
//! - products (`rel_*`), `log` and `exp` are unique, so they are compared with
//!   their sign as written;
//! - ScLERP outputs are compared up to the double cover, with one sign for
//!   all 8 numbers (never per component or per part);
//! - the branch is not guessed from the smaller error: it is the branch the
//!   shortest-path rule picks on the rounded inputs. In `f64` that must be
//!   the file's main branch for every pair (at exactly pi, `b` as given); in
//!   `f32` the other branch is accepted only where the file carries
//!   `sclerp_alt` (`|q_a . q_b| < 1e-6`).

mod common;

use common::*;
use dqrrt::{DecoupledPath, Metric, Pose, Quat, Real, UnitDualQuat};
use serde_json::Value;
use std::fmt::Write as _;

// ---------------------------------------------------------------------------
// Tolerances
// ---------------------------------------------------------------------------

/// The tolerance of every compared quantity in one precision.
#[derive(Clone, Copy, Debug)]
struct Tolerances {
    /// Quaternion components (real parts) and rotation angles, rad.
    rot: f64,
    /// Translations and dual parts of products and ScLERP, absolute (the
    /// translations in the file are of order 100).
    trans: f64,
    /// `log`: real part (half angle times axis).
    log_real: f64,
    /// `log`: dual part.
    log_dual: f64,
    /// Screw angle `theta`, rad.
    screw_theta: f64,
    /// Screw displacement `d`: absolute part.
    screw_d: f64,
    /// Screw axis `l`, per component: absolute part.
    screw_l: f64,
    /// Screw moment `m` and axis point `l x m`, per component: absolute part.
    screw_m: f64,
    /// Screw `d`, `l`, `m` and point: the part proportional to the condition
    /// number (see [`ScrewCond`]); the tolerance is
    /// `max(absolute part, screw_cond * condition number)`.
    screw_cond: f64,
    /// Metric translation term.
    metric_trans: f64,
    /// Metric rotation term (the half angle, rad, before weighting).
    metric_rot: f64,
    /// Metric distance `d = w_t trans + w_r rot`.
    metric_d: f64,
    /// Transformed points.
    points: f64,
    /// `exp` and `log(exp)`: dual parts (the `b` of the cases is up to 50).
    exp_dual: f64,
}

/// `f64`: the README's suggestion, 1e-9 absolute, and 1e-6 for the screw's
/// moment and axis point, with no condition scaling. The measured errors are
/// 4 to 6 orders of magnitude smaller (see the printed table).
const TOL_F64: Tolerances = Tolerances {
    rot: 1e-9,
    trans: 1e-9,
    log_real: 1e-9,
    log_dual: 1e-9,
    screw_theta: 1e-9,
    screw_d: 1e-9,
    screw_l: 1e-9,
    screw_m: 1e-6,
    screw_cond: 0.0,
    metric_trans: 1e-9,
    metric_rot: 1e-9,
    metric_d: 1e-9,
    points: 1e-9,
    exp_dual: 1e-9,
};

/// `f32`, measured with this harness (inputs rounded to `f32`, normalised
/// by `Pose::try_new`): the README's suggestions, 2e-4 for translations,
/// dual parts, `log` and points and 2e-6 rad for rotations, hold with a
/// margin of 2 to 10; the metric's rotation term (atan2-based, largest error
/// 1.2e-7) gets 4e-7, and `exp` / `log(exp)` dual parts (largest 7e-6) 2e-5.
///
/// The screw's `d`, `l`, `m` and axis point are ill-conditioned for small
/// angles (the file gives them down to `theta = 1e-3`): their tolerance is
/// `max(constant, screw_cond * condition number)` with the condition numbers
/// of [`ScrewCond`], which describe the measured errors to within a factor 4
/// (the largest `error / condition number` seen is 3.5; the factor 16 leaves
/// a margin of 4 on top, for the second vector set).
const TOL_F32: Tolerances = Tolerances {
    rot: 2e-6,
    trans: 2e-4,
    log_real: 2e-6,
    log_dual: 2e-4,
    screw_theta: 2e-6,
    screw_d: 2e-4,
    screw_l: 2e-6,
    screw_m: 2e-4,
    screw_cond: 16.0,
    metric_trans: 2e-4,
    metric_rot: 4e-7,
    metric_d: 2e-4,
    points: 2e-4,
    exp_dual: 2e-5,
};

// ---------------------------------------------------------------------------
// Quantities
// ---------------------------------------------------------------------------

/// A compared quantity.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Q {
    PoseDq,
    DqTranslation,
    RelBodyReal,
    RelBodyDual,
    RelWorldReal,
    RelWorldDual,
    RelShortestReal,
    RelShortestDual,
    LogReal,
    LogDual,
    ScrewTheta,
    ScrewD,
    ScrewL,
    ScrewM,
    ScrewPoint,
    SclerpReal,
    SclerpDual,
    SclerpT,
    SclerpRot,
    DecoupledT,
    DecoupledRot,
    MetricTrans,
    MetricRot,
    MetricD,
    PointsPose,
    PointsDq,
    ExpReal,
    ExpDual,
    RoundtripReal,
    RoundtripDual,
}

impl Q {
    const ALL: [Q; 30] = [
        Q::PoseDq,
        Q::DqTranslation,
        Q::RelBodyReal,
        Q::RelBodyDual,
        Q::RelWorldReal,
        Q::RelWorldDual,
        Q::RelShortestReal,
        Q::RelShortestDual,
        Q::LogReal,
        Q::LogDual,
        Q::ScrewTheta,
        Q::ScrewD,
        Q::ScrewL,
        Q::ScrewM,
        Q::ScrewPoint,
        Q::SclerpReal,
        Q::SclerpDual,
        Q::SclerpT,
        Q::SclerpRot,
        Q::DecoupledT,
        Q::DecoupledRot,
        Q::MetricTrans,
        Q::MetricRot,
        Q::MetricD,
        Q::PointsPose,
        Q::PointsDq,
        Q::ExpReal,
        Q::ExpDual,
        Q::RoundtripReal,
        Q::RoundtripDual,
    ];

    fn index(self) -> usize {
        Q::ALL.iter().position(|&q| q == self).unwrap_or(0)
    }

    fn name(self) -> &'static str {
        match self {
            Q::PoseDq => "pose -> dq (from t, q)",
            Q::DqTranslation => "dq -> translation",
            Q::RelBodyReal => "rel_body real",
            Q::RelBodyDual => "rel_body dual",
            Q::RelWorldReal => "rel_world real",
            Q::RelWorldDual => "rel_world dual",
            Q::RelShortestReal => "rel_shortest real",
            Q::RelShortestDual => "rel_shortest dual",
            Q::LogReal => "log real",
            Q::LogDual => "log dual",
            Q::ScrewTheta => "screw theta (rad)",
            Q::ScrewD => "screw d",
            Q::ScrewL => "screw l",
            Q::ScrewM => "screw m",
            Q::ScrewPoint => "screw point",
            Q::SclerpReal => "sclerp dq real (+-)",
            Q::SclerpDual => "sclerp dq dual (+-)",
            Q::SclerpT => "sclerp t",
            Q::SclerpRot => "sclerp rotation (rad)",
            Q::DecoupledT => "decoupled t",
            Q::DecoupledRot => "decoupled rotation (rad)",
            Q::MetricTrans => "metric trans",
            Q::MetricRot => "metric rot (half angle)",
            Q::MetricD => "metric d",
            Q::PointsPose => "points (Pose)",
            Q::PointsDq => "points (UnitDualQuat)",
            Q::ExpReal => "exp real",
            Q::ExpDual => "exp dual",
            Q::RoundtripReal => "log(exp(xi)) real",
            Q::RoundtripDual => "log(exp(xi)) dual",
        }
    }

    fn tol(self, t: &Tolerances) -> f64 {
        match self {
            Q::PoseDq | Q::DqTranslation => t.trans,
            Q::RelBodyReal | Q::RelWorldReal | Q::RelShortestReal => t.rot,
            Q::RelBodyDual | Q::RelWorldDual | Q::RelShortestDual => t.trans,
            Q::LogReal => t.log_real,
            Q::LogDual => t.log_dual,
            Q::ScrewTheta => t.screw_theta,
            Q::ScrewD => t.screw_d,
            Q::ScrewL => t.screw_l,
            Q::ScrewM | Q::ScrewPoint => t.screw_m,
            Q::SclerpReal | Q::SclerpRot | Q::DecoupledRot => t.rot,
            Q::SclerpDual | Q::SclerpT | Q::DecoupledT => t.trans,
            Q::MetricTrans => t.metric_trans,
            Q::MetricRot => t.metric_rot,
            Q::MetricD => t.metric_d,
            Q::PointsPose | Q::PointsDq => t.points,
            Q::ExpReal | Q::RoundtripReal => t.rot,
            Q::ExpDual | Q::RoundtripDual => t.exp_dual,
        }
    }
}

// ---------------------------------------------------------------------------
// The reference data
// ---------------------------------------------------------------------------

#[derive(Clone, Debug)]
struct PoseRef {
    t: [f64; 3],
    q: [f64; 4],
    dq: [f64; 8],
}

#[derive(Clone, Debug)]
struct Sample {
    s: f64,
    dq: Option<[f64; 8]>,
    t: [f64; 3],
    q: [f64; 4],
}

#[derive(Clone, Debug)]
struct ScrewRef {
    theta: f64,
    d: Option<f64>,
    l: Option<[f64; 3]>,
    m: Option<[f64; 3]>,
    point: Option<[f64; 3]>,
}

#[derive(Clone, Debug)]
struct MetricRef {
    w_t: f64,
    w_r: f64,
    trans: f64,
    rot: f64,
    d: f64,
}

#[derive(Clone, Debug)]
struct PointRef {
    p: [f64; 3],
    a_p: [f64; 3],
    b_p: [f64; 3],
}

#[derive(Clone, Debug)]
struct PairRef {
    id: String,
    category: String,
    a: PoseRef,
    b: PoseRef,
    quat_dot: f64,
    shortest_sign: f64,
    ambiguous: bool,
    rel_body: [f64; 8],
    rel_world: [f64; 8],
    rel_shortest: [f64; 8],
    screw: ScrewRef,
    log: [f64; 8],
    sclerp: Vec<Sample>,
    sclerp_alt: Option<Vec<Sample>>,
    decoupled: Vec<Sample>,
    decoupled_alt: Option<Vec<Sample>>,
    metric: MetricRef,
    points: Vec<PointRef>,
}

#[derive(Clone, Debug)]
struct ExpRef {
    id: String,
    xi: [f64; 8],
    exp: [f64; 8],
    log_roundtrip: bool,
}

#[derive(Clone, Debug)]
struct Data {
    schema: String,
    s_values: Vec<f64>,
    screw_theta_min: f64,
    counts: Vec<(String, usize)>,
    pairs: Vec<PairRef>,
    exps: Vec<ExpRef>,
}

fn field<'a>(v: &'a Value, k: &str) -> &'a Value {
    match v.get(k) {
        Some(x) => x,
        None => panic!("vector file: missing field `{k}`"),
    }
}

fn num(v: &Value, k: &str) -> f64 {
    match field(v, k).as_f64() {
        Some(x) => x,
        None => panic!("vector file: `{k}` is not a number"),
    }
}

fn opt_num(v: &Value, k: &str) -> Option<f64> {
    let x = field(v, k);
    if x.is_null() { None } else { Some(num(v, k)) }
}

fn arr_of<const N: usize>(x: &Value, k: &str) -> [f64; N] {
    let Some(a) = x.as_array() else {
        panic!("vector file: `{k}` is not an array")
    };
    assert_eq!(
        a.len(),
        N,
        "vector file: `{k}` has {} numbers, expected {N}",
        a.len()
    );
    let mut out = [0.0; N];
    for (o, e) in out.iter_mut().zip(a) {
        *o = match e.as_f64() {
            Some(f) => f,
            None => panic!("vector file: `{k}` holds a non-number"),
        };
    }
    out
}

fn arr<const N: usize>(v: &Value, k: &str) -> [f64; N] {
    arr_of(field(v, k), k)
}

fn opt_arr<const N: usize>(v: &Value, k: &str) -> Option<[f64; N]> {
    let x = field(v, k);
    if x.is_null() {
        None
    } else {
        Some(arr_of(x, k))
    }
}

fn list<'a>(v: &'a Value, k: &str) -> &'a [Value] {
    match field(v, k).as_array() {
        Some(a) => a,
        None => panic!("vector file: `{k}` is not a list"),
    }
}

fn string(v: &Value, k: &str) -> String {
    match field(v, k).as_str() {
        Some(s) => s.to_string(),
        None => panic!("vector file: `{k}` is not a string"),
    }
}

fn boolean(v: &Value, k: &str) -> bool {
    match field(v, k).as_bool() {
        Some(b) => b,
        None => panic!("vector file: `{k}` is not a bool"),
    }
}

fn pose_ref(v: &Value) -> PoseRef {
    PoseRef {
        t: arr(v, "t"),
        q: arr(v, "q"),
        dq: arr(v, "dq"),
    }
}

fn samples(v: &Value, k: &str) -> Option<Vec<Sample>> {
    let x = field(v, k);
    if x.is_null() {
        return None;
    }
    let Some(items) = x.as_array() else {
        panic!("vector file: `{k}` is not a list")
    };
    Some(
        items
            .iter()
            .map(|e| Sample {
                s: num(e, "s"),
                dq: e.get("dq").map(|d| arr_of(d, "dq")),
                t: arr(e, "t"),
                q: arr(e, "q"),
            })
            .collect(),
    )
}

fn required_samples(v: &Value, k: &str) -> Vec<Sample> {
    match samples(v, k) {
        Some(s) => s,
        None => panic!("vector file: `{k}` is null"),
    }
}

fn parse(text: &str) -> Data {
    let root: Value = match serde_json::from_str(text) {
        Ok(v) => v,
        Err(e) => panic!("vector file is not JSON: {e}"),
    };
    let meta = field(&root, "meta");
    let counts = match field(meta, "counts").as_object() {
        Some(o) => o
            .iter()
            .map(|(k, v)| (k.clone(), v.as_u64().unwrap_or(0) as usize))
            .collect(),
        None => panic!("vector file: meta.counts is not an object"),
    };
    let pairs = list(&root, "pairs")
        .iter()
        .map(|p| {
            let sc = field(p, "screw");
            let me = field(p, "metric");
            PairRef {
                id: string(p, "id"),
                category: string(p, "category"),
                a: pose_ref(field(p, "a")),
                b: pose_ref(field(p, "b")),
                quat_dot: num(p, "quat_dot"),
                shortest_sign: num(p, "shortest_sign"),
                ambiguous: boolean(p, "ambiguous"),
                rel_body: arr(p, "rel_body"),
                rel_world: arr(p, "rel_world"),
                rel_shortest: arr(p, "rel_shortest"),
                screw: ScrewRef {
                    theta: num(sc, "theta"),
                    d: opt_num(sc, "d"),
                    l: opt_arr(sc, "l"),
                    m: opt_arr(sc, "m"),
                    point: opt_arr(sc, "point"),
                },
                log: arr(p, "log"),
                sclerp: required_samples(p, "sclerp"),
                sclerp_alt: samples(p, "sclerp_alt"),
                decoupled: required_samples(p, "decoupled"),
                decoupled_alt: samples(p, "decoupled_alt"),
                metric: MetricRef {
                    w_t: num(me, "w_t"),
                    w_r: num(me, "w_r"),
                    trans: num(me, "trans"),
                    rot: num(me, "rot"),
                    d: num(me, "d"),
                },
                points: list(p, "points")
                    .iter()
                    .map(|e| PointRef {
                        p: arr(e, "p"),
                        a_p: arr(e, "a_p"),
                        b_p: arr(e, "b_p"),
                    })
                    .collect(),
            }
        })
        .collect();
    let exps = list(&root, "exp_cases")
        .iter()
        .map(|e| ExpRef {
            id: string(e, "id"),
            xi: arr(e, "xi"),
            exp: arr(e, "exp"),
            log_roundtrip: boolean(e, "log_roundtrip"),
        })
        .collect();
    Data {
        schema: string(meta, "schema"),
        s_values: list(meta, "s_values")
            .iter()
            .filter_map(Value::as_f64)
            .collect(),
        screw_theta_min: num(meta, "screw_theta_min"),
        counts,
        pairs,
        exps,
    }
}

fn load() -> Data {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/dq_vectors.json");
    match std::fs::read_to_string(path) {
        Ok(t) => parse(&t),
        Err(e) => panic!("cannot read {path}: {e}"),
    }
}

// ---------------------------------------------------------------------------
// The harness
// ---------------------------------------------------------------------------

#[derive(Clone, Debug, Default)]
struct Stat {
    /// Largest error.
    max: f64,
    /// Where it occurred.
    worst: String,
    /// Number of comparisons.
    n: usize,
    /// Largest error / tolerance of its case.
    used: f64,
}

#[derive(Debug)]
struct Report {
    name: &'static str,
    tol: Tolerances,
    stats: Vec<Stat>,
    failures: Vec<String>,
    /// Pairs where the sign rule picked the other branch than the file's main
    /// one (allowed in `f32` only where `sclerp_alt` exists).
    flipped: Vec<String>,
    /// Pairs whose `log` and screw were not compared because of a flip.
    skipped_log: usize,
}

impl Report {
    fn new(name: &'static str, tol: Tolerances) -> Self {
        Self {
            name,
            tol,
            stats: vec![Stat::default(); Q::ALL.len()],
            failures: Vec::new(),
            flipped: Vec::new(),
            skipped_log: 0,
        }
    }

    /// Records one error against the quantity's fixed tolerance.
    fn record(&mut self, q: Q, err: f64, case: &str) {
        self.record_with(q, err, q.tol(&self.tol), case);
    }

    /// Records one error against a tolerance for this case; a NaN error or one
    /// above the tolerance is a failure.
    fn record_with(&mut self, q: Q, err: f64, tol: f64, case: &str) {
        let st = &mut self.stats[q.index()];
        st.n += 1;
        if !st.max.is_nan() && (err.is_nan() || err > st.max) {
            st.max = err;
            st.worst = case.to_string();
        }
        let used = err / tol;
        if !st.used.is_nan() && (used.is_nan() || used > st.used) {
            st.used = used;
        }
        if !(err <= tol) {
            self.failures.push(format!(
                "[{}] {case}: {} error {err:.3e} > tolerance {tol:.2e}",
                self.name,
                q.name()
            ));
        }
    }

    fn fail(&mut self, msg: String) {
        self.failures.push(format!("[{}] {msg}", self.name));
    }

    fn stat(&self, q: Q) -> &Stat {
        &self.stats[q.index()]
    }

    fn table(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "largest errors against dq_vectors.json in {} ({} pairs flipped to the alt branch: {:?})",
            self.name,
            self.flipped.len(),
            self.flipped
        );
        let _ = writeln!(
            s,
            "  {:<26} {:>6} {:>11} {:>16} {:>7}  worst case",
            "quantity", "n", "max error", "tolerance", "err/tol"
        );
        for q in Q::ALL {
            let st = self.stat(q);
            let _ = writeln!(
                s,
                "  {:<26} {:>6} {:>11.3e} {:>16} {:>7.3}  {}",
                q.name(),
                st.n,
                st.max,
                tol_label(q, &self.tol),
                st.used,
                st.worst
            );
        }
        s
    }
}

/// The tolerance as printed: the constant, and the condition-scaled part
/// where there is one.
fn tol_label(q: Q, t: &Tolerances) -> String {
    let scaled = matches!(q, Q::ScrewD | Q::ScrewL | Q::ScrewM | Q::ScrewPoint);
    if scaled && t.screw_cond > 0.0 {
        format!("{:.0e}|{}*cond", q.tol(t), t.screw_cond)
    } else {
        format!("{:.0e}", q.tol(t))
    }
}

/// Condition numbers of the screw parameters of `rel_shortest` with respect
/// to rounding the inputs (unit roundoff `eps`): the rotation is known to
/// about `eps` and the translations to about `eps A`, with
/// `A = 1 + |t_a| + |t_b|`; `T = |t_b - t_a|` is the relative translation.
/// The axis is `vec(q) / sin(theta/2)`, so it moves by about `eps / theta`; the
/// displacement `d = l . t` by `eps (A + T / theta)`; the moment (about
/// `t_perp / theta`) by `eps (A / theta + T / theta^2)`.
#[derive(Clone, Copy, Debug)]
struct ScrewCond {
    l: f64,
    d: f64,
    m: f64,
}

impl ScrewCond {
    fn new(pair: &PairRef, eps: f64) -> Self {
        let th = pair.screw.theta;
        let big_a = 1.0 + norm3(&pair.a.t) + norm3(&pair.b.t);
        let big_t = dist3(&pair.a.t, &pair.b.t);
        Self {
            l: eps / th,
            d: eps * (big_a + big_t / th),
            m: eps * (big_a / th + big_t / (th * th)),
        }
    }
}

/// The pose `r` as `f64` translation and rotation.
fn pose64<R: Real>(p: Pose<R>) -> ([f64; 3], [f64; 4]) {
    (v64(p.translation), q64(p.rotation))
}

fn check_samples<R: Real>(
    rep: &mut Report,
    pair: &PairRef,
    branch: &[Sample],
    branch_name: &str,
    (a, b): (UnitDualQuat<R>, UnitDualQuat<R>),
    (pa, pb): (Pose<R>, Pose<R>),
    decoupled: &[Sample],
) {
    let dec = DecoupledPath::new(pa, pb);
    for (smp, dsmp) in branch.iter().zip(decoupled) {
        let case = format!("{} s={} ({branch_name})", pair.id, smp.s);
        let s = R::from_f64(smp.s);
        let m = a.sclerp(b, s);
        let got = udq64(m);
        if let Some(want) = smp.dq {
            let (er, ed) = dq_err_up_to_sign(&got, &want);
            rep.record(Q::SclerpReal, er, &case);
            rep.record(Q::SclerpDual, ed, &case);
        } else {
            rep.fail(format!("{case}: sclerp sample without dq"));
        }
        rep.record(Q::SclerpT, dist3(&v64(m.translation()), &smp.t), &case);
        rep.record(
            Q::SclerpRot,
            rot_angle_between(&q64(m.rotation()), &smp.q),
            &case,
        );

        if dsmp.s != smp.s {
            rep.fail(format!(
                "{case}: decoupled s {} differs from sclerp s",
                dsmp.s
            ));
        }
        let (t, q) = pose64(dec.at(s));
        rep.record(Q::DecoupledT, dist3(&t, &dsmp.t), &case);
        rep.record(Q::DecoupledRot, rot_angle_between(&q, &dsmp.q), &case);
    }
}

/// Runs every comparison in precision `R`.
fn run<R: Real>(data: &Data, name: &'static str, tol: Tolerances) -> Report {
    let mut rep = Report::new(name, tol);
    let is_f32 = R::BYTES == 4;
    for pair in &data.pairs {
        let id = pair.id.as_str();
        let (Some(pa), Some(pb)) = (
            Pose::try_new(v3::<R>(pair.a.t), q4::<R>(pair.a.q)),
            Pose::try_new(v3::<R>(pair.b.t), q4::<R>(pair.b.q)),
        ) else {
            rep.fail(format!("{id}: Pose::try_new refused a valid pose"));
            continue;
        };
        let (a, b) = (pa.to_dual_quat(), pb.to_dual_quat());

        // Construction both ways.
        for (d, r) in [(a, &pair.a), (b, &pair.b)] {
            let (er, ed) = dq_err_exact(&udq64(d), &r.dq);
            rep.record(Q::PoseDq, er.max(ed), id);
            match UnitDualQuat::try_from_dual_quat(dq8::<R>(r.dq)) {
                Some(u) => rep.record(Q::DqTranslation, dist3(&v64(u.translation()), &r.t), id),
                None => rep.fail(format!("{id}: try_from_dual_quat refused a unit dq")),
            }
        }

        // Products, with the sign as given.
        let (er, ed) = dq_err_exact(&udq64(a.conjugate() * b), &pair.rel_body);
        rep.record(Q::RelBodyReal, er, id);
        rep.record(Q::RelBodyDual, ed, id);
        let (er, ed) = dq_err_exact(&udq64(b.compose(a.inverse())), &pair.rel_world);
        rep.record(Q::RelWorldReal, er, id);
        rep.record(Q::RelWorldDual, ed, id);

        // The sign rule, on the rounded inputs.
        let dot = a.rotation().dot(b.rotation());
        let our_sign = if dot < R::ZERO { -1.0 } else { 1.0 };
        let flipped = our_sign != pair.shortest_sign;
        if flipped {
            rep.flipped.push(pair.id.clone());
            if !(is_f32 && pair.sclerp_alt.is_some()) {
                rep.fail(format!(
                    "{id}: sign rule gave {our_sign} (dot {dot}), file says {} (quat_dot {})",
                    pair.shortest_sign, pair.quat_dot
                ));
                continue;
            }
        }
        if pair.ambiguous && (pair.quat_dot != 0.0 || dot != R::ZERO) {
            rep.fail(format!(
                "{id}: ambiguous pair with a non-zero dot product {dot}"
            ));
        }
        let rel = a.relative_shortest(b);
        if !(rel.rotation().w >= R::ZERO) {
            rep.fail(format!(
                "{id}: rel_shortest has w = {} < 0",
                rel.rotation().w
            ));
        }
        let want_rel = if flipped {
            pair.rel_shortest.map(|x| -x)
        } else {
            pair.rel_shortest
        };
        let (er, ed) = dq_err_exact(&udq64(rel), &want_rel);
        rep.record(Q::RelShortestReal, er, id);
        rep.record(Q::RelShortestDual, ed, id);

        // log and screw: of the main branch only (the file has no log of the
        // other branch).
        if flipped {
            rep.skipped_log += 1;
        } else {
            let (er, ed) = dq_err_exact(&d64(rel.log()), &pair.log);
            rep.record(Q::LogReal, er, id);
            rep.record(Q::LogDual, ed, id);
            check_screw(&mut rep, pair, rel, data.screw_theta_min);
        }

        // ScLERP and the decoupled path, on the branch the sign rule chose.
        let (sc, de, bname) = if flipped {
            match (&pair.sclerp_alt, &pair.decoupled_alt) {
                (Some(s), Some(d)) => (s, d, "alt"),
                _ => {
                    rep.fail(format!("{id}: flipped but no alt branch in the file"));
                    continue;
                }
            }
        } else {
            (&pair.sclerp, &pair.decoupled, "main")
        };
        if sc.len() != data.s_values.len() || de.len() != data.s_values.len() {
            rep.fail(format!(
                "{id}: {} sclerp / {} decoupled samples",
                sc.len(),
                de.len()
            ));
        }
        check_samples(&mut rep, pair, sc, bname, (a, b), (pa, pb), de);

        // Metric.
        let mt = &pair.metric;
        let metric = Metric::new(R::from_f64(mt.w_t), R::from_f64(mt.w_r));
        let tt = metric.translation_term(&pa, &pb).to_f64();
        let rt = metric.rotation_term(&pa, &pb).to_f64();
        let dd = metric.distance(&pa, &pb).to_f64();
        rep.record(Q::MetricTrans, (tt - mt.w_t * mt.trans).abs(), id);
        rep.record(Q::MetricRot, (rt - mt.w_r * mt.rot).abs() / mt.w_r, id);
        rep.record(Q::MetricD, (dd - mt.d).abs(), id);

        // Point transforms.
        for pt in &pair.points {
            let p = v3::<R>(pt.p);
            rep.record(
                Q::PointsPose,
                dist3(&v64(pa.transform_point(p)), &pt.a_p),
                id,
            );
            rep.record(
                Q::PointsPose,
                dist3(&v64(pb.transform_point(p)), &pt.b_p),
                id,
            );
            rep.record(Q::PointsDq, dist3(&v64(a.transform_point(p)), &pt.a_p), id);
            rep.record(Q::PointsDq, dist3(&v64(b.transform_point(p)), &pt.b_p), id);
        }
    }

    for e in &data.exps {
        let x = UnitDualQuat::<R>::exp(dq8::<R>(e.xi));
        let (er, ed) = dq_err_exact(&udq64(x), &e.exp);
        rep.record(Q::ExpReal, er, &e.id);
        rep.record(Q::ExpDual, ed, &e.id);
        if e.log_roundtrip {
            let (er, ed) = dq_err_exact(&d64(x.log()), &e.xi);
            rep.record(Q::RoundtripReal, er, &e.id);
            rep.record(Q::RoundtripDual, ed, &e.id);
        }
    }
    rep
}

/// Screw parameters where the file has them; `theta` everywhere.
fn check_screw<R: Real>(rep: &mut Report, pair: &PairRef, rel: UnitDualQuat<R>, theta_min: f64) {
    let id = pair.id.as_str();
    let sr = &pair.screw;
    let theta = rel.screw(R::ZERO).map_or(0.0, |s| s.angle.to_f64());
    rep.record(Q::ScrewTheta, (theta - sr.theta).abs(), id);
    let got = rel.screw(R::from_f64(theta_min));
    let borderline = (sr.theta - theta_min).abs() <= Q::ScrewTheta.tol(&rep.tol);
    match (got, sr.l, sr.m, sr.d, sr.point) {
        (Some(s), Some(l), Some(m), Some(d), Some(point)) => {
            let (gl, gm) = (v64(s.axis), v64(s.moment));
            let c = ScrewCond::new(pair, R::EPSILON.to_f64());
            let k = rep.tol.screw_cond;
            let tol = |q: Q, cond: f64| q.tol(&rep.tol).max(k * cond);
            let (tl, td, tm) = (
                tol(Q::ScrewL, c.l),
                tol(Q::ScrewD, c.d),
                tol(Q::ScrewM, c.m),
            );
            rep.record_with(Q::ScrewD, (s.displacement.to_f64() - d).abs(), td, id);
            rep.record_with(Q::ScrewL, max_abs_diff(&gl, &l), tl, id);
            rep.record_with(Q::ScrewM, max_abs_diff(&gm, &m), tm, id);
            let ep = max_abs_diff(&cross3(&gl, &gm), &point);
            rep.record_with(Q::ScrewPoint, ep, tm, id);
        }
        (None, None, ..) => {}
        _ if borderline => {}
        (g, ..) => rep.fail(format!(
            "{id}: screw({theta_min}) is {} but the file's axis is {}",
            if g.is_some() { "Some" } else { "None" },
            if sr.l.is_some() { "given" } else { "null" }
        )),
    }
}

/// Asserts that a report has no failures and that every quantity was compared.
fn assert_clean(rep: &Report) {
    let empty: Vec<&str> = Q::ALL
        .iter()
        .filter(|q| rep.stat(**q).n == 0)
        .map(|q| q.name())
        .collect();
    assert!(
        empty.is_empty(),
        "[{}] quantities never compared: {empty:?}",
        rep.name
    );
    assert!(
        rep.failures.is_empty(),
        "{} failures:\n{}\n{}",
        rep.failures.len(),
        rep.failures
            .iter()
            .take(40)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n"),
        rep.table()
    );
}

// ---------------------------------------------------------------------------
// Tests
// ---------------------------------------------------------------------------

#[test]
fn vector_file_has_the_expected_shape() {
    let d = load();
    assert_eq!(d.schema, "dq-vectors/1");
    assert_eq!(d.pairs.len(), 200);
    assert_eq!(d.exps.len(), 24);
    assert_eq!(d.s_values, vec![0.0, 0.25, 0.5, 0.9, 1.0]);
    for (cat, n) in &d.counts {
        let got = d.pairs.iter().filter(|p| &p.category == cat).count();
        assert_eq!(got, *n, "category {cat}");
    }
    assert_eq!(d.counts.iter().map(|c| c.1).sum::<usize>(), d.pairs.len());
    // The hard places the harness relies on are present.
    assert_eq!(d.pairs.iter().filter(|p| p.ambiguous).count(), 12);
    assert!(d.pairs.iter().any(|p| p.shortest_sign < 0.0));
    assert!(
        d.pairs
            .iter()
            .any(|p| p.sclerp_alt.is_some() && !p.ambiguous)
    );
    assert!(d.pairs.iter().any(|p| p.screw.l.is_none()));
    assert!(d.exps.iter().any(|e| !e.log_roundtrip));
    for p in &d.pairs {
        assert_eq!(
            p.sclerp_alt.is_some(),
            p.decoupled_alt.is_some(),
            "{}",
            p.id
        );
        assert_eq!(p.points.len(), 3, "{}", p.id);
        assert!(
            p.sclerp.iter().zip(&d.s_values).all(|(s, v)| s.s == *v),
            "{}",
            p.id
        );
    }
}

#[test]
fn f64_matches_vectors() {
    let rep = run::<f64>(&load(), "f64", TOL_F64);
    println!("{}", rep.table());
    // In f64 the sign rule agrees with the file for every pair.
    assert!(rep.flipped.is_empty(), "f64 flipped {:?}", rep.flipped);
    assert_eq!(rep.skipped_log, 0);
    assert_clean(&rep);
}

#[test]
fn f32_matches_vectors() {
    let data = load();
    let rep = run::<f32>(&data, "f32", TOL_F32);
    println!("{}", rep.table());
    // Every flip is at a near-pi pair with the alt branch written, and the
    // alt branch was then checked (the harness fails the pair otherwise).
    for id in &rep.flipped {
        let p = data.pairs.iter().find(|p| &p.id == id);
        assert!(
            p.is_some_and(|p| p.sclerp_alt.is_some() && p.quat_dot.abs() < 1e-6),
            "{id}"
        );
    }
    assert_clean(&rep);
}

/// The table quoted in the closing note: the largest error per quantity in
/// both precisions side by side.
#[test]
fn summary_of_largest_errors() {
    let data = load();
    let r64 = run::<f64>(&data, "f64", TOL_F64);
    let r32 = run::<f32>(&data, "f32", TOL_F32);
    println!("largest error seen against the vectors [tolerance; cond = condition number]");
    println!("  {:<26} {:>28} {:>28}", "quantity", "f64", "f32");
    for q in Q::ALL {
        let (a, b) = (r64.stat(q), r32.stat(q));
        println!(
            "  {:<26} {:>10.2e} [{:>15}] {:>10.2e} [{:>15}]",
            q.name(),
            a.max,
            tol_label(q, &TOL_F64),
            b.max,
            tol_label(q, &TOL_F32)
        );
    }
    println!("  f32 pairs on the alt branch: {:?}", r32.flipped);
    assert_clean(&r64);
    assert_clean(&r32);
}

/// The harness can fail: a reference value moved by ten times its tolerance
/// is reported, for each kind of check, and only for the quantity touched.
#[test]
fn harness_catches_perturbed_references() {
    let base = load();
    let clean = run::<f64>(&base, "f64", TOL_F64);
    assert_clean(&clean);
    let k = base
        .pairs
        .iter()
        .position(|p| p.category == "known_screw" && p.screw.l.is_some())
        .unwrap_or(0);
    let bump = |q: Q| 10.0 * q.tol(&TOL_F64);
    type Mutation = (Q, fn(&mut Data, usize, f64));
    let cases: [Mutation; 14] = [
        (Q::RelBodyDual, |d, k, e| d.pairs[k].rel_body[6] += e),
        (Q::RelWorldReal, |d, k, e| d.pairs[k].rel_world[1] += e),
        (Q::RelShortestDual, |d, k, e| {
            d.pairs[k].rel_shortest[5] -= e
        }),
        (Q::LogReal, |d, k, e| d.pairs[k].log[2] += e),
        (Q::LogDual, |d, k, e| d.pairs[k].log[7] += e),
        (Q::ScrewM, |d, k, e| {
            d.pairs[k].screw.m.as_mut().map_or((), |m| m[0] += e)
        }),
        (Q::SclerpDual, |d, k, e| {
            d.pairs[k].sclerp[2].dq.as_mut().map_or((), |m| m[4] += e)
        }),
        (Q::SclerpT, |d, k, e| d.pairs[k].sclerp[3].t[1] += e),
        (Q::SclerpRot, |d, k, e| {
            let q = &mut d.pairs[k].sclerp[1].q;
            *q = oracle::qmul(q, &oracle::axis_angle(&[0.0, 0.0, 1.0], e));
        }),
        (Q::DecoupledT, |d, k, e| d.pairs[k].decoupled[2].t[0] += e),
        (Q::MetricRot, |d, k, e| d.pairs[k].metric.rot += e),
        (Q::PointsPose, |d, k, e| d.pairs[k].points[1].b_p[2] += e),
        (Q::ExpDual, |d, _, e| d.exps[5].exp[5] += e),
        (Q::ExpReal, |d, _, e| d.exps[3].exp[1] += e),
    ];
    for (q, mutate) in cases {
        let mut d = base.clone();
        mutate(&mut d, k, bump(q));
        let rep = run::<f64>(&d, "f64", TOL_F64);
        let hits: Vec<&String> = rep
            .failures
            .iter()
            .filter(|f| f.contains(q.name()))
            .collect();
        assert!(
            !hits.is_empty(),
            "perturbing {} was not caught: {:?}",
            q.name(),
            rep.failures
        );
    }
    // A sign flip of the dual part alone is a different pose and must fail
    // even though the ScLERP comparison is up to sign.
    let mut d = base.clone();
    if let Some(x) = d.pairs[k].sclerp[2].dq.as_mut() {
        for v in &mut x[4..] {
            *v = -*v;
        }
    }
    let rep = run::<f64>(&d, "f64", TOL_F64);
    // (Whichever sign is nearer, one of the two parts is then far off.)
    let sclerp_dq = [Q::SclerpReal.name(), Q::SclerpDual.name()];
    assert!(
        rep.failures
            .iter()
            .any(|f| sclerp_dq.iter().any(|n| f.contains(n))),
        "{:?}",
        rep.failures
    );
    // A wrong branch (b negated and swapped in as the main answer) is caught
    // by the sign rule check.
    let mut d = base.clone();
    d.pairs[k].shortest_sign = -d.pairs[k].shortest_sign;
    let rep = run::<f64>(&d, "f64", TOL_F64);
    assert!(rep.failures.iter().any(|f| f.contains("sign rule")));
}

#[test]
fn up_to_sign_uses_one_sign_for_all_eight_numbers() {
    let x = [0.5, 0.5, -0.5, 0.5, 1.0, -2.0, 3.0, 0.25];
    assert_eq!(dq_err_up_to_sign(&x, &x), (0.0, 0.0));
    assert_eq!(dq_err_up_to_sign(&x.map(|v| -v), &x), (0.0, 0.0));
    let mut mixed = x;
    for v in &mut mixed[4..] {
        *v = -*v;
    }
    let (er, ed) = dq_err_up_to_sign(&mixed, &x);
    assert!(er.max(ed) >= 1.0, "{er} {ed}");
    assert!(dq_err_exact(&[f64::NAN; 8], &x).0.is_nan());
    assert!(rot_angle_between(&[0.0, 0.0, 0.0, 1.0], &[0.0, 0.0, 0.0, -1.0]) == 0.0);
    let q = Quat::<f64>::from_axis_angle(dqrrt::Vec3::new(1.0, 0.0, 0.0), 0.3);
    let e = rot_angle_between(&q64(Quat::<f64>::IDENTITY), &q64(q));
    assert!((e - 0.3).abs() < 1e-15);
}
