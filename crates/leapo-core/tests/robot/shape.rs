//! Tests of the robot footprint: the paper's polytope, rotated corners, bad sizes.

use leapo_core::robot::{RobotShape, RobotState};

#[test]
fn default_shape_is_paper_polytope() {
    let s = RobotShape::default();
    assert_eq!(s.facet_offsets().as_slice(), &[2.5, 2.5, 1.0, 1.0]);
    let a = RobotShape::facet_normals();
    assert_eq!(a.row(0)[0], 1.0);
    assert_eq!(a.row(1)[0], -1.0);
    assert_eq!(a.row(2)[1], 1.0);
    assert_eq!(a.row(3)[1], -1.0);
}

#[test]
fn corners_are_rotated_and_satisfy_polytope() {
    let shape = RobotShape::default();
    let st = RobotState::new(3.0, -1.0, std::f64::consts::FRAC_PI_2, 0.0);
    let c = shape.corners(&st);
    // Heading +y: the body x axis points along world +y.
    assert!((c[1].x - (3.0 + 1.0)).abs() < 1e-12 && (c[1].y - (-1.0 + 2.5)).abs() < 1e-12);
    let rot = nalgebra::Rotation2::new(st.theta);
    for z in c {
        let body = rot.inverse() * (z - st.position());
        let az = RobotShape::facet_normals() * body;
        for k in 0..4 {
            assert!(az[k] <= shape.facet_offsets()[k] + 1e-12);
        }
    }
}

#[test]
fn validate_rejects_nonpositive_sizes() {
    let s = RobotShape {
        half_width: 0.0,
        ..RobotShape::default()
    };
    assert!(s.validate().is_err());
}
