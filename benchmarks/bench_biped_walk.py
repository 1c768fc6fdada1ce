"""Benchmark of one whole step-over episode on the dynamic biped (run: .venv/bin/python benchmarks/bench_biped_walk.py).

Reports simulated seconds per wall second (target ≥ 100× real time) for the closed-loop episode of
:func:`thesis_lib.experiments.ch06_stepover.run_episode` (learner training included, then the walk), and, as a
reference in the same run, the same walk with a 100× tighter solver tolerance.
Wall-clock on a shared machine: compare ratios.
"""

from __future__ import annotations

import argparse
import time

from thesis_lib.experiments import ch06_stepover as E

TARGET = 100.0


def _episode(rtol: float | None = None) -> tuple[float, float, float]:
    """(simulated s, wall s of the whole episode incl. training the learner, wall s of the walk alone)."""
    s = E.S if rtol is None else E.replace(E.S, rtol=rtol)
    t0 = time.perf_counter()
    ep = E.run_episode(0, s.recorded_length, s.demo_height, s=s)
    return ep["t_end"], time.perf_counter() - t0, ep["wall"]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=2)
    args = ap.parse_args()
    E.robot()
    _episode()  # warm up (lambdified model, caches)
    best = min((_episode() for _ in range(args.repeat)), key=lambda x: x[1])
    sim, wall, walk_wall = best
    print(f"step-over episode (obstacle {E.S.recorded_length} × {E.S.demo_height} m, rtol {E.S.rtol:g}):")
    print(f"  simulated {sim:.2f} s in {wall:.2f} s wall (training included) ->  {sim / wall:6.1f}× real time "
          f"(target ≥ {TARGET:g}×)")
    print(f"  walk alone {walk_wall:.2f} s wall                     ->  {sim / walk_wall:6.1f}× real time")
    sim2, wall2, walk2 = _episode(rtol=1e-6)
    print(f"  reference rtol 1e-6, walk alone          ->  {sim2 / walk2:6.1f}× real time  (ratio {walk2 / walk_wall:.2f})")
    print(f"  target met: {sim / wall >= TARGET}")


if __name__ == "__main__":
    main()
