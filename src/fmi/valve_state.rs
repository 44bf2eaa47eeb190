//! The valve's part of a serialised FMU state: parameters, start values, inputs, the state at
//! the clock and the integrator, every field checked when read back as strictly as the API
//! checks what it is given.

use super::valve::{solver_config, Running, Valve};
use crate::model::mode::{Mode, MvRegion, PvRegion};
use crate::model::params::{Params, NP};
use crate::model::state::{check_inputs, check_state, Inputs, NI, NQ};
use crate::simulation::valve::NZ;
use crate::simulation::ValveSystem;
use crate::solver::snapshot::{Codec, ReadError};
use crate::solver::Integrator;
use fmi_shell::error::Seconds;
use fmi_shell::state::{Reader, StateError, Writer, R};
use fmi_shell::{Phase, Restore};

/// The hybrid mode's byte code, the FMU-state layer's (the model of record knows nothing of
/// bytes): two codes, piston region then magnet valve region, in the valve's part of an FMU
/// state and in the solver's snapshot alike.
pub struct ModeBytes;

impl Codec<Mode> for ModeBytes {
    fn write(mode: &Mode, w: &mut Writer) {
        w.b(mode.pv.index() as u8);
        w.b(mode.mv.index() as u8);
    }
    fn read(r: &mut Reader<'_>) -> Result<Mode, ReadError> {
        let pv = r.code("piston region code", &PvRegion::ALL)?;
        let mv = r.code("magnet valve region code", &MvRegion::ALL)?;
        Ok(Mode { pv, mv })
    }
}

/// A group of the valve's declared values that an FMU state holds: how many, and its values
/// read and written by position in its declaration.
struct Stored {
    len: usize,
    get: fn(&Valve, usize) -> Option<f64>,
    set: fn(&mut Valve, usize, f64),
}

/// The settable groups of the table, in the order an FMU state holds them: the parameters
/// (`PARAMETERS`), the states' start values (`STATES`, the chamber pressures' also the start
/// parameters'), the inputs (`INPUTS`). A group's length is its declaration's, so a variable
/// declared there is in every FMU state without a line here.
const STORED: [Stored; 4] = [
    Stored {
        len: NP,
        get: |c, k| c.params.get(k),
        set: |c, k, x| {
            c.params.set(k, x);
        },
    },
    Stored {
        len: NQ,
        get: |c, k| c.start.get(k).copied(),
        set: |c, k, x| {
            if let Some(slot) = c.start.get_mut(k) {
                *slot = x;
            }
        },
    },
    Stored {
        len: NI,
        get: |c, k| c.inputs.get(k),
        set: |c, k, x| c.inputs.set(k, x),
    },
    // the solver setting `realTime`, 0 or 1
    Stored {
        len: 1,
        get: |c, _| Some(f64::from(u8::from(c.real_time))),
        set: |c, _, x| c.real_time = x != 0.0,
    },
];

/// How many declared values an FMU state holds.
pub const STORED_LEN: usize = NP + NQ + NI + 1;

/// The declared values an FMU state holds, in `STORED` order.
pub fn stored(c: &Valve) -> [f64; STORED_LEN] {
    let mut out = [f64::NAN; STORED_LEN];
    let values = STORED
        .iter()
        .flat_map(|g| (0..g.len).map(move |k| (g.get)(c, k).unwrap_or(f64::NAN)));
    for (slot, x) in out.iter_mut().zip(values) {
        *slot = x;
    }
    out
}

/// Put back what [`stored`] gave.
fn restore(c: &mut Valve, values: [f64; STORED_LEN]) {
    let mut values = values.into_iter();
    for g in &STORED {
        for k in 0..g.len {
            if let Some(x) = values.next() {
                (g.set)(c, k, x);
            }
        }
    }
}

pub fn write(c: &Valve, w: &mut Writer) {
    w.fs(&stored(c));
    w.fs(&c.x_now());
    w.fs(&c.ports_now());
    w.fs(&[c.circuit_step, c.circuit_next, c.circuit_handed]);
    ModeBytes::write(&c.mode, w);
    w.b(u8::from(c.running.is_some()));
    if let Some(r) = &c.running {
        write_running(r, w);
    }
    w.b(u8::from(c.exchange));
}

fn write_running(r: &Running, w: &mut Writer) {
    w.fs(&r.system.inputs.d);
    w.f(r.system.inputs.u);
    w.b(u8::from(r.changing));
    w.part(&r.integrator.snapshot::<ModeBytes>());
}

pub fn read(r: &mut Reader<'_>, at: &Restore) -> R<Valve> {
    let mut declared = <Valve as fmi_shell::Model>::new();
    let values: [f64; STORED_LEN] = r.fs("declared value")?;
    if let Some(x) = values.last().filter(|x| **x != 0.0 && **x != 1.0) {
        return Err(StateError::Contents(format!(
            "realTime is {x}, a Boolean is 0 or 1"
        )));
    }
    restore(&mut declared, values);
    let x: [f64; NQ] = r.fs("state")?;
    let ports: [f64; NZ] = r.fs("mass through a port")?;
    let [circuit_step, circuit_next, circuit_handed] = r.fs("circuit port accounting")?;
    let mode = ModeBytes::read(r)?;
    let running = if r.flag("running")? {
        Some(read_running(r, &declared.params)?)
    } else {
        None
    };
    let exchange = r.flag("model exchange")?;
    let valve = Valve {
        x,
        ports,
        lazy: None,
        lazy_circuit: 0.0,
        lazy_at: None,
        circuit_step,
        circuit_next,
        circuit_handed,
        mode,
        running,
        exchange,
        // found at the first step, not trusted from the saved bytes
        idle: super::valve::IdleWindow::EMPTY,
        ..declared
    };
    check_contents(&valve, at)?;
    Ok(valve)
}

fn read_running(r: &mut Reader<'_>, params: &Params) -> R<Running> {
    let sys_inputs = Inputs {
        d: r.fs("held input")?,
        u: r.finite("held U")?,
    };
    let changing = r.flag("inputs changing")?;
    let integrator =
        Integrator::from_snapshot::<ModeBytes>(r.part("solver state")?).map_err(|e| {
            StateError::Part {
                part: "solver state",
                why: e.to_string(),
            }
        })?;
    Ok(Running {
        system: ValveSystem::new(params.clone(), sys_inputs),
        integrator,
        changing,
    })
}

/// A state is taken only if the API itself could have made it: a forged buffer with a valid
/// checksum is refused with the reason, as `fmi2SetReal`, `fmi2SetupExperiment` and
/// `fmi2ExitInitializationMode` would refuse its values.
fn check_contents(c: &Valve, at: &Restore) -> Result<(), String> {
    check_inputs(&c.inputs).map_err(|e| e.0)?;
    let initialised = at.initialised();
    // Event Mode is co-simulation's too (FMI 3.0's, where the importer asked for it: the
    // shell checks that against the instance); Continuous-Time Mode only model exchange's.
    let me = at.phase == Phase::ContinuousTimeMode;
    if c.exchange && c.running.is_some() {
        return Err("a model-exchange state with a co-simulation solver".into());
    }
    if (c.running.is_some() || c.exchange) != initialised && at.phase != Phase::Error {
        return Err(format!(
            "phase {:?} does not go with {}",
            at.phase,
            if c.running.is_some() || c.exchange {
                "an initialised valve"
            } else {
                "a valve not initialised"
            }
        ));
    }
    if me && !c.exchange {
        return Err(format!(
            "phase {:?} is model exchange's, the state is not",
            at.phase
        ));
    }
    if c.exchange && at.phase != Phase::Error {
        let violations = c.params.validate();
        if let Some(v) = violations.first() {
            return Err(format!("{} parameter violation(s): {v}", violations.len()));
        }
        return Ok(());
    }
    let Some(r) = &c.running else {
        return Ok(());
    };
    let violations = c.params.validate();
    if let Some(v) = violations.first() {
        return Err(format!(
            "{} parameter violation(s), as fmi2ExitInitializationMode would refuse: {v}",
            violations.len()
        ));
    }
    if r.system.params != c.params {
        return Err("the solver's parameters differ from the instance's".into());
    }
    check_inputs(&r.system.inputs).map_err(|e| format!("held inputs: {}", e.0))?;
    check_state(&c.x, &c.params).map_err(|e| format!("state: {}", e.0))?;
    let s = &r.integrator.state;
    check_state(&s.x, &c.params).map_err(|e| format!("solver state: {}", e.0))?;
    let expected = solver_config(&at.experiment, c.real_time);
    if r.integrator.config != expected {
        return Err(format!(
            "solver settings {:?} are not the ones the FMU uses ({expected:?})",
            r.integrator.config
        ));
    }
    let start = at.experiment.start_time;
    if s.t < start {
        return Err(format!(
            "solver t = {} s is inconsistent with start t = {} s",
            Seconds(s.t),
            Seconds(start)
        ));
    }
    // The solver is at the FMU's clock or past it, with the step that covers the clock.
    let time = at.time;
    let slack = 1e-9 * time.abs().max(1.0);
    let covered = s.segment.as_ref().is_some_and(|g| g.t0 <= time + slack);
    if s.t < time - slack || (s.t > time + slack && !covered) {
        return Err(format!(
            "clock t = {} s is inconsistent with the solver at t = {} s",
            Seconds(time),
            Seconds(s.t)
        ));
    }
    // The solver's snapshot checked its segment and step size itself.
    Ok(())
}

#[cfg(test)]
mod tests {
    use crate::fmi::fmustate::{deserialize, serialize};
    use crate::fmi::instance::Core;

    fn running_core() -> (Core, String) {
        let (inst, guid) = crate::fmi::stepped_instance(0.9, 1.0);
        (inst.core.clone(), guid)
    }

    /// Every row an importer may set (an input, or a variable with an exact start) is held by
    /// an FMU state: a settable group the state does not hold fails here.
    #[test]
    fn the_state_holds_every_settable_declared_value() {
        use super::{restore, stored, STORED_LEN};
        use crate::fmi::valve::Valve;
        use crate::fmi::variables::{table, Binding, Causality, Initial};
        use crate::model::params::NP;
        use crate::model::state::{NI, NQ};
        use fmi_shell::Model;

        let mut v = <Valve as Model>::new();
        // distinct values, the Boolean realTime (the last) true
        let values: [f64; STORED_LEN] = std::array::from_fn(|i| {
            if i + 1 == STORED_LEN {
                1.0
            } else {
                1.0 + i as f64
            }
        });
        restore(&mut v, values);
        assert_eq!(stored(&v), values);
        let mut reached = 0;
        for row in table() {
            if row.causality != Causality::Input && row.initial != Initial::Exact {
                continue;
            }
            let (slot, held) = match row.binding {
                Binding::Param(k) => (k, v.params.get(k)),
                Binding::State(k) | Binding::Start(k) => (NP + k, v.start.get(k).copied()),
                Binding::Input(k) => (NP + NQ + k, v.inputs.get(k)),
                Binding::RealTime => (NP + NQ + NI, Some(f64::from(u8::from(v.real_time)))),
                b => panic!("{} ({b:?}) is settable but no FMU state holds it", row.name),
            };
            assert_eq!(held, values.get(slot).copied(), "{}", row.name);
            reached += 1;
        }
        // every parameter, input and state but the three masses (they follow from the
        // pressures), and the three start parameters
        assert_eq!(reached, STORED_LEN);
    }

    #[test]
    fn round_trip_is_exact() {
        let (core, guid) = running_core();
        let bytes = serialize(&core, &guid);
        assert_eq!(deserialize(&bytes, &guid), Ok(core));
    }

    #[test]
    fn every_truncation_and_every_flipped_byte_is_refused() {
        let (core, guid) = running_core();
        let bytes = serialize(&core, &guid);
        for n in 0..bytes.len() {
            let cut = bytes.get(..n).unwrap_or_default();
            assert!(deserialize(cut, &guid).is_err(), "truncated to {n}");
        }
        for i in 0..bytes.len() {
            let mut b = bytes.clone();
            if let Some(x) = b.get_mut(i) {
                *x ^= 0x5A;
            }
            assert!(deserialize(&b, &guid).is_err(), "byte {i} flipped");
        }
        assert!(deserialize(&bytes, "{another-fmu}").is_err());
    }
}
