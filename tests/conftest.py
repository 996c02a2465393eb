"""Shared pytest configuration.

Hypothesis profiles: ``ci`` (derandomized, no deadline) is loaded when the
``CI`` environment variable is set to anything but ``""``, ``0`` or ``false``,
so CI runs are reproducible; locally hypothesis keeps its defaults (tests set
their own ``@settings`` anyway).
"""

from __future__ import annotations

import os

from hypothesis import settings

settings.register_profile("ci", derandomize=True, deadline=None, print_blob=True)

if os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no"):
    settings.load_profile("ci")
