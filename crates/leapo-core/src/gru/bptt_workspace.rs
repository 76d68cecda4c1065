//! The buffers of backpropagation through time, reused from one training epoch to the next.

/// Reusable buffers for [`GruNetwork::loss_and_gradient_in`], so that a training epoch allocates
/// nothing once the buffers have grown to the sequence length.
///
/// [`GruNetwork::loss_and_gradient_in`]: super::GruNetwork::loss_and_gradient_in
#[derive(Debug, Clone, Default)]
pub struct BpttWorkspace {
    /// Hidden states h_{−1}..h_{n−1}, (n+1)×H.
    pub(super) h: Vec<f64>,
    /// Gate activations r_k, u_k and candidates c_k, n×H each.
    pub(super) r: Vec<f64>,
    pub(super) u: Vec<f64>,
    pub(super) c: Vec<f64>,
    /// Dense activations d_k, n×D.
    pub(super) d: Vec<f64>,
    /// Outputs y_k.
    pub(super) y: Vec<[f64; 2]>,
    /// Per-step scratch: pre-activations (3H), r ⊙ h (H).
    pub(super) a: Vec<f64>,
    pub(super) q: Vec<f64>,
    /// Backward scratch: ∂L/∂h_k, ∂L/∂h_{k−1}, ∂L/∂q (H each),
    /// gate pre-activation gradients (3H), dense gradient (D).
    pub(super) dh: Vec<f64>,
    pub(super) dhp: Vec<f64>,
    pub(super) dq: Vec<f64>,
    pub(super) da: Vec<f64>,
    pub(super) dd: Vec<f64>,
}

impl BpttWorkspace {
    /// An empty workspace; it grows on first use.
    pub fn new() -> Self {
        Self::default()
    }

    pub(super) fn prepare(&mut self, n: usize, hs: usize, ds: usize) {
        // `resize` only allocates when a longer sequence or wider network
        // than before is seen.
        self.h.resize((n + 1) * hs, 0.0);
        self.h[..hs].fill(0.0);
        self.r.resize(n * hs, 0.0);
        self.u.resize(n * hs, 0.0);
        self.c.resize(n * hs, 0.0);
        self.d.resize(n * ds, 0.0);
        self.y.resize(n, [0.0; 2]);
        self.a.resize(3 * hs, 0.0);
        self.q.resize(hs, 0.0);
        self.dh.resize(hs, 0.0);
        self.dhp.resize(hs, 0.0);
        self.dq.resize(hs, 0.0);
        self.da.resize(3 * hs, 0.0);
        self.dd.resize(ds, 0.0);
    }
}
