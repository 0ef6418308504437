//! The solver worker's `#[wasm_bindgen]` shell (wasm32, with the `worker`
//! feature): a second, separate wasm module that the page fetches only when
//! a region first needs a solve (the exact plate, a harmonic map), and runs
//! in a Web Worker so that the page stays responsive. It takes a job's
//! bytes and gives back the answer's ([`crate::solve::job`]); all the rules
//! are [`crate::solve::run`]'s, tested natively. It keeps one
//! [`Runner`] for its lifetime, so that a job for the region it last
//! solved that differs only in its load reuses that solve's factor.

use crate::solve::RegionJob;
use crate::solve::run::{Progress, Runner};
use js_sys::{Function, Reflect};
use std::cell::RefCell;
use wasm_bindgen::prelude::*;

thread_local! {
    /// What the last job built (a worker runs one job at a time).
    static RUNNER: RefCell<Runner> = RefCell::new(Runner::default());
}

/// Runs the job in `job` (the bytes `PlateSculpt.jobBytes()` gave) and returns
/// the answer's bytes for `PlateSculpt.finishSolve`. `progress(fraction,
/// label)` is called before each step. Throws with the reason a solve
/// failed.
#[wasm_bindgen]
pub fn solve(job: &[u8], progress: &Function) -> Result<Vec<u8>, JsError> {
    let job = RegionJob::decode(job).map_err(|e| JsError::new(&e.to_string()))?;
    let mut report = |step: Progress| {
        let _ = progress.call2(
            &JsValue::NULL,
            &JsValue::from_f64(step.fraction()),
            &JsValue::from_str(step.label()),
        );
        true
    };
    RUNNER
        .with(|runner| runner.borrow_mut().run(&job, Some(now), &mut report))
        .map(|solution| solution.encode())
        .map_err(|failure| JsError::new(&failure.message))
}

/// Milliseconds from the worker's `performance.now()`, in seconds (the
/// standard library has no clock on wasm32).
fn now() -> f64 {
    let performance = Reflect::get(&js_sys::global(), &JsValue::from_str("performance"))
        .ok()
        .filter(|p| !p.is_undefined());
    performance
        .and_then(|p| {
            let now = Reflect::get(&p, &JsValue::from_str("now")).ok()?;
            now.dyn_into::<Function>().ok()?.call0(&p).ok()?.as_f64()
        })
        .map_or(0.0, |ms| ms / 1000.0)
}
