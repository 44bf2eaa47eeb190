//! `Compressor`: a lumped single-cylinder reciprocating compressor of a truck air-brake system,
//! with its governor (`docs/compressor.md` gives the equations and where the values come
//! from). Delivery is swept volume times speed times a volumetric efficiency that falls with
//! the pressure ratio (clearance re-expansion), times a fill factor; the air leaves at the
//! polytropic compression temperature, partly cooled by the delivery line. The governor
//! unloads the compressor at the cut-out pressure and loads it again at the cut-in pressure,
//! judged at each communication point on the delivery pressure (an input, held over a step).
#![deny(
    clippy::unwrap_used,
    clippy::panic,
    clippy::indexing_slicing,
    clippy::undocumented_unsafe_blocks
)]

use fmi_shell::model::{DefaultExperiment, Info, Log, Restore, StepRequest};
use fmi_shell::state::{Reader, StateError, Writer};
use fmi_shell::variable::{below_bounds, parameter_rows, Kind::*, ParamSpec, Variable};
use fmi_shell::{Causality as C, Initial as I, VarType, Variability as V};
use fmi_shell::{Experiment, Fail, Model, Violations};

/// Gas constant of air, J/(kg K).
const R_AIR: f64 = 287.0;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Binding {
    PDelivery,
    Speed,
    SigmaC,
    TC,
    Unloaded,
    Delivered,
    /// parameter `k` of [`Compressor::params`]
    Param(usize),
}

/// Parameter names, units, defaults, lower bounds and meanings, in value-reference order.
const PARAMS: [ParamSpec; 9] = [
    (
        "sweptVolume",
        "m3",
        360e-6,
        1e-6,
        "swept volume of the cylinder",
    ),
    (
        "clearanceRatio",
        "",
        0.05,
        0.0,
        "clearance volume over swept volume",
    ),
    (
        "polytropicExponent",
        "",
        1.3,
        1.0,
        "exponent of compression and re-expansion",
    ),
    (
        "fillFactor",
        "",
        0.85,
        0.01,
        "delivered over ideal mass per stroke: valve losses, suction heating, leakage",
    ),
    (
        "pSuction",
        "Pa",
        1e5,
        1e3,
        "suction pressure (the air filter's outlet)",
    ),
    ("TSuction", "K", 293.0, 100.0, "suction temperature"),
    (
        "lineCooling",
        "",
        0.7,
        0.0,
        "fraction of the compression's temperature rise the delivery line removes",
    ),
    (
        "pCutOut",
        "Pa",
        12.5e5,
        1e5,
        "delivery pressure at which the governor unloads the compressor",
    ),
    (
        "pCutIn",
        "Pa",
        11.0e5,
        1e5,
        "delivery pressure at which the governor loads it again",
    ),
];

#[derive(Clone, Debug, PartialEq)]
pub struct Compressor {
    pub p_delivery: f64,
    pub speed: f64,
    pub params: [f64; 9],
    pub unloaded: bool,
    pub delivered: f64,
}

impl Compressor {
    fn p(&self, k: usize) -> f64 {
        self.params.get(k).copied().unwrap_or(f64::NAN)
    }

    /// Delivered mass flow and temperature at the current delivery pressure and speed.
    pub fn delivery(&self) -> (f64, f64) {
        let [vs, eps, n, fill, ps, ts, cool, _, _] = self.params;
        let ratio = (self.p_delivery / ps).max(1.0);
        let eta_v = (1.0 - eps * (ratio.powf(1.0 / n) - 1.0)).max(0.0);
        let td = ts * ratio.powf((n - 1.0) / n);
        let flow =
            fill * eta_v * vs * self.speed.max(0.0) / std::f64::consts::TAU * ps / (R_AIR * ts);
        let t_c = ts + (td - ts) * (1.0 - cool);
        (if self.unloaded { 0.0 } else { flow }, t_c)
    }

    fn govern(&mut self) {
        if self.p_delivery >= self.p(7) {
            self.unloaded = true;
        } else if self.p_delivery <= self.p(8) {
            self.unloaded = false;
        }
    }

    fn broken(&self) -> Vec<String> {
        let mut out = below_bounds(&PARAMS, &self.params);
        for (k, max) in [(1, 0.5), (2, 1.4), (3, 1.0), (6, 1.0)] {
            // NaN is caught by the lower bounds above.
            if self.p(k) > max {
                out.push(format!(
                    "parameter {} = {} must be <= {max}",
                    PARAMS.get(k).map_or("?", |p| p.0),
                    self.p(k)
                ));
            }
        }
        if self.p(8) >= self.p(7) {
            out.push(format!(
                "parameter pCutIn = {} Pa must be below pCutOut = {} Pa",
                self.p(8),
                self.p(7)
            ));
        }
        out
    }
}

impl Model for Compressor {
    type Binding = Binding;
    type Cache = ();
    type Memo = ();
    type Error = Violations;

    const INFO: Info = Info {
        identifier: "Compressor",
        description: "Lumped single-cylinder reciprocating air compressor of a truck air-brake system, with clearance re-expansion, polytropic compression and a governor with unloader",
        author: env!("CARGO_PKG_AUTHORS"),
        version: env!("CARGO_PKG_VERSION"),
        license: env!("CARGO_PKG_LICENSE"),
        log_categories: &[],
        default_experiment: DefaultExperiment { start: 0.0, stop: 150.0, tolerance: 1e-6, step: 1e-2 },
        tolerance_range: (1e-12, 1e-2),
        state_magic: *b"COMPst\0\0",
        state_version: 1,
    };

    fn variables() -> Vec<Variable<Binding>> {
        let out = Variable::output;
        let mut p = Variable::real(
            Input,
            "pDelivery",
            0,
            6e5,
            "Pa",
            "delivery pressure (the valve's input chamber, p1)",
            Binding::PDelivery,
        );
        (p.min, p.nominal, p.display_unit) = (Some(0.0), Some(1e5), Some("bar"));
        let mut w = Variable::real(
            Input,
            "speed",
            1,
            1500.0 / 9.549_296_585_513_72,
            "rad/s",
            "crankshaft speed (engine-driven)",
            Binding::Speed,
        );
        (w.min, w.nominal, w.display_unit) = (Some(0.0), Some(100.0), Some("rpm"));
        let mut sigma = out(
            "sigmaC",
            2,
            "kg/s",
            "delivered mass flow (0 while unloaded)",
            Binding::SigmaC,
        );
        sigma.depends_on = vec!["pDelivery", "speed"];
        let mut t = out(
            "TC",
            3,
            "K",
            "temperature of the delivered air at the valve",
            Binding::TC,
        );
        t.depends_on = vec!["pDelivery"];
        let mut v = vec![p, w, sigma, t];
        let unloaded_text = "governor state: 1 = unloaded (no delivery), 0 = loaded";
        v.push(Variable::new(
            "unloaded",
            4,
            VarType::Integer,
            C::Output,
            V::Discrete,
            I::Calculated,
            None,
            "",
            unloaded_text,
            Binding::Unloaded,
        ));
        v.push(out(
            "mDelivered",
            5,
            "kg",
            "mass delivered since the start",
            Binding::Delivered,
        ));
        v.extend(parameter_rows(&PARAMS, 10, Binding::Param));
        v
    }

    fn new() -> Self {
        Compressor {
            p_delivery: 6e5,
            speed: 1500.0 / 9.549_296_585_513_72,
            params: PARAMS.map(|p| p.2),
            unloaded: false,
            delivered: 0.0,
        }
    }

    fn initialize(
        &mut self,
        _: &Experiment,
        _: &mut (),
        _: &mut Log<'_>,
    ) -> Result<(), Violations> {
        Violations::check(self.broken())?;
        self.delivered = 0.0;
        self.unloaded = false;
        self.govern();
        Ok(())
    }

    fn real(&self, b: Binding, _: &mut ()) -> f64 {
        match b {
            Binding::PDelivery => self.p_delivery,
            Binding::Speed => self.speed,
            Binding::SigmaC => self.delivery().0,
            Binding::TC => self.delivery().1,
            Binding::Delivered => self.delivered,
            Binding::Param(k) => self.p(k),
            Binding::Unloaded => {
                debug_assert!(false, "unloaded is an Integer");
                f64::NAN
            }
        }
    }

    fn integer(&self, b: Binding, _: &mut ()) -> i32 {
        debug_assert!(b == Binding::Unloaded, "{b:?} is not an Integer");
        i32::from(self.unloaded)
    }

    fn set_real(&mut self, b: Binding, value: f64) {
        match b {
            Binding::PDelivery => self.p_delivery = value,
            Binding::Speed => self.speed = value,
            Binding::Param(k) => {
                if let Some(slot) = self.params.get_mut(k) {
                    *slot = value;
                }
            }
            _ => {}
        }
    }

    fn step(
        &mut self,
        r: &StepRequest,
        _: &mut (),
        _: &mut Log<'_>,
    ) -> Result<(), Fail<Violations>> {
        // The governor judges the pressure at the communication point; the flow is then held.
        self.govern();
        self.delivered += self.delivery().0 * (r.to - r.from);
        Ok(())
    }

    fn write_state(&self, w: &mut Writer) {
        w.fs(&[self.p_delivery, self.speed, self.delivered]);
        w.fs(&self.params);
        w.b(u8::from(self.unloaded));
    }

    fn read_state(r: &mut Reader<'_>, at: &Restore) -> Result<Self, StateError> {
        let [p_delivery, speed, delivered] = r.fs::<3>("value")?;
        let params = r.fs::<9>("parameter")?;
        let unloaded = r.flag("unloaded")?;
        let c = Compressor {
            p_delivery,
            speed,
            params,
            unloaded,
            delivered,
        };
        if at.running() {
            if let Some(why) = c.broken().first() {
                return Err(StateError::Contents(why.clone()));
            }
        }
        Ok(c)
    }
}

/// The C functions of the binary.
#[cfg(feature = "fmi2")]
pub mod exports {
    fmi_shell::export_fmi2!(super::Compressor);
}
