"""The rounding a PVI file's values carry from the decimals it writes them with.

A value within its own rounding of a limit is at the limit; the engine's slack is the smaller of
that rounding and the ruleset's flat tolerance (at most 0.1 % of the limit), so the flat
tolerance no longer lets a value pass that the file states more precisely (6.005 % against 6 %
from elevations written to 0.1 mm over 500 m: the grade is known to ±0.00003 %).

With δs and δz the units of the last decimal of the stations and elevations written
(``Profile.precision``; each written value is within half a unit of the true one):

- a slope length L = s₂ − s₁: |ΔL| ≤ 2·δs/2 = δs;
- a grade g = (z₂ − z₁)/L: ∂g/∂z = ±1/L, ∂g/∂s = ∓g/L, so to first order
  |Δg| ≤ (2·δz/2 + |g|·2·δs/2)/L = (δz + |g|·δs)/L;
- a curve length written (δL): δL/2 for a total, δL for two sides written apart; derived from
  a radius, L = R·|Δg_c| (Δg_c the grade change): R·(|Δg₁| + |Δg₂|) + |Δg_c|·δR/2;
  a circular curve whose written length (its arc R·Δθ or chord) stands for R·|Δg_c| also carries
  the difference of the two;
- a radius written and used (δR): δR/2; derived, R = L/|Δg_c|: R·(ΔL/L + (|Δg₁| + |Δg₂|)/|Δg_c|).

None where the file's precision is unknown (a reader that does not record it, fitted points:
those have their bands): the flat tolerance applies.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TypeVar

from ..model import Geometry, VerticalCurve
from . import fitted
from .fitted import pvi_index

T = TypeVar("T")


def grade(geometry: Geometry, i: int) -> float | None:
    """Rounding [fraction] of segment ``i``'s grade."""
    p = geometry.precision
    if p is None or p.station_m is None or p.elevation_m is None:
        return None
    seg = geometry.segments[i]
    return (p.elevation_m + abs(seg.grade) * p.station_m) / seg.length_m


def length(geometry: Geometry, i: int) -> float | None:
    """Rounding [m] of segment ``i``'s length (PVI to PVI)."""
    p = geometry.precision
    return None if p is None or p.station_m is None else p.station_m


def _change(geometry: Geometry, k: int) -> float | None:
    """Rounding [fraction] of the grade change at PVI ``k``."""
    before, after = grade(geometry, k - 1), grade(geometry, k)
    return None if before is None or after is None else before + after


def curve_length(geometry: Geometry, c: VerticalCurve) -> float | None:
    """Rounding [m] of a curve's length."""
    if geometry.precision is None:
        return None
    k = pvi_index(geometry, c)
    return _curve_length(geometry, c, k, _change(geometry, k) if 0 < k < len(geometry.pvis) - 1 else None)


def _curve_length(geometry: Geometry, c: VerticalCurve, k: int, change: float | None) -> float | None:
    """:func:`curve_length` of the curve at PVI ``k``, the rounding of its grade change given."""
    p = geometry.precision
    if p is None or change is None:
        return None
    pvi = geometry.pvis[k]
    dg = abs(c.grade_out - c.grade_in)
    written = pvi.length_in_m + pvi.length_out_m
    if pvi.radius_m and abs(c.length_m - pvi.radius_m * dg) <= 1e-9 * max(1.0, c.length_m):  # L = R·|Δg|
        if p.radius_m is None:
            return None
        derived = pvi.radius_m * change + dg * p.radius_m / 2
        if written and p.length_m is not None:  # a circular curve's arc or chord written for R·|Δg|
            derived = max(derived, abs(written - c.length_m) + p.length_m / 2)
        return derived
    if written and p.length_m is not None:  # the length written is the curve's
        return p.length_m if pvi.length_in_m != pvi.length_out_m else p.length_m / 2
    return None


def curve_radius(geometry: Geometry, c: VerticalCurve, lr: float | None | bool = False) -> float | None:
    """Rounding [m] of a curve's radius (``lr``: its length's rounding, where known already)."""
    if geometry.precision is None:
        return None
    k = pvi_index(geometry, c)
    change = _change(geometry, k) if 0 < k < len(geometry.pvis) - 1 else None
    return _curve_radius(geometry, c, k, change, _curve_length(geometry, c, k, change) if lr is False else lr)


def _curve_radius(geometry: Geometry, c: VerticalCurve, k: int, change: float | None,
                  lr: float | None) -> float | None:
    """:func:`curve_radius` of the curve at PVI ``k``, the roundings of its grade change and of
    its length given."""
    p = geometry.precision
    if p is None:
        return None
    pvi = geometry.pvis[k]
    if pvi.radius_m is not None and c.radius_m == pvi.radius_m:
        return None if p.radius_m is None else p.radius_m / 2
    dg = abs(c.grade_out - c.grade_in)
    if change is None or lr is None or dg == 0 or c.length_m <= 0:
        return None
    return c.radius_m * (lr / c.length_m + change / dg)


def per_geometry(compute: Callable[[Geometry], T]) -> Callable[[Geometry], T]:
    """``compute(geometry)``, kept for the last geometry asked: the rules and the passing-speed
    runs of one profile ask the same geometry's bands and roundings again and again (the
    geometry is held, so no other can take its place under the same ``id``)."""
    last: list = [None]

    def memo(geometry: Geometry) -> T:
        hit = last[0]
        if hit is not None and hit[0] is geometry:
            return hit[1]
        value = compute(geometry)
        last[0] = (geometry, value)
        return value

    memo.__doc__ = compute.__doc__
    return memo


@per_geometry
def segment_bounds(geometry: Geometry) -> tuple[list, list, list, list]:
    """Per segment: the band and the rounding [%] of its grade, the band and the rounding [m] of
    its length (None where there is none)."""
    n = range(len(geometry.segments))
    percent = [None if u is None else 100 * u for u in (fitted.grade(geometry, i) for i in n)]
    rounded = [None if r is None else 100 * r for r in (grade(geometry, i) for i in n)]
    return percent, rounded, [fitted.length(geometry, i) for i in n], [length(geometry, i) for i in n]


@per_geometry
def curve_bounds(geometry: Geometry) -> dict[int, tuple]:
    """Per curve drawn (by ``id``: the geometry's own): the band and the rounding [m] of its
    radius, then of its length."""
    out = {}
    curves = geometry.curves_as_drawn
    if geometry.precision is None and geometry.fit_errors is None:  # neither a rounding nor a band
        return {id(c): (None, None, None, None) for c in curves}
    # Each segment's grade rounding once (a curve's grade change takes the two either side), each
    # curve's PVI found once for its length and its radius.
    grades = [grade(geometry, i) for i in range(len(geometry.segments))]
    inner = len(geometry.pvis) - 1
    at = {pvi.station_m: k for k, pvi in reversed(list(enumerate(geometry.pvis)))}  # the first of equal stations
    bands = geometry.fit_errors is not None
    for c in curves:
        k = at.get(c.pvi_m)
        if k is None:  # a curve's PVI is one of them (else the nearest, as pvi_index finds it)
            k = pvi_index(geometry, c)
        before, after = (grades[k - 1], grades[k]) if 0 < k < inner else (None, None)
        change = None if before is None or after is None else before + after
        lr = _curve_length(geometry, c, k, change)
        out[id(c)] = (fitted.curve_radius(geometry, c) if bands else None, _curve_radius(geometry, c, k, change, lr),
                      fitted.curve_length(geometry, c) if bands else None, lr)
    return out
