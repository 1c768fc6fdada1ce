"""Runs after every notebook has executed (second stage of `make test`).

Every registry row must have a result, or an explicit reason why not (missing information in the
thesis, or a chapter not built yet); exact rows must match the thesis within their tolerance.
Stochastic rows are reported, never forced.
"""

from __future__ import annotations

from thesis_lib import repro


def test_every_row_has_result_or_reason() -> None:
    df = repro.compare()
    assert len(df) > 0
    silent = df[(df["verdict"] == repro.PENDING) & (df["reason"] == "no result recorded yet")]
    assert silent.empty, f"rows with neither a result nor a reason: {silent['id'].tolist()}"
    for _, row in df.iterrows():
        if row["verdict"] in (repro.MISSING, repro.PENDING):
            assert row["reason"], row["id"]


def test_exact_rows_match() -> None:
    """Exact rows must be reproduced, unless the row names a documented erratum (the printed value is
    itself wrong, e.g. an 11-entry vector for 12 hypercubes): then the difference is the finding."""
    rows = repro.load_reported()
    df = repro.compare().set_index("id")
    for rid, ref in rows.items():
        if ref.kind == "exact" and df.loc[rid, "verdict"] == repro.DIFFERS and not ref.erratum:
            raise AssertionError(f"{rid}: exact row differs: thesis {ref.value}, ours {df.loc[rid, 'ours']}")
