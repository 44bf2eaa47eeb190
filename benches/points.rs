//! What a communication point costs, in instructions (`cargo bench --bench points`; runs
//! itself under valgrind's callgrind, whose counts are stable on a noisy machine). The
//! fill-up through the C API on the 1 ms grid, as an importer drives it (`fmi2SetReal` of
//! the solenoid voltage `U`, held at the fill-up's 0 V, `fmi2DoStep`, `fmi2GetReal` of `p1`
//! and `p2` at every point, logging off), against the same 20 s in one `fmi2DoStep`: the
//! difference is what the 20 000 points add. Also
//! printed: the process's first `fmi2Instantiate` alone (callgrind's `--toggle-collect`),
//! an importer's point (every input set, eleven outputs read, as the `fmu` bench drives
//! it), and the whole lean fill-up at the fastest tolerance with p2 within 1e-4. Each kind of
//! point is counted twice: as what the 20 000 points add to the single call (the master's loop
//! and any difference in the solver's work included), and as what runs inside the three calls
//! less the solver's steps (callgrind's `--toggle-collect`), the FMU's own part.
// A test or bench fails loudly: the workspace's deny list is for what ships.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing
)]

#[path = "../tests/common/mod.rs"]
mod common;

use common::coupled::RECORDED;
use common::master::{vr, Master, PointCalls};
use protection_valve::model::state::INPUTS;

const CASE: &str = "PV_POINTS_CASE";

/// The fastest tolerance with p2 within 1e-4 of its range in all three cases (docs/performance.md, "Step
/// control"), for the whole fill-up at the grid.
const FASTEST: f64 = 1e-5;

fn run_case(case: &str) {
    if case == "grid3" {
        run_fmi3_grid();
        return;
    }
    let tolerance = if case == "fastest" { FASTEST } else { 1e-6 };
    let m = Master::start("points", tolerance, 20.0, &[]);
    let c = m.component();
    // as an importer calls them, through pointers (no call inlined into this loop)
    let PointCalls {
        set_real,
        do_step,
        get_real,
    } = PointCalls::new();
    // the magnet valve's voltage, as a pressure limiter sets it at every point (the fill-up's 0 V)
    let set = [vr("U")];
    let get = [vr("p1"), vr("p2")];
    let mut out = [0.0; 2];
    match case {
        "grid" | "fastest" => {
            for k in 0..20_000u32 {
                let t = f64::from(k) * 1e-3;
                // SAFETY: arrays of the announced lengths; c is live.
                unsafe {
                    set_real(c, set.as_ptr(), 1, [0.0].as_ptr());
                    do_step(c, t, 1e-3, 1);
                    get_real(c, get.as_ptr(), 2, out.as_mut_ptr());
                }
            }
        }
        "importer" => {
            // every input set (held at its start value), eleven outputs read, T1-T3 among
            // them: the `fmu` bench's point
            let set: Vec<u32> = INPUTS.iter().map(|i| vr(i.name)).collect();
            let values: Vec<f64> = INPUTS.iter().map(|i| i.start).collect();
            let get: Vec<u32> = RECORDED.iter().map(|n| vr(n)).collect();
            let mut all = vec![0.0; get.len()];
            for k in 0..20_000u32 {
                let t = f64::from(k) * 1e-3;
                // SAFETY: arrays of the announced lengths; c is live.
                unsafe {
                    set_real(c, set.as_ptr(), set.len(), values.as_ptr());
                    do_step(c, t, 1e-3, 1);
                    get_real(c, get.as_ptr(), get.len(), all.as_mut_ptr());
                }
            }
            out = [all[0], all[1]];
        }
        "single" => {
            // SAFETY: as above.
            unsafe {
                set_real(c, set.as_ptr(), 1, [0.0].as_ptr());
                do_step(c, 0.0, 20.0, 1);
                get_real(c, get.as_ptr(), 2, out.as_mut_ptr());
            }
        }
        _ => {}
    }
    println!(
        "{case}: p2(20 s) = {} Pa, {} solver steps",
        out[1],
        m.counters()[0]
    );
}

/// The "grid" case through the FMU's FMI 3.0 functions (its FMI 3.0 crate linked in): the
/// same fill-up, tolerance and points, `fmi3SetFloat64` of `U`, `fmi3DoStep`,
/// `fmi3GetFloat64` of `p1` and `p2`, through pointers as in the FMI 2.0 cases.
fn run_fmi3_grid() {
    use fmi_shell::fmi3::types::{fmi3Boolean, fmi3Float64, fmi3Instance, fmi3Status};
    use protection_valve::fmi::variables::GUID;
    use protection_valve_fmi3::exports as x;
    type Values<T> = unsafe extern "C" fn(fmi3Instance, *const u32, usize, T, usize) -> fmi3Status;
    type Step = unsafe extern "C" fn(
        fmi3Instance,
        fmi3Float64,
        fmi3Float64,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ) -> fmi3Status;
    let (set_float64, do_step, get_float64): (Values<*const f64>, Step, Values<*mut f64>) =
        std::hint::black_box((x::fmi3SetFloat64, x::fmi3DoStep, x::fmi3GetFloat64));
    let token = std::ffi::CString::new(GUID).unwrap_or_default();
    // SAFETY: live strings for the call; no logger (logging off), no callbacks.
    let c = unsafe {
        x::fmi3InstantiateCoSimulation(
            c"points3".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            0,
            0,
            0,
            0,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        )
    };
    assert!(!c.is_null(), "fmi3InstantiateCoSimulation failed");
    // SAFETY: c is live.
    unsafe {
        assert_eq!(
            x::fmi3EnterInitializationMode(c, 1, 1e-6, 0.0, 1, 20.0),
            fmi3Status::OK
        );
        assert_eq!(x::fmi3ExitInitializationMode(c), fmi3Status::OK);
    }
    let (set, get) = ([vr("U")], [vr("p1"), vr("p2")]);
    let mut out = [0.0; 2];
    let (mut event, mut stop, mut early, mut last) = (0, 0, 0, 0.0);
    for k in 0..20_000u32 {
        let t = f64::from(k) * 1e-3;
        // SAFETY: arrays of the announced lengths, live flags; c is live.
        unsafe {
            set_float64(c, set.as_ptr(), 1, [0.0].as_ptr(), 1);
            do_step(c, t, 1e-3, 1, &mut event, &mut stop, &mut early, &mut last);
            get_float64(c, get.as_ptr(), 2, out.as_mut_ptr(), 2);
        }
    }
    println!("grid3: p2(20 s) = {} Pa, the clock at {last} s", out[1]);
    // SAFETY: c is live and not used again.
    unsafe { x::fmi3FreeInstance(c) };
}

fn instructions(case: &str) -> Option<u64> {
    common::callgrind::instructions(CASE, case)
}

/// The FMU's part of the points of `case`: what runs inside the three calls of a point, less
/// the solver's steps taken inside `fmi2DoStep` (its integration, which the same 20 s cost in
/// one call too).
fn calls_beyond_solver(case: &str) -> Option<u64> {
    common::callgrind::instructions_toggled(CASE, case, &[SET, STEP, GET, SOLVER_STEP])
}

const SET: &str = "fmi2SetReal";
const STEP: &str = "fmi2DoStep";
const GET: &str = "fmi2GetReal";
/// The solver's step inside `fmi2DoStep`: named too, so that callgrind stops counting in it.
const SOLVER_STEP: &str = "hybrid_solver::integrator::Integrator*::step";

/// Each call of the lean point alone: set, step (less the solver's steps), get.
fn each_call(case: &str) -> Option<[u64; 3]> {
    let one = |f: &[&str]| common::callgrind::instructions_toggled(CASE, case, f);
    Some([one(&[SET])?, one(&[STEP, SOLVER_STEP])?, one(&[GET])?])
}

/// As [`each_call`] through FMI 3.0's functions (the "grid3" case).
fn each_call_fmi3() -> Option<[u64; 3]> {
    let one = |f: &[&str]| common::callgrind::instructions_toggled(CASE, "grid3", f);
    Some([
        one(&["fmi3SetFloat64"])?,
        one(&["fmi3DoStep", SOLVER_STEP])?,
        one(&["fmi3GetFloat64"])?,
    ])
}

/// The first `fmi2Instantiate` of a process: nothing of the FMU ran before it, and only what
/// runs inside it is counted.
fn first_instantiation() -> Option<u64> {
    common::callgrind::instructions_in(CASE, "setup", Some("fmi2Instantiate"))
}

fn main() {
    if let Ok(case) = std::env::var(CASE) {
        run_case(&case);
        return;
    }
    let counts: Vec<(&str, Option<u64>)> = ["setup", "single", "grid", "importer", "fastest"]
        .into_iter()
        .map(|c| (c, instructions(c)))
        .collect();
    let get = |name: &str| {
        counts
            .iter()
            .find(|(c, _)| *c == name)
            .and_then(|(_, n)| *n)
    };
    let first = first_instantiation();
    let (lean_calls, importer_calls, each) = (
        calls_beyond_solver("grid"),
        calls_beyond_solver("importer"),
        each_call("grid"),
    );
    let each3 = each_call_fmi3();
    let (fastest_calls, fastest_solver) = (
        calls_beyond_solver("fastest"),
        common::callgrind::instructions_toggled(CASE, "fastest", &[SOLVER_STEP]),
    );
    let (
        Some(setup),
        Some(single),
        Some(grid),
        Some(importer),
        Some(fastest),
        Some(first),
        Some(lean_calls),
        Some(importer_calls),
        Some([set, step, get_two]),
        Some([set3, step3, get3]),
        Some(fastest_calls),
        Some(fastest_solver),
    ) = (
        get("setup"),
        get("single"),
        get("grid"),
        get("importer"),
        get("fastest"),
        first,
        lean_calls,
        importer_calls,
        each,
        each3,
        fastest_calls,
        fastest_solver,
    )
    else {
        eprintln!("valgrind did not report instruction counts (is it installed?)");
        std::process::exit(1);
    };
    println!("fill-up (20 s), instructions under callgrind:");
    println!("  the process's first fmi2Instantiate   {:>12}", first);
    println!("  load, instantiate and initialise      {:>12}", setup);
    println!("  the 20 s in one fmi2DoStep            {:>12}", single);
    println!("  20 000 points of 1 ms                 {:>12}", grid);
    println!(
        "  the points add {:.1} M, {:.0} per point (set U, step, get p1 and p2; the master's loop included)",
        (grid - single) as f64 / 1e6,
        (grid - single) as f64 / 20_000.0
    );
    let per = |n: u64| n as f64 / 20_000.0;
    println!(
        "  the idle point, its three calls together (inside them, the solver's steps left out): {:.0} per point (set {:.0}, step {:.0}, get {:.0})",
        per(lean_calls),
        per(set),
        per(step),
        per(get_two)
    );
    println!(
        "  the same through FMI 3.0 (fmi3SetFloat64, fmi3DoStep, fmi3GetFloat64): {:.0} per point (set {:.0}, step {:.0}, get {:.0})",
        per(set3 + step3 + get3),
        per(set3),
        per(step3),
        per(get3)
    );
    println!("  20 000 importer's points of 1 ms      {:>12}", importer);
    println!(
        "  the points add {:.1} M, {:.0} per point (set all {} inputs, step, get {} outputs)",
        (importer - single) as f64 / 1e6,
        (importer - single) as f64 / 20_000.0,
        INPUTS.len(),
        RECORDED.len()
    );
    println!(
        "  inside the three calls, the solver's steps left out: {:.0} per point",
        per(importer_calls)
    );
    println!(
        "  the whole fill-up at rtol {FASTEST:e} on the grid (the process: loading, instantiation, 20 000 points) {:>12}",
        fastest
    );
    println!(
        "  of which the solver's steps {:.1} M, the points (inside the three calls, the solver's steps left out) {:.1} M",
        fastest_solver as f64 / 1e6,
        fastest_calls as f64 / 1e6
    );
}
