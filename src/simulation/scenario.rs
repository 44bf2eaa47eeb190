//! Scenario files (`scenarios/*.json`): start state, parameters, inputs with their switching
//! times, span, and the check points a run must show. Read by the Rust tests, the Python tests
//! and the main job.

use crate::model::params::Params;
use crate::model::state::{start_with, Inputs, State, INPUTS};
use serde::Deserialize;
use std::collections::BTreeMap;

/// An input signal: a constant, or a periodic piecewise-constant table of
/// `[phase start, value]` rows.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(untagged)]
pub enum Signal {
    Constant(f64),
    Periodic { period: f64, steps: Vec<(f64, f64)> },
}

impl Signal {
    pub fn at(&self, t: f64) -> f64 {
        match self {
            Signal::Constant(v) => *v,
            Signal::Periodic { period, steps } => {
                let phase = t - (t / period + PHASE_EPS).floor() * period;
                let mut v = steps.first().map_or(0.0, |s| s.1);
                for (start, value) in steps {
                    if phase + PHASE_EPS * period >= *start {
                        v = *value;
                    }
                }
                v
            }
        }
    }

    /// Switching times in `(0, stop]`.
    pub fn switch_times(&self, stop: f64) -> Vec<f64> {
        let mut out = Vec::new();
        if let Signal::Periodic { period, steps } = self {
            let mut k = 0u64;
            loop {
                let base = k as f64 * period;
                if base > stop {
                    break;
                }
                for (start, _) in steps {
                    let t = base + start;
                    if t > 0.0 && t <= stop {
                        out.push(t);
                    }
                }
                k += 1;
            }
        }
        out
    }
}

/// Switching times are compared with this relative slack so a grid point built by repeated
/// addition still lands in the right phase.
const PHASE_EPS: f64 = 1e-9;

/// A check point: a number as MODEL.md prints it, judged to one unit of its last digit.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Check {
    Value {
        variable: String,
        time: f64,
        expected: String,
        unit: String,
    },
    FirstCrossing {
        variable: String,
        level: f64,
        expected: String,
    },
    LastCrossing {
        variable: String,
        level: f64,
        expected: String,
    },
    Max {
        variable: String,
        expected: String,
        unit: String,
        near: Option<f64>,
    },
    Min {
        variable: String,
        expected: String,
        unit: String,
    },
}

/// A printed figure: its value in SI units and one unit of its last digit.
pub fn printed(expected: &str, unit: &str) -> Result<(f64, f64), String> {
    let v: f64 = expected
        .parse()
        .map_err(|_| format!("check value {expected:?} is not a number"))?;
    let decimals = expected.split('.').nth(1).map_or(0, str::len);
    let factor = match unit {
        "bar" => 1e5,
        "K" | "s" | "" => 1.0,
        other => return Err(format!("unknown check unit {other:?}")),
    };
    Ok((v * factor, 10f64.powi(-(decimals as i32)) * factor))
}

/// A scenario as stored.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct Scenario {
    pub name: String,
    pub title: String,
    #[serde(default)]
    pub description: String,
    pub stop_time: f64,
    /// `p1, p2, p3, xPV, vPV, xMV, vMV, I`; masses follow from the start temperatures
    pub start: BTreeMap<String, f64>,
    #[serde(default)]
    pub parameters: BTreeMap<String, f64>,
    pub inputs: BTreeMap<String, Signal>,
    #[serde(default)]
    pub checks: Vec<Check>,
}

const START_NAMES: [&str; 8] = ["p1", "p2", "p3", "xPV", "vPV", "xMV", "vMV", "I"];

impl Scenario {
    pub fn from_json(text: &str) -> Result<Self, String> {
        let s: Scenario = serde_json::from_str(text).map_err(|e| e.to_string())?;
        s.params()?;
        for k in s.start.keys() {
            if !START_NAMES.contains(&k.as_str()) {
                return Err(format!("unknown start value {k:?}"));
            }
        }
        for k in s.inputs.keys() {
            if !INPUTS.iter().any(|i| i.name == k.as_str()) {
                return Err(format!("unknown input {k:?}"));
            }
        }
        Ok(s)
    }

    pub fn load(path: &std::path::Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Self::from_json(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Defaults with the scenario's overrides.
    pub fn params(&self) -> Result<Params, String> {
        let mut p = Params::default();
        for (k, v) in &self.parameters {
            if !p.set_named(k, *v) {
                return Err(format!("unknown parameter {k:?}"));
            }
        }
        Ok(p)
    }

    pub fn start_state(&self, p: &Params) -> State {
        start_with(p, |k| self.start.get(k).copied())
    }

    /// Inputs in force at `t` (held until the next switch).
    pub fn inputs_at(&self, t: f64) -> Inputs {
        let mut i = Inputs::default();
        for (k, spec) in INPUTS.iter().enumerate() {
            if let Some(s) = self.inputs.get(spec.name) {
                i.set(k, s.at(t));
            }
        }
        i
    }

    /// Every input switching time in `(0, stop]`, sorted.
    pub fn switch_times(&self) -> Vec<f64> {
        let mut v: Vec<f64> = self
            .inputs
            .values()
            .flat_map(|s| s.switch_times(self.stop_time))
            .collect();
        v.sort_by(f64::total_cmp);
        v.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        v
    }
}

/// A check point judged on a run: what was printed and what the run shows, in SI units.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    pub label: String,
    pub expected: f64,
    pub actual: f64,
    /// one unit of the printed figure's last digit
    pub last_digit: f64,
    /// how many units of the last digit apart
    pub units_off: f64,
    /// whether the quantity is a time
    pub is_time: bool,
}

impl Check {
    /// Judge this check on a run (whose crossings were probed on the check's variable).
    pub fn outcome(&self, run: &super::Run) -> Result<Outcome, String> {
        let missing = |v: &str| format!("run has no column {v:?}");
        let (label, (expected, last_digit), actual, is_time) = match self {
            Check::Value {
                variable,
                time,
                expected,
                unit,
            } => (
                format!("{variable}({time} s)"),
                printed(expected, unit)?,
                run.value_at(variable, *time)
                    .ok_or_else(|| missing(variable))?,
                false,
            ),
            Check::FirstCrossing {
                variable,
                level,
                expected,
            }
            | Check::LastCrossing {
                variable,
                level,
                expected,
            } => {
                let first = matches!(self, Check::FirstCrossing { .. });
                let found = if first {
                    run.crossings.first()
                } else {
                    run.crossings.last()
                };
                (
                    format!(
                        "{variable} {} crosses {level}",
                        if first { "first" } else { "last" }
                    ),
                    printed(expected, "s")?,
                    found
                        .map(|c| c.t)
                        .ok_or_else(|| format!("{variable} never crosses {level}"))?,
                    true,
                )
            }
            Check::Max {
                variable,
                expected,
                unit,
                ..
            }
            | Check::Min {
                variable,
                expected,
                unit,
            } => {
                let col = run.column(variable).ok_or_else(|| missing(variable))?;
                let (label, extreme) = if matches!(self, Check::Max { .. }) {
                    ("max", col.into_iter().fold(f64::NEG_INFINITY, f64::max))
                } else {
                    ("min", col.into_iter().fold(f64::INFINITY, f64::min))
                };
                (
                    format!("{label} {variable}"),
                    printed(expected, unit)?,
                    extreme,
                    false,
                )
            }
        };
        Ok(Outcome {
            label,
            expected,
            actual,
            last_digit,
            units_off: (actual - expected).abs() / last_digit,
            is_time,
        })
    }

    /// The state a crossing check probes, with its level.
    pub fn probe(&self) -> Option<(&str, f64)> {
        match self {
            Check::FirstCrossing {
                variable, level, ..
            }
            | Check::LastCrossing {
                variable, level, ..
            } => Some((variable.as_str(), *level)),
            _ => None,
        }
    }
}

impl Scenario {
    /// The crossing probe of this scenario's checks, as a state index and level.
    pub fn probe(&self) -> Option<(usize, f64)> {
        self.checks.iter().find_map(|c| {
            let (name, level) = c.probe()?;
            let k = crate::model::state::q::NAMES
                .iter()
                .position(|n| *n == name)?;
            Some((k, level))
        })
    }
}
