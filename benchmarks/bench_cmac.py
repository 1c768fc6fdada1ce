"""Benchmarks for thesis_lib.cmac (run: .venv/bin/python benchmarks/bench_cmac.py [--quick]).

1. Training throughput (samples/s) of ``AlbusCMAC.fit`` (vectorised epoch-averaged rule) against
   (a) a straightforward per-sample Python loop implementing eq 3.2 on a dense weight list, and
   (b) a pure-Python tile coder in the style of Sutton's ``tiles3`` (hashing tile coordinates into a
       dict index table; written here, not installed),
   on the same data, with the accuracy each reaches reported beside the speed. The ratio is printed.
2. HCFCMAC clustering time (``cluster_1d``, heap with lazy invalidation) for 10^3 … 10^5 samples,
   against the O(M^2) brute-force rescan for the sizes where that is still affordable.
3. One batch epoch of a 5-input HCFCMAC (the §4.6 arm setting: M̂ cells per input, neighbourhood 0.2,
   15 outputs) with ``FixedSetTrainer`` against a per-sample reference that sums the single-sample
   gradients (``HCFCMAC.gradients``) cell by cell in Python.

Timings are wall-clock on a shared machine; compare the ratios, not the absolute numbers.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from thesis_lib.cmac import HCFCMAC, AlbusCMAC, cluster_1d, rmse

# ------------------------------------------------------------------------------------------------
# references
# ------------------------------------------------------------------------------------------------


def python_loop_cmac(X, y, quant_step, n_layers, low, high, epochs, lr):
    """Eq 3.2 sample by sample in plain Python (lists, no NumPy in the loop). Returns predict(x)."""
    n_levels = math.ceil((high - low) / quant_step - 1e-9)
    tiles = [(n_levels - 1 + layer) // n_layers + 1 for layer in range(n_layers)]
    offsets = [sum(tiles[:layer]) for layer in range(n_layers)]
    w = [0.0] * sum(tiles)

    def cells(x):
        q = min(int((x - low) / quant_step), n_levels - 1)
        return [offsets[layer] + (q + layer) // n_layers for layer in range(n_layers)]

    xs, ys = X.tolist(), y.tolist()
    for _ in range(epochs):
        for x, t in zip(xs, ys, strict=True):
            c = cells(x)
            e = t - sum(w[i] for i in c)
            d = lr * e / n_layers
            for i in c:
                w[i] += d
    return lambda x: sum(w[i] for i in cells(x))


class IHT:
    """Index hash table in the style of Sutton's tiles3: maps tile-coordinate tuples to indices."""

    def __init__(self, size: int):
        self.size = size
        self.dictionary: dict[tuple, int] = {}

    def get_index(self, obj: tuple) -> int:
        d = self.dictionary
        if obj in d:
            return d[obj]
        if len(d) >= self.size:
            return hash(obj) % self.size
        d[obj] = len(d)
        return d[obj]


def tiles(iht: IHT, num_tilings: int, floats: list[float]) -> list[int]:
    """tiles3-style tile coder: ``floats`` already scaled so that one tile has width num_tilings units."""
    qfloats = [math.floor(f * num_tilings) for f in floats]
    out = []
    for tiling in range(num_tilings):
        tiling_x2 = tiling * 2
        coords = [tiling]
        b = tiling
        for q in qfloats:
            coords.append((q + b) // num_tilings)
            b += tiling_x2
        out.append(iht.get_index(tuple(coords)))
    return out


def tile_coder_fit(X, y, quant_step, n_layers, low, epochs, lr, size=2**16):
    """Per-sample learning with the tiles3-style coder (tile width = quant_step * n_layers)."""
    iht = IHT(size)
    w = [0.0] * size
    scale = 1.0 / (quant_step * n_layers)
    xs, ys = X.tolist(), y.tolist()
    for _ in range(epochs):
        for x, t in zip(xs, ys, strict=True):
            idx = tiles(iht, n_layers, [(x - low) * scale])
            e = t - sum(w[i] for i in idx)
            d = lr * e / n_layers
            for i in idx:
                w[i] += d
    return lambda x: sum(w[i] for i in tiles(iht, n_layers, [(x - low) * scale]))


# ------------------------------------------------------------------------------------------------
# benchmark 1: training throughput
# ------------------------------------------------------------------------------------------------


def bench_throughput(n: int, epochs_loop: int, epochs_vec: int, repeats: int = 3) -> None:
    q, nl, low, high = 0.0148, 15, 0.0, 2 * np.pi  # Table 4.1, SIN
    rng = np.random.default_rng(0)
    X = rng.uniform(low, high, n)
    y = np.sin(X)
    xt = np.linspace(low, high, 2000)
    yt = np.sin(xt)

    def best_time(fn):
        ts = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            out = fn()
            ts.append(time.perf_counter() - t0)
        return min(ts), out

    t_vec, m = best_time(lambda: AlbusCMAC(q, nl, low, high, epochs=epochs_vec, lr=1.0).fit(X, y))
    err_vec = rmse(yt, m.predict(xt))
    t_seq, ms = best_time(lambda: AlbusCMAC(q, nl, low, high, epochs=epochs_loop, lr=1.0, batch_size=1).fit(X, y))
    err_seq = rmse(yt, ms.predict(xt))
    t_loop, f_loop = best_time(lambda: python_loop_cmac(X, y, q, nl, low, high, epochs_loop, 1.0))
    err_loop = rmse(yt, np.array([f_loop(v) for v in xt.tolist()]))
    t_tile, f_tile = best_time(lambda: tile_coder_fit(X, y, q, nl, low, epochs_loop, 1.0))
    err_tile = rmse(yt, np.array([f_tile(v) for v in xt.tolist()]))

    rows = [("AlbusCMAC.fit (vectorised, epoch-averaged)", epochs_vec, t_vec, err_vec),
            ("AlbusCMAC.fit(batch_size=1) (NumPy per sample)", epochs_loop, t_seq, err_seq),
            ("plain Python loop, eq 3.2", epochs_loop, t_loop, err_loop),
            ("tiles3-style Python tile coder", epochs_loop, t_tile, err_tile)]
    print(f"\n1) Training throughput: SIN, Δq={q}, N_l={nl}, {n} samples (best of {repeats})")
    print(f"{'method':50s} {'epochs':>6s} {'time s':>8s} {'samples/s':>12s} {'test RMSE':>10s}")
    rate = {}
    for name, ep, t, err in rows:
        rate[name] = n * ep / t
        print(f"{name:50s} {ep:6d} {t:8.3f} {rate[name]:12.3g} {err:10.4f}")
    v = rate[rows[0][0]]
    print(f"throughput ratio AlbusCMAC.fit / Python loop:        {v / rate[rows[2][0]]:8.1f}x (target >= 50x)")
    print(f"throughput ratio AlbusCMAC.fit / tiles3-style coder: {v / rate[rows[3][0]]:8.1f}x")

    # same accuracy: the epoch-averaged rule needs more epochs than sequential LMS, so also compare the
    # wall time of one fit() call with just enough epochs to reach the test RMSE of the Python loop
    curve: list[float] = []
    AlbusCMAC(q, nl, low, high, epochs=500, lr=1.0).fit(X, y,
                                                        callback=lambda ep, mm: curve.append(rmse(yt, mm.predict(xt))))
    k = next((i + 1 for i, e in enumerate(curve) if e <= err_loop), None)
    if k is None:
        print("AlbusCMAC.fit did not reach the loop's accuracy within 500 epochs")
    else:
        t_acc, _ = best_time(lambda: AlbusCMAC(q, nl, low, high, epochs=k, lr=1.0).fit(X, y))
        print(f"same accuracy (test RMSE <= {err_loop:.4f}): AlbusCMAC.fit needs {k} epochs, {t_acc:.4f} s, vs "
              f"Python loop {t_loop:.3f} s ({t_loop / t_acc:.1f}x) and tiles3-style {t_tile:.3f} s "
              f"({t_tile / t_acc:.1f}x)")


# ------------------------------------------------------------------------------------------------
# benchmark 2: clustering
# ------------------------------------------------------------------------------------------------


def brute_force(x, y, m_hat):
    """O(M^2) reference merge loop (rescan all adjacent pairs every merge), φ1 = 0.5."""
    u, inv = np.unique(x, return_inverse=True)
    cnt = np.bincount(inv).astype(float)
    sy = np.bincount(inv, weights=y / np.ptp(y))
    lo = ((u - x.min()) / np.ptp(x)).tolist()
    hi = list(lo)
    cnt, sy = cnt.tolist(), sy.tolist()
    while len(cnt) > m_hat:
        best, bi = math.inf, 0
        for i in range(len(cnt) - 1):
            c = 0.5 * abs(sy[i] / cnt[i] - sy[i + 1] / cnt[i + 1]) + 0.5 * abs(
                (lo[i] + hi[i]) / 2 - (lo[i + 1] + hi[i + 1]) / 2)
            if c < best:
                best, bi = c, i
        cnt[bi] += cnt.pop(bi + 1)
        sy[bi] += sy.pop(bi + 1)
        hi[bi] = hi.pop(bi + 1)
        lo.pop(bi + 1)
    return cnt


def bench_clustering(sizes, brute_max: int) -> None:
    print("\n2) HCFCMAC clustering (cluster_1d, heap with lazy invalidation), M̂ = 20, one dimension")
    print(f"{'samples':>8s} {'heap s':>8s} {'brute-force s':>14s} {'ratio':>8s}")
    for n in sizes:
        rng = np.random.default_rng(1)
        x = rng.uniform(-np.pi, np.pi, n)
        y = np.sin(x) + np.cos(x)
        t0 = time.perf_counter()
        cluster_1d(x, y, 20, 0.5, -np.pi, np.pi)
        th = time.perf_counter() - t0
        if n <= brute_max:
            t0 = time.perf_counter()
            brute_force(x, y, 20)
            tb = time.perf_counter() - t0
            print(f"{n:8d} {th:8.3f} {tb:14.3f} {tb / th:8.1f}")
        else:
            print(f"{n:8d} {th:8.3f} {'(skipped)':>14s} {'':>8s}")
    print("target: 10^5 samples in <= 2 s")


def bench_hcfcmac_epoch(n: int, m_hat: int, repeats: int = 3) -> None:
    print(f"\n3) HCFCMAC batch epoch, 5 inputs, M̂ = {m_hat} ({m_hat ** 5} cells), 15 outputs, {n} samples")
    rng = np.random.default_rng(0)
    X = rng.uniform(-1, 1, (n, 5))
    Y = np.concatenate([np.sin(X @ rng.normal(size=(5, 1)) + k) for k in range(15)], axis=1)
    net = HCFCMAC(m_hat, -1.0, 1.0, neighbourhood=0.2, memory="sparse", axes="uniform").initialize(5, 15)
    trainer = net.trainer(X)
    trainer.epoch(Y, 0.1)
    t_fast = min(_timed(lambda: trainer.epoch(Y, 0.1)) for _ in range(repeats))

    def reference() -> None:
        sums: dict[int, np.ndarray] = {}
        counts: dict[int, int] = {}
        for x, y in zip(X, Y):
            cells, g = net.gradients(x, y)
            for c, gi in zip(cells.tolist(), g):
                sums[c] = sums.get(c, 0) + gi
                counts[c] = counts.get(c, 0) + 1

    t_ref = _timed(reference)
    active = trainer.samp.size / n
    print(f"FixedSetTrainer.epoch: {t_fast * 1e3:8.1f} ms;  per-sample reference: {t_ref * 1e3:8.1f} ms;  "
          f"ratio {t_ref / t_fast:6.1f}x  ({active:.1f} active cells per sample)")


def _timed(f) -> float:
    t0 = time.perf_counter()
    f()
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller sizes")
    a = ap.parse_args()
    if a.quick:
        bench_throughput(n=2000, epochs_loop=2, epochs_vec=20, repeats=1)
        bench_clustering([1000, 10_000], brute_max=1000)
        bench_hcfcmac_epoch(n=200, m_hat=6, repeats=1)
    else:
        bench_throughput(n=20_000, epochs_loop=3, epochs_vec=30)
        bench_clustering([1000, 3000, 10_000, 30_000, 100_000], brute_max=3000)
        bench_hcfcmac_epoch(n=400, m_hat=10)


if __name__ == "__main__":
    main()
