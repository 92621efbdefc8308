"""PVIs → grade segments and vertical curves; dense points → tangents joined by curves.

JTG D20-2017 measures a slope length horizontally between adjacent PVIs (变坡点), so a segment
runs PVI to PVI. PVIs whose grades in and out differ by less than ``merge_tolerance`` are
merged (reported), so a PVI string exported point by point still yields real slope lengths.

The finished grade line is also given as :class:`Piece` values (tangents and parabolic arcs)
for the simulator: a circular curve is replaced by the parabola of the same length, which at
road grades differs from the arc by far less than a millimetre.
"""

from __future__ import annotations

import bisect
import math
from operator import itemgetter

from .model import PVI, Geometry, GradeSegment, Issue, Piece, Profile, VerticalCurve
from .stations import format_k, shown_k

#: Default grade tolerance [fraction] for merging PVIs and for the dense-point fit (0.05 %).
MERGE_TOLERANCE = 0.0005
#: Grade change [fraction] below which a PVI of a PVI file is collinear (0.002 %: what mm
#: elevations make of a straight grade over 100 m). Any larger change is a designer's PVI and is
#: judged: merging 3.00 % and 3.02 % into one 3.01 % chord would hide the 3.02 % stretch's limits.
PVI_MERGE_TOLERANCE = 0.00002
#: Shortest stretch [m] the dense-point fit accepts as a tangent.
MIN_TANGENT_M = 10.0


def build(profile: Profile, merge_tolerance: float | None = None) -> Geometry:
    """The geometry of a profile: merge near-collinear PVIs, derive curves, build the grade line."""
    issues: list[Issue] = []
    pvis = list(profile.pvis)
    xz = None
    if profile.kind == "points":
        import numpy as np

        xz = np.array(list(map(itemgetter(0, 1), pvis)))  # (station, elevation) of each point
        pvis, fit_issues = fit_points(xz[:, 0].copy(), xz[:, 1].copy(), merge_tolerance or MERGE_TOLERANCE)
        issues += fit_issues
    def k(station_m: float) -> str:  # messages show the stations the drawings show
        return shown_k(station_m, profile.station_equations)

    if merge_tolerance is None:
        merge_tolerance = MERGE_TOLERANCE if profile.kind == "points" else PVI_MERGE_TOLERANCE
    pvis = _merge(pvis, merge_tolerance, issues, k)
    segments = tuple(GradeSegment.between(a.station_m, b.station_m, a.elevation_m, b.elevation_m)
                     for a, b in zip(pvis, pvis[1:]))
    drawn = _curve_sides(pvis, segments, issues, k)
    sides = _clip(pvis, drawn)  # overlapping curves: as the grade line has them (VC-OVERLAP: as drawn)
    curves = _curves(pvis, segments, sides)
    pieces = _pieces(pvis, segments, sides)
    deviation = None if xz is None else grade_line_deviation_m(pieces, xz[:, 0], xz[:, 1])
    return Geometry(tuple(pvis), segments, curves, pieces, tuple(issues), deviation, tuple(drawn))


def grade_line_deviation_m(pieces, x, z) -> float:
    """The largest vertical distance [m] between the grade line (``pieces``) and points (x, z)."""
    import numpy as np

    starts = np.array([p.start_m for p in pieces])
    j = np.clip(np.searchsorted(starts, x, side="right") - 1, 0, len(pieces) - 1)
    s0 = starts[j]
    z0 = np.array([p.z0_m for p in pieces])[j]
    g0 = np.array([p.g0 for p in pieces])[j]
    k = np.array([p.k_per_m for p in pieces])[j]
    d = x - s0
    return float(np.max(np.abs(z - (z0 + g0 * d + 0.5 * k * d * d)))) if len(x) else 0.0


def _merge(pvis: list[PVI], tol: float, issues: list[Issue], k=format_k) -> list[PVI]:
    kept = [pvis[0]]
    for i in range(1, len(pvis) - 1):
        a, p, b = kept[-1], pvis[i], pvis[i + 1]
        g_in = (p.elevation_m - a.elevation_m) / (p.station_m - a.station_m)
        g_out = (b.elevation_m - p.elevation_m) / (b.station_m - p.station_m)
        if abs(g_out - g_in) < tol:
            issues.append(Issue("PVI-MERGED", f"PVI at {k(p.station_m)} merged: grades "
                                f"{100 * g_in:.3f} % and {100 * g_out:.3f} % differ by less than "
                                f"{100 * tol:.3f} %", p.location or k(p.station_m), "info"))
            continue
        kept.append(p)
    kept.append(pvis[-1])
    return kept


#: Agreement at which a file's curve length and R·|Δg| are the same curve: 0.1 % (a circular
#: arc R·θ written for R·ω) or half a metre (a length written to the whole metre beside its
#: radius, as 纵坡竖曲线表 do), whichever is larger.
CURVE_AGREEMENT = 0.001
CURVE_AGREEMENT_M = 0.5


def _curve_sides(pvis: list[PVI], segs: tuple[GradeSegment, ...], issues: list[Issue],
                 k=format_k) -> list[tuple[float, float]]:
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
    for i, p in enumerate(pvis):
        lin, lout = p.length_in_m, p.length_out_m
        if i == 0 or i == len(pvis) - 1:
            if lin + lout > 0 or p.radius_m:
                issues.append(Issue("CURVE-AT-END", f"vertical curve at the profile end {k(p.station_m)} "
                                    "ignored (no grade on its other side)", p.location, "info"))
            sides.append((0.0, 0.0))
            continue
        if p.radius_m:
            lin, lout = _with_radius(p, segs[i - 1].grade, segs[i].grade, issues, k)
        sides.append((lin, lout))
    return sides


def _radius_agrees(p: PVI, g1: float, g2: float) -> bool:
    """Whether a PVI's curve length agrees with its radius and grade change: L = R·ω, or for a
    circular curve its arc R·Δθ or horizontal extent R·Δsin θ (θ = atan g), within
    :data:`CURVE_AGREEMENT` or :data:`CURVE_AGREEMENT_M` (all within a hair of each other for
    road grades)."""
    given = p.length_in_m + p.length_out_m
    t1, t2 = math.atan(g1), math.atan(g2)
    refs = (p.radius_m * abs(g2 - g1), p.radius_m * abs(t2 - t1), p.radius_m * abs(math.sin(t2) - math.sin(t1)))
    return any(abs(given - ref) <= max(CURVE_AGREEMENT * ref, CURVE_AGREEMENT_M) for ref in refs)


def _with_radius(p: PVI, g1: float, g2: float, issues: list[Issue], k) -> tuple[float, float]:
    """Curve lengths either side [m] for a PVI that gives a radius (and perhaps lengths)."""
    dg = abs(g2 - g1)
    standard = p.radius_m * dg  # JTG: L = R·ω
    given = p.length_in_m + p.length_out_m
    if given == 0:
        return standard / 2, standard / 2
    if _radius_agrees(p, g1, g2):
        if p.length_in_m != p.length_out_m:  # a circle's tangents meet off its middle: as drawn
            return p.length_in_m, p.length_out_m
        return standard / 2, standard / 2
    issues.append(Issue("CURVE-INCONSISTENT", f"vertical curve at {k(p.station_m)}: length {given:.3f} m, radius "
                        f"{p.radius_m:g} m and grade change {100 * dg:.3f} % disagree (R·|Δg| = {standard:.3f} m): "
                        f"the length is used, so the curve checked and simulated has R = "
                        f"{given / dg if dg else float('inf'):.1f} m", p.location or k(p.station_m), "warning"))
    return p.length_in_m, p.length_out_m


def _curves(pvis, segs, sides) -> tuple[VerticalCurve, ...]:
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
        if p.radius_m and p.curve_type == "circular" and _radius_agrees(p, g1, g2):
            radius = p.radius_m  # the circle as designed (its length agrees; the grade line follows it)
        elif lin != lout and lin > 0 and lout > 0:
            k1 = abs(dg) * lout / (lin * (lin + lout))
            k2 = abs(dg) * lin / (lout * (lin + lout))
            radius = 1.0 / max(k1, k2)
        else:
            radius = (lin + lout) / abs(dg)
        out.append(VerticalCurve(p.station_m, p.elevation_m, p.station_m - lin, p.station_m + lout,
                                 g1, g2, radius, p.curve_type or "parabolic", "crest" if dg < 0 else "sag"))
    return tuple(out)


def _clip(pvis, sides) -> list[tuple[float, float]]:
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


def _pieces(pvis, segs, sides) -> tuple[Piece, ...]:
    """The grade line from clipped curve sides (:func:`_clip`)."""
    lin = [s[0] for s in sides]
    lout = [s[1] for s in sides]
    pieces: list[Piece] = []
    x = pvis[0].station_m
    z = pvis[0].elevation_m
    for i in range(len(pvis)):
        p = pvis[i]
        if i > 0:
            g1 = segs[i - 1].grade
            bvc = p.station_m - lin[i]
            if bvc > x:
                pieces.append(Piece(x, bvc, z, g1, 0.0))
                z = p.elevation_m - g1 * lin[i]
                x = bvc
        if 0 < i < len(pvis) - 1 and lin[i] + lout[i] > 0:
            g1, g2 = segs[i - 1].grade, segs[i].grade
            dg = g2 - g1
            l1, l2 = lin[i], lout[i]
            if l1 > 0 and l2 > 0:
                k1 = dg * l2 / (l1 * (l1 + l2))
                k2 = dg * l1 / (l2 * (l1 + l2))
            else:  # a one-sided curve (only after clipping): one arc taking the whole change
                k1 = dg / l1 if l1 > 0 else 0.0
                k2 = dg / l2 if l2 > 0 else 0.0
            if l1 > 0 and l2 > 0 and k1 == k2:
                # A symmetric parabola is one arc through the PVI (the same curvature on both
                # sides): one piece, and the integrator's steps need not stop at the PVI.
                pieces.append(Piece(x, p.station_m + l2, p.elevation_m - g1 * l1, g1, k1))
            else:
                if l1 > 0:
                    pieces.append(Piece(x, p.station_m, p.elevation_m - g1 * l1, g1, k1))
                gm = g1 + k1 * l1
                if l2 > 0:
                    pieces.append(Piece(p.station_m, p.station_m + l2, p.elevation_m + 0.5 * k1 * l1 * l1, gm, k2))
            x = p.station_m + l2
            z = p.elevation_m + g2 * l2
    if pvis[-1].station_m > x:
        g = segs[-1].grade
        pieces.append(Piece(x, pvis[-1].station_m, z, g, 0.0))
    return tuple(pieces)


# --- dense points -------------------------------------------------------------------------

def fit_points(x, z, tol: float = MERGE_TOLERANCE,
               min_tangent_m: float = MIN_TANGENT_M) -> tuple[list[PVI], list[Issue]]:
    """Fit dense (sampled or surveyed) points as tangents joined by symmetric parabolic curves.

    1. The elevation noise is estimated from second differences (robust: median absolute
       deviation), and a line tolerance ``eps`` set at four times it (at least 2 mm).
    2. Greedy maximal runs of points that a least-squares line fits within ``eps``.
    3. A run may be a tangent if it has five points, is at least ``min_tangent_m`` long and a
       parabola fitted to it bows less than ``0.75·eps`` (a run inside a curve bows about
       1.5·eps by construction). The long ones are taken first; a shorter one is added only
       where the tangents-and-curve model of a gap misses its points by more than 2·eps.
    4. Adjacent tangents whose grades differ by less than ``tol`` are one tangent.
    5. Each PVI is the intersection of adjacent tangent lines; the curve length is the
       least-squares fit of a symmetric parabola to the points between them.
    6. The grade line is built from the PVIs as ``build`` builds it, and its largest vertical
       distance from the points measured as ``build`` measures ``fit_deviation_m``. Where it
       misses by more than 2·eps, the fit refines: at the ends, the longest straight stretch
       ending there becomes a tangent (a short end tangent beyond a curve near the end has too
       few points for step 3: a 12 m tangent sampled every 5 m); elsewhere, the best of the
       straight runs of three or more points in the gap around the worst miss (a small grade
       change, a short tangent between curves). A refinement is kept only where it brings the
       grade line closer to the points. The FITTED issue states the true deviation.
    """
    import numpy as np  # only the dense-point fit needs numpy (start-up time)

    issues: list[Issue] = []
    if len(x) < 3:
        return [PVI(float(a), float(b)) for a, b in zip(x, z)], issues
    x0, z0 = x, z  # the points as given: the deviation is measured on them, as build does
    x, z = _resampled(np, x, z, issues)
    n = len(x)
    d2 = z[2:] - 2 * z[1:-1] + z[:-2]
    sigma = 1.4826 * _median(np, np.abs(d2 - _median(np, d2))) / math.sqrt(6.0)
    eps = max(4.0 * sigma, 0.002)
    runs = _runs(x, z, eps)
    candidates = [run for run in _straight_runs(x, z, runs, eps, min_tangent_m) if run is not None]
    if not candidates:
        issues.append(Issue("FIT-NO-TANGENT", "no straight stretch found in the points: kept as a polyline",
                            "", "warning"))
        return [PVI(float(x[i]), float(z[i])) for i in [r[0] for r in runs] + [n - 1]], issues
    fit = _Fit(np, x, z, eps, tol, candidates)
    # Coarse to fine: start from the long tangents (the gaps filled as step 3 says).
    long_m = max(6 * min_tangent_m, 60.0)
    chosen = [c for c in candidates if x[c[1]] - x[c[0]] >= long_m] or [max(candidates, key=lambda c: x[c[1]] - x[c[0]])]
    pvis, merged, miss, refined = _refine(np, fit, chosen, x0, z0, runs)
    worst = int(np.argmax(miss))
    deviation = float(miss[worst])
    issues.append(Issue("FITTED", f"{n} points fitted as {len(merged)} tangents and {len(pvis) - 2} vertical "
                        f"curves (line tolerance {1000 * eps:.1f} mm; the fitted grade line is within "
                        f"{1000 * deviation:.1f} mm of the points"
                        + (f" after {refined} refinement(s)" if refined else "") + ")", "", "info"))
    if deviation > 2 * eps:
        issues.append(Issue("FIT-DEVIATION", f"the fitted grade line misses the points by up to {1000 * deviation:.1f} mm "
                            f"(more than twice the line tolerance) near station {float(x0[worst]):.1f} m: values "
                            "fitted there are uncertain", "", "warning"))
    return pvis, issues


#: Rounds of refitting the tangents on the points between the curves found (a tangent refitted
#: on points reaching into a curve tilts; each round moves the curve ends closer to the truth).
#: One round, as before the refinements came: three cost the 20 000-point benchmark 15 % more
#: instructions (2.86 → 3.28 G) for no test or benchmark the first round does not already pass;
#: where the line still misses the points, the refinements below (and the uncertainty bands of
#: the values fitted) take over.
REFITS = 1
#: Refinement rounds at most (each adds one tangent where the grade line misses the points).
MAX_REFINEMENTS = 12
#: A refinement is kept where it brings the largest miss below this fraction of what it was.
REFINE_GAIN = 0.8


def _resampled(np, x, z, issues):
    """Drawn lines mix long straight spans (two vertices) with finely sampled arcs: resampled
    uniformly, so that tangents carry points the line fit can count."""
    spacing = np.diff(x)
    median = _median(np, spacing)
    if spacing.max() <= 3 * median:
        return x, z
    step = min(max(median, 0.5), 5.0)
    xr = np.arange(x[0], x[-1], step)
    xr = np.append(xr, x[-1]) if x[-1] - xr[-1] > 1e-9 else xr
    issues.append(Issue("RESAMPLED", f"unevenly spaced points resampled every {step:.2f} m before fitting", "", "info"))
    return xr, np.interp(xr, x, z)


def _refine(np, fit, chosen, x0, z0, runs):
    """(PVIs, merged tangent runs, misses [m], refinements made): the fit of ``chosen``, refined
    while the grade line misses a point by more than 2·eps (step 6 of ``fit_points``)."""
    chosen, pvis, merged = fit.solve(chosen)
    pvis = _polish(np, pvis, x0, z0, fit.eps)
    miss = _misses(np, pvis, x0, z0, fit.tol)
    refined = 0
    for _ in range(MAX_REFINEMENTS):
        worst = int(np.argmax(miss))
        if miss[worst] <= 2 * fit.eps:
            break
        for extra in fit.refinements(chosen, merged, float(x0[worst]), runs):
            chosen2, pvis2, merged2 = fit.solve(chosen + [extra])
            pvis2 = _polish(np, pvis2, x0, z0, fit.eps)
            miss2 = _misses(np, pvis2, x0, z0, fit.tol)
            # Kept where the worst point comes clearly closer and no point goes farther than
            # the worst was (the other end of the profile may miss as much, refined next).
            if miss2[worst] <= REFINE_GAIN * miss[worst] and miss2.max() <= miss[worst]:
                chosen, pvis, merged, miss = chosen2, pvis2, merged2, miss2
                refined += 1
                break
        else:
            break  # nothing brings the grade line closer
    return pvis, merged, miss, refined


#: The joint polish (``_polish``) runs on fits of at most this many PVIs, on at most this many
#: of the points (evenly chosen): its Jacobian has a column per parameter and a row per point.
POLISH_MAX_PVIS = 60
POLISH_POINTS = 4000


def _polish(np, pvis, x, z, eps, iterations: int = 8):
    """The PVIs (stations, elevations, curve lengths; the end elevations) adjusted together by
    damped Gauss-Newton on the least-squares misses of the grade line, where it misses a point
    by more than 2·eps. The fit finds each tangent from a run of points and each curve length
    given those lines; a run reaching into a flat curve tilts its line, and that error no
    curve length undoes (a 276 m curve missed by 5 mm). Steps that would reorder the PVIs or
    not lower the squared misses are refused, and the result is kept only where it brings
    every (chosen) point within 2·eps."""
    if len(pvis) < 3 or len(pvis) > POLISH_MAX_PVIS:
        return pvis
    every = max(1, -(-len(x) // POLISH_POINTS))  # (np.unique would import numpy.ma: 15 ms)
    idx = np.append(np.arange(0, len(x) - 1, every), len(x) - 1)
    xs, zs = x[idx], z[idx]

    def misses(p):
        pv = _from_params(p, pvis)
        if pv is None:
            return None
        segs = tuple(GradeSegment.between(a.station_m, b.station_m, a.elevation_m, b.elevation_m)
                     for a, b in zip(pv, pv[1:]))
        return zs - _grade_line(np, _pieces(pv, segs, _curve_sides(pv, segs, [])), xs)

    p = np.array([pvis[0].elevation_m] + [v for q in pvis[1:-1] for v in (q.station_m, q.elevation_m,
                                                                           q.curve_length_m)] + [pvis[-1].elevation_m])
    r = misses(p)
    if r is None or np.abs(r).max() <= 2 * eps:
        return pvis
    for _ in range(iterations):
        step = np.linalg.lstsq(_jacobian(np, misses, p, r), -r, rcond=None)[0]
        for damp in (1.0, 0.5, 0.25, 0.125):
            r2 = misses(p + damp * step)
            if r2 is not None and float(r2 @ r2) < float(r @ r):
                p, r = p + damp * step, r2
                break
        else:
            break  # no step lowers the misses: as good as it gets
        if np.abs(r).max() <= eps / 2:
            break
    # Kept only where the polished grade line lies on the points (within 2·eps): a drawn curve
    # that is no parabola would otherwise tilt the tangents around it to spread its misses.
    return _from_params(p, pvis) if np.abs(r).max() <= 2 * eps else pvis


def _jacobian(np, misses, p, r):
    """Forward differences of the misses in each parameter (a column of zeros where a step would
    reorder the PVIs)."""
    jac = np.empty((len(r), len(p)))
    for j in range(len(p)):
        h = 1e-6 * max(1.0, abs(p[j]))
        q = p.copy()
        q[j] += h
        rq = misses(q)
        jac[:, j] = 0.0 if rq is None else (rq - r) / h
    return jac


def _from_params(p, pvis):
    """PVIs from the polish's parameters, or None where the stations would not increase (or a
    curve length turn negative)."""
    out = [pvis[0]._replace(elevation_m=float(p[0]))]
    for k, q in enumerate(pvis[1:-1]):
        s, zp, length = (float(v) for v in p[1 + 3 * k:4 + 3 * k])
        if length < 0 or s <= out[-1].station_m + 1e-3:
            return None
        out.append(q._replace(station_m=s, elevation_m=zp, length_in_m=length / 2, length_out_m=length / 2))
    if pvis[-1].station_m <= out[-1].station_m + 1e-3:
        return None
    out.append(pvis[-1]._replace(elevation_m=float(p[-1])))
    return out


def _misses(np, pvis, x, z, tol):
    """The vertical distances [m] of the points (x, z) from the grade line ``build`` makes from
    ``pvis`` (its own merge, curve sides and pieces; their largest is ``fit_deviation_m``)."""
    kept = _merge(list(pvis), tol, [])
    segs = tuple(GradeSegment.between(a.station_m, b.station_m, a.elevation_m, b.elevation_m)
                 for a, b in zip(kept, kept[1:]))
    pieces = _pieces(kept, segs, _curve_sides(kept, segs, []))
    return np.abs(z - _grade_line(np, pieces, x))


def _grade_line(np, pieces, x):
    """Elevations of the grade line at stations x (as ``grade_line_deviation_m`` evaluates it)."""
    starts = np.array([p.start_m for p in pieces])
    j = np.clip(np.searchsorted(starts, x, side="right") - 1, 0, len(pieces) - 1)
    d = x - starts[j]
    z0 = np.array([p.z0_m for p in pieces])[j]
    g0 = np.array([p.g0 for p in pieces])[j]
    k = np.array([p.k_per_m for p in pieces])[j]
    return z0 + g0 * d + 0.5 * k * d * d


class _Fit:
    """The state of one dense-point fit: the points, the tolerance, the tangent candidates and
    the caches of lines and gap residuals (a run meets many neighbours)."""

    def __init__(self, np, x, z, eps, tol, candidates):
        self.np, self.x, self.z, self.eps, self.tol = np, x, z, eps, tol
        self.candidates = sorted(candidates)
        self.starts = [c[0] for c in self.candidates]
        self.memo: dict = {}
        self.line_memo: dict = {}

    def line(self, i0, i1):
        """The least-squares line of points i0..i1 (cached)."""
        ln = self.line_memo.get((i0, i1))
        if ln is None:
            ln = self.line_memo[(i0, i1)] = _line(self.x, self.z, i0, i1)
        return ln

    @staticmethod
    def key(a, b):
        return (a[0], a[1], b[0], b[1])

    def gaps(self, pairs):
        """Worst misses [m] of the tangents-and-curve model between tangent runs (a, b), for
        every pair not yet known, in one pass (cached)."""
        todo = list({self.key(a, b): (a, b) for a, b in pairs if self.key(a, b) not in self.memo}.items())
        for k, value in zip([k for k, _ in todo], _gap_residuals(self.x, self.z, [ab for _, ab in todo], self.line)):
            self.memo[k] = value

    def inside(self, a, b, chosen_set, pool=None):
        """The candidates between tangent runs a and b, not chosen."""
        if pool is None:
            lo_k = bisect.bisect_left(self.starts, a[1])
            pool = self.candidates[lo_k:bisect.bisect_right(self.starts, b[0])]
        return [c for c in pool if c[0] >= a[1] and c[1] <= b[0] and tuple(c) not in chosen_set]

    def fill_gaps(self, chosen):
        """Where the model of a gap misses its points by more than 2·eps, add the candidate
        inside that best explains it (the smaller worst residual either side); until none."""
        while True:
            chosen = sorted(set(map(tuple, chosen)))
            chosen_set = set(chosen)
            merged, merged_lines = _merge_tangents(chosen, self.tol, self.line, self.x, 2 * self.eps)
            open_gaps = [(a, b, ins) for a, b in zip(merged, merged[1:]) if (ins := self.inside(a, b, chosen_set))]
            self.gaps([(a, b) for a, b, _ in open_gaps])
            missing = [(a, b, ins) for a, b, ins in open_gaps if self.memo[self.key(a, b)] > 2 * self.eps]
            self.gaps([pair for a, b, ins in missing for c in ins for pair in ((a, c), (c, b))])
            for a, b, ins in missing:
                chosen.append(tuple(min(ins, key=lambda c: max(self.memo[self.key(a, c)], self.memo[self.key(c, b)]))))
            ends = self.end_candidates(merged, merged_lines, chosen_set)
            chosen += ends
            if not missing and not ends:
                return chosen, merged, merged_lines

    def end_candidates(self, merged, merged_lines, chosen_set):
        """The candidate nearest each end of the profile where the first (last) tangent, extended
        to that end, misses the points beyond it by more than 2·eps: a profile's ends are gaps
        too (a curve may run from the last long tangent almost to the end)."""
        x, z, out = self.x, self.z, []
        for first in (True, False):
            run, (g, c, xm) = (merged[0], merged_lines[0]) if first else (merged[-1], merged_lines[-1])
            sl = slice(0, run[0] + 1) if first else slice(run[1], len(x))
            if len(x[sl]) < 2 or float(self.np.abs(z[sl] - c - g * (x[sl] - xm)).max()) <= 2 * self.eps:
                continue
            pool = [t for t in self.candidates if (t[1] <= run[0] if first else t[0] >= run[1])
                    and tuple(t) not in chosen_set]
            if pool:
                out.append(tuple(pool[0] if first else pool[-1]))
        return out

    def solve(self, chosen):
        """(chosen runs, PVIs, merged tangent runs) of a set of tangent runs."""
        chosen, merged, merged_lines = self.fill_gaps(list(chosen))
        return chosen, _assemble(self.np, self.x, self.z, merged, merged_lines), merged

    def refinements(self, chosen, merged, worst_x, runs):
        """Tangent runs to try where the grade line misses the points most (at ``worst_x``):
        the straight run that best explains the gap around the worst point, then the longest
        straight stretch ending at each end of the profile, the nearer end first (a single
        tangent fitted over a whole profile misses most at an end far from its problem)."""
        x = self.x
        chosen_set = set(map(tuple, chosen))
        out = []
        for a, b in zip(merged, merged[1:]):
            if x[a[1]] <= worst_x <= x[b[0]]:
                best = self.split(a, b, chosen_set, runs)
                out += [best] if best is not None else []
        ends = sorted((True, False), key=lambda first: abs(worst_x - (x[0] if first else x[-1])))
        for first in ends:
            end = _end_run(self.np, x, self.z, self.eps, first=first)
            if end not in chosen_set and end not in out:
                out.append(end)
        return out

    def split(self, a, b, chosen_set, runs):
        """The straight run that best explains the gap between tangent runs a and b, or None."""
        # Straight runs (five points, bowing less than 0.75·eps) at least MIN_TANGENT_M long: a
        # shorter one near the bottom of a drawn circular arc is a chord of the curve, and taking
        # it splits one curve into two with a false tangent between (a sag drawn as a 3-point
        # arc at 10x exaggeration is no parabola by a few mm).
        pool = [r for r in runs if a[1] <= r[0] and r[1] <= b[0]]
        short = [r for r in _straight_runs(self.x, self.z, pool, self.eps, MIN_TANGENT_M) if r is not None]
        ins = self.inside(a, b, chosen_set, pool=short)
        if not ins:
            return None
        self.gaps([pair for c in ins for pair in ((a, c), (c, b))])
        best = min(ins, key=lambda c: max(self.memo[self.key(a, c)], self.memo[self.key(c, b)]))
        # Kept only where it explains the gap (its model within 2·eps either side): a drawn
        # curve that is no parabola is not split into two curves and a false tangent.
        if max(self.memo[self.key(a, best)], self.memo[self.key(best, b)]) > 2 * self.eps:
            return None
        return tuple(best)


def _end_run(np, x, z, eps, first: bool):
    """The longest stretch at one end of the profile that a line fits within eps, as (i0, i1).
    Two points are enough here (a 12 m end tangent sampled every 20 m): the refinement is kept
    only where it brings the grade line closer to the points."""
    n = len(x)
    m = min(n, 4096)
    if first:
        r = _runs(x[:m], z[:m], eps)[0]
        return (r[0], r[1])
    xs, zs = x[n - m:][::-1].copy(), z[n - m:][::-1].copy()
    r = _runs(xs, zs, eps)[0]
    return (n - 1 - r[1], n - 1 - r[0])


def _assemble(np, x, z, merged, merged_lines) -> list[PVI]:
    """The PVIs of merged tangent runs: their lines' intersections with the least-squares curves,
    refined once (each tangent refitted on the points between the curves either side of it: a
    run reaches a little way into a curve and tilts the line)."""
    def solve(lines, before=None):
        """Each PVI (the tangents' intersection) with its curve length, all curves in one pass."""
        joints = []
        for k in range(len(merged) - 1):
            s, zp = _pvi_between(x, lines[k], lines[k + 1], merged[k], merged[k + 1])
            left = x[(merged[k][0] + merged[k][1]) // 2]
            right = x[(merged[k + 1][0] + merged[k + 1][1]) // 2]
            joints.append((s, zp, lines[k][0], lines[k + 1][0], left, right, before[k][2] if before else None))
        lengths = _fit_lengths(x, z, joints)
        return [(s, zp, float(length)) for (s, zp, *_), length in zip(joints, lengths)]

    joints = solve(merged_lines)
    lines = merged_lines
    for _ in range(REFITS):
        refit = []
        for k in range(len(merged)):
            lo = joints[k - 1][0] + joints[k - 1][2] / 2 if k > 0 else x[0]
            hi = joints[k][0] - joints[k][2] / 2 if k < len(joints) else x[-1]
            i0, i1 = int(np.searchsorted(x, lo, side="left")), int(np.searchsorted(x, hi, side="right")) - 1
            # Five points refit a tangent; an end tangent (a refinement) may have only three.
            enough = 5 if 0 < k < len(merged) - 1 else 3
            refit.append(_line(x, z, i0, i1) if i1 - i0 + 1 >= enough else lines[k])
        lines, before = refit, joints
        joints = solve(lines, joints)
        if max((max(abs(a[0] - b[0]), abs(a[2] - b[2])) for a, b in zip(joints, before)), default=0.0) < 0.01:
            break  # the PVIs and the curve lengths no longer move (by 1 cm): converged
    pvis = [PVI(float(x[0]), _at(lines[0], x[0]))]
    for k, (s, zp, length) in enumerate(joints):
        pvis.append(PVI(float(s), float(zp), length / 2, length / 2, None, "parabolic" if length > 0 else None,
                        f"fitted PVI {k + 1}"))
    pvis.append(PVI(float(x[-1]), _at(lines[-1], x[-1])))
    # Keep the PVIs strictly increasing even when two fitted PVIs land close together.
    clean = [pvis[0]]
    for p in pvis[1:]:
        if p.station_m > clean[-1].station_m + 1e-3:
            clean.append(p)
    return clean


def _padded(np, n_points: int, starts, counts):
    """Windows of ``counts`` points from ``starts`` as one padded index array (rows × the longest,
    clipped to the last point) and the mask of the places inside each window."""
    col = np.arange(int(counts.max()))
    return np.minimum(starts[:, None] + col[None, :], n_points - 1), col[None, :] < counts[:, None]


def _median(np, values) -> float:
    """The median of finite values (``numpy.median`` would import ``numpy.ma``, 15 ms, to
    check for NaNs the readers have refused already)."""
    s = np.sort(values)
    n = len(s)
    return float(s[n // 2]) if n % 2 else float(0.5 * (s[n // 2 - 1] + s[n // 2]))


def _straight_runs(x, z, runs, eps, min_tangent_m, block: int = 256):
    """For each run, the run (or the run less a quarter at one or both ends, tried in that
    order) if it is straight: at least five points, ``min_tangent_m`` long, and a fitted
    parabola bowing less than 0.75·eps; else None. A long tangent often ends a little way into
    a gentle curve; trimming keeps it.

    The parabola coefficients of all the windows are computed together (blocks of windows of
    similar length, padded): one array pass instead of a dozen small array operations each.
    """
    import numpy as np

    windows = []  # (run, a, b), in the order they are tried
    for r, (i0, i1) in enumerate(runs):
        n = i1 - i0
        for a, b in ((i0, i1), (i0 + n // 4, i1), (i0, i1 - n // 4), (i0 + n // 4, i1 - n // 4)):
            if b - a + 1 >= 5 and x[b] - x[a] >= min_tangent_m:
                windows.append((r, a, b))
    straight = np.zeros(len(windows), dtype=bool)
    order = sorted(range(len(windows)), key=lambda k: windows[k][2] - windows[k][1])
    for b0 in range(0, len(order), block):
        ks = order[b0:b0 + block]
        a = np.array([windows[k][1] for k in ks])
        m = np.array([windows[k][2] - windows[k][1] + 1 for k in ks])
        idx, valid = _padded(np, len(x), a, m)
        xs, zs = np.where(valid, x[idx], 0.0), np.where(valid, z[idx], 0.0)
        # c2 of the least-squares parabola z = c0 + c1·u + c2·u², u centred (Σu = 0): the normal
        # equations in closed form, c2 = (Σu²z − S2·Σz/n − S3·Σuz/S2) / (S4 − S2²/n − S3²/S2)
        u = np.where(valid, xs - (xs.sum(axis=1) / m)[:, None], 0.0)
        u2 = u * u
        s2, s3, s4 = u2.sum(axis=1), (u2 * u).sum(axis=1), (u2 * u2).sum(axis=1)
        t0, t1, t2 = zs.sum(axis=1), (u * zs).sum(axis=1), (u2 * zs).sum(axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            den = s4 - s2 * s2 / m - s3 * s3 / s2
            c2 = np.where((s2 > 0) & (den > 0), (t2 - s2 * t0 / m - s3 * t1 / s2) / den, 0.0)
        half = (x[a + m - 1] - x[a]) / 2
        straight[ks] = np.abs(c2) * half * half <= 0.75 * eps
    out: list = [None] * len(runs)
    for (r, a, b), ok in zip(windows, straight.tolist()):
        if ok and out[r] is None:  # the first straight window of the run
            out[r] = (a, b)
    return out


def _merge_tangents(chosen, tol, line, x=None, gap_m=math.inf):
    """Adjacent tangent runs whose grades differ by less than ``tol`` joined, with their lines
    (``line(i0, i1)``: the least-squares line of points i0..i1) — where the two lines also meet:
    two level tangents 1.5 m apart in height (a dip between them) are two tangents, not one
    (their lines differ by more than ``gap_m`` halfway between the runs)."""
    merged = [list(chosen[0])]
    lines = [line(*chosen[0])]
    for t in chosen[1:]:
        ln = line(*t)
        meet = True
        if x is not None:
            mid = 0.5 * (x[merged[-1][1]] + x[t[0]])
            meet = abs(_at(ln, mid) - _at(lines[-1], mid)) <= gap_m
        if abs(ln[0] - lines[-1][0]) < tol and meet:
            merged[-1] = [merged[-1][0], t[1]]
            lines[-1] = line(merged[-1][0], merged[-1][1])
        else:
            merged.append(list(t))
            lines.append(ln)
    return merged, lines


def _pvi_between(x, la, lb, a, b):
    (ga, za, xa), (gb, zb, xb) = la, lb
    if ga == gb:
        s = 0.5 * (x[a[1]] + x[b[0]])
    else:
        # intersection: za + ga (s - xa) = zb + gb (s - xb)
        s = (zb - za + ga * xa - gb * xb) / (ga - gb)
        if not (x[a[0]] < s < x[b[1]]):
            s = 0.5 * (x[a[1]] + x[b[0]])
    return s, za + ga * (s - xa)


def _gap_residuals(x, z, pairs, line) -> list[float]:
    """For each pair of tangent runs (a, b): the worst miss [m] of the model (their lines, the
    PVI where they meet, the least-squares curve) over the points between them."""
    import numpy as np

    joints = []
    for a, b in pairs:
        la, lb = line(*a), line(*b)
        s, zp = _pvi_between(x, la, lb, a, b)
        joints.append((s, zp, la[0], lb[0], x[(a[0] + a[1]) // 2], x[(b[0] + b[1]) // 2], None))
    lengths = _fit_lengths(x, z, joints)
    out = []
    for (a, b), (s, zp, ga, gb, *_), length in zip(pairs, joints, lengths):
        xs, zs = x[a[1]:b[0] + 1], z[a[1]:b[0] + 1]  # x is sorted: the points from a's end to b's start
        out.append(float(np.abs(zs - _parabola_model(xs, s, zp, ga, gb, length)).max()) if len(xs) else 0.0)
    return out


def _tangent_lines(xs, s, zp, ga, gb):
    """Elevations [m] of the two tangents meeting at the PVI (s, zp), each on its own side."""
    import numpy as np

    return np.where(xs < s, zp + ga * (xs - s), zp + gb * (xs - s))


def _curve_offset(u, dg, length):
    """Height [m] of a symmetric parabola of length L above its tangents, at distance u [m]
    from the PVI: Δg·(L/2 − u)²/(2L) inside the curve, 0 outside (arrays broadcast).
    ``_fit_lengths`` sums the same formula expanded in powers of u."""
    import numpy as np

    half = length / 2
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(u < half, dg * (half - u) ** 2 / (2 * length), 0.0)


def _parabola_model(xs, s, zp, ga, gb, length):
    model = _tangent_lines(xs, s, zp, ga, gb)
    return model + _curve_offset(abs(xs - s), gb - ga, length) if length > 0 else model


def _line(x, z, i0, i1):
    """Least-squares line of points i0..i1: (grade, elevation at the mean station, mean station)."""
    xs, zs = x[i0:i1 + 1], z[i0:i1 + 1]
    xm = float(xs.mean())
    u = xs - xm
    den = float(u @ u)
    zm = float(zs.mean())
    g = float(u @ (zs - zm)) / den if den > 0 else 0.0
    return g, zm, xm


def _at(line, s) -> float:
    g, c, xm = line
    return float(c + g * (s - xm))


def _runs(x, z, eps) -> list[tuple[int, int]]:
    """Greedy maximal runs fitting a line within eps: galloping then bisection, O(n log n).

    The least-squares line of any run comes from running sums (stations taken from the first
    point, so the sums stay small), leaving one array pass per test for the largest miss.
    """
    import numpy as np

    n = len(x)
    u = x - x[0]
    # As lists: the sums are read one at a time, and Python floats compute faster than numpy's.
    cu = [0.0] + np.cumsum(u).tolist()
    cz = [0.0] + np.cumsum(z).tolist()
    cuu = [0.0] + np.cumsum(u * u).tolist()
    cuz = [0.0] + np.cumsum(u * z).tolist()

    ul, zl = u.tolist(), z.tolist()

    def miss(i0, i1) -> float:
        m = i1 - i0 + 1
        su, sz = cu[i1 + 1] - cu[i0], cz[i1 + 1] - cz[i0]
        um, zm = su / m, sz / m
        suu = cuu[i1 + 1] - cuu[i0] - su * um
        if suu <= 0:
            return 0.0
        g = (cuz[i1 + 1] - cuz[i0] - su * zm) / suu
        if m <= 24:  # a short window: plain floats beat numpy's per-call cost (the same numbers)
            return max(abs(zl[t] - zm - g * (ul[t] - um)) for t in range(i0, i1 + 1))
        return float(np.abs(z[i0:i1 + 1] - zm - g * (u[i0:i1 + 1] - um)).max())

    runs = []
    i = 0
    while i < n - 1:
        lo = min(i + 2, n - 1)  # three points always form a run candidate
        if miss(i, lo) > eps:
            runs.append((i, i + 1))
            i += 1
            continue
        step = 4  # i + 2 fits (just tested); gallop on from i + 4
        hi = lo
        while hi < n - 1:
            cand = min(i + step, n - 1)
            if miss(i, cand) <= eps:
                hi = cand
                if cand == n - 1:
                    break
                step *= 2
            else:
                break
        bad = min(i + step, n - 1)
        if hi < n - 1 and bad > hi:
            a, b = hi, bad  # hi fits, bad does not
            while b - a > 1:
                m = (a + b) // 2
                if miss(i, m) <= eps:
                    a = m
                else:
                    b = m
            hi = a
        runs.append((i, hi))
        i = hi
    return runs


def _fit_lengths(x, z, joints, block: int = 64):
    """Least-squares lengths of the symmetric parabolas joining two tangents at PVIs (s, zp),
    for many PVIs at once, ``joints`` = [(s, zp, ga, gb, left, right,
    around)]: the points from ``left`` to ``right`` [m] are fitted; ``around`` is a length found
    before (a refinement) or None. One array pass per block of PVIs instead of dozens of small
    array operations per PVI (a dense survey has hundreds of them).

    SSE(L) = Σdz² − 2·Σ dz·c + Σ c², with dz the misses of the bare tangents and
    c = Δg·(h − u)²/(2L) for the points with u = |x − s| < h = L/2 (``_curve_offset``). Expanded
    in powers of u, both sums come from prefix sums over the points sorted by u: every
    candidate length costs O(1). A grid of 65 lengths from 0 to the largest that fits, then
    65 between the best one's neighbours (about 0.1 m); a refinement needs only the finer grid.
    """
    import numpy as np

    out = np.zeros(len(joints))
    for b0 in range(0, len(joints), block):
        out[b0:b0 + block] = _fit_block(np, x, z, joints[b0:b0 + block])
    return out


def _fit_block(np, x, z, joints):
    s, zp, ga, gb, left, right = (np.array([j[k] for j in joints], dtype=float) for k in range(6))
    around = np.array([np.nan if j[6] is None else j[6] for j in joints])
    i0 = np.searchsorted(x, left, side="left")
    n = np.searchsorted(x, right, side="right") - i0  # x is sorted: the points from left to right
    lmax = 2 * np.minimum(s - left, right - s)
    ok = (n >= 3) & (lmax > 0)
    if not ok.any():
        return np.zeros(len(joints))
    idx, valid = _padded(np, len(x), i0, n)
    xs, zs = x[idx], z[idx]
    S = s[:, None]
    dz = np.where(valid, zs - _tangent_lines(xs, S, zp[:, None], ga[:, None], gb[:, None]), 0.0)
    dist = np.where(valid, np.abs(xs - S), np.inf)  # from the PVI; inf beyond the window
    order = np.argsort(dist, axis=1, kind="stable")
    ukey = np.take_along_axis(dist, order, axis=1)
    d = np.take_along_axis(dz, order, axis=1)
    inside = np.isfinite(ukey)
    u = np.where(inside, ukey, 0.0)
    u2 = u * u
    pre = np.zeros((8, len(joints), idx.shape[1] + 1))
    for q, values in enumerate((d, d * u, d * u2, inside.astype(float), u, u2, u2 * u, u2 * u2)):
        np.cumsum(values, axis=1, out=pre[q, :, 1:])
    total = (d * d).sum(axis=1)
    dg = (gb - ga)[:, None]

    def sse(lengths):
        """Sum of squared misses for each PVI (row) and candidate length (column) [m²]."""
        h = lengths / 2
        k = (ukey[:, None, :] < h[:, :, None]).sum(axis=2)  # points strictly inside each curve
        sd, sdu, sdu2, s0, s1, s2, s3, s4 = pre[:, rows[:, None], k]
        a = dg / (2 * lengths)
        cross = a * (h * h * sd - 2 * h * sdu + sdu2)
        square = a * a * (h ** 4 * s0 - 4 * h ** 3 * s1 + 6 * h * h * s2 - 4 * h * s3 + s4)
        return total[:, None] - 2 * cross + square

    rows = np.arange(len(joints))
    safe = np.where(ok, lmax, 1.0)
    refine = ok & np.isfinite(around) & (around > 0) & (around < safe)
    lo = hi = np.zeros(len(joints))
    if not refine.all():
        grid = np.linspace(0.0, safe, 65, axis=1)
        grid[:, 0] = 1e-9
        k = np.argmin(sse(grid), axis=1)
        lo = grid[rows, np.maximum(k - 1, 0)]
        hi = grid[rows, np.minimum(k + 1, 64)]
    lo = np.where(refine, np.maximum(1e-9, 0.7 * around - 2.0), lo)
    hi = np.where(refine, np.minimum(safe, 1.3 * around + 2.0), hi)
    fine = np.linspace(lo, hi, 65, axis=1)
    f = sse(fine)
    j = np.argmin(f, axis=1)
    # Once more between the best one's neighbours: a refinement's window (0.7 to 1.3 times a
    # 400 m curve) leaves 4 m between lengths, 4.5 mm of height on a 2.4 % curve.
    finest = np.linspace(fine[rows, np.maximum(j - 1, 0)], fine[rows, np.minimum(j + 1, 64)], 65, axis=1)
    f = sse(finest)
    j = np.argmin(f, axis=1)
    best = finest[rows, j]
    none = sse(np.full((len(joints), 1), 1e-9))[:, 0]
    return np.where(ok & (f[rows, j] < none) & (best > 1e-6), best, 0.0)
