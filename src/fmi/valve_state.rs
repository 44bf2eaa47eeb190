//! The valve's part of a serialised FMU state: parameters, start values, inputs, the state at
//! the clock and the integrator, every field checked when read back as strictly as the API
//! checks what it is given.

use super::valve::{solver_config, Running, Valve};
use crate::model::mode::{Mode, MvRegion, PvRegion};
use crate::model::params::{Params, NP};
use crate::model::state::{check_inputs, check_state, Inputs, NQ};
use crate::simulation::valve::NZ;
use crate::simulation::ValveSystem;
use crate::solver::integrator::{Controller, MODE_MEMORY};
use crate::solver::{Config, Integrator, IntegratorState, Method, Segment, Stats, StepControl};
use fmi_shell::state::{Reader, StateError, Writer, R};
use fmi_shell::{Phase, Restore};

fn write_mode(w: &mut Writer, m: Mode) {
    w.b(m.pv.index() as u8);
    w.b(m.mv.index() as u8);
}

fn read_mode(r: &mut Reader<'_>) -> R<Mode> {
    let pv = r.code(
        "piston region code",
        &[PvRegion::Seated, PvRegion::Open, PvRegion::AtStop],
    )?;
    let mv = r.code(
        "magnet valve region code",
        &[
            MvRegion::PulledIn,
            MvRegion::ExhaustOpening,
            MvRegion::BothOpen,
            MvRegion::InletClosing,
            MvRegion::Released,
        ],
    )?;
    Ok(Mode { pv, mv })
}

pub fn write(c: &Valve, w: &mut Writer) {
    w.fs(&c.params.to_array());
    w.fs(&c.start);
    w.fs(&c.inputs.d);
    w.f(c.inputs.u);
    w.fs(&c.x);
    w.fs(&c.ports);
    w.fs(&[c.circuit_step, c.circuit_next, c.circuit_handed]);
    write_mode(w, c.mode);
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
    let cfg = &r.integrator.config;
    w.b(cfg.method.code());
    w.fs(&[cfg.rtol, cfg.h_max, cfg.h_min_rel, cfg.chatter_dt_rel]);
    w.u(cfg.max_steps_per_call);
    w.u(u64::from(cfg.max_chatter_events));
    w.b(cfg.step_control.code());
    w.b(u8::from(cfg.mode_memory));
    let s = &r.integrator.state;
    w.f(s.t);
    w.fs(&s.x);
    w.fs(&s.z);
    write_mode(w, s.mode);
    w.f(s.h);
    w.fs(&[s.controller.h_old, s.controller.err_old]);
    w.b(u8::from(s.controller.first));
    w.b(u8::from(s.controller.rejected_last));
    w.b(u8::from(s.segment.is_some()));
    if let Some(g) = &s.segment {
        w.fs(&[g.t0, g.h, g.t_end]);
        w.fs(&g.y0);
        w.fs(&g.y1);
        for d in &g.dense {
            w.fs(d);
        }
        w.fs(&g.z0);
        w.fs(&g.z1);
        for d in &g.dense_z {
            w.fs(d);
        }
        write_mode(w, g.mode);
    }
    let st = &s.stats;
    for v in [
        st.steps,
        st.rejected,
        st.rhs,
        st.jacobians,
        st.lu,
        st.events,
    ] {
        w.u(v);
    }
    w.u(u64::from(s.chatter_count));
    w.f(s.last_event_t);
    w.u(u64::from(s.before_last_event.0));
    w.f(s.before_last_event.1);
    for entry in &s.mode_steps {
        w.b(u8::from(entry.is_some()));
        let (m, h) = entry.unwrap_or((s.mode, 0.0));
        write_mode(w, m);
        w.f(h);
    }
}

pub fn read(r: &mut Reader<'_>, at: &Restore) -> R<Valve> {
    let values: [f64; NP] = r.fs("parameter")?;
    let mut params = Params::default();
    for (slot, v) in params.slots_mut().into_iter().zip(values) {
        *slot = v;
    }
    let start: [f64; NQ] = r.fs("start value")?;
    let inputs = Inputs {
        d: r.fs("input")?,
        u: r.finite("U")?,
    };
    let x: [f64; NQ] = r.fs("state")?;
    let ports: [f64; NZ] = r.fs("mass through a port")?;
    let [circuit_step, circuit_next, circuit_handed] = r.fs("circuit port accounting")?;
    let mode = read_mode(r)?;
    let running = if r.flag("running")? {
        Some(read_running(r, &params)?)
    } else {
        None
    };
    let exchange = r.flag("model exchange")?;
    let valve = Valve {
        params,
        start,
        inputs,
        x,
        ports,
        circuit_step,
        circuit_next,
        circuit_handed,
        mode,
        running,
        exchange,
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
    let method = r.code("solver method code", &Method::ALL)?;
    let [rtol, h_max, h_min_rel, chatter_dt_rel] = [
        r.finite("rtol")?,
        r.f()?,
        r.finite("h_min_rel")?,
        r.finite("chatter_dt_rel")?,
    ];
    if !(rtol > 0.0 && rtol < 1.0) || h_max.is_nan() || h_max <= 0.0 {
        return Err(StateError::Contents("solver settings out of range".into()));
    }
    let max_steps_per_call = r.u()?;
    let max_chatter_events = r.u32("chatter limit")?;
    let step_control = r.code("step control code", &StepControl::ALL)?;
    let mode_memory = r.flag("mode memory")?;
    let config = Config {
        method,
        rtol,
        h_max,
        h_min_rel,
        max_steps_per_call,
        max_chatter_events,
        chatter_dt_rel,
        step_control,
        mode_memory,
    };
    let t = r.finite("solver time")?;
    let sx: [f64; NQ] = r.fs("solver state")?;
    let sz: [f64; NZ] = r.fs("solver quadrature")?;
    let smode = read_mode(r)?;
    let h = r.finite("step size")?;
    let [h_old, err_old] = r.fs::<2>("controller")?;
    let controller = Controller {
        h_old,
        err_old,
        first: r.flag("controller first")?,
        rejected_last: r.flag("controller rejected")?,
    };
    let segment = if r.flag("segment")? {
        let [t0, sh, t_end] = r.fs::<3>("segment time")?;
        Some(Segment {
            t0,
            h: sh,
            t_end,
            y0: r.fs("segment")?,
            y1: r.fs("segment")?,
            dense: [r.fs("segment")?, r.fs("segment")?, r.fs("segment")?],
            z0: r.fs("segment quadrature")?,
            z1: r.fs("segment quadrature")?,
            dense_z: [
                r.fs("segment quadrature")?,
                r.fs("segment quadrature")?,
                r.fs("segment quadrature")?,
            ],
            mode: read_mode(r)?,
        })
    } else {
        None
    };
    let stats = Stats {
        steps: r.u()?,
        rejected: r.u()?,
        rhs: r.u()?,
        jacobians: r.u()?,
        lu: r.u()?,
        events: r.u()?,
    };
    let chatter_count = r.u32("chatter count")?;
    let last_event_t = r.f()?;
    let before_count = r.u32("chatter count")?;
    let before_t = r.f()?;
    if last_event_t.is_nan() || before_t.is_nan() {
        return Err(StateError::Contents("last event time is NaN".into()));
    }
    let mut mode_steps = [None; MODE_MEMORY];
    for slot in mode_steps.iter_mut() {
        let used = r.flag("mode step")?;
        let m = read_mode(r)?;
        let h = r.finite("mode step size")?;
        *slot = used.then_some((m, h));
    }
    Ok(Running {
        system: ValveSystem::new(params.clone(), sys_inputs),
        integrator: Integrator {
            config,
            state: IntegratorState {
                t,
                x: sx,
                z: sz,
                mode: smode,
                h,
                controller,
                segment,
                stats,
                chatter_count,
                last_event_t,
                before_last_event: (before_count, before_t),
                mode_steps,
            },
        },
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
    let expected = solver_config(&at.experiment);
    if r.integrator.config != expected {
        return Err(format!(
            "solver settings {:?} are not the ones the FMU uses ({expected:?})",
            r.integrator.config
        ));
    }
    let start = at.experiment.start_time;
    if s.t < start {
        return Err(format!(
            "solver t = {} s is inconsistent with start t = {start} s",
            s.t
        ));
    }
    // The solver is at the FMU's clock or past it, with the step that covers the clock.
    let time = at.time;
    let slack = 1e-9 * time.abs().max(1.0);
    let covered = s.segment.as_ref().is_some_and(|g| g.t0 <= time + slack);
    if s.t < time - slack || (s.t > time + slack && !covered) {
        return Err(format!(
            "clock t = {time} s is inconsistent with the solver at t = {} s",
            s.t
        ));
    }
    if let Some(g) = &s.segment {
        if !(g.h > 0.0 && g.t0 <= g.t_end && g.t_end <= g.t0 + g.h * (1.0 + 1e-12)) {
            return Err("solver segment inconsistent".into());
        }
    }
    if s.h < 0.0 {
        return Err(format!("solver step size {} is negative", s.h));
    }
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
