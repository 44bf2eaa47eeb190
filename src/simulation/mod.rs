//! Running a scenario as a co-simulation master would, through the same co-simulation step
//! as `fmi2DoStep` ([`crate::solver::CoSimulation::step`]): inputs are held between
//! communication points, the solver may step past a point while they are held and moves back
//! to it when one changes there.

pub mod scenario;
pub mod valve;

use crate::model::outputs::OUTPUTS;
use crate::model::state::{q, State, NQ};
use crate::model::{evaluate, Mode};
use crate::solver::{CoSimulation, Config, Observed, Segment, Stats};
use scenario::Scenario;
pub use valve::ValveSystem;

/// How the master builds its communication grid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Grid {
    /// `t_n = n*h`, plus the input switching times
    Multiply(f64),
    /// `t += h`, plus the input switching times
    Accumulate(f64),
    /// only the input switching times and the stop time
    SwitchesOnly,
}

impl Grid {
    /// The communication points from 0 to `stop`, with `switches` merged in (a grid point
    /// within 1e-9 s of a switch is taken as the switch).
    pub fn points(&self, stop: f64, switches: &[f64]) -> Vec<f64> {
        let mut pts = vec![0.0];
        match *self {
            Grid::Multiply(h) => {
                let n = (stop / h).round() as u64;
                pts.extend((1..=n).map(|k| k as f64 * h));
            }
            Grid::Accumulate(h) => {
                let mut t = 0.0;
                while t + h <= stop * (1.0 + 1e-12) {
                    t += h;
                    pts.push(t);
                }
            }
            Grid::SwitchesOnly => {}
        }
        for &s in switches {
            match pts.iter_mut().find(|p| (**p - s).abs() < 1e-9) {
                Some(p) => *p = s,
                None => pts.push(s),
            }
        }
        if pts.last().is_none_or(|l| (l - stop).abs() > 1e-9) {
            pts.push(stop);
        }
        pts.sort_by(f64::total_cmp);
        pts.dedup();
        pts
    }
}

/// A crossing of a state through a level, located on the dense output.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crossing {
    pub t: f64,
    pub upward: bool,
}

/// What a run produced.
#[derive(Clone, Debug)]
pub struct Run {
    /// column names: `time`, the states, the outputs, `U`
    pub names: Vec<&'static str>,
    pub rows: Vec<Vec<f64>>,
    /// crossings of the probed state through the probed level
    pub crossings: Vec<Crossing>,
    /// the located events that stand: time, surface and direction
    pub events: Vec<(f64, usize, bool)>,
    pub stats: Stats,
    pub wall_seconds: f64,
}

impl Run {
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let k = self.names.iter().position(|n| *n == name)?;
        Some(self.rows.iter().filter_map(|r| r.get(k).copied()).collect())
    }

    /// Value of `name` at the communication point nearest `t`.
    pub fn value_at(&self, name: &str, t: f64) -> Option<f64> {
        let k = self.names.iter().position(|n| *n == name)?;
        self.rows
            .iter()
            .min_by(|a, b| {
                let da = (a.first().copied().unwrap_or(f64::NAN) - t).abs();
                let db = (b.first().copied().unwrap_or(f64::NAN) - t).abs();
                da.total_cmp(&db)
            })
            .and_then(|r| r.get(k).copied())
    }
}

/// Column names of a run.
pub fn column_names() -> Vec<&'static str> {
    let mut names = vec!["time"];
    names.extend(q::NAMES);
    names.extend(OUTPUTS.iter().map(|o| o.field.name));
    names.push("U");
    names
}

/// Run a scenario at relative tolerance `rtol` on the given communication grid, locating the
/// crossings of state `probe.0` through level `probe.1`.
pub fn run(
    scn: &Scenario,
    rtol: f64,
    grid: Grid,
    probe: Option<(usize, f64)>,
) -> Result<Run, String> {
    let config = Config {
        rtol,
        ..Config::default()
    };
    run_with(scn, config, grid, probe)
}

/// [`run`] with every solver setting given.
pub fn run_with(
    scn: &Scenario,
    config: Config,
    grid: Grid,
    probe: Option<(usize, f64)>,
) -> Result<Run, String> {
    let start = std::time::Instant::now();
    let p = scn.params()?;
    let violations = p.validate();
    if !violations.is_empty() {
        let msgs: Vec<String> = violations.iter().map(|v| v.message.clone()).collect();
        return Err(msgs.join("; "));
    }
    let x0 = scn.start_state(&p);
    let sys = ValveSystem::new(p, scn.inputs_at(0.0));
    let mode0 = sys.mode_of(&x0);
    let mut cosim = CoSimulation::new(sys, config, 0.0, x0, mode0);
    let points = grid.points(scn.stop_time, &scn.switch_times());
    let mut rows = Vec::with_capacity(points.len());
    let mut crossings: Vec<Crossing> = Vec::new();
    let mut events: Vec<(f64, usize, bool)> = Vec::new();
    rows.push(row(&cosim.system, 0.0, &x0, mode0));
    let mut t_prev = 0.0;
    for &t in points.iter().skip(1) {
        let inputs = scn.inputs_at(t_prev);
        let (x, mode, _) = cosim
            .step(&inputs, t_prev, t, scn.stop_time, |obs| {
                match (obs, probe) {
                    (Observed::Segment(seg), Some((k, level))) => {
                        level_crossings(seg, k, level, &mut crossings)
                    }
                    (Observed::Event(ev), _) => events.push((ev.t, ev.surface, ev.upward)),
                    (Observed::RolledBack(t0), _) => {
                        crossings.retain(|c| c.t <= t0);
                        events.retain(|e| e.0 <= t0);
                    }
                    _ => {}
                }
            })
            .map_err(|e| e.to_string())?;
        rows.push(row(&cosim.system, t, &x, mode));
        t_prev = t;
    }
    let integ = &cosim.integrator;
    Ok(Run {
        names: column_names(),
        rows,
        crossings,
        events,
        stats: integ.state.stats,
        wall_seconds: start.elapsed().as_secs_f64(),
    })
}

fn row(sys: &ValveSystem, t: f64, x: &State, mode: Mode) -> Vec<f64> {
    let e = evaluate(&sys.params, x, &sys.inputs.d, sys.inputs.u, mode);
    let mut r = Vec::with_capacity(NQ + OUTPUTS.len() + 2);
    r.push(t);
    r.extend_from_slice(x);
    r.extend(OUTPUTS.iter().map(|o| (o.get)(&e)));
    r.push(sys.inputs.u);
    r
}

/// Crossings of `x[k]` through `level` within a segment, located on its dense output.
fn level_crossings<Mo, const Z: usize>(
    seg: &Segment<NQ, Mo, Z>,
    k: usize,
    level: f64,
    out: &mut Vec<Crossing>,
) {
    let g = |t: f64| seg.at(t).get(k).copied().unwrap_or(0.0) - level;
    let n = 8;
    let dt = (seg.t_end - seg.t0) / n as f64;
    let mut ta = seg.t0;
    let mut ga = g(ta);
    for i in 1..=n {
        let tb = if i == n {
            seg.t_end
        } else {
            seg.t0 + i as f64 * dt
        };
        let gb = g(tb);
        if ga != 0.0 && gb != 0.0 && (ga > 0.0) != (gb > 0.0) {
            let (t, _) = crate::solver::events::illinois(g, ta, tb, 1e-14 * tb.abs().max(1.0));
            out.push(Crossing {
                t,
                upward: gb > 0.0,
            });
        }
        ta = tb;
        ga = gb;
    }
}

/// Largest deviation of column `var` of `run` from `reference` on the same grid, relative to
/// the reference's range, forgiving a time shift of up to `shift` seconds: a point counts only
/// by how much it exceeds `shift` times the reference's local slope. A valve that snaps open
/// from nanometres moves p2 at 1.3e7 Pa/s, where a microsecond shift of the opening is bars of
/// pointwise difference but no loss of accuracy anywhere else.
pub fn deviation(run: &Run, reference: &Run, var: &str, shift: f64) -> Option<f64> {
    let a = run.column(var)?;
    let b = reference.column(var)?;
    let t = reference.column("time")?;
    if a.len() != b.len() || b.len() < 3 {
        return None;
    }
    let hi = b.iter().copied().fold(f64::MIN, f64::max);
    let lo = b.iter().copied().fold(f64::MAX, f64::min);
    let range = (hi - lo).max(f64::MIN_POSITIVE);
    let slope = |i: usize| -> f64 {
        let lo = i.saturating_sub(1);
        let hi = (i + 1).min(b.len() - 1);
        (lo..hi)
            .filter_map(|k| {
                let (b0, b1, t0, t1) = (b.get(k)?, b.get(k + 1)?, t.get(k)?, t.get(k + 1)?);
                Some(((b1 - b0) / (t1 - t0)).abs())
            })
            .fold(0.0, f64::max)
    };
    let worst = a
        .iter()
        .zip(b.iter())
        .enumerate()
        .map(|(i, (x, y))| ((x - y).abs() - shift * slope(i)).max(0.0))
        .fold(0.0, f64::max);
    Some(worst / range)
}
