//! Pose math on arbitrary floats. Every public function is called on the
//! raw numbers (NaN, infinities, subnormals, huge values): none may panic.
//! When the inputs are finite and of a plausible size (translations at most
//! 1e6 m, quaternion components in [1e-15, 1e15] after normalising), the
//! outputs must be finite with unit rotations, the constructors must not
//! refuse, and the screw and decoupled paths must start and end at their
//! poses.
#![no_main]

use dqrrt::{DecoupledPath, DualQuat, Metric, Pose, Quat, Real, ScrewPath, UnitDualQuat, Vec3};
use dqrrt_fuzz::bytes::Bytes;
use libfuzzer_sys::fuzz_target;

fn v<R: Real>(a: [f64; 3]) -> Vec3<R> {
    Vec3::new(R::from_f64(a[0]), R::from_f64(a[1]), R::from_f64(a[2]))
}

fn q<R: Real>(a: [f64; 4]) -> Quat<R> {
    Quat::new(
        R::from_f64(a[0]),
        R::from_f64(a[1]),
        R::from_f64(a[2]),
        R::from_f64(a[3]),
    )
}

fn eps<R: Real>() -> f64 {
    R::EPSILON.to_f64()
}

fn assert_unit<R: Real>(x: Quat<R>, what: &str) {
    let n = x.norm().to_f64();
    assert!(
        x.is_finite() && (n - 1.0).abs() <= 64.0 * eps::<R>(),
        "{what}: not unit ({x:?}, norm {n})"
    );
}

fn plausible_quat(a: [f64; 4]) -> bool {
    let m = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    a.iter().all(|x| x.is_finite()) && (1e-15..=1e15).contains(&m)
}

fn plausible_t(a: [f64; 3]) -> bool {
    a.iter().all(|x| x.is_finite() && x.abs() <= 1e6)
}

/// Distance of two poses as rigid motions, in f64: translation gap and
/// full rotation angle.
fn gap<R: Real>(a: &Pose<R>, b: &Pose<R>) -> (f64, f64) {
    let d = (a.translation - b.translation).norm().to_f64();
    (d, a.rotation.angle_to(b.rotation).to_f64())
}

/// Raw calls: everything public, on whatever came in. Only "no panic".
fn raw<R: Real>(t1: Vec3<R>, q1: Quat<R>, t2: Vec3<R>, q2: Quat<R>, s: R, d8: [f64; 8]) {
    let _ = q1.try_normalize();
    let _ = (
        q1 * q2,
        q1.conjugate(),
        q1.rotate(t1),
        q1.half_angle_to(q2),
        q1.angle_to(q2),
        q1.angle(),
    );
    let _ = (
        q1.log_shortest(),
        Quat::exp_pure(t1),
        q1.slerp(q2, s),
        Quat::from_axis_angle(t1, s),
    );
    let _ = (
        t1.cross(t2),
        t1.dot(t2),
        t1.norm(),
        t1.try_normalize(),
        t1.lerp(t2, s),
        t1.axis(7),
    );
    let _ = Pose::try_new(t1, q1);
    let (a, b) = (
        Pose {
            translation: t1,
            rotation: q1,
        },
        Pose {
            translation: t2,
            rotation: q2,
        },
    );
    let (da, db) = (a.to_dual_quat(), b.to_dual_quat());
    let _ = (
        da.log(),
        da.powf(s),
        da.sclerp(db, s),
        da.screw(s),
        da.transform_point(t2),
        da * db,
    );
    let _ = (
        da.translation(),
        da.to_pose(),
        da.inverse(),
        da.renormalize(),
        da.try_renormalize(),
    );
    let _ = UnitDualQuat::exp(DualQuat {
        real: Quat::pure(t1),
        dual: Quat::pure(t2),
    });
    let _ = UnitDualQuat::try_from_dual_quat(DualQuat::from_array(d8.map(R::from_f64)));
    let sp = ScrewPath::new(da, db);
    let _ = (sp.at(s), sp.translation_length(), sp.angle(), sp.log());
    let dp = DecoupledPath::new(a, b);
    let _ = (dp.at(s), dp.translation_length(), dp.angle());
    let m = Metric::new(s, s);
    let _ = (
        m.distance(&a, &b),
        m.translation_term(&a, &b),
        m.rotation_term(&a, &b),
    );
}

fn run<R: Real>(b: &mut Bytes<'_>) {
    let (t1, q1, t2, q2) = (
        b.floats::<3>(),
        b.floats::<4>(),
        b.floats::<3>(),
        b.floats::<4>(),
    );
    let s64 = b.f64();
    let d8 = b.floats::<8>();
    let s = R::from_f64(s64);
    raw::<R>(v(t1), q(q1), v(t2), q(q2), s, d8);

    // finite and plausible: the documented guarantees
    if !(plausible_quat(q1) && plausible_quat(q2) && plausible_t(t1) && plausible_t(t2)) {
        return;
    }
    let (Some(n1), Some(n2)) = (q::<R>(q1).try_normalize(), q::<R>(q2).try_normalize()) else {
        // in f32 a component of 1e-15 squares to 0; below that f32 refuses too
        assert!(
            R::EPSILON.to_f64() > 1e-10,
            "f64 try_normalize refused a plausible quaternion"
        );
        return;
    };
    assert_unit(n1, "try_normalize");
    let a = Pose::try_new(v::<R>(t1), q::<R>(q1))
        .expect("Pose::try_new refused finite plausible input");
    let b = Pose::try_new(v::<R>(t2), n2).expect("Pose::try_new refused finite plausible input");
    assert_unit(a.rotation, "Pose::try_new");
    assert_unit(n1.slerp(n2, R::HALF), "slerp");
    let h = n1.half_angle_to(n2).to_f64();
    assert!(
        (0.0..=core::f64::consts::FRAC_PI_2 + 1e-6).contains(&h),
        "half angle {h}"
    );
    let scale = 1.0 + a.translation.norm().to_f64() + b.translation.norm().to_f64();
    let tol_t = 1e3 * eps::<R>() * scale;
    // unit dual quaternions: unit real part, dual orthogonal to it
    let (da, db) = (a.to_dual_quat(), b.to_dual_quat());
    assert_unit(da.rotation(), "to_dual_quat");
    let ortho = da.rotation().dot(da.dual()).to_f64().abs();
    assert!(ortho <= 16.0 * eps::<R>() * scale, "real . dual = {ortho}");
    let back = da.to_pose();
    assert!(
        gap(&back, &a).0 <= tol_t,
        "to_dual_quat/to_pose moved the translation"
    );
    // log / exp round trip
    let l = da.log();
    assert!(l.is_finite(), "log not finite: {l:?}");
    let e = UnitDualQuat::exp(l);
    assert_unit(e.rotation(), "exp(log)");
    let (dt, dr) = gap(&e.to_pose(), &a);
    assert!(
        dt <= tol_t && dr <= 1e3 * eps::<R>(),
        "exp(log(a)) != a: {dt} m, {dr} rad"
    );
    // paths: finite, unit, from a to b
    let sp = ScrewPath::new(da, db);
    let dp = DecoupledPath::new(a, b);
    let s_mid = if s64.is_finite() {
        s64.clamp(0.0, 1.0)
    } else {
        0.5
    };
    for (k, s) in [0.0, 1.0, s_mid].into_iter().enumerate() {
        let x = sp.at(R::from_f64(s));
        assert_unit(x.rotation(), "ScrewPath::at");
        assert!(x.to_pose().is_finite(), "ScrewPath::at not finite at {s}");
        let y = dp.at(R::from_f64(s));
        assert_unit(y.rotation, "DecoupledPath::at");
        assert!(y.is_finite(), "DecoupledPath::at not finite at {s}");
        if k < 2 {
            let want = if k == 0 { &a } else { &b };
            let (st, sr) = gap(&x.to_pose(), want);
            let (dt, dr) = gap(&y, want);
            let tol_r = 1e3 * eps::<R>();
            assert!(
                st <= tol_t * 10.0 && sr <= tol_r,
                "screw path end {k}: {st} m, {sr} rad off"
            );
            assert!(
                dt <= tol_t && dr <= tol_r,
                "decoupled path end {k}: {dt} m, {dr} rad off"
            );
        }
    }
    let len = sp.translation_length().to_f64();
    let chord = (a.translation - b.translation).norm().to_f64();
    assert!(len.is_finite() && len >= 0.0, "helix length {len}");
    assert!(
        len + tol_t >= chord,
        "helix {len} shorter than its chord {chord}"
    );
    assert!(
        len <= core::f64::consts::FRAC_PI_2 * chord + tol_t * 10.0,
        "helix {len} > pi/2 chord {chord}"
    );
    let ang = sp.angle().to_f64();
    assert!(
        (0.0..=core::f64::consts::PI + 1e-6).contains(&ang),
        "screw angle {ang}"
    );
    let m = Metric::new(R::ONE, R::from_f64(10.0));
    let (d1, d2) = (m.distance(&a, &b), m.distance(&b, &a));
    assert!(
        d1.is_finite() && d1 >= R::ZERO && d1.to_bits_u64() == d2.to_bits_u64(),
        "metric not symmetric"
    );
    if let Some(sc) = da.screw(R::from_f64(1e-3)) {
        let n = sc.axis.norm().to_f64();
        assert!((n - 1.0).abs() <= 64.0 * eps::<R>(), "screw axis norm {n}");
    }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes::new(data);
    if b.u8() & 1 == 0 {
        run::<f64>(&mut b)
    } else {
        run::<f32>(&mut b)
    }
});
