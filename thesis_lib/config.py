"""One place for the run scale (quick vs full), project paths and the build fingerprint.

Quick mode is selected with the environment variable ``THESIS_QUICK=1`` (tests and CI use it);
otherwise the library runs at the thesis's own scale ("full"). Every experiment reads the scale from
here, so one switch changes the whole book, and every caption names the mode it was built in.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
from collections.abc import Iterable
from functools import lru_cache
from pathlib import Path
from typing import TypeVar

T = TypeVar("T")

ROOT: Path = Path(__file__).resolve().parent.parent
DATA_DIR: Path = ROOT / "data"
BUILD_DIR: Path = Path(os.environ.get("THESIS_BUILD_DIR", ROOT / "build"))

_TRUE = {"1", "true", "yes", "on"}


def _quick_from_env() -> bool:
    return os.environ.get("THESIS_QUICK", "").strip().lower() in _TRUE


QUICK: bool = _quick_from_env()
MODE: str = "quick" if QUICK else "full"


def pick(quick: T, full: T) -> T:
    """Return ``quick`` in quick mode and ``full`` in full mode."""
    return quick if QUICK else full


def seeds(quick: int = 3, full: int = 10) -> list[int]:
    """The list of seeds ``[0, …, n-1]`` for the current mode (``n`` = ``quick`` or ``full``)."""
    n = pick(quick, full)
    if not isinstance(n, int) or n < 1:
        raise ValueError(f"number of seeds must be a positive int, got {n!r}")
    return list(range(n))


@lru_cache(maxsize=1)
def git_commit() -> str:
    """Short commit hash of the working tree (``+dirty`` if it has changes), or ``unknown``."""
    try:
        commit = subprocess.run(
            ["git", "-C", str(ROOT), "rev-parse", "--short=10", "HEAD"],
            capture_output=True, text=True, timeout=10, check=True,
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True, text=True, timeout=10, check=True,
        ).stdout.strip()
        return commit + ("+dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def _fingerprint_files(root: Path) -> Iterable[Path]:
    for sub in ("thesis_lib", "data"):
        base = root / sub
        if base.is_dir():
            yield from sorted(p for p in base.rglob("*") if p.is_file() and "__pycache__" not in p.parts)
    for name in ("requirements-lock.txt", "pyproject.toml"):
        if (root / name).is_file():
            yield root / name


def fingerprint(root: Path | None = None, mode: str | None = None) -> str:
    """Hash of everything a notebook's outputs depend on besides its own code cells.

    Covers the library source, the data files, the dependency lock and the mode. The Makefile stores it
    beside the Jupyter execution cache and wipes the cache when it changes (the cache itself keys only
    on a notebook's code cells, so without this an edited library would leave stale outputs).
    """
    root = ROOT if root is None else Path(root)
    h = hashlib.sha256()
    h.update((mode or MODE).encode())
    for path in _fingerprint_files(root):
        h.update(str(path.relative_to(root)).encode())
        h.update(path.read_bytes())
    return h.hexdigest()[:16]


def banner() -> None:
    """Print the provenance line that opens every notebook."""
    from thesis_lib import __version__

    print(f"thesis_lib {__version__} | mode: {MODE} | commit: {git_commit()} | fingerprint: {fingerprint()}")
    if QUICK:
        print("Quick mode (THESIS_QUICK=1): reduced sizes and seeds; numbers are indicative only.")
