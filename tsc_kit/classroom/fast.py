"""Fast mode: ``TSC_KIT_FAST=1`` shrinks every notebook's budget so the series runs in CI.

Without it the notebooks run as in class. ``pick(fast=..., full=...)`` returns the value that fits.
"""

from __future__ import annotations

import os


def is_fast() -> bool:
    """True when the environment variable TSC_KIT_FAST is set to 1 (or true/yes)."""
    return os.environ.get("TSC_KIT_FAST", "").strip().lower() in ("1", "true", "yes")


def pick(fast, full):
    """`fast` in fast mode, `full` otherwise: ``steps = pick(fast=2_000, full=20_000)``."""
    return fast if is_fast() else full
