//! One step of a stiffly accurate, L-stable Rosenbrock method in Hairer and Wanner's form
//! (Solving ODEs II, IV.7): `(I/(gamma*h) - J) k_i = f(Y_i) + sum_j C_ij/h k_j`, with
//! `Y_i = y0 + sum_j a_ij k_j`, the last stages stiffly accurate (`Y_i = Y_{i-1} + k_{i-1}`),
//! `y1 = Y_s + k_s` and the embedded error `k_s`. The dense output is
//! `y(s) = (1-s) y0 + s (y1 + (1-s)(d1 + s (d2 + s d3)))`, `d_r = sum_j H_rj k_j`.
//!
//! Two published tableaus: RODAS4 (Hairer and Wanner, `rodas.f`, METH = 1; order 4(3), dense
//! output of order 3) and Rodas5P (Steinebach 2023, as tabulated in OrdinaryDiffEq.jl; order
//! 5(4), dense output of order 4). The problem is autonomous within a step (inputs held), so
//! the time-derivative terms vanish.

// The tableau loops index fixed arrays by stage numbers below `MAX_STAGES`.
#![allow(clippy::indexing_slicing)]

use super::lu::Lu;
use nalgebra::{SMatrix, SVector};

/// Most stages of the tableaus here.
pub const MAX_STAGES: usize = 8;

/// A Rosenbrock tableau in the form above.
#[derive(Debug)]
pub struct Tableau {
    pub name: &'static str,
    pub order: u32,
    pub stages: usize,
    pub gamma: f64,
    /// stages from this one on are `Y_i = Y_{i-1} + k_{i-1}`
    pub tail_from: usize,
    /// `a[i][j]`, j < i, for stages below `tail_from`
    pub a: [[f64; MAX_STAGES]; MAX_STAGES],
    /// `C[i][j]`, j < i
    pub c: [[f64; MAX_STAGES]; MAX_STAGES],
    /// dense-output rows
    pub h: [[f64; MAX_STAGES]; 3],
}

const Z: [f64; MAX_STAGES] = [0.0; MAX_STAGES];

const fn row(v: &[f64]) -> [f64; MAX_STAGES] {
    let mut r = [0.0; MAX_STAGES];
    let mut i = 0;
    while i < v.len() {
        r[i] = v[i];
        i += 1;
    }
    r
}

/// RODAS4, coefficients of `rodas.f` (Hairer and Wanner).
pub const RODAS4: Tableau = Tableau {
    name: "RODAS4",
    order: 4,
    stages: 6,
    gamma: 0.25,
    tail_from: 5,
    a: [
        Z,
        row(&[1.544]),
        row(&[0.946_678_528_081_582_6, 0.255_701_169_898_328_4]),
        row(&[
            3.314_825_187_068_521,
            2.896_124_015_972_201,
            0.998_641_913_997_781_7,
        ]),
        row(&[
            1.221_224_509_226_641,
            6.019_134_481_288_629,
            12.537_083_329_320_87,
            -0.687_886_036_105_895,
        ]),
        Z,
        Z,
        Z,
    ],
    c: [
        Z,
        row(&[-5.6688]),
        row(&[-2.430_093_356_833_875, -0.206_359_915_709_191_5]),
        row(&[
            -0.107_352_905_815_137_5,
            -9.594_562_251_023_355,
            -20.470_286_148_096_16,
        ]),
        row(&[
            7.496_443_313_967_647,
            -10.246_804_314_643_52,
            -33.999_903_528_199_05,
            11.708_908_932_061_6,
        ]),
        row(&[
            8.083_246_795_921_522,
            -7.981_132_988_064_893,
            -31.521_594_328_743_71,
            16.319_305_431_231_36,
            -6.058_818_238_834_054,
        ]),
        Z,
        Z,
    ],
    h: [
        row(&[
            10.126_235_083_445_86,
            -7.487_995_877_610_167,
            -34.800_918_615_557_47,
            -7.992_771_707_568_823,
            1.025_137_723_295_662,
        ]),
        row(&[
            -0.676_280_339_280_125_3,
            6.087_714_651_680_015,
            16.430_843_208_924_78,
            24.767_225_114_183_86,
            -6.594_389_125_716_872,
        ]),
        Z,
    ],
};

/// Rodas5P (Steinebach), as tabulated in OrdinaryDiffEq.jl.
pub const RODAS5P: Tableau = Tableau {
    name: "Rodas5P",
    order: 5,
    stages: 8,
    gamma: 0.211_937_563_194_290_14,
    tail_from: 6,
    a: [
        Z,
        row(&[3.0]),
        row(&[2.849_394_379_747_939, 0.458_422_422_044_639_23]),
        row(&[
            -6.954_028_509_809_101,
            2.489_845_061_869_568,
            -10.358_996_098_473_584,
        ]),
        row(&[
            2.802_998_627_562_896_4,
            0.507_246_473_622_820_6,
            -0.398_831_254_177_052_4,
            -0.047_211_872_304_046_41,
        ]),
        row(&[
            -7.502_846_399_306_121,
            2.561_846_144_803_919,
            -11.627_539_656_261_098,
            -0.182_687_676_599_422_56,
            0.030_198_172_008_377_946,
        ]),
        Z,
        Z,
    ],
    c: [
        Z,
        row(&[-14.155_112_264_123_755]),
        row(&[-17.972_960_358_859_52, -2.859_693_295_451_294]),
        row(&[
            147.121_502_757_117_16,
            -1.412_214_027_182_13,
            71.689_402_513_023_58,
        ]),
        row(&[
            165.435_170_248_716_76,
            -0.459_282_345_649_112_6,
            42.909_383_369_586_03,
            -5.961_986_721_573_306,
        ]),
        row(&[
            24.854_864_614_690_072,
            -3.000_922_700_283_218_6,
            47.493_111_002_076_8,
            5.581_419_782_155_812_5,
            -0.661_069_182_524_947_1,
        ]),
        row(&[
            30.912_732_140_285_99,
            -3.120_824_334_993_797_4,
            77.799_546_460_708_92,
            34.286_460_282_947_83,
            -19.097_331_116_725_623,
            -28.087_943_162_872_662,
        ]),
        row(&[
            37.802_771_233_905_63,
            -3.257_196_902_907_227_6,
            112.269_188_494_963_27,
            66.934_723_124_404_7,
            -40.066_189_370_910_02,
            -54.667_802_628_779_68,
            -9.488_616_523_096_27,
        ]),
    ],
    h: [
        row(&[
            25.948_786_856_663_858,
            -2.557_972_484_584_623_5,
            10.433_815_404_888_879,
            -2.367_925_102_268_520_4,
            0.524_948_541_321_073,
            1.124_108_831_045_040_4,
            0.427_287_619_443_187_4,
            -0.172_022_210_701_554_93,
        ]),
        row(&[
            -9.915_688_506_951_71,
            -0.968_994_459_411_515_4,
            3.043_803_724_297_845_3,
            -24.495_224_566_215_796,
            20.176_138_334_709_044,
            15.980_663_614_246_51,
            -6.789_040_303_419_874,
            -6.710_236_069_923_372,
        ]),
        row(&[
            11.419_903_575_922_262,
            2.887_964_514_613_699_4,
            72.921_379_959_960_29,
            80.125_118_346_226_43,
            -52.072_871_366_152_654,
            -59.789_936_252_667_29,
            -0.155_826_842_827_519_13,
            4.883_087_185_713_722,
        ]),
    ],
};

/// What one attempted step produces.
pub struct StepResult<const N: usize, const Q: usize = 0> {
    pub y1: SVector<f64, N>,
    /// difference between the solution and the embedded one of lower order
    pub err: SVector<f64, N>,
    /// dense-output rows `d1, d2, d3`
    pub dense: [SVector<f64, N>; 3],
    /// the quadratures' increments over the step, and their dense-output rows
    pub dz: SVector<f64, Q>,
    pub dense_z: [SVector<f64, Q>; 3],
}

/// Why a step attempt failed (the caller shrinks the step and tries again).
#[derive(Debug, Clone, PartialEq)]
pub enum StepFailure<const N: usize> {
    /// `I/(gamma*h) - J` was singular
    Singular,
    /// a stage (or the result) left the valid region: that state, so that the caller can say
    /// why if it gives up (no message is made on the way)
    Invalid(SVector<f64, N>),
    /// a stage's derivative was not finite
    NonFiniteDerivative,
}

/// The quadratures of a step: their integrands and gradients at the step's start.
pub struct Quadratures<'a, const N: usize, const Q: usize> {
    pub g0: &'a SVector<f64, Q>,
    pub grad: &'a SMatrix<f64, Q, N>,
}

/// Attempt one step of size `h` from `y0` with `f0 = f(y0)` and Jacobian `jac`; `f` gives
/// the quadratures' integrands beside `f`, and `quad` their values and gradients at `y0`.
///
/// A quadrature is a component of the augmented system with a zero Jacobian column, so its
/// stage is explicit once the state's is known: `kz_i = gamma*h*(bz_i + G*k_i)`.
#[allow(clippy::too_many_arguments)]
pub fn step<const N: usize, const Q: usize, F, C>(
    tab: &Tableau,
    f: F,
    check: C,
    y0: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    jac: &SMatrix<f64, N, N>,
    quad: Quadratures<'_, N, Q>,
    h: f64,
) -> Result<StepResult<N, Q>, StepFailure<N>>
where
    F: Fn(&SVector<f64, N>) -> (SVector<f64, N>, SVector<f64, Q>),
    C: Fn(&SVector<f64, N>) -> bool,
{
    let w = SMatrix::<f64, N, N>::identity() * (1.0 / (tab.gamma * h)) - jac;
    let lu = Lu::new(w).ok_or(StepFailure::Singular)?;
    let hi = 1.0 / h;
    let mut k = [SVector::<f64, N>::zeros(); MAX_STAGES];
    let mut kz = [SVector::<f64, Q>::zeros(); MAX_STAGES];
    let mut y_stage = *y0;
    // the quadratures' stage values, relative to their start
    let mut z_stage = SVector::<f64, Q>::zeros();
    let gh = tab.gamma * h;
    for i in 0..tab.stages.min(MAX_STAGES) {
        let (mut b, mut bz) = if i == 0 {
            (*f0, *quad.g0)
        } else {
            (y_stage, z_stage) = if i >= tab.tail_from {
                (y_stage + k[i - 1], z_stage + kz[i - 1])
            } else {
                let mut y = *y0;
                let mut z = SVector::<f64, Q>::zeros();
                for ((kj, kzj), aij) in k.iter().zip(kz.iter()).zip(tab.a[i].iter()).take(i) {
                    y += kj * *aij;
                    z += kzj * *aij;
                }
                (y, z)
            };
            if !check(&y_stage) {
                return Err(StepFailure::Invalid(y_stage));
            }
            let (fy, gy) = f(&y_stage);
            if !fy.iter().all(|v| v.is_finite()) {
                return Err(StepFailure::NonFiniteDerivative);
            }
            (fy, gy)
        };
        for ((kj, kzj), cij) in k.iter().zip(kz.iter()).zip(tab.c[i].iter()).take(i) {
            b += kj * (*cij * hi);
            bz += kzj * (*cij * hi);
        }
        let ki = lu.solve(&b);
        if !ki.iter().all(|v| v.is_finite()) {
            return Err(StepFailure::Singular);
        }
        kz[i] = (bz + quad.grad * ki) * gh;
        k[i] = ki;
    }
    let last = k[tab.stages - 1];
    let y1 = y_stage + last;
    let dz = z_stage + kz[tab.stages - 1];
    if !check(&y1) {
        return Err(StepFailure::Invalid(y1));
    }
    let mut dense = [SVector::<f64, N>::zeros(); 3];
    let mut dense_z = [SVector::<f64, Q>::zeros(); 3];
    for ((d, dz), hr) in dense.iter_mut().zip(dense_z.iter_mut()).zip(tab.h.iter()) {
        for ((kj, kzj), hj) in k.iter().zip(kz.iter()).zip(hr.iter()).take(tab.stages) {
            *d += kj * *hj;
            *dz += kzj * *hj;
        }
    }
    Ok(StepResult {
        y1,
        err: last,
        dense,
        dz,
        dense_z,
    })
}

/// One component of [`dense`], with its operations in the same order: the same bits as that
/// component of the vector.
#[inline(always)]
pub fn dense_one(y0: f64, y1: f64, d: [f64; 3], s: f64) -> f64 {
    let s1 = 1.0 - s;
    y0 * s1 + (y1 + (d[0] + (d[1] + d[2] * s) * s) * s1) * s
}

/// Dense output at `s` in [0, 1].
#[inline]
pub fn dense<const N: usize>(
    y0: &SVector<f64, N>,
    y1: &SVector<f64, N>,
    d: &[SVector<f64, N>; 3],
    s: f64,
) -> SVector<f64, N> {
    let s1 = 1.0 - s;
    y0 * s1 + (y1 + (d[0] + (d[1] + d[2] * s) * s) * s1) * s
}
