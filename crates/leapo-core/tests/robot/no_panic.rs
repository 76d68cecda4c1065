//! Issue 14: no panic from the robot model's public functions on any model or input; finite
//! output for a valid model at ordinary states and inputs.

use leapo_core::robot::{BicycleModel, RobotInput, RobotShape, RobotState};
use nalgebra::Vector4;
use proptest::prelude::*;

use crate::wild::wild_f64;

fn model() -> impl Strategy<Value = BicycleModel> {
    (0usize..6, wild_f64()).prop_map(|(field, value)| {
        let mut m = BicycleModel::default();
        match field {
            0 => m.wheelbase = value,
            1 => m.steer_max = value,
            2 => m.accel_min = value,
            3 => m.accel_max = value,
            4 => m.v_min = value,
            _ => m.v_max = value,
        }
        m
    })
}

fn finite_vector(v: &Vector4<f64>) -> bool {
    v.iter().all(|c| c.is_finite())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn any_model_any_input_no_panic(m in model(), x in wild_f64(), th in wild_f64(), v in wild_f64(),
                                    steer in wild_f64(), accel in wild_f64(), dt in wild_f64()) {
        let s = RobotState::new(x, x, th, v);
        let u = RobotInput::new(steer, accel);
        let clamped = m.clamp_input(&u);
        let _ = (m.derivative(&s, &u), m.step_euler(&s, &u, dt), m.step_rk4(&s, &u, dt, 3));
        let _ = (m.euler_jacobians(&s, &u, dt), m.euler_weighted_hessian(&s, &u, dt, &Vector4::repeat(v)));
        let _ = m.input_within_bounds(&u, 0.0);
        if m.validate().is_ok() && u.is_finite() {
            // A valid model clamps every finite input into its bounds.
            prop_assert!(m.input_within_bounds(&clamped, 1e-12));
        }
    }

    #[test]
    fn valid_model_ordinary_values_are_finite(x in -1e6..1e6f64, th in -10.0..10.0f64,
                                              v in -50.0..50.0f64, steer in -1.0..1.0f64,
                                              accel in -5.0..5.0f64, dt in 0.0..1.0f64) {
        let m = BicycleModel::default();
        let s = RobotState::new(x, -x, th, v);
        let u = m.clamp_input(&RobotInput::new(steer, accel));
        prop_assert!(finite_vector(&m.step_euler(&s, &u, dt).to_vector()));
        prop_assert!(finite_vector(&m.step_rk4(&s, &u, dt, 4).to_vector()));
        let (js, ju) = m.euler_jacobians(&s, &u, dt);
        prop_assert!(js.iter().chain(ju.iter()).all(|c| c.is_finite()));
    }

    #[test]
    fn any_shape_no_panic(l in wild_f64(), w in wild_f64(), x in wild_f64(), th in wild_f64()) {
        let shape = RobotShape { half_length: l, half_width: w, disc: false };
        let corners = shape.corners(&RobotState::new(x, 0.0, th, 0.0));
        if shape.validate().is_ok() && x.is_finite() && th.is_finite() && x.abs() < 1e300 {
            prop_assert!(corners.iter().all(|c| c.x.is_finite() && c.y.is_finite()));
        }
    }
}
