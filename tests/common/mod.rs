//! Shared helpers for the integration tests: proptest strategies for
//! quaternions, poses and pose pairs (generic over [`dqrrt::Real`]), an
//! independent `f64` oracle for the pose math, conversions to `f64`, and the
//! per-precision tolerances of the property tests.
//!
//! Every strategy builds its values in `f64` first and rounds them to the
//! precision under test at the end, so the same shapes are drawn in `f32` and
//! `f64`. The mixtures deliberately over-sample the hard places: zero and tiny
//! rotations, rotations at and around pi, tiny (1e-9) and huge (1e6)
//! translations, both signs of the double cover.
//!
//! Include with `mod common;` from a file in `tests/`; a test file uses only
//! part of this module, hence the `dead_code` allowance.

#![allow(dead_code)]

use dqrrt::{DualQuat, Pose, Quat, Real, UnitDualQuat, Vec3};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

// ---------------------------------------------------------------------------
// Per-precision tolerances of the property tests
// ---------------------------------------------------------------------------

/// The precision under test, with the tolerances the property tests use.
///
/// Translation-like errors are allowed `TRANS_REL * (1 + scale)`, where
/// `scale` is the size of the translations (and points) involved: the
/// rounding error of a rigid motion grows with its lever arm. Rotation-like
/// errors (angles in radians, quaternion components) are absolute.
pub trait Precision: Real {
    /// `"f32"` or `"f64"`.
    const NAME: &'static str;
    /// Machine epsilon of the format, as `f64`.
    const EPS: f64;
    /// `| |q_r| - 1 |` and `|q_r . q_d| / (1 + scale)` after an operation that
    /// should keep a unit dual quaternion unit.
    const TOL_NORM: f64;
    /// Absolute tolerance on angles (rad) and quaternion components.
    const TOL_ROT: f64;
    /// Relative tolerance on translations and points: times `1 + scale`.
    const TOL_TRANS_REL: f64;
}

// The same budgets in units of eps for both formats. Measured with 3000
// cases per property: every property still passes with all three
// tolerances divided by 3, and five properties per precision fail when they
// are divided by 10, so each budget is 3 to 10 times the worst rounding seen.

impl Precision for f32 {
    const NAME: &'static str = "f32";
    const EPS: f64 = f32::EPSILON as f64;
    /// About 17 eps (a product or two, a few roundings, then a norm).
    const TOL_NORM: f64 = 2e-6;
    /// About 50 eps: log/exp chains with a few `atan2`/`sin`/`cos` calls.
    const TOL_ROT: f64 = 6e-6;
    /// About 100 eps of the lever arm.
    const TOL_TRANS_REL: f64 = 1.2e-5;
}

impl Precision for f64 {
    const NAME: &'static str = "f64";
    const EPS: f64 = f64::EPSILON;
    /// About 18 eps.
    const TOL_NORM: f64 = 4e-15;
    /// About 54 eps.
    const TOL_ROT: f64 = 1.2e-14;
    /// About 108 eps of the lever arm.
    const TOL_TRANS_REL: f64 = 2.4e-14;
}

/// The proptest configuration: `cases` per property, unless the
/// `PROPTEST_CASES` environment variable says otherwise (for long soak runs).
pub fn config(cases: u32) -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(cases);
    ProptestConfig {
        cases,
        ..ProptestConfig::default()
    }
}

// ---------------------------------------------------------------------------
// Conversions
// ---------------------------------------------------------------------------

/// `[f64; 3]` to a vector in precision `R` (rounding).
pub fn v3<R: Real>(a: [f64; 3]) -> Vec3<R> {
    Vec3::new(R::from_f64(a[0]), R::from_f64(a[1]), R::from_f64(a[2]))
}

/// `[w, x, y, z]` in `f64` to a quaternion in precision `R` (rounding, no
/// normalisation).
pub fn q4<R: Real>(a: [f64; 4]) -> Quat<R> {
    Quat::new(
        R::from_f64(a[0]),
        R::from_f64(a[1]),
        R::from_f64(a[2]),
        R::from_f64(a[3]),
    )
}

/// 8 numbers in `f64` to a general dual quaternion in precision `R`.
pub fn dq8<R: Real>(a: [f64; 8]) -> DualQuat<R> {
    DualQuat::from_array(a.map(R::from_f64))
}

/// A vector as `[f64; 3]` (exact).
pub fn v64<R: Real>(v: Vec3<R>) -> [f64; 3] {
    [v.x.to_f64(), v.y.to_f64(), v.z.to_f64()]
}

/// A quaternion as `[f64; 4]` (exact).
pub fn q64<R: Real>(q: Quat<R>) -> [f64; 4] {
    q.to_array().map(Real::to_f64)
}

/// A general dual quaternion as `[f64; 8]` (exact).
pub fn d64<R: Real>(d: DualQuat<R>) -> [f64; 8] {
    d.to_array().map(Real::to_f64)
}

/// A unit dual quaternion as `[f64; 8]` (exact).
pub fn udq64<R: Real>(d: UnitDualQuat<R>) -> [f64; 8] {
    d64(d.as_dual_quat())
}

// ---------------------------------------------------------------------------
// Error measures (all in f64)
// ---------------------------------------------------------------------------

/// Largest absolute component difference.
pub fn max_abs_diff<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max_nan)
}

/// NaN-propagating maximum (a NaN error must never look small).
pub trait MaxNan {
    /// `max`, but NaN if either is NaN.
    fn max_nan(self, o: Self) -> Self;
}
impl MaxNan for f64 {
    fn max_nan(self, o: f64) -> f64 {
        if self.is_nan() || o.is_nan() {
            f64::NAN
        } else {
            self.max(o)
        }
    }
}

/// Errors `(real part, dual part)` of `got` against `want` up to the double
/// cover: the sign is chosen once for all 8 numbers (the one that makes the
/// largest component error smaller), never per component or per part.
pub fn dq_err_up_to_sign(got: &[f64; 8], want: &[f64; 8]) -> (f64, f64) {
    let neg = want.map(|x| -x);
    let (e_pos, e_neg) = (max_abs_diff(got, want), max_abs_diff(got, &neg));
    let w = if e_neg < e_pos { &neg } else { want };
    dq_err_exact(got, w)
}

/// Errors `(real part, dual part)` with the sign as given.
pub fn dq_err_exact(got: &[f64; 8], want: &[f64; 8]) -> (f64, f64) {
    let mut er = 0.0f64;
    let mut ed = 0.0f64;
    for i in 0..8 {
        let e = (got[i] - want[i]).abs();
        if i < 4 {
            er = er.max_nan(e);
        } else {
            ed = ed.max_nan(e);
        }
    }
    (er, ed)
}

/// Norm of a 3-vector difference.
pub fn dist3(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    norm3(&sub3(a, b))
}

/// The rotation angle (rad, in `[0, pi]`) between two quaternions, taken as
/// rotations (`q` and `-q` are the same): `2 atan2(|vec(a* b)|, |a . b|)`,
/// in `f64`. Inputs need not be exactly unit.
pub fn rot_angle_between(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    let r = oracle::qmul(&oracle::qconj(a), b);
    let v = norm3(&[r[1], r[2], r[3]]);
    2.0 * v.atan2(r[0].abs())
}

/// `|a|` in `f64`.
pub fn norm3(a: &[f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// `a - b`.
pub fn sub3(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `a + b`.
pub fn add3(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `k a`.
pub fn scale3(a: &[f64; 3], k: f64) -> [f64; 3] {
    [a[0] * k, a[1] * k, a[2] * k]
}

/// `a . b`.
pub fn dot3(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a x b`.
pub fn cross3(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

// ---------------------------------------------------------------------------
// Independent f64 oracle (no dqrrt code)
// ---------------------------------------------------------------------------

/// Plain `f64` formulas written from the conventions in
/// `tests/data/README` (`shared/vectors/README.md`), independent of the crate.
pub mod oracle {
    use super::{add3, cross3, dot3, scale3, sub3};

    /// Hamilton product `[w, x, y, z]`.
    pub fn qmul(a: &[f64; 4], b: &[f64; 4]) -> [f64; 4] {
        [
            a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
        ]
    }

    /// Conjugate.
    pub fn qconj(a: &[f64; 4]) -> [f64; 4] {
        [a[0], -a[1], -a[2], -a[3]]
    }

    /// The unit quaternion of a rotation by `angle` about the unit `axis`.
    pub fn axis_angle(axis: &[f64; 3], angle: f64) -> [f64; 4] {
        let (s, c) = (0.5 * angle).sin_cos();
        [c, axis[0] * s, axis[1] * s, axis[2] * s]
    }

    /// Rodrigues: rotates `v` by `angle` about the unit `axis`.
    pub fn rodrigues(axis: &[f64; 3], angle: f64, v: &[f64; 3]) -> [f64; 3] {
        let (s, c) = angle.sin_cos();
        let kxv = cross3(axis, v);
        let kdv = dot3(axis, v);
        add3(
            &add3(&scale3(v, c), &scale3(&kxv, s)),
            &scale3(axis, kdv * (1.0 - c)),
        )
    }

    /// `q [0, v] q*` for a unit `q`.
    pub fn rotate(q: &[f64; 4], v: &[f64; 3]) -> [f64; 3] {
        let r = qmul(&qmul(q, &[0.0, v[0], v[1], v[2]]), &qconj(q));
        [r[1], r[2], r[3]]
    }

    /// A rigid motion `x -> R x + t` in `f64`.
    #[derive(Clone, Copy, Debug)]
    pub struct Rigid {
        /// Translation.
        pub t: [f64; 3],
        /// Rotation, unit `[w, x, y, z]`.
        pub q: [f64; 4],
    }

    impl Rigid {
        /// `self * o`: `o` first.
        pub fn compose(&self, o: &Rigid) -> Rigid {
            Rigid {
                t: add3(&rotate(&self.q, &o.t), &self.t),
                q: qmul(&self.q, &o.q),
            }
        }

        /// Maps a point.
        pub fn apply(&self, p: &[f64; 3]) -> [f64; 3] {
            add3(&rotate(&self.q, p), &self.t)
        }

        /// The screw motion: rotation by `theta` about the line through `p`
        /// with unit direction `l`, then a slide `d` along it.
        pub fn screw(l: &[f64; 3], p: &[f64; 3], theta: f64, d: f64) -> Rigid {
            let rp = rodrigues(l, theta, p);
            Rigid {
                t: add3(&sub3(p, &rp), &scale3(l, d)),
                q: axis_angle(l, theta),
            }
        }

        /// The 8 numbers of the dual quaternion `q + eps 0.5 [0, t] q`.
        pub fn dq(&self) -> [f64; 8] {
            let d = qmul(&[0.0, self.t[0], self.t[1], self.t[2]], &self.q);
            let q = self.q;
            [
                q[0],
                q[1],
                q[2],
                q[3],
                0.5 * d[0],
                0.5 * d[1],
                0.5 * d[2],
                0.5 * d[3],
            ]
        }
    }
}

// ---------------------------------------------------------------------------
// Strategies (values drawn in f64)
// ---------------------------------------------------------------------------

/// A unit axis: random directions, plus the coordinate axes and a diagonal.
pub fn axis64() -> BoxedStrategy<[f64; 3]> {
    let random = (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0).prop_filter_map(
        "direction too short to normalise",
        |(x, y, z)| {
            let n = (x * x + y * y + z * z).sqrt();
            (n > 0.05).then(|| [x / n, y / n, z / n])
        },
    );
    let s = 1.0 / 3.0f64.sqrt();
    prop_oneof![
        8 => random,
        1 => prop::sample::select(vec![
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
            [s, -s, s],
        ]),
    ]
    .boxed()
}

/// The hard rotation angles (rad): zero, tiny, about pi/2, and at and around pi.
pub const HARD_ANGLES: [f64; 16] = [
    0.0,
    1e-12,
    1e-9,
    1e-7,
    1e-5,
    1e-3,
    0.2,
    FRAC_PI_2,
    2.0,
    PI - 1e-3,
    PI - 1e-5,
    PI - 1e-7,
    PI,
    PI + 1e-7,
    PI + 1e-5,
    PI + 1e-3,
];

/// A full rotation angle in `[0, 2 pi]`: uniform, or one of [`HARD_ANGLES`].
pub fn angle64() -> BoxedStrategy<f64> {
    prop_oneof![
        3 => 0.0f64..(2.0 * PI),
        2 => prop::sample::select(HARD_ANGLES.to_vec()),
    ]
    .boxed()
}

/// A rotation angle strictly inside `[0, pi)` (with margin `1e-3`), so that the
/// constructed motion is the shortest one in either precision: uniform, or
/// one of the small hard angles.
pub fn angle_below_pi64() -> BoxedStrategy<f64> {
    prop_oneof![
        3 => 0.0f64..(PI - 1e-3),
        1 => prop::sample::select(HARD_ANGLES[..10].to_vec()),
    ]
    .boxed()
}

/// A unit quaternion in `f64`, either sign: Shoemake's uniform rotations
/// (written here, not the crate's sampler), axis-angle with a hard angle, or
/// `+-1`.
pub fn quat64() -> BoxedStrategy<[f64; 4]> {
    let shoemake = (0.0f64..1.0, 0.0f64..(2.0 * PI), 0.0f64..(2.0 * PI)).prop_map(|(u, a, b)| {
        let (r1, r2) = ((1.0 - u).sqrt(), u.sqrt());
        [r1 * a.sin(), r1 * a.cos(), r2 * b.sin(), r2 * b.cos()]
    });
    let axis_angle = (axis64(), angle64()).prop_map(|(l, th)| oracle::axis_angle(&l, th));
    prop_oneof![
        6 => shoemake,
        3 => axis_angle,
        1 => prop::sample::select(vec![[1.0, 0.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0]]),
    ]
    .boxed()
}

/// A translation in `f64`: scale 100 (most), tiny (1e-9), huge (1e6), or zero.
pub fn translation64() -> BoxedStrategy<[f64; 3]> {
    let comp = |s: f64| (-s..s, -s..s, -s..s).prop_map(|(x, y, z)| [x, y, z]);
    prop_oneof![
        6 => comp(100.0),
        1 => comp(1e-9),
        1 => comp(1e6),
        1 => Just([0.0, 0.0, 0.0]),
    ]
    .boxed()
}

/// A point to transform (scale 10, or as a translation).
pub fn point64() -> BoxedStrategy<[f64; 3]> {
    prop_oneof![
        3 => (-10.0f64..10.0, -10.0f64..10.0, -10.0f64..10.0).prop_map(|(x, y, z)| [x, y, z]),
        1 => translation64(),
    ]
    .boxed()
}

/// An interpolation parameter in `[0, 1]`, end points included.
pub fn s_param64() -> BoxedStrategy<f64> {
    prop_oneof![
        4 => 0.0f64..=1.0,
        1 => prop::sample::select(vec![0.0, 1e-7, 0.25, 0.5, 0.9, 1.0 - 1e-7, 1.0]),
    ]
    .boxed()
}

/// A screw motion in `f64` (axis `l`, a point `p` on the axis, angle, slide),
/// with the angle below pi (see [`angle_below_pi64`]).
#[derive(Clone, Copy, Debug)]
pub struct ScrewSpec {
    /// Unit axis direction.
    pub l: [f64; 3],
    /// A point on the axis.
    pub p: [f64; 3],
    /// Rotation angle in `[0, pi - 1e-3)`.
    pub theta: f64,
    /// Slide along the axis.
    pub d: f64,
}

impl ScrewSpec {
    /// The motion, exactly in `f64` arithmetic.
    pub fn rigid(&self) -> oracle::Rigid {
        oracle::Rigid::screw(&self.l, &self.p, self.theta, self.d)
    }

    /// The motion after the fraction `s` of the screw.
    pub fn at(&self, s: f64) -> oracle::Rigid {
        oracle::Rigid::screw(&self.l, &self.p, s * self.theta, s * self.d)
    }
}

/// A screw motion, see [`ScrewSpec`].
pub fn screw64() -> BoxedStrategy<ScrewSpec> {
    let slide = prop_oneof![3 => -50.0f64..50.0, 1 => Just(0.0), 1 => -1e-6f64..1e-6];
    let point = prop_oneof![
        3 => (-50.0f64..50.0, -50.0f64..50.0, -50.0f64..50.0).prop_map(|(x, y, z)| [x, y, z]),
        1 => Just([0.0, 0.0, 0.0]),
    ];
    (axis64(), point, angle_below_pi64(), slide)
        .prop_map(|(l, p, theta, d)| ScrewSpec { l, p, theta, d })
        .boxed()
}

// ---------------------------------------------------------------------------
// Strategies in the precision under test
// ---------------------------------------------------------------------------

/// A unit quaternion in precision `R` (drawn in `f64`, rounded, normalised
/// in `R`), either sign.
pub fn quat<R: Real>() -> BoxedStrategy<Quat<R>> {
    quat64()
        .prop_map(|q| q4::<R>(q).try_normalize().unwrap_or(Quat::IDENTITY))
        .boxed()
}

/// A translation in precision `R`, see [`translation64`].
pub fn translation<R: Real>() -> BoxedStrategy<Vec3<R>> {
    translation64().prop_map(v3::<R>).boxed()
}

/// A point in precision `R`, see [`point64`].
pub fn point<R: Real>() -> BoxedStrategy<Vec3<R>> {
    point64().prop_map(v3::<R>).boxed()
}

/// An interpolation parameter in precision `R`.
pub fn s_param<R: Real>() -> BoxedStrategy<R> {
    s_param64().prop_map(R::from_f64).boxed()
}

/// A pose in precision `R`.
pub fn pose<R: Real>() -> BoxedStrategy<Pose<R>> {
    (translation::<R>(), quat::<R>())
        .prop_map(|(t, q)| Pose {
            translation: t,
            rotation: q,
        })
        .boxed()
}

/// A unit dual quaternion in precision `R`, on either sheet of the double
/// cover.
pub fn unit_dq<R: Real>() -> BoxedStrategy<UnitDualQuat<R>> {
    (pose::<R>(), any::<bool>())
        .prop_map(|(p, neg)| {
            let d = p.to_dual_quat();
            if neg { d.negated() } else { d }
        })
        .boxed()
}

/// How the second pose of a pair relates to the first.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PairKind {
    /// Independent poses.
    Random,
    /// `b = a * motion` for a screw motion with any angle (incl. pi, pi+-).
    Screw,
    /// Same rotation bits, different translation.
    PureTranslation,
    /// Same translation bits, different rotation.
    PureRotation,
    /// `b` is `a` on the other sheet (`-a`).
    DoubleCover,
    /// `b == a`.
    Same,
}

/// A pair of poses (as unit dual quaternions in precision `R`) built to hit
/// the hard places, and how it was made.
pub fn dq_pair<R: Real>() -> BoxedStrategy<(UnitDualQuat<R>, UnitDualQuat<R>, PairKind)> {
    let random = (unit_dq::<R>(), unit_dq::<R>()).prop_map(|(a, b)| (a, b, PairKind::Random));
    let screw = (
        unit_dq::<R>(),
        axis64(),
        angle64(),
        point64(),
        -50.0f64..50.0,
        any::<bool>(),
    )
        .prop_map(|(a, l, th, p, d, neg)| {
            let m = oracle::Rigid::screw(&l, &p, th, d);
            let m = UnitDualQuat::<R>::from_parts(v3(m.t), q4(m.q));
            let b = a * m;
            (a, if neg { b.negated() } else { b }, PairKind::Screw)
        });
    let pure_t = (pose::<R>(), translation::<R>()).prop_map(|(pa, tb)| {
        let pb = Pose {
            translation: tb,
            rotation: pa.rotation,
        };
        (
            pa.to_dual_quat(),
            pb.to_dual_quat(),
            PairKind::PureTranslation,
        )
    });
    let pure_r = (pose::<R>(), quat::<R>()).prop_map(|(pa, qb)| {
        let pb = Pose {
            translation: pa.translation,
            rotation: qb,
        };
        (pa.to_dual_quat(), pb.to_dual_quat(), PairKind::PureRotation)
    });
    let cover = unit_dq::<R>().prop_map(|a| (a, a.negated(), PairKind::DoubleCover));
    let same = unit_dq::<R>().prop_map(|a| (a, a, PairKind::Same));
    prop_oneof![
        3 => random,
        4 => screw,
        2 => pure_t,
        2 => pure_r,
        1 => cover,
        1 => same,
    ]
    .boxed()
}

/// The size of the translations of a pair, for relative tolerances.
pub fn scale_of<R: Real>(ds: &[UnitDualQuat<R>]) -> f64 {
    ds.iter().map(|d| norm3(&v64(d.translation()))).sum()
}
