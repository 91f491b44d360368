//! The cost of one derivative evaluation: the core's closed loop
//! (`Simulation::rhs`) beside the FMU's model-exchange functions called
//! directly (`fmi2SetTime`, `fmi2SetContinuousStates`,
//! `fmi2GetDerivatives`, as a solver's right-hand side calls them), on the
//! default circle. Prints `key=value` pairs; `tools/bench_fmu.py` reads them.
//!
//!     cargo run --release -p auv-fmu --example me_rate

use std::ffi::CString;
use std::hint::black_box;
use std::ptr::null;
use std::time::Instant;

use auv_core::sim::STATE_LEN;
use auv_core::{Scenario, Simulation};
use auv_fmu::exports::*;
use auv_fmu::GUID;
use fmi_layer::fmi2::types::{CallbackFunctions, FMI2_MODEL_EXCHANGE};

const N: u32 = 1_000_000;

/// Best of three of `f` run `N` times, ns per run.
fn ns_per(mut f: impl FnMut(u32)) -> f64 {
    (0..3)
        .map(|_| {
            let t0 = Instant::now();
            for i in 0..N {
                f(i);
            }
            t0.elapsed().as_nanos() as f64 / f64::from(N)
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    let sim = Simulation::new(Scenario::circle()).expect("scenario");
    let x = *sim.state();
    let rhs = ns_per(|i| {
        black_box(sim.rhs(black_box(f64::from(i % 1000) * 1e-3), black_box(&x))).ok();
    });

    let cb = CallbackFunctions::NONE;
    let name = CString::new("rate").expect("name");
    let guid = CString::new(GUID).expect("guid");
    let mut dx = [0.0; STATE_LEN];
    // SAFETY: valid strings and callbacks that outlive the instance, arrays
    // of the STATE_LEN states, one instance used by this thread only.
    let (eval, get) = unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            FMI2_MODEL_EXCHANGE,
            guid.as_ptr(),
            null(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        assert_eq!(fmi2EnterContinuousTimeMode(c), 0);
        // What is timed succeeds (a refusal would be timed instead).
        assert_eq!(fmi2SetContinuousStates(c, x.as_ptr(), STATE_LEN), 0);
        assert_eq!(fmi2GetDerivatives(c, dx.as_mut_ptr(), STATE_LEN), 0);
        let eval = ns_per(|i| {
            fmi2SetTime(c, f64::from(i % 1000) * 1e-3);
            fmi2SetContinuousStates(c, x.as_ptr(), STATE_LEN);
            fmi2GetDerivatives(c, dx.as_mut_ptr(), STATE_LEN);
        });
        let get = ns_per(|_| {
            fmi2GetDerivatives(c, dx.as_mut_ptr(), STATE_LEN);
        });
        fmi2FreeInstance(c);
        (eval, get)
    };
    black_box(dx);
    println!("rhs_ns={rhs:.1} fmi_eval_ns={eval:.1} fmi_get_derivatives_ns={get:.1}");
}
