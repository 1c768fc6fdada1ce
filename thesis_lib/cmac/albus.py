"""Albus CMAC (thesis §3.2.1, eqs 3.1–3.3; §4.4 eqs 4.32–4.34).

Geometry
--------
Each input dimension ``d`` is quantised with step ``Δq_d`` into ``Q_d = ceil((high_d - low_d)/Δq_d)``
levels ``q_d ∈ {0..Q_d-1}``. There are ``N_l`` layers of hypercubes of side ``S_c = Δq·N_l`` (eq 4.32);
layer ``l`` is shifted by ``l·Δq`` along the diagonal (Albus's offsets), so its tile index in dimension
``d`` is ``(q_d + l) // N_l``. Every input therefore activates exactly one hypercube per layer: the
association vector ``a(x)`` has exactly ``N_l`` ones (eqs 3.1, 3.3). Two inputs share
``max(0, N_l - max_d |q_d - q'_d|)`` cells (diagonal offsets), so training at ``x`` only changes
the output where some quantised coordinate lies within ``N_l - 1`` levels (< ``S_c``) of ``x``.

Learning
--------
Eq 3.2: for one sample with error ``e = y - a(x)·w`` each active cell receives ``Δw = β e / N_l``
(``partial_fit`` and ``fit(batch_size=1)`` do exactly this, sample by sample).

``fit(batch_size=None)`` is the vectorised *epoch-averaged* variant: all errors of an epoch are
computed with the same weights and each cell receives ``β/N_l`` times the **mean** error of the
samples that activate it. The scatter-add is done with a sparse association matrix ``A`` (SciPy CSR,
one row per sample with its N_l ones): ``W += β/N_l · (Aᵀ(Y − A W)) / counts``. Per-sample LMS would instead apply the
updates one after the other (each sample sees the weights already changed by the previous one) and
a cell hit by ``h`` samples moves by the sum of ``h`` sequential corrections. Averaging keeps the
per-cell step bounded by one LMS step, so the batch rule is stable for the same ``β`` range
(0 < β < 2 when each input's cells are hit by one sample; in practice β ≤ 1), but it needs more
epochs than sequential LMS when a cell is shared by many samples. Intermediate ``batch_size``
values process the data in chunks.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps

from thesis_lib import validation as V

from .memory import CellMemory, HashedMemory, make_memory

__all__ = ["AlbusCMAC", "CellGeometry", "cell_geometry", "memory_size"]


# ----------------------------------------------------------------------------------------------
# eqs 4.32–4.34
# ----------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class CellGeometry:
    """Result of eqs 4.32–4.34 (with the rounding that makes Table 4.1 self-consistent)."""

    S_c: float  #: cell size Δq·N_l (eq 4.32), per dimension if ranges differ
    N_c0: int  #: cells on the first layer per dimension, round((high-low)/S_c) (eq 4.33, corrected)
    N_c: int  #: total cells N_c0^d + (N_c0+1)^d (N_l-1) (eq 4.34 generalised to d dims)
    dims: int
    n_layers: int


def cell_geometry(quant_step: float, n_layers: int, low: float, high: float, dims: int = 1) -> CellGeometry:
    """Eqs 4.32–4.34 for a ``dims``-dimensional input with the same range ``[low, high]`` in every dimension.

    * 4.32: ``S_c = Δq·N_l``.
    * 4.33 is printed ``N_c0 = S_min − S_max/S_c`` (precedence and sign garbled); we use
      ``N_c0 = round((high − low)/S_c)`` (round-to-nearest: the only simple rule that reproduces both
      rows of Table 4.1; floor or ceil each fails one row).
    * 4.34 is printed for two inputs, ``N_c0² + (N_c0+1)²(N_l−1)``: the first layer has ``N_c0`` cells per
      dimension, the ``N_l−1`` shifted layers one more. Its d-dimensional form is
      ``N_c0^d + (N_c0+1)^d (N_l−1)`` (``d=1`` gives the 1-D analogue needed for the SIN row).
    """
    q = V.positive("quant_step", quant_step)
    nl = V.positive("n_layers", n_layers, integer=True)
    d = V.positive("dims", dims, integer=True)
    lo, hi = V.as_bounds(low, high, 1)
    S_c = q * nl
    ratio = float(hi[0] - lo[0]) / S_c
    # round half away from zero (Python's round() is banker's rounding)
    n0 = int(math.floor(ratio + 0.5))
    if n0 < 1:
        raise ValueError(f"the domain is narrower than one cell (range/S_c = {ratio:.3g}); reduce quant_step or n_layers")
    N_c = n0**d + (n0 + 1) ** d * (nl - 1)
    return CellGeometry(S_c=S_c, N_c0=n0, N_c=int(N_c), dims=d, n_layers=nl)


def memory_size(quant_step: float, n_layers: int, low: float, high: float, dims: int = 1) -> int:
    """Total number of CMAC cells from eqs 4.32–4.34 (see :func:`cell_geometry`).

    >>> memory_size(0.0148, 15, 0.0, 2 * np.pi, dims=1)   # Table 4.1, SIN
    434
    >>> memory_size(0.00247, 41, 0.0, 1.0, dims=2)        # Table 4.1, FSIN
    4940
    """
    return cell_geometry(quant_step, n_layers, low, high, dims).N_c


# ----------------------------------------------------------------------------------------------
# the network
# ----------------------------------------------------------------------------------------------
class AlbusCMAC:
    """Albus CMAC with ``n_layers`` diagonally offset layers of hypercubes.

    Parameters
    ----------
    quant_step : float or array (per input dimension)
        Δq, the quantisation step (also the offset between consecutive layers).
    n_layers : int
        N_l, the generalisation parameter: number of layers = number of active cells per input.
    low, high : float or array
        Input domain per dimension (scalars are broadcast to ``dims``).
    dims : int, optional
        Input dimension (inferred from ``low``/``high`` when they are arrays; default 1).
    n_outputs : int
        Number of outputs ``k`` (targets of shape ``(n,)`` or ``(n, k)``).
    memory : {"dense", "hashed", "sparse"}
        Weight table: one row per cell, a hashed table of ``table_size`` rows (collisions reported
        by ``collisions``), or a dict-backed table holding only touched cells.
    table_size : int
        Rows of the hashed table (required for ``memory="hashed"``).
    clip : bool
        If False (default) inputs outside ``[low, high]`` raise ValueError; if True they are clipped.
    seed : int
        Seed of the hash function (hashed memory only).
    """

    def __init__(
        self,
        quant_step,
        n_layers: int,
        low=0.0,
        high=1.0,
        dims: int | None = None,
        n_outputs: int = 1,
        memory: str = "dense",
        table_size: int | None = None,
        clip: bool = False,
        seed: int = 0,
    ):
        self.n_layers = V.positive("n_layers", n_layers, integer=True)
        self.dims, self.low, self.high, qs = V.per_dimension(
            "quant_step", np.asarray(quant_step, dtype=float), low, high, dims)
        for q in qs:
            V.positive("quant_step", float(q))
        self.quant_step = qs
        self.n_outputs = V.positive("n_outputs", n_outputs, integer=True)
        if not isinstance(clip, bool):
            raise TypeError("clip must be True or False")
        self.clip = clip
        span = self.high - self.low
        # number of quantisation levels per dimension (tolerate float noise when span/Δq is integral)
        self.n_levels = np.maximum(np.ceil(span / qs - 1e-9), 1).astype(np.int64)
        layers = np.arange(self.n_layers, dtype=np.int64)
        # tiles per dimension for each layer: max index (Q-1+l)//N_l, plus one
        self.tiles = (self.n_levels[None, :] - 1 + layers[:, None]) // self.n_layers + 1  # (N_l, dims)
        strides = np.ones_like(self.tiles)
        for d in range(self.dims - 2, -1, -1):
            strides[:, d] = strides[:, d + 1] * self.tiles[:, d + 1]
        self._strides = strides
        per_layer = [int(np.prod(t.astype(object))) for t in self.tiles]
        n_virtual = sum(per_layer)
        if n_virtual >= 2**62:
            raise ValueError(f"virtual table of {n_virtual} cells is too large to address; coarsen quant_step")
        self._layer_offset = np.concatenate([[0], np.cumsum(per_layer)[:-1]]).astype(np.int64)
        self.n_virtual = int(n_virtual)
        self.memory_kind = memory
        self.memory: CellMemory = make_memory(memory, self.n_virtual, self.n_outputs, 0.0, table_size, seed)

    # ------------------------------------------------------------------ geometry
    @property
    def generalization_width(self) -> np.ndarray:
        """S_c = Δq·N_l per dimension (eq 4.32): inputs further apart than this share no cell."""
        return self.quant_step * self.n_layers

    @property
    def n_cells(self) -> int:
        """Cells physically allocated (virtual table for dense, table size for hashed, touched for sparse)."""
        return self.memory.n_cells

    @property
    def n_touched(self) -> int:
        """Distinct cells ever updated by training."""
        return self.memory.n_touched

    @property
    def collisions(self) -> int:
        """Hash collisions among touched cells (0 for dense/sparse memory)."""
        return self.memory.collisions if isinstance(self.memory, HashedMemory) else 0

    def quantize(self, X) -> np.ndarray:
        """Integer quantisation levels, shape (n, dims)."""
        X = V.check_domain(V.as_inputs(X, self.dims), self.low, self.high, self.clip)
        q = np.floor((X - self.low) / self.quant_step).astype(np.int64)
        return np.minimum(q, self.n_levels - 1)

    def active_cells(self, X) -> np.ndarray:
        """Virtual ids of the N_l active cells: shape (n, N_l) (or (N_l,) for a single sample)."""
        single = np.ndim(X) == 0 or (np.ndim(X) == 1 and self.dims > 1)
        ids = self._ids(self.quantize(X))
        return ids[0] if single else ids

    def _ids(self, q: np.ndarray) -> np.ndarray:
        layers = np.arange(self.n_layers, dtype=np.int64)
        t = (q[:, None, :] + layers[None, :, None]) // self.n_layers  # (n, N_l, dims)
        return (t * self._strides[None]).sum(axis=2) + self._layer_offset[None, :]

    def association_vector(self, x) -> np.ndarray:
        """The binary association vector a(x) of eq 3.1 over the virtual table (N_l ones)."""
        ids = self.active_cells(np.asarray(x, dtype=float).reshape(1, -1) if self.dims > 1 else x)
        a = np.zeros(self.n_virtual, dtype=np.int8)
        a[np.ravel(ids)] = 1
        return a

    # ------------------------------------------------------------------ prediction
    def predict(self, X) -> np.ndarray:
        """Eq 3.1/3.3: output = sum of the weights of the active cells. Shape (n,) or (n, k)."""
        ids = self._ids(self.quantize(X))
        out = self.memory.read(ids).sum(axis=1)
        return out[:, 0] if self.n_outputs == 1 else out

    # ------------------------------------------------------------------ learning
    def partial_fit(self, x, y, lr: float = 1.0) -> np.ndarray:
        """Eq 3.2 on one sample (or sequentially on each row of a small batch); returns the errors."""
        lr = V.learning_rate("lr", lr)
        X = V.as_inputs(x, self.dims)
        Y, was_1d = V.as_targets(y, X.shape[0], self.n_outputs)
        ids = self._ids(self.quantize(X))
        rows = self.memory.rows(ids, insert=True)
        data = self.memory.data
        errs = np.empty_like(Y)
        for s in range(X.shape[0]):
            e = Y[s] - data[rows[s]].sum(axis=0)
            np.add.at(data, rows[s], (lr / self.n_layers) * e)
            errs[s] = e
        return errs[:, 0] if (was_1d and self.n_outputs == 1) else errs

    def fit(self, X, y, epochs: int = 1, lr: float = 1.0, batch_size: int | None = None,
            shuffle: bool = False, seed: int | np.random.Generator | None = None,
            callback=None) -> AlbusCMAC:
        """Train for ``epochs`` passes.

        ``batch_size=None``: vectorised epoch-averaged rule (see module docstring); ``batch_size=1``:
        sequential LMS exactly as eq 3.2; other values: chunks. ``callback(epoch, model)`` is called
        after every epoch (e.g. to record errors per iteration).
        """
        lr = V.learning_rate("lr", lr)
        epochs = V.positive("epochs", epochs, integer=True, strict=False)
        X = V.as_inputs(X, self.dims)
        Y, _ = V.as_targets(y, X.shape[0], self.n_outputs)
        n = X.shape[0]
        bs = n if batch_size is None else V.positive("batch_size", batch_size, integer=True)
        rng = np.random.default_rng(seed)
        rows = self.memory.rows(self._ids(self.quantize(X)), insert=True)  # (n, N_l), fixed during fit
        data = self.memory.data
        nl = self.n_layers
        if bs >= n:
            self._fit_full_batch(rows, Y, epochs, lr, callback)
            return self
        for ep in range(epochs):
            order = rng.permutation(n) if shuffle else np.arange(n)
            if bs == 1:
                for s in order:
                    r = rows[s]
                    e = Y[s] - data[r].sum(axis=0)
                    np.add.at(data, r, (lr / nl) * e)
            else:
                for start in range(0, n, bs):
                    idx = order[start : start + bs]
                    r = rows[idx]
                    u, iv = np.unique(r.ravel(), return_inverse=True)
                    self._batch_step(r, Y[idx], u, iv, np.bincount(iv, minlength=u.size), lr)
            if callback is not None:
                callback(ep, self)
        return self

    def _fit_full_batch(self, rows: np.ndarray, Y: np.ndarray, epochs: int, lr: float, callback) -> None:
        """Epoch-averaged rule with a sparse association matrix A (n × touched cells):
        ``E = Y − A W``, ``W += (lr/N_l) · (Aᵀ E) / counts`` -- the vectorised scatter-add."""
        n, nl = rows.shape
        data = self.memory.data
        flat = rows.ravel()
        if data.shape[0] <= 8 * flat.size:  # compaction without sorting: bincount + lookup table
            full = np.bincount(flat, minlength=data.shape[0])
            uniq = np.flatnonzero(full)
            lut = np.empty(data.shape[0], dtype=np.int64)
            lut[uniq] = np.arange(uniq.size)
            inv = lut[flat]
            counts = full[uniq].astype(float)[:, None]
        else:
            uniq, inv = np.unique(flat, return_inverse=True)
            counts = np.bincount(inv, minlength=uniq.size).astype(float)[:, None]
        A = sps.csr_matrix((np.ones(inv.size), inv, np.arange(0, inv.size + 1, nl)), shape=(n, uniq.size))
        AT = A.T  # CSC view, no copy
        W = data[uniq].copy()
        scale = (lr / nl) / counts
        for ep in range(epochs):
            W += scale * (AT @ (Y - A @ W))
            if callback is not None:
                data[uniq] = W
                callback(ep, self)
        data[uniq] = W

    def _batch_step(self, rows, Y, uniq, inv, counts, lr) -> None:
        data = self.memory.data
        pred = data[rows].sum(axis=1)  # (n, k)
        E = Y - pred
        flat_e = np.repeat(E, self.n_layers, axis=0)  # aligned with rows.ravel()
        scale = lr / self.n_layers / counts
        for k in range(self.n_outputs):
            acc = np.bincount(inv, weights=flat_e[:, k], minlength=uniq.size)
            data[uniq, k] += scale * acc

    def __repr__(self) -> str:
        return (f"AlbusCMAC(quant_step={self.quant_step.tolist()}, n_layers={self.n_layers}, dims={self.dims}, "
                f"n_outputs={self.n_outputs}, memory={self.memory_kind!r}, n_virtual={self.n_virtual})")
