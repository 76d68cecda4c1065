//! The plan's time grid: H fine steps of τ, then coarse steps of `coarse_stride` periods.
//!
//! State s_i (i = 0..N) lies p_i periods ahead, p_i = i for i <= H and
//! p_i = H + (i − H) S beyond, S the stride; step i (from s_{i−1} to s_i, driven by u_{i−1})
//! lasts τ_i = (p_i − p_{i−1}) τ. A reference r_i and an obstacle's box at step i are at time
//! p_i τ.

use super::PlannerConfig;
use super::config::{MAX_DT, bad};
use super::error::PlannerError;

/// The most periods a plan may look ahead: far beyond any use, and small enough that the
/// predictor's per-period buffers stay modest.
pub const MAX_LOOK_AHEAD_PERIODS: usize = 10_000;

impl PlannerConfig {
    /// N: the plan's steps, H fine ones and then the coarse ones.
    ///
    /// ```
    /// use leapo_core::planner::PlannerConfig;
    ///
    /// let cfg = PlannerConfig { horizon: 8, coarse_steps: 6, coarse_stride: 2, ..Default::default() };
    /// assert_eq!(cfg.steps(), 14);
    /// assert_eq!(cfg.look_ahead_periods(), 20); // 2 s at τ = 0.1 s
    /// assert_eq!(cfg.period_of(9), 10);
    /// assert!((cfg.dt_into(9) - 0.2).abs() < 1e-12);
    /// ```
    pub fn steps(&self) -> usize {
        self.horizon + self.coarse_steps
    }

    /// p_i: the periods from now to state s_i, i = 0..=N.
    pub fn period_of(&self, i: usize) -> usize {
        if i <= self.horizon {
            i
        } else {
            self.horizon + (i - self.horizon) * self.coarse_stride
        }
    }

    /// p_N: how many periods the plan looks ahead (the predictor's horizon).
    pub fn look_ahead_periods(&self) -> usize {
        self.period_of(self.steps())
    }

    /// τ_i \[s\]: the length of step i (from s_{i−1} to s_i), i = 1..=N.
    pub fn dt_into(&self, i: usize) -> f64 {
        self.step_weight(i) * self.dt
    }

    /// The weight of step i in time-integrated costs, τ_i / τ: 1 for a fine step.
    pub(crate) fn step_weight(&self, i: usize) -> f64 {
        (self.period_of(i) - self.period_of(i.saturating_sub(1))) as f64
    }

    /// The weight of the input change from u_{i−1} to u_i, i = 1..N−1: τ over the time between
    /// the two inputs' midpoints (1 between fine steps).
    pub(crate) fn change_weight(&self, i: usize) -> f64 {
        2.0 / (self.step_weight(i) + self.step_weight(i + 1))
    }

    /// The states' times p_i τ \[s\], i = 1..=N.
    pub fn step_times(&self) -> impl Iterator<Item = f64> + '_ {
        (1..=self.steps()).map(|i| self.period_of(i) as f64 * self.dt)
    }

    pub(super) fn validate_coarse_steps(&self) -> Result<(), PlannerError> {
        let stride = self.coarse_stride;
        if stride == 0 {
            return Err(bad("coarse_stride", 0.0, "must be >= 1"));
        }
        if self.coarse_steps > 0 && stride as f64 * self.dt > MAX_DT {
            return Err(bad(
                "coarse_stride",
                stride as f64,
                &format!("a coarse step of {stride} periods is longer than {MAX_DT} s"),
            ));
        }
        let periods = self
            .coarse_steps
            .checked_mul(stride)
            .and_then(|p| p.checked_add(self.horizon));
        match periods {
            Some(p) if p <= MAX_LOOK_AHEAD_PERIODS => Ok(()),
            _ => Err(bad(
                "coarse_steps",
                self.coarse_steps as f64,
                &format!("the plan may look at most {MAX_LOOK_AHEAD_PERIODS} periods ahead"),
            )),
        }
    }
}
