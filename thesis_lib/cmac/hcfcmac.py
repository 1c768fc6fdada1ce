"""Hierarchically Clustered Fuzzy CMAC, HCFCMAC (thesis §4.3, eqs 4.8–4.31).

Phase 1 -- memory allocation by hierarchical clustering, independently in every input dimension
--------------------------------------------------------------------------------------------------
:func:`cluster_1d` implements eqs 4.8–4.15:

* initial clusters = the distinct training input values of the dimension (eq 4.9);
* characteristic value ``V`` = mean output of the cluster's samples (eq 4.10, a vector for k outputs);
* centroid ``R`` = **midpoint** ``(max + min)/2`` of the member inputs. Eq 4.11 prints
  ``(max − min)/2``, which is a half-width (0 for every initial cluster, contradicting ``R^0 = x^0``);
* merge cost (eq 4.12) ``F = φ1·ΔV + φ2·ΔR`` with ``φ1 = phi``, ``φ2 = 1 − phi`` (eq 4.13). To make the
  two terms comparable both are normalised: ``ΔV = ‖V_a − V_b ⊘ y_range‖₂/√k`` (outputs scaled by their
  training range) and ``ΔR = |R_a − R_b|/(high − low)``; both lie in [0, 1];
* the adjacent pair with the smallest cost is merged (eq 4.14; ties go to the leftmost pair) until
  ``M̂`` clusters remain. A binary heap over adjacent pairs with lazy invalidation (version counters)
  makes this O(M log M) instead of the O(M²) of rescanning all pairs;
* the final centroids are the memory axis of the dimension (decision function 4.15); each cluster
  also owns the interval between the mid-gaps to its neighbours, so the ``M̂`` intervals tile
  ``[low, high]`` and ``quantize`` (eq 4.16) returns the interval index.

Phase 2 -- the network (one coherent output model; the thesis mixes three, inventory C6)
----------------------------------------------------------------------------------------
Cells sit on the Cartesian grid of centroids (``Π_j M̂_j`` virtual cells; dense or sparse storage).
Cell ``c`` stores ``w^m_c`` (k outputs), ``w^σ_c > 0``, a receptive-field centre ``m_c`` (initialised at
its grid centroid) and width ``σ_c`` (``width`` × local centroid spacing). For input ``x`` the active
set ``A(x)`` are the cells whose grid centroids lie in the neighbourhood box
``[x − 0.5·N·D, x + 0.5·N·D]`` (eqs 4.29–4.30, ``D`` = domain width, the winner cell of 4.16 always
included), ``α_c = Π_i exp(−((x_i − m_ci)/σ_ci)²)`` and

    y(x) = Σ_{c∈A} α_c w^σ_c w^m_c / Σ_{c∈A} α_c w^σ_c.

This is the only output for which the printed learning rules 4.20–4.25 are the gradients of
``E = ½ e²``; it contains the other two readings as special cases: with flat fields (α = 1) and
``w^σ = 1`` it is the neighbourhood mean 4.31, and with only the winner active it is the lookup
``Y = Z_X̄`` of 4.26 whose gradient step is 4.27–4.28 (``τ = lr``). The gradients (correct squares in
the denominators, which 4.21 and 4.25 omit), with ``q_c = α_c w^σ_c / Σ α w^σ`` and ``e = y_d − y``:

* ``Δw^m_c = lr · q_c e``                                   (4.20)
* ``Δw^σ_c = lr · q_c (w^m_c − y)·e / w^σ_c``               (4.21 with the square restored)
* ``Δm_ci = lr_rf · q_c (w^m_c − y)·e · 2(x_i − m_ci)/σ_ci²``   (4.25)
* ``Δσ_ci = lr_rf · q_c (w^m_c − y)·e · 2(x_i − m_ci)²/σ_ci³``  (unnumbered rule after 4.25)

``w^σ`` and ``σ`` are kept above small positive floors after every step. The active set is fixed by
the grid (not by the learned centres), so ``y`` is smooth in the parameters; in ``x`` it jumps slightly
when a cell enters or leaves the box (Gaussian tails make the jump small when N·D spans a few cells).
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass, field

import numpy as np

from thesis_lib import validation as V

from .fuzzy import gaussian_log_activation
from .memory import CellMemory, make_memory

__all__ = ["Clustering1D", "FixedSetTrainer", "HCFCMAC", "cluster_1d"]


# ==============================================================================================
# phase 1: hierarchical clustering of one input dimension
# ==============================================================================================
@dataclass
class Clustering1D:
    """Result of :func:`cluster_1d` for one input dimension."""

    centroids: np.ndarray  #: (M̂,) cluster midpoints (corrected eq 4.11), increasing
    values: np.ndarray  #: (M̂, k) characteristic values V (eq 4.10), in output units
    counts: np.ndarray  #: (M̂,) number of training samples per cluster
    lo: np.ndarray  #: (M̂,) smallest member input
    hi: np.ndarray  #: (M̂,) largest member input
    boundaries: np.ndarray  #: (M̂+1,) interval edges; boundaries[0] = low, boundaries[-1] = high
    distinct: np.ndarray  #: (M0,) distinct input values (initial clusters, eq 4.9)
    labels: np.ndarray  #: (M0,) final cluster index of each distinct value
    history: list[tuple[int, int, float]] = field(default_factory=list)
    #: merges in order: (left id, right id, cost); a cluster's id is the index of its first distinct value

    def partition_after(self, n_merges: int) -> np.ndarray:
        """Cluster id (index of its first distinct value) of every distinct value after ``n_merges`` merges."""
        if not 0 <= n_merges <= len(self.history):
            raise ValueError(f"n_merges must be in [0, {len(self.history)}]")
        lab = np.arange(self.distinct.size)
        for a, b, _ in self.history[:n_merges]:
            lab[lab == b] = a
        return lab


def cluster_1d(x, y, n_clusters: int, phi: float = 0.5, low: float | None = None, high: float | None = None,
               y_range=None, init_bins: int | None = None) -> Clustering1D:
    """Hierarchical clustering of one input dimension (eqs 4.8–4.15), see the module docstring.

    Parameters
    ----------
    x : (n,) inputs of this dimension; y : (n,) or (n, k) outputs.
    n_clusters : M̂ ≥ 2, the number of memory cells (quantisation levels) of this dimension.
    phi : φ1 ∈ [0, 1] (weight of the output difference); φ2 = 1 − phi weights the input distance.
    low, high : domain of the dimension (default: data range); used for ΔR normalisation and boundaries.
    y_range : per-output scale for ΔV (default: training range of each output; constant outputs use 1).
    init_bins : if None (the thesis, eq 4.9) every distinct input value is an initial cluster. With
        continuous random inputs in several dimensions each such cluster holds one sample, whose output
        depends on the *other* inputs, so ΔV is noise. ``init_bins = B`` first groups the inputs into
        ``B`` equal-width bins (initial cluster = non-empty bin, V = mean output of its samples, R =
        midpoint of its members) -- a documented deviation that makes V a marginal mean again.
    """
    M_hat = V.positive("n_clusters", n_clusters, integer=True, minimum=2, strict=False)
    phi = float(phi)
    if not (0.0 <= phi <= 1.0) or not math.isfinite(phi):
        raise ValueError(f"phi (φ1) must lie in [0, 1], got {phi}")
    x = np.asarray(x, dtype=float).ravel()
    Y, _ = V.as_targets(y, x.size)
    if not np.all(np.isfinite(x)):
        raise ValueError("x contains NaN or infinite values")
    lo_d = float(x.min()) if low is None else float(low)
    hi_d = float(x.max()) if high is None else float(high)
    if not hi_d > lo_d:
        raise ValueError(f"need low < high for the clustered dimension, got [{lo_d}, {hi_d}]")
    if x.min() < lo_d or x.max() > hi_d:
        raise ValueError(f"training inputs fall outside the domain [{lo_d}, {hi_d}]")
    k = Y.shape[1]
    if y_range is None:
        yr = np.ptp(Y, axis=0)
    else:
        yr = np.broadcast_to(np.asarray(y_range, dtype=float), (k,)).copy()
    yr = np.where(yr > 0, yr, 1.0)
    Yn = Y / yr
    D = hi_d - lo_d
    if init_bins is None:
        uniq, inv = np.unique(x, return_inverse=True)
        g_lo = g_hi = uniq
    else:
        nb = V.positive("init_bins", init_bins, integer=True)
        key = np.clip(np.floor((x - lo_d) / D * nb), 0, nb - 1).astype(np.int64)
        _, inv = np.unique(key, return_inverse=True)
        G = int(inv.max()) + 1
        g_lo = np.full(G, np.inf)
        g_hi = np.full(G, -np.inf)
        np.minimum.at(g_lo, inv, x)
        np.maximum.at(g_hi, inv, x)
        uniq = (g_lo + g_hi) / 2
    M0 = uniq.size
    if M0 < M_hat:
        raise ValueError(f"only {M0} distinct input values (initial clusters) but n_clusters={M_hat}; need at "
                         "least n_clusters distinct training inputs in every dimension")
    cnt = np.bincount(inv, minlength=M0).astype(float)
    sy = np.stack([np.bincount(inv, weights=Yn[:, c], minlength=M0) for c in range(k)], axis=1)
    un = (uniq - lo_d) / D  # normalised positions
    p1, p2 = phi, 1.0 - phi
    sqk = math.sqrt(k)

    lo_l = ((g_lo - lo_d) / D).tolist()
    hi_l = ((g_hi - lo_d) / D).tolist()
    cnt_l = cnt.tolist()
    if k == 1:
        sy_l = sy[:, 0].tolist()
        Vv = (sy[:, 0] / cnt).tolist()
    else:
        sy_a = sy.copy()
        Vv = list(sy_a / cnt[:, None])
    R = ((np.asarray(lo_l) + np.asarray(hi_l)) / 2).tolist()
    nxt = list(range(1, M0)) + [-1]
    prv = [-1] + list(range(M0 - 1))
    ver = [0] * M0

    if k == 1:
        Va = np.asarray(Vv)
        dV = np.abs(Va[1:] - Va[:-1])
    else:
        Va = np.asarray(Vv)
        dV = np.sqrt(((Va[1:] - Va[:-1]) ** 2).sum(axis=1)) / sqk
    Ra = np.asarray(R)
    del un
    c0 = p1 * dV + p2 * np.abs(Ra[1:] - Ra[:-1])
    zeros = [0] * (M0 - 1)
    heap = list(zip(c0.tolist(), range(M0 - 1), zeros, range(1, M0), zeros, strict=True))
    heapq.heapify(heap)
    pop, push = heapq.heappop, heapq.heappush
    history: list[tuple[int, int, float]] = []
    for _ in range(M0 - M_hat):
        while True:
            c, a, va, b, vb = pop(heap)
            if ver[a] == va and ver[b] == vb:
                break
        # merge b (right) into a (left)
        cnt_l[a] += cnt_l[b]
        hi_l[a] = hi_l[b]
        R[a] = (lo_l[a] + hi_l[a]) / 2
        if k == 1:
            sy_l[a] += sy_l[b]
            Vv[a] = sy_l[a] / cnt_l[a]
        else:
            sy_a[a] = sy_a[a] + sy_a[b]
            Vv[a] = sy_a[a] / cnt_l[a]
        ver[a] += 1
        ver[b] = -1
        nb = nxt[b]
        nxt[a] = nb
        if nb != -1:
            prv[nb] = a
        history.append((a, b, c))
        pa = prv[a]
        for left, right in ((pa, a), (a, nb)):
            if left == -1 or right == -1:
                continue
            if k == 1:
                dv = abs(Vv[left] - Vv[right])
            else:
                dv = math.sqrt(float(((Vv[left] - Vv[right]) ** 2).sum())) / sqk
            push(heap, (p1 * dv + p2 * abs(R[left] - R[right]), left, ver[left], right, ver[right]))

    order = []
    node = 0
    while node != -1:
        order.append(node)
        node = nxt[node]
    ids = np.asarray(order)
    cnt_f = np.asarray(cnt_l)[ids]
    if k == 1:
        vals = (np.asarray(sy_l)[ids] / cnt_f)[:, None] * yr
    else:
        vals = sy_a[ids] / cnt_f[:, None] * yr
    lo_f = np.asarray(lo_l)[ids] * D + lo_d
    hi_f = np.asarray(hi_l)[ids] * D + lo_d
    cent = (np.asarray(lo_l)[ids] + np.asarray(hi_l)[ids]) / 2 * D + lo_d
    bounds = np.concatenate([[lo_d], (hi_f[:-1] + lo_f[1:]) / 2, [hi_d]])
    labels = np.searchsorted(ids, np.arange(M0), side="right") - 1
    return Clustering1D(centroids=cent, values=vals, counts=cnt_f.astype(int), lo=lo_f, hi=hi_f,
                        boundaries=bounds, distinct=uniq, labels=labels, history=history)


# ==============================================================================================
# phase 2: the network
# ==============================================================================================
class HCFCMAC:
    """HCFCMAC network; see the module docstring for the model and the thesis equations.

    Parameters
    ----------
    n_clusters : int or sequence
        M̂, memory cells per input dimension (≥ 2).
    low, high : float or array
        Input domain (D = high − low enters the neighbourhood 4.29–4.30).
    phi : float in [0, 1]
        φ1 of eq 4.12 (φ2 = 1 − φ1).
    neighbourhood : float > 0
        N of eqs 4.29–4.30: relative size of the activation box.
    width : float > 0
        Initial receptive-field width as a multiple of the local centroid spacing.
    lr_rf : float ≥ 0
        Learning rate for receptive-field centres and widths (0 freezes them).
    memory : {"dense", "sparse"}
        Cell table; "sparse" allocates only cells that were updated.
    clip : bool
        Clip out-of-domain inputs instead of raising ValueError.
    init_bins : int, optional
        Pre-group each input into this many equal-width bins before clustering (see :func:`cluster_1d`);
        None follows the thesis (one initial cluster per distinct value).
    """

    W_SIGMA_MIN = 1e-3

    def __init__(self, n_clusters, low=0.0, high=1.0, dims: int | None = None, n_outputs: int = 1,
                 phi: float = 0.5, neighbourhood: float = 0.2, width: float = 1.0, lr_rf: float = 0.0,
                 memory: str = "dense", clip: bool = False, init_bins: int | None = None):
        self.dims, self.low, self.high, nc = V.per_dimension("n_clusters", n_clusters, low, high, dims)
        self.n_clusters = [V.positive("n_clusters", v, integer=True, minimum=2, strict=False) for v in nc.tolist()]
        self.n_outputs = V.positive("n_outputs", n_outputs, integer=True)
        phi = V.positive("phi", phi, minimum=0.0, strict=False)
        if phi > 1.0:
            raise ValueError(f"phi (φ1) must lie in [0, 1], got {phi}")
        self.phi = phi
        self.neighbourhood = V.positive("neighbourhood", neighbourhood)
        self.width = V.positive("width", width)
        self.lr_rf = V.positive("lr_rf", lr_rf, strict=False)
        if memory not in ("dense", "sparse"):
            raise ValueError(f"memory must be 'dense' or 'sparse', got {memory!r}")
        if not isinstance(clip, bool):
            raise TypeError("clip must be True or False")
        self.memory_kind = memory
        self.clip = clip
        self.init_bins = None if init_bins is None else V.positive("init_bins", init_bins, integer=True)
        k, J = self.n_outputs, self.dims
        self.layout = {"w_m": slice(0, k), "w_sigma": slice(k, k + 1), "centre": slice(k + 1, k + 1 + J),
                       "width": slice(k + 1 + J, k + 1 + 2 * J)}
        self.row_width = k + 1 + 2 * J
        self.n_virtual = int(np.prod(np.array(self.n_clusters, dtype=object)))
        self.clusterings: list[Clustering1D] | None = None
        self.centroids: list[np.ndarray] | None = None
        self.memory: CellMemory | None = None

    # ------------------------------------------------------------------ phase 1
    def fit_quantisation(self, X, y) -> HCFCMAC:
        """Build the non-uniform memory axes by hierarchical clustering (eqs 4.8–4.15); resets the memory."""
        X = V.check_domain(V.as_inputs(X, self.dims), self.low, self.high, self.clip)
        Y, _ = V.as_targets(y, X.shape[0], self.n_outputs)
        self.clusterings = [cluster_1d(X[:, j], Y, self.n_clusters[j], self.phi, self.low[j], self.high[j],
                                       init_bins=self.init_bins) for j in range(self.dims)]
        self._set_axes([c.centroids for c in self.clusterings], [c.boundaries for c in self.clusterings])
        return self

    def set_centroids(self, centroids) -> HCFCMAC:
        """Use given memory axes (e.g. uniform ones, for the Fig 4.3 comparison); resets the memory."""
        if len(centroids) != self.dims:
            raise ValueError(f"need one centroid array per input dimension ({self.dims})")
        cents, bounds = [], []
        for j, c in enumerate(centroids):
            c = np.asarray(c, dtype=float).ravel()
            if c.size < 2 or np.any(np.diff(c) <= 0):
                raise ValueError(f"centroids of dimension {j} must be strictly increasing with >= 2 entries")
            if c[0] < self.low[j] or c[-1] > self.high[j]:
                raise ValueError(f"centroids of dimension {j} must lie inside [{self.low[j]}, {self.high[j]}]")
            cents.append(c)
            bounds.append(np.concatenate([[self.low[j]], (c[:-1] + c[1:]) / 2, [self.high[j]]]))
        self.clusterings = None
        self.n_clusters = [c.size for c in cents]
        self._set_axes(cents, bounds)
        return self

    @classmethod
    def uniform(cls, n_clusters, low=0.0, high=1.0, **kw) -> HCFCMAC:
        """An HCFCMAC whose axes are uniform (cell centres of equal-width intervals): the ablation
        'same network, no clustering'."""
        net = cls(n_clusters, low, high, **kw)
        cents = []
        for j in range(net.dims):
            m = net.n_clusters[j]
            e = np.linspace(net.low[j], net.high[j], m + 1)
            cents.append((e[:-1] + e[1:]) / 2)
        return net.set_centroids(cents)

    def _set_axes(self, cents: list[np.ndarray], bounds: list[np.ndarray]) -> None:
        self.centroids = cents
        self.boundaries = bounds
        sig = []
        for j, c in enumerate(cents):
            d = np.diff(c)
            s = np.empty_like(c)
            s[0], s[-1] = d[0], d[-1]
            if c.size > 2:
                s[1:-1] = 0.5 * (d[:-1] + d[1:])
            sig.append(np.maximum(self.width * s, 1e-9 * (self.high[j] - self.low[j])))
        self._sigma0 = sig
        self._shape = tuple(c.size for c in cents)
        self.n_virtual = int(np.prod(np.array(self._shape, dtype=object)))
        strides = [1] * self.dims
        for j in range(self.dims - 2, -1, -1):
            strides[j] = strides[j + 1] * self._shape[j + 1]
        self._strides = np.array(strides, dtype=np.int64)
        self.memory = make_memory(self.memory_kind, self.n_virtual, self.row_width, self._default_rows)

    def _default_rows(self, ids: np.ndarray) -> np.ndarray:
        ids = np.asarray(ids, dtype=np.int64)
        coords = np.stack(np.unravel_index(ids, self._shape), axis=1) if ids.size else np.zeros((0, self.dims), int)
        out = np.zeros((ids.size, self.row_width))
        out[:, self.layout["w_sigma"]] = 1.0
        for j in range(self.dims):
            out[:, self.layout["centre"].start + j] = self.centroids[j][coords[:, j]]
            out[:, self.layout["width"].start + j] = self._sigma0[j][coords[:, j]]
        return out

    def _require_axes(self) -> None:
        if self.centroids is None:
            raise RuntimeError("HCFCMAC has no quantisation yet: call fit_quantisation(X, y) (or fit) first")

    # ------------------------------------------------------------------ geometry
    @property
    def n_cells(self) -> int:
        """Allocated cells (Π M̂_j for dense memory, touched cells for sparse)."""
        self._require_axes()
        return self.memory.n_cells

    @property
    def n_touched(self) -> int:
        self._require_axes()
        return self.memory.n_touched

    def _inputs(self, X) -> np.ndarray:
        return V.check_domain(V.as_inputs(X, self.dims), self.low, self.high, self.clip)

    def quantize(self, X) -> np.ndarray:
        """Winner cell index per dimension, eq 4.16 (interval of the decision function 4.15): (n, dims)."""
        self._require_axes()
        X = self._inputs(X)
        return self._winner(X)

    def _winner(self, X: np.ndarray) -> np.ndarray:
        out = np.empty(X.shape, dtype=np.int64)
        for j in range(self.dims):
            out[:, j] = np.clip(np.searchsorted(self.boundaries[j], X[:, j], side="right") - 1,
                                0, self._shape[j] - 1)
        return out

    def active(self, X) -> tuple[np.ndarray, np.ndarray]:
        """Active cell ids and validity mask, both (n, K): the neighbourhood of eqs 4.29–4.30."""
        self._require_axes()
        return self._active(self._inputs(X))

    def _active(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Active cells of each sample: the box of centroids within ``x ± N·D/2`` per axis, plus the winner.

        Each sample's box is enumerated compactly (mixed-radix over its own per-axis counts), so the
        result is padded only to the largest box of the batch, not to the product of the per-axis
        maxima (which, in 5-D, can be a thousand times larger). Padding entries repeat the winner cell
        and are masked out.
        """
        n = X.shape[0]
        win = self._winner(X)
        starts = np.empty((n, self.dims), dtype=np.int64)
        counts = np.empty((n, self.dims), dtype=np.int64)
        for j in range(self.dims):
            half = 0.5 * self.neighbourhood * (self.high[j] - self.low[j])
            c = self.centroids[j]
            st = np.searchsorted(c, X[:, j] - half, side="left")
            sp = np.searchsorted(c, X[:, j] + half, side="right")
            st = np.minimum(st, win[:, j])
            sp = np.maximum(sp, win[:, j] + 1)
            starts[:, j] = st
            counts[:, j] = sp - st
        sizes = np.prod(counts, axis=1)
        K = int(sizes.max()) if n else 1
        k = np.arange(K)[None, :]
        mask = k < sizes[:, None]
        ids = np.zeros((n, K), dtype=np.int64)
        radix = np.ones(n, dtype=np.int64)
        for j in range(self.dims - 1, -1, -1):  # last axis varies fastest
            digit = (k // radix[:, None]) % counts[:, j : j + 1]
            ids += (starts[:, j : j + 1] + digit) * self._strides[j]
            radix = radix * counts[:, j]
        winner_id = (win * np.asarray(self._strides)[None, :]).sum(axis=1)
        ids = np.where(mask, ids, winner_id[:, None])
        return ids, mask

    def _active_flat(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Active cells without padding: (sample index, cell id, row pointer), samples in order.

        ``cells[ptr[i]:ptr[i + 1]]`` are the active cells of sample ``i`` (at least its winner).
        """
        ids, mask = self._active(X)
        samp = np.nonzero(mask)[0]
        ptr = np.concatenate([[0], np.cumsum(mask.sum(axis=1))])
        return samp, ids[mask], ptr

    # ------------------------------------------------------------------ forward
    def _forward_flat(self, X: np.ndarray, samp: np.ndarray, P: np.ndarray, ptr: np.ndarray):
        """Output of the weighted-ratio model on flat active sets: q (c,), y (n, k) and the row fields."""
        L = self.layout
        wm, ws = P[:, L["w_m"]], P[:, L["w_sigma"]][:, 0]
        m, s = P[:, L["centre"]], P[:, L["width"]]
        logit = np.log(ws) + gaussian_log_activation(X[samp], m, s)
        starts = ptr[:-1]
        w = np.exp(logit - np.maximum.reduceat(logit, starts)[samp])
        q = w / np.add.reduceat(w, starts)[samp]
        y = np.add.reduceat(q[:, None] * wm, starts, axis=0)
        return q, y, wm, ws, m, s

    def predict(self, X) -> np.ndarray:
        """Network output (see the module docstring). Shape (n,) or (n, k)."""
        self._require_axes()
        X = self._inputs(X)
        samp, cells, ptr = self._active_flat(X)
        y = self._forward_flat(X, samp, self.memory.read(cells), ptr)[1]
        return y[:, 0] if self.n_outputs == 1 else y

    def activation_weights(self, X) -> tuple[np.ndarray, np.ndarray]:
        """Active cell ids (n, K) and their normalised weights q = α w^σ / Σ α w^σ (n, K; 0 where inactive).

        One w^m step at x changes y(x) by lr·e·Σ q², so per-sample learning of w^m contracts the error
        iff 0 < lr < 2/Σ q² (see the ch04 notebook)."""
        self._require_axes()
        X = self._inputs(X)
        ids, mask = self._active(X)
        samp = np.nonzero(mask)[0]
        ptr = np.concatenate([[0], np.cumsum(mask.sum(axis=1))])
        q_flat = self._forward_flat(X, samp, self.memory.read(ids[mask]), ptr)[0]
        q = np.zeros(mask.shape)
        q[mask] = q_flat
        return ids, q

    def _grads_flat(self, X, Y, samp, P, ptr) -> tuple[np.ndarray, np.ndarray]:
        """Gradient of E = ½‖y_d − y‖² w.r.t. each flat active row (c, row_width), and the errors (n, k).

        These are the rules 4.20-4.25 with the squares the print drops (see the ch04 notebook)."""
        q, y, wm, ws, m, s = self._forward_flat(X, samp, P, ptr)
        E = Y - y
        Es = E[samp]
        common = q * np.einsum("ck,ck->c", wm - y[samp], Es)
        G = np.zeros_like(P)
        L = self.layout
        G[:, L["w_m"]] = -q[:, None] * Es
        G[:, L["w_sigma"]] = -(common / ws)[:, None]
        diff = X[samp] - m
        G[:, L["centre"]] = -common[:, None] * 2 * diff / s**2
        G[:, L["width"]] = -common[:, None] * 2 * diff**2 / s**3
        return G, E

    def gradients(self, x, y) -> tuple[np.ndarray, np.ndarray]:
        """(active cell ids, ∂E/∂row) for one sample: E = ½‖y_d − y(x)‖², rows laid out as ``layout``."""
        self._require_axes()
        X = self._inputs(x)
        if X.shape[0] != 1:
            raise ValueError("gradients() takes a single sample")
        Y, _ = V.as_targets(np.reshape(y, (1, -1)), 1, self.n_outputs)
        samp, cells, ptr = self._active_flat(X)
        G, _ = self._grads_flat(X, Y, samp, self.memory.read(cells), ptr)
        return cells, G

    # ------------------------------------------------------------------ learning
    def _lr_vector(self, lr: float) -> np.ndarray:
        v = np.full(self.row_width, lr)
        v[self.layout["centre"]] = self.lr_rf
        v[self.layout["width"]] = self.lr_rf
        return v

    def _clamp(self, rows: np.ndarray) -> None:
        d = self.memory.data
        ws = self.layout["w_sigma"].start
        d[rows, ws] = np.maximum(d[rows, ws], self.W_SIGMA_MIN)
        wsl = self.layout["width"]
        floor = 1e-6 * (self.high - self.low)
        d[np.ix_(rows, np.arange(wsl.start, wsl.stop))] = np.maximum(d[np.ix_(rows, np.arange(wsl.start, wsl.stop))],
                                                                     floor)

    def partial_fit(self, x, y, lr: float = 0.5) -> np.ndarray:
        """Online learning, one sample at a time (needs the quantisation); returns the errors."""
        self._require_axes()
        lr = V.learning_rate("lr", lr)
        X = self._inputs(x)
        Y, was_1d = V.as_targets(y, X.shape[0], self.n_outputs)
        ids, mask = self._active(X)
        rows = self.memory.rows(ids, insert=True)
        errs = self._online(X, Y, rows, mask, np.arange(X.shape[0]), self._lr_vector(lr))
        return errs[:, 0] if (was_1d and self.n_outputs == 1) else errs

    def _online(self, X, Y, rows, mask, order, lrv) -> np.ndarray:
        """Per-sample gradient steps (the same rules as ``_grads``, specialised for one sample)."""
        data = self.memory.data
        k, J = self.n_outputs, self.dims
        c0, c1 = k + 1, k + 1 + J
        lr, lr_rf = float(lrv[0]), float(self.lr_rf)
        floor = 1e-6 * (self.high - self.low)
        wmin = self.W_SIGMA_MIN
        errs = np.empty_like(Y)
        for s in order:
            r = rows[s][mask[s]]
            P = data[r]
            wm, ws = P[:, :k], P[:, k]
            m, sg = P[:, c0:c1], P[:, c1:]
            diff = X[s] - m
            z = diff / sg
            logit = np.log(ws) - (z * z).sum(axis=1)
            q = np.exp(logit - logit.max())
            q /= q.sum()
            yhat = q @ wm
            e = Y[s] - yhat
            common = q * ((wm - yhat) @ e)
            P[:, :k] += lr * q[:, None] * e
            P[:, k] = np.maximum(ws + lr * common / ws, wmin)
            if lr_rf > 0:
                cd = (2 * lr_rf) * common[:, None] * diff / (sg * sg)
                P[:, c1:] = np.maximum(sg + cd * diff / sg, floor)
                P[:, c0:c1] = m + cd
            data[r] = P
            errs[s] = e
        return errs

    def fit(self, X, y, epochs: int = 1, lr: float = 0.5, batch_size: int | None = 1,
            refit_quantisation: bool = False, shuffle: bool = False,
            seed: int | np.random.Generator | None = None, callback=None) -> HCFCMAC:
        """Build the quantisation (if absent or ``refit_quantisation``) and learn for ``epochs`` passes.

        ``batch_size=1`` is online gradient descent; otherwise each cell's update is averaged over the
        samples of the batch that activate it (vectorised, like ``AlbusCMAC.fit``); ``None`` means one
        batch of all samples (see :class:`FixedSetTrainer` to run many such epochs with changing targets).
        """
        lr = V.learning_rate("lr", lr)
        epochs = V.positive("epochs", epochs, integer=True, strict=False)
        X = self._inputs(X)
        Y, _ = V.as_targets(y, X.shape[0], self.n_outputs)
        if self.centroids is None or refit_quantisation:
            self.fit_quantisation(X, Y)
        n = X.shape[0]
        bs = n if batch_size is None else V.positive("batch_size", batch_size, integer=True)
        rng = np.random.default_rng(seed)
        if bs == 1:
            ids, mask = self._active(X)
            rows = self.memory.rows(ids, insert=True)
            lrv = self._lr_vector(lr)
            for ep in range(epochs):
                order = rng.permutation(n) if shuffle else np.arange(n)
                self._online(X, Y, rows, mask, order, lrv)
                if callback is not None:
                    callback(ep, self)
            return self
        if bs >= n and not shuffle:
            trainer = FixedSetTrainer(self, X)
            for ep in range(epochs):
                trainer.epoch(Y, lr)
                if callback is not None:
                    callback(ep, self)
            return self
        for ep in range(epochs):
            order = rng.permutation(n) if shuffle else np.arange(n)
            for start in range(0, n, bs):
                idx = order[start : start + bs]
                FixedSetTrainer(self, X[idx]).epoch(Y[idx], lr)
            if callback is not None:
                callback(ep, self)
        return self

    def trainer(self, X) -> FixedSetTrainer:
        """A :class:`FixedSetTrainer` for the training inputs ``X`` (needs the quantisation)."""
        self._require_axes()
        return FixedSetTrainer(self, self._inputs(X))

    def __repr__(self) -> str:
        return (f"HCFCMAC(n_clusters={self.n_clusters}, dims={self.dims}, n_outputs={self.n_outputs}, "
                f"phi={self.phi}, neighbourhood={self.neighbourhood}, memory={self.memory_kind!r})")


class FixedSetTrainer:
    """Batch epochs of an :class:`HCFCMAC` on a fixed set of training inputs.

    The active cells of every training input (eqs 4.29–4.30) and the per-cell averaging matrix are
    computed once; each :meth:`epoch` then costs one forward pass and one sparse product, whatever the
    targets. This is what ``HCFCMAC.fit(batch_size=None)`` runs, and what a controller that re-computes its
    targets every cycle (the arm of §4.6) should hold on to. Touching the cells happens at construction,
    exactly as ``fit`` does.
    """

    def __init__(self, net: HCFCMAC, X: np.ndarray) -> None:
        from scipy import sparse

        net._require_axes()
        self.net = net
        self.X = net._inputs(X)
        self.samp, cells, self.ptr = net._active_flat(self.X)
        self.rows = net.memory.rows(cells, insert=True)
        self.uniq, inv = np.unique(self.rows, return_inverse=True)
        cnt = np.bincount(inv, minlength=self.uniq.size).astype(float)
        self._average = sparse.csr_matrix((1.0 / cnt[inv], (inv, np.arange(inv.size))),
                                          shape=(self.uniq.size, inv.size))

    def predict(self) -> np.ndarray:
        """Network output on the training inputs, shape (n, k)."""
        return self.net._forward_flat(self.X, self.samp, self.net.memory.data[self.rows], self.ptr)[1]

    def epoch(self, y, lr: float) -> np.ndarray:
        """One batch step with targets ``y`` (n,) or (n, k); returns the errors before the step."""
        net = self.net
        lr = V.learning_rate("lr", lr)
        Y, _ = V.as_targets(y, self.X.shape[0], net.n_outputs)
        data = net.memory.data
        G, E = net._grads_flat(self.X, Y, self.samp, data[self.rows], self.ptr)
        data[self.uniq] -= net._lr_vector(lr) * (self._average @ G)
        net._clamp(self.uniq)
        return E

