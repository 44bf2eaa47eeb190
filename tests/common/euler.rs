//! A fixed-step explicit Euler importer of model exchange, as the FMU Compliance Checker
//! integrates: at each step of `h` the states advance by `h` times their derivatives, the
//! event indicators are watched for a sign change (event mode and `fmi2NewDiscreteStates`
//! at each), and `fmi2CompletedIntegratorStep` is called. Shared by the Euler bench and the
//! contact-damping test of `tests/exchange.rs`.
// Each user takes what it needs of this helper.
#![allow(dead_code)]

use super::master::{vr, Master};
use protection_valve::fmi::exports::*;
use protection_valve::fmi::types::*;
use protection_valve::fmi::variables::table;
use protection_valve::model::state::q;
use protection_valve::model::surfaces::N_LOCATED;

const NX: usize = 15;

/// How far a run came and what the piston did.
pub struct Outcome {
    /// the time of the last completed step
    pub reached: f64,
    /// the call that failed, and when
    pub failed: Option<String>,
    /// the largest piston stroke reached (0 = seated)
    pub max_stroke: f64,
    pub p2_rise: f64,
}

impl Outcome {
    /// The run completed and the piston never left its seat.
    pub fn seated(&self) -> bool {
        self.failed.is_none() && self.max_stroke <= 0.0
    }
}

/// The fill-up (the FMU's defaults) from 0 to `stop` at steps of `h`, with contact damping
/// `zeta` for both bodies.
pub fn run(h: f64, zeta: f64, stop: f64) -> Outcome {
    let values = [(vr("zetaPVlim"), zeta), (vr("zetaMVlim"), zeta)];
    let m = Master::exchange("euler", &values);
    let c = m.component();
    let mut info = fmi2EventInfo::default();
    let mut x = [0.0; NX];
    let mut dx = [0.0; NX];
    let mut z = [0.0; N_LOCATED];
    let mut z_before = [0.0; N_LOCATED];
    let p2_vr = [vr("p2")];
    let failed = |what: &str, t: f64| Some(format!("{what} failed at t = {t:.6} s"));
    // SAFETY: a live instance; every array has the length announced.
    unsafe {
        fmi2NewDiscreteStates(c, &mut info);
        fmi2EnterContinuousTimeMode(c);
        fmi2GetContinuousStates(c, x.as_mut_ptr(), NX);
        fmi2GetEventIndicators(c, z_before.as_mut_ptr(), N_LOCATED);
    }
    let p2_start = m.get(&p2_vr)[0];
    let mut out = Outcome {
        reached: 0.0,
        failed: None,
        max_stroke: x[q::XPV],
        p2_rise: 0.0,
    };
    // the model-exchange states: the paper's eleven and the four port masses
    debug_assert_eq!(
        table().iter().filter(|v| v.derivative_of.is_some()).count(),
        NX
    );
    let steps = (stop / h).round() as u64;
    for n in 1..=steps {
        let t = n as f64 * h;
        // SAFETY: as above.
        unsafe {
            if fmi2GetDerivatives(c, dx.as_mut_ptr(), NX) != fmi2Status::OK {
                out.failed = failed("fmi2GetDerivatives", t - h);
                break;
            }
            for (xi, di) in x.iter_mut().zip(dx) {
                *xi += h * di;
            }
            fmi2SetTime(c, t);
            if fmi2SetContinuousStates(c, x.as_ptr(), NX) != fmi2Status::OK {
                out.failed = failed("fmi2SetContinuousStates", t);
                break;
            }
            if fmi2GetEventIndicators(c, z.as_mut_ptr(), N_LOCATED) != fmi2Status::OK {
                out.failed = failed("fmi2GetEventIndicators", t);
                break;
            }
            let crossed = z
                .iter()
                .zip(&z_before)
                .any(|(a, b)| (*a > 0.0) != (*b > 0.0));
            let (mut enter, mut terminate) = (FMI2_FALSE, FMI2_FALSE);
            fmi2CompletedIntegratorStep(c, FMI2_TRUE, &mut enter, &mut terminate);
            if crossed || enter == FMI2_TRUE {
                fmi2EnterEventMode(c);
                info.newDiscreteStatesNeeded = FMI2_TRUE;
                let mut rounds = 0;
                while info.newDiscreteStatesNeeded == FMI2_TRUE && rounds < 10 {
                    if fmi2NewDiscreteStates(c, &mut info) != fmi2Status::OK {
                        out.failed = failed("fmi2NewDiscreteStates", t);
                        break;
                    }
                    rounds += 1;
                }
                fmi2EnterContinuousTimeMode(c);
                fmi2GetContinuousStates(c, x.as_mut_ptr(), NX);
                fmi2GetEventIndicators(c, z.as_mut_ptr(), N_LOCATED);
            }
            z_before = z;
        }
        if out.failed.is_some() {
            break;
        }
        out.reached = t;
        out.max_stroke = out.max_stroke.max(x[q::XPV]);
    }
    out.p2_rise = m.get(&p2_vr)[0] - p2_start;
    out
}
