"""Chapter 2: the literature timeline, generated from data/milestones.yaml and book/references.bib."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from thesis_lib import bibliography, plotting
from thesis_lib.experiments import register


@register("fig2.x_timeline", kind="figure", chapter=2,
          title="Timeline of the milestones reviewed in Chapter 2 (companion figure)")
def timeline(seeds=None) -> Figure:
    """Milestones by year (coloured by thesis section) above a histogram of reference years."""
    milestones = [m for m in bibliography.load_milestones() if m.get("year") is not None]
    years = np.array([r["year"] for r in bibliography.load_references() if r.get("year") is not None])
    if not milestones or years.size == 0:
        raise ValueError("timeline needs milestones with years and references with years")
    fig, (ax, axh) = plotting.subplots(2, 1, figsize=(9.5, 6.8), sharex=True,
                                       gridspec_kw={"height_ratios": [3.2, 1]})
    sections = sorted({str(m.get("section", "")) for m in milestones})
    cmap = plotting.plt.get_cmap("tab10")
    colour = {s: cmap(i % 10) for i, s in enumerate(sections)}
    milestones.sort(key=lambda m: m["year"])
    levels = np.tile([1, -1, 2, -2, 3, -3], len(milestones) // 6 + 1)[: len(milestones)] * 0.9
    for m, lev in zip(milestones, levels):
        c = colour[str(m.get("section", ""))]
        ax.vlines(m["year"], 0, lev, color=c, lw=0.8)
        ax.plot(m["year"], 0, "o", color=c, ms=4)
        label = f"{m['year']}: {m['event']}"
        ax.annotate(label if len(label) < 46 else label[:44] + "…", (m["year"], lev), fontsize=6.5,
                    ha="center", va="bottom" if lev > 0 else "top", color="0.15")
    ax.axhline(0, color="0.3", lw=0.8)
    ax.set_ylim(-3.6, 3.8)
    ax.set_yticks([])
    ax.grid(False)
    handles = [plotting.plt.Line2D([], [], marker="o", ls="", color=colour[s], label=f"§{s}") for s in sections]
    ax.legend(handles=handles, loc="upper left", ncol=min(len(sections), 4), fontsize=7)
    ax.set_title("Milestones reviewed in Chapter 2")
    bins = np.arange(int(years.min()) // 5 * 5, int(years.max()) // 5 * 5 + 10, 5)
    axh.hist(years, bins=bins, color="0.55", edgecolor="white")
    axh.set_xlabel("year")
    axh.set_ylabel("references\nper 5 years")
    plotting.stamp(fig)
    return fig
