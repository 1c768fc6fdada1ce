"""Chapter 5: Q-learning path planning (§5.3) and SOFQL footstep planning over a moving obstacle (§5.6–5.8).

The notebook ``book/ch05_footstep_planning.ipynb`` calls these functions; the registered ones are also
reachable from ``python -m thesis_lib reproduce``. Heavy computations are cached per process, keyed by
their arguments, so the notebook and a figure it draws share one run.

Parameter choices where the thesis is silent (all listed in ``data/errata/ch05.yaml``):

* grid (§5.3): γ = 0.9, β = 0.1, P = 0.9 (probability of the greedy action), Q₀ = 0, crash = stay,
  reward = eq 5.11 with the crash penalty added to the distance term (the literal reading makes crashing
  optimal, see :mod:`thesis_lib.rl.grid`).
* step-over (§5.7–5.8): 11 MFs for d_o on [0, d0] and 6 for v_o on [0, v_max] (66 rules), γ = 0.8,
  β = 0.1, ε = P_ε = 0.1 (probability of a *random* local action), SOFQL density 0.05, d0 = 2.0 m,
  training speeds U(0, 0.3) m/s, 5 step lengths 0.1…0.5 m, T = 1 s.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from functools import lru_cache
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from thesis_lib import config, plotting
from thesis_lib.experiments import register
from thesis_lib.rl.fuzzy_sets import TriangularPartition
from thesis_lib.rl.grid import GridWorld, load_fig5_4
from thesis_lib.rl.planner import FootstepPlanner, evaluate, rollout
from thesis_lib.rl.qlearning import GridBatchResult, convergence_episode, run_grid_batch
from thesis_lib.rl.stepover import (
    ConstantVelocity,
    RandomStepVelocity,
    StepOverConfig,
    max_solvable_speed,
    solvable,
)

GRID_PARAMS: dict[str, float] = {"gamma": 0.9, "beta": 0.1, "P": 0.9}
GRID_REWARD = "eq5.11_additive"
METHODS = ("pseudo_stochastic", "pseudo_exhaustive")
METHOD_LABEL = {"pseudo_stochastic": "pseudo-stochastic", "pseudo_exhaustive": "pseudo-exhaustive"}

SOFQL_PARAMS: dict[str, Any] = {"gamma": 0.8, "beta": 0.1, "epsilon": 0.1, "n_d": 11, "n_v": 6, "density": 0.05}
#: §5.8a task: constant speed per episode, uniform in (0, 0.3) m/s, flat obstacle of 0.2 m, T = 1 s.
CFG_5_12 = StepOverConfig(mode="length", d0=2.0, obstacle_length=0.2, velocity=ConstantVelocity(0.0, 0.3))
#: §5.8c task: speed 0.12 m/s + U[0, 0.35] redrawn every step, obstacle 0.13 m.
CFG_5_14 = CFG_5_12.with_(obstacle_length=0.13, velocity=RandomStepVelocity(0.12, 0.35))
#: §5.8D tables: (L, T) pairs from [0.15…0.55] m × [0.1…0.5] s plus the step height; the obstacle height
#: (not given in ch5) is assumed to be 0.1 m, between the initial height 0.06 m and the largest 0.175 m.
CFG_TAB_5_1 = StepOverConfig(mode="length_time_height", d0=2.0, obstacle_length=0.13, obstacle_height=0.1,
                             velocity=RandomStepVelocity(0.12, 0.35), length_range=(0.15, 0.55),
                             time_range=(0.1, 0.5))
CFG_TAB_5_2 = CFG_TAB_5_1.with_(d0=1.0, velocity=ConstantVelocity(0.0, 0.3))
TAB_5_2_SPEED = 0.15  # m/s, the constant speed of the Table 5.2 example (not given by the thesis)
TEST_SEED = 20240
SUCCESS_THRESHOLD = 0.8


def _seeds(seeds: Sequence[int] | None, quick: int, full: int) -> tuple[int, ...]:
    return tuple(config.seeds(quick=quick, full=full) if seeds is None else list(seeds))


def test_velocities(n: int = 1000, low: float = 0.0, high: float = 0.3) -> np.ndarray:
    """The §5.8a test set: ``n`` speeds uniform in (low, high) m/s (fixed seed, shared by every run)."""
    return np.random.default_rng(TEST_SEED).uniform(low, high, n)


# ============================================================================ grid world (§5.3)

def grid(reward: str = GRID_REWARD, **kwargs: Any) -> GridWorld:
    return load_fig5_4(reward=reward, **kwargs)


@lru_cache(maxsize=8)
def _grid_runs(seeds: tuple[int, ...], n_episodes: int, max_steps: int, beta: float, P: float,
               gamma: float) -> dict[str, GridBatchResult]:
    g = grid()
    out = {}
    for k, m in enumerate(METHODS):
        out[m] = run_grid_batch(g, n_agents=len(seeds), n_episodes=n_episodes, max_steps=max_steps, exploration=m,
                                P=P, gamma=gamma, beta=beta, seed=np.random.default_rng([k, *seeds]),
                                track_greedy=True)
    return out


def grid_runs(seeds: Sequence[int] | None = None, n_episodes: int | None = None, max_steps: int = 1000,
              **params: float) -> dict[str, GridBatchResult]:
    """Both exploration methods on the Fig 5.4 map, one lockstep batch of agents per method (cached)."""
    seeds = _seeds(seeds, quick=20, full=30)
    n_episodes = config.pick(quick=600, full=3000) if n_episodes is None else int(n_episodes)
    p = {**GRID_PARAMS, **params}
    return _grid_runs(seeds, n_episodes, max_steps, float(p["beta"]), float(p["P"]), float(p["gamma"]))


def convergence_table(runs: dict[str, GridBatchResult], window: int = 50, tol: float = 0.1) -> pd.DataFrame:
    """Per method: policy-convergence episode (greedy path optimal from then on) and the reward-based one."""
    rows = []
    for m, res in runs.items():
        pol = res.policy_convergence_episode()
        rew = convergence_episode(res.returns, window=window, tol=tol, tail=min(500, res.returns.shape[1]))
        rows.append({"method": METHOD_LABEL[m], "seeds": len(pol),
                     "policy conv. mean": pol.mean(), "policy conv. std": pol.std(ddof=1),
                     "policy conv. median": np.median(pol),
                     f"reward conv. (W={window}, ±{tol:.0%}) mean": rew.mean(),
                     f"reward conv. (W={window}, ±{tol:.0%}) median": np.median(rew),
                     "greedy path optimal at end": float(res.greedy_optimal[:, -1].mean())})
    return pd.DataFrame(rows)


def _draw_map(ax, g: GridWorld) -> None:
    for x, y in [(x, y) for y in range(1, g.H + 1) for x in range(1, g.W + 1)]:
        if g._blocked(x, y):
            ax.plot(x, y, "x", color="tab:red", ms=9, mew=2)
    ax.text(*g.start_xy, "I", ha="center", va="center", fontsize=12, weight="bold")
    ax.text(*g.goal_xy, "G", ha="center", va="center", fontsize=12, weight="bold", color="tab:green")
    ax.set_xticks(range(1, g.W + 1))
    ax.set_yticks(range(1, g.H + 1))
    ax.set_xlim(0.4, g.W + 0.6)
    ax.set_ylim(0.4, g.H + 0.6)
    ax.set_aspect("equal")
    ax.set_xlabel("x (cell)")
    ax.set_ylabel("y (cell)")


@register("fig5.4", kind="figure", chapter=5, title="Fig 5.4 grid map (obstacles, start I, goal G)")
def fig5_4(seeds=None) -> Figure:
    g = grid()
    fig, ax = plotting.subplots(figsize=(4.6, 4.6))
    _draw_map(ax, g)
    path = g.shortest_paths()[0]
    ax.plot(*zip(*path), ":", color="0.5", lw=1, label=f"one BFS shortest path ({len(path) - 1} moves)")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.15))
    ax.set_title("Fig 5.4: map (x = obstacle)")
    return plotting.stamp(fig)


@register("fig5.5", kind="figure", chapter=5, title="Greedy paths learned with pseudo-stochastic (a) and pseudo-exhaustive (b) exploration")
def fig5_5(seeds=None, runs: dict[str, GridBatchResult] | None = None) -> Figure:
    runs = grid_runs(seeds) if runs is None else runs
    g = grid()
    fig, axes = plotting.subplots(1, 2, figsize=(9, 4.6))
    L_star = g.shortest_path_length()
    for ax, (panel, m) in zip(axes, zip("ab", METHODS)):
        res = runs[m]
        _draw_map(ax, g)
        path = g.greedy_path(res.Q[0])
        ax.plot(*zip(*path), "o-", color="tab:green", ms=5, lw=1.2)
        n_opt = int(sum(len(g.greedy_path(q)) - 1 == L_star and g.greedy_path(q)[-1] == g.goal_xy for q in res.Q))
        ax.set_title(f"({panel}) {METHOD_LABEL[m]}: seed 0 path = {len(path) - 1} moves\n"
                     f"{n_opt}/{len(res.Q)} seeds optimal (BFS = {L_star})", fontsize=9)
    return plotting.stamp(fig, seeds=list(range(len(runs[METHODS[0]].Q))))


@register("fig5.6", kind="figure", chapter=5, title="Sum of rewards per episode, pseudo-stochastic (a) and pseudo-exhaustive (b)")
def fig5_6(seeds=None, runs: dict[str, GridBatchResult] | None = None) -> Figure:
    runs = grid_runs(seeds) if runs is None else runs
    fig, axes = plotting.subplots(1, 2, figsize=(10, 3.8), sharey=True)
    for ax, (panel, m) in zip(axes, zip("ab", METHODS)):
        R = runs[m].returns
        e = np.arange(1, R.shape[1] + 1)
        ax.plot(e, R[0], lw=0.5, color="0.6", label="seed 0")
        ax.plot(e, np.median(R, axis=0), lw=1.2, color="tab:blue", label=f"median of {R.shape[0]} seeds")
        pol = runs[m].policy_convergence_episode()
        ax.axvline(np.mean(pol), color="tab:red", ls="--", lw=1, label=f"policy converged (mean {np.mean(pol):.0f})")
        ax.set_xscale("log")
        ax.set_xlabel("episode")
        ax.set_title(f"({panel}) {METHOD_LABEL[m]}")
        ax.legend(loc="lower right")
    axes[0].set_ylabel("sum of rewards in the episode (–)")
    axes[0].set_yscale("symlog", linthresh=100)
    return plotting.stamp(fig, seeds=list(range(runs[METHODS[0]].returns.shape[0])))


# ============================================================================ membership functions

def stepover_partitions(cfg: StepOverConfig = CFG_5_12, n_d: int = 11, n_v: int = 6) -> tuple[TriangularPartition, TriangularPartition]:
    return (TriangularPartition.uniform(0.0, cfg.d0, n_d, name="d_o"),
            TriangularPartition.uniform(0.0, cfg.velocity.vmax, n_v, name="v_o"))


def _plot_partition(ax, p: TriangularPartition, xlabel: str) -> None:
    x = np.linspace(p.low - 0.05 * (p.high - p.low), p.high + 0.05 * (p.high - p.low), 600)
    mu = p.memberships(x)
    for k in range(p.n):
        ax.plot(x, mu[:, k], lw=1.2)
    ax.plot(x, mu.sum(axis=1), "k:", lw=1, label="sum")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("membership μ (–)")
    ax.set_ylim(-0.05, 1.1)
    ax.legend(loc="lower right")


@register("fig5.10", kind="figure", chapter=5, title="Membership functions of obstacle velocity (a) and distance (b)")
def fig5_10(seeds=None) -> Figure:
    pd_, pv = stepover_partitions()
    fig, axes = plotting.subplots(1, 2, figsize=(10, 3.2))
    _plot_partition(axes[0], pv, "obstacle velocity $v_o$ (m/s)")
    axes[0].set_title(f"(a) {pv.n} MFs for $v_o$")
    _plot_partition(axes[1], pd_, "distance to obstacle $d_o$ (m)")
    axes[1].set_title(f"(b) {pd_.n} MFs for $d_o$ ({pd_.n} × {pv.n} = {pd_.n * pv.n} rules)")
    return plotting.stamp(fig)


@register("fig5.11", kind="figure", chapter=5, title="Membership functions of the step length (input of the step-height learner)")
def fig5_11(seeds=None) -> Figure:
    p = TriangularPartition.uniform(*CFG_TAB_5_1.length_range, 11, name="L_s")
    fig, ax = plotting.subplots(figsize=(6, 3.2))
    _plot_partition(ax, p, "step length $L_s$ (m)")
    ax.set_title("11 triangular MFs of the step length (§5.7.3)")
    return plotting.stamp(fig)


# ============================================================================ step-over learning

@lru_cache(maxsize=32)
def _learning_run(cfg: StepOverConfig, learner: str, seed: int, checkpoints: tuple[int, ...],
                  epsilon: float, keep: tuple[int, ...]) -> dict[str, Any]:
    params = {**SOFQL_PARAMS, "epsilon": epsilon}
    planner = FootstepPlanner(cfg, learner=learner, seed=seed, **params)
    vs = test_velocities() if isinstance(cfg.velocity, ConstantVelocity) else None
    done, wall = 0, 0.0
    rows, kept = [], {}
    for c in checkpoints:
        t0 = time.perf_counter()
        planner.train(c - done)
        wall += time.perf_counter() - t0
        done = c
        ev = evaluate(planner, vs, n=1000, seed=TEST_SEED)
        rows.append({"learner": learner, "seed": seed, "episodes": c, "success rate": ev.success_rate,
                     "train wall time (s)": wall})
        if c in keep:
            kept[c] = ev
    return {"curve": pd.DataFrame(rows), "planner": planner, "evals": kept}


def learning_runs(cfg: StepOverConfig = CFG_5_12, learner: str = "sofql", seeds: Sequence[int] | None = None,
                  checkpoints: Sequence[int] | None = None, epsilon: float = 0.1,
                  keep: Sequence[int] = ()) -> list[dict[str, Any]]:
    """Train one planner per seed, evaluating the greedy policy on the test set at each checkpoint (cached)."""
    seeds = _seeds(seeds, quick=2, full=5)
    if checkpoints is None:
        checkpoints = default_checkpoints()
    return [_learning_run(cfg, learner, int(s), tuple(int(c) for c in checkpoints), float(epsilon),
                          tuple(int(k) for k in keep)) for s in seeds]


def default_checkpoints() -> tuple[int, ...]:
    last = config.pick(quick=200, full=600)
    step = config.pick(quick=25, full=25)
    return tuple(range(step, last + 1, step))


def panel_episodes() -> tuple[int, ...]:
    """Training lengths of the four panels of Fig 5.12 (not given by the thesis)."""
    return config.pick(quick=(25, 50, 100, 200), full=(50, 100, 200, 600))


def curves(runs: list[dict[str, Any]]) -> pd.DataFrame:
    return pd.concat([r["curve"] for r in runs], ignore_index=True)


def episodes_to_threshold(curve: pd.DataFrame, threshold: float = SUCCESS_THRESHOLD) -> pd.DataFrame:
    """Per learner and seed: first checkpoint whose success rate ≥ threshold, and the training time to it."""
    rows = []
    for (lrn, seed), sub in curve.groupby(["learner", "seed"]):
        hit = sub[sub["success rate"] >= threshold]
        rows.append({"learner": lrn, "seed": seed,
                     "episodes to threshold": float(hit["episodes"].iloc[0]) if len(hit) else np.nan,
                     "wall time to threshold (s)": float(hit["train wall time (s)"].iloc[0]) if len(hit) else np.nan,
                     "final success rate": float(sub["success rate"].iloc[-1])})
    return pd.DataFrame(rows)


def _success_vs_velocity(ax, evals, label: str, bins: int = 15) -> float:
    edges = np.linspace(0, 0.3, bins + 1)
    rates = []
    for ev in evals:
        idx = np.clip(np.digitize(ev.velocity, edges) - 1, 0, bins - 1)
        rates.append([ev.success[idx == b].mean() if np.any(idx == b) else np.nan for b in range(bins)])
    rates = np.array(rates)
    mid = 0.5 * (edges[:-1] + edges[1:])
    ax.bar(mid, np.nanmean(rates, axis=0), width=edges[1] - edges[0], color="tab:blue", alpha=0.6,
           yerr=np.nanstd(rates, axis=0) if len(evals) > 1 else None, error_kw={"lw": 0.8})
    ev0 = evals[0]
    ax.plot(ev0.velocity, ev0.success + np.random.default_rng(0).uniform(-0.03, 0.03, ev0.velocity.size), ".",
            ms=1.5, color="k", alpha=0.35)
    rate = float(np.mean([ev.success_rate for ev in evals]))
    ax.set_title(f"{label}: success {100 * rate:.1f} %", fontsize=9)
    ax.set_xlabel("obstacle velocity $v_o$ (m/s)")
    ax.set_ylim(-0.08, 1.1)
    return rate


@register("fig5.12", kind="figure", chapter=5, title="Success rate according to the number of training episodes")
def fig5_12(seeds=None, runs: list[dict[str, Any]] | None = None) -> Figure:
    panels = panel_episodes()
    runs = learning_runs(CFG_5_12, "sofql", seeds, keep=panels) if runs is None else runs
    cur = curves(runs)
    fig, axes = plotting.subplots(1, 5, figsize=(15, 3.2), gridspec_kw={"width_ratios": [1.4, 1, 1, 1, 1]})
    g = cur.groupby("episodes")["success rate"]
    m, s = g.mean(), g.std(ddof=1).fillna(0)
    axes[0].plot(m.index, 100 * m, "-o", ms=3, color=plotting.MODEL_COLORS["SOFQL"])
    axes[0].fill_between(m.index, 100 * (m - s), 100 * (m + s), alpha=0.2, color=plotting.MODEL_COLORS["SOFQL"])
    for p in panels:
        axes[0].axvline(p, color="0.7", lw=0.8, ls=":")
    axes[0].set_xlabel("training episodes")
    axes[0].set_ylabel("success rate (%)")
    axes[0].set_title(f"success on 1000 test speeds (mean ± s.d., {len(runs)} seeds)", fontsize=9)
    for ax, (panel, p) in zip(axes[1:], zip("abcd", panels)):
        _success_vs_velocity(ax, [r["evals"][p] for r in runs], f"({panel}) {p} episodes")
    axes[1].set_ylabel("success (1) / crash (0)")
    return plotting.stamp(fig, seeds=[int(r["curve"]["seed"].iloc[0]) for r in runs])


def size_runs(sizes: Sequence[float] = (0.15, 0.35), seeds: Sequence[int] | None = None) -> dict[float, list[dict[str, Any]]]:
    last = default_checkpoints()[-1]
    return {float(L): learning_runs(CFG_5_12.with_(obstacle_length=float(L)), "sofql", seeds,
                                    checkpoints=(last,), keep=(last,)) for L in sizes}


@register("fig5.13", kind="figure", chapter=5, title="Success rate according to the size of the obstacle (0.15 m and 0.35 m)")
def fig5_13(seeds=None, runs: dict[float, list[dict[str, Any]]] | None = None) -> Figure:
    runs = size_runs(seeds=seeds) if runs is None else runs
    fig, axes = plotting.subplots(1, len(runs), figsize=(4.2 * len(runs), 3.2), sharey=True)
    axes = np.atleast_1d(axes)
    for ax, (panel, (L, rr)) in zip(axes, zip("abcdef", runs.items())):
        last = max(rr[0]["evals"])
        _success_vs_velocity(ax, [r["evals"][last] for r in rr], f"({panel}) obstacle {L:.2f} m, {last} episodes")
    axes[0].set_ylabel("success (1) / crash (0)")
    return plotting.stamp(fig, seeds=[int(r["curve"]["seed"].iloc[0]) for r in next(iter(runs.values()))])


def random_runs(seeds: Sequence[int] | None = None) -> list[dict[str, Any]]:
    n = config.pick(quick=300, full=1000)
    return learning_runs(CFG_5_14, "sofql", seeds, checkpoints=(n,), keep=(n,))


def draw_footsteps(ax, steps: list[dict[str, Any]], cfg: StepOverConfig, title: str = "") -> None:
    """Foot positions (alternating colours) and the obstacle at each double-support instant, time upward."""
    x_obs0 = cfg.d0
    ax.add_patch(Rectangle((x_obs0, -0.03), cfg.obstacle_length, 0.06, color="k"))
    ax.plot([0.0], [0.0], "o", color="tab:blue", ms=6)
    ax.plot([0.0], [0.0], "o", color="tab:red", ms=3)
    for k, st in enumerate(steps):
        t = st["t"]
        ax.add_patch(Rectangle((st["x_obs"], t - 0.03), cfg.obstacle_length, 0.06, color="k"))
        ax.plot([st["x_front"]], [t], "o", color="tab:red" if k % 2 == 0 else "tab:blue", ms=6)
        ax.plot([st["x_rear"]], [t], "o", color="tab:blue" if k % 2 == 0 else "tab:red", ms=3)
        ax.annotate(f"L={st['L']:.2f}", (st["x_front"], t), textcoords="offset points", xytext=(4, 4), fontsize=7)
    last = steps[-1]
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], marker="o", ls="", color="tab:red", ms=6, label="right foot"),
               Line2D([], [], marker="o", ls="", color="tab:blue", ms=6, label="left foot"),
               Line2D([], [], marker="o", ls="", color="0.5", ms=3, label="small dot: rear foot"),
               Rectangle((0, 0), 1, 1, color="k", label="obstacle")]
    ax.legend(handles=handles, loc="center right", fontsize=7)
    ax.set_xlabel("position along the walk x (m)")
    ax.set_ylabel("time of double support (s)")
    ax.set_title(title or f"{len(steps)} steps, outcome: {last['outcome']}", fontsize=9)
    ax.set_xlim(-0.1, cfg.d0 + cfg.obstacle_length + 0.2)


@register("fig5.14", kind="figure", chapter=5, title="Footstep planning with random obstacle velocity (0.12 m/s + U[0, 0.35])")
def fig5_14(seeds=None, runs: list[dict[str, Any]] | None = None) -> Figure:
    runs = random_runs(seeds) if runs is None else runs
    planner = runs[0]["planner"]
    rates = [r["curve"]["success rate"].iloc[-1] for r in runs]
    fig, axes = plotting.subplots(1, 3, figsize=(13, 3.6))
    for ax, ep_seed in zip(axes, (1, 2, 3)):
        steps = rollout(planner, seed=ep_seed)
        draw_footsteps(ax, steps, CFG_5_14, f"episode seed {ep_seed}: {len(steps)} steps, {steps[-1]['outcome']}")
    fig.suptitle(f"Obstacle 0.13 m, speed redrawn each step; greedy success over 1000 episodes: "
                 f"{100 * np.mean(rates):.1f} ± {100 * np.std(rates, ddof=1) if len(rates) > 1 else 0:.1f} % "
                 f"({len(rates)} seeds)", fontsize=10)
    return plotting.stamp(fig, seeds=[int(r["curve"]["seed"].iloc[0]) for r in runs])


# ============================================================================ tables 5.1 / 5.2

def table_runs(cfg: StepOverConfig, seeds: Sequence[int] | None = None) -> list[dict[str, Any]]:
    n = config.pick(quick=300, full=1000)
    return learning_runs(cfg, "sofql", seeds, checkpoints=(n,), keep=(n,))


def step_table(steps: list[dict[str, Any]]) -> pd.DataFrame:
    """Rows Max Height / Time step / Length step, one column per step (the layout of Tables 5.1–5.2)."""
    df = pd.DataFrame({k + 1: {"Max Height (m)": s["h"], "Time step (s)": s["T"], "Length step (m)": s["L"]}
                       for k, s in enumerate(steps)})
    df.columns.name = "Number of steps"
    return df


def table_statistics(runs: list[dict[str, Any]], cfg: StepOverConfig, velocity: float | Sequence[float] | None,
                     n_episodes: int = 200) -> pd.DataFrame:
    """Over seeds and test episodes: number of steps of successful episodes, and whether only the last
    step raises the height above the initial 0.06 m. ``velocity``: None (the config's law), one constant
    speed, or one constant speed per episode."""
    if velocity is None or np.ndim(velocity) == 0:
        speeds = [velocity] * n_episodes
    else:
        speeds = [float(v) for v in velocity]
    rows: list[dict[str, Any]] = []
    for r in runs:
        planner = r["planner"]
        for e, v in enumerate(speeds):
            steps = rollout(planner, velocity=v, seed=TEST_SEED + e)
            if not steps[-1]["success"]:
                rows.append({"seed": r["curve"]["seed"].iloc[0], "success": False})
                continue
            h = np.array([s["h"] for s in steps])
            raised = h > cfg.default_height + 1e-9
            L = np.array([s["L"] for s in steps])
            rows.append({"seed": r["curve"]["seed"].iloc[0], "success": True, "steps": len(steps),
                         "only last raised": bool(raised[-1] and not raised[:-1].any()),
                         "none raised": bool(not raised.any()),
                         "shorter before crossing": bool(len(L) >= 3 and L[-2] < L[:-2].mean())})
    return pd.DataFrame(rows)


@register("tab5.1", kind="table", chapter=5, title="Max height, step duration and step length, random obstacle velocity, d0 = 2.0 m")
def tab5_1(seeds=None, runs: list[dict[str, Any]] | None = None) -> pd.DataFrame:
    runs = table_runs(CFG_TAB_5_1, seeds) if runs is None else runs
    for e in range(50):  # first successful greedy episode of seed 0 (episode seeds fixed)
        steps = rollout(runs[0]["planner"], seed=TEST_SEED + e)
        if steps[-1]["success"]:
            break
    return step_table(steps).round(3)


@register("tab5.2", kind="table", chapter=5, title="Max height, step duration and step length, constant obstacle velocity, d0 = 1.0 m")
def tab5_2(seeds=None, runs: list[dict[str, Any]] | None = None) -> pd.DataFrame:
    runs = table_runs(CFG_TAB_5_2, seeds) if runs is None else runs
    steps = rollout(runs[0]["planner"], velocity=TAB_5_2_SPEED, seed=TEST_SEED)
    return step_table(steps).round(3)


# ============================================================================ exhaustive search

def max_speed_table(sizes: Sequence[float] | None = None, speeds: np.ndarray | None = None,
                    d0: float = 2.0) -> pd.DataFrame:
    """Largest constant obstacle speed that admits a solution, by breadth-first search over every sequence
    of the five step lengths of §5.7 (T = 1 s, flat obstacle, initial distance ``d0``)."""
    sizes = np.round(np.arange(0.05, 0.46, 0.05), 3) if sizes is None else np.asarray(sizes)
    speeds = np.round(np.arange(0.0, 3.0, 0.005), 4) if speeds is None else speeds
    rows = []
    for L in sizes:
        cfg = CFG_5_12.with_(obstacle_length=float(L), d0=d0)
        v_all, _ = max_solvable_speed(cfg, speeds)
        ok = np.array([solvable(cfg, float(v)) for v in speeds])
        in_test = (speeds > 0) & (speeds < 0.3)
        rows.append({"obstacle size (m)": float(L), "every speed solvable up to (m/s)": v_all,
                     "solvable share of speeds in (0, 0.3) m/s": float(ok[in_test].mean()),
                     f"solvable share of speeds in [0, {speeds[-1]:.2f}] m/s": float(ok.mean())})
    return pd.DataFrame(rows)


@register("fig5.x_max_speed", kind="figure", chapter=5, title="Largest obstacle speed that admits a solution vs obstacle size (exhaustive search)")
def fig5_x_max_speed(seeds=None, table: pd.DataFrame | None = None) -> Figure:
    t = max_speed_table() if table is None else table
    fig, ax = plotting.subplots(figsize=(6.4, 3.6))
    x = t["obstacle size (m)"]
    ax.plot(x, t["every speed solvable up to (m/s)"], "s-", label="every speed solvable up to (threshold)")
    ax.axhspan(0, 0.3, color="0.9", label="§5.8a test range (0, 0.3) m/s")
    ax.set_xlabel("obstacle size $L_o$ (m)")
    ax.set_ylabel("obstacle speed (m/s)")
    ax.set_title("five step lengths 0.1…0.5 m, T = 1 s, d0 = 2 m", fontsize=9)
    ax.legend(fontsize=8)
    return plotting.stamp(fig)


@register("fig5.x_learners", kind="figure", chapter=5, title="Tabular Q vs FQL vs SOFQL on the step-over task: success vs episodes and wall time")
def fig5_x_learners(seeds=None, curve: pd.DataFrame | None = None) -> Figure:
    if curve is None:
        curve = pd.concat([curves(learning_runs(CFG_5_12, lrn, seeds)) for lrn in ("tabular", "fql", "sofql")])
    fig, axes = plotting.subplots(1, 2, figsize=(10, 3.5), sharey=True)
    names = {"tabular": "Q", "fql": "FQL", "sofql": "SOFQL"}
    for lrn, sub in curve.groupby("learner"):
        g = sub.groupby("episodes")
        m, s = g["success rate"].mean(), g["success rate"].std(ddof=1).fillna(0)
        w = g["train wall time (s)"].mean()
        c = plotting.MODEL_COLORS[names[lrn]]
        lab = {"tabular": "tabular Q (crisp 11×6 grid)", "fql": "FQL", "sofql": "SOFQL"}[lrn]
        axes[0].plot(m.index, 100 * m, color=c, label=lab)
        axes[0].fill_between(m.index, 100 * (m - s), 100 * (m + s), color=c, alpha=0.15)
        axes[1].plot(w.values, 100 * m.values, color=c, label=lab)
    for ax in axes:
        ax.axhline(100 * SUCCESS_THRESHOLD, color="0.5", ls=":", lw=1)
    axes[0].set_xlabel("training episodes")
    axes[1].set_xlabel("training wall time (s)")
    axes[0].set_ylabel("greedy success rate (%)")
    axes[0].legend()
    return plotting.stamp(fig, seeds=sorted(curve["seed"].unique().tolist()))
