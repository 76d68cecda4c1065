//! The settings a crowd's robot runs with: the scenario's robot and predictor preset as the
//! base, under the same settings file and options as `run` and `batch`.

use leapo_core::{planner::PlannerConfig, predictor::PredictorChoice, runtime::NavigatorSettings};

use super::CrowdScenario;
use crate::{
    closed_loop::{LoopConfig, LoopOptions},
    settings_loader::SettingsError,
};

/// The recovery mode's look-ahead \[s\]: the navigator's default (20 steps of 0.1 s), kept in
/// seconds whatever the plan's step.
const RECOVERY_LOOKAHEAD: f64 = 2.0;

impl CrowdScenario {
    /// The loop of this scenario's robot for `seed`: the base is the robot's planner
    /// ([`RobotSpec::planner_config`](super::RobotSpec::planner_config), the real-time budget
    /// lifted as [`LoopConfig::new`] lifts it) and every person's predictor with the scenario's
    /// `predictor_preset` at the plan's step τ, the recovery look-ahead 2 s and its check of
    /// plans that keep the margin off; `options`' settings and flags go over it as over a
    /// closed loop's ([`LoopOptions::config_over`]; its planner source is not read). The robot's
    /// body, which the world measures, stays the scenario's `[robot]`; τ and the step budget
    /// are the episode's.
    ///
    /// # Errors
    /// [`SettingsError`] for a settings file that cannot be read, an unknown key (named by its
    /// path) or a bad value.
    pub fn loop_config(
        &self,
        options: &LoopOptions,
        seed: u64,
    ) -> Result<LoopConfig, SettingsError> {
        let mut base = LoopConfig::default().with_seed(seed);
        let horizon = options.horizon.unwrap_or(base.horizon());
        let tau = self.plan_step();
        let budget = base.settings.planner.scp.time_budget_ms;
        base.settings.planner = PlannerConfig {
            horizon,
            ..self.robot.planner_config()
        };
        base.settings.planner.scp.time_budget_ms = budget;
        base.settings.predictor = PredictorChoice::preset(
            base.settings.predictor.kind,
            self.predictor_preset,
            horizon,
            tau,
            base.confidence(),
        );
        // A robot among people routes around those in its way, as the pedestrian preset does.
        base.settings.route = NavigatorSettings::pedestrian(base.settings.predictor.kind).route;
        let recovery = &mut base.settings.recovery_settings;
        recovery.lookahead = (RECOVERY_LOOKAHEAD / tau).round() as usize;
        // Among dozens of people some manoeuvre nearly always beats a plan's continuation, so
        // the check of plans that keep the margin would replace most of them, at several times
        // the cost: it stays off in crowds (docs/notes/).
        recovery.check_ok_plans = false;
        base.planner_name = "robot".to_string();
        options.config_over(base)
    }
}
