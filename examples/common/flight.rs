//! Flying a planned path: the library's trajectory module (timing under the
//! scenario's limits, control effort in its orbit's Hill frame, the CW
//! reference) for the examples, and the trajectory CSV. Shared by `plan`
//! and `trajectory`.

#![allow(dead_code)]

use super::scenario::{OrbitBlock, Scenario};
use dqrrt::{
    EdgeEffort, EdgeTiming, Effort, Orbit, Pose, RateLimits, Sample, Steering, Trajectory,
    TrajectoryError, TwoImpulse,
};
use std::io::Write;

/// The header of the trajectory CSV (other tools read these names).
pub const CSV_HEADER: &str = "t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,ux,uy,uz";

/// What flying one path gives.
#[derive(Clone, Debug)]
pub struct Flight {
    /// Total duration (s).
    pub duration: f64,
    /// One timing per edge.
    pub edges: Vec<EdgeTiming<f64>>,
    /// Delta-v and peak control, with an orbit.
    pub effort: Option<Effort<f64>>,
    /// Per-edge effort, with an orbit.
    pub edge_effort: Vec<EdgeEffort<f64>>,
    /// The sum of the two-impulse CW transfers between the nodes (m/s),
    /// with an orbit; an error when a duration is singular.
    pub cw: Option<Result<f64, TrajectoryError>>,
    /// Wall time of timing the path and computing its effort (us).
    pub wall_us: f64,
}

/// The scenario's limits, checked: an error names the bad one.
pub fn limits_of(sc: &Scenario) -> Result<RateLimits<f64>, String> {
    let l = sc.rate_limits::<f64>();
    l.validate().map_err(|e| format!("limits: {e}"))?;
    Ok(l)
}

/// The scenario's orbit (or `altitude_km` instead, when given), checked.
pub fn orbit_of(sc: &Scenario, altitude_km: Option<f64>) -> Result<Option<Orbit<f64>>, String> {
    match altitude_km {
        Some(km) => Orbit::circular_at_altitude(km * 1e3)
            .map(Some)
            .map_err(|e| format!("altitude: {e}")),
        None => sc.orbit_of::<f64>().map_err(|e| format!("orbit: {e}")),
    }
}

/// One line on the limits, and whether they are the defaults.
pub fn describe_limits(sc: &Scenario, l: &RateLimits<f64>) -> String {
    format!(
        "v {} m/s, w {} rad/s, a {} m/s^2, alpha {} rad/s^2{}",
        l.v_max,
        l.w_max,
        l.a_max,
        l.alpha_max,
        if sc.limits.is_none() {
            " (defaults: no limits block)"
        } else {
            ""
        }
    )
}

/// One line on the orbit.
pub fn describe_orbit(sc: &Scenario, o: Option<&Orbit<f64>>, altitude_km: Option<f64>) -> String {
    match (
        o,
        altitude_km.or(match sc.orbit {
            Some(OrbitBlock::AltitudeKm(km)) => Some(km),
            _ => None,
        }),
    ) {
        (None, _) => "none (control acceleration not computed)".into(),
        (Some(o), Some(km)) => format!(
            "{km} km, n = {:.6e} rad/s, period {:.1} min",
            o.mean_motion,
            o.period() / 60.0
        ),
        (Some(o), None) => format!(
            "n = {:.6e} rad/s, period {:.1} min",
            o.mean_motion,
            o.period() / 60.0
        ),
    }
}

/// Times `path` and, with an orbit, computes its effort and CW reference.
pub fn fly(
    path: &[Pose<f64>],
    steering: Steering,
    limits: RateLimits<f64>,
    orbit: Option<&Orbit<f64>>,
) -> Result<Flight, String> {
    let n = path.len().saturating_sub(1);
    let mut edges = vec![EdgeTiming::default(); n];
    let mut edge_effort = vec![EdgeEffort::default(); if orbit.is_some() { n } else { 0 }];
    let t0 = std::time::Instant::now();
    let tr = Trajectory::new(path, steering, limits, &mut edges).map_err(|e| e.to_string())?;
    let effort = match orbit {
        Some(o) => Some(tr.effort(o, &mut edge_effort).map_err(|e| e.to_string())?),
        None => None,
    };
    let wall_us = t0.elapsed().as_secs_f64() * 1e6;
    let cw = orbit.map(|o| {
        let mut imp = vec![TwoImpulse::default(); n];
        tr.cw_reference(o, &mut imp)
    });
    let duration = tr.duration();
    Ok(Flight {
        duration,
        edges,
        effort,
        edge_effort,
        cw,
        wall_us,
    })
}

/// The samples of `path`'s trajectory on the grid of step `dt` (s).
pub fn samples(
    path: &[Pose<f64>],
    steering: Steering,
    limits: RateLimits<f64>,
    orbit: Option<&Orbit<f64>>,
    dt: f64,
) -> Result<Vec<Sample<f64>>, String> {
    let mut edges = vec![EdgeTiming::default(); path.len().saturating_sub(1)];
    let tr = Trajectory::new(path, steering, limits, &mut edges).map_err(|e| e.to_string())?;
    let n = tr.sample_len(dt).map_err(|e| format!("--dt: {e}"))?;
    let mut out = vec![Sample::default(); n];
    tr.sample(dt, orbit, &mut out).map_err(|e| e.to_string())?;
    Ok(out)
}

/// Writes `rows` as the trajectory CSV ([`CSV_HEADER`]; full precision).
pub fn write_csv(file: &str, rows: &[Sample<f64>]) -> Result<(), String> {
    let f = std::fs::File::create(file).map_err(|e| format!("{file}: {e}"))?;
    let mut w = std::io::BufWriter::new(f);
    let io = |e: std::io::Error| format!("{file}: {e}");
    writeln!(w, "{CSV_HEADER}").map_err(io)?;
    for s in rows {
        let (p, q) = (s.pose.translation, s.pose.rotation);
        let (v, o, u) = (s.velocity, s.angular_velocity, s.control);
        let cols = [
            s.t, p.x, p.y, p.z, q.w, q.x, q.y, q.z, v.x, v.y, v.z, o.x, o.y, o.z, u.x, u.y, u.z,
        ];
        let mut line = String::with_capacity(17 * 22);
        for (i, c) in cols.iter().enumerate() {
            if i > 0 {
                line.push(',');
            }
            // `-0` prints as `-0`: write it as 0 (the same number)
            line.push_str(&(c + 0.0).to_string());
        }
        writeln!(w, "{line}").map_err(io)?;
    }
    w.flush().map_err(io)
}
