"""CMAC, fuzzy CMAC and HCFCMAC (thesis chapters 3 and 4, §4.1–4.5).

API summary (stable; the arm controller and the biped build on it)
------------------------------------------------------------------
All models share this shape of API::

    model.fit(X, y, epochs=..., lr=..., batch_size=None | 1 | b, callback=None)  -> self
    model.partial_fit(x, y, lr=...)       # online learning, one sample (or rows, sequentially) -> errors
    model.predict(X)                      # (n,) for one output, (n, k) for k outputs
    model.n_cells, model.n_touched        # allocated cells, cells ever updated

* ``X``: shape ``(n, dims)``; a 1-D array is ``n`` samples when ``dims == 1`` and one sample otherwise.
* ``y``: shape ``(n,)`` or ``(n, k)`` (multi-output).
* Inputs outside ``[low, high]`` raise ``ValueError`` unless the model was built with ``clip=True``.
* Bad parameters (non-positive learning rate, low >= high, M̂ < 2, φ outside [0, 1], wrong shapes) raise
  ``ValueError``/``TypeError`` naming the parameter.

``AlbusCMAC(quant_step, n_layers, low, high, dims=None, n_outputs=1, memory="dense"|"hashed"|"sparse",
table_size=None, clip=False, seed=0)``
    Eqs 3.1–3.3. N_l diagonally offset layers of hypercubes of side S_c = Δq·N_l; exactly N_l active
    cells per input (``active_cells(X)`` -> ``(n, N_l)`` virtual ids). ``fit`` with ``batch_size=None``
    is the vectorised epoch-averaged rule, ``batch_size=1`` is per-sample LMS (eq 3.2, Δw = βe/N_l).
    ``memory="sparse"`` allocates only touched cells (``n_cells`` == touched rows), ``"hashed"`` uses a
    fixed table and reports ``collisions``. ``quantize(X)``, ``association_vector(x)``,
    ``generalization_width``.

``memory_size(quant_step, n_layers, low, high, dims=1)`` / ``cell_geometry(...)``
    Eqs 4.32–4.34 with N_c0 = round((high-low)/S_c), N_c = N_c0^d + (N_c0+1)^d (N_l-1):
    ``memory_size(0.0148, 15, 0, 2*np.pi, 1) == 434`` and ``memory_size(0.00247, 41, 0, 1, 2) == 4940``.

``FuzzyCMAC(n_mf, low, high, dims=None, n_outputs=1, width=1.0, lr_rf=0.0, clip=False)``
    Eqs 4.4–4.7: a grid of ``n_mf`` Gaussian receptive fields per input (cells = product grid),
    α_j = Π_i exp(-((x_i - m_ij)/σ_ij)²), TSK consequents, y = Σ α_j (a_0j + Σ_i a_ij x_i) / Σ α_j.
    Gradient learning of consequents (rate ``lr``) and of centres/widths (rate ``lr_rf``).
    ``gradients(x, y)`` returns the analytic gradients (checked against finite differences in tests).

``HCFCMAC(n_clusters, low, high, dims=None, n_outputs=1, phi=0.5, neighbourhood=0.2, width=1.0,
lr_rf=0.0, memory="dense"|"sparse", clip=False, init_bins=None)``
    Eqs 4.8–4.31. ``fit_quantisation(X, y)`` runs the per-dimension hierarchical clustering (initial
    clusters = distinct input values, V = mean output (4.10), R = midpoint (corrected 4.11), cost 4.12
    with φ1 = phi, φ2 = 1 - phi on normalised ΔV and ΔR, merge the cheapest adjacent pair until
    M̂ = n_clusters remain (4.14), heap with lazy invalidation). ``centroids[j]`` are the memory axes
    (decision function 4.15); ``quantize(X)`` gives the winner cell per dimension (4.16).
    Output model (one coherent choice, see the ch04 notebook): cells on the centroid grid, each with
    w^m (k values), w^σ > 0, a Gaussian receptive field (centre m_j, width σ_j); only cells whose
    centroids fall in the neighbourhood box x ± 0.5·N·D (eqs 4.29–4.30; the winner is always included)
    are active, and y = Σ_A α_j w^σ_j w^m_j / Σ_A α_j w^σ_j -- the model for which rules 4.20–4.25 are
    the gradients. With flat fields and w^σ = 1 it is the neighbourhood mean 4.31, and with only the
    winner active it is the lookup table 4.26–4.28. ``fit(X, y, ...)`` builds the quantisation if needed
    and then learns; ``partial_fit(x, y)`` learns online once the quantisation exists (the arm use
    case); ``memory="sparse"`` stores only touched cells. ``gradients(x, y)`` -> (active ids, ∂E/∂row)
    with rows laid out as ``layout`` = {"w_m", "w_sigma", "centre", "width"} slices.
    ``active(X)`` -> (ids, mask) of the neighbourhood; ``activation_weights(X)`` -> (ids, q) with
    q = α w^σ / Σ α w^σ (one w^m step contracts the error iff lr < 2/Σq²).
    ``HCFCMAC.uniform(n_clusters, low, high, ...)`` / ``set_centroids(list)``: fixed (e.g. uniform) axes,
    no clustering. ``init_bins=B`` pre-groups each input into B equal-width bins before clustering
    (eq 4.9 makes one initial cluster per distinct value, which degenerates for continuous random
    multi-dimensional inputs -- use init_bins ≈ 2·M̂ there, or build the axes from gridded data).
    ``cluster_1d(x, y, n_clusters, phi, low, high, init_bins=None)`` is the bare clustering routine
    (returns a ``Clustering1D`` with centroids, values, boundaries and the merge history).

Notes for online use (arm / biped): build the model, call ``fit_quantisation`` (HCFCMAC) on an initial
batch, then stream ``partial_fit(x, y, lr)``; use ``memory="sparse"`` for large virtual tables and
``clip=True`` if the state can leave the declared domain. For many batch epochs on one fixed set of
inputs with targets that change between epochs (the arm controller), ``HCFCMAC.trainer(X)`` returns a
``FixedSetTrainer`` that computes the active cells once (``.epoch(y, lr)``, ``.predict()``). ``AlbusCMAC.active_cells`` / ``n_touched`` and
``HCFCMAC.n_touched`` give the occupancy needed for Table 4.3-style "trained cells" counts.

Metrics (``thesis_lib.cmac.metrics``): ``tae`` (4.39), ``rmse`` (4.40), ``relative_rms_error`` (4.37;
``e_square`` is an alias -- it is a relative RMS error, not a mean squared error).

Memories (``thesis_lib.cmac.memory``): ``DenseMemory``, ``HashedMemory``, ``SparseMemory``.
"""

from .albus import AlbusCMAC, CellGeometry, cell_geometry, memory_size
from .fuzzy import FuzzyCMAC
from .hcfcmac import HCFCMAC, Clustering1D, FixedSetTrainer, cluster_1d
from .metrics import e_square, relative_rms_error, rmse, tae

__all__ = [
    "AlbusCMAC",
    "CellGeometry",
    "Clustering1D",
    "FuzzyCMAC",
    "HCFCMAC",
    "FixedSetTrainer",
    "cell_geometry",
    "cluster_1d",
    "e_square",
    "memory_size",
    "relative_rms_error",
    "rmse",
    "tae",
]
