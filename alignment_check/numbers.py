"""Number formatting shared by the rules' messages and the writers."""

from __future__ import annotations

from itertools import chain

import numpy as np


def apart(value: float, limit: float, decimals: int = 2, most: int = 4) -> tuple[str, str]:
    """``value`` and ``limit`` with ``decimals`` decimals, or as many more (up to ``most``) as it
    takes to tell them apart: a grade of 0.2996 % against 0.3 % must not read "0.30 % < 0.30 %"."""
    for d in range(decimals, most + 1):
        a, b = f"{value:.{d}f}", f"{limit:.{d}f}"
        if a != b:
            break
    return a, b


def rounded(rows, decimals: int) -> list:
    """Numbers (a sequence, or rows of them) rounded to ``decimals`` as ``round`` rounds them,
    in a few numpy operations, back as Python floats, which orjson prints in their shortest
    form: the rounded decimal. A non-finite number stays so and is written null.

    ``round`` and a formatted ``%.3f`` each cost about half a microsecond a number in
    CPython, and a batch prints about a million. Scaled by 10^d and rounded to the nearest
    integer n, n/10^d is the double nearest the decimal, as ``round`` gives, except where
    x·10^d lies within rounding error of a half: there (rarely) ``round`` itself decides, so
    the numbers agree with the K-notation stations printed beside them.
    """
    a = np.asarray(rows, dtype=float)
    scale = 10.0 ** decimals
    y = a * scale
    out = np.rint(y) / scale
    near_half = np.abs(np.abs(np.modf(y)[0]) - 0.5) < 1e-6  # modf: no warning for inf, nan
    if near_half.any():
        for i in zip(*np.nonzero(near_half)):
            out[i] = round(float(a[i]), decimals)
    return out.tolist()


def rounded_parts(parts: list[list[float]], decimals: int) -> list[list[float]]:
    """Several lists of numbers :func:`rounded` in one go (numpy's cost is per call, not per
    number), returned as the same lists."""
    flat = rounded(list(chain.from_iterable(parts)), decimals)
    out, at = [], 0
    for part in parts:
        out.append(flat[at:at + len(part)])
        at += len(part)
    return out
