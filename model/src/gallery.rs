//! Several valve elements on one inlet gallery: the multi-circuit protection valve of which
//! the paper's valve is one element ("the number of these valve elements is the same as the
//! number of independent circuits").
//!
//! Each element is the model of record ([`evaluate_with`]) with its own parameters, and its
//! input chamber is the gallery: one chamber 1 that all elements share, of the gallery's own
//! volume, surface and heat-transfer coefficient. An element keeps its output and control
//! chambers, its piston, its magnet valve and its circuit port.
//!
//! The gallery's balances are the model of record's chamber-1 balances summed over the
//! elements: `dm1/dt = sigmaC - sum(sigmaPV_i + sigmaMVin_i)` and `dU1/dt = cp*sigmaC*TC -
//! sum(H(sigmaPV_i) + H(sigmaMVin_i)) + Q1`, and `dp1/dt = (kappa-1)/V1 * dU1/dt`. Both are
//! linear in the flows, so each element is evaluated with chamber 1 of the gallery's volume,
//! the first element carrying the supply and the gallery's heat transfer and the others
//! neither (`sigmaC = 0`, `k1 = 0`); summing their `dm1` and `dp1` (and the rows and columns
//! of their Jacobians) gives the gallery's exactly.
//!
//! The state is `[m1, p1]` of the gallery, then each element's own nine
//! (`m2, p2, m3, p3, xPV, vPV, xMV, vMV, I`); the located indicators are each element's six
//! (strokes only), element after element; the mode is one [`Mode`] per element.

use super::equations::{evaluate_with, Evaluation};
use super::mode::Mode;
use super::orifice::Gas;
use super::params::Params;
use super::scalar::{Dual, Scalar};
use super::state::{check_state, d, is_valid, q, InvalidState, State, ND, NQ};
use super::surfaces::{self, N_LOCATED};

/// The states an element has of its own: all but chamber 1's.
pub const NE: usize = NQ - 2;

/// The gallery's states: `m1` and `p1`.
pub const NG: usize = 2;

/// The gallery: the shared input chamber.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GalleryParams {
    /// volume, m3 (the compressor's piping and the elements' input chambers)
    pub volume: f64,
    /// heat-transfer surface, m2
    pub surface: f64,
    /// heat-transfer coefficient, W/(m2 K)
    pub k: f64,
    /// start temperature, K
    pub t0: f64,
}

impl Default for GalleryParams {
    /// The single valve's input chamber (Table 1: `V1`, `A1`, `k1`, `T1_0`).
    fn default() -> Self {
        let p = Params::default();
        GalleryParams {
            volume: p.V1,
            surface: p.A1,
            k: p.k1,
            t0: p.T1_0,
        }
    }
}

/// What the gallery is driven by: the supply, the environment, and each element's circuit
/// port and magnet-valve voltage.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GalleryInputs<const K: usize> {
    /// compressor flow into the gallery, kg/s
    pub sigma_c: f64,
    /// its temperature, K
    pub t_c: f64,
    pub t_env: f64,
    pub p_env: f64,
    pub elements: [ElementInputs; K],
}

/// One element's inputs: its circuit port and its voltage.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElementInputs {
    /// flow out of the output chamber into the circuit (the port by flow), kg/s
    pub sigma_s: f64,
    /// temperature of a back-flow from the circuit, K
    pub t_s: f64,
    /// the circuit's pressure at the line's far end (the port by pressure), Pa
    pub p_circuit: f64,
    /// magnet valve voltage, V
    pub u: f64,
}

impl<const K: usize> Default for GalleryInputs<K> {
    /// The single valve's default inputs for every element.
    fn default() -> Self {
        Self::uniform(&super::state::Inputs::default())
    }
}

impl<const K: usize> GalleryInputs<K> {
    /// The single valve's inputs `i`, the supply's the part's and the rest every element's.
    pub fn uniform(i: &super::state::Inputs) -> Self {
        GalleryInputs {
            sigma_c: i.d[d::SIGMA_C],
            t_c: i.d[d::TC],
            t_env: i.d[d::TENV],
            p_env: i.d[d::PENV],
            elements: [ElementInputs {
                sigma_s: i.d[d::SIGMA_S],
                t_s: i.d[d::TS],
                p_circuit: i.d[d::P_CIRCUIT],
                u: i.u,
            }; K],
        }
    }
}

/// `K` elements on one gallery: each element's parameters as given, and as the model of
/// record evaluates them (chamber 1 the gallery's).
#[derive(Clone, Debug, PartialEq)]
pub struct Gallery<const K: usize> {
    pub gallery: GalleryParams,
    pub elements: [Params; K],
    /// each element's parameters with chamber 1 the gallery: its volume, and for the first
    /// its surface and coefficient (the others transfer no heat from it)
    views: [Params; K],
    gas: [Gas; K],
}

impl<const K: usize> Gallery<K> {
    pub fn new(gallery: GalleryParams, elements: [Params; K]) -> Self {
        let mut views = elements.clone();
        for (i, v) in views.iter_mut().enumerate() {
            v.V1 = gallery.volume;
            v.T1_0 = gallery.t0;
            (v.A1, v.k1) = if i == 0 {
                (gallery.surface, gallery.k)
            } else {
                (gallery.surface, 0.0)
            };
        }
        let gas = views.each_ref().map(|p| Gas::new(p.kappa, p.R));
        Gallery {
            gallery,
            elements,
            views,
            gas,
        }
    }

    /// Element `i`'s parameters as the model of record evaluates them.
    pub fn view(&self, i: usize) -> Option<&Params> {
        self.views.get(i)
    }

    /// Element `i`'s state as the model of record's: the gallery's `m1`, `p1`, then its own.
    pub fn element_state<const N: usize>(x: &[f64; N], i: usize) -> State {
        let mut s = [0.0; NQ];
        let own = x.iter().skip(NG + NE * i).take(NE);
        for (slot, v) in s.iter_mut().zip(x.iter().take(NG).chain(own)) {
            *slot = *v;
        }
        s
    }

    /// Element `i`'s disturbances and voltage as the model of record's: the supply only for
    /// the first element.
    pub fn element_inputs(inputs: &GalleryInputs<K>, i: usize) -> ([f64; ND], f64) {
        let e = inputs.elements.get(i).copied().unwrap_or(ElementInputs {
            sigma_s: 0.0,
            t_s: inputs.t_env,
            p_circuit: inputs.p_env,
            u: 0.0,
        });
        let sigma_c = if i == 0 { inputs.sigma_c } else { 0.0 };
        let mut dist = [0.0; ND];
        for (k, slot) in dist.iter_mut().enumerate() {
            *slot = match k {
                d::SIGMA_C => sigma_c,
                d::TC => inputs.t_c,
                d::SIGMA_S => e.sigma_s,
                d::TS => e.t_s,
                d::TENV => inputs.t_env,
                d::PENV => inputs.p_env,
                _ => e.p_circuit,
            };
        }
        (dist, e.u)
    }

    /// The model of record's evaluation of element `i` at the gallery's state `x`.
    pub fn evaluate_element<S: Scalar, const N: usize>(
        &self,
        x: &[S; N],
        inputs: &GalleryInputs<K>,
        modes: &[Mode; K],
        i: usize,
    ) -> Option<Evaluation<S>> {
        let mut s = [S::cst(0.0); NQ];
        let own = x.iter().skip(NG + NE * i).take(NE);
        for (slot, v) in s.iter_mut().zip(x.iter().take(NG).chain(own)) {
            *slot = *v;
        }
        self.evaluate_element_own(&s, inputs, modes, i)
    }

    /// The model of record's evaluation of element `i` at its own state `s` (the gallery's
    /// `m1`, `p1`, then the element's nine).
    pub fn evaluate_element_own<S: Scalar>(
        &self,
        s: &[S; NQ],
        inputs: &GalleryInputs<K>,
        modes: &[Mode; K],
        i: usize,
    ) -> Option<Evaluation<S>> {
        let (p, gas, mode) = (self.views.get(i)?, self.gas.get(i)?, *modes.get(i)?);
        let (dist, u) = Self::element_inputs(inputs, i);
        Some(evaluate_with(p, gas, s, &dist.map(S::cst), S::cst(u), mode))
    }

    /// `dx/dt`: the gallery's balances summed over the elements, each element's own states'
    /// derivatives as the model of record gives them.
    pub fn rhs<S: Scalar, const N: usize>(
        &self,
        x: &[S; N],
        inputs: &GalleryInputs<K>,
        modes: &[Mode; K],
    ) -> [S; N] {
        const {
            assert!(
                N == NG + NE * K,
                "a gallery's state is m1, p1 and nine per element"
            )
        };
        let mut f = [S::cst(0.0); N];
        for i in 0..K {
            let Some(e) = self.evaluate_element(x, inputs, modes, i) else {
                continue;
            };
            let (shared, own) = e.dq.split_at(NG);
            for (slot, v) in f.iter_mut().zip(shared) {
                *slot = *slot + *v;
            }
            for (slot, v) in f.iter_mut().skip(NG + NE * i).zip(own) {
                *slot = *v;
            }
        }
        f
    }

    /// `dx/dt` and its Jacobian: each element's exact Jacobian (dual numbers over its own
    /// eleven states) placed in the gallery's rows and columns, its chamber-1 rows summed.
    pub fn rhs_and_jacobian<const N: usize>(
        &self,
        x: &[f64; N],
        inputs: &GalleryInputs<K>,
        modes: &[Mode; K],
    ) -> ([f64; N], [[f64; N]; N]) {
        let (f, jac, _) = self.rhs_jacobian_and_vents(x, inputs, modes);
        (f, jac)
    }

    /// [`Gallery::rhs_and_jacobian`] with each element's flows out of the part (into its
    /// circuit, through its magnet valve's exhaust, through its leak) and their gradients in
    /// the gallery's state.
    #[allow(clippy::type_complexity)]
    pub fn rhs_jacobian_and_vents<const N: usize>(
        &self,
        x: &[f64; N],
        inputs: &GalleryInputs<K>,
        modes: &[Mode; K],
    ) -> ([f64; N], [[f64; N]; N], [[(f64, [f64; N]); 3]; K]) {
        const {
            assert!(
                N == NG + NE * K,
                "a gallery's state is m1, p1 and nine per element"
            )
        };
        let mut f = [0.0; N];
        let mut jac = [[0.0; N]; N];
        let mut vents = [[(0.0, [0.0; N]); 3]; K];
        for (i, out) in vents.iter_mut().enumerate() {
            let xd = Dual::<NQ>::vars(&Self::element_state(x, i), 0);
            let Some(e) = self.evaluate_element_own(&xd, inputs, modes, i) else {
                continue;
            };
            let place = |local: &[f64; NQ], global: &mut [f64; N], add: bool| {
                for (c, g) in local.iter().enumerate() {
                    if let Some(cell) = global.get_mut(Self::index(i, c)) {
                        *cell = if add { *cell + g } else { *g };
                    }
                }
            };
            for (r, fr) in e.dq.iter().enumerate() {
                let row = Self::index(i, r);
                let (Some(slot), Some(jrow)) = (f.get_mut(row), jac.get_mut(row)) else {
                    continue;
                };
                *slot += fr.v;
                place(&fr.d, jrow, true);
            }
            for (slot, flow) in out
                .iter_mut()
                .zip([e.sigma_s, e.sigma_mv_exh, e.sigma_leak])
            {
                slot.0 = flow.v;
                place(&flow.d, &mut slot.1, false);
            }
        }
        (f, jac, vents)
    }

    /// The located indicators, element after element ([`surfaces::located_indicators`]).
    pub fn indicators<const N: usize, const M: usize>(&self, x: &[f64; N]) -> [f64; M] {
        const { assert!(M == N_LOCATED * K, "six located surfaces per element") };
        let mut out = [0.0; M];
        for (i, p) in self.views.iter().enumerate() {
            let s = surfaces::located_indicators(&Self::element_state(x, i), p);
            for (slot, v) in out.iter_mut().skip(N_LOCATED * i).zip(s) {
                *slot = v;
            }
        }
        out
    }

    /// Which side of located surface `k` (element `k / 6`'s surface `k % 6`) the modes assume.
    pub fn mode_side(modes: &[Mode; K], k: usize) -> bool {
        modes
            .get(k / N_LOCATED)
            .is_some_and(|m| surfaces::mode_side(*m, k % N_LOCATED))
    }

    /// The modes after located surface `k` is crossed.
    pub fn mode_after(modes: &[Mode; K], k: usize, upward: bool) -> [Mode; K] {
        let mut out = *modes;
        if let Some(m) = out.get_mut(k / N_LOCATED) {
            *m = surfaces::mode_after_crossing(*m, k % N_LOCATED, upward);
        }
        out
    }

    /// The modes a state implies.
    pub fn modes_of<const N: usize>(&self, x: &[f64; N], inputs: &GalleryInputs<K>) -> [Mode; K] {
        std::array::from_fn(|i| {
            let (dist, u) = Self::element_inputs(inputs, i);
            let inputs = super::state::Inputs { d: dist, u };
            let p = self.views.get(i).cloned().unwrap_or_default();
            Mode::of_state(&Self::element_state(x, i), &inputs, &p)
        })
    }

    /// Every element's state physical (masses, pressures and temperatures positive and
    /// finite), with the element named.
    pub fn check<const N: usize>(&self, x: &[f64; N]) -> Result<(), InvalidState> {
        for (i, p) in self.views.iter().enumerate() {
            check_state(&Self::element_state(x, i), p)
                .map_err(|e| InvalidState(format!("element {}: {}", i + 1, e.0)))?;
        }
        Ok(())
    }

    /// [`Gallery::check`] without the reason.
    pub fn is_valid<const N: usize>(&self, x: &[f64; N]) -> bool {
        self.views
            .iter()
            .enumerate()
            .all(|(i, p)| is_valid(&Self::element_state(x, i), p))
    }

    /// The state at rest: the gallery at `p_gallery`, each element's output and control
    /// chambers at its pressures of `p2` and `p3`, its piston seated and its magnet valve
    /// released, masses from the start temperatures.
    pub fn start<const N: usize>(&self, p_gallery: f64, p2: [f64; K], p3: [f64; K]) -> [f64; N] {
        let mut x = [0.0; N];
        for (i, ((p, p2), p3)) in self.views.iter().zip(p2).zip(p3).enumerate() {
            let s =
                super::state::start_state(p, [p_gallery, p2, p3], [0.0, 0.0, p.xMVmax, 0.0, 0.0]);
            let (shared, own) = s.split_at(NG);
            if i == 0 {
                for (slot, v) in x.iter_mut().zip(shared) {
                    *slot = *v;
                }
            }
            for (slot, v) in x.iter_mut().skip(NG + NE * i).zip(own) {
                *slot = *v;
            }
        }
        x
    }

    /// Element `i`'s own state's index in the gallery's state: `q` one of `q::M2..=q::I`.
    pub const fn index(i: usize, q: usize) -> usize {
        if q < NG {
            q
        } else {
            NG + NE * i + q - NG
        }
    }

    /// The gallery pressure at which element `i`'s seated piston lifts with its output and
    /// control chambers at `p2` and `p3` (MODEL.md: `(p1 - p3)*pi/4*d1^2 + (p2 -
    /// p1)*pi/4*d2^2 = cPV*x0PV` solved for `p1`).
    pub fn opening_pressure(&self, i: usize, p2: f64, p3: f64) -> Option<f64> {
        let p = self.elements.get(i)?;
        let (a1, a2) = (
            std::f64::consts::PI / 4.0 * p.d1 * p.d1,
            std::f64::consts::PI / 4.0 * p.d2 * p.d2,
        );
        Some((p.cPV * p.x0PV + p3 * a1 - p2 * a2) / (a1 - a2))
    }
}

/// The indices of an element's own states in [`q`] order.
pub const OWN: [usize; NE] = [
    q::M2,
    q::P2,
    q::M3,
    q::P3,
    q::XPV,
    q::VPV,
    q::XMV,
    q::VMV,
    q::I,
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::{start_with, Inputs};

    const N1: usize = NG + NE;
    const N3: usize = NG + 3 * NE;

    /// One element on a gallery of the single valve's input chamber is the single valve, to
    /// the bit, in every hybrid mode the fill-up passes and with the magnet valve on.
    #[test]
    fn one_element_is_the_single_valve() {
        let p = Params::default();
        let g = Gallery::new(GalleryParams::default(), [p.clone()]);
        let mut inputs = Inputs::default();
        inputs.d[d::SIGMA_S] = 1e-3;
        for (xpv, xmv, u) in [
            (0.0, p.xMVmax, 0.0),
            (1e-3, p.xMVmax, 0.0),
            (2e-3, 1e-4, 24.0),
        ] {
            let mut x = start_with(&p, |_| None);
            (x[q::XPV], x[q::XMV], x[q::I]) = (xpv, xmv, u / p.Rel);
            inputs.u = u;
            let mode = Mode::of_state(&x, &inputs, &p);
            let single = crate::jacobian::rhs_and_jacobian(&p, &x, &inputs.d, inputs.u, mode);
            let gi = GalleryInputs::<1>::uniform(&inputs);
            let xs: [f64; N1] = x;
            let (f, jac) = g.rhs_and_jacobian(&xs, &gi, &[mode]);
            assert_eq!(f, single.0);
            assert_eq!(jac, single.1);
            let plain = crate::equations::rhs(&p, &x, &inputs.d, inputs.u, mode);
            assert_eq!(g.rhs(&xs, &gi, &[mode]), plain);
            let ind: [f64; N_LOCATED] = g.indicators(&xs);
            assert_eq!(ind, surfaces::located_indicators(&x, &p));
        }
    }

    /// Three elements: the gallery loses what each element's chamber 1 loses, each element's
    /// own states move as the model of record's, and the Jacobian is the rhs's derivative.
    #[test]
    fn the_gallery_sums_its_elements() {
        let mut ps = [Params::default(), Params::default(), Params::default()];
        ps[1].x0PV = 0.010;
        ps[2].d2 = 0.010;
        let gp = GalleryParams {
            volume: 2e-3,
            ..GalleryParams::default()
        };
        let g = Gallery::new(gp, ps);
        let mut x: [f64; N3] = g.start(8e5, [6e5, 7e5, 1e5], [1e5; 3]);
        x[Gallery::<3>::index(0, q::XPV)] = 1e-3;
        x[Gallery::<3>::index(1, q::XPV)] = 5e-4;
        let mut inputs = GalleryInputs::<3> {
            sigma_c: 0.02,
            ..GalleryInputs::default()
        };
        inputs.elements[2].u = 24.0;
        let modes = g.modes_of(&x, &inputs);
        let f = g.rhs(&x, &inputs, &modes);
        let (mut dm1, mut dp1) = (0.02, 0.0);
        for i in 0..3 {
            let e = g.evaluate_element(&x, &inputs, &modes, i).unwrap();
            dm1 -= e.sigma_pv + e.sigma_mv_in;
            dp1 += e.dq[q::P1];
            for (k, qk) in OWN.iter().enumerate() {
                assert_eq!(f[NG + NE * i + k], e.dq[*qk]);
            }
        }
        assert!((f[q::M1] - dm1).abs() <= 1e-15, "{} {dm1}", f[q::M1]);
        assert_eq!(f[q::P1], dp1);
        // the elements open differently, so the gallery's flows differ from element to element
        assert!(f[Gallery::<3>::index(0, q::M2)] > 0.0);
        assert!(f[Gallery::<3>::index(0, q::M2)] != f[Gallery::<3>::index(1, q::M2)]);
        let (f2, jac) = g.rhs_and_jacobian(&x, &inputs, &modes);
        // the dual numbers' values round as the plain evaluation's within an ulp or two
        for (a, b) in f.iter().zip(f2) {
            assert!((a - b).abs() <= 1e-14 * a.abs(), "{a} {b}");
        }
        let xd = Dual::<N3>::vars(&x, 0);
        let full = g.rhs(&xd, &inputs, &modes);
        for (r, fr) in full.iter().enumerate() {
            for (c, d) in fr.d.iter().enumerate() {
                let tol = 1e-12 * d.abs().max(1e-300);
                assert!(
                    (jac[r][c] - d).abs() <= tol,
                    "J[{r}][{c}] {} {d}",
                    jac[r][c]
                );
            }
        }
    }

    /// The static opening pressure of MODEL.md: 7.20 bar with both other chambers at 1 bar.
    #[test]
    fn opening_pressure_is_model_mds() {
        let g = Gallery::new(GalleryParams::default(), [Params::default()]);
        let p = g.opening_pressure(0, 1e5, 1e5).unwrap();
        assert!((p - 7.20e5).abs() < 0.01e5, "{p}");
    }
}
