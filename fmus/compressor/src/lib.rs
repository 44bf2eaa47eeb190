//! `Compressor`: a lumped single-cylinder reciprocating compressor of a truck air-brake system,
//! with its governor (`docs/compressor.md` gives the equations and where the values come
//! from). Delivery is swept volume times speed times a volumetric efficiency that falls with
//! the pressure ratio (clearance re-expansion), times a fill factor; the air leaves at the
//! polytropic compression temperature, partly cooled by the delivery line. The governor
//! unloads the compressor at the cut-out pressure and loads it again at the cut-in pressure,
//! judged at each communication point on the delivery pressure (an input, held over a step).

use fmi_shell::model::{Info, Log, Restore, StepRequest};
use fmi_shell::state::{Reader, StateError, Writer};
use fmi_shell::{Experiment, Fail, Model, Violations};

/// Gas constant of air, J/(kg K).
const R_AIR: f64 = 287.0;

model_fields::declare! {
    /// Where each of the compressor's variables lives.
    Compressor, pub enum Binding {
        /// What the compressor is driven by, held over each communication step.
        pub struct Inputs at 0 in (inputs) {
            p_delivery: Input "pDelivery" "Pa" = 6e5, min 0.0, nominal 1e5, display "bar"
                => "delivery pressure (the valve's input chamber, p1)";
            speed: Input "speed" "rad/s" = 1500.0 / 9.549_296_585_513_72, min 0.0, nominal 100.0,
                display "rpm" => "crankshaft speed (engine-driven)";
        }
        /// What it delivers ([`Compressor::outputs`]).
        pub struct Outputs at 2 from (outputs) {
            sigma_c: Output "sigmaC" "kg/s" depends [Inputs::p_delivery, Inputs::speed]
                => "delivered mass flow (0 while unloaded)";
            t_c: Output "TC" "K" depends [Inputs::p_delivery]
                => "temperature of the delivered air at the valve";
            unloaded: Output Integer "unloaded" ""
                => "governor state: 1 = unloaded (no delivery), 0 = loaded";
            delivered: Output "mDelivered" "kg" => "mass delivered since the start";
        }
        /// The compressor's parameters (`docs/compressor.md`).
        pub struct Params at 10 in (params) {
            swept_volume: Parameter "sweptVolume" "m3" = 360e-6, min 1e-6
                => "swept volume of the cylinder";
            clearance_ratio: Parameter "clearanceRatio" "" = 0.05, min 0.0, max 0.5
                => "clearance volume over swept volume";
            polytropic_exponent: Parameter "polytropicExponent" "" = 1.3, min 1.0, max 1.4
                => "exponent of compression and re-expansion";
            fill_factor: Parameter "fillFactor" "" = 0.85, min 0.01, max 1.0
                => "delivered over ideal mass per stroke: valve losses, suction heating, leakage";
            p_suction: Parameter "pSuction" "Pa" = 1e5, min 1e3, display "bar"
                => "suction pressure (the air filter's outlet)";
            t_suction: Parameter "TSuction" "K" = 293.0, min 100.0 => "suction temperature";
            line_cooling: Parameter "lineCooling" "" = 0.7, min 0.0, max 1.0
                => "fraction of the compression's temperature rise the delivery line removes";
            p_cut_out: Parameter "pCutOut" "Pa" = 12.5e5, min 1e5, display "bar"
                => "delivery pressure at which the governor unloads the compressor";
            p_cut_in: Parameter "pCutIn" "Pa" = 11.0e5, min 1e5, display "bar"
                => "delivery pressure at which the governor loads it again";
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Compressor {
    pub inputs: Inputs,
    pub params: Params,
    pub unloaded: bool,
    pub delivered: f64,
}

impl Compressor {
    /// Delivered mass flow and temperature at the current delivery pressure and speed.
    pub fn delivery(&self) -> (f64, f64) {
        let p = &self.params;
        let (n, ps, ts) = (p.polytropic_exponent, p.p_suction, p.t_suction);
        let ratio = (self.inputs.p_delivery / ps).max(1.0);
        let eta_v = (1.0 - p.clearance_ratio * (ratio.powf(1.0 / n) - 1.0)).max(0.0);
        let td = ts * ratio.powf((n - 1.0) / n);
        let flow = p.fill_factor * eta_v * p.swept_volume * self.inputs.speed.max(0.0)
            / std::f64::consts::TAU
            * ps
            / (R_AIR * ts);
        let t_c = ts + (td - ts) * (1.0 - p.line_cooling);
        (if self.unloaded { 0.0 } else { flow }, t_c)
    }

    fn govern(&mut self) {
        if self.inputs.p_delivery >= self.params.p_cut_out {
            self.unloaded = true;
        } else if self.inputs.p_delivery <= self.params.p_cut_in {
            self.unloaded = false;
        }
    }

    /// Its outputs now.
    fn outputs(&self) -> Outputs {
        let (sigma_c, t_c) = self.delivery();
        Outputs {
            sigma_c,
            t_c,
            unloaded: f64::from(u8::from(self.unloaded)),
            delivered: self.delivered,
        }
    }

    fn broken(&self) -> Vec<String> {
        // NaN breaks the declared bounds, so the relation below sees numbers.
        let mut out = self.params.violations();
        let p = &self.params;
        if p.p_cut_in >= p.p_cut_out {
            out.push(format!(
                "parameter pCutIn = {} Pa must be below pCutOut = {} Pa",
                p.p_cut_in, p.p_cut_out
            ));
        }
        out
    }
}

impl Model for Compressor {
    type Error = Violations;

    const INFO: Info = fmi_shell::info!(
        "Compressor",
        "Lumped single-cylinder reciprocating air compressor of a truck air-brake system, with clearance re-expansion, polytropic compression and a governor with unloader",
        *b"COMPst\0\0"
    )
    .experiment(0.0, 150.0, 1e-2)
    .state_version(2);

    fmi_shell::declared_values!();

    fn new() -> Self {
        Compressor {
            inputs: Inputs::start(),
            params: Params::start(),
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
        w.fs(&self.stored());
        w.f(self.delivered);
        w.b(u8::from(self.unloaded));
    }

    fn read_state(r: &mut Reader<'_>, at: &Restore) -> Result<Self, StateError> {
        let mut c = Compressor::new();
        c.restore(r.fs("declared value")?);
        (c.delivered, c.unloaded) = (r.finite("mDelivered")?, r.flag("unloaded")?);
        at.parameters(c.broken())?;
        Ok(c)
    }
}

/// The C functions of the binary.
#[cfg(feature = "fmi2")]
pub mod exports {
    fmi_shell::export_fmi2!(super::Compressor);
}
