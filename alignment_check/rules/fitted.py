"""Uncertainties of values fitted from sampled points (DXF lines, dense surveys).

The fit's true largest vertical deviation ``e`` = ``Geometry.fit_deviation_m`` bounds how far
each fitted tangent can lie from the points' own line. From it, to first order:

- a grade over a segment of length L: ±2e/L (both ends moved by e in opposite senses);
- a PVI's station, the intersection of two tangents whose grades differ by Δg: ±e/|Δg|, so a
  segment's length ±(e/|Δg₁| + e/|Δg₂|) (the profile's ends are the data's ends: exact);
- a parabola's length L = 8E/|Δg| (E its external distance): ±8e/|Δg|; its radius ±8e/Δg².

Each band is taken twice (:data:`SAFETY`): the fit may trade an error in one value against its
neighbours (a curve's length against its tangents), so the largest deviation can be as small as
half what the first-order relation says (measured: a parabola fitted to a drawn circular arc is
60 m ± 0.12 m at a deviation that gives ±0.1 m). The bands are the values' uncertainty in the
findings; values from PVI files have none.
"""

from __future__ import annotations

from ..model import Geometry, VerticalCurve

#: The factor on the first-order bands (see above).
SAFETY = 2.0


def grade(geometry: Geometry, i: int) -> float | None:
    """Uncertainty of segment ``i``'s grade [fraction]."""
    e = geometry.fit_deviation_m
    return None if e is None else SAFETY * 2 * e / geometry.segments[i].length_m


def _pvi_station(geometry: Geometry, e: float, i: int) -> float:
    """Uncertainty [m] of PVI ``i``'s station (0 at the profile's ends) for a deviation ``e`` [m]."""
    segs = geometry.segments
    if i <= 0 or i >= len(segs):
        return 0.0
    dg = abs(segs[i].grade - segs[i - 1].grade)
    return e / dg if dg > 0 else 0.0


def length(geometry: Geometry, i: int) -> float | None:
    """Uncertainty [m] of segment ``i``'s length (PVI to PVI)."""
    e = geometry.fit_deviation_m
    if e is None:
        return None
    return SAFETY * (_pvi_station(geometry, e, i) + _pvi_station(geometry, e, i + 1))


def curve_length(geometry: Geometry, c: VerticalCurve) -> float | None:
    """Uncertainty [m] of a fitted curve's length."""
    e = geometry.fit_deviation_m
    dg = abs(c.grade_out - c.grade_in)
    return None if e is None or dg == 0 else SAFETY * 8 * e / dg


def curve_radius(geometry: Geometry, c: VerticalCurve) -> float | None:
    """Uncertainty [m] of a fitted curve's radius."""
    u = curve_length(geometry, c)
    return None if u is None else u / abs(c.grade_out - c.grade_in)
