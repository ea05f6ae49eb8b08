//! One case of the body-check budget (`dqrrt_kernel::budget`) on the host,
//! for callgrind: the measured work is the kernel's `check_all` /
//! `interpolate_all`, so collecting only inside them gives the case's
//! instructions (docs/embedded.md, "Bodies"):
//!
//! ```text
//! valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     --toggle-collect='*budget::check_all*' --toggle-collect='*budget::interpolate_all*' \
//!     target/release/dqrrt-budget f32 body7-z30
//! ```
//! callgrind's `Collected :` line is then the case's instruction count; the
//! program prints its test count (`dqrrt-budget CASE PREC checks=N
//! valid=N tests=T`). Without a case it lists the cases.

use dqrrt::Pose;
use dqrrt_kernel::budget::{self, Case};
use dqrrt_kernel::{NoProbe, Precision};
use std::process::ExitCode;

fn one<R: Precision>(case: Case) -> bool {
    let near = case == Case::Ellipsoids { near: true };
    let mut poses = [Pose::<R>::IDENTITY; budget::POSES];
    let n = budget::poses(&mut poses, near);
    let r = budget::run(case, &poses[..n], &mut NoProbe);
    println!(
        "dqrrt-budget {} {} checks={} valid={} tests={}",
        case.name(),
        R::NAME,
        r.checks,
        r.valid,
        r.tests
    );
    n == budget::POSES && r.valid == r.checks
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (Some(prec), Some(case)) = (args.first(), args.get(1).and_then(|c| Case::by_name(c)))
    else {
        eprintln!("usage: dqrrt-budget f32|f64 CASE\ncases:");
        for c in Case::ALL {
            eprintln!("  {}", c.name());
        }
        return ExitCode::from(2);
    };
    let ok = match prec.as_str() {
        "f32" => one::<f32>(case),
        "f64" => one::<f64>(case),
        p => {
            eprintln!("dqrrt-budget: precision `{p}`: f32 or f64");
            return ExitCode::from(2);
        }
    };
    if ok {
        ExitCode::SUCCESS
    } else {
        eprintln!("dqrrt-budget: a pose was invalid or missing: the test count is not exact");
        ExitCode::FAILURE
    }
}
