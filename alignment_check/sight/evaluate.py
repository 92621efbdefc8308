"""Many eye stations of many runs at once: :class:`Evaluator` evaluates few one by one
(:mod:`.lines`), many with numpy over one table of every run's grade line (:func:`sight_distances`,
:func:`beam_distances`: the scalar code's operations in its order, the same floats)."""

from __future__ import annotations

import math

from ..frozen import NamedTuple
from .lines import INF, Sighting, distance_function, extended

#: Stations evaluated together at or above this count are evaluated with numpy (:class:`Evaluator`,
#: and the searches' bookkeeping too); fewer one by one (a small profile's few crests do not
#: import numpy).
VECTOR_MIN = 200


# --- many stations of many runs at once ----------------------------------------------------

class Job(NamedTuple):
    """One run's grade line as it reads it (``pieces``: forward, or :func:`mirrored`), its kind
    of sight and the farthest distance sought [m]."""

    pieces: tuple
    sighting: Sighting
    cap_m: float


class Evaluator:
    """The available distance ahead of many eye stations, each of one of several runs, at once.

    :meth:`many` takes lists of run indexes (into ``jobs``) and stations: fewer than
    :data:`VECTOR_MIN` stations are evaluated one by one (:func:`sight_distance` /
    :func:`beam_distance`), more all at once with numpy (:meth:`arrays`: :func:`sight_distances`
    and :func:`beam_distances` over one table of every run's grade line, each station with its
    own heights and reach: the same operations in the same order, so the same floats either
    way). numpy is imported only for such a call."""

    def __init__(self, jobs: list[Job]) -> None:
        self.jobs = jobs
        self.one: list | None = None  # each run's distance function, made on first use
        self.tables: tuple | None = None

    def vectorised(self, count: int) -> bool:
        """Whether ``count`` stations evaluated together are evaluated with numpy."""
        return count >= VECTOR_MIN

    def many(self, runs: list[int], stations: list[float]) -> list[tuple[float, float]]:
        """[(distance [m], object station [m]), …] of the eye stations [m] of the runs."""
        if len(stations) < VECTOR_MIN:
            if self.one is None:
                self.one = [distance_function(*job) for job in self.jobs]
            one = self.one
            return [one[r](s) for r, s in zip(runs, stations)]
        import numpy as np

        d, o = self.arrays(np.array(runs, dtype=np.intp), np.array(stations, dtype=float))
        return list(zip(d.tolist(), o.tolist()))

    def samples(self, runs: list[int], stations: list[float]) -> list[tuple[float, float, float]]:
        """[(station, distance, object), …] of the eye stations [m] of the runs (:meth:`many`)."""
        if len(stations) < VECTOR_MIN:
            return [(s, *v) for s, v in zip(stations, self.many(runs, stations))]
        import numpy as np

        d, o = self.arrays(np.array(runs, dtype=np.intp), np.array(stations, dtype=float))
        return list(zip(stations, d.tolist(), o.tolist()))

    def pieces(self, runs, s):
        """The index in the table (:func:`run_tables`) of the piece holding each eye station [m]
        of the runs (numpy arrays), as :func:`distance_function` finds it."""
        import numpy as np

        if self.tables is None:
            self.tables = run_tables(np, self.jobs)
        _, parts, per_run = self.tables
        which = per_run[0][runs]
        p = np.empty(len(s), dtype=np.intp)
        for n, (offset, a0s, last) in enumerate(parts):  # each grade line's own pieces
            m = np.flatnonzero(which == n)
            p[m] = offset + np.clip(np.searchsorted(a0s, s[m], side="right") - 1, 0, last)
        return p

    def grid(self, runs, lo, hi, grid):
        """:meth:`arrays` of a grid of eye stations (a row per bracket [lo, hi] [m] of the run
        ``runs``, every station in it), as rows: a row's pieces from its ends where both lie on
        one piece (the piece is monotone in the station), else station by station."""
        import numpy as np

        shape = grid.shape
        p_lo, p_hi = self.pieces(runs, lo), self.pieces(runs, hi)
        p = np.repeat(p_lo, shape[1]).reshape(shape)
        split = np.flatnonzero(p_lo != p_hi)
        if split.size:
            p[split] = self.pieces(np.repeat(runs[split], shape[1]),
                                   grid[split].ravel()).reshape(split.size, shape[1])
        d, o = self.arrays(np.repeat(runs, shape[1]), grid.ravel(), p.ravel())
        return d.reshape(shape), o.reshape(shape)

    def arrays(self, runs, s, p=None):
        """(distances [m], object stations [m]) of numpy arrays of run indexes and eye stations
        [m] (``p`` their pieces, :meth:`pieces`, if known)."""
        import numpy as np

        if p is None:
            p = self.pieces(runs, s)
        assert self.tables is not None
        table, _, per_run = self.tables
        _, eye, obj, reach, beam, tan_beta = (c[runs] for c in per_run)
        dist, o = np.empty(len(s)), np.empty(len(s))
        for flag in (False, True):
            m = np.flatnonzero(beam == flag)
            if m.size:
                fn = beam_distances if flag else sight_distances
                second = tan_beta[m] if flag else obj[m]
                dist[m], o[m] = fn(table, p[m], s[m], eye[m], second, reach[m])
        return dist, o


def run_tables(np, jobs: list[Job]) -> tuple:
    """The grade lines of ``jobs`` as one numpy table (start, end, z0, g0, k columns; each line
    :func:`extended` by the longest reach of its runs, and a column marking each extension: a
    station's search ends there), each line's (offset in the table, its
    pieces' starts, index of its last piece before the extension), and per run (its line, eye
    height, object height, reach, whether a beam, tan β) as columns."""
    lines: dict[int, int] = {}
    for job in jobs:
        lines.setdefault(id(job.pieces), len(lines))
    reach = [0.0] * len(lines)
    pieces: list = [None] * len(lines)
    for job in jobs:
        n = lines[id(job.pieces)]
        reach[n], pieces[n] = max(reach[n], job.cap_m), job.pieces
    rows: list[tuple] = []
    parts: list[tuple] = []
    ends: list[bool] = []
    for pcs, r in zip(pieces, reach):
        ext = [tuple(p) for p in extended(pcs, r)]
        parts.append((len(rows), np.array([p[0] for p in ext]), len(pcs) - 1))
        rows += ext
        ends += [False] * len(pcs) + [True]
    cols = np.array(rows, dtype=float).T
    table = (*(np.ascontiguousarray(c) for c in cols), np.array(ends))
    per_run = (np.array([lines[id(j.pieces)] for j in jobs], dtype=np.intp),
               *(np.array(c, dtype=float) for c in zip(*[
                   (j.sighting.eye_m, j.sighting.object_m, j.cap_m) for j in jobs])),
               np.array([j.sighting.beam_deg is not None for j in jobs]),
               np.array([math.tan(math.radians(j.sighting.beam_deg or 0.0)) for j in jobs]))
    return table, parts, per_run


def _first_below_v(np, half_k, b, c, w0, w1):
    """:func:`_first_below` elementwise: (root, found) (the root where ``found``; NaN or a root
    not found elsewhere). Where q stays above :data:`CLEAR_M` over [w0, w1] (its ends, and its
    lowest point where it is convex there) no root the formula gives can lie in (w0, w1]: its
    roots are computed only for the rest (most pieces ahead of most eyes hide nothing)."""
    low = np.minimum((half_k * w0 + b) * w0 + c, (half_k * w1 + b) * w1 + c)
    convex = np.flatnonzero(half_k > 0.0)
    if convex.size:
        hk, bc = half_k[convex], b[convex]
        v = -bc / (2.0 * hk)
        inside = (w0[convex] < v) & (v < w1[convex])
        low[convex[inside]] = np.minimum(low[convex[inside]],
                                         c[convex[inside]] - bc[inside] ** 2 / (4.0 * hk[inside]))
    m = np.flatnonzero(~(low > CLEAR_M))
    root, found = np.full(len(b), np.nan), np.zeros(len(b), dtype=bool)
    if m.size:
        root[m], found[m] = _roots_v(np, half_k[m], b[m], c[m], w0[m], w1[m])
    return root, found


#: A quadratic above this [m] over a piece (an object that high above the horizon line, a road
#: that far below the beam) has no root there the formula could give, however it rounds (its
#: rounding errors are below 1e-12 m at a road's heights and slopes).
CLEAR_M = 1e-6


def _roots_v(np, half_k, b, c, w0, w1):
    """:func:`_first_below` elementwise, on every element: (root, found)."""
    lin = half_k == 0.0
    disc = b * b - 4.0 * half_k * c
    q = -0.5 * (b + np.copysign(np.sqrt(disc), b))
    r1, r2 = q / half_k, c / q
    ordered = r1 <= r2
    lo, hi = np.where(ordered, r1, r2), np.where(ordered, r2, r1)
    single = lin | (q == 0.0)
    first = np.where(lin, -c / b, np.where(q == 0.0, 0.0, lo))
    exists = np.where(lin, b != 0.0, disc >= 0.0)
    ok1 = exists & (w0 < first) & (first <= w1) & (2.0 * half_k * first + b < 0.0)
    ok2 = exists & ~single & (w0 < hi) & (hi <= w1) & (2.0 * half_k * hi + b < 0.0)
    return np.where(ok1, first, hi), ok1 | ok2


def _start(table, p, s, height_m):
    """The road's height at each station (on its piece ``p``) plus ``height_m`` [m], and its
    grade."""
    a0s, _, z0s, g0s, ks, _ = table
    a0, z0, g0, k = a0s[p], z0s[p], g0s[p], ks[p]
    e = s - a0
    return z0 + g0 * e + 0.5 * k * e * e + height_m, g0 + k * e


def sight_distances(table, p, s, eye_m, object_m, reach_m):
    """:func:`sight_distance` for an array of eye stations s [m] at once (numpy).

    Parameters
    ----------
    table : tuple of numpy.ndarray
        The (start, end, z0, g0, k, extension) columns of the grade lines
        (:func:`run_tables`), each extended by at least its stations' reach.
    p : numpy.ndarray
        Index in ``table`` of the piece holding each station (as :func:`distance_function`
        finds it).
    s : numpy.ndarray
        Eye stations. [m]
    eye_m, object_m : numpy.ndarray
        Each station's eye height h₁ and object height h₂ above the road. [m]
    reach_m : numpy.ndarray
        Each station's farthest distance sought. [m]

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Each station's distance to the first hidden object [m] and that object's station [m]
        (``reach_m`` and NaN where none is hidden), as :func:`sight_distance` gives them: the
        same operations per piece, so the same floats. The stations still looking are carried
        from piece to piece, the others dropped.
    """
    import numpy as np

    a0s, bs, z0s, g0s, ks, stop = table
    n = len(s)
    dist, obj = reach_m.copy(), np.full(n, np.nan)
    pos = np.arange(n)
    horizon = np.full(n, -INF)
    limit = s + reach_m
    first, unseen = True, True  # on the eye's own piece; a station with no horizon yet
    with np.errstate(all="ignore"):
        while pos.size:
            a0, b, z0, g0, k = a0s[p], bs[p], z0s[p], g0s[p], ks[p]
            e = s - a0
            wa = np.maximum(e, 0.0)
            b = np.minimum(b, limit)
            wb = b - a0
            live = wb > wa
            half_k = 0.5 * k
            if first:  # the eye (as _start: the same operations)
                z_eye = z0 + g0 * e + half_k * e * e + eye_m
            wt = wb.copy()
            c = np.flatnonzero(k < 0.0)  # crest arcs: the tangent from the eye
            if c.size:
                ec, hc = e[c], half_k[c]
                dz = z_eye[c] - (z0[c] + g0[c] * ec + hc * ec * ec)
                w = ec + np.sqrt(-2.0 * dz / k[c])
                at = (dz > 0.0) & (wa[c] < w) & (w < wb[c])
                c = c[at]  # where it touches the arc ahead, short of the limit: wt < wb
                wt[c] = w[at]
            if first:  # on the eye's own piece there is no horizon yet
                hit, r = np.zeros(pos.size, dtype=bool), np.full(pos.size, np.nan)
            else:  # (a piece the eye has passed, wb <= wa, has no root in (wa, wt])
                r, hit = _first_below_v(np, half_k, g0 - horizon,
                                        z0 + object_m - z_eye + horizon * e, wa, wt)
                if unseen:
                    hit &= horizon > -INF
            t = c[live[c] & ~hit[c]]
            if t.size:  # the line from the eye touches a crest arc: few stations
                x = g0[t] + k[t] * wt[t]
                horizon[t] = np.where(x > horizon[t], x, horizon[t])
                r2, ok2 = _first_below_v(np, half_k[t], g0[t] - horizon[t],
                                         z0[t] + object_m[t] - z_eye[t] + horizon[t] * e[t],
                                         wt[t], wb[t])
                hit[t[ok2]] = True
                r[t[ok2]] = r2[ok2]
            over = live & ~hit & (b > s)
            x = (z0 + g0 * wb + half_k * wb * wb - z_eye) / (b - s)
            horizon = np.where(over & (x > horizon), x, horizon)
            h = np.flatnonzero(hit)
            r, a0h = r[h], a0[h]
            dist[pos[h]] = a0h + r - s[h]
            obj[pos[h]] = a0h + r
            keep = ~hit & (b < limit) & ~stop[p]
            if first:  # every station the piece's end gave a horizon has one from now on
                unseen = not over[keep].all()
            first = False
            pos, p, s = pos[keep], p[keep] + 1, s[keep]
            z_eye, horizon, limit = z_eye[keep], horizon[keep], limit[keep]
            object_m = object_m[keep]
    return dist, obj


def beam_distances(table, p, s, height_m, tan_beta, reach_m):
    """:func:`beam_distance` for an array of headlight stations s [m] at once (numpy).

    Parameters
    ----------
    table, p : as for :func:`sight_distances`
    s : numpy.ndarray
        Headlight stations. [m]
    height_m : numpy.ndarray
        Each station's headlight height h above the road. [m]
    tan_beta : numpy.ndarray
        Tangent of the beam's upward angle β above the vehicle's axis. [-]
    reach_m : numpy.ndarray
        Each station's farthest distance sought. [m]

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        As :func:`beam_distance` gives them, station by station (the same floats).
    """
    import numpy as np

    a0s, bs, z0s, g0s, ks, stop = table
    dist, obj = reach_m.copy(), np.full(len(s), np.nan)
    z_beam, grade = _start(table, p, s, height_m)
    slope = grade + tan_beta
    pos = np.arange(len(s))
    limit = s + reach_m
    with np.errstate(all="ignore"):
        while pos.size:
            a0, b, z0, g0, k = a0s[p], bs[p], z0s[p], g0s[p], ks[p]
            e = s - a0
            wa = np.maximum(e, 0.0)
            wb = np.minimum(b, limit) - a0
            live = wb > wa
            r, ok = _first_below_v(np, -0.5 * k, slope - g0, z_beam - z0 - slope * e, wa, wb)
            hit = live & ok
            dist[pos[hit]] = a0[hit] + r[hit] - s[hit]
            obj[pos[hit]] = a0[hit] + r[hit]
            ended = np.where(live, a0 + wb >= limit, b >= limit)
            keep = ~hit & ~ended & ~stop[p]
            pos, p, s = pos[keep], p[keep] + 1, s[keep]
            z_beam, slope, limit = z_beam[keep], slope[keep], limit[keep]
    return dist, obj
