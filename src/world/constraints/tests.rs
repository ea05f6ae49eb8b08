//! Tests of the constrained world against slow oracles: fine sampling of
//! the edges' actual poses (`Edge::at`) with the margins computed from the
//! angles directly.

use super::*;
use crate::math::dual_quat::Pose;
use crate::space::{Bounds, Steering};
use crate::world::SphereWorld;

const STEERINGS: [Steering; 2] = [Steering::Screw, Steering::Decoupled];

fn limits<R: Real>() -> Limits<R> {
    let b = Bounds {
        min: Vec3::new(
            R::from_f64(-100.0),
            R::from_f64(-300.0),
            R::from_f64(-100.0),
        ),
        max: Vec3::new(R::from_f64(100.0), R::from_f64(100.0), R::from_f64(100.0)),
    };
    Limits::new(b, R::from_f64(0.5))
}

fn v<R: Real>(x: f64, y: f64, z: f64) -> Vec3<R> {
    Vec3::new(R::from_f64(x), R::from_f64(y), R::from_f64(z))
}

fn query<'p, R>(steering: Steering, a: &'p Pose<R>, b: &'p Pose<R>) -> EdgeQuery<'p, R> {
    EdgeQuery {
        steering,
        from: a,
        to: b,
        from_checked: true,
        scope: Scope::Anywhere,
    }
}

/// The smallest margin of every constraint over `n + 1` evenly spaced poses
/// of the edge, in f64 (the edge rebuilt from the f64 images of the poses).
fn sampled_worst<R: Real>(
    c: &Constraints<'_, f64>,
    steering: Steering,
    a: &Pose<R>,
    b: &Pose<R>,
    n: u32,
) -> f64 {
    let to64 = |p: &Pose<R>| Pose {
        translation: Vec3::new(
            p.translation.x.to_f64(),
            p.translation.y.to_f64(),
            p.translation.z.to_f64(),
        ),
        rotation: Quat::new(
            p.rotation.w.to_f64(),
            p.rotation.x.to_f64(),
            p.rotation.y.to_f64(),
            p.rotation.z.to_f64(),
        ),
    };
    let w = ConstrainedWorld::new(SphereWorld::new(&[]), *c);
    w.edge_margins(steering, &to64(a), &to64(b), n).worst()
}

/// The f32 or f64 image of the f64 constraints.
struct Cast<R> {
    keep_in: [KeepIn<R>; 2],
    keep_out: [KeepOutCone<R>; 2],
    approach: Option<Approach<R>>,
}

fn cast<R: Real>(c: &Constraints<'_, f64>) -> Cast<R> {
    let cv = |x: Vec3<f64>| v::<R>(x.x, x.y, x.z);
    let r = R::from_f64;
    let ki = |k: &KeepIn<f64>| KeepIn {
        body_axis: cv(k.body_axis),
        target: cv(k.target),
        half_angle: r(k.half_angle),
    };
    let ko = |k: &KeepOutCone<f64>| KeepOutCone {
        body_axis: cv(k.body_axis),
        direction: cv(k.direction),
        half_angle: r(k.half_angle),
    };
    let dummy_in = KeepIn {
        body_axis: v(1.0, 0.0, 0.0),
        target: v(0.0, 0.0, 0.0),
        half_angle: r(1.0),
    };
    let dummy_out = KeepOutCone {
        body_axis: v(1.0, 0.0, 0.0),
        direction: v(1.0, 0.0, 0.0),
        half_angle: r(1.0),
    };
    let mut keep_in = [dummy_in; 2];
    for (s, k) in keep_in.iter_mut().zip(c.keep_in) {
        *s = ki(k);
    }
    let mut keep_out = [dummy_out; 2];
    for (s, k) in keep_out.iter_mut().zip(c.keep_out) {
        *s = ko(k);
    }
    Cast {
        keep_in,
        keep_out,
        approach: c.approach.map(|a| Approach {
            port: cv(a.port),
            axis: cv(a.axis),
            half_angle: r(a.half_angle),
            radius: r(a.radius),
            body_point: cv(a.body_point),
            alignment: a.alignment.map(|al| Alignment {
                body_axis: cv(al.body_axis),
                half_angle: r(al.half_angle),
            }),
        }),
    }
}

fn random_unit(rng: &mut Rng) -> Vec3<f64> {
    rng.rotation::<f64>().rotate(v(1.0, 0.0, 0.0))
}

/// Both steerings turn the attitude along the shortest SLERP at a constant
/// rate: what the closed forms assume.
#[test]
fn edge_rotation_is_slerp_for_both_steerings() {
    let mut rng = Rng::new(21);
    for _ in 0..500 {
        let a = Pose {
            translation: rng.point_in_box(v(-50.0, -50.0, -50.0), v(50.0, 50.0, 50.0)),
            rotation: rng.rotation::<f64>(),
        };
        let b = Pose {
            translation: rng.point_in_box(v(-50.0, -50.0, -50.0), v(50.0, 50.0, 50.0)),
            rotation: rng.rotation::<f64>(),
        };
        for steering in STEERINGS {
            let e = Edge::new(steering, &a, &b);
            for i in 0..=10 {
                let s = f64::from(i) / 10.0;
                let q = e.at(s).rotation;
                let r = a.rotation.slerp(b.rotation, s);
                assert!(q.dot(r).abs() > 1.0 - 1e-12, "{steering:?} s={s}");
            }
        }
    }
}

/// Random keep-out and alignment-like cones on random edges, many of them
/// grazing the cone: an accepted edge never has a sampled pose inside a
/// cone beyond rounding (f64 and f32), and an edge that clears the cones by
/// 1e-3 rad everywhere is accepted.
fn keep_out_cones_agree_with_fine_sampling<R: Real>(tol: f64) {
    let mut rng = Rng::new(31);
    let (mut accepted, mut refused_clear) = (0, 0);
    for k in 0..1500 {
        let a = Pose {
            translation: v::<f64>(0.0, 0.0, 0.0),
            rotation: rng.rotation::<f64>(),
        };
        let turn = if k % 3 == 0 { 0.02 } else { 2.5 };
        let b = Pose {
            translation: v(1.0, 0.0, 0.0),
            rotation: a.rotation
                * Quat::exp_pure(random_unit(&mut rng).scale(turn * rng.unit::<f64>())),
        };
        let body_axis = random_unit(&mut rng);
        // a direction at the middle pose's axis, tilted by about the half-angle
        let mid = a
            .rotation
            .slerp(b.rotation, rng.unit::<f64>())
            .rotate(body_axis);
        let half = rng.uniform(0.1, 1.2);
        let tilt = half + rng.uniform(-0.05, 0.05);
        let perp = perpendicular(mid);
        let direction = Quat::from_axis_angle(perp, tilt).rotate(mid);
        let cones = [KeepOutCone {
            body_axis,
            direction,
            half_angle: half,
        }];
        let c64 = Constraints {
            approach: None,
            keep_in: &[],
            keep_out: &cones,
        };
        let cr = cast::<R>(&c64);
        let c = Constraints {
            approach: None,
            keep_in: &[],
            keep_out: &cr.keep_out[..1],
        };
        let w = ConstrainedWorld::new(SphereWorld::new(&[]), c);
        let cast_pose = |p: &Pose<f64>| Pose {
            translation: v::<R>(p.translation.x, p.translation.y, p.translation.z),
            rotation: Quat::new(
                R::from_f64(p.rotation.w),
                R::from_f64(p.rotation.x),
                R::from_f64(p.rotation.y),
                R::from_f64(p.rotation.z),
            ),
        };
        let (ar, br) = (cast_pose(&a), cast_pose(&b));
        for steering in STEERINGS {
            let ok = w.edge_ok(&query(steering, &ar, &br));
            let worst = sampled_worst(&c64, steering, &ar, &br, 4000);
            if ok {
                accepted += 1;
                assert!(
                    worst > -tol,
                    "k={k} {steering:?}: accepted, sampled {worst}"
                );
            } else if worst > 1e-3 {
                refused_clear += 1;
            }
        }
    }
    assert!(accepted > 300, "{accepted}");
    assert!(refused_clear == 0, "{refused_clear} clear edges refused");
}

#[test]
fn keep_out_cones_agree_with_fine_sampling_f64() {
    keep_out_cones_agree_with_fine_sampling::<f64>(1e-9);
}

#[test]
fn keep_out_cones_agree_with_fine_sampling_f32() {
    // the f32 poses are the f64 ones rounded; the sampled margins are of
    // those rounded poses, so only the sampling error remains
    keep_out_cones_agree_with_fine_sampling::<f32>(1e-6);
}

/// The docking scene of the module's tests: port on the target's -y face,
/// axis -y, corridor 15 deg within 60 m, alignment 5 deg, camera keep-in on
/// the target's centre 20 deg, star tracker (body +z) kept 30 deg from a Sun
/// on +x.
pub(crate) fn docking() -> (Approach<f64>, [KeepIn<f64>; 1], [KeepOutCone<f64>; 1]) {
    (
        Approach {
            port: v(0.0, -5.0, 0.0),
            axis: v(0.0, -1.0, 0.0),
            half_angle: 15f64.to_radians(),
            radius: 60.0,
            body_point: v(0.0, 1.0, 0.0),
            alignment: Some(Alignment {
                body_axis: v(0.0, 1.0, 0.0),
                half_angle: 5f64.to_radians(),
            }),
        },
        [KeepIn {
            body_axis: v(0.0, 1.0, 0.0),
            target: v(0.0, 0.0, 0.0),
            half_angle: 20f64.to_radians(),
        }],
        [KeepOutCone {
            body_axis: v(0.0, 0.0, 1.0),
            direction: v(1.0, 0.0, 0.0),
            half_angle: 30f64.to_radians(),
        }],
    )
}

/// A pose near the corridor: docking point at `w` from the port (roughly
/// along the axis), attitude aligned with a small random tilt.
fn near_corridor(rng: &mut Rng, a: &Approach<f64>) -> Pose<f64> {
    let dist = rng.uniform(0.5, 80.0);
    let dir = super::guide::in_cone(rng, a.axis, 0.35);
    let tilt = Quat::exp_pure(random_unit(rng).scale(rng.uniform(0.0, 0.08)));
    let q = tilt * Quat::from_axis_angle(v(0.0, 1.0, 0.0), rng.uniform(-3.0, 3.0));
    Pose {
        translation: a.port + dir.scale(dist) - q.rotate(a.body_point),
        rotation: q,
    }
}

/// Corridor, alignment and keep-in (the translation-dependent checks): an
/// accepted edge has no sampled pose that breaks one (f64 and f32), and
/// most edges clear by a good margin are accepted.
fn translation_checks_agree_with_fine_sampling<R: Real>(tol: f64) {
    let (approach, keep_in, _) = docking();
    let c64 = Constraints {
        approach: Some(approach),
        keep_in: &keep_in,
        keep_out: &[],
    };
    let cr = cast::<R>(&c64);
    let c = Constraints {
        approach: cr.approach,
        keep_in: &cr.keep_in[..1],
        keep_out: &[],
    };
    let w = ConstrainedWorld::new(SphereWorld::new(&[]), c);
    let mut rng = Rng::new(41);
    let (mut accepted, mut clear, mut clear_accepted) = (0, 0, 0);
    for k in 0..800 {
        let a = near_corridor(&mut rng, &approach);
        let b = if k % 2 == 0 {
            near_corridor(&mut rng, &approach)
        } else {
            // a short hop from a
            Pose {
                translation: a.translation + random_unit(&mut rng).scale(rng.uniform(0.0, 6.0)),
                rotation: a.rotation * Quat::exp_pure(random_unit(&mut rng).scale(0.05)),
            }
        };
        let cp = |p: &Pose<f64>| Pose {
            translation: v::<R>(p.translation.x, p.translation.y, p.translation.z),
            rotation: Quat::new(
                R::from_f64(p.rotation.w),
                R::from_f64(p.rotation.x),
                R::from_f64(p.rotation.y),
                R::from_f64(p.rotation.z),
            ),
        };
        let (ar, br) = (cp(&a), cp(&b));
        for steering in STEERINGS {
            let ok = w.edge_ok(&query(steering, &ar, &br));
            let worst = sampled_worst(&c64, steering, &ar, &br, 3000);
            if ok {
                accepted += 1;
                assert!(
                    worst > -tol,
                    "k={k} {steering:?}: accepted, sampled {worst}"
                );
            }
            if worst > 0.02 {
                clear += 1;
                clear_accepted += usize::from(ok);
            }
        }
    }
    assert!(accepted > 200, "{accepted}");
    assert!(
        clear_accepted * 10 >= clear * 9,
        "{clear_accepted} of {clear}"
    );
}

#[test]
fn translation_checks_agree_with_fine_sampling_f64() {
    translation_checks_agree_with_fine_sampling::<f64>(1e-9);
}

#[test]
fn translation_checks_agree_with_fine_sampling_f32() {
    translation_checks_agree_with_fine_sampling::<f32>(1e-5);
}

/// The clearance is a lower bound: every pose within it (random
/// perturbations inside the box it gives) is valid.
#[test]
fn clearance_is_a_lower_bound() {
    let (approach, keep_in, keep_out) = docking();
    let c = Constraints {
        approach: Some(approach),
        keep_in: &keep_in,
        keep_out: &keep_out,
    };
    let w = ConstrainedWorld::new(SphereWorld::new(&[]), c);
    let mut rng = Rng::new(51);
    let mut tested = 0;
    for _ in 0..3000 {
        let p = near_corridor(&mut rng, &approach);
        let cl = w.constraint_clearance(&p);
        if !(cl.translation > 0.0 && cl.rotation > 0.0) {
            continue;
        }
        assert!(w.violated(&p).is_none());
        tested += 1;
        for _ in 0..10 {
            let dt = cl.translation.min(1e3) * 0.999 * rng.unit::<f64>();
            let dr = cl.rotation.min(3.0) * 0.999 * rng.unit::<f64>();
            let q = Pose {
                translation: p.translation + random_unit(&mut rng).scale(dt),
                rotation: p.rotation * Quat::from_axis_angle(random_unit(&mut rng), dr),
            };
            assert!(w.violated(&q).is_none(), "{p:?} {cl:?} {q:?}");
        }
    }
    assert!(tested > 300, "{tested}");
}

/// Bad numbers are refused with the constraint's own error.
#[test]
fn invalid_constraints_are_named() {
    let (approach, keep_in, keep_out) = docking();
    let world = |c| ConstrainedWorld::new(SphereWorld::new(&[]), c).validate(&limits());
    let ok = Constraints {
        approach: Some(approach),
        keep_in: &keep_in,
        keep_out: &keep_out,
    };
    assert_eq!(world(ok), Ok(()));
    let with = |f: &dyn Fn(&mut Approach<f64>)| {
        let mut a = approach;
        f(&mut a);
        world(Constraints {
            approach: Some(a),
            ..ok
        })
    };
    use ConfigError as E;
    assert_eq!(
        with(&|a| a.axis = v(0.0, 0.0, 0.0)),
        Err(E::ApproachInvalid)
    );
    assert_eq!(with(&|a| a.port.x = f64::NAN), Err(E::ApproachInvalid));
    assert_eq!(
        with(&|a| a.body_point.y = f64::INFINITY),
        Err(E::ApproachInvalid)
    );
    assert_eq!(with(&|a| a.half_angle = 0.0), Err(E::ApproachInvalid));
    assert_eq!(
        with(&|a| a.half_angle = core::f64::consts::PI),
        Err(E::ApproachInvalid)
    );
    assert_eq!(with(&|a| a.radius = 0.0), Err(E::ApproachInvalid));
    assert_eq!(with(&|a| a.radius = f64::INFINITY), Err(E::ApproachInvalid));
    let al = |f: &dyn Fn(&mut Alignment<f64>)| {
        with(&|a| {
            if let Some(x) = a.alignment.as_mut() {
                f(x)
            }
        })
    };
    assert_eq!(
        al(&|x| x.body_axis = v(0.0, f64::NAN, 0.0)),
        Err(E::AlignmentInvalid)
    );
    assert_eq!(al(&|x| x.half_angle = -0.1), Err(E::AlignmentInvalid));
    let mut ki = keep_in;
    ki[0].target.z = f64::NAN;
    assert_eq!(
        world(Constraints { keep_in: &ki, ..ok }),
        Err(E::KeepInInvalid)
    );
    let mut ki = keep_in;
    ki[0].half_angle = 4.0;
    assert_eq!(
        world(Constraints { keep_in: &ki, ..ok }),
        Err(E::KeepInInvalid)
    );
    let many = [keep_in[0]; MAX_CONES + 1];
    assert_eq!(
        world(Constraints {
            keep_in: &many,
            ..ok
        }),
        Err(E::KeepInInvalid)
    );
    let mut ko = keep_out;
    ko[0].direction = v(0.0, 0.0, 0.0);
    assert_eq!(
        world(Constraints {
            keep_out: &ko,
            ..ok
        }),
        Err(E::KeepOutConeInvalid)
    );
    let mut ko = keep_out;
    ko[0].half_angle = f64::NAN;
    assert_eq!(
        world(Constraints {
            keep_out: &ko,
            ..ok
        }),
        Err(E::KeepOutConeInvalid)
    );
    let many = [keep_out[0]; MAX_CONES + 1];
    assert_eq!(
        world(Constraints {
            keep_out: &many,
            ..ok
        }),
        Err(E::KeepOutConeInvalid)
    );
    // non-unit axes are normalised, not refused
    let mut ko = keep_out;
    ko[0].direction = v(7.0, 0.0, 0.0);
    assert_eq!(
        world(Constraints {
            keep_out: &ko,
            ..ok
        }),
        Ok(())
    );
}

/// The guided samples lie in the corridor and satisfy the rotation
/// constraints most of the time, and a world without constraints draws
/// nothing.
#[test]
fn guided_samples_find_the_corridor() {
    let (approach, keep_in, keep_out) = docking();
    let c = Constraints {
        approach: Some(approach),
        keep_in: &keep_in,
        keep_out: &keep_out,
    };
    let w = ConstrainedWorld::new(SphereWorld::new(&[]), c);
    let lim = limits::<f64>();
    let mut rng = Rng::new(61);
    let (mut inside, mut valid) = (0, 0);
    let n = 4000;
    for _ in 0..n {
        let mut s = Pose {
            translation: rng.point_in_box(lim.bounds.min, lim.bounds.max),
            rotation: rng.rotation(),
        };
        w.guide(&lim, &mut rng, &mut s);
        let (dock, _) = w.dock(&approach, &s);
        if dock.norm() <= approach.radius {
            inside += 1;
        }
        valid += usize::from(w.violated(&s).is_none());
    }
    assert!(inside as f64 > 0.2 * f64::from(n), "{inside}");
    assert!(valid as f64 > 0.2 * f64::from(n), "{valid}");
    let empty = ConstrainedWorld::new(SphereWorld::<f64>::new(&[]), Constraints::default());
    let (mut a, b) = (Rng::new(5), Rng::new(5));
    let mut s = Pose::default();
    empty.guide(&lim, &mut a, &mut s);
    assert_eq!(s, Pose::default());
    let (mut a2, mut b2) = (a, b);
    assert_eq!(a2.unit::<f64>().to_bits(), b2.unit::<f64>().to_bits());
}

/// An edge whose translation passes through (or next to) a keep-in target
/// has no lower bound of `|target - t|`: it is refused, never checked
/// coarsely; the same edge moved off the target is accepted.
#[test]
fn an_edge_through_a_keep_in_target_is_refused() {
    let keep_in = [KeepIn {
        body_axis: v(1.0, 0.0, 0.0),
        target: v(0.0, 0.0, 0.0),
        half_angle: 3.0,
    }];
    let c = Constraints {
        approach: None,
        keep_in: &keep_in,
        keep_out: &[],
    };
    let w = ConstrainedWorld::new(SphereWorld::new(&[]), c);
    let lim = limits::<f64>();
    let a = Pose {
        translation: v(-5.0, 0.0, 0.0),
        rotation: Quat::IDENTITY,
    };
    // turned round at the far end, so that both ends see the target
    let b = Pose {
        translation: v(5.0, 0.0, 0.0),
        rotation: Quat::from_axis_angle(v(0.0, 0.0, 1.0), core::f64::consts::PI),
    };
    assert!(w.is_valid(&a) && w.is_valid(&b));
    assert!(!w.edge_free(&lim, &query(Steering::Decoupled, &a, &b)));
    let off = v(0.0, 50.0, 0.0);
    let (a2, b2) = (
        Pose {
            translation: a.translation + off,
            ..a
        },
        Pose {
            translation: b.translation + off,
            ..a
        },
    );
    assert!(w.edge_free(&lim, &query(Steering::Decoupled, &a2, &b2)));
}

/// A chaser exactly at a keep-in target cannot see it: the pose is not
/// valid (no direction, so no angle to call satisfied).
#[test]
fn a_pose_at_the_keep_in_target_is_invalid() {
    let keep_in = [KeepIn {
        body_axis: v(1.0, 0.0, 0.0),
        target: v(1.0, 2.0, 3.0),
        half_angle: 0.5,
    }];
    let c = Constraints {
        approach: None,
        keep_in: &keep_in,
        keep_out: &[],
    };
    let w = ConstrainedWorld::new(SphereWorld::new(&[]), c);
    let at = Pose {
        translation: v(1.0, 2.0, 3.0),
        rotation: Quat::IDENTITY,
    };
    assert_eq!(w.violated(&at), Some(Constraint::KeepIn(0)));
    assert!(!w.is_valid(&at) && !w.pose_ok(&at));
    let near = Pose {
        translation: v(0.0, 2.0, 3.0),
        ..at
    };
    assert!(w.is_valid(&near) && w.pose_ok(&near));
}
