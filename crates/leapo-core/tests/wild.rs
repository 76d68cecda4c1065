//! Proptest strategies for "any input": ordinary values mixed with the ones that break code.

use proptest::prelude::*;

/// Ordinary magnitudes most of the time; otherwise NaN, ±∞, ±1e300, 0, a subnormal or any f64.
pub fn wild_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => -50.0..50.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(1e300),
        1 => Just(-1e300),
        1 => Just(0.0),
        1 => Just(1e-310),
        1 => any::<f64>(),
    ]
}

/// Uniform in [lo, hi) three times in four, otherwise [`wild_f64`].
pub fn mostly(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![3 => lo..hi, 1 => wild_f64()]
}

/// A length that is usually small, sometimes 0 or 1, sometimes large.
pub fn wild_len() -> impl Strategy<Value = usize> {
    prop_oneof![4 => 0usize..12, 1 => Just(0usize), 1 => Just(1usize), 1 => 12usize..200]
}

/// Every component of every vector finite.
pub fn all_finite<'a>(values: impl IntoIterator<Item = &'a nalgebra::Vector2<f64>>) -> bool {
    values
        .into_iter()
        .all(|v| v.x.is_finite() && v.y.is_finite())
}
