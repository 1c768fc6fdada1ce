"""Chapter 3, §3.1–3.2: the CMAC as an associative memory (Figs 3.3, 3.4, the 12-hypercube example)
and the Δq / N_l trade-off. The notebook ``book/ch03_cmac_qlearning.ipynb`` calls these functions.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from thesis_lib import config, plotting
from thesis_lib.cmac import AlbusCMAC, rmse
from thesis_lib.experiments import register

#: The thesis's hypercube list (§3.2.1) in its printed order.
HYPERCUBES_12 = ["Aa", "Ab", "Ba", "Bb", "Cc", "Cd", "Dc", "Dd", "Ee", "Ef", "Fe", "Ff"]
#: Printed selection vector for (v1, v2) = (1, 1): 11 entries (one is missing).
PRINTED_VECTOR = [1, 0, 0, 0, 0, 0, 1, 1, 0, 0, 0]
#: Block letters of each CMAC layer (layer index = offset in quantisation steps). With 4 levels per
#: input and N_l = 3, naming the layer with offset 0 "A/B", offset 2 "C/D" and offset 1 "E/F" gives the
#: thesis's example: state (1, 1) activates Aa, Dd and Ee.
LAYER_LETTERS = {0: ("AB", "ab"), 2: ("CD", "cd"), 1: ("EF", "ef")}


def goodwin_cmac() -> AlbusCMAC:
    """Two inputs, 4 quantisation levels each (Δq = 1 on [0, 4]), N_l = 3 layers: 3 × 2 × 2 = 12 hypercubes."""
    return AlbusCMAC(quant_step=1.0, n_layers=3, low=0.0, high=4.0).initialize(n_features=2)


def hypercube_name(cmac: AlbusCMAC, cell_id: int) -> str:
    """Name ('Aa', 'Dd', ...) of a virtual cell of :func:`goodwin_cmac`."""
    layer = int(np.searchsorted(cmac.layer_offset_, cell_id, side="right") - 1)
    local = cell_id - cmac.layer_offset_[layer]
    t1, t2 = divmod(int(local), int(cmac.tiles_[layer, 1]))
    up, low = LAYER_LETTERS[layer]
    return up[t1] + low[t2]


def selection_vector(cmac: AlbusCMAC, state) -> tuple[list[str], np.ndarray]:
    """Active hypercube names and the 12-entry memory-element selection vector (thesis order)."""
    x = np.asarray(state, dtype=float).reshape(1, -1)
    names = [hypercube_name(cmac, int(i)) for i in cmac.active_cells(x)[0]]
    vec = np.array([1 if h in names else 0 for h in HYPERCUBES_12], dtype=int)
    return names, vec


def example_table(cmac: AlbusCMAC | None = None) -> pd.DataFrame:
    """Selection vectors of all 16 discrete states of the two-input example."""
    cmac = goodwin_cmac() if cmac is None else cmac
    rows = []
    for v1 in range(4):
        for v2 in range(4):
            names, vec = selection_vector(cmac, (v1, v2))
            rows.append({"(v1, v2)": f"({v1}, {v2})", "hypercubes": " ".join(sorted(names)),
                         "selection vector": "".join(map(str, vec)), "ones": int(vec.sum())})
    return pd.DataFrame(rows)


@register("fig3.3", kind="figure", chapter=3, title="Block division of a two-input CMAC (3 layers, 12 hypercubes)")
def fig3_3(seeds=None, state=(1, 1)) -> Figure:
    cmac = goodwin_cmac()
    active, _ = selection_vector(cmac, state)
    fig, axes = plotting.subplots(1, 3, figsize=(10.5, 3.7))
    colors = {0: "#dbe9f6", 2: "#f6e3db", 1: "#e2f0d9"}
    for ax, layer in zip(axes, (0, 2, 1), strict=True):
        up, low = LAYER_LETTERS[layer]
        edges = [np.array([t * 3 - layer for t in range(3)], dtype=float) for _ in range(2)]
        for t1 in range(2):
            for t2 in range(2):
                x0, x1 = max(edges[0][t1], 0), min(edges[0][t1] + 3, 4)
                y0, y1 = max(edges[1][t2], 0), min(edges[1][t2] + 3, 4)
                name = up[t1] + low[t2]
                on = name in active
                ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, facecolor="#ffd966" if on else colors[layer],
                                       edgecolor="k", lw=1.5 if on else 0.8))
                ax.text((x0 + x1) / 2, y0 + 0.75 * (y1 - y0), name, ha="center", va="center", fontsize=12,
                        weight="bold" if on else "normal")
        ax.plot(state[0] + 0.5, state[1] + 0.5, "r*", ms=14, label=f"state (v1, v2) = {tuple(state)}")
        ax.set_xticks(np.arange(5))
        ax.set_yticks(np.arange(5))
        ax.set(xlim=(0, 4), ylim=(0, 4), aspect="equal", xlabel="v1 (quantisation level)",
               ylabel="v2 (quantisation level)", title=f"layer offset {layer}Δq: blocks {up} × {low}")
        ax.grid(True, color="0.6", lw=0.4, ls=":")
    axes[0].legend(loc="upper right", fontsize=8)
    plotting.stamp(fig, extra="AlbusCMAC(Δq=1, N_l=3, [0,4]²)")
    return fig


@register("fig3.4", kind="figure", chapter=3, title="Mapping and signal propagation in a basic CMAC")
def fig3_4(seeds=None, state=(1, 1)) -> Figure:
    """Input → selected hypercubes (association vector) → weights → summed output, on a trained CMAC."""
    seed = 0 if seeds is None else list(seeds)[0]
    cmac = goodwin_cmac().set_params(epochs=50, lr=0.5, batch_size=1)
    rng = np.random.default_rng(seed)
    X = rng.uniform(0, 4, (200, 2))
    y = np.sin(X[:, 0]) + 0.5 * X[:, 1]
    cmac.fit(X, y)
    x = np.asarray(state, float).reshape(1, -1)
    names = [hypercube_name(cmac, i) for i in range(cmac.n_virtual_cells_)]
    order = [names.index(h) for h in HYPERCUBES_12]
    w = cmac.memory_.read(np.array(order))[:, 0]
    act, vec = selection_vector(cmac, state)
    out = float(cmac.predict(x)[0])
    fig, (ax0, ax1) = plotting.subplots(1, 2, figsize=(10, 3.8), width_ratios=[1, 2.2])
    ax0.imshow(vec.reshape(1, -1).T, cmap="Greys", vmin=0, vmax=1.5, aspect="auto")
    ax0.set_yticks(range(12), HYPERCUBES_12)
    ax0.set_xticks([0], [f"a(x), x = {tuple(state)}"])
    ax0.set(title="association vector (eq 3.1)")
    ax0.grid(False)
    bars = ax1.bar(range(12), w, color=["#ffd966" if v else "0.8" for v in vec], edgecolor="k")
    ax1.set_xticks(range(12), HYPERCUBES_12)
    ax1.set(xlabel="memory element (hypercube)", ylabel="weight w_j (-)",
            title=f"y = Σ a_j w_j = {' + '.join(f'{w[i]:.2f}' for i in np.flatnonzero(vec))} = {out:.3f}")
    ax1.axhline(0, color="k", lw=0.6)
    for b, v in zip(bars, vec, strict=True):
        if v:
            b.set_linewidth(2)
    plotting.stamp(fig, seeds=[seed], extra="trained on y = sin v1 + 0.5 v2, 200 samples, 50 LMS epochs")
    return fig


# ---------------------------------------------------------------------------------------------
# Δq and N_l: accuracy, memory, generalisation
# ---------------------------------------------------------------------------------------------
def target(x: np.ndarray) -> np.ndarray:
    """Test function for the trade-off study: sin x + 0.3 sin 5x on [0, 2π] (slow and fast parts)."""
    x = np.asarray(x, dtype=float).reshape(-1)
    return np.sin(x) + 0.3 * np.sin(5 * x)


def fit_once(quant_step: float, n_layers: int, beta: float = 0.5, epochs: int = 20, n_train: int = 60,
             seed: int = 0):
    """Train one 1-D CMAC (online LMS) on ``n_train`` random samples; return model, data and errors."""
    rng = np.random.default_rng(seed)
    X = rng.uniform(0, 2 * np.pi, n_train)
    y = target(X)
    m = AlbusCMAC(quant_step=quant_step, n_layers=n_layers, low=0.0, high=2 * np.pi, lr=beta, epochs=epochs,
                  batch_size=1).fit(X, y)
    xt = np.linspace(0, 2 * np.pi, 1000)
    stats = {"train RMSE": rmse(y, m.predict(X)), "test RMSE": rmse(target(xt), m.predict(xt)),
             "cells allocated": m.n_virtual_cells_, "cells touched": m.n_touched_,
             "generalisation width S_c": float(m.generalization_width[0])}
    return m, X, y, stats


def explorer_figure(quant_step: float = 0.05, n_layers: int = 8, beta: float = 0.5, epochs: int = 20,
                    seed: int = 0) -> Figure:
    """One panel for the interactive explorer: target, samples, CMAC output and the error numbers."""
    m, X, y, s = fit_once(quant_step, n_layers, beta, epochs, seed=seed)
    xt = np.linspace(0, 2 * np.pi, 1000)
    fig, ax = plotting.subplots(figsize=(7, 3.4))
    ax.plot(xt, target(xt), color="0.3", label="target sin x + 0.3 sin 5x")
    ax.plot(xt, m.predict(xt), color=plotting.MODEL_COLORS["CMAC"], label="CMAC")
    ax.plot(X, y, "k.", ms=4, label="60 training samples")
    ax.set(xlabel="x (rad)", ylabel="y (-)",
           title=(f"Δq={quant_step:g}, N_l={n_layers}, β={beta:g}, {epochs} epochs: test RMSE {s['test RMSE']:.3f}, "
                  f"touched {s['cells touched']}/{s['cells allocated']} cells"))
    ax.title.set_fontsize(9)
    ax.legend(fontsize=8)
    plotting.stamp(fig, seeds=[seed])
    return fig


def tradeoff_sweep(quant_steps: Sequence[float], layers: Sequence[int], seeds: Sequence[int],
                   beta: float = 0.5, epochs: int = 20) -> pd.DataFrame:
    recs = []
    for q in quant_steps:
        for nl in layers:
            for s in seeds:
                _, _, _, st = fit_once(q, nl, beta, epochs, seed=s)
                recs.append({"Δq": q, "N_l": nl, "seed": s, **st})
    return pd.DataFrame(recs)


@register("fig3.x_tradeoff", kind="figure", chapter=3, title="How Δq and N_l trade accuracy, memory and generalisation")
def fig3_x_tradeoff(seeds=None, sweep: pd.DataFrame | None = None) -> Figure:
    seeds = config.seeds(quick=2, full=5) if seeds is None else list(seeds)
    if sweep is None:
        sweep = tradeoff_sweep(QUANT_STEPS, LAYERS, seeds)
    med = sweep.groupby(["Δq", "N_l"]).median(numeric_only=True).reset_index()
    fig, axes = plotting.subplots(1, 3, figsize=(12, 3.6))
    cmap = plotting.plt.get_cmap("viridis")
    layers = sorted(med.N_l.unique())
    for i, nl in enumerate(layers):
        sub = med[med.N_l == nl]
        c = cmap(i / max(1, len(layers) - 1))
        axes[0].plot(sub["Δq"], sub["test RMSE"], "-o", ms=3, color=c, label=f"N_l = {nl}")
        axes[1].plot(sub["Δq"], sub["cells allocated"], "-o", ms=3, color=c)
        axes[2].plot(sub["generalisation width S_c"], sub["test RMSE"], "o", ms=4, color=c)
    axes[0].set(xscale="log", yscale="log", xlabel="quantisation step Δq (rad)", ylabel="test RMSE (-)",
                title="accuracy")
    axes[1].set(xscale="log", yscale="log", xlabel="quantisation step Δq (rad)", ylabel="cells allocated",
                title="memory (1-D)")
    axes[2].set(xscale="log", yscale="log", xlabel="generalisation width S_c = Δq·N_l (rad)",
                ylabel="test RMSE (-)", title="generalisation from 60 samples")
    axes[0].legend(fontsize=8)
    plotting.stamp(fig, seeds=seeds, extra="median over seeds; β=0.5, 20 LMS epochs")
    return fig


QUANT_STEPS = [0.005, 0.01, 0.02, 0.05, 0.1, 0.2]
LAYERS = [1, 4, 16, 48]
