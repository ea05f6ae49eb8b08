//! The budget of the body check: what one body-sphere test costs, measured
//! on fixed poses where the number of tests is known by construction
//! (docs/embedded.md, "Bodies").
//!
//! A pose check of [`BodyWorld`] tests every body sphere against every zone
//! it looks at and stops at the first test that fails. Every pose here is
//! valid for the whole 7-sphere chaser among all 30 keep-out spheres of the
//! default scene and the four ellipsoids below (chosen so, by rejection),
//! hence for every part of that body too: no check stops early, and
//! [`World::is_valid`] (which looks at every zone) makes exactly `poses x
//! max(body spheres, 1) x zones` tests. The counts are this module's own
//! arithmetic, not the library's: nothing in the library counts.
//!
//! Each [`Case`] runs between the caller's [`Probe`] markers (the firmware's
//! instruction-count window, or a callgrind toggle on the host), so the
//! window's instructions divided by [`Run::tests`] are instructions per
//! test. Cases that differ only in the body or the zone count separate the
//! per-test cost from the per-body-sphere and per-pose costs.

use crate::{Probe, body_spheres, keep_out};
use dqrrt::{
    BodyWorld, Edge, Ellipsoid, Pose, Quat, Real, Rng, Sphere, SphereWorld, Steering, Vec3, World,
};

/// Poses per case.
pub const POSES: usize = 64;

/// Interpolated poses per edge in [`Case::Interpolate`].
pub const SAMPLES_PER_EDGE: u32 = 16;

/// Times each case walks its poses inside the window (more work per
/// window, the same per-test figure).
pub const PASSES: u32 = 4;

/// What a case measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Case {
    /// The point chaser's own check (`SphereWorld::is_valid`) against the
    /// first `zones` keep-out spheres: one point-sphere test per zone.
    Point {
        /// Keep-out spheres looked at (the first ones of the scene).
        zones: usize,
    },
    /// `BodyWorld::is_valid` with the first `spheres` body spheres (0: the
    /// point, which the world tests as one sphere of radius 0) against the
    /// first `zones` keep-out spheres.
    Body {
        /// Body spheres (of the 7).
        spheres: usize,
        /// Keep-out spheres.
        zones: usize,
    },
    /// `BodyWorld::is_valid` of the 7-sphere body against keep-out
    /// ellipsoids only: the four of [`ellipsoids`] at poses anywhere in the
    /// box (`near == false`), or the first one alone at poses within a few
    /// metres of it (`near == true`, where the cheap bounds decide less).
    Ellipsoids {
        /// Poses around the first ellipsoid, tested against it alone.
        near: bool,
    },
    /// `Ellipsoid::is_clear_of` where its cheap bounds cannot decide and
    /// the bisection runs: a body of one 1 m sphere at the origin, each pose
    /// 1.002 to 1.2 m beyond the end of an ellipsoid's longest semi-axis (the
    /// exact distance, since the nearest point of an outside point on an axis
    /// is that axis's end), against that ellipsoid alone. The case makes its
    /// own poses.
    EllipsoidTight,
    /// Poses along screw edges (`Edge::at`, what an edge check computes
    /// for each pose it checks): [`SAMPLES_PER_EDGE`] per edge, edges of up
    /// to 8 m and 0.6 rad between the case's poses. Counted per pose.
    Interpolate,
}

impl Case {
    /// Every case, in window order.
    pub const ALL: [Case; 11] = [
        Case::Point { zones: 30 },
        Case::Point { zones: 15 },
        Case::Body {
            spheres: 0,
            zones: 30,
        },
        Case::Body {
            spheres: 1,
            zones: 30,
        },
        Case::Body {
            spheres: 7,
            zones: 30,
        },
        Case::Body {
            spheres: 7,
            zones: 15,
        },
        Case::Ellipsoids { near: false },
        Case::Ellipsoids { near: true },
        Case::Interpolate,
        Case::Body {
            spheres: 7,
            zones: 0,
        },
        Case::EllipsoidTight,
    ];

    /// A short name: `point-z30`, `body7-z15`, `ell4-far`, `interp`, ...
    pub fn name(self) -> &'static str {
        match self {
            Case::Point { zones: 30 } => "point-z30",
            Case::Point { zones: 15 } => "point-z15",
            Case::Point { .. } => "point",
            Case::Body {
                spheres: 0,
                zones: 30,
            } => "body0-z30",
            Case::Body {
                spheres: 1,
                zones: 30,
            } => "body1-z30",
            Case::Body {
                spheres: 7,
                zones: 30,
            } => "body7-z30",
            Case::Body {
                spheres: 7,
                zones: 15,
            } => "body7-z15",
            Case::Body {
                spheres: 7,
                zones: 0,
            } => "body7-z0",
            Case::Body { .. } => "body",
            Case::Ellipsoids { near: false } => "ell4-far",
            Case::Ellipsoids { near: true } => "ell1-near",
            Case::EllipsoidTight => "ell1-tight",
            Case::Interpolate => "interp",
        }
    }

    /// The case named `name`.
    pub fn by_name(name: &str) -> Option<Case> {
        Case::ALL.into_iter().find(|c| c.name() == name)
    }
}

/// What a case did inside its window.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Run {
    /// The case.
    pub case: Case,
    /// Pose checks (or interpolated poses) made.
    pub checks: u32,
    /// Checks that found the pose valid (must be all of them).
    pub valid: u32,
    /// Body-sphere-vs-zone tests made (point-zone tests for
    /// [`Case::Point`], poses for [`Case::Interpolate`]).
    pub tests: u32,
}

/// Four rotated keep-out ellipsoids in the default scene's open space.
pub fn ellipsoids<R: Real>() -> [Ellipsoid<R>; 4] {
    let f = R::from_f64;
    let v = |x: f64, y: f64, z: f64| Vec3::new(f(x), f(y), f(z));
    let rot = |axis: Vec3<R>, a: f64| {
        Quat::from_axis_angle(axis.try_normalize().unwrap_or(v(0.0, 0.0, 1.0)), f(a))
    };
    [
        Ellipsoid {
            center: v(50.0, 40.0, 60.0),
            semi_axes: v(14.0, 5.0, 4.0),
            orientation: rot(v(0.0, 0.0, 1.0), 0.6),
        },
        Ellipsoid {
            center: v(30.0, 70.0, 40.0),
            semi_axes: v(4.0, 12.0, 6.0),
            orientation: rot(v(1.0, 1.0, 0.0), -0.4),
        },
        Ellipsoid {
            center: v(70.0, 25.0, 20.0),
            semi_axes: v(9.0, 3.0, 3.0),
            orientation: rot(v(0.0, 1.0, 1.0), 1.1),
        },
        Ellipsoid {
            center: v(65.0, 75.0, 35.0),
            semi_axes: v(6.0, 6.0, 15.0),
            orientation: rot(v(1.0, 0.0, 0.0), 0.3),
        },
    ]
}

/// Fills `out` with poses valid for the whole body among every sphere and
/// ellipsoid above: random positions in the default box (`near == false`)
/// or within 8 m of the first ellipsoid's bounding sphere, random
/// rotations. Returns how many it found (all of `out` unless the bounded
/// search ran out).
pub fn poses<R: Real>(out: &mut [Pose<R>], near: bool) -> usize {
    let (zones, body, ells) = (keep_out::<R>(), body_spheres::<R>(), ellipsoids::<R>());
    let world = BodyWorld::new(&body, &zones, &ells);
    let mut rng = Rng::new(if near { 23 } else { 22 });
    let f = R::from_f64;
    let (lo, hi) = if near {
        let e = ells[0];
        let r = e.reach() + f(8.0);
        let d = Vec3::new(r, r, r);
        (e.center - d, e.center + d)
    } else {
        (
            Vec3::new(f(0.0), f(0.0), f(0.0)),
            Vec3::new(f(100.0), f(100.0), f(100.0)),
        )
    };
    let mut n = 0;
    for _ in 0..100_000 {
        let Some(slot) = out.get_mut(n) else {
            break;
        };
        let pose = Pose {
            translation: rng.point_in_box(lo, hi),
            rotation: rng.rotation(),
        };
        if world.is_valid(&pose) {
            *slot = pose;
            n += 1;
        }
    }
    n
}

/// `world.is_valid` over `poses`, [`PASSES`] times; the valid count.
#[inline(never)]
fn check_all<R: Real, W: World<R>>(world: &W, poses: &[Pose<R>]) -> u32 {
    let mut valid = 0;
    for _ in 0..PASSES {
        for p in poses {
            valid += u32::from(world.is_valid(core::hint::black_box(p)));
        }
    }
    valid
}

/// [`SAMPLES_PER_EDGE`] poses along each edge, [`PASSES`] times; a
/// checksum-like count of the finite ones (keeps the work alive).
#[inline(never)]
fn interpolate_all<R: Real>(edges: &[Edge<R>]) -> u32 {
    let mut finite = 0;
    let n = R::from_u32(SAMPLES_PER_EDGE);
    for _ in 0..PASSES {
        for e in edges {
            for i in 1..=SAMPLES_PER_EDGE {
                let p = core::hint::black_box(e).at(R::from_u32(i) / n);
                finite += u32::from(p.is_finite());
            }
        }
    }
    finite
}

/// Runs `case` on `poses` (from [`poses`], `near` for the near ellipsoid
/// case) between `probe`'s markers and reports what it did.
pub fn run<R: Real, P: Probe>(case: Case, poses: &[Pose<R>], probe: &mut P) -> Run {
    let zones = keep_out::<R>();
    let body = body_spheres::<R>();
    let ells = ellipsoids::<R>();
    let np = poses.len() as u32 * PASSES;
    let first = |k: usize| zones.get(..k).unwrap_or(&zones);
    let (checks, valid, tests) = match case {
        Case::Point { zones: z } => {
            let world = SphereWorld::new(first(z));
            probe.before_run();
            let v = check_all(&world, poses);
            probe.after_run();
            (np, v, np * first(z).len() as u32)
        }
        Case::Body { spheres, zones: z } => {
            let b: &[Sphere<R>] = body.get(..spheres).unwrap_or(&body);
            let world = BodyWorld::new(b, first(z), &[]);
            probe.before_run();
            let v = check_all(&world, poses);
            probe.after_run();
            (np, v, np * b.len().max(1) as u32 * first(z).len() as u32)
        }
        Case::Ellipsoids { near } => {
            let e: &[Ellipsoid<R>] = if near {
                ells.get(..1).unwrap_or(&ells)
            } else {
                &ells
            };
            let world = BodyWorld::new(&body, &[], e);
            probe.before_run();
            let v = check_all(&world, poses);
            probe.after_run();
            (np, v, np * body.len() as u32 * e.len() as u32)
        }
        Case::EllipsoidTight => {
            let unit = [Sphere {
                center: Vec3::new(R::ZERO, R::ZERO, R::ZERO),
                radius: R::ONE,
            }];
            let per = POSES / ells.len();
            let mut tight = [[Pose::<R>::IDENTITY; POSES]; 4];
            for (k, (e, list)) in ells.iter().zip(tight.iter_mut()).enumerate() {
                let a = e.semi_axes;
                let axis = if a.x >= a.y && a.x >= a.z {
                    Vec3::new(R::ONE, R::ZERO, R::ZERO)
                } else if a.y >= a.z {
                    Vec3::new(R::ZERO, R::ONE, R::ZERO)
                } else {
                    Vec3::new(R::ZERO, R::ZERO, R::ONE)
                };
                for (i, p) in list.iter_mut().take(per).enumerate() {
                    let d = 1.002 + 0.198 * (i as f64) / (per as f64);
                    let side = if (i + k) % 2 == 0 { R::ONE } else { -R::ONE };
                    let local = axis.scale(side * (e.reach() + R::from_f64(d)));
                    p.translation = e.center + e.orientation.rotate(local);
                }
            }
            let mut v = 0;
            probe.before_run();
            for (k, list) in tight.iter().enumerate() {
                let e: &[Ellipsoid<R>] = ells.get(k..=k).unwrap_or(&[]);
                let world = BodyWorld::new(&unit, &[], e);
                v += check_all(&world, list.get(..per).unwrap_or(&[]));
            }
            probe.after_run();
            let m = (per * ells.len()) as u32 * PASSES;
            (m, v, m)
        }
        Case::Interpolate => {
            // an edge from each pose towards the next, shortened to at most
            // 8 m and 0.6 rad, as a planner's steps are
            let mut list = [Edge::new(Steering::Screw, &Pose::IDENTITY, &Pose::IDENTITY); POSES];
            let mut n = 0;
            for (i, a) in poses.iter().enumerate() {
                let (Some(b), Some(slot)) = (poses.get((i + 1) % poses.len()), list.get_mut(n))
                else {
                    continue;
                };
                let d = b.translation - a.translation;
                let len = d.norm();
                let k = if len > R::from_f64(8.0) {
                    R::from_f64(8.0) / len
                } else {
                    R::ONE
                };
                let angle = a.rotation.angle_to(b.rotation);
                let s = if angle > R::from_f64(0.6) {
                    R::from_f64(0.6) / angle
                } else {
                    R::ONE
                };
                let to = Pose {
                    translation: a.translation + d.scale(k),
                    rotation: a.rotation.slerp(b.rotation, s),
                };
                *slot = Edge::new(Steering::Screw, a, &to);
                n += 1;
            }
            let list = list.get(..n).unwrap_or(&[]);
            probe.before_run();
            let v = interpolate_all(list);
            probe.after_run();
            let m = n as u32 * SAMPLES_PER_EDGE * PASSES;
            (m, v, m)
        }
    };
    Run {
        case,
        checks,
        valid,
        tests,
    }
}
