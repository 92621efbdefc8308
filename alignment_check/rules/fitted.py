"""Uncertainty bands of values fitted from sampled points (DXF lines, dense surveys).

The fit's statistics (``Geometry.fit_errors``, from ``fit.errors``) give each fitted value its
standard error σ_q — the least-squares covariance of the grade line, σ²·(JᵀJ)⁻¹, scaled by the
points' own scatter σ about it — and its offset δ_q, how far the fit's value lies from the joint
least-squares solution. The band is

    ±(z·σ_q + |δ_q|),  z = Φ⁻¹(0.975) = 1.96,

so that it covers the true value about 95 % of the time (two-sided, normal: the estimate of a
least-squares fit of many points is normal to first order). Measured: 200 fits of a 42 m
curve under 5 mm noise scatter by ±0.95 m and the band (±1.9 m) covers the true length in
94 % of them (tests/test_bands.py). Values from PVI files have no band.
"""

from __future__ import annotations

from bisect import bisect_left
from functools import lru_cache
from operator import itemgetter

from ..model import Geometry, VerticalCurve

@lru_cache(maxsize=1)
def z95() -> float:
    """The two-sided 95 % quantile of the normal distribution (1.96): ``statistics`` (with
    ``random``, ``fractions``, ``decimal``) imported only where a fitted value has a band."""
    from statistics import NormalDist

    return NormalDist().inv_cdf(0.975)


def band(pair: tuple[float, float]) -> float:
    """The 95 % band [the value's unit] of a (standard error, offset) pair."""
    se, offset = pair
    return z95() * se + abs(offset)


def grade(geometry: Geometry, i: int) -> float | None:
    """Band of segment ``i``'s grade [fraction]."""
    e = geometry.fit_errors
    return None if e is None else band(e.grade[i])


def length(geometry: Geometry, i: int) -> float | None:
    """Band [m] of segment ``i``'s length (PVI to PVI)."""
    e = geometry.fit_errors
    return None if e is None else band(e.length_m[i])


def pvi_index(geometry: Geometry, c: VerticalCurve) -> int:
    """The index of the PVI of curve ``c`` among ``geometry.pvis`` (a curve's PVI is one of them)."""
    k = bisect_left(geometry.pvis, c.pvi_m, key=itemgetter(0))  # the PVIs in station order
    return k if k < len(geometry.pvis) and geometry.pvis[k].station_m == c.pvi_m else \
        min(range(len(geometry.pvis)), key=lambda j: abs(geometry.pvis[j].station_m - c.pvi_m))


def curve_length(geometry: Geometry, c: VerticalCurve) -> float | None:
    """Band [m] of a fitted curve's length (None for a drawn arc the drawing gives exactly)."""
    e = geometry.fit_errors
    return None if e is None else _curve_band(geometry, e.curve_length_m, pvi_index(geometry, c))


def curve_radius(geometry: Geometry, c: VerticalCurve) -> float | None:
    """Band [m] of a fitted curve's radius (None for a drawn arc the drawing gives exactly)."""
    e = geometry.fit_errors
    return None if e is None else _curve_band(geometry, e.curve_radius_m, pvi_index(geometry, c))


def _curve_band(geometry: Geometry, pairs, k: int) -> float | None:
    """The band of PVI ``k``'s curve value; None where it is a circular curve (only a drawn arc
    is one in a fit: ``fit.arcs``) whose band is nil (its scales given as options): the value is
    the drawing's, exact, as a PVI file's is."""
    b = band(pairs[k])
    return None if b == 0 and geometry.pvis[k].curve_type == "circular" else b


def average(geometry: Geometry, length_m: float) -> float | None:
    """Band [%] of an average grade over ``length_m`` [m]: its two ends' heights each within the
    largest band of a PVI's elevation (a window's ends lie between PVIs: the larger is taken)."""
    e = geometry.fit_errors
    if e is None:
        return None
    return 100 * 2 * max((band(p) for p in e.elevation_m), default=0.0) / length_m
