"""The grade line from PVIs: PVI-to-PVI grade segments, collinear PVIs merged, the curves' sides
(L = R·|Δg| where the file's length agrees with its radius), overlapping curves clipped as the grade
line has them, and the grade line as :class:`Piece` values.

Below both :mod:`.geometry` (which builds a profile's geometry) and :mod:`.fit` (which fits dense
points into PVIs and measures the grade line those PVIs make), so that neither imports the other's
helpers.
"""

from __future__ import annotations

import math

from .model import PVI, GradeSegment, Issue, Piece, Stationing, VerticalCurve
from .words import issue

#: Default grade tolerance [fraction] for merging PVIs and for the dense-point fit (0.05 %).
MERGE_TOLERANCE = 0.0005
#: Grade change [fraction] below which a PVI of a PVI file is collinear (0.002 %: what mm
#: elevations make of a straight grade over 100 m). Any larger change is a designer's PVI and is
#: judged: merging 3.00 % and 3.02 % into one 3.01 % chord would hide the 3.02 % stretch's limits.
PVI_MERGE_TOLERANCE = 0.00002
#: Shortest stretch [m] the dense-point fit accepts as a tangent.
MIN_TANGENT_M = 10.0


def grade_segments(pvis: list[PVI]) -> tuple[GradeSegment, ...]:
    """The grade segments PVI to PVI."""
    return tuple(GradeSegment.between(a.station_m, b.station_m, a.elevation_m, b.elevation_m)
                 for a, b in zip(pvis, pvis[1:]))


def merge_collinear(pvis: list[PVI], tol: float, issues: list[Issue], k=Stationing().show) -> list[PVI]:
    kept = [pvis[0]]
    for i in range(1, len(pvis) - 1):
        a, p, b = kept[-1], pvis[i], pvis[i + 1]
        g_in = (p.elevation_m - a.elevation_m) / (p.station_m - a.station_m)
        g_out = (b.elevation_m - p.elevation_m) / (b.station_m - p.station_m)
        if abs(g_out - g_in) < tol:
            issues.append(issue("PVI-MERGED", "pvi-merged", k(p.station_m), f"{100 * g_in:.3f}", f"{100 * g_out:.3f}",
                                f"{100 * tol:.3f}", location=p.location or k(p.station_m)))
            continue
        kept.append(p)
    kept.append(pvis[-1])
    return kept


#: Agreement at which a file's curve length and R·|Δg| are the same curve: 0.1 % (a circular
#: arc R·θ written for R·ω) or half a metre (a length written to the whole metre beside its
#: radius, as 纵坡竖曲线表 do), whichever is larger.
CURVE_AGREEMENT = 0.001
CURVE_AGREEMENT_M = 0.5


def curve_sides(pvis: list[PVI], segs: tuple[GradeSegment, ...], issues: list[Issue],
                 k=Stationing().show) -> list[tuple[float, float]]:
    """Curve lengths before/after each PVI [m], the curves the grade line is built from.

    JTG's curve length is L = R·ω (ω = |Δg|). A radius alone gives that length. A length and a
    radius together must agree with the grade change: where L and R·|Δg| (or, for a circular
    curve, its arc R·Δθ or horizontal extent R·Δsin θ) agree within :data:`CURVE_AGREEMENT` the
    curve is L = R·|Δg| (a circular
    curve written with its arc, 49.998 m for R 5000 m over 1 %, is the standard's 50 m);
    where they disagree the file's length is used (it fixes where the curve starts and ends),
    and an issue names the curve, the values and the radius that follows.
    """
    sides = []
    last = len(pvis) - 1
    for i, p in enumerate(pvis):
        if 0 < i < last:
            sides.append(with_radius(p, segs[i - 1].grade, segs[i].grade, issues, k) if p.radius_m
                         else (p.length_in_m, p.length_out_m))
        else:
            _end_curve(p, issues, k)
            sides.append((0.0, 0.0))
    return sides


def _end_curve(p: PVI, issues: list[Issue], k) -> None:
    """A curve at a profile end has no grade on its other side: it is ignored, and said so."""
    if p.length_in_m + p.length_out_m > 0 or p.radius_m:
        issues.append(issue("CURVE-AT-END", "curve-at-end", k(p.station_m), location=p.location))


def radius_agrees(p: PVI, g1: float, g2: float) -> bool:
    """Whether a PVI's curve length agrees with its radius and grade change: L = R·ω, or for a
    circular curve its arc R·Δθ or horizontal extent R·Δsin θ (θ = atan g), within
    :data:`CURVE_AGREEMENT` or :data:`CURVE_AGREEMENT_M` (all within a hair of each other for
    road grades)."""
    given = p.length_in_m + p.length_out_m
    t1, t2 = math.atan(g1), math.atan(g2)
    r = p.radius_m or 0.0  # called only for a PVI with a radius
    refs = (r * abs(g2 - g1), r * abs(t2 - t1), r * abs(math.sin(t2) - math.sin(t1)))
    return any(abs(given - ref) <= max(CURVE_AGREEMENT * ref, CURVE_AGREEMENT_M) for ref in refs)


def with_radius(p: PVI, g1: float, g2: float, issues: list[Issue], k) -> tuple[float, float]:
    """Curve lengths either side [m] for a PVI that gives a radius (and perhaps lengths)."""
    dg = abs(g2 - g1)
    standard = (p.radius_m or 0.0) * dg  # JTG: L = R·ω (called only for a PVI with a radius)
    given = p.length_in_m + p.length_out_m
    if given == 0:
        return standard / 2, standard / 2
    if radius_agrees(p, g1, g2):
        if p.length_in_m != p.length_out_m:  # a circle's tangents meet off its middle: as drawn
            return p.length_in_m, p.length_out_m
        return standard / 2, standard / 2
    issues.append(_inconsistent(p, dg, standard, k))
    return p.length_in_m, p.length_out_m


def _inconsistent(p: PVI, dg: float, standard_m: float, k) -> Issue:
    """The issue for a curve whose length disagrees with its radius and grade change ``dg``
    (R·|Δg| = ``standard_m``): the length is used."""
    given = p.length_in_m + p.length_out_m
    return issue("CURVE-INCONSISTENT", "curve-inconsistent", k(p.station_m), f"{given:.3f}", f"{p.radius_m:g}",
                 f"{100 * dg:.3f}", f"{standard_m:.3f}", f"{given / dg if dg else float('inf'):.1f}",
                 location=p.location or k(p.station_m), severity="warning")


def built_curves(pvis, segs, sides) -> tuple[VerticalCurve, ...]:
    """The curves as built: the radius is the one the grade line has (L/|Δg| for a symmetric
    curve; an unsymmetric curve's sharper side), whatever the file wrote beside the length."""
    out = []
    for i in range(1, len(pvis) - 1):
        lin, lout = sides[i]
        if lin + lout <= 0:
            continue
        p = pvis[i]
        g1, g2 = segs[i - 1].grade, segs[i].grade
        dg = g2 - g1
        if dg == 0:
            continue
        out.append(VerticalCurve(p.station_m, p.elevation_m, p.station_m - lin, p.station_m + lout,
                                 g1, g2, _built_radius(p, g1, g2, lin, lout), p.curve_type or "parabolic",
                                 "crest" if dg < 0 else "sag"))
    return tuple(out)


def _built_radius(p: PVI, g1: float, g2: float, lin: float, lout: float) -> float:
    """The radius [m] of the curve at ``p`` as the grade line has it (sides ``lin``, ``lout`` [m];
    grades g1 → g2, which differ)."""
    dg = abs(g2 - g1)
    if p.radius_m and p.curve_type == "circular" and radius_agrees(p, g1, g2):
        return p.radius_m  # the circle as designed (its length agrees; the grade line follows it)
    if lin != lout and lin > 0 and lout > 0:  # unsymmetric: its sharper side
        k1 = dg * lout / (lin * (lin + lout))
        k2 = dg * lin / (lout * (lin + lout))
        return 1.0 / max(k1, k2)
    return (lin + lout) / dg


def clip_sides(pvis, sides) -> list[tuple[float, float]]:
    """Curve sides as the grade line can have them: where the curves at a tangent's ends take
    more than its length, each gives up length in proportion, so that they meet."""
    lin = [s[0] for s in sides]
    lout = [s[1] for s in sides]
    for i in range(len(pvis) - 1):
        t = pvis[i + 1].station_m - pvis[i].station_m
        need = lout[i] + lin[i + 1]
        if need > t:
            lout[i] *= t / need
            lin[i + 1] *= t / need
    return list(zip(lin, lout))


def grade_pieces(pvis, segs, sides) -> tuple[Piece, ...]:
    """The grade line from clipped curve sides (:func:`clip_sides`)."""
    lin = [s[0] for s in sides]
    lout = [s[1] for s in sides]
    pieces: list[Piece] = []
    x = pvis[0].station_m
    z = pvis[0].elevation_m
    last = len(pvis) - 1
    for i in range(1, len(pvis)):  # the first PVI has no tangent before it and no curve
        p = pvis[i]
        g1 = segs[i - 1].grade
        bvc = p.station_m - lin[i]
        if bvc > x:
            pieces.append(Piece(x, bvc, z, g1, 0.0))
            z = p.elevation_m - g1 * lin[i]
            x = bvc
        if i < last and lin[i] + lout[i] > 0:
            g2 = segs[i].grade
            pieces += _curve_pieces(x, p, g1, g2, lin[i], lout[i])
            x = p.station_m + lout[i]
            z = p.elevation_m + g2 * lout[i]
    if pvis[-1].station_m > x:
        g = segs[-1].grade
        pieces.append(Piece(x, pvis[-1].station_m, z, g, 0.0))
    return tuple(pieces)


def _curve_pieces(x: float, p: PVI, g1: float, g2: float, l1: float, l2: float) -> list[Piece]:
    """The arcs of the curve at PVI ``p`` (sides l1, l2 [m]; starting at station x), grades g1 → g2."""
    dg = g2 - g1
    if l1 > 0 and l2 > 0:
        if l1 * (l1 + l2) == 0.0 or l2 * (l1 + l2) == 0.0:
            # sides so short (1e-218 m) that their curvature has no float: the grade line
            # kinks at the PVI, as such a curve does (it was a ZeroDivisionError)
            return []
        k1 = dg * l2 / (l1 * (l1 + l2))
        k2 = dg * l1 / (l2 * (l1 + l2))
        if k1 == k2:
            # A symmetric parabola is one arc through the PVI (the same curvature on both
            # sides): one piece, and the integrator's steps need not stop at the PVI.
            return [Piece(x, p.station_m + l2, p.elevation_m - g1 * l1, g1, k1)]
    else:  # a one-sided curve (only after clipping): one arc taking the whole change
        k1 = dg / l1 if l1 > 0 else 0.0
        k2 = dg / l2 if l2 > 0 else 0.0
    out = []
    if l1 > 0:
        out.append(Piece(x, p.station_m, p.elevation_m - g1 * l1, g1, k1))
    gm = g1 + k1 * l1
    if l2 > 0:
        out.append(Piece(p.station_m, p.station_m + l2, p.elevation_m + 0.5 * k1 * l1 * l1, gm, k2))
    return out
