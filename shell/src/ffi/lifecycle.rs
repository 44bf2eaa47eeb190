//! The instance lifecycle: instantiation, freeing, logging set-up and the calls of one instance and no other arguments.

use super::*;

/// What an instantiation function received, converted by its face.
pub struct Instantiation {
    pub standard: Standard,
    /// the function's name, for messages
    pub function: &'static str,
    pub name: Option<CString>,
    pub token: Option<CString>,
    pub callback: Callback,
    /// the face's reason to refuse before anything else is checked (FMI 2.0: the callback
    /// struct is NULL)
    pub refused: Option<String>,
    /// the interface asked for: `Ok(true)` model exchange, or why it cannot be served
    pub exchange: Result<bool, String>,
    pub logging_on: bool,
    /// FMI 3.0 co-simulation: `eventModeUsed` and `earlyReturnAllowed`
    pub event_mode: bool,
    pub early_return: bool,
}

/// A new instance for the face, or NULL with the reason logged.
pub fn instantiate<M: Model>(req: Instantiation) -> *mut c_void {
    let r = catch_unwind(AssertUnwindSafe(|| {
        let categories = M::INFO.log_categories;
        let shown = req.name.clone().unwrap_or_else(|| c"(no name)".to_owned());
        let logger = Logger::new(req.callback, shown, categories);
        let fail = |msg: String| -> *mut c_void {
            logger.status(Status::Error, &format!("{}: {msg}", req.function));
            std::ptr::null_mut()
        };
        let Some(name) = req.name else {
            return fail("instanceName is NULL".into());
        };
        if name.to_bytes().iter().all(u8::is_ascii_whitespace) {
            return fail("instanceName is empty".into());
        }
        if let Some(why) = req.refused {
            return fail(why);
        }
        let exchange = match req.exchange {
            Ok(e) => e,
            Err(why) => return fail(why),
        };
        let mut inst = Instance::<M>::new(Logger::new(req.callback, name, categories));
        inst.exchange = exchange;
        inst.standard = req.standard;
        inst.event_mode = req.event_mode;
        inst.early_return = req.early_return;
        let token = req
            .token
            .map(|g| g.to_string_lossy().into_owned())
            .unwrap_or_default();
        if token != inst.guid() {
            let what = match req.standard {
                Standard::Fmi2 => "fmuGUID",
                Standard::Fmi3 => "instantiationToken",
            };
            return fail(format!(
                "{what} = \"{token}\", expected \"{}\"",
                inst.guid()
            ));
        }
        if req.logging_on {
            inst.logger.set_debug(true, None);
        }
        inst.logger.fix_initial();
        inst.refresh_quick();
        Box::into_raw(Box::new(Component {
            tag: Component::<M>::TAG,
            inst,
        }))
        .cast()
    }));
    r.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is NULL or an instance of this FMU, not used again afterwards.
pub unsafe fn free_instance<M: Model>(c: *mut c_void) {
    // SAFETY: c is NULL or an instance of this FMU, not used again afterwards.
    if unsafe { component::<M>(c) }.is_some() {
        let _ = catch_unwind(AssertUnwindSafe(|| {
            // SAFETY: the tag says c came from Box::into_raw in `instantiate`.
            let mut b = unsafe { Box::from_raw(c.cast::<Component<M>>()) };
            b.tag = 0;
            // The states the importer did not free go with the instance.
            for addr in std::mem::take(&mut b.inst.owned_states) {
                // SAFETY: each address in the list came from Box::into_raw in `store` and was
                // not freed since (FreeFMUState takes it off the list).
                unsafe { free_state::<M>(addr) };
            }
            drop(b);
        }));
    }
}

/// # Safety
/// `c` is NULL or an instance of this FMU; `categories` is NULL or holds `n` strings.
pub unsafe fn set_debug_logging<M: Model>(
    c: *mut c_void,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::SetDebugLogging)?;
        // SAFETY: categories is NULL or points to n strings (the FMI contract).
        let cats = unsafe { slice(categories, n, "categories") }?;
        if cats.is_empty() {
            inst.logger.set_debug(on, None);
            return Ok(Status::Ok);
        }
        let mut names = Vec::with_capacity(cats.len());
        for p in cats {
            // SAFETY: each entry is NULL or a string valid during the call.
            let name = unsafe { string(*p) }.ok_or(CallError::Null("a category name"))?;
            names.push(name.to_string_lossy().into_owned());
        }
        let unknown = inst.logger.set_debug(on, Some(&names));
        if unknown.is_empty() {
            return Ok(Status::Ok);
        }
        Err(CallError::Refused {
            status: Status::Warning,
            reason: format!(
                "unknown log categories {unknown:?} ignored; the FMU has {}",
                inst.logger.category_names().join(", ")
            ),
        }
        .into())
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SetDebugLogging, f) }
}

/// A function of one instance and no other arguments.
///
/// # Safety
/// `c` is NULL or an instance of this FMU.
pub unsafe fn simple<M: Model>(c: *mut c_void, which: Call) -> Status {
    let f = |inst: &mut Instance<M>| match which {
        Call::EnterInitializationMode => inst.enter_initialization_mode(),
        Call::ExitInitializationMode => inst.exit_initialization_mode(),
        Call::Terminate => inst.terminate(),
        Call::Reset => inst.reset(),
        Call::EnterEventMode => inst.enter_event_mode(),
        Call::EnterContinuousTimeMode => inst.enter_continuous_time_mode(),
        Call::EnterStepMode => inst.enter_step_mode(),
        Call::CancelStep => not_supported(
            inst,
            which,
            "canRunAsynchronuously=\"false\": fmi2DoStep never returns fmi2Pending",
        ),
        Call::Unavailable(why) => not_supported(inst, which, unavailable(why)),
        _ => Err(CallError::Unsupported("not a function of the instance alone").into()),
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, which, f) }
}

/// Why the FMU lacks the capability of function `name`.
fn unavailable(name: &str) -> &'static str {
    if name.contains("Configuration") {
        "the FMU has no structural parameters (no Configuration Mode)"
    } else if name.contains("Dependencies") {
        "providesPerElementDependencies=\"false\": the dependencies are in <ModelStructure>"
    } else if name.contains("ModelPartition") || name.contains("ScheduledExecution") {
        "the FMU has no <ScheduledExecution>"
    } else {
        "the FMU has no clocks"
    }
}
