//! A fixed set of manoeuvres: the candidates of the recovery mode's search and of the SCP's
//! seeds at rest.

use super::PlannerConfig;
use crate::robot::RobotInput;

/// `n` inputs per manoeuvre: steering in seven levels from full left to full right, held
/// throughout or for the first half and then straight on, each with full braking, coasting or
/// full acceleration (39 manoeuvres, in a fixed order).
pub(crate) fn manoeuvres(cfg: &PlannerConfig, n: usize) -> Vec<Vec<RobotInput>> {
    let m = &cfg.model;
    let mut out = Vec::new();
    for k in -3..=3 {
        let steer = m.steer_max * f64::from(k) / 3.0;
        for accel in [m.accel_min, 0.0, m.accel_max] {
            for straighten in [false, true] {
                if straighten && k == 0 {
                    continue;
                }
                out.push(
                    (0..n)
                        .map(|i| {
                            let steer = if straighten && i >= n / 2 { 0.0 } else { steer };
                            RobotInput::new(steer, accel)
                        })
                        .collect(),
                );
            }
        }
    }
    out
}
