//! The FMU-state deserializer with structure-aware mutations: a valid serialised state of a
//! running instance, bytes of its payload overwritten by the fuzzer, and the checksum made
//! valid again (as a forger would). A state is either refused or runs: a step returns, and
//! values come back finite or with an error.
#![no_main]

use libfuzzer_sys::fuzz_target;
use protection_valve::fmi::fmustate::{deserialize, reseal, serialize};
use protection_valve::fmi::instance::{logger, Instance};
use protection_valve::fmi::variables;
use std::sync::OnceLock;

fn base() -> &'static (Vec<u8>, String) {
    static B: OnceLock<(Vec<u8>, String)> = OnceLock::new();
    B.get_or_init(|| {
        let (inst, guid) = protection_valve::fmi::stepped_instance(0.9, 20.0);
        (serialize(&inst.core, &guid), guid)
    })
}

fuzz_target!(|data: &[u8]| {
    let (bytes, guid) = base();
    let mut buf = bytes.clone();
    let header = 24 + guid.len();
    let payload = buf.len().saturating_sub(header + 8).max(1);
    for pair in data.chunks_exact(3) {
        let at = header + (usize::from(pair[0]) << 8 | usize::from(pair[1])) % payload;
        if let Some(x) = buf.get_mut(at) {
            *x = pair[2];
        }
    }
    reseal(&mut buf);
    let Ok(core) = deserialize(&buf, guid) else {
        return;
    };
    let mut inst = Instance::new(logger(None, c"fuzz".to_owned()));
    // A state of model exchange's phases is refused by a co-simulation instance.
    if inst.set_core(core).is_err() {
        return;
    }
    let t = inst.core.time;
    let _ = inst.do_step(t, 1e-2);
    let vars = variables::table();
    let reals: Vec<u32> = vars
        .iter()
        .filter(|v| v.ty == variables::VarType::Real)
        .map(|v| v.vr)
        .collect();
    let mut out = vec![0.0; reals.len()];
    if inst.get_real(&reals, &mut out).is_ok() {
        assert!(out.iter().all(|v| v.is_finite()));
    }
});
