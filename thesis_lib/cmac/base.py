"""What the three CMAC models share: the scikit-learn estimator protocol and one vocabulary for size.

Estimator protocol (scikit-learn conventions)
---------------------------------------------
* ``__init__`` only stores its arguments (every hyper-parameter, unchanged); they are validated in
  ``fit``/``partial_fit``. ``get_params``/``set_params``/``clone`` work as for any scikit-learn estimator.
* ``fit(X, y)`` builds the model afresh and trains it for ``epochs`` passes; it returns ``self``. With
  ``warm_start=True`` a fitted model keeps its table (and, for the HCFCMAC, its memory axes) and continues.
* ``partial_fit(X, y)`` is online learning: one sequential pass over the rows with the per-sample rule.
  On an unfitted model it first builds the table from the stated domain (``low``/``high``) or, if none is
  stated, from the range of this first batch. The errors *before* each step are kept in ``last_error_``
  (shape ``(n,)`` for one output, ``(n, k)`` for ``k``), which online control needs.
* ``predict(X)`` returns ``(n,)`` for one output and ``(n, k)`` for ``k``; ``score`` is R².
* ``low``/``high`` = ``None`` (default): the input domain is learned from ``X`` in ``fit`` (like
  scikit-learn's scalers) and, because the data cannot say where the table should end, inputs outside it
  are clipped (``clip=None`` means "clip iff the domain was learned"). A stated domain rejects inputs
  outside it with ValueError unless ``clip=True``.
* The input dimension (``n_features_in_``) comes from ``X`` and the number of outputs (``n_outputs_``) from
  ``y``. Convenience kept from the thesis code: a 1-D ``X`` is ``n`` samples of a one-input model (or one
  sample of a multi-input model), which is why scikit-learn's two 1-D-input checks are listed as expected
  failures in ``tests/test_cmac_sklearn.py``.
* ``initialize(n_features, n_outputs)`` builds the untrained table from the stated domain without data
  (used to inspect the geometry, e.g. the 12-hypercube example of §3.2.1).

One vocabulary for size (defined here, used by Tables 4.1 and 4.3 and the memory sweep)
-------------------------------------------------------------------------------------
* ``n_virtual_cells_`` -- the cells of the table the thesis counts (CMAC: all hypercubes of all layers;
  FCMAC: the grid of receptive fields; HCFCMAC: the grid of cluster centroids), whatever the storage.
* ``n_touched_`` -- cells ever updated by training (Table 4.3's "trained cells").
* ``n_parameters_`` -- the adjustable numbers the model stores (weights, consequents, centres, widths).
"""

from __future__ import annotations

import numbers

import numpy as np
import scipy.sparse as sps
from sklearn.base import BaseEstimator, RegressorMixin
from sklearn.utils.validation import check_is_fitted, validate_data

from thesis_lib import validation as V

__all__ = ["CMACBase"]


class CMACBase(RegressorMixin, BaseEstimator):
    """Base class of :class:`AlbusCMAC`, :class:`FuzzyCMAC` and :class:`HCFCMAC` (see the module docstring).

    Subclasses implement ``_check_params()``, ``_build(X, Y)`` (the untrained model, ``X``/``Y`` are ``None``
    for :meth:`initialize`), ``_train(X, Y, callback)``, ``_online(X, Y) -> errors`` and ``_predict(X)``;
    models without a cell memory ``memory_`` override the size hooks ``_n_virtual()``, ``_n_touched()``,
    ``_n_parameters()``.
    """

    def _store_params(self, args: dict) -> None:
        """``__init__`` body of every model: store each argument unchanged under its own name (the
        scikit-learn rule; validation happens in ``fit``)."""
        for name, value in args.items():
            if name not in ("self", "__class__"):
                setattr(self, name, value)

    # ------------------------------------------------------------------ validation of hyper-parameters
    def _check_common(self) -> None:
        V.learning_rate("lr", self.lr)
        V.positive("epochs", self.epochs, integer=True, strict=False)
        if self.batch_size is not None:
            V.positive("batch_size", self.batch_size, integer=True)
        for name in ("shuffle", "warm_start"):
            if not isinstance(getattr(self, name), bool):
                raise TypeError(f"{name} must be True or False, got {getattr(self, name)!r}")
        if self.clip is not None and not isinstance(self.clip, bool):
            raise TypeError(f"clip must be None (clip iff the domain is learned), True or False, got {self.clip!r}")
        if (self.low is None) != (self.high is None):
            raise ValueError("give both low and high (the input domain) or neither (learned from X)")
        rs = self.random_state
        if not (rs is None or isinstance(rs, numbers.Integral | np.random.Generator)):
            raise TypeError(f"random_state must be None, an int or a numpy Generator, got {type(rs).__name__}")

    def _rng(self) -> np.random.Generator:
        return np.random.default_rng(self.random_state)

    # ------------------------------------------------------------------ data
    def _stated_dims(self) -> int:
        """Input dimension implied by the stated domain (1 when scalar or not stated)."""
        if self.low is None:
            return 1
        return int(max(np.size(self.low), np.size(self.high)))

    def _as_2d(self, X, reset: bool):
        """A 1-D X is n samples of a one-input model and one sample of a multi-input model."""
        if sps.issparse(X):
            return X  # rejected with scikit-learn's message by validate_data
        nd = np.asarray(X).ndim if not isinstance(getattr(X, "ndim", None), int) else X.ndim
        if nd == 0:
            return np.reshape(np.asarray(X, dtype=float), (1, 1))
        if nd == 1:
            d = getattr(self, "n_features_in_", None) if not reset else None
            d = self._stated_dims() if d is None else d
            return np.reshape(np.asarray(X, dtype=float), (-1, 1) if d == 1 else (1, -1))
        return X

    def _validate_X(self, X, reset: bool = False) -> np.ndarray:
        return validate_data(self, self._as_2d(X, reset), reset=reset, dtype=np.float64)

    def _validate_Xy(self, X, y, reset: bool) -> tuple[np.ndarray, np.ndarray]:
        X = self._as_2d(X, reset)
        if y is not None and np.asarray(y).ndim == 0:
            y = np.reshape(np.asarray(y, dtype=float), (1,))
        if y is not None and np.asarray(y).ndim == 1 and (X.shape if sps.issparse(X) else np.asarray(X).shape)[0] == 1 and np.asarray(y).size > 1:
            y = np.reshape(np.asarray(y, dtype=float), (1, -1))  # one sample with k outputs
        X, y = validate_data(self, X, y, reset=reset, dtype=np.float64, multi_output=True, y_numeric=True)
        Y = np.asarray(y, dtype=float)
        Y = Y.reshape(-1, 1) if Y.ndim == 1 else Y
        if not reset and Y.shape[1] != self.n_outputs_:
            raise ValueError(f"y has {Y.shape[1]} outputs but the model was fitted with {self.n_outputs_}")
        return X, Y

    def _domain(self, X: np.ndarray) -> np.ndarray:
        """Inputs checked against (or clipped to) the domain ``[low_, high_]``."""
        return V.check_domain(X, self.low_, self.high_, self.clip_)

    # ------------------------------------------------------------------ construction of the table
    def _initialise(self, n_features: int, n_outputs: int, X=None, Y=None) -> None:
        """Domain, dimensions and the untrained model (learned state, trailing underscores)."""
        if self.low is None:
            if X is None:
                raise ValueError("no input domain: state low and high, or fit on data")
            lo, hi = X.min(axis=0), X.max(axis=0)
            pad = np.where(hi > lo, 0.0, 0.5 * np.maximum(1.0, np.abs(lo)))  # constant input: a unit-ish box
            lo, hi = lo - pad, hi + pad
        else:
            lo, hi = V.as_bounds(self.low, self.high, n_features)
        self.n_features_in_ = int(n_features)
        self.n_outputs_ = V.positive("n_outputs", n_outputs, integer=True)
        self.low_, self.high_ = lo, hi
        self.clip_ = (self.low is None) if self.clip is None else self.clip
        self._build(None if X is None else self._domain(X), Y)

    def initialize(self, n_features: int, n_outputs: int = 1):
        """Build the untrained table from the stated domain (no data); returns ``self``."""
        self._check_params()
        self._check_common()
        if self.low is None:
            raise ValueError("initialize() needs the stated domain low/high; otherwise call fit or partial_fit")
        V.positive("n_features", n_features, integer=True)
        self._initialise(int(n_features), n_outputs)
        return self

    def _is_fitted(self) -> bool:
        return hasattr(self, "n_outputs_")

    # ------------------------------------------------------------------ the estimator API
    def fit(self, X, y, callback=None):
        """Build the model from ``(X, y)`` and train it for ``epochs`` passes (``callback(epoch, model)``
        after each, e.g. to record learning curves); returns ``self``."""
        self._check_params()
        self._check_common()
        warm = self.warm_start and self._is_fitted()
        X, Y = self._validate_Xy(X, y, reset=not warm)
        if not warm:
            self._initialise(X.shape[1], Y.shape[1], X, Y)
        self._train(self._domain(X), Y, callback)
        return self

    def partial_fit(self, X, y):
        """One sequential pass of the online rule over the rows of ``(X, y)``; returns ``self``.

        The errors before each step are stored in ``last_error_``."""
        self._check_params()
        self._check_common()
        first = not self._is_fitted()
        X, Y = self._validate_Xy(X, y, reset=first)
        if first:
            self._initialise(X.shape[1], Y.shape[1], X, Y)
        E = self._online(self._domain(X), Y)
        self.last_error_ = E[:, 0] if self.n_outputs_ == 1 else E
        return self

    def _inputs(self, X) -> np.ndarray:
        check_is_fitted(self)
        return self._domain(self._validate_X(X, reset=False))

    def predict(self, X) -> np.ndarray:
        """Network output, shape ``(n,)`` for one output and ``(n, k)`` for ``k``."""
        out = self._predict(self._inputs(X))
        return out[:, 0] if self.n_outputs_ == 1 else out

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.target_tags.multi_output = True
        tags.target_tags.single_output = True
        return tags

    # ------------------------------------------------------------------ one vocabulary for size
    # Table models (CMAC: k weights per cell; HCFCMAC: a row of w^m, w^σ, centre, width per cell) count
    # from their cell memory; the FCMAC overrides the three hooks.
    def _n_virtual(self) -> int:
        return self.memory_.n_virtual

    def _n_touched(self) -> int:
        return self.memory_.n_touched

    def _n_parameters(self) -> int:
        return self.memory_.n_virtual * self.memory_.width

    @property
    def n_virtual_cells_(self) -> int:
        """Cells of the table the thesis counts (independent of the storage)."""
        check_is_fitted(self)
        return int(self._n_virtual())

    @property
    def n_touched_(self) -> int:
        """Cells ever updated by training (Table 4.3's trained cells)."""
        check_is_fitted(self)
        return int(self._n_touched())

    @property
    def n_parameters_(self) -> int:
        """Adjustable numbers stored by the model."""
        check_is_fitted(self)
        return int(self._n_parameters())
