"""Input validation shared by every package (clear ValueError/TypeError messages naming the parameter)."""

from __future__ import annotations

import numbers

import numpy as np


def as_bounds(low, high, dims: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Broadcast ``low``/``high`` (scalars or per-dimension arrays) to 1-D float arrays with low < high."""
    lo = np.atleast_1d(np.asarray(low, dtype=float)).ravel()
    hi = np.atleast_1d(np.asarray(high, dtype=float)).ravel()
    if dims is None:
        dims = max(lo.size, hi.size)
    if lo.size == 1:
        lo = np.full(dims, lo[0])
    if hi.size == 1:
        hi = np.full(dims, hi[0])
    if lo.size != dims or hi.size != dims:
        raise ValueError(f"low/high must be scalars or arrays of length {dims}, got {lo.size} and {hi.size}")
    if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
        raise ValueError("low and high must be finite")
    if np.any(hi <= lo):
        raise ValueError(f"need low < high in every dimension, got low={lo.tolist()}, high={hi.tolist()}")
    return lo, hi


def per_dimension(name: str, value, low, high, dims: int | None = None
                  ) -> tuple[int, np.ndarray, np.ndarray, np.ndarray]:
    """Input dimension, bounds and a per-dimension parameter (a scalar is repeated on every axis).

    ``dims`` defaults to the longest of ``low``, ``high`` and ``value``; returns ``(dims, low, high, values)``.
    """
    vals = np.atleast_1d(np.asarray(value)).ravel()
    if dims is None:
        dims = max(np.size(low), np.size(high), vals.size)
    dims = positive("dims", dims, integer=True)
    lo, hi = as_bounds(low, high, dims)
    if vals.size == 1:
        vals = np.full(dims, vals[0])
    if vals.size != dims:
        raise ValueError(f"{name} must be a scalar or have length {dims}, got {vals.size}")
    return dims, lo, hi, vals


def positive(name: str, value, integer: bool = False, minimum: float = 0.0, strict: bool = True):
    """Check a positive (or >= minimum) finite number; return it as int/float."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    if integer and int(value) != value:
        raise TypeError(f"{name} must be an integer, got {value!r}")
    v = int(value) if integer else float(value)
    if not np.isfinite(v):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if (strict and v <= minimum) or (not strict and v < minimum):
        op = ">" if strict else ">="
        raise ValueError(f"{name} must be {op} {minimum}, got {value!r}")
    return v


def learning_rate(name: str, value) -> float:
    """A learning rate must be a finite number > 0 (no upper limit is imposed: the notebooks sweep past 2)."""
    return positive(name, value)


def as_inputs(X, dims: int) -> np.ndarray:
    """Return X as a float array of shape (n, dims); a 1-D X is one sample if dims > 1, else n samples."""
    X = np.asarray(X, dtype=float)
    if X.ndim == 0:
        X = X.reshape(1, 1)
    elif X.ndim == 1:
        X = X.reshape(-1, 1) if dims == 1 else X.reshape(1, -1)
    if X.ndim != 2 or X.shape[1] != dims:
        raise ValueError(f"X must have shape (n, {dims}) (or (n,) for 1-D inputs), got {np.shape(X)}")
    if not np.all(np.isfinite(X)):
        raise ValueError("X contains NaN or infinite values")
    return X


def as_targets(y, n: int, n_outputs: int | None = None) -> tuple[np.ndarray, bool]:
    """Return (Y of shape (n, k), was_1d). A 1-D y is n single-output targets, except that for one
    sample (n == 1) of a k-output model (k > 1) a length-k vector is that sample's k targets."""
    y = np.asarray(y, dtype=float)
    was_1d = y.ndim <= 1
    if y.ndim == 0:
        y = y.reshape(1, 1)
    elif y.ndim == 1:
        if n == 1 and n_outputs is not None and n_outputs > 1 and y.size == n_outputs:
            y = y.reshape(1, -1)  # one sample with k outputs
            was_1d = False
        else:
            y = y.reshape(-1, 1)
    if y.ndim != 2 or y.shape[0] != n:
        raise ValueError(f"y must have shape ({n},) or ({n}, k), got {np.shape(y)}")
    if n_outputs is not None and y.shape[1] != n_outputs:
        raise ValueError(f"y has {y.shape[1]} outputs but the model was built for {n_outputs}")
    if not np.all(np.isfinite(y)):
        raise ValueError("y contains NaN or infinite values")
    return y, was_1d


def check_domain(X: np.ndarray, lo: np.ndarray, hi: np.ndarray, clip: bool, tol: float = 1e-12) -> np.ndarray:
    """Raise ValueError for inputs outside [lo, hi] unless ``clip`` (then clip them)."""
    span = hi - lo
    below = X < lo - tol * span
    above = X > hi + tol * span
    if below.any() or above.any():
        if not clip:
            bad = np.argwhere(below | above)[0]
            raise ValueError(
                f"input X[{bad[0]}, {bad[1]}]={X[bad[0], bad[1]]!r} is outside the domain "
                f"[{lo[bad[1]]}, {hi[bad[1]]}] of dimension {bad[1]}; pass clip=True to clip inputs"
            )
    return np.clip(X, lo, hi)
