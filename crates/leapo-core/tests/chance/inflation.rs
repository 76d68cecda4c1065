//! Tests of the box inflation: the normal quantile, NaN never hidden, box probability γ.

use leapo_core::chance::{box_half_width, box_quantile, standard_normal_quantile};
use proptest::prelude::*;
use statrs::function::erf::erfc;

#[test]
fn quantile_known_values() {
    assert!((standard_normal_quantile(0.975) - 1.959_963_984_540_054).abs() < 1e-12);
    assert!(standard_normal_quantile(0.5).abs() < 1e-15);
    // Φ⁻¹((1 + √0.95)/2), the paper's inflation factor.
    assert!(
        (box_quantile(0.95) - 2.236_477).abs() < 1e-5,
        "{}",
        box_quantile(0.95)
    );
    assert!(standard_normal_quantile(0.0).is_nan());
    assert!(standard_normal_quantile(1.0).is_nan());
}

#[test]
fn half_width_never_hides_a_nan() {
    assert!(box_half_width(f64::NAN, 0.95).is_nan());
    assert_eq!(box_half_width(-1e-18, 0.95), 0.0);
    assert!((box_half_width(4.0, 0.95) - 2.0 * box_quantile(0.95)).abs() < 1e-12);
}

proptest! {
    #[test]
    fn quantile_inverts_the_normal_cdf(p in 1e-9f64..(1.0 - 1e-9)) {
        let z = standard_normal_quantile(p);
        let cdf = 0.5 * erfc(-z / std::f64::consts::SQRT_2);
        prop_assert!((cdf - p).abs() <= 1e-12 + 1e-9 * p.min(1.0 - p));
    }

    #[test]
    fn box_probability_is_the_confidence(gamma in 0.01f64..0.999) {
        // Each axis holds √γ of a standard normal, so the box holds γ.
        let z = box_quantile(gamma);
        let axis = 1.0 - erfc(z / std::f64::consts::SQRT_2);
        prop_assert!((axis * axis - gamma).abs() < 1e-10);
    }
}
