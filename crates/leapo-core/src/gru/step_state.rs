//! The running state of a GRU for inference, one input at a time.

use super::GruNetwork;

/// Running state for inference (no history kept).
#[derive(Debug, Clone)]
pub(crate) struct StepState {
    hp: Vec<f64>,
    h: Vec<f64>,
    r: Vec<f64>,
    u: Vec<f64>,
    c: Vec<f64>,
    a: Vec<f64>,
    q: Vec<f64>,
    d: Vec<f64>,
}

impl StepState {
    pub(crate) fn new(hs: usize, ds: usize) -> Self {
        Self {
            hp: vec![0.0; hs],
            h: vec![0.0; hs],
            r: vec![0.0; hs],
            u: vec![0.0; hs],
            c: vec![0.0; hs],
            a: vec![0.0; 3 * hs],
            q: vec![0.0; hs],
            d: vec![0.0; ds],
        }
    }

    /// Back to h_{−1} = 0.
    pub(crate) fn reset(&mut self) {
        self.hp.fill(0.0);
    }

    /// Feeds x_k, returns y_k.
    pub(crate) fn advance(&mut self, net: &GruNetwork, x: [f64; 2]) -> [f64; 2] {
        net.cell(
            x,
            &self.hp,
            &mut self.h,
            &mut self.r,
            &mut self.u,
            &mut self.c,
            &mut self.a,
            &mut self.q,
        );
        std::mem::swap(&mut self.hp, &mut self.h);
        net.head(&self.hp, &mut self.d, x)
    }
}
