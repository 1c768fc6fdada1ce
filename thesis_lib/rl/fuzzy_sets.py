"""Triangular membership functions that form a partition of unity, and product rule bases (eq 5.6).

The thesis fuzzifies the step-over state with triangular membership functions (MFs): §5.6.1 (d_o, v_o),
§5.7.3 (step length, 11 MFs) and §6.4 (3 × 5 MFs), but never gives their centres or ranges (inventory
C7). Here a partition is defined by its sorted centres; each MF is a triangle that peaks at its centre and
reaches zero at the neighbouring centres, with shoulders at both ends (inputs outside the range are
clipped to the nearest end). For any input the memberships are non-negative and sum to one, and at most
two neighbouring MFs are active.

A rule base is the Cartesian product of per-input partitions. Rule ``i`` has the truth value
``α_i(s) = Π_k μ_k^{i_k}(s_k)`` (eq 5.6); since each factor sums to one over its partition, the α_i sum
to one over the rules (checked and, for safety against round-off, renormalised).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from thesis_lib import validation


class TriangularPartition:
    """A 1-D fuzzy partition of unity made of triangular MFs with the given (strictly increasing) centres.

    Parameters
    ----------
    centres:
        At least two strictly increasing, finite centres. Use :meth:`uniform` for equally spaced ones.
    name:
        Optional label (used in plots and error messages).
    """

    def __init__(self, centres: ArrayLike, name: str = "") -> None:
        c = validation.finite_array("centres", centres)
        if c.ndim != 1 or c.size < 2:
            raise ValueError(f"centres must be a 1-D sequence of at least 2 values, got shape {c.shape}")
        if not np.all(np.isfinite(c)):
            raise ValueError("centres must be finite")
        with np.errstate(over="ignore"):
            if np.any(np.diff(c) <= 0):
                raise ValueError(f"centres must be strictly increasing, got {c.tolist()}")
            if not np.isfinite(c[-1] - c[0]):
                raise ValueError(f"centres must span a finite range (c[-1] - c[0] overflows), got {c.tolist()}")
        self.centres: NDArray[np.float64] = c
        self.name = name

    @classmethod
    def uniform(cls, low: float, high: float, n: int, name: str = "") -> TriangularPartition:
        """``n`` ≥ 2 equally spaced triangular MFs with centres from ``low`` to ``high``."""
        n = validation.integer("n (number of membership functions)", n, minimum=2, maximum=10**7)
        low, high = validation.finite("low", low), validation.finite("high", high)
        if high <= low or not np.isfinite(high - low):
            raise ValueError(f"need finite low < high with a finite range high - low, got low={low}, high={high}")
        return cls(np.linspace(low, high, int(n)), name=name)

    @property
    def n(self) -> int:
        """Number of membership functions."""
        return int(self.centres.size)

    @property
    def low(self) -> float:
        return float(self.centres[0])

    @property
    def high(self) -> float:
        return float(self.centres[-1])

    def memberships(self, x: ArrayLike) -> NDArray[np.float64]:
        """Membership degrees of ``x`` (any shape) in every MF: array of shape ``x.shape + (n,)``.

        Inputs are clipped to ``[centres[0], centres[-1]]`` (shoulder MFs at both ends).
        """
        xa = validation.finite_array(f"membership input x{' (' + self.name + ')' if self.name else ''}", x)
        c = self.centres
        flat = np.minimum(np.maximum(xa.ravel(), c[0]), c[-1])
        # index k of the interval [c_k, c_{k+1}] containing x (the last interval includes its right end)
        k = np.minimum(np.maximum(np.searchsorted(c, flat, side="right") - 1, 0), c.size - 2)
        t = (flat - c[k]) / (c[k + 1] - c[k])
        out = np.zeros((flat.size, c.size))
        rows = np.arange(flat.size)
        out[rows, k] = 1.0 - t
        out[rows, k + 1] += t  # add, so that t = 0 at a centre keeps the left MF at 1
        return out.reshape(xa.shape + (c.size,))

    def __repr__(self) -> str:
        return f"TriangularPartition(n={self.n}, range=[{self.low:g}, {self.high:g}]{', ' + self.name if self.name else ''})"


class RuleBase:
    """Product rule base over several inputs (one :class:`TriangularPartition` per input).

    Rules are enumerated in C order (the last input varies fastest); ``n_rules = Π n_k``.
    """

    def __init__(self, partitions: Sequence[TriangularPartition]) -> None:
        if isinstance(partitions, TriangularPartition) or not isinstance(partitions, Sequence):
            raise TypeError(f"partitions must be a sequence of TriangularPartition, got {type(partitions).__name__}")
        parts = list(partitions)
        if not parts:
            raise ValueError("partitions must hold at least one TriangularPartition")
        for p in parts:
            if not isinstance(p, TriangularPartition):
                raise TypeError(f"partitions must be TriangularPartition objects, got {type(p).__name__}")
        self.partitions = parts
        self.shape = tuple(p.n for p in parts)
        self.n_rules = validation.table_size("the rule base (product of the partition sizes)", *self.shape)
        self.n_inputs = len(parts)

    @property
    def low(self) -> NDArray[np.float64]:
        return np.array([p.low for p in self.partitions])

    @property
    def high(self) -> NDArray[np.float64]:
        return np.array([p.high for p in self.partitions])

    def strengths(self, s: ArrayLike) -> NDArray[np.float64]:
        """Normalised rule truth values α_i(s) (eq 5.6) for one state ``(n_inputs,)`` or a batch ``(M, n_inputs)``.

        Returns shape ``(n_rules,)`` or ``(M, n_rules)``; rows sum to one.
        """
        sa = validation.finite_array("s (state)", s, ndim=(1, 2), min_size=1)
        single = sa.ndim == 1
        sa = np.atleast_2d(sa)
        if sa.ndim != 2 or sa.shape[1] != self.n_inputs:
            raise ValueError(f"state must have {self.n_inputs} components, got shape {np.shape(s)}")
        alpha = np.ones((sa.shape[0], 1))
        for k, p in enumerate(self.partitions):
            mu = p.memberships(sa[:, k])  # (M, n_k)
            alpha = (alpha[:, :, None] * mu[:, None, :]).reshape(sa.shape[0], -1)
        alpha /= alpha.sum(axis=1, keepdims=True)
        return alpha[0] if single else alpha

    def centres(self) -> NDArray[np.float64]:
        """Rule centres, shape ``(n_rules, n_inputs)`` (the state where rule i is fully active)."""
        grids = np.meshgrid(*[p.centres for p in self.partitions], indexing="ij")
        return np.stack([g.ravel() for g in grids], axis=1)

    def __repr__(self) -> str:
        return f"RuleBase({' × '.join(str(n) for n in self.shape)} = {self.n_rules} rules)"
