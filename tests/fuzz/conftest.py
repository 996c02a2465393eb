"""Fuzz suite summary: cases, gnurbs errors and the slowest case per suite, printed at the end.

``GNURBS_FUZZ_REPORT=path`` also writes the summary as JSON.
"""

from __future__ import annotations

import json
import os
import resource

from fuzzlib import TALLY


def pytest_terminal_summary(terminalreporter, exitstatus, config):  # noqa: ARG001
    if not TALLY:
        return
    total = sum(s.cases for s in TALLY.values())
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    terminalreporter.write_sep(
        "-", f"gnurbs fuzz: {total} cases (this process, peak RSS {rss:.0f} MB)"
    )
    for name, s in sorted(TALLY.items()):
        terminalreporter.write_line(
            f"{name:<14} {s.cases:6d} cases, {s.errors:6d} gnurbs errors, slowest "
            f"{s.slowest[0] * 1e3:.1f} ms ({s.slowest[1][:90]})"
        )
    path = os.environ.get("GNURBS_FUZZ_REPORT")
    if path:
        doc = {
            name: {
                "cases": s.cases,
                "errors": s.errors,
                "by_error": s.by_error,
                "slowest_s": s.slowest[0],
                "slowest_case": s.slowest[1],
            }
            for name, s in TALLY.items()
        }
        with open(path, "w", encoding="utf-8") as f:
            json.dump({"total": total, "peak_rss_mb": rss, "suites": doc}, f, indent=2)
