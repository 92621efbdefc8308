"""Fitted curves that a drawing draws as circular arcs: carried with the arc's radius.

A drawn circular arc (an ARC, a bulge) is sampled into points like any line and fitted as
tangents and symmetric parabolas, but the drawing gives it exactly: the standard's R of a
circular vertical curve is the arc's radius, while the parabola with the arc's end points and
tangents has R·cos θ (θ = atan g) and a least-squares parabola through its points lies between
(R 1398.98 m for a 1400 m arc over ±5 %). So a fitted curve whose tangents are the arc's (its
PVI where the arc's end tangents meet, its grades the arc's end grades) takes the arc's radius
as a circular curve (``PVI.radius_m``, ``curve_type`` ``circular``: the path a LandXML
``CircCurve`` or a .zdm radius takes), and its radius's and length's bands are the drawing's
(its scales' bands, ``DrawnArc.radius_band_m``), not the fit's parabola-versus-arc offset.
"""

from __future__ import annotations

from ..gradeline import MERGE_TOLERANCE, radius_agrees
from ..model import PVI, DrawnArc, FitErrors, Issue
from ..words import issue

#: How far [m] a fitted PVI may lie from where a drawn arc's end tangents meet and be its curve
#: (the fitted tangents are the drawn lines: they meet within a millimetre in a clean drawing).
PVI_NEAR_M = 0.5


def with_arcs(pvis: list[PVI], arcs: tuple[DrawnArc, ...], issues: list[Issue],
              show) -> tuple[list[PVI], dict[int, tuple[DrawnArc, float]]]:
    """The PVIs with each fitted curve that is a drawn arc carrying the arc's radius, and for
    each such PVI (by index) its arc and the grade change; a DXF-ARC note per curve."""
    out = list(pvis)
    carried: dict[int, tuple[DrawnArc, float]] = {}
    for k in range(1, len(pvis) - 1):
        p = pvis[k]
        if p.length_in_m + p.length_out_m <= 0:
            continue
        g1 = (p.elevation_m - pvis[k - 1].elevation_m) / (p.station_m - pvis[k - 1].station_m)
        g2 = (pvis[k + 1].elevation_m - p.elevation_m) / (pvis[k + 1].station_m - p.station_m)
        arc = _arc_of(p, g1, g2, arcs)
        if arc is None:
            continue
        drawn = p._replace(radius_m=arc.radius_m, curve_type="circular")
        if not radius_agrees(drawn, g1, g2):
            continue
        out[k] = drawn
        carried[k] = (arc, abs(g2 - g1))
        fitted_r = (p.length_in_m + p.length_out_m) / abs(g2 - g1)
        issues.append(issue("DXF-ARC", "dxf-arc", show(p.station_m), f"{arc.radius_m:.3f}",
                            f"{fitted_r:.2f}", f"{arc.radius_band_m:.3f}", location=arc.location))
    return out, carried


def _arc_of(p: PVI, g1: float, g2: float, arcs: tuple[DrawnArc, ...]) -> DrawnArc | None:
    """The drawn arc whose end tangents are the fitted curve's (grades within the fit's merge
    tolerance, meeting within :data:`PVI_NEAR_M` of its PVI), or None."""
    for a in arcs:
        if (abs(a.pvi_m - p.station_m) <= PVI_NEAR_M and abs(a.grade_in - g1) <= MERGE_TOLERANCE
                and abs(a.grade_out - g2) <= MERGE_TOLERANCE):
            return a
    return None


def with_arc_bands(errors: FitErrors, carried: dict[int, tuple[DrawnArc, float]]) -> FitErrors:
    """The fit's errors with each drawn arc's radius band (and its length's, L = R·|Δg|) the
    drawing's: (0, band) pairs, a band of exactly the drawing's."""
    if not carried:
        return errors
    radius = list(errors.curve_radius_m)
    length = list(errors.curve_length_m)
    for k, (arc, dg) in carried.items():
        radius[k] = (0.0, arc.radius_band_m)
        length[k] = (0.0, arc.radius_band_m * dg)
    return errors._replace(curve_radius_m=tuple(radius), curve_length_m=tuple(length))
