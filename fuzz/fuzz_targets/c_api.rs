//! Random call sequences on the C API: calls, value references, values, step sizes and
//! buffers decoded from the fuzzer's bytes. Nothing may crash, hang or abort.
#![no_main]

use libfuzzer_sys::fuzz_target;
use protection_valve::fmi::exports::*;
use protection_valve::fmi::logger::fixed_logger;
use protection_valve::fmi::types::*;
use protection_valve::fmi::variables;
use std::ffi::{c_char, c_int, CString};
use std::sync::OnceLock;

unsafe extern "C" fn quiet(
    _: fmi2ComponentEnvironment,
    _: fmi2String,
    _: c_int,
    _: fmi2String,
    _: fmi2String,
    _: *const c_char,
) {
}

fn tables() -> &'static (CString, Vec<u32>, Vec<u32>) {
    static T: OnceLock<(CString, Vec<u32>, Vec<u32>)> = OnceLock::new();
    T.get_or_init(|| {
        let t = variables::table();
        let guid = CString::new(variables::guid(&t)).unwrap_or_default();
        let reals = t
            .iter()
            .filter(|v| v.ty == variables::VarType::Real)
            .map(|v| v.vr)
            .collect();
        let ints = t
            .iter()
            .filter(|v| v.ty == variables::VarType::Integer)
            .map(|v| v.vr)
            .collect();
        (guid, reals, ints)
    })
}

struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn byte(&mut self) -> u8 {
        let (b, rest) = self.0.split_first().map_or((0, &[][..]), |(b, r)| (*b, r));
        self.0 = rest;
        b
    }
    fn real(&mut self) -> f64 {
        const POOL: [f64; 16] = [
            0.0,
            1e-3,
            1e-2,
            0.5,
            1.0,
            20.0,
            -1.0,
            f64::NAN,
            f64::INFINITY,
            1e300,
            -1e-18,
            1e-300,
            7.1e5,
            293.0,
            24.0,
            1.7e308,
        ];
        let b = self.byte();
        if b & 0x80 != 0 {
            let mut raw = [0u8; 8];
            for r in raw.iter_mut() {
                *r = self.byte();
            }
            f64::from_le_bytes(raw)
        } else {
            POOL[(b as usize) % POOL.len()]
        }
    }
    fn vr(&mut self, pool: &[u32]) -> u32 {
        let b = self.byte() as usize;
        pool.get(b % (pool.len() + 2))
            .copied()
            .unwrap_or(if b.is_multiple_of(2) { 9999 } else { u32::MAX })
    }
}

fuzz_target!(|data: &[u8]| {
    let (guid, reals, ints) = tables();
    let mut b = Bytes(data);
    let logger = Some(fixed_logger(quiet));
    let cb = fmi2CallbackFunctions {
        logger,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    // SAFETY: every pointer handed over is valid for the announced lengths.
    unsafe {
        // Co-simulation or model exchange, as the first byte says.
        let flags = b.byte();
        let c = fmi2Instantiate(
            c"fuzz".as_ptr(),
            if flags & 2 == 0 { FMI2_COSIMULATION } else { 0 },
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            i32::from(flags & 1),
        );
        if c.is_null() {
            return;
        }
        let mut states: Vec<fmi2FMUstate> = Vec::new();
        let mut t = 0.0;
        for _ in 0..64 {
            if b.0.is_empty() {
                break;
            }
            match b.byte() % 20 {
                0 => {
                    let (tol, start, stop) = (b.real(), b.real(), b.real());
                    let flags = b.byte();
                    if fmi2SetupExperiment(
                        c,
                        c_int::from(flags & 1),
                        tol,
                        start,
                        c_int::from(flags >> 1 & 1),
                        stop,
                    ) == fmi2Status::OK
                    {
                        t = start;
                    }
                }
                1 => {
                    fmi2EnterInitializationMode(c);
                }
                2 => {
                    fmi2ExitInitializationMode(c);
                }
                3 => {
                    let n = (b.byte() % 5) as usize;
                    let vrs: Vec<u32> = (0..n).map(|_| b.vr(reals)).collect();
                    let vals: Vec<f64> = (0..n).map(|_| b.real()).collect();
                    fmi2SetReal(c, vrs.as_ptr(), n, vals.as_ptr());
                }
                4 => {
                    let n = (b.byte() % 5) as usize;
                    let vrs: Vec<u32> = (0..n).map(|_| b.vr(reals)).collect();
                    let mut out = vec![0.0; n];
                    if fmi2GetReal(c, vrs.as_ptr(), n, out.as_mut_ptr()) == fmi2Status::OK {
                        assert!(out.iter().all(|v| v.is_finite()), "{vrs:?} {out:?}");
                    }
                }
                5 => {
                    let n = (b.byte() % 5) as usize;
                    let vrs: Vec<u32> = (0..n).map(|_| b.vr(ints)).collect();
                    let mut out = vec![0; n];
                    fmi2GetInteger(c, vrs.as_ptr(), n, out.as_mut_ptr());
                }
                6 => {
                    let h = b.real().abs().min(5.0);
                    let tc = if b.byte() & 3 == 0 { b.real() } else { t };
                    if fmi2DoStep(c, tc, h, 1) == fmi2Status::OK {
                        t = tc + h;
                    }
                }
                7 => {
                    fmi2Terminate(c);
                }
                8 => {
                    fmi2Reset(c);
                    t = 0.0;
                }
                9 => {
                    let mut s: fmi2FMUstate = std::ptr::null_mut();
                    if fmi2GetFMUstate(c, &mut s) == fmi2Status::OK && !s.is_null() {
                        states.push(s);
                    }
                }
                10 => {
                    if let Some(s) = states.get(b.byte() as usize % states.len().max(1)) {
                        fmi2SetFMUstate(c, *s);
                    }
                }
                11 => {
                    if let Some(s) = states.first().copied() {
                        let mut size = 0usize;
                        if fmi2SerializedFMUstateSize(c, s, &mut size) == fmi2Status::OK
                            && size < 1 << 20
                        {
                            let mut buf = vec![0u8; size];
                            if fmi2SerializeFMUstate(c, s, buf.as_mut_ptr().cast(), size)
                                == fmi2Status::OK
                            {
                                if let Some(x) = buf.get_mut(b.byte() as usize * 7 % size.max(1)) {
                                    *x ^= b.byte();
                                }
                                let mut back: fmi2FMUstate = std::ptr::null_mut();
                                if fmi2DeSerializeFMUstate(c, buf.as_ptr().cast(), size, &mut back)
                                    == fmi2Status::OK
                                {
                                    states.push(back);
                                }
                            }
                        }
                    }
                }
                12 => {
                    let names = [
                        c"logEvents".as_ptr(),
                        c"logNoSuch".as_ptr(),
                        c"logAll".as_ptr(),
                    ];
                    let n = (b.byte() % 4) as usize;
                    fmi2SetDebugLogging(c, c_int::from(b.byte() & 1), n.min(3), names.as_ptr());
                }
                13 => {
                    fmi2SetTime(c, b.real());
                }
                14 => {
                    // The states read back, one of them replaced, written again (any length).
                    let n = (b.byte() % 20) as usize;
                    let mut x = vec![0.0; n];
                    fmi2GetContinuousStates(c, x.as_mut_ptr(), n);
                    if let Some(v) = x.get_mut(b.byte() as usize % n.max(1)) {
                        *v = b.real();
                    }
                    fmi2SetContinuousStates(c, x.as_ptr(), n);
                }
                15 => {
                    let n = (b.byte() % 20) as usize;
                    let mut out = vec![0.0; n];
                    let s = if b.byte() & 1 == 0 {
                        fmi2GetDerivatives(c, out.as_mut_ptr(), n)
                    } else {
                        fmi2GetEventIndicators(c, out.as_mut_ptr(), n)
                    };
                    if s == fmi2Status::OK {
                        assert!(out.iter().all(|v| v.is_finite()), "{out:?}");
                    }
                }
                16 => {
                    let mut info = fmi2EventInfo::default();
                    match b.byte() % 3 {
                        0 => fmi2EnterEventMode(c),
                        1 => fmi2NewDiscreteStates(c, &mut info),
                        _ => fmi2EnterContinuousTimeMode(c),
                    };
                }
                17 => {
                    let (mut event, mut stop) = (0, 0);
                    fmi2CompletedIntegratorStep(c, 1, &mut event, &mut stop);
                }
                18 => {
                    let (nu, nk) = ((b.byte() % 4) as usize, (b.byte() % 4) as usize);
                    let unknowns: Vec<u32> = (0..nu).map(|_| b.vr(reals)).collect();
                    let knowns: Vec<u32> = (0..nk).map(|_| b.vr(reals)).collect();
                    let seed: Vec<f64> = (0..nk).map(|_| b.real()).collect();
                    let mut out = vec![0.0; nu];
                    let s = fmi2GetDirectionalDerivative(
                        c,
                        unknowns.as_ptr(),
                        nu,
                        knowns.as_ptr(),
                        nk,
                        seed.as_ptr(),
                        out.as_mut_ptr(),
                    );
                    if s == fmi2Status::OK {
                        assert!(out.iter().all(|v| v.is_finite()), "{out:?}");
                    }
                }
                _ => {
                    let mut x = 0.0;
                    let mut flag = 0;
                    fmi2GetRealStatus(c, c_int::from(b.byte() % 5), &mut x);
                    fmi2GetBooleanStatus(c, c_int::from(b.byte() % 5), &mut flag);
                }
            }
        }
        for mut s in states {
            fmi2FreeFMUstate(c, &mut s);
        }
        fmi2FreeInstance(c);
    }
});
