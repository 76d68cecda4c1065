//! Where each variable and each constraint row of a subproblem lives.
//!
//! Variables: states s_1..s_H (4 each), inputs u_0..u_{H−1} (2 each), then per kept
//! exact (obstacle j, step i) pair (see the screening) the block (λ_ij ∈ R⁴, μ_ij ∈ R⁴, α_ij,
//! σ_ij) where σ_ij is the collision row's slack, then per half-plane slot (steps ascending;
//! each linearisation puts one of the step's half-plane pairs in it) the block (α_ij, σ_ij).
//! Rows, in cone order: zero cone (dynamics, then the (17) equalities), nonnegative cone (box
//! rows of every speed and input, then per exact pair λ >= 0, μ >= 0, σ >= 0, the two α bounds
//! and the collision row, then per half-plane slot σ >= 0, the two α bounds and the half-plane
//! row), then one 3-row second-order cone ||Eᵀμ|| <= 1 per exact pair. Without half-plane pairs
//! the layout is the exact-only one.

/// Variables per (obstacle, step) pair: λ (4), μ (4), α, σ.
const PAIR_VARS: usize = 10;
/// Nonnegative rows per pair: λ (4), μ (4), σ, α upper, α lower, collision.
const PAIR_NONNEG: usize = 12;
/// Variables per half-plane slot: α, σ.
const HALF_PLANE_VARS: usize = 2;
/// Nonnegative rows per half-plane slot: σ, α upper, α lower, half-plane.
const HALF_PLANE_NONNEG: usize = 4;

/// Index arithmetic for horizon `h`, `pairs` exact (obstacle, step) pairs and `half_planes`
/// half-plane slots.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Layout {
    pub h: usize,
    pub pairs: usize,
    pub half_planes: usize,
}

impl Layout {
    pub fn n_pairs(&self) -> usize {
        self.pairs
    }
    /// Number of state and input variables.
    pub fn n_primal(&self) -> usize {
        6 * self.h
    }
    pub fn n_vars(&self) -> usize {
        self.half_plane_base(self.half_planes)
    }
    /// Component k of s_i, i in 1..=H.
    pub fn s(&self, i: usize, k: usize) -> usize {
        4 * (i - 1) + k
    }
    /// Component k of u_i, i in 0..H.
    pub fn u(&self, i: usize, k: usize) -> usize {
        4 * self.h + 2 * i + k
    }
    fn pair_base(&self, p: usize) -> usize {
        self.n_primal() + PAIR_VARS * p
    }
    pub fn lam(&self, p: usize, k: usize) -> usize {
        self.pair_base(p) + k
    }
    pub fn mu(&self, p: usize, k: usize) -> usize {
        self.pair_base(p) + 4 + k
    }
    pub fn alpha(&self, p: usize) -> usize {
        self.pair_base(p) + 8
    }
    pub fn sigma(&self, p: usize) -> usize {
        self.pair_base(p) + 9
    }
    fn half_plane_base(&self, q: usize) -> usize {
        self.n_primal() + PAIR_VARS * self.n_pairs() + HALF_PLANE_VARS * q
    }
    /// α of half-plane pair q.
    pub fn half_plane_alpha(&self, q: usize) -> usize {
        self.half_plane_base(q)
    }
    /// σ of half-plane pair q.
    pub fn half_plane_sigma(&self, q: usize) -> usize {
        self.half_plane_base(q) + 1
    }

    pub fn n_zero(&self) -> usize {
        4 * self.h + 2 * self.n_pairs()
    }
    pub fn n_nonneg(&self) -> usize {
        2 * self.n_boxed() + PAIR_NONNEG * self.n_pairs() + HALF_PLANE_NONNEG * self.half_planes
    }
    /// Number of primal variables with box rows: the speeds and the inputs.
    pub fn n_boxed(&self) -> usize {
        3 * self.h
    }
    /// The box index of primal variable v, if it has box rows.
    pub fn boxed(&self, v: usize) -> Option<usize> {
        if v < 4 * self.h {
            (v % 4 == 3).then_some(v / 4)
        } else {
            Some(self.h + v - 4 * self.h)
        }
    }
    pub fn n_rows(&self) -> usize {
        self.n_zero() + self.n_nonneg() + 3 * self.n_pairs()
    }
    /// Dynamics row k of step i in 0..H (s_{i+1} = f(s_i, u_i)).
    pub fn dyn_row(&self, i: usize, k: usize) -> usize {
        4 * i + k
    }
    /// Row k of the (17) equality of pair p.
    pub fn eq_row(&self, p: usize, k: usize) -> usize {
        4 * self.h + 2 * p + k
    }
    /// Upper box row of box index k (see [`Layout::boxed`]).
    pub fn box_upper_row(&self, k: usize) -> usize {
        self.n_zero() + 2 * k
    }
    /// Lower box row of box index k.
    pub fn box_lower_row(&self, k: usize) -> usize {
        self.n_zero() + 2 * k + 1
    }
    /// Nonnegative row k (0..12) of pair p.
    pub fn pair_row(&self, p: usize, k: usize) -> usize {
        self.n_zero() + 2 * self.n_boxed() + PAIR_NONNEG * p + k
    }
    /// Nonnegative row k (0..4, see [`half_plane_rows`]) of half-plane pair q.
    pub fn half_plane_row(&self, q: usize, k: usize) -> usize {
        self.n_zero()
            + 2 * self.n_boxed()
            + PAIR_NONNEG * self.n_pairs()
            + HALF_PLANE_NONNEG * q
            + k
    }
    /// Row k (0..3) of pair p's second-order cone.
    pub fn soc_row(&self, p: usize, k: usize) -> usize {
        self.n_zero() + self.n_nonneg() + 3 * p + k
    }
}

/// Offsets of a pair's nonnegative rows, for [`Layout::pair_row`].
pub(crate) mod pair_rows {
    pub const LAMBDA: usize = 0;
    pub const MU: usize = 4;
    pub const SIGMA: usize = 8;
    pub const ALPHA_UPPER: usize = 9;
    pub const ALPHA_LOWER: usize = 10;
    pub const COLLISION: usize = 11;
}

/// Offsets of a half-plane pair's nonnegative rows, for [`Layout::half_plane_row`].
pub(crate) mod half_plane_rows {
    pub const SIGMA: usize = 0;
    pub const ALPHA_UPPER: usize = 1;
    pub const ALPHA_LOWER: usize = 2;
    pub const HALF_PLANE: usize = 3;
}
