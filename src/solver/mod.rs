//! Stiff hybrid integrator: a Rosenbrock method (Rodas5P by default, RODAS4 as well) fed the exact
//! Jacobian, with error control, located events on the dense output, and communication
//! points reached exactly.
//!
//! The solver knows nothing of valves: a model enters through [`System`].

pub mod cosim;
pub mod events;
pub mod integrator;
pub mod lu;
pub mod rodas;

pub use cosim::{CoSimulation, Driven, StepReport};
pub use integrator::{
    Config, Event, Integrator, IntegratorState, Method, Observed, Segment, SolverError, Stats,
    StepControl,
};

use std::fmt::Debug;

/// What the integrator needs of a hybrid ODE `x' = f(x, mode)` with `M` located surfaces.
///
/// Inputs are held by the implementor, constant over a call of the integrator: the system is
/// autonomous within a step.
pub trait System<const N: usize, const M: usize> {
    /// The discrete part of the state, fixed within a step.
    type Mode: Copy + PartialEq + Debug;

    /// `f(x, mode)`.
    fn rhs(&self, x: &[f64; N], mode: Self::Mode) -> [f64; N];

    /// `f(x, mode)` and its Jacobian `J[i][j] = df_i/dx_j`.
    fn rhs_and_jacobian(&self, x: &[f64; N], mode: Self::Mode) -> ([f64; N], [[f64; N]; N]);

    /// The located event indicators (continuous in `x`; linear ones are cheapest).
    fn indicators(&self, x: &[f64; N]) -> [f64; M];

    /// Which side of surface `k` the mode assumes (true: indicator > 0).
    fn mode_side(&self, mode: Self::Mode, k: usize) -> bool;

    /// The mode after surface `k` is crossed upwards (`upward`) or downwards.
    fn mode_after(&self, mode: Self::Mode, k: usize, upward: bool) -> Self::Mode;

    /// Whether `x` is physically valid; a reason if not.
    fn check(&self, x: &[f64; N]) -> Result<(), String>;

    /// [`System::check`] without the reason, for the hot path (no message is made).
    fn is_valid(&self, x: &[f64; N]) -> bool {
        self.check(x).is_ok()
    }

    /// Absolute tolerance of each component for a relative tolerance `rtol`.
    fn atol(&self, rtol: f64) -> [f64; N];

    /// Name of surface `k` for messages.
    fn surface_name(&self, k: usize) -> String {
        format!("surface {k}")
    }
}
