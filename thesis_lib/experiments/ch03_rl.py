"""Chapter 3, §3.3: the Q-learning transition rule (eq 3.4) and Watkins's Q(λ) (Fig 3.5).

The notebook ``book/ch03_q_lambda.ipynb`` calls these functions.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from thesis_lib import config, plotting
from thesis_lib.experiments import register
from thesis_lib.rl.grid import GridWorld, load_fig5_4
from thesis_lib.rl.qlearning import watkins_q_lambda

CHAIN = "xxxxxxx\nxI...Gx\nxxxxxxx"  # 5 free cells in a row, goal at the right end


def chain_world() -> GridWorld:
    """A 1 × 5 corridor (start at the left, goal at the right), reward −1 per move, 0 on arrival."""
    return GridWorld.from_text(CHAIN, reward="shortest")


def transition_rule_iterations(g: GridWorld, gamma: float = 0.9, n_iter: int = 30) -> tuple[np.ndarray, list[float]]:
    """Apply eq 3.4, ``Q(s, a) ← R(s, a) + γ max_b Q(s′, b)`` (terminal: no bootstrap), to every pair at once.

    Returns the final table and the max-norm change per sweep over the free cells (wall cells are never
    visited and are left out of the change).
    """
    if not 0 <= gamma < 1:
        raise ValueError(f"gamma must lie in [0, 1) for the iteration to contract, got {gamma}")
    Q = np.zeros((g.n_states, 4))
    free = ~g.wall.ravel()
    changes = []
    for _ in range(n_iter):
        V = np.where(g.done_table, 0.0, Q.max(axis=1)[g.next_state])
        new = g.reward_table + gamma * V
        changes.append(float(np.abs(new - Q)[free].max()))
        Q = new
    return Q, changes


def chain_table(Q: np.ndarray, g: GridWorld, gamma: float = 0.9) -> pd.DataFrame:
    """Q of the free cells of the chain, beside the closed form of moving right: −(1 − γ^{k−1})/(1 − γ)."""
    rows = []
    gx = g.goal_xy[0]
    for x, y in g.free_cells:
        if (x, y) == g.goal_xy:
            continue
        s = g.index(x, y)
        k = gx - x  # moves to the goal
        rows.append({"cell x": x, "moves to G": k, "Q(s, right)": Q[s, 2], "Q(s, left)": Q[s, 3],
                     "closed form (right)": -(1 - gamma ** (k - 1)) / (1 - gamma)})
    return pd.DataFrame(rows)


def q_lambda_runs(seeds: Sequence[int] | None = None, lams: Sequence[float] = (0.0, 0.8), n_episodes: int | None = None,
                  alpha: float = 0.5, gamma: float = 0.9, epsilon: float = 0.1) -> pd.DataFrame:
    """Watkins's Q(λ) on the Fig 5.4 grid for several λ and seeds: per episode, length and greedy-path optimality."""
    seeds = config.seeds(quick=4, full=12) if seeds is None else list(seeds)
    n_episodes = config.pick(quick=80, full=200) if n_episodes is None else int(n_episodes)
    g = load_fig5_4(reward="eq5.11_additive")
    L_star = g.shortest_path_length()
    rows = []
    for lam in lams:
        for seed in seeds:
            opt = np.zeros(n_episodes, dtype=bool)

            def rec(e, Q, opt=opt):
                p = g.greedy_path(Q)
                opt[e] = p[-1] == g.goal_xy and len(p) - 1 == L_star

            _, R, L = watkins_q_lambda(g, n_episodes=n_episodes, lam=lam, gamma=gamma, alpha=alpha,
                                       epsilon=epsilon, seed=seed, on_episode=rec)
            bad = np.flatnonzero(~opt)
            conv = (bad[-1] + 2) if bad.size else 1
            for e in range(n_episodes):
                rows.append({"λ": lam, "seed": seed, "episode": e + 1, "moves": int(L[e]), "return": float(R[e]),
                             "greedy optimal": bool(opt[e]), "converged at": int(conv)})
    return pd.DataFrame(rows)


@register("fig3.x_q_lambda", kind="figure", chapter=3, title="Watkins's Q(λ) vs one-step Q-learning on the Fig 5.4 grid")
def fig3_x_q_lambda(seeds=None, runs: pd.DataFrame | None = None) -> Figure:
    runs = q_lambda_runs(seeds) if runs is None else runs
    fig, axes = plotting.subplots(1, 2, figsize=(10, 3.5))
    for lam, sub in runs.groupby("λ"):
        m = sub.groupby("episode")["moves"].median()
        axes[0].plot(m.index, m.values, label=f"λ = {lam:g}")
        f = sub.groupby("episode")["greedy optimal"].mean()
        axes[1].plot(f.index, 100 * f.values, label=f"λ = {lam:g}")
    axes[0].set_yscale("log")
    axes[0].set_xlabel("episode")
    axes[0].set_ylabel("moves in the episode (median over seeds)")
    axes[1].set_xlabel("episode")
    axes[1].set_ylabel("seeds with an optimal greedy path (%)")
    axes[0].legend()
    return plotting.stamp(fig, seeds=sorted(runs["seed"].unique().tolist()))
