//! The part's share of a serialised FMU state: its parameters, start values and inputs, the
//! state at the clock, the ports, each element's circuit accounting and the solver, each
//! checked when read back as strictly as the API checks what it is given.

use fmi_shell::error::Seconds;
use fmi_shell::state::{Reader, StateError, Writer, R};
use fmi_shell::{Model, Restore};
use hybrid_solver::CoSimulation;
use valve_model::gallery::{GalleryInputs, GalleryParams};
use valve_model::params::{Params, NP};

use crate::part::{solver_config, Account, Multi};
use crate::system::{GallerySystem, ModesBytes};
use hybrid_solver::snapshot::Codec;

fn write_inputs<const K: usize>(i: &GalleryInputs<K>, w: &mut Writer) {
    w.fs(&[i.sigma_c, i.t_c, i.t_env, i.p_env]);
    for e in &i.elements {
        w.fs(&[e.sigma_s, e.t_s, e.p_circuit, e.u]);
    }
}

fn read_inputs<const K: usize>(r: &mut Reader<'_>, what: &'static str) -> R<GalleryInputs<K>> {
    let mut i = GalleryInputs::<K>::default();
    [i.sigma_c, i.t_c, i.t_env, i.p_env] = r.fs(what)?;
    for e in &mut i.elements {
        [e.sigma_s, e.t_s, e.p_circuit, e.u] = r.fs(what)?;
    }
    Ok(i)
}

pub fn write<const K: usize, const N: usize, const M: usize, const Q: usize>(
    c: &Multi<K, N, M, Q>,
    w: &mut Writer,
) {
    let g = &c.gallery;
    w.fs(&[g.volume, g.surface, g.k, g.t0, c.p1_start]);
    for (p, s) in c.elements.iter().zip(&c.starts) {
        w.fs(&p.to_array());
        w.fs(s);
    }
    write_inputs(&c.inputs, w);
    w.fs(&c.x);
    ModesBytes::write(&c.modes, w);
    w.fs(&c.z);
    for a in &c.accounts {
        w.fs(&[a.step, a.next, a.handed]);
    }
    w.flag(c.running.is_some());
    if let Some(run) = &c.running {
        write_inputs(&run.system.inputs, w);
        w.flag(run.changing);
        w.part(&run.integrator.snapshot::<ModesBytes>());
    }
}

pub fn read<const K: usize, const N: usize, const M: usize, const Q: usize>(
    r: &mut Reader<'_>,
    at: &Restore,
) -> R<Multi<K, N, M, Q>> {
    let mut c = Multi::<K, N, M, Q>::new();
    let [volume, surface, k, t0, p1_start] = r.fs("gallery parameter")?;
    (c.gallery, c.p1_start) = (
        GalleryParams {
            volume,
            surface,
            k,
            t0,
        },
        p1_start,
    );
    for (p, s) in c.elements.iter_mut().zip(c.starts.iter_mut()) {
        let values: [f64; NP] = r.fs("element parameter")?;
        *p = Params::from_array(values);
        *s = r.fs("start pressure")?;
    }
    c.inputs = read_inputs(r, "input")?;
    c.x = r.fs("state")?;
    c.modes = ModesBytes::read(r)?;
    c.z = r.fs("mass through a port")?;
    for a in &mut c.accounts {
        let [step, next, handed] = r.fs("circuit port accounting")?;
        *a = Account { step, next, handed };
    }
    if r.flag("running")? {
        let held = read_inputs(r, "held input")?;
        let changing = r.flag("inputs changing")?;
        let integrator =
            hybrid_solver::Integrator::from_snapshot::<ModesBytes>(r.part("solver state")?)
                .map_err(|e| StateError::Part {
                    part: "solver state",
                    why: e.to_string(),
                })?;
        c.running = Some(CoSimulation {
            system: GallerySystem::new(c.model(), held),
            integrator,
            changing,
        });
    }
    check(&c, at)?;
    Ok(c)
}

/// A state is taken only if the API could have made it.
fn check<const K: usize, const N: usize, const M: usize, const Q: usize>(
    c: &Multi<K, N, M, Q>,
    at: &Restore,
) -> Result<(), StateError> {
    let bad = |why: String| Err(StateError::Contents(why));
    for (k, f) in valve_model::state::INPUTS.iter().enumerate() {
        for e in 0..K {
            let b = if crate::variables::SUPPLY_INPUTS.contains(&k) {
                crate::variables::Binding::Supply(k)
            } else {
                crate::variables::Binding::Input(e, k)
            };
            let v = c.real(b, &mut Default::default());
            if let Err(why) = f.admit(v) {
                return bad(why);
            }
        }
    }
    if (c.running.is_some()) != at.initialised() && at.phase != fmi_shell::Phase::Error {
        return bad(format!(
            "phase {:?} does not go with {} part",
            at.phase,
            if c.running.is_some() {
                "an initialised"
            } else {
                "a not initialised"
            }
        ));
    }
    let Some(run) = &c.running else {
        return Ok(());
    };
    at.parameters(c.violations())?;
    if run.system.model != c.model() {
        return bad("the solver's parameters differ from the part's".into());
    }
    let model = c.model();
    model
        .check(&c.x)
        .map_err(|e| StateError::Contents(format!("state: {}", e.0)))?;
    model
        .check(&run.integrator.state.x)
        .map_err(|e| StateError::Contents(format!("solver state: {}", e.0)))?;
    let expected = solver_config(&at.experiment);
    if run.integrator.config != expected {
        return bad(format!(
            "solver settings {:?} are not the ones the FMU uses ({expected:?})",
            run.integrator.config
        ));
    }
    let s = &run.integrator.state;
    let slack = 1e-9 * at.time.abs().max(1.0);
    let covered = s.segment.as_ref().is_some_and(|g| g.t0 <= at.time + slack);
    if s.t < at.time - slack || (s.t > at.time + slack && !covered) {
        return bad(format!(
            "clock t = {} s is inconsistent with the solver at t = {} s",
            Seconds(at.time),
            Seconds(s.t)
        ));
    }
    Ok(())
}
