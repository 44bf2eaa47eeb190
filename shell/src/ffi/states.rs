//! FMU states: get, set, free, serialise and deserialise, each checked as strictly as the API.

use super::*;

/// # Safety
/// `p` is NULL or a pointer handed out by this FMU's state functions and not yet freed.
unsafe fn fmu_state<'a, M: Model>(p: *mut c_void) -> Result<&'a mut FmuState<M>, Failure<M>> {
    if p.is_null() {
        return Err(CallError::Null("FMUstate").into());
    }
    // SAFETY: the contract above; only the leading tag is read before the type is known.
    let tag = unsafe { p.cast::<u64>().read_unaligned() };
    if tag != state_tag::<M>() {
        return Err(CallError::Argument("FMUstate was not made by this FMU".into()).into());
    }
    // SAFETY: the tag says p is an FmuState of this model handed out by this FMU.
    Ok(unsafe { &mut *p.cast::<FmuState<M>>() })
}

/// Free a state this FMU allocated.
///
/// # Safety
/// `addr` came from `Box::into_raw` of an `FmuState<M>` in `store` and is freed only once.
pub(super) unsafe fn free_state<M: Model>(addr: usize) {
    let p = addr as *mut FmuState<M>;
    // SAFETY: the contract above.
    let mut b = unsafe { Box::from_raw(p) };
    b.tag = 0;
    drop(b);
}

/// Store `core` in the importer's slot: a new state of `inst` if it is NULL, else overwrite
/// the one there.
///
/// # Safety
/// `*slot` is NULL or a state of this FMU.
unsafe fn store<M: Model>(
    inst: &mut Instance<M>,
    slot: &mut *mut c_void,
    core: Core<M>,
) -> Outcome<M> {
    if slot.is_null() {
        let p = Box::into_raw(Box::new(FmuState {
            tag: state_tag::<M>(),
            core,
        }));
        inst.owned_states.push(p as usize);
        *slot = p.cast();
    } else {
        // SAFETY: *slot is a state of this FMU by the contract.
        unsafe { fmu_state::<M>(*slot) }?.core = core;
    }
    Ok(Status::Ok)
}

/// # Safety
/// `c` is NULL or an instance of this FMU; `state` is NULL or valid for one pointer, which is
/// NULL or a state of this FMU.
pub unsafe fn get_fmu_state<M: Model>(c: *mut c_void, state: *mut *mut c_void) -> Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::GetFMUstate)?;
        // SAFETY: state is NULL or valid for one pointer (the FMI contract).
        let slot = unsafe { out(state, "the FMUstate pointer") }?;
        let core = inst.core.clone();
        // SAFETY: *slot is NULL or a state this FMU handed out (the FMI contract).
        unsafe { store(inst, slot, core) }
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::GetFMUstate, f) }
}

/// # Safety
/// `c` is NULL or an instance of this FMU; `state` is NULL or a state of this FMU.
pub unsafe fn set_fmu_state<M: Model>(c: *mut c_void, state: *mut c_void) -> Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::SetFMUstate)?;
        // SAFETY: state is NULL or a state this FMU handed out (the FMI contract).
        let core = unsafe { fmu_state::<M>(state) }?.core.clone();
        inst.set_core(core)?;
        Ok(Status::Ok)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SetFMUstate, f) }
}

/// # Safety
/// As for [`get_fmu_state`].
pub unsafe fn free_fmu_state<M: Model>(c: *mut c_void, state: *mut *mut c_void) -> Status {
    let f = |inst: &mut Instance<M>| {
        // Even a poisoned instance frees the importer's saved states: they would leak.
        if !inst.poisoned {
            inst.require(Call::FreeFMUstate)?;
        }
        // SAFETY: state is NULL or valid for one pointer (the FMI contract).
        let Some(slot) = (unsafe { state.as_mut() }) else {
            return Ok(Status::Ok);
        };
        if slot.is_null() {
            return Ok(Status::Ok);
        }
        // SAFETY: *slot is a state this FMU handed out (the FMI contract); checked by its tag.
        unsafe { fmu_state::<M>(*slot) }?;
        let at = inst.owned_states.iter().position(|a| *a == *slot as usize);
        let Some(at) = at else {
            return Err(CallError::Argument(
                "FMUstate was handed out by another instance: free it with that one".into(),
            )
            .into());
        };
        inst.owned_states.swap_remove(at);
        // SAFETY: the instance's own list says *slot came from Box::into_raw in `store` and
        // was not freed since.
        unsafe { free_state::<M>(*slot as usize) };
        *slot = std::ptr::null_mut();
        Ok(Status::Ok)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::FreeFMUstate, f) }
}

/// # Safety
/// `c` is NULL or an instance of this FMU; `state` is NULL or a state of this FMU; `size` is
/// NULL or valid for one `usize`.
pub unsafe fn serialized_size<M: Model>(
    c: *mut c_void,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::SerializedFMUstateSize)?;
        // SAFETY: size is NULL or valid for one usize (the FMI contract).
        let size = unsafe { out(size, "size") }?;
        // SAFETY: state is NULL or a state this FMU handed out (the FMI contract).
        let s = unsafe { fmu_state::<M>(state) }?;
        *size = state::serialize(&s.core, inst.guid()).len();
        Ok(Status::Ok)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SerializedFMUstateSize, f) }
}

/// # Safety
/// `c` is NULL or an instance of this FMU; `state` is NULL or a state of this FMU; `bytes` is
/// NULL or holds `size` bytes.
pub unsafe fn serialize<M: Model>(
    c: *mut c_void,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::SerializeFMUstate)?;
        // SAFETY: state is NULL or a state this FMU handed out (the FMI contract).
        let s = unsafe { fmu_state::<M>(state) }?;
        let data = state::serialize(&s.core, inst.guid());
        if size < data.len() {
            return Err(CallError::BufferTooSmall {
                size,
                needed: data.len(),
            }
            .into());
        }
        // SAFETY: bytes holds size >= data.len() bytes (the FMI contract).
        let dest = unsafe { slice_mut(bytes, data.len(), "serializedState") }?;
        dest.copy_from_slice(&data);
        Ok(Status::Ok)
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::SerializeFMUstate, f) }
}

/// # Safety
/// `c` is NULL or an instance of this FMU; `bytes` is NULL or holds `size` bytes; `state` is
/// NULL or valid for one pointer, which is NULL or a state of this FMU.
pub unsafe fn deserialize<M: Model>(
    c: *mut c_void,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    let f = |inst: &mut Instance<M>| {
        inst.require(Call::DeSerializeFMUstate)?;
        // SAFETY: state is NULL or valid for one pointer (the FMI contract).
        let slot = unsafe { out(state, "the FMUstate pointer") }?;
        // SAFETY: bytes is NULL or holds size bytes (the FMI contract).
        let data = unsafe { slice(bytes, size, "serializedState") }?;
        let core = state::deserialize::<M>(data, inst.guid()).map_err(CallError::StateRefused)?;
        // SAFETY: *slot is NULL or a state this FMU handed out (the FMI contract).
        unsafe { store(inst, slot, core) }
    };
    // SAFETY: c is NULL or an instance of this FMU (the FMI contract).
    unsafe { call(c, Call::DeSerializeFMUstate, f) }
}
