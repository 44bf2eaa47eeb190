//! Acceptance tests of the model of record (MODEL.md): Jacobian, static equilibria,
//! conservation identities, orifice properties, parameter validation.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]
#![allow(clippy::field_reassign_with_default, clippy::needless_range_loop)]

use protection_valve::model::mode::{HybridReport, N_HYBRID_STATES};
use protection_valve::model::orifice::{orifice, Gas, Side};
use protection_valve::model::scalar::{Dual, Scalar};
use protection_valve::model::state::{d, q};
use protection_valve::model::{
    evaluate, input_jacobians, rhs, rhs_and_jacobian, Inputs, Mode, MvRegion, Params, PvRegion,
    MU0, NQ,
};
use std::f64::consts::PI;

mod common;
use common::sample::{mode_of, near_tracked_surface, random_sample, Rng};

/// Scales to make the Jacobian dimensionless: masses and pressures by their value, strokes by
/// their range, speeds by 1 m/s, current by 1 A.
fn scales(x: &[f64; NQ], p: &Params) -> [f64; NQ] {
    let mut s = [1.0; NQ];
    for k in 0..6 {
        s[k] = x[k].abs();
    }
    s[q::XPV] = p.xPVmax;
    s[q::XMV] = p.xMVmax;
    s
}

#[test]
fn jacobian_matches_central_differences_over_all_hybrid_states() {
    jacobian_against_central_differences(&Params::default(), 1000);
}

/// The same with the circuit port by pressure: the line's orifice from chamber 2 to
/// `pCircuit` enters the rows of chamber 2 and its columns of `m2`, `p2`, `pCircuit`, `TS`.
#[test]
fn jacobian_matches_central_differences_with_the_circuit_port_by_pressure() {
    let mut p = Params::default();
    p.circuitPort = 2.0;
    jacobian_against_central_differences(&p, 1000);
}

/// The same with the contact damping on (beyond the paper): the limiter's damping enters
/// the speed rows in contact, through the dual numbers like everything else.
#[test]
fn jacobian_matches_central_differences_with_contact_damping() {
    let p = Params {
        zetaPVlim: 0.3,
        zetaMVlim: 1.0,
        ..Params::default()
    };
    jacobian_against_central_differences(&p, 1000);
}

/// A body on its stroke limiters, as the tests of the contact damping see it.
struct Contact {
    zeta: f64,
    c: f64,
    m: f64,
    xmax: f64,
    x: f64,
    v: f64,
    /// in contact below 0, above `xmax`
    below: bool,
    above: bool,
    /// the limiter force `evaluate` gives
    force: fn(&protection_valve::model::Evaluation<f64>) -> f64,
}

impl Contact {
    /// The piston's and the magnet valve body's, at state `x` in its mode.
    fn both(p: &Params, x: &[f64; NQ]) -> [Contact; 2] {
        let mode = mode_of(x, p);
        [
            Contact {
                zeta: p.zetaPVlim,
                c: p.cPVlim,
                m: p.mPV,
                xmax: p.xPVmax,
                x: x[q::XPV],
                v: x[q::VPV],
                below: mode.pv == PvRegion::Seated,
                above: mode.pv == PvRegion::AtStop,
                force: |e| e.f_pv_lim,
            },
            Contact {
                zeta: p.zetaMVlim,
                c: p.cMVlim,
                m: p.mMV,
                xmax: p.xMVmax,
                x: x[q::XMV],
                v: x[q::VMV],
                below: mode.mv == MvRegion::PulledIn,
                above: mode.mv == MvRegion::Released,
                force: |e| e.f_mv_lim,
            },
        ]
    }

    /// The limiter's spring force in contact (the paper's limiter), `None` out of contact.
    fn spring(&self) -> Option<f64> {
        if self.below {
            Some(-self.c * self.x)
        } else if self.above {
            Some(-self.c * (self.x - self.xmax))
        } else {
            None
        }
    }

    /// Spring and damping at damping ratio `zeta`, unclamped.
    fn spring_and_damping(&self, zeta: f64) -> Option<f64> {
        Some(self.spring()? - 2.0 * zeta * (self.c * self.m).sqrt() * self.v)
    }
}

/// With contact damping the limiter adds `-2*zeta*sqrt(c*m)*v` in contact, never pulls the
/// body into itself, and is the paper's spring at zeta = 0; out of contact it exerts nothing.
#[test]
fn contact_damping_damps_in_contact_and_never_pulls() {
    let p = Params::default();
    let damped = Params {
        zetaPVlim: 0.5,
        zetaMVlim: 0.5,
        ..p.clone()
    };
    let mut rng = Rng(7);
    let (mut pushes, mut lets_go) = (0, 0);
    for _ in 0..2000 {
        let (x, inputs) = random_sample(&mut rng, &p);
        let mode = mode_of(&x, &p);
        let paper_e = evaluate(&p, &x, &inputs.d, inputs.u, mode);
        let damped_e = evaluate(&damped, &x, &inputs.d, inputs.u, mode);
        for body in Contact::both(&p, &x) {
            let (paper, with) = ((body.force)(&paper_e), (body.force)(&damped_e));
            let (Some(spring), Some(want)) = (body.spring(), body.spring_and_damping(0.5)) else {
                assert_eq!((paper, with), (0.0, 0.0));
                continue;
            };
            assert_eq!(paper, spring, "zeta = 0 is the paper's spring");
            let into = if body.below { want <= 0.0 } else { want >= 0.0 };
            if into {
                assert_eq!(with, 0.0, "a damped contact lets go instead of pulling");
                lets_go += 1;
            } else {
                assert!(
                    (with - want).abs() <= 1e-9 * want.abs(),
                    "{with} against {want}"
                );
                pushes += 1;
            }
        }
    }
    assert!(
        pushes > 100 && lets_go > 100,
        "{pushes} pushing, {lets_go} letting go"
    );
}

/// True where a damped contact is about to let go (its force, spring and damping, near 0):
/// a kink of the damped limiter that a central difference of the stroke would straddle.
fn near_contact_release(x: &[f64; NQ], p: &Params) -> bool {
    Contact::both(p, x).iter().any(|b| {
        // the difference moves the stroke by 1e-6 of its range to either side
        b.zeta > 0.0
            && b.spring_and_damping(b.zeta)
                .is_some_and(|f| f.abs() < 4.0 * b.c * 1e-6 * b.xmax)
    })
}

fn jacobian_against_central_differences(p: &Params, points: usize) {
    let p = p.clone();
    let mut rng = Rng(20261212);
    let mut seen = [false; N_HYBRID_STATES];
    let mut checked = 0;
    let mut worst: f64 = 0.0;
    while checked < points {
        let (x, inputs) = random_sample(&mut rng, &p);
        if near_tracked_surface(&x, &inputs, &p) || near_contact_release(&x, &p) {
            continue;
        }
        // Counted only once its Jacobian is checked below.
        for g in HybridReport::of(&x, &inputs, &p).global_indices() {
            seen[g] = true;
        }
        let mode = mode_of(&x, &p);
        let (f0, jac) = rhs_and_jacobian(&p, &x, &inputs.d, inputs.u, mode);
        let plain = rhs(&p, &x, &inputs.d, inputs.u, mode);
        for (a, b) in f0.iter().zip(plain.iter()) {
            assert!(
                (a - b).abs() <= 1e-8 * b.abs(),
                "dual value {a} vs plain {b}"
            );
        }
        let s = scales(&x, &p);
        // Row scale: the largest scaled entry, so that tiny entries are judged against it.
        for j in 0..NQ {
            let h = 1e-6 * s[j];
            let (mut xp, mut xm) = (x, x);
            xp[j] += h;
            xm[j] -= h;
            let fp = rhs(&p, &xp, &inputs.d, inputs.u, mode);
            let fm = rhs(&p, &xm, &inputs.d, inputs.u, mode);
            for i in 0..NQ {
                let fd = (fp[i] - fm[i]) / (2.0 * h) * s[j];
                let ad = jac[i][j] * s[j];
                let row: f64 = (0..NQ)
                    .map(|k| (jac[i][k] * s[k]).abs())
                    .fold(0.0, f64::max);
                let err = (fd - ad).abs() / ad.abs().max(1e-3 * row).max(1e-300);
                worst = worst.max(err);
                assert!(
                    err < 1e-5,
                    "df{i}/dq{j}: AD {ad:e} vs FD {fd:e} (rel {err:e}) at {x:?}, {inputs:?}, {mode:?}"
                );
            }
        }
        // Input Jacobians against differences too.
        let (dfdd, dfdu) = input_jacobians(&p, &x, &inputs.d, inputs.u, mode);
        let du = 1e-4;
        let fp = rhs(&p, &x, &inputs.d, inputs.u + du, mode);
        let fm = rhs(&p, &x, &inputs.d, inputs.u - du, mode);
        for i in 0..NQ {
            let fd = (fp[i] - fm[i]) / (2.0 * du);
            assert!(
                (fd - dfdu[i]).abs() <= 1e-6 * dfdu[i].abs() + 1e-12,
                "df{i}/dU"
            );
        }
        for j in 0..protection_valve::model::ND {
            let h = 1e-6 * inputs.d[j].abs().max(1e-3);
            let (mut dp, mut dm) = (inputs.d, inputs.d);
            dp[j] += h;
            dm[j] -= h;
            let fp = rhs(&p, &x, &dp, inputs.u, mode);
            let fm = rhs(&p, &x, &dm, inputs.u, mode);
            for i in 0..NQ {
                let fd = (fp[i] - fm[i]) / (2.0 * h);
                let tol = 1e-5 * dfdd[i][j].abs() + 1e-9 * f0[i].abs().max(1e-12) / h;
                assert!(
                    (fd - dfdd[i][j]).abs() <= tol,
                    "df{i}/dd{j}: {} vs {fd}",
                    dfdd[i][j]
                );
            }
        }
        checked += 1;
    }
    let missing: Vec<usize> = (0..N_HYBRID_STATES).filter(|k| !seen[*k]).collect();
    assert!(
        missing.is_empty(),
        "hybrid states never sampled: {missing:?}"
    );
    println!("worst relative Jacobian error {worst:e}");
}

#[test]
fn voltage_enters_only_the_current_equation_as_rsum_over_n_squared() {
    let p = Params::default();
    let mut rng = Rng(7);
    for _ in 0..50 {
        let (x, inputs) = random_sample(&mut rng, &p);
        let mode = mode_of(&x, &p);
        let (_, dfdu) = input_jacobians(&p, &x, &inputs.d, inputs.u, mode);
        let e = evaluate(&p, &x, &inputs.d, inputs.u, mode);
        for (i, v) in dfdu.iter().enumerate() {
            if i == q::I {
                assert!((v - e.r_sum / (p.N * p.N)).abs() < 1e-12 * v.abs());
            } else {
                assert_eq!(*v, 0.0);
            }
        }
    }
}

fn piston_accel(p: &Params, p1: f64) -> f64 {
    let mut x = [0.0; NQ];
    x[q::P1] = p1;
    x[q::P2] = 1e5;
    x[q::P3] = 1e5;
    let vols = [p.V1, p.V2, p.V3];
    for k in 0..3 {
        x[2 * k] = x[2 * k + 1] * vols[k] / (p.R * 293.0);
    }
    x[q::XMV] = p.xMVmax;
    let mode = Mode {
        pv: PvRegion::Open,
        mv: MvRegion::Released,
    };
    rhs(p, &x, &Inputs::default().d, 0.0, mode)[q::VPV]
}

#[test]
fn static_opening_pressure_is_7_20_bar() {
    let p = Params::default();
    let (mut lo, mut hi) = (6e5, 8e5);
    assert!(piston_accel(&p, lo) < 0.0 && piston_accel(&p, hi) > 0.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if piston_accel(&p, mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let analytic = 1e5 + p.cPV * p.x0PV / (PI / 4.0 * (p.d1 * p.d1 - p.d2 * p.d2));
    assert!((lo - analytic).abs() < 1e-3, "{lo} vs {analytic}");
    assert!(
        (lo / 1e5 - 7.20).abs() < 0.005,
        "opening at {} bar",
        lo / 1e5
    );
}

/// Air gap where the magnet valve body is at rest with current `i`, in `mode`.
fn mv_rest(p: &Params, i: f64, region: MvRegion, lo: f64, hi: f64) -> f64 {
    let accel = |xmv: f64| {
        let mut x = [0.0; NQ];
        x[q::P1] = 7e5;
        x[q::P2] = 7e5;
        x[q::P3] = 1e5;
        let vols = [p.V1, p.V2, p.V3];
        for k in 0..3 {
            x[2 * k] = x[2 * k + 1] * vols[k] / (p.R * 293.0);
        }
        x[q::XMV] = xmv;
        x[q::I] = i;
        let mode = Mode {
            pv: PvRegion::Seated,
            mv: region,
        };
        rhs(p, &x, &Inputs::default().d, 30.0 * i, mode)[q::VMV]
    };
    let (mut lo, mut hi) = (lo, hi);
    let s = accel(lo).signum();
    assert!(s != accel(hi).signum());
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if accel(mid).signum() == s {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

#[test]
fn magnet_valve_equilibria() {
    let p = Params::default();
    let energised = mv_rest(&p, 0.8, MvRegion::PulledIn, -1e-4, 0.0);
    assert!(
        (energised * 1e6 + 6.57).abs() < 0.005,
        "energised at {} um",
        energised * 1e6
    );
    let mu_a = MU0 * PI * p.dMB * p.dMB / 4.0;
    let r_sum = p.RMF + p.RMP + p.RMC1 + p.RMB + energised / mu_a;
    let f_mag = (p.N * 0.8).powi(2) / (2.0 * r_sum * r_sum * mu_a);
    assert!((f_mag - 68.4).abs() < 0.1, "magnet force {f_mag} N");
    let released = mv_rest(&p, 0.0, MvRegion::Released, p.xMVmax, p.xMVmax + 1e-5);
    assert!(
        ((released - p.xMVmax) * 1e6 - 0.198).abs() < 0.0005,
        "released at xMVmax + {} um",
        (released - p.xMVmax) * 1e6
    );
    // At 24 V and 0.8 A the current is steady.
    let mut x = [0.0; NQ];
    x[q::P1] = 1.3e6;
    x[q::P2] = 7e5;
    x[q::P3] = 1.3e6;
    for (k, v) in [p.V1, p.V2, p.V3].iter().enumerate() {
        x[2 * k] = x[2 * k + 1] * v / (p.R * 293.0);
    }
    x[q::XMV] = energised;
    x[q::I] = 0.8;
    let f = rhs(&p, &x, &Inputs::default().d, 24.0, mode_of(&x, &p));
    assert!(f[q::I].abs() < 1e-9, "dI/dt = {}", f[q::I]);
}

#[test]
fn mass_identity_and_electrical_power_balance() {
    let p = Params::default();
    let mut rng = Rng(99);
    for _ in 0..500 {
        let (x, inputs) = random_sample(&mut rng, &p);
        let mode = mode_of(&x, &p);
        let e = evaluate(&p, &x, &inputs.d, inputs.u, mode);
        let f = e.dq;
        let lhs = f[q::M1] + f[q::M2] + f[q::M3];
        let rhs_m = inputs.d[d::SIGMA_C] - inputs.d[d::SIGMA_S] - e.sigma_leak - e.sigma_mv_exh;
        let scale = inputs.d[d::SIGMA_C].abs()
            + inputs.d[d::SIGMA_S].abs()
            + e.sigma_pv.abs()
            + e.sigma_mv_in.abs()
            + e.sigma_mv_exh.abs()
            + 1e-12;
        assert!((lhs - rhs_m).abs() < 1e-12 * scale, "{lhs} vs {rhs_m}");

        // d/dt(L*I^2/2) along the state derivative, with the gradient from dual numbers.
        let mut xd = x.map(Dual::<NQ>::cst);
        for (j, s) in xd.iter_mut().enumerate() {
            *s = Dual::var(x[j], j);
        }
        let ed = evaluate(&p, &xd, &inputs.d.map(Dual::cst), Dual::cst(inputs.u), mode);
        let i = xd[q::I];
        let w = ed.inductance * i * i * 0.5;
        let dw: f64 = w.d.iter().zip(f.iter()).map(|(g, fi)| g * fi).sum();
        let i = x[q::I];
        let power_in = inputs.u * i;
        let balance = p.Rel * i * i + dw + e.f_mag * (-x[q::VMV]);
        assert!(
            (power_in - balance).abs() < 1e-9 * (power_in.abs() + p.Rel * i * i + dw.abs() + 1e-9),
            "U*I = {power_in} vs {balance}"
        );
    }
}

fn side(pr: f64, t: f64) -> Side<f64> {
    Side {
        p: pr,
        rho: pr / (287.14 * t),
        t,
    }
}

#[test]
fn orifice_is_odd_continuous_and_zero_for_zero_area() {
    let g = Gas::new(1.4, 287.14);
    let area = 1e-5;
    let flow = |pa: f64, pb: f64| {
        orifice(
            &g,
            0.8,
            Some(area),
            &side(pa, 293.0),
            &side(pb, 293.0),
            100.0,
        )
    };
    for &(pa, pb) in &[(7e5, 6e5), (7e5, 1e5), (2e5, 1.99995e5), (5e5, 5e5 - 100.0)] {
        let f = flow(pa, pb);
        let b = flow(pb, pa);
        assert!(f.flow > 0.0);
        assert!(
            (f.flow + b.flow).abs() < 1e-15 * f.flow.abs(),
            "odd flow at {pa}, {pb}"
        );
        assert!(
            (f.speed + b.speed).abs() < 1e-12 * f.speed.abs(),
            "odd speed"
        );
        for area in [Some(0.0), None] {
            let shut = orifice(&g, 0.8, area, &side(pa, 293.0), &side(pb, 293.0), 100.0);
            assert_eq!(shut.flow, 0.0);
        }
    }
    assert_eq!(flow(3e5, 3e5).flow, 0.0);
    // Across the choke ratio.
    let pu = 7e5;
    let (a, b) = (
        flow(pu, pu * g.rc * (1.0 - 1e-9)),
        flow(pu, pu * g.rc * (1.0 + 1e-9)),
    );
    assert!(
        (a.flow - b.flow).abs() < 1e-8 * a.flow,
        "{} vs {}",
        a.flow,
        b.flow
    );
    assert!((a.speed - b.speed).abs() < 1e-8 * a.speed);
    assert!(a.regime.choked() && !b.regime.choked());
    // Across the laminar blend edge |dp| = dpLam: value and slope.
    let at = |dp: f64| flow(pu, pu - dp).flow;
    let (lo, hi) = (at(100.0 - 1e-6), at(100.0 + 1e-6));
    assert!((lo - hi).abs() < 1e-7 * hi, "{lo} vs {hi}");
    let slope_lo = (at(100.0) - at(99.9)) / 0.1;
    let slope_hi = (at(100.1) - at(100.0)) / 0.1;
    assert!(
        (slope_lo - slope_hi).abs() < 2e-2 * slope_hi,
        "{slope_lo} vs {slope_hi}"
    );
    // Finite slope at dp = 0, and the blend is odd there too.
    let s0 = (at(1e-3) - at(-1e-3)) / 2e-3;
    assert!(s0.is_finite() && s0 > 0.0);
    // The choked flow has the textbook value alpha*A*sqrt(pu*rho)*psi(rc).
    let choked = flow(pu, 1e5).flow;
    let psi_c = (2.0 * 1.4 / 2.4f64).sqrt() * (2.0 / 2.4f64).powf(1.0 / 0.4);
    let expect = 0.8 * area * (pu * pu / (287.14 * 293.0)).sqrt() * psi_c;
    assert!(
        (choked - expect).abs() < 1e-12 * expect,
        "{choked} vs {expect}"
    );
    let _ = Dual::<1>::cst(0.0).v();
}

#[test]
fn every_parameter_violation_is_reported_by_name() {
    let mut p = Params::default();
    let broken: [(&str, f64); 12] = [
        ("V2", 0.0),
        ("A1", -1.0),
        ("d1", f64::NAN),
        ("mPV", 0.0),
        ("cPVlim", -5.0),
        ("N", 0.0),
        ("Rel", 0.0),
        ("dpLam", 0.0),
        ("alphaPV", 1.5),
        ("kappa", 1.0),
        ("T2_0", 0.0),
        ("k3", f64::INFINITY),
    ];
    for (name, v) in broken {
        assert!(p.set_named(name, v), "{name}");
    }
    let v = p.validate();
    assert_eq!(v.len(), broken.len(), "{v:#?}");
    for (name, _) in broken {
        assert!(
            v.iter()
                .any(|m| m.parameter == name && m.message.contains(name)),
            "no message names {name}: {v:#?}"
        );
    }
    // The relations between parameters, each on its own.
    let mut p = Params::default();
    p.xMVmax = 0.0004;
    p.x0MV = 0.0003;
    p.d2 = 0.03;
    let v = p.validate();
    assert_eq!(v.len(), 3, "{v:#?}");
    assert!(v
        .iter()
        .any(|m| m.parameter == "xMVmax" && m.message.contains("A7")));
    assert!(v.iter().any(|m| m.parameter == "x0MV"));
    assert!(v.iter().any(|m| m.parameter == "d2"));
    // dS may be 0 (no leak), not negative.
    let mut p = Params::default();
    p.dS = 0.0;
    assert!(p.validate().is_empty());
    p.dS = -1e-3;
    assert_eq!(p.validate().len(), 1);
    assert!(Params::default().validate().is_empty());
}

/// `ModelStructure`'s dependencies of the outputs and the state derivatives are the knowns
/// the model's equations make them depend on: each state and each input perturbed at 500
/// random states of every region, the quantities that move compared with the table's
/// `depends_on`, which `modelDescription.xml` is written from (and which the table derives
/// from dual numbers: two ways to the same answer).
#[test]
fn declared_dependencies_are_what_the_equations_give() {
    use protection_valve::fmi::variables::{table, Causality};
    use protection_valve::model::outputs::OUTPUTS;
    use protection_valve::model::state::INPUTS;
    use std::collections::BTreeSet;
    // With a leak, as in the circuit-defect case: the default has none; the circuit port by
    // flow and by pressure (ModelStructure lists what either kind may depend on).
    let mut by_flow = Params::default();
    by_flow.dS = 2e-3;
    let mut by_pressure = by_flow.clone();
    by_pressure.circuitPort = 2.0;
    let mut rng = Rng(0x5eed_f00d);
    let mut found: BTreeSet<(String, &str)> = BTreeSet::new();
    let der = |k: usize| format!("der({})", q::NAMES[k]);
    for p in (0..1000).map(|k| if k < 500 { &by_flow } else { &by_pressure }) {
        let (x, inputs) = random_sample(&mut rng, p);
        let mode = mode_of(&x, p);
        let base = evaluate(p, &x, &inputs.d, inputs.u, mode);
        let mut record = |e: &protection_valve::model::Evaluation<f64>, known: &'static str| {
            let moved = |a: f64, b: f64| (a - b).abs() > 1e-12 * a.abs().max(b.abs()).max(1e-300);
            for o in OUTPUTS {
                if moved((o.get)(&base), (o.get)(e)) {
                    found.insert((o.field.name.to_string(), known));
                }
            }
            for k in 0..NQ {
                if moved(base.dq[k], e.dq[k]) {
                    found.insert((der(k), known));
                }
            }
            // The vents' flows are the derivatives of the masses through them.
            if moved(base.sigma_mv_exh, e.sigma_mv_exh) {
                found.insert(("der(mExhaust)".into(), known));
            }
            if moved(base.sigma_leak, e.sigma_leak) {
                found.insert(("der(mLeak)".into(), known));
            }
            if moved(base.sigma_s, e.sigma_s) {
                found.insert(("der(mCircuit)".into(), known));
            }
        };
        for (k, spec) in INPUTS.iter().enumerate() {
            let mut moved = inputs;
            moved.set(
                k,
                inputs.get(k).unwrap_or(0.0) + 1e-3 * protection_valve::model::state::nominal(spec),
            );
            record(&evaluate(p, &x, &moved.d, moved.u, mode), spec.name);
        }
        for k in 0..NQ {
            let mut y = x;
            y[k] += 1e-6 * x[k].abs().max(1e-6);
            record(&evaluate(p, &y, &inputs.d, inputs.u, mode), q::NAMES[k]);
        }
    }
    // The states are outputs too, each depending on itself alone; so are the masses through
    // the ports, whose supply flow is the input itself.
    for name in q::NAMES
        .into_iter()
        .chain(["mSupply", "mCircuit", "mExhaust", "mLeak"])
    {
        found.insert((name.to_string(), name));
    }
    found.insert(("der(mSupply)".into(), "sigmaC"));
    let declared: BTreeSet<(String, &str)> = table()
        .iter()
        .filter(|v| v.causality == Causality::Output || v.derivative_of.is_some())
        .flat_map(|v| v.depends_on.iter().map(move |i| (v.name.to_string(), *i)))
        .collect();
    let missing: Vec<_> = found.difference(&declared).collect();
    let extra: Vec<_> = declared.difference(&found).collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "not declared: {missing:?}; declared, not found: {extra:?}"
    );
}

/// The model of record knows no FMI type, no solver and no byte format: its crate (`model/`)
/// depends on neither the FMI shell, the integrator nor the FMU state's bytes (the variable
/// table and the mode's byte code, the FMU's, live in `src/fmi/`), only on the declaration of
/// named values (`fields/`, which knows no FMI either).
#[test]
fn the_model_of_record_depends_on_no_fmi_shell_or_solver() {
    let manifest = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("model/Cargo.toml");
    let text = std::fs::read_to_string(&manifest).unwrap_or_default();
    let deps: Vec<&str> = text
        .split("[dependencies]")
        .nth(1)
        .unwrap_or_default()
        .lines()
        .filter_map(|l| l.split_once('=').map(|(name, _)| name.trim()))
        .collect();
    assert_eq!(
        deps,
        ["model-fields", "pneumatics", "serde"],
        "{}",
        manifest.display()
    );
}
