"""Fuzzy CMAC with Gaussian receptive fields and TSK consequents (thesis §4.2, eqs 4.4–4.7).

* Receptive fields (eqs 4.4/4.5, with the bracket the printed equations drop):
  ``α_j(x) = Π_i exp(-((x_i - m_ij)/σ_ij)²)`` -- one field per cell ``j`` of a grid of ``n_mf`` centres
  per input (``n_mf^dims`` cells, the "m^n" memory of §4.2).
* TSK consequent of cell ``j`` (eq 4.7): ``f_j(x) = a_0j + Σ_i a_ij x_i`` (one per output).
* Output (eq 4.6, centroid defuzzification): ``y = Σ_j α_j f_j(x) / Σ_j α_j``.

Learning minimises ``E = ½‖y_d − y‖²`` (eq 4.17) by gradient descent. With ``p_j = α_j/Σα`` and error
``e = y_d − y``:

* ``Δa_0j = lr · p_j e``, ``Δa_ij = lr · p_j x_i e``
* ``Δm_ij = lr_rf · p_j (f_j − y)·e · 2(x_i − m_ij)/σ_ij²``
* ``Δσ_ij = lr_rf · p_j (f_j − y)·e · 2(x_i − m_ij)²/σ_ij³``

(derived and checked with SymPy/finite differences in the ch04 notebook and tests). The normalised
weights ``p_j`` are computed in log space so that inputs far from every centre cannot underflow to 0/0.
"""

from __future__ import annotations

import numpy as np

from thesis_lib import validation as V

__all__ = ["FuzzyCMAC", "gaussian_log_activation", "softmax_masked"]

SIGMA_MIN = 1e-6


def gaussian_log_activation(x: np.ndarray, centres: np.ndarray, widths: np.ndarray) -> np.ndarray:
    """log α = -Σ_i ((x_i - m_i)/σ_i)² for broadcastable arrays with the input dimension last."""
    z = (x - centres) / widths
    return -np.sum(z * z, axis=-1)


def softmax_masked(logits: np.ndarray, mask: np.ndarray | None = None) -> np.ndarray:
    """Normalise exp(logits) along the last axis (masked entries get 0)."""
    if mask is not None:
        logits = np.where(mask, logits, -np.inf)
    mx = np.max(logits, axis=-1, keepdims=True)
    w = np.exp(logits - mx)
    return w / w.sum(axis=-1, keepdims=True)


class FuzzyCMAC:
    """Fuzzy CMAC (FCMAC) on a uniform grid of Gaussian receptive fields with TSK consequents.

    Parameters
    ----------
    n_mf : int or sequence of int
        Membership functions (centres) per input dimension; cells = product of these.
    low, high : float or array
        Input domain; centres are spaced uniformly from ``low`` to ``high``.
    width : float
        Initial σ as a multiple of the centre spacing (σ = width · spacing).
    lr_rf : float
        Learning rate for the receptive-field centres and widths (0 freezes them).
    clip : bool
        Clip out-of-domain inputs instead of raising.
    """

    def __init__(self, n_mf, low=0.0, high=1.0, dims: int | None = None, n_outputs: int = 1,
                 width: float = 1.0, lr_rf: float = 0.0, clip: bool = False):
        self.dims, self.low, self.high, nm = V.per_dimension("n_mf", n_mf, low, high, dims)
        self.n_mf = [V.positive("n_mf", v, integer=True, minimum=2, strict=False) for v in nm.tolist()]
        self.n_outputs = V.positive("n_outputs", n_outputs, integer=True)
        self.width = V.positive("width", width)
        self.lr_rf = V.positive("lr_rf", lr_rf, strict=False)
        if not isinstance(clip, bool):
            raise TypeError("clip must be True or False")
        self.clip = clip
        axes = [np.linspace(lo, hi, n) for lo, hi, n in zip(self.low, self.high, self.n_mf, strict=True)]
        spacing = np.array([(hi - lo) / (n - 1) for lo, hi, n in zip(self.low, self.high, self.n_mf, strict=True)])
        grid = np.meshgrid(*axes, indexing="ij")
        self.centres = np.stack([g.ravel() for g in grid], axis=1)  # (C, dims)
        self.widths = np.tile(self.width * spacing, (self.centres.shape[0], 1))  # (C, dims)
        # TSK consequents: (C, dims+1, k): a_0j and a_ij
        self.consequents = np.zeros((self.centres.shape[0], self.dims + 1, self.n_outputs))
        self._touched = np.zeros(self.centres.shape[0], dtype=bool)

    # -------------------------------------------------------------- bookkeeping
    @property
    def n_cells(self) -> int:
        """Number of fuzzy cells (receptive fields), Π n_mf."""
        return int(self.centres.shape[0])

    @property
    def n_parameters(self) -> int:
        """Stored numbers: TSK consequents plus centres and widths."""
        return int(self.consequents.size + self.centres.size + self.widths.size)

    @property
    def n_touched(self) -> int:
        """Cells whose normalised activation exceeded 1e-3 for some training sample."""
        return int(self._touched.sum())

    # -------------------------------------------------------------- forward
    def _forward(self, X: np.ndarray):
        logits = gaussian_log_activation(X[:, None, :], self.centres[None], self.widths[None])  # (n, C)
        p = softmax_masked(logits)
        Xa = np.concatenate([np.ones((X.shape[0], 1)), X], axis=1)  # (n, dims+1)
        F = np.einsum("nd,cdk->nck", Xa, self.consequents)  # (n, C, k)
        y = np.einsum("nc,nck->nk", p, F)
        return p, F, y, Xa

    def _inputs(self, X) -> np.ndarray:
        return V.check_domain(V.as_inputs(X, self.dims), self.low, self.high, self.clip)

    def predict(self, X) -> np.ndarray:
        """Eq 4.6. Shape (n,) for one output, (n, k) otherwise."""
        _, _, y, _ = self._forward(self._inputs(X))
        return y[:, 0] if self.n_outputs == 1 else y

    def normalised_activations(self, X) -> np.ndarray:
        """p_j(x) = α_j / Σ α, shape (n, n_cells)."""
        return self._forward(self._inputs(X))[0]

    # -------------------------------------------------------------- gradients
    def gradients(self, x, y) -> dict[str, np.ndarray]:
        """∂E/∂θ for E = ½‖y_d − y(x)‖² at one sample, for all parameters (analytic, eqs above)."""
        X = self._inputs(x)
        if X.shape[0] != 1:
            raise ValueError("gradients() takes a single sample")
        Y, _ = V.as_targets(np.reshape(y, (1, -1)), 1, self.n_outputs)
        p, F, yy, Xa = self._forward(X)
        e = (Y - yy)[0]  # (k,)
        p = p[0]
        common = p * ((F[0] - yy[0]) @ e)  # (C,)
        diff = X[0] - self.centres
        return {
            "consequents": -(p[:, None, None] * Xa[0][None, :, None] * e[None, None, :]),
            "centres": -(common[:, None] * 2 * diff / self.widths**2),
            "widths": -(common[:, None] * 2 * diff**2 / self.widths**3),
        }

    def loss(self, x, y) -> float:
        yy = self.predict(x)
        return 0.5 * float(np.sum((np.reshape(y, np.shape(yy)) - yy) ** 2))

    # -------------------------------------------------------------- learning
    def _step_one(self, x: np.ndarray, y: np.ndarray, lr: float) -> np.ndarray:
        """One online gradient step for a single sample (same rules as ``_step``); returns the error."""
        diff = x - self.centres  # (C, dims)
        z = diff / self.widths
        logit = -(z * z).sum(axis=1)
        p = np.exp(logit - logit.max())
        p /= p.sum()
        xa = np.concatenate([[1.0], x])
        F = np.tensordot(xa, self.consequents, axes=(0, 1))  # (C, k)
        yy = p @ F
        e = y - yy
        self._touched |= p > 1e-3
        if self.lr_rf > 0:
            common = p * ((F - yy) @ e)
            cd = (2 * self.lr_rf) * common[:, None] * diff / self.widths**2
            self.widths = np.maximum(self.widths + cd * diff / self.widths, SIGMA_MIN)
            self.centres = self.centres + cd
        self.consequents += lr * (p[:, None, None] * xa[None, :, None] * e[None, None, :])
        return e

    def _step(self, X: np.ndarray, Y: np.ndarray, lr: float) -> None:
        if X.shape[0] == 1:
            self._step_one(X[0], Y[0], lr)
            return
        p, F, yy, Xa = self._forward(X)
        E = Y - yy  # (n, k)
        n = X.shape[0]
        self._touched |= (p > 1e-3).any(axis=0)
        dA = np.einsum("nc,nd,nk->cdk", p, Xa, E) / n
        if self.lr_rf > 0:
            common = p * np.einsum("nck,nk->nc", F - yy[:, None, :], E)  # (n, C)
            diff = X[:, None, :] - self.centres[None]  # (n, C, dims)
            dm = np.einsum("nc,ncd->cd", common, 2 * diff) / n / self.widths**2
            ds = np.einsum("nc,ncd->cd", common, 2 * diff**2) / n / self.widths**3
            self.centres += self.lr_rf * dm
            self.widths = np.maximum(self.widths + self.lr_rf * ds, SIGMA_MIN)
        self.consequents += lr * dA

    def partial_fit(self, x, y, lr: float = 0.5) -> np.ndarray:
        """Online gradient step(s), one sample at a time; returns the errors before each step."""
        lr = V.learning_rate("lr", lr)
        X = self._inputs(x)
        Y, was_1d = V.as_targets(y, X.shape[0], self.n_outputs)
        errs = np.empty_like(Y)
        for s in range(X.shape[0]):
            errs[s] = Y[s] - self._forward(X[s : s + 1])[2][0]
            self._step(X[s : s + 1], Y[s : s + 1], lr)
        return errs[:, 0] if (was_1d and self.n_outputs == 1) else errs

    def fit(self, X, y, epochs: int = 1, lr: float = 0.5, batch_size: int | None = 1,
            shuffle: bool = False, seed: int | np.random.Generator | None = None, callback=None) -> FuzzyCMAC:
        """Gradient learning for ``epochs`` passes (``batch_size=1``: online; ``None``: full-batch mean)."""
        lr = V.learning_rate("lr", lr)
        epochs = V.positive("epochs", epochs, integer=True, strict=False)
        X = self._inputs(X)
        Y, _ = V.as_targets(y, X.shape[0], self.n_outputs)
        n = X.shape[0]
        bs = n if batch_size is None else V.positive("batch_size", batch_size, integer=True)
        rng = np.random.default_rng(seed)
        for ep in range(epochs):
            order = rng.permutation(n) if shuffle else np.arange(n)
            for start in range(0, n, bs):
                idx = order[start : start + bs]
                self._step(X[idx], Y[idx], lr)
            if callback is not None:
                callback(ep, self)
        return self

    def __repr__(self) -> str:
        return f"FuzzyCMAC(n_mf={self.n_mf}, dims={self.dims}, n_outputs={self.n_outputs}, n_cells={self.n_cells})"
