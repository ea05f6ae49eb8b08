//! Command-line parsing shared by the `plan`, `bench`, `compare` and
//! `results` examples: clap (a dev-dependency; the library has none), plus
//! the value parsers of the flags the examples share. A usage error is one
//! line on stderr and exit status 2; `--help` prints the manual on stdout and
//! exits 0.
//!
//! Include it next to `runner.rs` and `scenario.rs` (it uses both).

#![allow(dead_code)]

use super::runner::IndexKind;
use super::scenario::{Chaser, parse_steering};
use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{Command, Parser};
use dqrrt::Steering;
use std::process::exit;

/// The closing paragraph of every manual: where the scenario format is.
pub const SCENARIO_FORMAT: &str = "\
Scenario files are JSON in the format of scenarios/README.md: bounds, start, goal,
goal tolerance, keep-out spheres, optionally keep-out ellipsoids and a chaser body,
and a `planner` block whose seed, iteration budget and settings are the defaults of a
run; optional `limits` (v_max m/s, w_max rad/s, a_max m/s^2, alpha_max rad/s^2) and
`orbit` (mean_motion rad/s or altitude_km) blocks time the path and cost it in the
target's Hill frame. Distances are in metres, angles in radians, run times in
milliseconds.";

/// Parses the command line into `T` (after `edit` has adjusted the
/// command, e.g. to add text known only at run time). `--help` prints and
/// exits 0; anything wrong prints one line, `NAME: error: ... (try --help)`,
/// on stderr and exits 2.
pub fn parse_with<T: Parser>(edit: impl FnOnce(Command) -> Command) -> T {
    let mut cmd = edit(T::command());
    let name = cmd.get_name().to_string();
    let parsed = cmd
        .try_get_matches_from_mut(std::env::args_os())
        .and_then(|mut m| T::from_arg_matches_mut(&mut m).map_err(|e| e.format(&mut cmd)));
    match parsed {
        Ok(args) => args,
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
            // help goes to stdout; a closed pipe is no error worth a status
            let _ = e.print();
            exit(0)
        }
        Err(e) => {
            eprintln!("{name}: error: {} (try --help)", one_line(&e));
            exit(2)
        }
    }
}

/// [`parse_with`] without changes to the command.
pub fn parse<T: Parser>() -> T {
    parse_with(|c| c)
}

/// The first line of clap's message (without its `error: `), plus the
/// valid values and the suggestion clap puts on lines of their own.
fn one_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let first = text.lines().find(|l| !l.trim().is_empty()).unwrap_or("");
    let mut line = first
        .trim()
        .strip_prefix("error: ")
        .unwrap_or(first.trim())
        .to_string();
    if let Some(ContextValue::Strings(v)) = e.get(ContextKind::ValidValue)
        && !v.is_empty()
    {
        line.push_str(&format!(" (possible values: {})", v.join(", ")));
    }
    for kind in [ContextKind::SuggestedArg, ContextKind::SuggestedValue] {
        match e.get(kind) {
            Some(ContextValue::String(s)) => line.push_str(&format!("; did you mean `{s}`?")),
            Some(ContextValue::Strings(v)) if !v.is_empty() => {
                line.push_str(&format!("; did you mean `{}`?", v.join("` or `")))
            }
            _ => {}
        }
    }
    line
}

/// `screw` or `decoupled`.
pub fn steering(s: &str) -> Result<Steering, String> {
    parse_steering(s)
}

/// `chord` or `motion` (the edge cost, `Planner::set_cost`).
pub fn cost(s: &str) -> Result<dqrrt::Cost, String> {
    match s {
        "chord" => Ok(dqrrt::Cost::Chord),
        "motion" => Ok(dqrrt::Cost::Motion),
        _ => Err(format!("unknown cost `{s}` (chord or motion)")),
    }
}

/// The flag value of a cost ([`cost`]'s inverse).
pub fn cost_name(c: dqrrt::Cost) -> &'static str {
    match c {
        dqrrt::Cost::Chord => "chord",
        dqrrt::Cost::Motion => "motion",
    }
}

/// `file`, `point` or `enclosing-sphere`.
pub fn chaser(s: &str) -> Result<Chaser, String> {
    Chaser::parse(s)
}

/// `linear` or `grid`.
pub fn index(s: &str) -> Result<IndexKind, String> {
    IndexKind::parse(s)
}

/// A whole number of at least 1.
pub fn positive_u32(s: &str) -> Result<u32, String> {
    match s.parse::<u32>() {
        Ok(0) => Err("must be at least 1".into()),
        Ok(n) => Ok(n),
        Err(e) => Err(e.to_string()),
    }
}

/// A whole number of at least 1.
pub fn positive_u64(s: &str) -> Result<u64, String> {
    match s.parse::<u64>() {
        Ok(0) => Err("must be at least 1".into()),
        Ok(n) => Ok(n),
        Err(e) => Err(e.to_string()),
    }
}

/// A list of seeds, as `--seeds` of `bench` takes it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Seeds(pub Vec<u64>);

/// Parses `1-10`, `1,2,5` or a mix (`1-3,7`): ranges inclusive, at most
/// 100 001 seeds a range, in the order written.
pub fn seeds(s: &str) -> Result<Seeds, String> {
    let mut out = Vec::new();
    for part in s.split(',') {
        if let Some((a, b)) = part.split_once('-') {
            let a: u64 = a.parse().map_err(|e| format!("`{part}`: {e}"))?;
            let b: u64 = b.parse().map_err(|e| format!("`{part}`: {e}"))?;
            if b < a || b - a > 100_000 {
                return Err(format!("`{part}`: bad range"));
            }
            out.extend(a..=b);
        } else {
            out.push(part.parse().map_err(|e| format!("`{part}`: {e}"))?);
        }
    }
    Ok(Seeds(out))
}
