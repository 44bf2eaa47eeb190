//! The valve model under SUNDIALS CVODE (Debian's `libsundials-dev`, 6.4), tuned as well as a
//! careful user would: variable-order BDF up to order 5 with the exact Jacobian through a
//! dense direct solver, the FMU's own absolute tolerances, and CVODE's root finding on the six
//! located switching surfaces, the hybrid mode switched and the integrator re-initialised at
//! every root, as the FMU's solver does it. Inputs switch at communication points
//! (re-initialising too).

use protection_valve::model::mode::Mode;
use protection_valve::model::state::{q, Inputs, NQ};
use protection_valve::model::surfaces::{located_indicators, mode_after_crossing, N_LOCATED};
use protection_valve::model::{rhs, rhs_and_jacobian, Params};
use protection_valve::simulation::scenario::Scenario;
use protection_valve::simulation::{Grid, ValveSystem};
use protection_valve::solver::System;
use std::ffi::{c_int, c_long, c_void};
use std::time::Instant;

type Ptr = *mut c_void;
type Rhs = extern "C" fn(f64, Ptr, Ptr, Ptr) -> c_int;
type Jac = extern "C" fn(f64, Ptr, Ptr, Ptr, Ptr, Ptr, Ptr, Ptr) -> c_int;
type Root = extern "C" fn(f64, Ptr, *mut f64, Ptr) -> c_int;

#[link(name = "sundials_cvode")]
#[link(name = "sundials_nvecserial")]
#[link(name = "sundials_sunmatrixdense")]
#[link(name = "sundials_sunlinsoldense")]
extern "C" {
    fn SUNContext_Create(comm: Ptr, ctx: *mut Ptr) -> c_int;
    fn SUNContext_Free(ctx: *mut Ptr) -> c_int;
    fn N_VNew_Serial(n: i64, ctx: Ptr) -> Ptr;
    fn N_VGetArrayPointer(v: Ptr) -> *mut f64;
    fn N_VDestroy(v: Ptr);
    fn CVodeCreate(lmm: c_int, ctx: Ptr) -> Ptr;
    fn CVodeInit(mem: Ptr, f: Rhs, t0: f64, y0: Ptr) -> c_int;
    fn CVodeReInit(mem: Ptr, t0: f64, y0: Ptr) -> c_int;
    fn CVodeSVtolerances(mem: Ptr, rtol: f64, atol: Ptr) -> c_int;
    fn CVodeSetUserData(mem: Ptr, data: Ptr) -> c_int;
    fn CVodeSetMaxNumSteps(mem: Ptr, n: c_long) -> c_int;
    fn CVodeSetMaxOrd(mem: Ptr, q: c_int) -> c_int;
    fn CVodeSetErrFile(mem: Ptr, file: Ptr) -> c_int;
    fn CVodeSetNoInactiveRootWarn(mem: Ptr) -> c_int;
    fn CVodeSetStabLimDet(mem: Ptr, on: c_int) -> c_int;
    fn SUNDenseMatrix(m: i64, n: i64, ctx: Ptr) -> Ptr;
    fn SUNDenseMatrix_Column(a: Ptr, j: i64) -> *mut f64;
    fn SUNLinSol_Dense(y: Ptr, a: Ptr, ctx: Ptr) -> Ptr;
    fn CVodeSetLinearSolver(mem: Ptr, ls: Ptr, a: Ptr) -> c_int;
    fn CVodeSetJacFn(mem: Ptr, jac: Jac) -> c_int;
    fn CVodeRootInit(mem: Ptr, n: c_int, g: Root) -> c_int;
    fn CVodeGetRootInfo(mem: Ptr, found: *mut c_int) -> c_int;
    fn CVode(mem: Ptr, tout: f64, y: Ptr, tret: *mut f64, task: c_int) -> c_int;
    fn CVodeGetNumSteps(mem: Ptr, n: *mut c_long) -> c_int;
    fn CVodeGetNumRhsEvals(mem: Ptr, n: *mut c_long) -> c_int;
    fn CVodeGetNumErrTestFails(mem: Ptr, n: *mut c_long) -> c_int;
    fn CVodeFree(mem: *mut Ptr);
    fn SUNLinSolFree(ls: Ptr) -> c_int;
    fn SUNMatDestroy(a: Ptr);
}

const CV_BDF: c_int = 2;
const CV_NORMAL: c_int = 1;
const CV_ROOT_RETURN: c_int = 2;

/// What the callbacks see.
struct Model {
    params: Params,
    inputs: Inputs,
    mode: Mode,
}

fn state(y: Ptr) -> [f64; NQ] {
    let mut x = [0.0; NQ];
    // SAFETY: CVODE hands a serial vector of NQ elements.
    let p = unsafe { N_VGetArrayPointer(y) };
    for (k, v) in x.iter_mut().enumerate() {
        // SAFETY: k < NQ elements.
        *v = unsafe { *p.add(k) };
    }
    x
}

extern "C" fn f(_t: f64, y: Ptr, ydot: Ptr, data: Ptr) -> c_int {
    // SAFETY: data is the Model given to CVodeSetUserData.
    let m = unsafe { &*(data as *const Model) };
    let d = rhs(&m.params, &state(y), &m.inputs.d, m.inputs.u, m.mode);
    if !d.iter().all(|v| v.is_finite()) {
        return 1; // recoverable: CVODE retries with a smaller step
    }
    // SAFETY: a serial vector of NQ elements.
    let out = unsafe { N_VGetArrayPointer(ydot) };
    for (k, v) in d.iter().enumerate() {
        // SAFETY: k < NQ.
        unsafe { *out.add(k) = *v };
    }
    0
}

extern "C" fn jac(_t: f64, y: Ptr, _fy: Ptr, jm: Ptr, data: Ptr, _: Ptr, _: Ptr, _: Ptr) -> c_int {
    // SAFETY: as in f.
    let m = unsafe { &*(data as *const Model) };
    let (_, j) = rhs_and_jacobian(&m.params, &state(y), &m.inputs.d, m.inputs.u, m.mode);
    for col in 0..NQ {
        // SAFETY: an NQ x NQ dense matrix; its columns are contiguous.
        let c = unsafe { SUNDenseMatrix_Column(jm, col as i64) };
        for (row, r) in j.iter().enumerate() {
            // SAFETY: row < NQ.
            unsafe { *c.add(row) = r[col] };
        }
    }
    0
}

extern "C" fn g(_t: f64, y: Ptr, out: *mut f64, data: Ptr) -> c_int {
    // SAFETY: as in f; out has N_LOCATED elements.
    let m = unsafe { &*(data as *const Model) };
    for (k, v) in located_indicators(&state(y), &m.params).iter().enumerate() {
        // SAFETY: k < N_LOCATED.
        unsafe { *out.add(k) = *v };
    }
    0
}

pub struct Outcome {
    pub wall: f64,
    pub steps: u64,
    pub rhs: u64,
    pub error_test_failures: u64,
    pub roots: u64,
    pub p2: Vec<f64>,
}

/// A scenario under CVODE on the 1 ms grid.
pub fn run(scn: &Scenario, rtol: f64, max_order: i32) -> Result<Outcome, String> {
    let params = scn.params()?;
    let x0 = scn.start_state(&params);
    let sys = ValveSystem::new(params.clone(), scn.inputs_at(0.0));
    let atol = sys.atol(rtol);
    let mut model = Box::new(Model {
        mode: sys.mode_of(&x0),
        params,
        inputs: scn.inputs_at(0.0),
    });
    let grid = Grid::Multiply(1e-3).points(scn.stop_time, &scn.switch_times());
    let start = Instant::now();
    let mut ctx: Ptr = std::ptr::null_mut();
    // SAFETY: the calls follow CVODE's documented sequence; every object is freed below.
    unsafe {
        if SUNContext_Create(std::ptr::null_mut(), &mut ctx) != 0 {
            return Err("SUNContext_Create failed".into());
        }
        let y = N_VNew_Serial(NQ as i64, ctx);
        let av = N_VNew_Serial(NQ as i64, ctx);
        for k in 0..NQ {
            *N_VGetArrayPointer(y).add(k) = x0[k];
            *N_VGetArrayPointer(av).add(k) = atol[k];
        }
        let mut mem = CVodeCreate(CV_BDF, ctx);
        let a = SUNDenseMatrix(NQ as i64, NQ as i64, ctx);
        let ls = SUNLinSol_Dense(y, a, ctx);
        let ok = CVodeInit(mem, f, 0.0, y) == 0
            && CVodeSVtolerances(mem, rtol, av) == 0
            && CVodeSetUserData(mem, (&mut *model as *mut Model).cast()) == 0
            && CVodeSetMaxNumSteps(mem, 10_000_000) == 0
            && CVodeSetMaxOrd(mem, max_order) == 0
            && CVodeSetErrFile(mem, std::ptr::null_mut()) == 0
            && CVodeSetLinearSolver(mem, ls, a) == 0
            && CVodeSetJacFn(mem, jac) == 0
            && CVodeRootInit(mem, N_LOCATED as c_int, g) == 0
            && CVodeSetNoInactiveRootWarn(mem) == 0
            // BDF of order 3 to 5 is unstable near the imaginary axis, where a body ringing
            // on its limiter puts eigenvalues: let CVODE detect that and lower the order.
            && CVodeSetStabLimDet(mem, 1) == 0;
        let mut p2 = vec![x0[q::P2]];
        let mut roots = 0u64;
        // CVodeReInit resets CVODE's counters: they are summed before each.
        let mut totals = [0 as c_long; 3];
        let mut add_stats = |mem: Ptr| {
            let (mut nst, mut nrhs, mut netf) = (0 as c_long, 0 as c_long, 0 as c_long);
            CVodeGetNumSteps(mem, &mut nst);
            CVodeGetNumRhsEvals(mem, &mut nrhs);
            CVodeGetNumErrTestFails(mem, &mut netf);
            totals[0] += nst;
            totals[1] += nrhs;
            totals[2] += netf;
        };
        let mut t = 0.0;
        let mut failure = None;
        if !ok {
            failure = Some("setting CVODE up failed".into());
        }
        'grid: for &tout in grid.iter().skip(1) {
            if failure.is_some() {
                break;
            }
            while t < tout * (1.0 - 1e-15) {
                let flag = CVode(mem, tout, y, &mut t, CV_NORMAL);
                if flag < 0 {
                    failure = Some(format!("CVode returned {flag} at t = {t} s"));
                    break 'grid;
                }
                if flag == CV_ROOT_RETURN {
                    let mut found = [0 as c_int; N_LOCATED];
                    CVodeGetRootInfo(mem, found.as_mut_ptr());
                    for (k, dir) in found.iter().enumerate() {
                        if *dir != 0 {
                            model.mode = mode_after_crossing(model.mode, k, *dir > 0);
                        }
                    }
                    roots += 1;
                    if roots > 10_000_000 {
                        failure = Some("more than 1e7 roots".into());
                        break 'grid;
                    }
                    add_stats(mem);
                    CVodeReInit(mem, t, y);
                }
            }
            p2.push(*N_VGetArrayPointer(y).add(q::P2));
            let next = scn.inputs_at(tout);
            if next != model.inputs {
                model.inputs = next;
                add_stats(mem);
                CVodeReInit(mem, tout, y);
            }
        }
        add_stats(mem);
        let [nst, nrhs, netf] = totals;
        let wall = start.elapsed().as_secs_f64();
        CVodeFree(&mut mem);
        SUNLinSolFree(ls);
        SUNMatDestroy(a);
        N_VDestroy(y);
        N_VDestroy(av);
        SUNContext_Free(&mut ctx);
        if let Some(e) = failure {
            return Err(e);
        }
        Ok(Outcome {
            wall,
            steps: nst as u64,
            rhs: nrhs as u64,
            error_test_failures: netf as u64,
            roots,
            p2,
        })
    }
}
