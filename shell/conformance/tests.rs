// The conformance tests, each written once against `Api` and run for both standards by
// `both!`.

use super::api::{Api, Instance, Kind, State, LOG};
use super::fmi2::Fmi2;
use super::fmi3::Fmi3;
use super::support::{
    initialise, instantiate, into_phase, logged_by, named, on_fresh, output, ready, said,
};
use crate::fmu;
use fmi_shell::{Causality, Model as _, Status, VarType};
use std::ffi::CString;

both! {
fn null_pointers_and_zero_lengths_are_handled<A: Api>() {
    use Status::{Error, Ok};
    let null = std::ptr::null_mut::<f64>();
    let vr = [fmu::OUTPUT];
    let order = [1];
    // SAFETY: arrays of the announced lengths and live instances; some calls pass NULL or bad
    // arguments on purpose, which the FMU must refuse.
    unsafe {
        assert_eq!(A::do_step(std::ptr::null_mut(), 0.0, 1e-3, 0), Error);
        assert_eq!(A::get_real(std::ptr::null_mut(), std::ptr::null(), 0, null), Error);
        A::free(std::ptr::null_mut());
        // nvr = 0 with NULL arrays is fine.
        on_fresh::<A>(Ok, |c| A::get_real(c, std::ptr::null(), 0, null));
        on_fresh::<A>(Ok, |c| A::set_real(c, std::ptr::null(), 0, std::ptr::null()));
        on_fresh::<A>(Ok, |c| {
            let mut nothing: State = std::ptr::null_mut();
            A::free_state(c, &mut nothing)
        });
        // nvr > 0 with NULL is an error, not a crash.
        on_fresh::<A>(Error, |c| A::get_real(c, std::ptr::null(), 2, null));
        assert!(logged_by::<A>("nulls", "vr is NULL but 2 elements were announced"));
        on_fresh::<A>(Error, |c| A::get_real(c, vr.as_ptr(), 1, null));
        on_fresh::<A>(Error, |c| A::get_state(c, std::ptr::null_mut()));
        on_fresh::<A>(Error, |c| A::set_state(c, std::ptr::null_mut()));
        on_fresh::<A>(Error, |c| {
            A::serialized_size(c, std::ptr::null_mut(), std::ptr::null_mut())
        });
        on_fresh::<A>(Error, |c| {
            let mut nothing: State = std::ptr::null_mut();
            A::deserialize(c, std::ptr::null(), 10, &mut nothing)
        });
        on_fresh::<A>(Error, |c| A::set_debug_logging(c, 1, 3, std::ptr::null()));
        // Directional derivatives: along a known the FMU has, or refused with the reason.
        let directional = <fmu::Model as fmi_shell::Model>::DIRECTIONAL_DERIVATIVES;
        on_fresh::<A>(if directional { Ok } else { Error }, |c| {
            // The output moves with itself: the valve's is a state, a known of its own.
            let mut v = 0.0;
            A::directional(c, vr.as_ptr(), 1, vr.as_ptr(), 1, &1.0, &mut v)
        });
        assert!(directional || said::<A>("providesDirectionalDerivative"));
        on_fresh::<A>(Error, |c| {
            let none = std::ptr::null();
            A::directional(c, none, 1, none, 1, std::ptr::null(), null)
        });
        // Output derivatives of the output, where the model offers them (order 1).
        let derivatives = <fmu::Model as fmi_shell::Model>::OUTPUT_DERIVATIVES;
        on_fresh::<A>(if derivatives { Ok } else { Error }, |c| {
            let mut v = 0.0;
            A::output_derivatives(c, vr.as_ptr(), 1, order.as_ptr(), &mut v)
        });
        assert!(derivatives || said::<A>("maxOutputDerivativeOrder"));
        on_fresh::<A>(Error, |c| {
            A::output_derivatives(c, std::ptr::null(), 1, std::ptr::null(), null)
        });
        // Any non-zero boolean is true.
        let c = ready::<A>("booleans");
        assert_eq!(A::do_step(c, 0.0, 1e-3, 42), Ok);
        A::free(c);
        assert_eq!(A::version(), A::VERSION);
    }
    A::own_checks();
    // The instances used their own copy of the name after the importer freed it.
    let l = LOG.lock().map(|l| l.clone()).unwrap_or_default();
    let ours = named::<A>("");
    assert!(l
        .iter()
        .filter(|m| m.0.starts_with(&ours) && m.3.contains("NULL"))
        .all(|m| m.0 == named::<A>("nulls")));
    assert!(said::<A>("NULL"));
}
}

both! {
fn percent_signs_in_messages_are_not_formats<A: Api>() {
    // SAFETY: a live instance; the category array holds one string.
    unsafe {
        let c = instantiate::<A>("pct", Kind::CoSimulation);
        let cat = CString::new("no%sSuch%n").unwrap_or_default();
        let cats = [cat.as_ptr()];
        // An unknown category is ignored with a Warning (what importers expect).
        assert_eq!(A::set_debug_logging(c, 1, 1, cats.as_ptr()), Status::Warning);
        assert!(logged_by::<A>("pct", "unknown log categories [\"no%sSuch%n\"] ignored"));
        A::free(c);
    }
}
}

both! {
fn fmu_states_survive_free_order_and_reuse<A: Api>() {
    // SAFETY: live instances and the states they handed out; buffers of the sizes given.
    unsafe {
        let c = instantiate::<A>("states", Kind::CoSimulation);
        initialise::<A>(c);
        let at_start = output::<A>(c);
        let mut s: State = std::ptr::null_mut();
        assert_eq!(A::get_state(c, &mut s), Status::Ok);
        assert!(!s.is_null());
        let first = s;
        A::do_step(c, 0.0, 0.1, 0);
        let stepped = output::<A>(c);
        assert!(stepped != at_start, "the step moved nothing: {stepped}");
        // Reusing the same state object overwrites it in place.
        assert_eq!(A::get_state(c, &mut s), Status::Ok);
        assert_eq!(s, first);
        let mut size = 0usize;
        assert_eq!(A::serialized_size(c, s, &mut size), Status::Ok);
        let mut buf = vec![0u8; size];
        assert_eq!(A::serialize(c, s, buf.as_mut_ptr(), size - 1), Status::Error);
        assert_eq!(A::serialize(c, s, buf.as_mut_ptr(), size), Status::Ok);
        let mut t: State = std::ptr::null_mut();
        assert_eq!(A::deserialize(c, buf.as_ptr(), size, &mut t), Status::Ok);
        assert_eq!(A::set_state(c, t), Status::Ok);
        A::do_step(c, 0.1, 0.1, 0);
        assert_eq!(A::set_state(c, t), Status::Ok);
        assert_eq!(output::<A>(c), stepped);
        assert_eq!(A::time(c), Some(0.1));
        assert_eq!(A::free_state(c, &mut s), Status::Ok);
        assert!(s.is_null());
        assert_eq!(A::free_state(c, &mut t), Status::Ok);
        // A state handed over from a foreign pointer is refused, not dereferenced blindly.
        let mut junk = [0u64; 64];
        assert_eq!(A::set_state(c, junk.as_mut_ptr().cast()), Status::Error);
        A::free(c);
    }
}
}

both! {
#[cfg(feature = "panic-injection")]
fn a_panic_becomes_error_and_poisons_only_its_instance<A: Api>() {
    // SAFETY: live instances and the state one handed out; arrays of one element.
    unsafe {
        let a = instantiate::<A>("victim", Kind::CoSimulation);
        let b = instantiate::<A>("bystander", Kind::CoSimulation);
        for c in [a, b] {
            initialise::<A>(c);
        }
        let mut saved: State = std::ptr::null_mut();
        assert_eq!(A::get_state(a, &mut saved), Status::Ok);
        let vr = [fmi_shell::ffi::PANIC_VR];
        assert_eq!(A::set_real(a, vr.as_ptr(), 1, [1.0].as_ptr()), Status::Error);
        assert!(logged_by::<A>("victim", "panic injected"));
        // The poisoned instance still frees the importer's saved state (no leak).
        assert_eq!(A::free_state(a, &mut saved), Status::Ok);
        assert!(saved.is_null());
        assert_eq!(A::do_step(a, 0.0, 1e-3, 1), Status::Error);
        let only = format!("only {p}Reset and {p}FreeInstance", p = A::PREFIX);
        assert!(logged_by::<A>("victim", &only));
        assert_eq!(A::do_step(b, 0.0, 1e-3, 1), Status::Ok);
        assert_eq!(A::reset(a), Status::Ok);
        initialise::<A>(a);
        assert_eq!(A::do_step(a, 0.0, 1e-3, 1), Status::Ok);
        A::free(a);
        A::free(b);
    }
}
}

/// SplitMix64 for the random call sequences.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn real(&mut self) -> f64 {
        match self.below(8) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => -1.0,
            3 => 0.0,
            _ => (self.next() >> 11) as f64 / (1u64 << 53) as f64 * 1e6,
        }
    }
    fn maybe(&mut self, v: f64) -> Option<f64> {
        (self.below(2) == 0).then_some(v)
    }
}

/// Whether an instance of `A` named `name` caught a panic (logged as "internal error").
fn caught_panic<A: Api>(name: &str) -> bool {
    LOG.lock()
        .map(|l| {
            l.iter()
                .any(|m| m.0 == named::<A>(name) && m.3.contains("internal error"))
        })
        .unwrap_or(true)
}

both! {
/// Twenty thousand random calls in random order with random arguments, the standard's own
/// calls among them: every one returns a status, none panics inside the FMU (a caught panic
/// would poison the instance and log "internal error"), and the instance always finds its way
/// back through a reset. `CONFORMANCE_RANDOM_CALLS` sets another count (`./run test` gives the
/// multi-circuit valve, whose random steps integrate four elements, 2 000 under valgrind).
fn random_call_sequences_never_panic<A: Api>() {
    let vars = fmu::Model::variables();
    let real_vrs: Vec<u32> = vars.iter().map(|v| v.vr).chain([0, 9999]).collect();
    let mut rng = Rng(4242);
    let mut own = 0;
    // SAFETY: arrays of the announced lengths and a live instance; random arguments on
    // purpose, which the FMU must refuse.
    unsafe {
        let c = instantiate::<A>("random", Kind::CoSimulation);
        let mut state: State = std::ptr::null_mut();
        let mut time = 0.0;
        let mut steps_done = 0;
        let calls: usize = std::env::var("CONFORMANCE_RANDOM_CALLS")
            .ok()
            .and_then(|n| n.parse().ok())
            .unwrap_or(20000);
        for _ in 0..calls {
            let vr = [real_vrs[rng.below(real_vrs.len() as u64) as usize]];
            let status = match rng.below(17) {
                0 | 15 => {
                    own += 1;
                    let k = rng.below(A::OWN_CALLS);
                    let word = rng.next();
                    A::own_call(c, k, word)
                }
                1 => {
                    let tolerance = rng.maybe(1e-6);
                    let end = rng.real();
                    let stop = rng.maybe(end);
                    A::enter_initialization(c, tolerance, 0.0, stop)
                }
                2 => {
                    // Back to a running instance, as an importer recovering from an error does.
                    time = 0.0;
                    A::reset(c);
                    A::enter_initialization(c, None, 0.0, None);
                    A::exit_initialization(c)
                }
                3..=5 => {
                    let h = if rng.below(4) == 0 { rng.real() } else { 1e-3 };
                    let t = if rng.below(8) == 0 { rng.real() } else { time };
                    let s = A::do_step(c, t, h, 1);
                    if s == Status::Ok {
                        time += h;
                        steps_done += 1;
                    }
                    s
                }
                6 | 7 => A::set_real(c, vr.as_ptr(), 1, [rng.real()].as_ptr()),
                8 => {
                    let mut v = [0.0];
                    A::get_real(c, vr.as_ptr(), 1, v.as_mut_ptr())
                }
                9 => {
                    // the discrete types' calls, with values in and out of any domain
                    let x = rng.below(7) as i32 - 3;
                    let (mut v, mut w) = ([0], [0i64]);
                    match rng.below(6) {
                        0 => A::get_integer(c, vr.as_ptr(), 1, v.as_mut_ptr()),
                        1 => A::set_integer(c, vr.as_ptr(), 1, [x].as_ptr()),
                        2 => A::get_boolean(c, vr.as_ptr(), 1, v.as_mut_ptr()),
                        3 => A::set_boolean(c, vr.as_ptr(), 1, [x].as_ptr()),
                        4 => A::get_enumeration(c, vr.as_ptr(), 1, w.as_mut_ptr()),
                        _ => A::set_enumeration(c, vr.as_ptr(), 1, [i64::from(x)].as_ptr()),
                    }
                }
                10 => A::get_state(c, &mut state),
                11 => {
                    if state.is_null() {
                        Status::Ok
                    } else {
                        let s = A::set_state(c, state);
                        if s == Status::Ok {
                            if let Some(t) = A::time(c) {
                                time = t;
                            }
                        }
                        s
                    }
                }
                12 => {
                    // Random bytes, sometimes a real buffer with a flipped byte.
                    let mut buf: Vec<u8> =
                        (0..rng.below(300)).map(|_| rng.next() as u8).collect();
                    if !state.is_null() && rng.below(2) == 0 {
                        let mut size = 0usize;
                        if A::serialized_size(c, state, &mut size) == Status::Ok {
                            buf = vec![0; size];
                            A::serialize(c, state, buf.as_mut_ptr(), size);
                            let i = rng.below(size as u64) as usize;
                            if let Some(b) = buf.get_mut(i) {
                                *b ^= 1;
                            }
                        }
                    }
                    let mut out: State = std::ptr::null_mut();
                    let s = A::deserialize(c, buf.as_ptr(), buf.len(), &mut out);
                    A::free_state(c, &mut out);
                    s
                }
                13 => A::terminate(c),
                14 => {
                    time = 0.0;
                    A::reset(c)
                }
                _ => {
                    let mut v = [0.0];
                    let vr = [rng.below(16) as u32];
                    A::directional(c, vr.as_ptr(), 1, vr.as_ptr(), 1, &1.0, v.as_mut_ptr())
                }
            };
            assert!(status <= Status::Error, "{status:?}");
        }
        A::free_state(c, &mut state);
        A::free(c);
        println!("{steps_done} successful steps, {own} of the standard's own calls");
        assert!(steps_done > calls / 100, "only {steps_done} steps: the sequence hardly ran");
        assert!(own > calls / 20, "only {own} of the standard's own calls");
    }
    assert!(!caught_panic::<A>("random"), "a panic was caught inside the FMU");
}
}

both! {
/// A state belongs to the instance that handed it out: another instance refuses to free it,
/// and the states an importer forgets go with their instance (valgrind and AddressSanitizer
/// runs of this test see no leak).
fn fmu_states_belong_to_their_instance_and_go_with_it<A: Api>() {
    // SAFETY: live instances and state pointers they handed out; one foreign free on purpose.
    unsafe {
        let a = instantiate::<A>("owner", Kind::CoSimulation);
        let b = instantiate::<A>("other", Kind::CoSimulation);
        initialise::<A>(a);
        initialise::<A>(b);
        let mut s: State = std::ptr::null_mut();
        assert_eq!(A::get_state(a, &mut s), Status::Ok);
        assert_eq!(A::free_state(b, &mut s), Status::Error);
        assert!(logged_by::<A>("other", "handed out by another instance"));
        assert!(!s.is_null());
        // Another instance of the same FMU may still restore it.
        assert_eq!(A::reset(b), Status::Ok);
        assert_eq!(A::set_state(b, s), Status::Ok);
        assert_eq!(A::free_state(a, &mut s), Status::Ok);
        assert!(s.is_null());
        // Forgotten ones: freed with the instance.
        let mut kept = [std::ptr::null_mut(); 3];
        for k in kept.iter_mut() {
            assert_eq!(A::get_state(a, k), Status::Ok);
        }
        A::free(a);
        A::free(b);
    }
}
}

both! {
fn model_exchange_is_offered_exactly_when_the_model_has_it<A: Api>() {
    let exchange = <fmu::Model as fmi_shell::Model>::MODEL_EXCHANGE.is_some();
    let c = instantiate::<A>("me", Kind::ModelExchange);
    assert_eq!(!c.is_null(), exchange);
    if c.is_null() {
        assert!(logged_by::<A>("me", A::NO_MODEL_EXCHANGE));
        // The model-exchange functions refuse a co-simulation instance, with the reason.
        // SAFETY: the arrays hold what the calls are told.
        unsafe {
            let c = ready::<A>("cs");
            let mut x = [0.0; 4];
            assert_eq!(A::get_continuous_states(c, x.as_mut_ptr(), 4), Status::Error);
            A::free(c);
        }
        assert!(logged_by::<A>("cs", A::MODEL_EXCHANGE_CALLS[4]));
        return;
    }
    // SAFETY: c is a live model-exchange instance.
    unsafe {
        initialise::<A>(c);
        // Model exchange's state machine: event mode after initialisation, no step.
        assert_eq!(A::do_step(c, 0.0, 1e-3, 1), Status::Error);
        A::reset(c);
        initialise::<A>(c);
        assert_eq!(A::update_discrete_states(c), Status::Ok);
        assert_eq!(A::enter_continuous_time_mode(c), Status::Ok);
        assert_eq!(A::set_time(c, 1e-3), Status::Ok);
        assert_eq!(A::enter_event_mode(c), Status::Ok);
        assert_eq!(A::terminate(c), Status::Ok);
        A::free(c);
    }
}
}

/// The model-exchange function `k` of [`Api::MODEL_EXCHANGE_CALLS`], called on `c` with
/// arrays of `n` states and `ni` event indicators.
pub unsafe fn model_exchange_call<A: Api>(c: Instance, k: usize, n: usize, ni: usize) -> Status {
    let (mut x, mut z) = (vec![0.0; n], vec![0.0; ni]);
    // SAFETY: c is live; every array holds what the call is told.
    unsafe {
        match k {
            0 => A::enter_event_mode(c),
            1 => A::update_discrete_states(c),
            2 => A::enter_continuous_time_mode(c),
            3 => A::set_time(c, 1e-4),
            4 => A::get_continuous_states(c, x.as_mut_ptr(), n),
            5 => A::set_continuous_states(c, x.as_ptr(), n),
            6 => A::get_derivatives(c, x.as_mut_ptr(), n),
            7 => A::get_event_indicators(c, z.as_mut_ptr(), ni),
            8 => A::get_nominals(c, x.as_mut_ptr(), n),
            _ => A::completed_integrator_step(c),
        }
    }
}

/// The model-exchange calls of `A` that an initialised model-exchange instance does not
/// refuse with an error, by name: each on an instance of its own, so that one refusal does
/// not leave the next call in the error state.
unsafe fn accepted_model_exchange_calls<A: Api>(n: usize, ni: usize) -> Vec<&'static str> {
    let accepted = |k: usize| {
        let c = instantiate::<A>("me-accepts", Kind::ModelExchange);
        assert!(!c.is_null());
        // SAFETY: c is live; as model_exchange_call.
        unsafe {
            initialise::<A>(c);
            let s = model_exchange_call::<A>(c, k, n, ni);
            A::free(c);
            s != Status::Error
        }
    };
    (0..A::MODEL_EXCHANGE_CALLS.len())
        .filter(|&k| accepted(k))
        .map(|k| A::MODEL_EXCHANGE_CALLS[k])
        .collect()
}

both! {
fn a_co_simulation_instance_refuses_every_model_exchange_call<A: Api>() {
    let sizes = <fmu::Model as fmi_shell::Model>::MODEL_EXCHANGE;
    let (n, ni) = sizes.map_or((4, 2), |s| (s.states, s.indicators.max(1)));
    // SAFETY: live instances; arrays of the announced lengths.
    unsafe {
        // Instantiated, in initialisation mode, initialised, after a step, terminated, and in
        // the error state (phases both interfaces share): each model-exchange call an error
        // with the function named in the log.
        for phase in 0..6 {
            for (k, f) in A::MODEL_EXCHANGE_CALLS.iter().enumerate() {
                let name = format!("cs-refuses-me-{phase}-{k}");
                let c = instantiate::<A>(&name, Kind::CoSimulation);
                assert!(!c.is_null());
                into_phase::<A>(c, phase);
                let s = model_exchange_call::<A>(c, k, n, ni);
                assert_eq!(s, Status::Error, "{f} in phase {phase}");
                assert!(logged_by::<A>(&name, f), "{f} refused without naming it");
                A::free(c);
            }
        }
        // The check can fail: a model-exchange instance, where the model has one, accepts
        // these calls, and the count sees it.
        if sizes.is_some() {
            let seen = accepted_model_exchange_calls::<A>(n, ni);
            assert!(seen.len() >= 5, "a model-exchange instance accepted only {seen:?}");
        } else {
            // Without one, a call the co-simulation instance does take is seen as taken.
            let c = ready::<A>("cs-accepts");
            assert_eq!(A::do_step(c, 0.0, 1e-3, 1), Status::Ok);
            A::free(c);
        }
    }
}
}

both! {
fn random_model_exchange_sequences_never_panic<A: Api>() {
    // A co-simulation-only model gets the same random calls on a co-simulation instance, and
    // must refuse every model-exchange call among them.
    let sizes = <fmu::Model as fmi_shell::Model>::MODEL_EXCHANGE;
    let refuse = sizes.is_none();
    let vars = fmu::Model::variables();
    let vrs: Vec<u32> = vars.iter().map(|v| v.vr).chain([9999]).collect();
    let mut rng = Rng(777);
    let (n, ni) = sizes.map_or((4, 2), |s| (s.states, s.indicators));
    let kind = if refuse {
        Kind::CoSimulation
    } else {
        Kind::ModelExchange
    };
    let mut refused = 0;
    // SAFETY: arrays of the announced lengths (or of the wrong length on purpose, but never
    // shorter than the length given) and a live instance.
    unsafe {
        let c = instantiate::<A>("random-me", kind);
        assert!(!c.is_null());
        let mut state: State = std::ptr::null_mut();
        let mut x = vec![0.0; n + 4];
        let (mut derivatives_ok, mut time) = (0, 0.0);
        for _ in 0..20000 {
            let len = if rng.below(10) == 0 {
                rng.below(n as u64 + 4) as usize
            } else {
                n
            };
            let choice = rng.below(14);
            let status = match choice {
                0 => {
                    time = 0.0;
                    A::reset(c);
                    initialise::<A>(c);
                    Status::Ok
                }
                1 => A::enter_event_mode(c),
                2 => A::update_discrete_states(c),
                3 => A::enter_continuous_time_mode(c),
                4 => {
                    time += if rng.below(6) == 0 { rng.real() } else { 1e-4 };
                    A::set_time(c, time)
                }
                5 => A::get_continuous_states(c, x.as_mut_ptr(), len),
                6 => {
                    // The states read back, nudged, sometimes garbage.
                    let k = rng.below(n as u64) as usize;
                    if let Some(v) = x.get_mut(k) {
                        *v = if rng.below(4) == 0 { rng.real() } else { *v * 1.0001 };
                    }
                    A::set_continuous_states(c, x.as_ptr(), len)
                }
                7 | 8 => {
                    let mut dx = vec![0.0; n + 4];
                    let s = A::get_derivatives(c, dx.as_mut_ptr(), len);
                    if s == Status::Ok {
                        derivatives_ok += 1;
                    }
                    s
                }
                9 => {
                    let mut z = vec![0.0; ni + 4];
                    A::get_event_indicators(c, z.as_mut_ptr(), if len == n { ni } else { len })
                }
                10 => A::completed_integrator_step(c),
                11 => {
                    let vr = [vrs[rng.below(vrs.len() as u64) as usize]];
                    A::set_real(c, vr.as_ptr(), 1, [rng.real()].as_ptr())
                }
                12 => A::get_state(c, &mut state),
                _ => {
                    if state.is_null() {
                        Status::Ok
                    } else {
                        A::set_state(c, state)
                    }
                }
            };
            assert!(status <= Status::Error, "{status:?}");
            if refuse && (1..=10).contains(&choice) {
                assert_eq!(status, Status::Error, "model-exchange call {choice} taken");
                refused += 1;
            }
        }
        A::free_state(c, &mut state);
        A::free(c);
        if refuse {
            assert!(refused > 10_000, "only {refused} model-exchange calls made");
        } else {
            assert!(derivatives_ok > 100, "only {derivatives_ok} derivative evaluations");
        }
    }
    assert!(!caught_panic::<A>("random-me"), "a panic was caught inside the FMU");
}
}

both! {
/// The calls a master makes at every point (a set of a value held already, a step, a get)
/// have quick paths that skip the instance's checks, found once after each call the whole
/// way: through the phases of an instance with logging off, each is still allowed exactly
/// where the standard allows it, and logging switched on and off again between steps is
/// seen by the next step.
fn the_calls_of_a_point_keep_the_phase_rules_with_logging_off<A: Api>() {
    let vars = fmu::Model::variables();
    // Every FMU of the workspace has one; a new FMU without is told so rather than skipped.
    let (input_vr, input_start) = vars
        .iter()
        .filter(|v| v.causality == Causality::Input && v.ty == VarType::Real)
        .find_map(|v| Some((v.vr, v.start?)))
        .expect("the conformance tests set a Real input with a start value: this FMU has none");
    // SAFETY: live instances; arrays of one element.
    unsafe {
        // Instantiated, in initialisation mode, initialised, after a step, terminated, and in
        // the error state; each call on an instance of its own (a refused call leaves the
        // instance in the error state).
        let ok_if = |allowed: bool| if allowed { Status::Ok } else { Status::Error };
        for phase in 0..6 {
            for call in 0..3 {
                let name = format!("point-phases-{phase}-{call}");
                let c = super::support::instantiate_logging::<A>(&name, Kind::CoSimulation, 0);
                assert!(!c.is_null());
                into_phase::<A>(c, phase);
                match call {
                    0 => {
                        let mut v = f64::NAN;
                        let get = A::get_real(c, [fmu::OUTPUT].as_ptr(), 1, &mut v);
                        assert_eq!(get, ok_if(phase >= 1), "get in phase {phase}");
                    }
                    1 => {
                        let set = A::set_real(c, [input_vr].as_ptr(), 1, [input_start].as_ptr());
                        assert_eq!(set, ok_if(phase <= 3), "set of a held input in phase {phase}");
                    }
                    _ => {
                        let t = if phase >= 3 { 1e-3 } else { 0.0 };
                        let step = A::do_step(c, t, 1e-3, 1);
                        assert_eq!(step, ok_if(phase == 2 || phase == 3), "step in phase {phase}");
                    }
                }
                A::free(c);
            }
        }
        // Logging switched on between steps, then off, and so twice: each three steps with it
        // on log what three steps of an instance logging from its instantiation log, and
        // none with it off (the quick step, which logs nothing, is taken only then).
        let lines = |name: &str| {
            let who = named::<A>(name);
            // a poisoned log is a failed test, not a count of zero
            LOG.lock()
                .map(|l| l.iter().filter(|m| m.0 == who).count())
                .expect("the log's lock")
        };
        let steps = |c: Instance, t: &mut f64| {
            for _ in 0..3 {
                assert_eq!(A::do_step(c, *t, 1e-3, 1), Status::Ok);
                *t += 1e-3;
            }
        };
        let reference = instantiate::<A>("point-logging-from-start", Kind::CoSimulation);
        assert!(!reference.is_null());
        A::enter_initialization(reference, None, 0.0, None);
        A::exit_initialization(reference);
        let before = lines("point-logging-from-start");
        steps(reference, &mut 0.0);
        let per_three = lines("point-logging-from-start") - before;
        A::free(reference);
        // the comparison below sees the switch only where steps log: for such an FMU a count
        // of zero is the defect (logging never switched on), not agreement
        assert_eq!(per_three > 0, fmu::STEP_LOGS, "{per_three} lines in three logged steps");

        let c = super::support::instantiate_logging::<A>("point-logging", Kind::CoSimulation, 0);
        assert!(!c.is_null());
        A::enter_initialization(c, None, 0.0, None);
        A::exit_initialization(c);
        let mut t = 0.0;
        for on in [1, 0, 1, 0] {
            assert_eq!(A::set_debug_logging(c, on, 0, std::ptr::null()), Status::Ok);
            let before = lines("point-logging");
            steps(c, &mut t);
            let logged = lines("point-logging") - before;
            let expected = if on == 1 { per_three } else { 0 };
            assert_eq!(logged, expected, "lines of three steps with logging {on}");
        }
        assert_eq!(A::time(c).map(|x| (x - t).abs() < 1e-12), Some(true));
        A::free(c);
    }
}
}

both! {
/// A get of a known and an unknown reference is refused with Error on the quick path
/// (logging off) as on the whole way (logging on), and leaves the values as the whole way
/// leaves them: FMI 3.0's get, which finds every reference first, writes none; FMI 2.0's
/// writes those before the unknown one.
fn a_refused_get_writes_what_the_whole_way_writes<A: Api>() {
    let written = |logging: u8| {
        let name = format!("refused-get-{logging}");
        let c = super::support::instantiate_logging::<A>(&name, Kind::CoSimulation, logging);
        assert!(!c.is_null());
        let mut out = [-1.0, -1.0];
        // SAFETY: a live instance; arrays of two elements.
        unsafe {
            into_phase::<A>(c, 2);
            let s = A::get_real(c, [fmu::OUTPUT, 0x7fff_fff0].as_ptr(), 2, out.as_mut_ptr());
            assert_eq!(s, Status::Error, "logging {logging}");
            A::free(c);
        }
        assert_eq!(out[1].to_bits(), (-1.0f64).to_bits(), "logging {logging}");
        out[0].to_bits() != (-1.0f64).to_bits()
    };
    let (quick, whole) = (written(0), written(7));
    assert_eq!(quick, whole, "the value before the unknown reference");
    assert_eq!(whole, A::PREFIX == "fmi2", "the value before the unknown reference");
}
}

/// A value of `v`'s declared domain other than `start`, and one outside it (none for a
/// Boolean, whose every C value is true or false).
fn other_and_outside(
    v: &fmi_shell::Variable<<fmu::Model as fmi_shell::Model>::Binding>,
    start: i64,
) -> (i64, Option<i64>) {
    match (v.ty, v.declared) {
        (_, Some(t)) => {
            let other = t
                .items
                .iter()
                .map(|i| i64::from(i.value))
                .find(|x| *x != start);
            let past = t
                .items
                .iter()
                .map(|i| i64::from(i.value))
                .max()
                .unwrap_or(0)
                + 1;
            (other.unwrap_or(start), Some(past))
        }
        (VarType::Boolean, None) => (1 - start, None),
        _ => {
            let (lo, hi) = (v.min.map(|m| m as i64), v.max.map(|m| m as i64));
            let other = if hi.is_none_or(|hi| start < hi) {
                start + 1
            } else {
                start - 1
            };
            (other, hi.map(|h| h + 1).or(lo.map(|l| l - 1)))
        }
    }
}

both! {
/// Every Integer, Boolean and Enumeration the FMU may set: its start value read back, another
/// value of its domain taken, a value outside the domain refused alone with Discard (the
/// variable keeps its value and the log says why), and the calculated ones refused with
/// Error; through the functions of its type only.
fn discrete_values_are_set_within_their_domains<A: Api>() {
    let vars = fmu::Model::variables();
    // SAFETY: a live instance; every array holds the one element announced.
    unsafe {
        let c = instantiate::<A>("discrete", Kind::CoSimulation);
        assert_eq!(A::enter_initialization(c, None, 0.0, None), Status::Ok);
        let get = |vr: u32, ty: VarType| -> (Status, i64) {
            let vr = [vr];
            match ty {
                VarType::Boolean => {
                    let mut x = -1;
                    (A::get_boolean(c, vr.as_ptr(), 1, &mut x), i64::from(x))
                }
                VarType::Enumeration => {
                    let mut x = -1;
                    (A::get_enumeration(c, vr.as_ptr(), 1, &mut x), x)
                }
                _ => {
                    let mut x = -1;
                    (A::get_integer(c, vr.as_ptr(), 1, &mut x), i64::from(x))
                }
            }
        };
        let set = |vr: u32, ty: VarType, x: i64| -> Status {
            let vr = [vr];
            match ty {
                VarType::Boolean => A::set_boolean(c, vr.as_ptr(), 1, [x as i32].as_ptr()),
                VarType::Enumeration => A::set_enumeration(c, vr.as_ptr(), 1, [x].as_ptr()),
                _ => A::set_integer(c, vr.as_ptr(), 1, [x as i32].as_ptr()),
            }
        };
        for v in vars.iter().filter(|v| v.ty != VarType::Real) {
            let Some(start) = v.start.map(|s| s as i64) else {
                continue;
            };
            assert_eq!(get(v.vr, v.ty), (Status::Ok, start), "{}", v.name);
            let (other, outside) = other_and_outside(v, start);
            assert_eq!(set(v.vr, v.ty, other), Status::Ok, "{}", v.name);
            assert_eq!(get(v.vr, v.ty), (Status::Ok, other), "{}", v.name);
            if let Some(outside) = outside {
                assert_eq!(set(v.vr, v.ty, outside), Status::Discard, "{} = {outside}", v.name);
                assert_eq!(get(v.vr, v.ty), (Status::Ok, other), "{}", v.name);
                assert!(
                    logged_by::<A>("discrete", &format!("{} = {outside}", v.name)),
                    "{} = {outside}",
                    v.name
                );
            }
            // Back to the start for the initialisation below.
            assert_eq!(set(v.vr, v.ty, start), Status::Ok, "{}", v.name);
        }
        assert_eq!(A::exit_initialization(c), Status::Ok);
        // No function of another type reaches a variable (the refusals leave the instance
        // in the error state, where values are still read).
        for v in vars.iter().filter(|v| v.ty != VarType::Real) {
            for ty in [VarType::Boolean, VarType::Integer, VarType::Enumeration] {
                let fmi2_alike = A::PREFIX == "fmi2" && ty.integer_like() && v.ty.integer_like();
                if ty == v.ty || fmi2_alike {
                    continue;
                }
                assert_eq!(get(v.vr, ty).0, Status::Error, "{} as {ty:?}", v.name);
            }
            let mut x = 0.0;
            assert_eq!(A::get_real(c, [v.vr].as_ptr(), 1, &mut x), Status::Error, "{}", v.name);
        }
        A::free(c);
        // Each refusal with Error on an instance of its own (Error ends in the error state):
        // a calculated one is the FMU's, a fixed one is set before initialisation only.
        for v in vars.iter().filter(|v| v.ty != VarType::Real) {
            let ty = if v.ty == VarType::Enumeration { VarType::Enumeration } else { VarType::Integer };
            let c = match (v.start, v.causality) {
                (None, _) => {
                    let c = instantiate::<A>("calculated", Kind::CoSimulation);
                    assert_eq!(A::enter_initialization(c, None, 0.0, None), Status::Ok);
                    c
                }
                (Some(_), Causality::Parameter) => ready::<A>("calculated"),
                _ => continue,
            };
            let vr = [v.vr];
            let status = match (v.ty, ty) {
                (VarType::Boolean, _) => A::set_boolean(c, vr.as_ptr(), 1, [1].as_ptr()),
                (_, VarType::Enumeration) => A::set_enumeration(c, vr.as_ptr(), 1, [1].as_ptr()),
                _ => A::set_integer(c, vr.as_ptr(), 1, [1].as_ptr()),
            };
            assert_eq!(status, Status::Error, "{}", v.name);
            assert!(logged_by::<A>("calculated", v.name), "{}", v.name);
            A::free(c);
        }
    }
}
}

both! {
/// Every Real input with a declared bound: a value past it by more than round-off is refused
/// alone with Discard and the input keeps its value; one past it by round-off is taken as
/// the bound.
fn real_inputs_outside_their_declared_domain_are_refused<A: Api>() {
    let vars = fmu::Model::variables();
    let bounded = vars.iter().filter(|v| {
        v.ty == VarType::Real && v.causality == Causality::Input && (v.min.is_some() || v.max.is_some())
    });
    // SAFETY: a live instance; every array holds the one element announced.
    unsafe {
        let c = instantiate::<A>("domain", Kind::CoSimulation);
        assert_eq!(A::enter_initialization(c, None, 0.0, None), Status::Ok);
        let get = |vr: u32| {
            let mut x = f64::NAN;
            assert_eq!(A::get_real(c, [vr].as_ptr(), 1, &mut x), Status::Ok);
            x
        };
        for v in bounded {
            let before = get(v.vr);
            let sides = [(v.min, -1.0, "below its minimum"), (v.max, 1.0, "above its maximum")];
            for (bound, sign, side) in sides {
                let Some(bound) = bound else { continue };
                let scale = bound.abs().max(v.nominal.unwrap_or(1.0));
                let far = bound + sign * 1e-3 * scale;
                assert_eq!(A::set_real(c, [v.vr].as_ptr(), 1, [far].as_ptr()), Status::Discard, "{}", v.name);
                assert_eq!(get(v.vr), before, "{}", v.name);
                assert!(logged_by::<A>("domain", &format!("{} = ", v.name)) && logged_by::<A>("domain", side), "{} {side}", v.name);
                let near = bound + sign * 2.0 * f64::EPSILON * scale;
                assert_eq!(A::set_real(c, [v.vr].as_ptr(), 1, [near].as_ptr()), Status::Ok, "{}", v.name);
                assert_eq!(get(v.vr), bound, "{}", v.name);
                assert_eq!(A::set_real(c, [v.vr].as_ptr(), 1, [before].as_ptr()), Status::Ok, "{}", v.name);
            }
        }
        A::free(c);
    }
}
}
