//! The planner on arbitrary problems: decode a problem, configuration and
//! seed from bytes; `Planner::new` either rejects it (leaving the storage
//! untouched) or the planner runs step by step, and then the tree is
//! consistent, the best cost never rose, any returned path passes the
//! independent re-check, and a reset repeats the run bit for bit.
#![no_main]

use dqrrt_fuzz::problem::FuzzProblem;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    FuzzProblem::decode(data).exercise();
});
