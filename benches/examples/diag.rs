use leapo_core::gp::{GpFitter, GpSettings, PriorMean};
use leapo_sim::scenario::{Scenario, obstacle_trajectories};
use nalgebra::Vector2;
fn main() {
    for name in ["circle", "sine"] {
    let s = Scenario::builtin(name).unwrap();
    let dt = 0.1;
    let mut by_k = vec![vec![]; 8];
    for seed in 0..20 {
        let tr = &obstacle_trajectories(&s, seed, 100)[0];
        let first = (0..90).find(|&k| (tr[k] - s.reference.at(k as f64 * dt)).norm() <= 20.0).unwrap();
        let mut fit = [GpFitter::new(GpSettings::default()).unwrap(), GpFitter::new(GpSettings::default()).unwrap()];
        for k in first + 3..=first + 60 {
            if (tr[k] - s.reference.at(k as f64 * dt)).norm() > 20.0 { break; }
            let times: Vec<f64> = (first..k).map(|j| j as f64 * dt).collect();
            let mut sm = vec![Vector2::zeros(); times.len()];
            for a in 0..2 {
                let y: Vec<f64> = (first..k).map(|j| (tr[j + 1][a] - tr[j][a]) / dt).collect();
                let (post, _) = fit[a].fit(&times, &y, PriorMean::FittedConstant).unwrap();
                let m = post.mean(&times);
                for j in 0..times.len() { sm[j][a] = m[j] * dt; }
            }
            let n = sm.len();
            let w = 3.min(n - 1);
            // turn rate: mean angle change over the last w steps
            let ang = |v: &Vector2<f64>| v.y.atan2(v.x);
            let mut turn = 0.0;
            for j in n - w..n { let mut d = ang(&sm[j]) - ang(&sm[j - 1]); while d > std::f64::consts::PI { d -= 2.0 * std::f64::consts::PI; } while d < -std::f64::consts::PI { d += 2.0 * std::f64::consts::PI; } turn += d / w as f64; }
            let speed = sm[n - 1].norm();
            let mut th = ang(&sm[n - 1]);
            let mut p = tr[k];
            let mut se = 0.0;
            let mut se_cv = 0.0;
            let mut pcv = tr[k];
            for i in 0..8 { th += turn; p += Vector2::new(th.cos(), th.sin()) * speed; pcv += sm[n-1]; se += (p - tr[k + 1 + i]).norm_squared(); se_cv += (pcv - tr[k + 1 + i]).norm_squared(); }
            let bucket = ((k - first) / 8).min(7);
            by_k[bucket].push(((se / 8.0).sqrt(), (se_cv / 8.0).sqrt()));
        }
    }
    for (b, v) in by_k.iter().enumerate() { if v.is_empty() {continue;} let m: f64 = v.iter().map(|x| x.0).sum::<f64>() / v.len() as f64; let c: f64 = v.iter().map(|x| x.1).sum::<f64>() / v.len() as f64; println!("{name} steps since detection {}..: CTRV-smoothed {:.3}  CV-smoothed {:.3} (n={})", b * 8 + 3, m, c, v.len()); }
    }
}
