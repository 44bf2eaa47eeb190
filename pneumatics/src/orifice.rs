//! Compressible orifice flow (MODEL.md "Orifice flow", paper 2.7.2, 2.7.4 and (62)), with the
//! laminar blend near `dp = 0` that keeps the Jacobian finite.

use crate::scalar::Scalar;

/// Gas constants the orifice needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gas {
    pub kappa: f64,
    pub r: f64,
    /// critical pressure ratio `rc = (2/(kappa+1))^(kappa/(kappa-1))`
    pub rc: f64,
    /// `psi(rc)`
    pub psi_c: f64,
}

impl Gas {
    pub fn new(kappa: f64, r: f64) -> Self {
        // One power: with a = (2/(k+1))^(1/(k-1)), rc = a^k = a*2/(k+1) and rc^(1/k) = a.
        let a = (2.0 / (kappa + 1.0)).powf(1.0 / (kappa - 1.0));
        let rc = a * 2.0 / (kappa + 1.0);
        let psi_c = (2.0 * kappa / (kappa - 1.0) * (a * a - rc * a)).sqrt();
        Gas {
            kappa,
            r,
            rc,
            psi_c,
        }
    }
    pub fn cp(&self) -> f64 {
        self.kappa * self.r / (self.kappa - 1.0)
    }
    pub fn cv(&self) -> f64 {
        self.r / (self.kappa - 1.0)
    }
}

/// One side of an orifice: pressure, density and temperature.
#[derive(Clone, Copy, Debug)]
pub struct Side<S> {
    pub p: S,
    pub rho: S,
    pub t: S,
}

/// Direction and regime of an orifice flow (for the hybrid-state report).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Regime {
    ForwardSubsonic,
    ForwardChoked,
    BackSubsonic,
    BackChoked,
}

impl Regime {
    pub fn forward(self) -> bool {
        matches!(self, Regime::ForwardSubsonic | Regime::ForwardChoked)
    }
    pub fn choked(self) -> bool {
        matches!(self, Regime::ForwardChoked | Regime::BackChoked)
    }
}

/// Signed flow from a to b and the signed gas speed at the vena contracta.
#[derive(Clone, Copy, Debug)]
pub struct Orifice<S> {
    pub flow: S,
    pub speed: S,
    pub regime: Regime,
}

/// Flow per unit effective area `sqrt(pu*rho_u)*psi(r)` and speed, for `pd <= pu`.
fn unblended<S: Scalar>(g: &Gas, up: &Side<S>, pd: S) -> (S, S, bool) {
    let k = g.kappa;
    let r = pd / up.p;
    let root = (up.p * up.rho).sqrt();
    if r.v() <= g.rc {
        let speed = (up.t * (2.0 * k / (k + 1.0) * g.r)).sqrt();
        (root * g.psi_c, speed, true)
    } else {
        // One power serves all three exponents: r^(2/k), r^((k+1)/k) and r^((k-1)/k).
        let r1k = r.powf(1.0 / k);
        let psi = ((r1k * r1k - r * r1k) * (2.0 * k / (k - 1.0))).sqrt();
        let speed = (up.t * (-(r / r1k) + 1.0) * (2.0 * k / (k - 1.0) * g.r)).sqrt();
        (root * psi, speed, false)
    }
}

/// `g(z) = (5z - z^3)/4`: matches the square root's value and slope at `z = 1`, finite slope
/// at 0.
fn blend<S: Scalar>(z: S) -> S {
    (z * 5.0 - z * z * z) * 0.25
}

/// The signed flow from side `a` to side `b` through `area` with contraction `alpha`; `None`
/// for an orifice the hybrid mode holds shut, which passes nothing (its regime is still read
/// off the pressures, for the hybrid-state report).
pub fn orifice<S: Scalar>(
    g: &Gas,
    alpha: f64,
    area: Option<S>,
    a: &Side<S>,
    b: &Side<S>,
    dp_lam: f64,
) -> Orifice<S> {
    let dp = a.p - b.p;
    let forward = dp.v() >= 0.0;
    let (up, down, adp) = if forward { (a, b, dp) } else { (b, a, -dp) };
    let sign = if forward { 1.0 } else { -1.0 };
    let regime = |choked: bool| match (forward, choked) {
        (true, false) => Regime::ForwardSubsonic,
        (true, true) => Regime::ForwardChoked,
        (false, false) => Regime::BackSubsonic,
        (false, true) => Regime::BackChoked,
    };
    let Some(area) = area else {
        return Orifice {
            flow: S::cst(0.0),
            speed: S::cst(0.0),
            regime: regime(down.p.v() <= g.rc * up.p.v()),
        };
    };
    let (per_area, speed, choked) = if adp.v() >= dp_lam {
        unblended(g, up, down.p)
    } else {
        let (gl, sl, ch) = unblended(g, up, up.p - dp_lam);
        let w = blend(adp / dp_lam);
        (gl * w, sl * w, ch)
    };
    Orifice {
        flow: area * per_area * (alpha * sign),
        speed: speed * sign,
        regime: regime(choked),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn critical_ratio_of_air() {
        let g = Gas::new(1.4, 287.14);
        assert!((g.rc - 0.528282).abs() < 1e-6, "{}", g.rc);
    }
}
