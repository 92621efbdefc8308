"""Number formatting shared by the rules' messages and the writers."""

from __future__ import annotations


def apart(value: float, limit: float, decimals: int = 2, most: int = 4) -> tuple[str, str]:
    """``value`` and ``limit`` with ``decimals`` decimals, or as many more (up to ``most``) as it
    takes to tell them apart: a grade of 0.2996 % against 0.3 % must not read "0.30 % < 0.30 %"."""
    for d in range(decimals, most + 1):
        a, b = f"{value:.{d}f}", f"{limit:.{d}f}"
        if a != b:
            break
    return a, b
