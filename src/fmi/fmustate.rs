//! FMU states: a copy of an instance's [`Core`], and its serialised form: a versioned,
//! pointer-free little-endian byte format with a header (magic, version, GUID, payload length)
//! and a checksum, checked field by field when read back.

use super::instance::{Core, Phase, Running};
use crate::model::mode::{Mode, MvRegion, PvRegion};
use crate::model::params::{Params, NP};
use crate::model::state::{Inputs, NQ};
use crate::simulation::ValveSystem;
use crate::solver::integrator::Controller;
use crate::solver::integrator::MODE_MEMORY;
use crate::solver::{Config, Integrator, IntegratorState, Method, Segment, Stats, StepControl};

const MAGIC: &[u8; 8] = b"PVFMUst\0";
const VERSION: u32 = 3;

/// What `fmi2GetFMUstate` hands out: a tag to recognise our own pointers (first, so that it
/// can be checked alone), and the copy.
#[repr(C)]
pub struct FmuState {
    pub tag: u64,
    pub core: Core,
}

pub const TAG: u64 = 0x5056_414c_5645_5354;

struct Writer(Vec<u8>);

impl Writer {
    fn f(&mut self, x: f64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    fn fs(&mut self, xs: &[f64]) {
        for x in xs {
            self.f(*x);
        }
    }
    fn u(&mut self, x: u64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    fn b(&mut self, x: u8) {
        self.0.push(x);
    }
    fn mode(&mut self, m: Mode) {
        self.b(m.pv.index() as u8);
        self.b(m.mv.index() as u8);
    }
}

struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
}

type R<T> = Result<T, String>;

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> R<&'a [u8]> {
        let end = self.pos.checked_add(n).ok_or("length overflow")?;
        let s = self
            .buf
            .get(self.pos..end)
            .ok_or_else(|| format!("truncated at byte {} (needed {n} more)", self.pos))?;
        self.pos = end;
        Ok(s)
    }
    fn arr<const K: usize>(&mut self) -> R<[u8; K]> {
        let s = self.take(K)?;
        let mut a = [0u8; K];
        a.copy_from_slice(s);
        Ok(a)
    }
    fn f(&mut self) -> R<f64> {
        Ok(f64::from_le_bytes(self.arr()?))
    }
    fn finite(&mut self, what: &str) -> R<f64> {
        let x = self.f()?;
        if x.is_finite() {
            Ok(x)
        } else {
            Err(format!("{what} = {x} is not finite"))
        }
    }
    fn fs<const K: usize>(&mut self, what: &str) -> R<[f64; K]> {
        let mut a = [0.0; K];
        for x in a.iter_mut() {
            *x = self.finite(what)?;
        }
        Ok(a)
    }
    fn u(&mut self) -> R<u64> {
        Ok(u64::from_le_bytes(self.arr()?))
    }
    fn b(&mut self) -> R<u8> {
        Ok(self.arr::<1>()?[0])
    }
    fn flag(&mut self, what: &str) -> R<bool> {
        match self.b()? {
            0 => Ok(false),
            1 => Ok(true),
            v => Err(format!("{what} flag is {v}, expected 0 or 1")),
        }
    }
    fn mode(&mut self) -> R<Mode> {
        let pv = self.b()?;
        let mv = self.b()?;
        let pv = [PvRegion::Seated, PvRegion::Open, PvRegion::AtStop]
            .get(pv as usize)
            .copied()
            .ok_or_else(|| format!("piston region code {pv} out of range"))?;
        let mv = [
            MvRegion::PulledIn,
            MvRegion::ExhaustOpening,
            MvRegion::BothOpen,
            MvRegion::InletClosing,
            MvRegion::Released,
        ]
        .get(mv as usize)
        .copied()
        .ok_or_else(|| format!("magnet valve region code {mv} out of range"))?;
        Ok(Mode { pv, mv })
    }
}

/// FNV-1a, 64 bit: a checksum against corrupted buffers (not a security measure).
fn fnv1a(data: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in data {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

fn write_payload(c: &Core, w: &mut Writer) {
    w.b(c.phase as u8);
    w.fs(&c.params.to_array());
    w.fs(&c.start);
    w.fs(&c.inputs.d);
    w.f(c.inputs.u);
    w.f(c.tolerance);
    w.f(c.start_time);
    w.b(u8::from(c.stop_time.is_some()));
    w.f(c.stop_time.unwrap_or(0.0));
    w.f(c.time);
    w.fs(&c.x);
    w.mode(c.mode);
    w.f(c.last_successful_time);
    w.b(u8::from(c.terminated));
    w.b(u8::from(c.running.is_some()));
    if let Some(r) = &c.running {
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
        w.mode(s.mode);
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
            w.mode(g.mode);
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
            w.mode(m);
            w.f(h);
        }
    }
}

fn read_payload(r: &mut Reader<'_>) -> R<Core> {
    let code = r.b()?;
    let phase = Phase::from_code(code).ok_or_else(|| format!("phase code {code} out of range"))?;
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
    let tolerance = r.finite("tolerance")?;
    if !(tolerance > 0.0 && tolerance < 1.0) {
        return Err(format!("tolerance {tolerance} out of range"));
    }
    let start_time = r.finite("start time")?;
    let has_stop = r.flag("stop time")?;
    let stop = r.finite("stop time")?;
    let time = r.finite("time")?;
    let x: [f64; NQ] = r.fs("state")?;
    let mode = r.mode()?;
    let last_successful_time = r.finite("last successful time")?;
    let terminated = r.flag("terminated")?;
    let running = if r.flag("running")? {
        let sys_inputs = Inputs {
            d: r.fs("held input")?,
            u: r.finite("held U")?,
        };
        let changing = r.flag("inputs changing")?;
        let code = r.b()?;
        let method = Method::from_code(code)
            .ok_or_else(|| format!("solver method code {code} out of range"))?;
        let [rtol, h_max, h_min_rel, chatter_dt_rel] = [
            r.finite("rtol")?,
            r.f()?,
            r.finite("h_min_rel")?,
            r.finite("chatter_dt_rel")?,
        ];
        if !(rtol > 0.0 && rtol < 1.0) || h_max.is_nan() || h_max <= 0.0 {
            return Err("solver settings out of range".into());
        }
        let max_steps_per_call = r.u()?;
        let max_chatter_events =
            u32::try_from(r.u()?).map_err(|_| "chatter limit out of range".to_string())?;
        let code = r.b()?;
        let step_control = StepControl::from_code(code)
            .ok_or_else(|| format!("step control code {code} out of range"))?;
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
        let smode = r.mode()?;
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
                mode: r.mode()?,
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
        let chatter_count =
            u32::try_from(r.u()?).map_err(|_| "chatter count out of range".to_string())?;
        let last_event_t = r.f()?;
        let before_count =
            u32::try_from(r.u()?).map_err(|_| "chatter count out of range".to_string())?;
        let before_t = r.f()?;
        if last_event_t.is_nan() || before_t.is_nan() {
            return Err("last event time is NaN".into());
        }
        let mut mode_steps = [None; MODE_MEMORY];
        for slot in mode_steps.iter_mut() {
            let used = r.flag("mode step")?;
            let m = r.mode()?;
            let h = r.finite("mode step size")?;
            *slot = used.then_some((m, h));
        }
        Some(Running {
            system: ValveSystem::new(params.clone(), sys_inputs),
            integrator: Integrator {
                config,
                state: IntegratorState {
                    t,
                    x: sx,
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
    } else {
        None
    };
    let core = Core {
        phase,
        params,
        start,
        inputs,
        tolerance,
        start_time,
        stop_time: has_stop.then_some(stop),
        time,
        x,
        mode,
        running,
        last_successful_time,
        terminated,
    };
    check_contents(&core)?;
    Ok(core)
}

/// A state is taken only if the API itself could have made it: a forged buffer with a valid
/// checksum is refused with the reason, as `fmi2SetReal`, `fmi2SetupExperiment` and
/// `fmi2ExitInitializationMode` would refuse its values.
fn check_contents(c: &Core) -> R<()> {
    use crate::model::state::{check_inputs, check_state};
    let (lo, hi) = super::instance::TOLERANCE_RANGE;
    if !(lo..=hi).contains(&c.tolerance) {
        return Err(format!(
            "tolerance {:e} lies outside [{lo:e}, {hi:e}]",
            c.tolerance
        ));
    }
    check_inputs(&c.inputs).map_err(|e| e.0)?;
    if let Some(stop) = c.stop_time {
        if stop < c.start_time {
            return Err(format!(
                "stop time {stop} before start time {}",
                c.start_time
            ));
        }
    }
    let initialised = !matches!(c.phase, Phase::Instantiated | Phase::InitializationMode);
    if c.running.is_some() != initialised && c.phase != Phase::Error {
        return Err(format!(
            "phase {:?} does not go with {} solver",
            c.phase,
            if c.running.is_some() { "a" } else { "no" }
        ));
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
    let expected = Config {
        rtol: c.tolerance,
        ..Config::default()
    };
    if r.integrator.config != expected {
        return Err(format!(
            "solver settings {:?} are not the ones the FMU uses ({expected:?})",
            r.integrator.config
        ));
    }
    if !(c.time >= c.start_time && s.t >= c.start_time && c.last_successful_time <= c.time) {
        return Err(format!(
            "clock t = {} s, solver t = {} s, last successful t = {} s are inconsistent with start t = {} s",
            c.time, s.t, c.last_successful_time, c.start_time
        ));
    }
    // The solver is at the FMU's clock or past it, with the step that covers the clock.
    let slack = 1e-9 * c.time.abs().max(1.0);
    let covered = s.segment.as_ref().is_some_and(|g| g.t0 <= c.time + slack);
    if s.t < c.time - slack || (s.t > c.time + slack && !covered) {
        return Err(format!(
            "clock t = {} s is inconsistent with the solver at t = {} s",
            c.time, s.t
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

/// The serialised bytes of a core, for an FMU with this GUID.
pub fn serialize(core: &Core, guid: &str) -> Vec<u8> {
    let mut payload = Writer(Vec::with_capacity(1024));
    write_payload(core, &mut payload);
    let mut out = Vec::with_capacity(payload.0.len() + 80);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.0.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload.0);
    out.extend_from_slice(&fnv1a(&payload.0).to_le_bytes());
    out
}

/// Recompute the checksum of a serialised state whose payload was changed in place: what a
/// forger would do (the checksum guards against corruption, not forgery), for the fuzzer and
/// the tests that show the contents are checked on their own.
pub fn reseal(buf: &mut [u8]) {
    let n = buf.len();
    if n < 8 + 4 + 4 + 8 + 8 {
        return;
    }
    let glen = buf
        .get(12..16)
        .and_then(|b| <[u8; 4]>::try_from(b).ok())
        .map_or(0, |b| u32::from_le_bytes(b) as usize);
    let start = 16 + glen + 8;
    if start > n - 8 {
        return;
    }
    let sum = buf.get(start..n - 8).map_or(0, fnv1a);
    if let Some(tail) = buf.get_mut(n - 8..) {
        tail.copy_from_slice(&sum.to_le_bytes());
    }
}

/// Read bytes written by [`serialize`] for this GUID; every field is checked.
pub fn deserialize(buf: &[u8], guid: &str) -> R<Core> {
    let mut r = Reader { buf, pos: 0 };
    if r.take(8)? != MAGIC {
        return Err("not a serialised state of this FMU (bad magic)".into());
    }
    let version = u32::from_le_bytes(r.arr()?);
    if version != VERSION {
        return Err(format!(
            "serialised state has format version {version}, this FMU reads version {VERSION}"
        ));
    }
    let glen = u32::from_le_bytes(r.arr()?) as usize;
    let g = r.take(glen)?;
    if g != guid.as_bytes() {
        return Err(format!(
            "serialised state belongs to FMU {}, this is {guid}",
            String::from_utf8_lossy(g)
        ));
    }
    let len = usize::try_from(r.u()?).map_err(|_| "payload length out of range".to_string())?;
    let payload = r.take(len)?;
    let sum = u64::from_le_bytes(r.arr()?);
    if r.pos != buf.len() {
        return Err(format!(
            "{} trailing bytes after the serialised state",
            buf.len() - r.pos
        ));
    }
    if fnv1a(payload) != sum {
        return Err("checksum mismatch: the serialised state is corrupted".into());
    }
    let mut pr = Reader {
        buf: payload,
        pos: 0,
    };
    let core = read_payload(&mut pr)?;
    if pr.pos != payload.len() {
        return Err("payload longer than its fields".into());
    }
    Ok(core)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::instance::Instance;
    use crate::fmi::logger::Logger;

    fn running_core() -> (Core, String) {
        let mut inst = Instance::new(Logger::new(None, std::ptr::null_mut(), c"t".to_owned()));
        let ok = inst
            .setup_experiment(None, 0.0, Some(1.0))
            .and_then(|_| inst.enter_initialization_mode())
            .and_then(|_| inst.exit_initialization_mode())
            .and_then(|_| inst.do_step(0.0, 0.9));
        assert!(ok.is_ok(), "{ok:?}");
        (inst.core.clone(), inst.guid().to_string())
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
