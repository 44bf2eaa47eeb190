//! FMI 3.0's variables beyond the table: the independent variable `time` and, for model
//! exchange, the event indicators, read with `fmi3GetFloat64`.

use crate::call::{Call, Phase};
use crate::error::CallError;
use crate::instance::{Instance, Outcome};
use crate::model::Model;
use crate::status::Status;
use crate::variable::{self, VarType};

/// A value FMI 3.0 reads beyond the variable table.
#[derive(Clone, Copy)]
pub(crate) enum Extra {
    Time,
    Indicator(usize),
}

impl<M: Model> Instance<M> {
    /// FMI 3.0's variables beyond the table: `time`, and the event indicators of a
    /// model-exchange FMU (by their position).
    pub(crate) fn fmi3_extra(&self, vr: u32) -> Option<Extra> {
        if vr == variable::TIME_VR {
            return Some(Extra::Time);
        }
        let n = M::MODEL_EXCHANGE.map_or(0, |e| e.indicators);
        let k = vr.checked_sub(variable::INDICATOR_VR0)? as usize;
        (k < n).then_some(Extra::Indicator(k))
    }

    /// `fmi3GetFloat64`: the table's variables, `time` and the event indicators.
    pub(crate) fn get_real_fmi3(&mut self, vrs: &[u32], out: &mut [f64]) -> Outcome<M> {
        let extra = |vr: u32| self.fmi3_extra(vr);
        // Every reference is checked before any value is written.
        let mut indicators = false;
        for vr in vrs {
            match extra(*vr) {
                Some(Extra::Time) => {}
                Some(Extra::Indicator(k)) => {
                    // of the state at the FMU's clock: once there is one
                    let readable = if self.exchange {
                        Call::GetEventIndicators.allows(self.core.phase, self.standard)
                    } else {
                        !matches!(
                            self.core.phase,
                            Phase::Instantiated | Phase::InitializationMode
                        )
                    };
                    if !readable {
                        return Err(CallError::Argument(format!(
                            "{} is a function of the state, which is there once initialisation is done (state {})",
                            variable::indicator_name(k),
                            self.core.phase.name(self.standard)
                        ))
                        .into());
                    }
                    indicators = true;
                }
                None => {
                    self.lookup(*vr, VarType::Real)?;
                }
            }
        }
        let z = if indicators {
            let mut z = vec![0.0; M::MODEL_EXCHANGE.map_or(0, |e| e.indicators)];
            if let Err(why) = self.core.model.exchange_indicators(&mut z) {
                return Err(CallError::Refused {
                    status: Status::Discard,
                    reason: format!("the event indicators at t = {} s: {why}", self.core.time),
                }
                .into());
            }
            z
        } else {
            Vec::new()
        };
        let mut cache = self.core.model.cache(vrs.len());
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            match extra(*vr) {
                Some(Extra::Time) => {
                    *slot = self.core.time;
                    continue;
                }
                Some(Extra::Indicator(k)) => {
                    *slot = z.get(k).copied().unwrap_or(f64::NAN);
                    continue;
                }
                None => {}
            }
            *slot = self.read_real(*vr, &mut cache)?;
        }
        Ok(Status::Ok)
    }
}
