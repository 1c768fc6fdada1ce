"""Command line: ``python -m thesis_lib {list,reproduce,compare,fingerprint,cache-guard}``.

Examples::

    python -m thesis_lib list
    python -m thesis_lib reproduce --figure 4.7
    python -m thesis_lib reproduce --table 4.3
    python -m thesis_lib reproduce --all          # every figure (PNG+SVG) and table (CSV) in build/reproduced/
    python -m thesis_lib reproduce --all -j 4     # seed ensembles on 4 worker processes (sets THESIS_JOBS)
    python -m thesis_lib compare --chapter 4
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import time
from pathlib import Path

from thesis_lib import config


def _reproduce(ids: list[str], out: Path, record: bool = True) -> int:
    import matplotlib.pyplot as plt
    import pandas as pd
    from matplotlib.figure import Figure

    from thesis_lib import plotting
    from thesis_lib.experiments import get

    out.mkdir(parents=True, exist_ok=True)
    failures = 0
    for exp_id in ids:
        exp = get(exp_id)
        t0 = time.perf_counter()
        try:
            res = exp.run(record=record)
        except Exception as exc:  # report and continue with the others
            print(f"FAILED {exp_id}: {type(exc).__name__}: {exc}", file=sys.stderr)
            failures += 1
            continue
        result = res.artifact
        written: list[Path] = []
        if isinstance(result, Figure):
            written = plotting.save(result, exp_id, out)
            plt.close(result)
        elif isinstance(result, pd.DataFrame):
            p = out / f"{exp_id}.csv"
            result.to_csv(p, index=False)
            written = [p]
        else:
            print(f"FAILED {exp_id}: returned {type(result).__name__}, expected Figure or DataFrame",
                  file=sys.stderr)
            failures += 1
            continue
        names = ", ".join(str(p.relative_to(out.parent) if out.parent in p.parents else p) for p in written)
        recorded = f"; {len(res.values)} registry values recorded" if record and res.values else ""
        print(f"{exp_id:8s} {time.perf_counter() - t0:6.1f} s  {exp.title}  -> {names}{recorded}")
    return 1 if failures else 0


def cache_guard(cache_dir: Path, stamp_file: Path, current: str | None = None,
                results_dir: Path | None = None) -> bool:
    """Wipe the notebook execution cache ``cache_dir`` when it can no longer be trusted; True if wiped.

    It is wiped when the stored fingerprint (``stamp_file``) differs from ``current`` (library, data,
    lock or mode changed), and when ``results_dir`` is given but missing: cached notebooks are not
    re-executed, so they would not re-record the results the report pages read.
    """
    current = config.fingerprint() if current is None else current
    previous = stamp_file.read_text().strip() if stamp_file.exists() else None
    stale = previous != current or (results_dir is not None and not Path(results_dir).is_dir())
    wiped = False
    if stale and cache_dir.exists():
        shutil.rmtree(cache_dir)
        wiped = True
    stamp_file.parent.mkdir(parents=True, exist_ok=True)
    stamp_file.write_text(current + "\n")
    return wiped


def _positive_int(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1:
        raise argparse.ArgumentTypeError(f"--jobs must be a positive integer, got {text!r}")
    return n


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m thesis_lib", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="cmd", required=True)
    sub.add_parser("list", help="list registered figures and tables")
    rep = sub.add_parser("reproduce", help="regenerate figures/tables into build/reproduced/")
    grp = rep.add_mutually_exclusive_group(required=True)
    grp.add_argument("--all", action="store_true")
    grp.add_argument("--figure", metavar="N", help="thesis figure number, e.g. 4.7 or 5.5a")
    grp.add_argument("--table", metavar="N", help="thesis table number, e.g. 4.3")
    rep.add_argument("--out", type=Path, default=config.BUILD_DIR / "reproduced")
    rep.add_argument("--record", action=argparse.BooleanOptionalAction, default=True,
                     help="record the registry values each experiment computes (default: on)")
    rep.add_argument("-j", "--jobs", type=_positive_int, metavar="N",
                     help="worker processes for seed ensembles (sets THESIS_JOBS; default: THESIS_JOBS or all cores)")
    cmp_ = sub.add_parser("compare", help="print the thesis-vs-reproduced table")
    cmp_.add_argument("--chapter", type=int)
    sub.add_parser("fingerprint", help="print the library/data/lock fingerprint")
    cg = sub.add_parser("cache-guard", help="wipe the notebook execution cache if the fingerprint changed")
    cg.add_argument("cache_dir", type=Path)
    cg.add_argument("--stamp", type=Path, required=True)
    cg.add_argument("--results", type=Path, help="results folder the cached notebooks wrote (wipe if missing)")
    args = parser.parse_args(argv)

    if args.cmd == "list":
        from thesis_lib.experiments import load_all

        for exp in load_all().values():
            print(f"{exp.id:8s} {exp.kind:6s} ch{exp.chapter}  {exp.title}  ({exp.module})")
        return 0
    if args.cmd == "reproduce":
        from thesis_lib.experiments import load_all

        if args.all:
            ids = list(load_all())
        else:
            ids = [("fig" + args.figure) if args.figure else ("tab" + args.table)]
        if args.jobs is not None:
            os.environ["THESIS_JOBS"] = str(args.jobs)
        print(f"mode: {config.MODE}; jobs: {config.n_jobs()}; writing to {args.out}")
        return _reproduce(ids, args.out, record=args.record)
    if args.cmd == "compare":
        import pandas as pd

        from thesis_lib import repro

        with pd.option_context("display.max_rows", None, "display.width", 200, "display.max_colwidth", 40):
            print(repro.compare(chapter=args.chapter).drop(columns=["reason"]))
        return 0
    if args.cmd == "fingerprint":
        print(config.fingerprint())
        return 0
    if args.cmd == "cache-guard":
        wiped = cache_guard(args.cache_dir, args.stamp, results_dir=args.results)
        print("execution cache wiped (fingerprint changed or results missing)" if wiped
              else "execution cache kept (or absent)")
        return 0
    return 2  # pragma: no cover


if __name__ == "__main__":
    sys.exit(main())
