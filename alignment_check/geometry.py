"""PVIs → grade segments, vertical curves and the grade line's pieces.

JTG D20-2017 measures a slope length horizontally between adjacent PVIs (变坡点), so a segment
runs PVI to PVI. PVIs whose grades in and out differ by less than ``merge_tolerance`` are
merged (reported), so a PVI string exported point by point still yields real slope lengths.

The finished grade line is also given as :class:`Piece` values (tangents and parabolic arcs)
for the simulator: a circular curve is replaced by the parabola of the same length, which at
road grades differs from the arc by far less than a millimetre.

Dense points (``Profile.kind == "points"``) are first fitted into PVIs by :mod:`.fit`,
imported only for them (numpy and the fit stay off a PVI file's start-up).
"""

from __future__ import annotations

from operator import itemgetter

from .gradeline import (MERGE_TOLERANCE, PVI_MERGE_TOLERANCE, built_curves, clip_sides, curve_sides,
                        grade_pieces, grade_segments, merge_collinear)
from .model import Geometry, Issue, Profile
from .words import issue

def build(profile: Profile, merge_tolerance: float | None = None) -> Geometry:
    """The geometry of a profile: merge near-collinear PVIs, derive curves, build the grade line."""
    issues: list[Issue] = []
    points = profile.kind == "points"
    pvis, xz = _fitted(profile, merge_tolerance, issues) if points else (list(profile.pvis), None)
    if merge_tolerance is None:
        merge_tolerance = MERGE_TOLERANCE if points else PVI_MERGE_TOLERANCE
    pvis = merge_collinear(pvis, merge_tolerance, issues, profile.stationing.show)
    carried: dict = {}
    if points and profile.drawn_arcs:
        from .fit.arcs import with_arcs

        pvis, carried = with_arcs(pvis, profile.drawn_arcs, issues, profile.stationing.show)
    segments = grade_segments(pvis)
    drawn = curve_sides(pvis, segments, issues, profile.stationing.show)
    sides = clip_sides(pvis, drawn)  # overlapping curves: as the grade line has them (VC-OVERLAP: as drawn)
    curves = built_curves(pvis, segments, sides)
    shortened = _shortened_at(pvis, drawn, sides)
    drawn_curves = curves if not shortened else built_curves(pvis, segments, drawn)
    if shortened:
        at = [profile.stationing.show(pvis[i].station_m) for i in shortened]
        issues.append(issue("CURVES-SHORTENED", "curves-shortened", ", ".join(at), location=at[0]))
    pieces = grade_pieces(pvis, segments, sides)
    deviation = errors = None
    if xz is not None:
        from .fit import grade_line_deviation_m
        from .fit.errors import standard_errors

        deviation = grade_line_deviation_m(pieces, xz[:, 0], xz[:, 1])
        errors = standard_errors(pvis, xz[:, 0], xz[:, 1])
        if carried:
            from .fit.arcs import with_arc_bands

            errors = with_arc_bands(errors, carried)
    return Geometry(tuple(pvis), segments, curves, pieces, tuple(issues), deviation, tuple(drawn), drawn_curves,
                    errors, None if points else profile.precision,
                    tuple(pvis[i].station_m for i in shortened))


#: Relative to the profile's largest station: how far curves may overrun each other and still
#: only meet end to end (the float noise of a unit conversion: 1131+00 ft is 34 473.88 m to
#: ~1e-11 m; a drawn overlap is never below a micrometre).
_FLOAT_NOISE = 1e-12


def _shortened_at(pvis, drawn, sides) -> list[int]:
    """The PVIs whose curves the grade line shortens (curves that overlap: the simulation has
    them meet; VC-R and VC-L judge them as drawn, VC-OVERLAP reports the overlap), beyond the
    float noise of curves that meet end to end."""
    if sides == drawn:
        return []
    noise_m = _FLOAT_NOISE * max(1.0, *(abs(p.station_m) for p in pvis))
    return [i for i, (d, s) in enumerate(zip(drawn, sides)) if abs(d[0] - s[0]) > noise_m or abs(d[1] - s[1]) > noise_m]


def _fitted(profile: Profile, merge_tolerance: float | None, issues: list[Issue]):
    """Dense points fitted into PVIs (the fit's issues added to ``issues``), and the points as an
    array of (station, elevation) rows."""
    import numpy as np

    from .fit import fit_points  # only dense points need the fit (and numpy)

    xz = np.array(list(map(itemgetter(0, 1), profile.pvis)))  # (station, elevation) of each point
    pvis, fit_issues = fit_points(xz[:, 0].copy(), xz[:, 1].copy(), merge_tolerance or MERGE_TOLERANCE)
    issues += fit_issues
    return pvis, xz


