//! The activations σ and tanh, on a branch-free e^x that vectorises.

/// σ(a) = 1 / (1 + e^(−a)).
pub(super) fn sigmoid(a: f64) -> f64 {
    1.0 / (1.0 + exp(-a))
}

/// tanh(a) = 1 − 2 / (e^(2a) + 1); absolute error ~1e-16.
pub(super) fn tanh(a: f64) -> f64 {
    1.0 - 2.0 / (exp(2.0 * a) + 1.0)
}

/// 1/k! for k = 13 down to 0: the Taylor coefficients of e^r in Horner order.
const INV_FACTORIALS: [f64; 14] = [
    1.6059043836821613e-10,
    2.08767569878681e-09,
    2.505210838544172e-08,
    2.755731922398589e-07,
    2.7557319223985893e-06,
    2.48015873015873e-05,
    0.0001984126984126984,
    0.001388888888888889,
    0.008333333333333333,
    0.041666666666666664,
    0.16666666666666666,
    0.5,
    1.0,
    1.0,
];

/// e^x to a few ulp, branch-free so that loops over it can vectorise (libm's
/// `tanh` took ~10 ns a call, 64 calls a step): x = n ln 2 + r with
/// |r| ≤ ln 2 / 2, e^r by its degree-13 Taylor polynomial (truncation
/// < 1e-17), 2^n assembled in the exponent bits. Arguments are clamped to
/// ±708, where e^x is still a normal number; NaN stays NaN.
fn exp(x: f64) -> f64 {
    // Adding 1.5·2^52 rounds to an integer held in the low mantissa bits.
    const ROUND: f64 = 6_755_399_441_055_744.0;
    const LN2_HI: f64 = 0.693_147_180_369_123_8;
    const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;
    let x = x.clamp(-708.0, 708.0);
    let v = x * std::f64::consts::LOG2_E + ROUND;
    let n = v - ROUND;
    let r = (x - n * LN2_HI) - n * LN2_LO;
    // Horner's rule; this unrolled loop has no branches.
    let mut p = 0.0;
    for c in INV_FACTORIALS {
        p = p * r + c;
    }
    let n_bits = v.to_bits().wrapping_sub(ROUND.to_bits());
    p * f64::from_bits(n_bits.wrapping_add(1023) << 52)
}
