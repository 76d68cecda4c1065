//! The box half-width d_iᵃ of Prop. 5.1.

use statrs::function::erf::erfc_inv;

/// Φ⁻¹(p), the standard normal quantile, for p in (0, 1); NaN outside.
pub fn standard_normal_quantile(p: f64) -> f64 {
    if p > 0.0 && p < 1.0 {
        -std::f64::consts::SQRT_2 * erfc_inv(2.0 * p)
    } else {
        f64::NAN
    }
}

/// z = Φ⁻¹((1 + √γ)/2): the per-axis quantile that makes a 2-d box hold probability γ
/// (each axis holds √γ). 2.2365 at γ = 0.95.
pub fn box_quantile(confidence: f64) -> f64 {
    standard_normal_quantile(0.5 * (1.0 + confidence.sqrt()))
}

/// d = Φ⁻¹((1 + √γ)/2) √v. A tiny negative variance (rounding) counts as 0; NaN stays NaN, so
/// that a broken variance can never turn into a zero-size box.
pub fn box_half_width(variance: f64, confidence: f64) -> f64 {
    let v = if variance < 0.0 { 0.0 } else { variance };
    box_quantile(confidence) * v.sqrt()
}
