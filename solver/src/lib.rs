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
pub mod snapshot;

pub use cosim::{CoSimulation, Driven, StepReport};
pub use integrator::{
    Config, Event, Integrator, IntegratorState, Method, Observed, Segment, SolverError, Stats,
    StepControl,
};

use std::fmt::Debug;

/// What the integrator needs of a hybrid ODE `x' = f(x, mode)` with `M` located surfaces and
/// `Q` quadratures `z' = g(x, mode)`.
///
/// Inputs are held by the implementor, constant over a call of the integrator: the system is
/// autonomous within a step.
///
/// Quadratures are integrals of functions of the state on which nothing depends (a mass
/// through a port). The solver carries them along with the same stages, as the components of
/// an augmented ODE whose Jacobian has zero columns for them: a linear relation between `x`
/// and `z` that the ODE keeps (a mass balance) then holds to round-off. They take no part in
/// the error norm, the step size or the linear algebra of `x`, which is stepped exactly as
/// without them.
pub trait System<const N: usize, const M: usize, const Q: usize = 0> {
    /// The discrete part of the state, fixed within a step.
    type Mode: Copy + PartialEq + Debug;

    /// `f(x, mode)`.
    fn rhs(&self, x: &[f64; N], mode: Self::Mode) -> [f64; N];

    /// `f(x, mode)` and its Jacobian `J[i][j] = df_i/dx_j`.
    fn rhs_and_jacobian(&self, x: &[f64; N], mode: Self::Mode) -> ([f64; N], [[f64; N]; N]);

    /// `f(x, mode)` and the quadratures' integrands `g(x, mode)`, in one evaluation.
    fn rhs_and_quadratures(&self, x: &[f64; N], mode: Self::Mode) -> ([f64; N], [f64; Q]) {
        (self.rhs(x, mode), [0.0; Q])
    }

    /// [`System::rhs_and_jacobian`] with `g` and its gradients `dg_k/dx_j`.
    #[allow(clippy::type_complexity)]
    fn rhs_jacobian_and_quadratures(
        &self,
        x: &[f64; N],
        mode: Self::Mode,
    ) -> ([f64; N], [[f64; N]; N], [f64; Q], [[f64; N]; Q]) {
        let (f, j) = self.rhs_and_jacobian(x, mode);
        (f, j, [0.0; Q], [[0.0; N]; Q])
    }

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
