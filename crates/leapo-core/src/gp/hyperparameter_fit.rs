//! Bounded maximum-likelihood fit of the hyperparameters, warm-started from the last fit.

use super::{
    GpError, GpHyperparameters, GpHyperprior, GpPosterior, GpSettings, PriorMean,
    conditioning::Conditioning, posterior::check_data,
};

/// What one fit did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GpFitReport {
    /// The fitted hyperparameters.
    pub hyperparameters: GpHyperparameters,
    /// NLL at the fitted hyperparameters.
    pub nll: f64,
    /// Quasi-Newton iterations, over both starts when the fallback ran.
    pub iterations: usize,
    /// Whether the projected-gradient test was met or the NLL stopped decreasing (false:
    /// stopped on the iteration limit or because no descent step could be found).
    pub converged: bool,
    /// Whether the fallback start ([`GpSettings::initial`]) was also tried.
    pub used_fallback: bool,
}

/// Fits one axis' GP at every new measurement, warm-starting from its previous fit.
///
/// It keeps its buffers between fits, so a fit allocates nothing once they have grown to the data
/// size, and it keeps the factor of the last fit's covariance and of the fallback start's: on a
/// uniform time grid the covariance depends only on the hyperparameters and the number of points,
/// so while the window slides (or holds still) re-evaluating those points costs O(n²) instead of a
/// new Cholesky factorisation.
#[derive(Debug, Clone)]
pub struct GpFitter {
    settings: GpSettings,
    last: Option<GpHyperparameters>,
    /// The last fit in log space: exactly the point whose factor `current` holds.
    last_log: Option<[f64; 3]>,
    /// The quasi-Newton inverse-Hessian estimate at the last fit: the NLL surface moves little
    /// between measurements, so the next fit starts with its curvature as well as its position.
    last_inverse_hessian: Option<[[f64; 3]; 3]>,
    /// The GP at the search's current point (after a fit: at the fitted point).
    current: Conditioning,
    /// The GP at a line-search candidate.
    trial: Conditioning,
    /// The GP at the fallback start, for the check whether it beats the warm-started fit.
    fallback: Conditioning,
    /// The warm-started fit's point while the fallback search runs.
    kept: Conditioning,
    posterior: GpPosterior,
}

struct Minimum {
    x: [f64; 3],
    f: f64,
    iterations: usize,
    converged: bool,
    inverse_hessian: [[f64; 3]; 3],
}

/// The data of one fit.
#[derive(Clone, Copy)]
struct Data<'a> {
    times: &'a [f64],
    targets: &'a [f64],
    prior: PriorMean<'a>,
    hyperprior: Option<GpHyperprior>,
}

impl Data<'_> {
    /// The objective at log-space point `x` (NLL, plus the negative log hyperprior when there is
    /// one), conditioning `c` there.
    fn nll(&self, c: &mut Conditioning, x: &[f64; 3]) -> Result<f64, GpError> {
        let nll = c.evaluate(
            self.times,
            self.targets,
            self.prior,
            &GpHyperparameters::from_log(x),
        )?;
        Ok(nll + self.hyperprior.map_or(0.0, |p| p.penalty(x).0))
    }

    /// The objective's gradient at `x`, where `c` was conditioned by [`Self::nll`].
    fn gradient(&self, c: &mut Conditioning, x: &[f64; 3]) -> [f64; 3] {
        let mut g = c.gradient();
        if let Some(prior) = self.hyperprior {
            let (_, dp) = prior.penalty(x);
            g.iter_mut().zip(dp).for_each(|(g, d)| *g += d);
        }
        g
    }
}

impl GpFitter {
    /// A fitter with no history.
    ///
    /// # Errors
    /// [`GpError::InvalidSetting`] if `settings` does not validate.
    pub fn new(settings: GpSettings) -> Result<Self, GpError> {
        settings.validate()?;
        Ok(Self {
            settings,
            last: None,
            last_log: None,
            last_inverse_hessian: None,
            current: Conditioning::default(),
            trial: Conditioning::default(),
            fallback: Conditioning::default(),
            kept: Conditioning::default(),
            posterior: GpPosterior::prior(settings.initial),
        })
    }

    /// Its settings.
    pub fn settings(&self) -> &GpSettings {
        &self.settings
    }

    /// The last fitted hyperparameters, if any.
    pub fn last(&self) -> Option<&GpHyperparameters> {
        self.last.as_ref()
    }

    /// Forgets the warm start (and the factors kept with it).
    pub fn reset(&mut self) {
        self.last = None;
        self.last_log = None;
        self.last_inverse_hessian = None;
        for c in [
            &mut self.current,
            &mut self.trial,
            &mut self.fallback,
            &mut self.kept,
        ] {
            c.forget();
        }
    }

    /// Fits the hyperparameters to `(times, targets)` and returns the conditioned posterior.
    ///
    /// As [`Self::fit_in_place`], with the posterior returned as a copy.
    ///
    /// # Errors
    /// As [`Self::fit_in_place`].
    pub fn fit(
        &mut self,
        times: &[f64],
        targets: &[f64],
        prior: PriorMean<'_>,
    ) -> Result<(GpPosterior, GpFitReport), GpError> {
        let report = self.fit_in_place(times, targets, prior)?;
        Ok((self.posterior.clone(), report))
    }

    /// The posterior of the last successful fit ([`GpPosterior::is_empty`] before any).
    pub fn posterior(&self) -> &GpPosterior {
        &self.posterior
    }

    /// Fits the hyperparameters to `(times, targets)` and conditions [`Self::posterior`] on the
    /// data, in the fitter's own buffers.
    ///
    /// Starts from the last fit (or [`GpSettings::initial`]); when that fit did not converge, or
    /// the fallback start has a lower NLL than the fit reached, it also fits from the fallback
    /// start and keeps the better of the two. With fewer than
    /// [`GpSettings::min_points_to_fit`] points it keeps the start.
    ///
    /// # Errors
    /// As [`super::negative_log_marginal_likelihood`]; the posterior is then unspecified.
    pub fn fit_in_place(
        &mut self,
        times: &[f64],
        targets: &[f64],
        prior: PriorMean<'_>,
    ) -> Result<GpFitReport, GpError> {
        check_data(times, targets, prior)?;
        let data = Data {
            times,
            targets,
            prior,
            hyperprior: self.settings.prior,
        };
        let (lo, hi) = (
            self.settings.bounds.lower.to_log(),
            self.settings.bounds.upper.to_log(),
        );
        let project =
            |x: [f64; 3]| -> [f64; 3] { std::array::from_fn(|i| x[i].clamp(lo[i], hi[i])) };
        let start = project(
            self.last_log
                .unwrap_or_else(|| self.settings.initial.to_log()),
        );
        if times.len() < self.settings.min_points_to_fit {
            let h = self.last.unwrap_or(self.settings.initial);
            let nll = self.current.evaluate(times, targets, prior, &h)?;
            self.posterior.assign(&self.current, times, h);
            return Ok(GpFitReport {
                hyperparameters: h,
                nll,
                iterations: 0,
                converged: false,
                used_fallback: false,
            });
        }
        let warm_curvature = self.last_inverse_hessian.unwrap_or_else(identity);
        let mut best = minimize(
            &self.settings,
            &data,
            &mut self.current,
            &mut self.trial,
            start,
            warm_curvature,
        )?;
        let mut used_fallback = false;
        if self.last.is_some() {
            let fallback = project(self.settings.initial.to_log());
            if !best.converged || data.nll(&mut self.fallback, &fallback)? < best.f {
                used_fallback = true;
                std::mem::swap(&mut self.kept, &mut self.current);
                // The search starts where the check left its factor.
                std::mem::swap(&mut self.current, &mut self.fallback);
                let other = minimize(
                    &self.settings,
                    &data,
                    &mut self.current,
                    &mut self.trial,
                    fallback,
                    identity(),
                )?;
                let iterations = best.iterations + other.iterations;
                if other.f < best.f {
                    best = other;
                } else {
                    std::mem::swap(&mut self.kept, &mut self.current);
                }
                best.iterations = iterations;
            }
        }
        let hyperparameters = GpHyperparameters::from_log(&best.x);
        self.last = Some(hyperparameters);
        self.last_log = Some(best.x);
        self.last_inverse_hessian = Some(best.inverse_hessian);
        self.posterior.assign(&self.current, times, hyperparameters);
        Ok(GpFitReport {
            hyperparameters,
            nll: self.current.nll(),
            iterations: best.iterations,
            converged: best.converged,
            used_fallback,
        })
    }
}

/// Projected BFGS in log space with an Armijo backtracking line search on the box, from `x0`.
///
/// `current` holds the GP at the iterate (on return: at the minimum found) and `trial` at each
/// candidate; the gradient (the O(n³) part beyond the factor) is formed only at accepted points.
fn minimize(
    settings: &GpSettings,
    data: &Data<'_>,
    current: &mut Conditioning,
    trial: &mut Conditioning,
    x0: [f64; 3],
    inverse_hessian: [[f64; 3]; 3],
) -> Result<Minimum, GpError> {
    // Largest step per coordinate in log space: a factor e² per iteration.
    const MAX_STEP: f64 = 2.0;
    let lo = settings.bounds.lower.to_log();
    let hi = settings.bounds.upper.to_log();
    let project = |x: [f64; 3]| std::array::from_fn(|i| x[i].clamp(lo[i], hi[i]));
    let mut x = project(x0);
    let mut f = data.nll(current, &x)?;
    let mut g = data.gradient(current, &x);
    let mut inv_hessian = inverse_hessian;
    for iteration in 0..settings.max_iterations {
        // A coordinate at a bound whose gradient pushes outwards is held there.
        let free: [bool; 3] = std::array::from_fn(|i| {
            !((x[i] <= lo[i] && g[i] > 0.0) || (x[i] >= hi[i] && g[i] < 0.0))
        });
        let projected_gradient = (0..3)
            .filter(|&i| free[i])
            .map(|i| g[i].abs())
            .fold(0.0, f64::max);
        if projected_gradient < settings.gradient_tolerance {
            return Ok(Minimum {
                x,
                f,
                iterations: iteration,
                converged: true,
                inverse_hessian: inv_hessian,
            });
        }
        let mut d = descent_direction(&inv_hessian, &g, &free);
        if (0..3).map(|i| d[i] * g[i]).sum::<f64>() >= 0.0 {
            inv_hessian = identity();
            d = descent_direction(&inv_hessian, &g, &free);
        }
        let longest = d.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        if longest > MAX_STEP {
            d.iter_mut().for_each(|v| *v *= MAX_STEP / longest);
        }
        let mut step = 1.0;
        let mut accepted = None;
        for _ in 0..30 {
            let candidate: [f64; 3] = project(std::array::from_fn(|i| x[i] + step * d[i]));
            let decrease: f64 = (0..3).map(|i| g[i] * (candidate[i] - x[i])).sum();
            if decrease < 0.0 {
                let nll = data.nll(trial, &candidate)?;
                if nll.is_finite() && nll <= f + 1e-4 * decrease {
                    accepted = Some((candidate, nll));
                    break;
                }
            }
            step *= 0.5;
        }
        let Some((x_new, f_new)) = accepted else {
            return Ok(Minimum {
                x,
                f,
                iterations: iteration,
                converged: false,
                inverse_hessian: identity(),
            });
        };
        std::mem::swap(current, trial);
        let g_new = data.gradient(current, &x_new);
        let s: [f64; 3] = std::array::from_fn(|i| x_new[i] - x[i]);
        let y: [f64; 3] = std::array::from_fn(|i| g_new[i] - g[i]);
        bfgs_update(&mut inv_hessian, &s, &y);
        let decrease = f - f_new;
        x = x_new;
        f = f_new;
        g = g_new;
        // A flat direction (ℓ once σ_f² sits at its lower bound, say) keeps the gradient test
        // from ever firing while the NLL no longer moves: that is converged too.
        if decrease <= FUNCTION_TOLERANCE * f.abs().max(1.0) {
            return Ok(Minimum {
                x,
                f,
                iterations: iteration + 1,
                converged: true,
                inverse_hessian: inv_hessian,
            });
        }
    }
    Ok(Minimum {
        x,
        f,
        iterations: settings.max_iterations,
        converged: false,
        inverse_hessian: inv_hessian,
    })
}

/// Relative NLL decrease per iteration below which the fit counts as converged.
const FUNCTION_TOLERANCE: f64 = 1e-7;

fn identity() -> [[f64; 3]; 3] {
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
}

/// −H g restricted to the free coordinates.
fn descent_direction(h: &[[f64; 3]; 3], g: &[f64; 3], free: &[bool; 3]) -> [f64; 3] {
    std::array::from_fn(|i| {
        if free[i] {
            -(0..3)
                .filter(|&j| free[j])
                .map(|j| h[i][j] * g[j])
                .sum::<f64>()
        } else {
            0.0
        }
    })
}

/// The BFGS update of the inverse Hessian; skipped when the curvature condition fails.
fn bfgs_update(h: &mut [[f64; 3]; 3], s: &[f64; 3], y: &[f64; 3]) {
    let sy: f64 = (0..3).map(|i| s[i] * y[i]).sum();
    if sy <= 1e-12 {
        return;
    }
    let rho = 1.0 / sy;
    let hy: [f64; 3] = std::array::from_fn(|i| (0..3).map(|j| h[i][j] * y[j]).sum());
    let yhy: f64 = (0..3).map(|i| y[i] * hy[i]).sum();
    for i in 0..3 {
        for j in 0..3 {
            h[i][j] += (1.0 + rho * yhy) * rho * s[i] * s[j] - rho * (hy[i] * s[j] + s[i] * hy[j]);
        }
    }
}
