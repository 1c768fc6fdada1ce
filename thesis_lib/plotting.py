"""One figure style for the book, and the provenance stamp every figure carries."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib

from thesis_lib import config

if not matplotlib.get_backend().lower().startswith(("module://matplotlib_inline", "nbagg", "ipympl")):
    # Headless default outside notebooks (CLI, tests); notebooks keep the inline backend.
    matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.layout_engine import ConstrainedLayoutEngine  # noqa: E402

STYLE: dict[str, Any] = {
    "figure.dpi": 100,
    "savefig.dpi": 150,
    "figure.figsize": (6.4, 4.0),
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.titlesize": 11,
    "axes.labelsize": 10,
    "legend.fontsize": 9,
    "legend.frameon": False,
    "font.size": 10,
    "svg.hashsalt": "thesis-companion",  # deterministic SVG ids
}

# Consistent colours per model across chapters.
MODEL_COLORS = {"CMAC": "#1f77b4", "FCMAC": "#ff7f0e", "HCFCMAC": "#2ca02c", "Q": "#7f7f7f",
                "FQL": "#9467bd", "SOFQL": "#d62728"}


def use_style() -> None:
    """Apply the book's matplotlib style."""
    plt.rcParams.update(STYLE)


def subplots(*args: Any, **kwargs: Any):
    """``plt.subplots`` with the book style and constrained layout."""
    use_style()
    kwargs.setdefault("layout", "constrained")
    return plt.subplots(*args, **kwargs)


def provenance(seeds: Sequence[int] | int | None = None, extra: str = "") -> str:
    """Short provenance text: mode, seeds, commit."""
    parts = [f"mode={config.MODE}"]
    if seeds is not None:
        if isinstance(seeds, int):
            parts.append(f"seed={seeds}")
        else:
            s = list(seeds)
            parts.append(f"seeds={s[0]}…{s[-1]} (n={len(s)})" if len(s) > 3 else f"seeds={s}")
    parts.append(f"commit={config.git_commit()}")
    if extra:
        parts.append(extra)
    return " | ".join(parts)


def stamp(fig: Figure, seeds: Sequence[int] | int | None = None, extra: str = "") -> Figure:
    """Write the provenance text in the bottom-right corner of ``fig`` and return it.

    With constrained layout the axes are shrunk to leave a thin strip for the stamp, so it never covers
    tick labels; other layouts get the strip through ``subplots_adjust``.
    """
    engine = fig.get_layout_engine()
    if isinstance(engine, ConstrainedLayoutEngine):
        engine.set(rect=(0.0, 0.025, 1.0, 0.975))
    elif engine is None:
        bottom = fig.subplotpars.bottom
        fig.subplots_adjust(bottom=min(bottom + 0.03, 0.5))
    fig.text(0.995, 0.002, provenance(seeds, extra), ha="right", va="bottom", fontsize=6, color="0.45",
             alpha=0.9)
    return fig


def caption(text: str, seeds: Sequence[int] | int | None = None) -> str:
    """A caption that names the mode (and seeds) it was computed with."""
    return f"{text} [{provenance(seeds)}]"


def save(fig: Figure, name: str, directory: Path | None = None) -> list[Path]:
    """Save ``fig`` as PNG and SVG under ``build/reproduced/`` (or ``directory``), each written atomically."""
    directory = (config.BUILD_DIR / "reproduced") if directory is None else Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    paths = []
    for ext in ("png", "svg"):
        meta = {"Date": None} if ext == "svg" else None

        def write(tmp: Path, ext: str = ext, meta: dict | None = meta) -> None:
            fig.savefig(tmp, format=ext, bbox_inches="tight", metadata=meta)

        paths.append(config.atomic_write(directory / f"{name}.{ext}", write))  # temp file + os.replace
    return paths
