//! Tests of the bicycle model: the Euler step (20), its derivatives, RK4 on a circle.

use leapo_core::robot::{BicycleModel, RobotError, RobotInput, RobotState};

fn sample() -> (RobotState, RobotInput) {
    (
        RobotState::new(1.0, -2.0, 0.7, 4.5),
        RobotInput::new(0.3, -1.2),
    )
}

#[test]
fn euler_step_is_paper_equation_20() {
    let m = BicycleModel::default();
    let (s, u) = sample();
    let n = m.step_euler(&s, &u, 0.1);
    assert!((n.x - (s.x + 0.1 * s.v * s.theta.cos())).abs() < 1e-15);
    assert!((n.y - (s.y + 0.1 * s.v * s.theta.sin())).abs() < 1e-15);
    assert!((n.theta - (s.theta + 0.1 * s.v * u.steer.tan() / 1.9)).abs() < 1e-15);
    assert!((n.v - (s.v + 0.1 * u.accel)).abs() < 1e-15);
}

#[test]
fn jacobians_match_finite_differences() {
    let m = BicycleModel::default();
    let (s, u) = sample();
    let dt = 0.1;
    let (js, ju) = m.euler_jacobians(&s, &u, dt);
    let h = 1e-6;
    for c in 0..4 {
        let mut sp = s.to_vector();
        let mut sm = s.to_vector();
        sp[c] += h;
        sm[c] -= h;
        let fp = m
            .step_euler(&RobotState::from_vector(&sp), &u, dt)
            .to_vector();
        let fm = m
            .step_euler(&RobotState::from_vector(&sm), &u, dt)
            .to_vector();
        let col = (fp - fm) / (2.0 * h);
        assert!((col - js.column(c)).norm() < 1e-8, "state column {c}");
    }
    for c in 0..2 {
        let mut up = u;
        let mut um = u;
        if c == 0 {
            up.steer += h;
            um.steer -= h;
        } else {
            up.accel += h;
            um.accel -= h;
        }
        let col = (m.step_euler(&s, &up, dt).to_vector() - m.step_euler(&s, &um, dt).to_vector())
            / (2.0 * h);
        assert!((col - ju.column(c)).norm() < 1e-8, "input column {c}");
    }
}

#[test]
fn weighted_hessian_matches_finite_differences() {
    let m = BicycleModel::default();
    let (s, u) = sample();
    let dt = 0.1;
    let w = nalgebra::Vector4::new(0.7, -1.3, 2.1, 0.4);
    let hm = m.euler_weighted_hessian(&s, &u, dt, &w);
    // Gradient of wᵀ f with respect to (θ, v, β), by the analytic Jacobians.
    let grad = |s: &RobotState, u: &RobotInput| {
        let (js, ju) = m.euler_jacobians(s, u, dt);
        let gs = js.transpose() * w;
        let gu = ju.transpose() * w;
        nalgebra::Vector3::new(gs[2], gs[3], gu[0])
    };
    let h = 1e-6;
    for c in 0..3 {
        let (mut sp, mut sm, mut up, mut um) = (s, s, u, u);
        match c {
            0 => {
                sp.theta += h;
                sm.theta -= h;
            }
            1 => {
                sp.v += h;
                sm.v -= h;
            }
            _ => {
                up.steer += h;
                um.steer -= h;
            }
        }
        let col = (grad(&sp, &up) - grad(&sm, &um)) / (2.0 * h);
        assert!(
            (col - hm.column(c)).norm() < 1e-7,
            "column {c}: {col} vs {}",
            hm.column(c)
        );
    }
}

#[test]
fn rk4_follows_the_exact_circle() {
    let m = BicycleModel::default();
    let s = RobotState::new(0.0, 0.0, 0.0, 5.0);
    let u = RobotInput::new(0.4, 0.0);
    let radius = m.wheelbase / u.steer.tan();
    let mut x = s;
    for _ in 0..10 {
        x = m.step_rk4(&x, &u, 0.1, 4);
    }
    let phi = 5.0 * 1.0 / radius;
    assert!((x.x - radius * phi.sin()).abs() < 1e-6);
    assert!((x.y - radius * (1.0 - phi.cos())).abs() < 1e-6);
    assert!((x.theta - phi).abs() < 1e-9);
}

#[test]
fn default_is_paper_robot_and_validate_names_field() {
    let m = BicycleModel::default();
    assert_eq!(
        (
            m.wheelbase,
            m.steer_max,
            m.accel_min,
            m.accel_max,
            m.v_min,
            m.v_max
        ),
        (1.9, 0.6, -2.0, 2.0, -10.0, 20.0)
    );
    assert!(m.validate().is_ok());
    let bad = BicycleModel {
        steer_max: 2.0,
        ..m
    };
    assert!(matches!(
        bad.validate(),
        Err(RobotError::InvalidSetting(s)) if s.field == "steer_max"
    ));
    let bad = BicycleModel { v_max: -20.0, ..m };
    assert!(matches!(
        bad.validate(),
        Err(RobotError::InvalidSetting(s)) if s.field == "v_max"
    ));
}
