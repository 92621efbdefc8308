"""Dense points → PVIs: tangents joined by symmetric parabolic curves (the driver, the
refinements and the joint polish; the run and curve-length numerics are in :mod:`.curves`).

The grade line a fit is measured by is the one :func:`.geometry.build` makes from its PVIs
(the same merge, curve sides and pieces), so the deviation stated is the one ``build`` reports.
"""

from __future__ import annotations

import bisect
import gc
import math

import numpy as np

from .curves import (value_at, fit_lengths, gap_residuals, grade_line_at, fit_line, median_of, merge_tangents,
                         pvi_between, line_runs, straight_runs)
from .polish import polish
from ..gradeline import MERGE_TOLERANCE, MIN_TANGENT_M, curve_sides, merge_collinear, grade_pieces
from ..model import PVI, GradeSegment, Issue
from ..words import Both, both, issue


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
    issues: list[Issue] = []
    if len(x) < 3:
        return [PVI(float(a), float(b)) for a, b in zip(x, z)], issues
    # The cyclic collector off while fitting (restored after): the fit makes tens of thousands of
    # small tuples and no cycles, and each collection walked the profile's 20 000 point tuples
    # again (1 % of a dense run's instructions).
    collecting = gc.isenabled()
    gc.disable()
    try:
        return _fit(x, z, tol, min_tangent_m, issues)
    finally:
        if collecting:
            gc.enable()


def _fit(x, z, tol, min_tangent_m, issues):
    """``fit_points`` (its steps) on three points or more."""
    x0, z0 = x, z  # the points as given: the deviation is measured on them, as build does
    x, z = _resampled(x, z, issues)
    n = len(x)
    eps = _line_tolerance(z)
    runs = line_runs(x, z, eps)
    candidates = [run for run in straight_runs(x, z, runs, eps, min_tangent_m) if run is not None]
    if not candidates:
        issues.append(issue("FIT-NO-TANGENT", "fit-no-tangent", severity="warning"))
        return [PVI(float(x[i]), float(z[i])) for i in [r[0] for r in runs] + [n - 1]], issues
    fit = _Fit(x, z, eps, tol, candidates)
    # Coarse to fine: start from the long tangents (the gaps filled as step 3 says).
    long_m = max(6 * min_tangent_m, 60.0)
    chosen = [c for c in candidates if x[c[1]] - x[c[0]] >= long_m] or [max(candidates, key=lambda c: x[c[1]] - x[c[0]])]
    pvis, merged, miss, refined = _refine(fit, chosen, x0, z0, runs)
    _report_fit(issues, n, len(merged), merge_collinear(list(pvis), tol, []), eps, miss, refined, x0)
    return pvis, issues


def _line_tolerance(z) -> float:
    """Step 1 of ``fit_points``: four times the elevation noise estimated from the second
    differences (median absolute deviation), at least 2 mm."""
    d2 = z[2:] - 2 * z[1:-1] + z[:-2]
    sigma = 1.4826 * median_of(np.abs(d2 - median_of(d2))) / math.sqrt(6.0)
    return max(4.0 * sigma, 0.002)


def _report_fit(issues, n, tangents, kept, eps, miss, refined, x0):
    """The FITTED issue (and FIT-DEVIATION where the grade line misses a point by more than
    2·eps): what was fitted, and its true deviation from the points given. ``kept``: the PVIs
    as the grade line keeps them (collinear ones merged), so that the curves counted are those
    the rules judge; a grade break fitted with no curve (a kink) is counted apart."""
    worst = int(np.argmax(miss))
    deviation = float(miss[worst])
    curves = sum(1 for p in kept[1:-1] if p.curve_length_m > 0)
    args = (n, _counted("tangent", tangents), _curves(curves, len(kept) - 2 - curves), f"{1000 * eps:.1f}",
            f"{1000 * deviation:.1f}")
    issues.append(issue("FITTED", "fitted-refined", *args, refined) if refined else issue("FITTED", "fitted", *args))
    if deviation > 2 * eps:
        issues.append(issue("FIT-DEVIATION", "fit-deviation", f"{1000 * deviation:.1f}", f"{float(x0[worst]):.1f}",
                            severity="warning"))


def _counted(word: str, count: int) -> Both:
    """``count`` of ``word`` in both languages, singular or plural (``arg.fit-WORD``, ``-WORDs``)."""
    return both(f"arg.fit-{word}" if count == 1 else f"arg.fit-{word}s", count)


def _curves(curves: int, kinks: int) -> Both:
    """The fitted vertical curves, and the grade breaks fitted with none, in both languages."""
    said = _counted("curve", curves)
    if not kinks:
        return said
    more = _counted("kink", kinks)
    return Both(f"{said.en}, {more.en}", f"{said.zh}，{more.zh}")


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


def _resampled(x, z, issues):
    """Drawn lines mix long straight spans (two vertices) with finely sampled arcs: resampled
    uniformly, so that tangents carry points the line fit can count."""
    spacing = np.diff(x)
    median = median_of(spacing)
    if spacing.max() <= 3 * median:
        return x, z
    step = min(max(median, 0.5), 5.0)
    xr = np.arange(x[0], x[-1], step)
    xr = np.append(xr, x[-1]) if x[-1] - xr[-1] > 1e-9 else xr
    issues.append(issue("RESAMPLED", "resampled", f"{step:.2f}"))
    return xr, np.interp(xr, x, z)


def _refine(fit, chosen, x0, z0, runs):
    """(PVIs, merged tangent runs, misses [m], refinements made): the fit of ``chosen``, refined
    while the grade line misses a point by more than 2·eps (step 6 of ``fit_points``)."""
    chosen, pvis, merged = fit.solve(chosen)
    pvis = polish(pvis, x0, z0, fit.eps)
    miss = _misses(pvis, x0, z0, fit.tol)
    refined = 0
    for _ in range(MAX_REFINEMENTS):
        worst = int(np.argmax(miss))
        if miss[worst] <= 2 * fit.eps:
            break
        for extra in fit.refinements(chosen, merged, float(x0[worst]), runs):
            chosen2, pvis2, merged2 = fit.solve(chosen + [extra])
            pvis2 = polish(pvis2, x0, z0, fit.eps)
            miss2 = _misses(pvis2, x0, z0, fit.tol)
            # Kept where the worst point comes clearly closer and no point goes farther than
            # the worst was (the other end of the profile may miss as much, refined next).
            if miss2[worst] <= REFINE_GAIN * miss[worst] and miss2.max() <= miss[worst]:
                chosen, pvis, merged, miss = chosen2, pvis2, merged2, miss2
                refined += 1
                break
        else:
            break  # nothing brings the grade line closer
    return pvis, merged, miss, refined


def _misses(pvis, x, z, tol):
    """The vertical distances [m] of the points (x, z) from the grade line ``build`` makes from
    ``pvis`` (its own merge, curve sides and pieces; their largest is ``fit_deviation_m``)."""
    kept = merge_collinear(list(pvis), tol, [])
    segs = tuple(GradeSegment.between(a.station_m, b.station_m, a.elevation_m, b.elevation_m)
                 for a, b in zip(kept, kept[1:]))
    pieces = grade_pieces(kept, segs, curve_sides(kept, segs, []))
    return np.abs(z - grade_line_at(pieces, x))


def grade_line_deviation_m(pieces, x, z) -> float:
    """The largest vertical distance [m] between the grade line (``pieces``) and points (x, z):
    ``Geometry.fit_deviation_m``, measured as the fit measures its misses."""
    return float(np.max(np.abs(z - grade_line_at(pieces, x)))) if len(x) else 0.0


class _Fit:
    """The state of one dense-point fit: the points, the tolerance, the tangent candidates and
    the caches of lines and gap residuals (a run meets many neighbours)."""

    def __init__(self, x, z, eps, tol, candidates):
        self.x, self.z, self.eps, self.tol = x, z, eps, tol
        self.candidates = sorted(candidates)
        self.starts = [c[0] for c in self.candidates]
        self.memo: dict = {}
        self.line_memo: dict = {}
        self.lengths: dict = {}  # curve lengths by joint (see fit_lengths): a gap's, then a PVI's

    def line(self, i0, i1):
        """The least-squares line of points i0..i1 (cached)."""
        ln = self.line_memo.get((i0, i1))
        if ln is None:
            ln = self.line_memo[(i0, i1)] = fit_line(self.x, self.z, i0, i1)
        return ln

    @staticmethod
    def key(a, b):
        return (a[0], a[1], b[0], b[1])

    def gaps(self, pairs):
        """Worst misses [m] of the tangents-and-curve model between tangent runs (a, b), for
        every pair not yet known, in one pass (cached)."""
        todo = list({self.key(a, b): (a, b) for a, b in pairs if self.key(a, b) not in self.memo}.items())
        residuals = gap_residuals(self.x, self.z, [ab for _, ab in todo], self.line, known=self.lengths)
        for k, value in zip([k for k, _ in todo], residuals):
            self.memo[k] = value

    def inside(self, a, b, chosen_set, pool=None):
        """The candidates between tangent runs a and b, not chosen."""
        if pool is None:
            lo_k = bisect.bisect_left(self.starts, a[1])
            pool = self.candidates[lo_k:bisect.bisect_right(self.starts, b[0])]
        return [c for c in pool if c[0] >= a[1] and c[1] <= b[0] and tuple(c) not in chosen_set]

    def miss_with(self, a, b, c):
        """The worst miss [m] of the gap between tangent runs a and b with c taken as a tangent
        (the gaps a-c and c-b known)."""
        return max(self.memo[self.key(a, c)], self.memo[self.key(c, b)])

    def best_inside(self, a, b, ins):
        """The candidate of ``ins`` that best explains the gap between a and b (the first of the
        smallest ``miss_with``)."""
        return min(ins, key=lambda c: self.miss_with(a, b, c))

    def fill_gaps(self, chosen):
        """Where the model of a gap misses its points by more than 2·eps, add the candidate
        inside that best explains it (the smaller worst residual either side); until none."""
        while True:
            chosen = sorted(set(map(tuple, chosen)))
            chosen_set = set(chosen)
            merged, merged_lines = merge_tangents(chosen, self.tol, self.line, self.x, 2 * self.eps)
            missing = self.missing_gaps(merged, chosen_set)
            chosen += [tuple(self.best_inside(a, b, ins)) for a, b, ins in missing]
            ends = self.end_candidates(merged, merged_lines, chosen_set)
            chosen += ends
            if not missing and not ends:
                return chosen, merged, merged_lines

    def missing_gaps(self, merged, chosen_set):
        """(a, b, the candidates inside) of each gap between adjacent merged tangent runs a and b
        whose model misses its points by more than 2·eps (the gaps either side of each of those
        candidates fitted too)."""
        open_gaps = [(a, b, ins) for a, b in zip(merged, merged[1:]) if (ins := self.inside(a, b, chosen_set))]
        self.gaps([(a, b) for a, b, _ in open_gaps])
        missing = [(a, b, ins) for a, b, ins in open_gaps if self.memo[self.key(a, b)] > 2 * self.eps]
        self.gaps([pair for a, b, ins in missing for c in ins for pair in ((a, c), (c, b))])
        return missing

    def end_candidates(self, merged, merged_lines, chosen_set):
        """The candidate nearest each end of the profile where the first (last) tangent, extended
        to that end, misses the points beyond it by more than 2·eps: a profile's ends are gaps
        too (a curve may run from the last long tangent almost to the end)."""
        out = []
        if self.end_misses(slice(0, merged[0][0] + 1), merged_lines[0]):
            pool = [t for t in self.candidates if t[1] <= merged[0][0] and tuple(t) not in chosen_set]
            out += [tuple(pool[0])] if pool else []
        if self.end_misses(slice(merged[-1][1], len(self.x)), merged_lines[-1]):
            pool = [t for t in self.candidates if t[0] >= merged[-1][1] and tuple(t) not in chosen_set]
            out += [tuple(pool[-1])] if pool else []
        return out

    def end_misses(self, sl, line) -> bool:
        """Whether the tangent ``line``, extended over the points ``sl`` (two or more) at an end
        of the profile, misses them by more than 2·eps."""
        (g, c, xm), x, z = line, self.x[sl], self.z[sl]
        return len(x) >= 2 and float(np.abs(z - c - g * (x - xm)).max()) > 2 * self.eps

    def solve(self, chosen):
        """(chosen runs, PVIs, merged tangent runs) of a set of tangent runs."""
        chosen, merged, merged_lines = self.fill_gaps(list(chosen))
        return chosen, _assemble(self.x, self.z, merged, merged_lines, self.lengths), merged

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
            end = _end_run(x, self.z, self.eps, first=first)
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
        short = [r for r in straight_runs(self.x, self.z, pool, self.eps, MIN_TANGENT_M) if r is not None]
        ins = self.inside(a, b, chosen_set, pool=short)
        if not ins:
            return None
        self.gaps([pair for c in ins for pair in ((a, c), (c, b))])
        best = self.best_inside(a, b, ins)
        # Kept only where it explains the gap (its model within 2·eps either side): a drawn
        # curve that is no parabola is not split into two curves and a false tangent.
        return tuple(best) if self.miss_with(a, b, best) <= 2 * self.eps else None


def _end_run(x, z, eps, first: bool):
    """The longest stretch at one end of the profile that a line fits within eps, as (i0, i1).
    Two points are enough here (a 12 m end tangent sampled every 20 m): the refinement is kept
    only where it brings the grade line closer to the points."""
    n = len(x)
    m = min(n, 4096)
    if first:
        r = line_runs(x[:m], z[:m], eps)[0]
        return (r[0], r[1])
    xs, zs = x[n - m:][::-1].copy(), z[n - m:][::-1].copy()
    r = line_runs(xs, zs, eps)[0]
    return (n - 1 - r[1], n - 1 - r[0])


def _assemble(x, z, merged, merged_lines, known=None) -> list[PVI]:
    """The PVIs of merged tangent runs: their lines' intersections with the least-squares curves,
    refined once (each tangent refitted on the points between the curves either side of it: a
    run reaches a little way into a curve and tilts the line)."""
    joints = _joints(x, z, merged, merged_lines, None, known)
    lines = merged_lines
    for _ in range(REFITS):
        lines, before = _refit_lines(x, z, merged, lines, joints), joints
        joints = _joints(x, z, merged, lines, before, known)
        if max((max(abs(a[0] - b[0]), abs(a[2] - b[2])) for a, b in zip(joints, before)), default=0.0) < 0.01:
            break  # the PVIs and the curve lengths no longer move (by 1 cm): converged
    return _fitted_pvis(x, lines, joints)


def _fitted_pvis(x, lines, joints) -> list[PVI]:
    """The PVIs: the profile's ends on the end tangents' lines, and each joint's PVI with its
    symmetric curve (strictly increasing)."""
    pvis = [PVI(float(x[0]), value_at(lines[0], x[0]))]
    for k, (s, zp, length) in enumerate(joints):
        pvis.append(PVI(float(s), float(zp), length / 2, length / 2, None, "parabolic" if length > 0 else None,
                        f"fitted PVI {k + 1}"))
    pvis.append(PVI(float(x[-1]), value_at(lines[-1], x[-1])))
    # Keep the PVIs strictly increasing even when two fitted PVIs land close together.
    clean = [pvis[0]]
    for p in pvis[1:]:
        if p.station_m > clean[-1].station_m + 1e-3:
            clean.append(p)
    return clean


def _joints(x, z, merged, lines, before, known):
    """(station, elevation, curve length) of each PVI of the tangent runs ``merged`` with their
    ``lines``: the tangents' intersection, all curves in one pass (``before``: the joints of a
    previous round, whose lengths the search starts from; ``known``: as for ``fit_lengths``)."""
    joints = []
    for k in range(len(merged) - 1):
        s, zp = pvi_between(x, lines[k], lines[k + 1], merged[k], merged[k + 1])
        left = x[(merged[k][0] + merged[k][1]) // 2]
        right = x[(merged[k + 1][0] + merged[k + 1][1]) // 2]
        joints.append((s, zp, lines[k][0], lines[k + 1][0], left, right, before[k][2] if before else None))
    lengths = fit_lengths(x, z, joints, known=known)
    return [(s, zp, float(length)) for (s, zp, *_), length in zip(joints, lengths)]


def _refit_lines(x, z, merged, lines, joints):
    """Each tangent's line refitted on the points between the curves either side of it (of the
    ``joints``), where there are enough of them (else its line as it was)."""
    refit = []
    for k in range(len(merged)):
        lo = joints[k - 1][0] + joints[k - 1][2] / 2 if k > 0 else x[0]
        hi = joints[k][0] - joints[k][2] / 2 if k < len(joints) else x[-1]
        i0, i1 = int(np.searchsorted(x, lo, side="left")), int(np.searchsorted(x, hi, side="right")) - 1
        # Five points refit a tangent; an end tangent (a refinement) may have only three.
        enough = 5 if 0 < k < len(merged) - 1 else 3
        refit.append(fit_line(x, z, i0, i1) if i1 - i0 + 1 >= enough else lines[k])
    return refit
