//! One step of RODAS4 (Hairer & Wanner, Solving ODEs II, section IV.7, code `rodas.f`,
//! `METH = 1`): six stages, order 4 with an embedded order-3 solution, stiffly accurate and
//! L-stable, with its order-3 dense output. Coefficients as published in `rodas.f`.

use super::lu::Lu;
use nalgebra::{SMatrix, SVector};

pub const GAMMA: f64 = 0.25;

const A21: f64 = 1.544;
const A31: f64 = 0.946_678_528_081_582_6;
const A32: f64 = 0.255_701_169_898_328_4;
const A41: f64 = 3.314_825_187_068_521;
const A42: f64 = 2.896_124_015_972_201;
const A43: f64 = 0.998_641_913_997_781_7;
const A51: f64 = 1.221_224_509_226_641;
const A52: f64 = 6.019_134_481_288_629;
const A53: f64 = 12.537_083_329_320_87;
const A54: f64 = -0.687_886_036_105_895;

const C21: f64 = -5.6688;
const C31: f64 = -2.430_093_356_833_875;
const C32: f64 = -0.206_359_915_709_191_5;
const C41: f64 = -0.107_352_905_815_137_5;
const C42: f64 = -9.594_562_251_023_355;
const C43: f64 = -20.470_286_148_096_16;
const C51: f64 = 7.496_443_313_967_647;
const C52: f64 = -10.246_804_314_643_52;
const C53: f64 = -33.999_903_528_199_05;
const C54: f64 = 11.708_908_932_061_6;
const C61: f64 = 8.083_246_795_921_522;
const C62: f64 = -7.981_132_988_064_893;
const C63: f64 = -31.521_594_328_743_71;
const C64: f64 = 16.319_305_431_231_36;
const C65: f64 = -6.058_818_238_834_054;

const D21: f64 = 10.126_235_083_445_86;
const D22: f64 = -7.487_995_877_610_167;
const D23: f64 = -34.800_918_615_557_47;
const D24: f64 = -7.992_771_707_568_823;
const D25: f64 = 1.025_137_723_295_662;
const D31: f64 = -0.676_280_339_280_125_3;
const D32: f64 = 6.087_714_651_680_015;
const D33: f64 = 16.430_843_208_924_78;
const D34: f64 = 24.767_225_114_183_86;
const D35: f64 = -6.594_389_125_716_872;

/// What one attempted step produces.
pub struct StepResult<const N: usize> {
    pub y1: SVector<f64, N>,
    /// difference between the order-4 and the embedded order-3 solution
    pub err: SVector<f64, N>,
    /// dense output: `y(s) = (1-s)*y0 + s*(y1 + (1-s)*(c3 + s*c4))`
    pub c3: SVector<f64, N>,
    pub c4: SVector<f64, N>,
}

/// Why a step attempt failed (the caller shrinks the step and tries again).
#[derive(Debug, Clone, PartialEq)]
pub enum StepFailure {
    /// `I/(gamma*h) - J` was singular
    Singular,
    /// a stage left the valid region or produced non-finite values
    Invalid(String),
}

/// Attempt one step of size `h` from `y0` with `f0 = f(y0)` and Jacobian `jac`.
pub fn step<const N: usize, F, C>(
    f: F,
    check: C,
    y0: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    jac: &SMatrix<f64, N, N>,
    h: f64,
) -> Result<StepResult<N>, StepFailure>
where
    F: Fn(&SVector<f64, N>) -> SVector<f64, N>,
    C: Fn(&SVector<f64, N>) -> Result<(), String>,
{
    let w = SMatrix::<f64, N, N>::identity() * (1.0 / (GAMMA * h)) - jac;
    let lu = Lu::new(w).ok_or(StepFailure::Singular)?;
    let solve = |b: SVector<f64, N>| -> Result<SVector<f64, N>, StepFailure> {
        let k = lu.solve(&b);
        if k.iter().all(|v| v.is_finite()) {
            Ok(k)
        } else {
            Err(StepFailure::Singular)
        }
    };
    let eval = |y: &SVector<f64, N>| -> Result<SVector<f64, N>, StepFailure> {
        check(y).map_err(StepFailure::Invalid)?;
        let fy = f(y);
        if fy.iter().all(|v| v.is_finite()) {
            Ok(fy)
        } else {
            Err(StepFailure::Invalid("non-finite derivative".into()))
        }
    };
    let hi = 1.0 / h;
    let k1 = solve(*f0)?;
    let k2 = solve(eval(&(y0 + k1 * A21))? + k1 * (C21 * hi))?;
    let k3 = solve(eval(&(y0 + k1 * A31 + k2 * A32))? + (k1 * C31 + k2 * C32) * hi)?;
    let k4 = solve(
        eval(&(y0 + k1 * A41 + k2 * A42 + k3 * A43))? + (k1 * C41 + k2 * C42 + k3 * C43) * hi,
    )?;
    let y5 = y0 + k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54;
    let k5 = solve(eval(&y5)? + (k1 * C51 + k2 * C52 + k3 * C53 + k4 * C54) * hi)?;
    let y6 = y5 + k5;
    let k6 = solve(eval(&y6)? + (k1 * C61 + k2 * C62 + k3 * C63 + k4 * C64 + k5 * C65) * hi)?;
    let y1 = y6 + k6;
    check(&y1).map_err(StepFailure::Invalid)?;
    Ok(StepResult {
        y1,
        err: k6,
        c3: k1 * D21 + k2 * D22 + k3 * D23 + k4 * D24 + k5 * D25,
        c4: k1 * D31 + k2 * D32 + k3 * D33 + k4 * D34 + k5 * D35,
    })
}

/// Dense output at `s` in [0, 1].
#[inline]
pub fn dense<const N: usize>(
    y0: &SVector<f64, N>,
    y1: &SVector<f64, N>,
    c3: &SVector<f64, N>,
    c4: &SVector<f64, N>,
    s: f64,
) -> SVector<f64, N> {
    let s1 = 1.0 - s;
    y0 * s1 + (y1 + (c3 + c4 * s) * s1) * s
}
