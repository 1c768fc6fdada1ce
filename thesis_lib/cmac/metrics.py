"""Error measures of thesis §4.4–4.5 (eqs 4.37, 4.39, 4.40)."""

from __future__ import annotations

import numpy as np

__all__ = ["e_square", "relative_rms_error", "rmse", "tae"]


def _pair(y_true, y_pred) -> tuple[np.ndarray, np.ndarray]:
    a = np.asarray(y_true, dtype=float)
    b = np.asarray(y_pred, dtype=float)
    if a.shape != b.shape:
        raise ValueError(f"y_true and y_pred must have the same shape, got {a.shape} and {b.shape}")
    if a.size == 0:
        raise ValueError("empty input")
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b))):
        raise ValueError("y_true/y_pred contain NaN or infinite values")
    return a, b


def tae(y_true, y_pred) -> float:
    """Total absolute error, eq 4.39: sum |y_d - y| over all samples (and outputs)."""
    a, b = _pair(y_true, y_pred)
    return float(np.abs(a - b).sum())


def rmse(y_true, y_pred) -> float:
    """Root mean square error, eq 4.40 (the mean runs over samples, not iterations)."""
    a, b = _pair(y_true, y_pred)
    return float(np.sqrt(np.mean((a - b) ** 2)))


def relative_rms_error(y_true, y_pred) -> float:
    """Eq 4.37, ``sqrt(sum (y_d - y)^2 / sum y_d^2)``: a *relative RMS error* (a ratio, not a mean
    squared error although the thesis calls it "mean squared error"). Multiply by 100 for %."""
    a, b = _pair(y_true, y_pred)
    den = float(np.sum(a**2))
    if den == 0.0:
        raise ValueError("relative_rms_error is undefined when all targets are zero")
    return float(np.sqrt(np.sum((a - b) ** 2) / den))


#: The thesis's name for eq 4.37 (kept as an alias of :func:`relative_rms_error`).
e_square = relative_rms_error
