"""The crest arcs' grazing quartics of many zones at once with numpy (:class:`.events.ArcWork`):
:func:`.events._tangent_within`, :func:`..sightevents.kept` and :func:`..sightevents.poly_roots`
elementwise, the scalar code's operations in its order, so the same floats (its candidates may
come in another order: they are a set of stations). A stretch of values (a span, a polynomial's
monotone stretch) is a row of flat columns with its owner's index."""

from __future__ import annotations

from itertools import chain
from typing import Any

from ..sightevents import ROOT_TOLERANCE_M, SLACK_M, bracketed, no_root, quartic, value


def grazing_all(arcs: list[tuple[float, ...]],
                lines: list) -> tuple[list[int], list[float]] | None:
    """The stations of :func:`.events._grazing` for every object piece (:func:`_triples_v`) of
    every eye piece (:func:`_pairs_v`) of every crest arc of :class:`.events.ArcWork` (``arcs``,
    on ``lines``): (each station's arc, the stations); None where a value is not finite (left
    to the scalar code, whose comparisons decide it)."""
    import numpy as np

    ac = np.fromiter(chain.from_iterable(arcs), dtype=float,
                     count=len(arcs) * len(arcs[0])).reshape(len(arcs), -1).T
    tables = [np.array(line.p, dtype=float).T for line in lines]
    if not (np.isfinite(ac).all() and all(np.isfinite(t).all() for t in tables)):
        return None
    with np.errstate(all="ignore"):
        pc = _pairs_v(np, ac, tables)
        arc, x0, dd0, dd1, dd2, c2, length, r, lo, hi, length2 = pc[:11]
        pair, o_lo_x, o_hi_x, *pp = _triples_v(np, pc, tables)
        span_owner, w_lo, w_hi = _tangent_within_v(np, dd0, dd1, dd2, c2, length, length2, r, lo,
                                                     hi)
        # every span of each triple's pair (spans are sorted by pair)
        count = np.bincount(span_owner, minlength=x0.size)
        start = np.cumsum(count) - count
        reps = count[pair]
        t = np.repeat(np.arange(pair.size), reps)
        span = start[pair[t]] + np.arange(t.size) - np.repeat(np.cumsum(reps) - reps, reps)
        o_lo, o_hi = o_lo_x[t], o_hi_x[t]
        v_lo = np.where(o_lo > w_lo[span], o_lo, w_lo[span])  # max(w_lo, o_lo), Python's
        v_hi = np.where(o_hi < w_hi[span], o_hi, w_hi[span])  # min(w_hi, o_hi)
        p0, p1, p2 = pp[0][t], pp[1][t], pp[2][t]
        owner, a, b = kept_v(np, [(-p0, -p1, -p2)], v_lo, v_hi)
        tr = t[owner]
        k = pair[tr]
        rr, cc = r[k], c2[k]
        q = quartic([pp[0][tr], pp[1][tr], pp[2][tr]], 4.0 * rr * rr * cc,
                    [dd0[k], dd1[k], dd2[k]])
        row, x = poly_roots_v(np, q, a, b)
        k = k[row]
        dv = value([dd0[k], dd1[k], dd2[k]], x)
        u = x + np.sqrt(-dv / c2[k])
        ok = ((dv > 0.0) & (0.0 - SLACK_M <= u) & (u <= length[k] + SLACK_M)
              & (u < x + r[k] + SLACK_M))
    return arc[k[ok]].astype(np.intp).tolist(), (x0[k] + x)[ok].tolist()


def _pairs_v(np, ac, tables: list) -> tuple:
    """Each arc's eye pieces as :meth:`.events.ArcWork.pairs` lists them, its columns, from the
    arcs' columns and each grade line's pieces' (start, end, z0, g0, k) columns ``tables``."""
    which, x0, c0, c1, c2, h1, h2, r, length, length2, s_lo, s_hi, near = ac
    out = []
    for n, piece in enumerate(tables):
        m = np.flatnonzero(which == n)
        first = np.maximum(np.searchsorted(piece[0], s_lo[m], side="right") - 1, 0)
        last = np.maximum(np.searchsorted(piece[0], s_hi[m], side="left"), first + 1)
        k, i = _expand(np, m, first, last)
        a0, b0, z0, g0, kk = piece[:, i]
        i_lo = np.where(a0 > near[k], a0, near[k])  # max(near, start), Python's
        i_hi = np.where(b0 < s_hi[k], b0, s_hi[k])  # min(s_hi, end)
        keep = ~(i_hi < i_lo)
        k, i_lo, i_hi, a0, z0, g0, kk = (v[keep] for v in (k, i_lo, i_hi, a0, z0, g0, kk))
        xk = x0[k]
        d = a0 - xk
        e0, e1, e2 = z0 - g0 * d + 0.5 * kk * d * d, g0 - kk * d, 0.5 * kk
        out.append((k.astype(float), xk, e0 + h1[k] - c0[k], e1 - c1[k], e2 - c2[k], c2[k],
                    length[k], r[k], i_lo - xk, i_hi - xk, length2[k], which[k], i_lo, i_hi,
                    e0, e1, e2, h1[k], h2[k], c1[k]))
    return tuple(np.concatenate(c) for c in zip(*out))


def _expand(np, rows, first, last) -> tuple:
    """(row, index) for every index in [first, last) of each row."""
    reps = last - first
    row = np.repeat(rows, reps)
    return row, np.repeat(first, reps) + np.arange(row.size) - np.repeat(np.cumsum(reps) - reps,
                                                                         reps)


def _triples_v(np, pc, tables: list) -> tuple:
    """Each pair's object pieces as :meth:`.events.ArcWork.solve` loops over them: (pair,
    o_lo − x0, o_hi − x0, pp₀, pp₁, pp₂) columns, the same operations."""
    x0, c2, r = pc[1], pc[5], pc[7]
    which, i_lo, i_hi, e0, e1, e2, h1, h2, c1 = pc[11:]
    out = []
    for n, piece in enumerate(tables):
        m = np.flatnonzero(which == n)
        rm = r[m]
        first = np.maximum(np.searchsorted(piece[0], i_lo[m] + rm, side="right") - 1, 0)
        last = np.maximum(np.searchsorted(piece[0], i_hi[m] + rm, side="left"), first + 1)
        p, jo = _expand(np, m, first, last)
        a0, b0, z0, g0, k = piece[:, jo]
        rp, lo_p, hi_p = r[p], i_lo[p], i_hi[p]
        up, down = a0 - rp - SLACK_M, b0 - rp + SLACK_M
        o_lo = np.where(up > lo_p, up, lo_p)  # max(i_lo, …), Python's
        o_hi = np.where(down < hi_p, down, hi_p)  # min(i_hi, …)
        keep = ~(o_hi < o_lo)
        p, o_lo, o_hi, rp = p[keep], o_lo[keep], o_hi[keep], rp[keep]
        a0, z0, g0, k = a0[keep], z0[keep], g0[keep], k[keep]
        xp = x0[p]
        d = a0 - xp
        o0, o1, o2 = z0 - g0 * d + 0.5 * k * d * d, g0 - k * d, 0.5 * k
        ao0 = o0 + o1 * rp + o2 * rp * rp + h2[p] - e0[p] - h1[p]
        ao1 = o1 + 2.0 * o2 * rp - e1[p]
        out.append((p, o_lo - xp, o_hi - xp, ao0 - rp * c1[p], ao1 - 2.0 * rp * c2[p],
                    o2 - e2[p]))
    return tuple(np.concatenate(c) for c in zip(*out))


def _tangent_within_v(np, dd0, dd1, dd2, c2, length, length2, r, lo, hi) -> tuple:
    """:func:`.events._tangent_within` of every pair: (pair, w_lo, w_hi) of its spans, sorted
    by pair (and, within one, by the scalar code's order); ``length2`` the arc's length
    squared as Python's ``**`` gives it."""
    ahead = [-(dd0 + c2 * length2), -(dd1 - 2.0 * c2 * length), -(dd2 + c2)]
    short = [-(dd0 + c2 * r * r), -dd1, -dd2]
    behind = np.flatnonzero(lo < 0.0)  # the eye behind the arc's start: x < 0
    m = behind
    top = np.where(0.0 < hi[m], 0.0, hi[m])  # min(hi, 0.0), Python's
    first = kept_v(np, [tuple(c[m] for c in ahead), tuple(c[m] for c in short),
                        (dd0[m], dd1[m], dd2[m] + c2[m]), (dd0[m], dd1[m], dd2[m])], lo[m], top)
    m = np.flatnonzero(hi > 0.0)
    bottom = np.where(0.0 > lo[m], 0.0, lo[m])  # max(lo, 0.0)
    second = kept_v(np, [tuple(c[m] for c in ahead), tuple(c[m] for c in short),
                         (dd0[m], dd1[m], dd2[m])], bottom, hi[m])
    owner = np.concatenate((behind[first[0]], m[second[0]]))
    part = np.concatenate((np.zeros(first[0].size), np.ones(second[0].size)))
    w_lo, w_hi = np.concatenate((first[1], second[1])), np.concatenate((first[2], second[2]))
    order = np.lexsort((np.arange(owner.size), part, owner))
    return owner[order], w_lo[order], w_hi[order]


def kept_v(np, conditions: list[tuple], lo, hi) -> tuple:
    """:func:`..sightevents.kept` of every row (its conditions' coefficients (c₀, c₁, c₂) as
    columns, [lo, hi]): (row, a, b) of each stretch kept, sorted by row and station."""
    owner = np.flatnonzero(~(hi < lo))
    a, b = lo[owner], hi[owner]
    for c0, c1, c2 in conditions:
        x1, x2, count = quadratic_v(np, c2[owner], c1[owner], c0[owner])
        k0, k1, k2 = c0[owner], c1[owner], c2[owner]
        pieces = []
        u = a
        for x, valid in ((x1, count >= 1), (x2, count >= 2)):
            inside = valid & (u < x) & (x < b)
            m = 0.5 * (u + x)
            pieces.append((u, x, inside & (k0 + m * (k1 + m * k2) >= 0.0)))
            u = np.where(inside, x, u)
        m = 0.5 * (u + b)
        pieces.append((u, b, k0 + m * (k1 + m * k2) >= 0.0))
        keep = np.stack([p[2] for p in pieces], axis=1)
        rows = np.repeat(owner[:, None], 3, axis=1)[keep]
        a = np.stack([p[0] for p in pieces], axis=1)[keep]
        b = np.stack([p[1] for p in pieces], axis=1)[keep]
        owner = rows
    if not owner.size:
        return owner, a, b
    # merged where the last one's end, widened, reaches the next one's start less 2 SLACK_M
    joins = np.concatenate(([False], (owner[1:] == owner[:-1])
                            & (b[:-1] + SLACK_M >= a[1:] - 2 * SLACK_M)))
    starts = np.flatnonzero(~joins)
    ends = np.append(starts[1:], owner.size) - 1
    return owner[starts], a[starts] - SLACK_M, b[ends] + SLACK_M


def quadratic_v(np, a, b, c) -> tuple:
    """:func:`..sightevents.sorted_roots` elementwise: (first root, second root, how many)."""
    disc = b * b - 4.0 * a * c
    q = -0.5 * (b + np.copysign(np.sqrt(disc), b))
    r1, r2 = q / a, c / q
    swap = r2 < r1
    x1, x2 = np.where(swap, r2, r1), np.where(swap, r1, r2)
    count = np.where(disc < 0.0, 0, np.where(q == 0.0, 1, 2))
    x1 = np.where(q == 0.0, 0.0, x1)
    lin = a == 0.0
    x1 = np.where(lin, -c / b, x1)
    count = np.where(lin, np.where(b != 0.0, 1, 0), count)
    return x1, x2, count


def poly_roots_v(np, c: list, lo, hi) -> tuple:
    """:func:`..sightevents.poly_roots` of every row (five coefficient columns, ascending;
    [lo, hi]): (row, root) of each root."""
    c0, c1, c2, c3, c4 = c
    deg = np.where(c4 != 0.0, 4, np.where(c3 != 0.0, 3, np.where(c2 != 0.0, 2,
                                                                 np.where(c1 != 0.0, 1, 0))))
    ok = (deg > 0) & ~(hi < lo)
    rows, roots = [], []
    m = np.flatnonzero(ok & (deg <= 2))
    x1, x2, count = quadratic_v(np, np.where(deg[m] == 2, c2[m], 0.0), c1[m], c0[m])
    for x, valid in ((x1, count >= 1), (x2, count >= 2)):
        keep = valid & (lo[m] <= x) & (x <= hi[m])
        rows.append(m[keep])
        roots.append(x[keep])
    for d in (3, 4):
        m = np.flatnonzero(ok & (deg == d))
        if m.size:
            row, x = _monotone_roots(np, [v[m] for v in c[:d + 1]], lo[m], hi[m])
            rows.append(m[row])
            roots.append(x)
    return np.concatenate(rows), np.concatenate(roots)


def _monotone_roots(np, c: list, lo, hi) -> tuple:
    """:func:`..sightevents.poly_roots` of rows of one degree (3 or 4) past its closed form:
    on each monotone stretch between the roots of the derivative."""
    empty = no_root([v.copy() for v in c], lo, hi)
    keep = np.flatnonzero(~empty)
    c, lo, hi = [v[keep] for v in c], lo[keep], hi[keep]
    n = lo.size
    deriv = [j * c[j] for j in range(1, len(c))]
    deriv += [np.zeros(n)] * (5 - len(deriv))
    t_row, t = poly_roots_v(np, deriv, lo, hi)
    # each row's turns, sorted, then its hi repeated: [lo, turns..., hi, hi...]
    width = int(np.bincount(t_row, minlength=n).max()) if t_row.size else 0
    grid = np.repeat(hi[:, None], width + 2, axis=1)
    grid[:, 0] = lo
    if width:
        order = np.lexsort((t, t_row))
        t_row, t = t_row[order], t[order]
        counts = np.bincount(t_row, minlength=n)
        col = np.arange(t.size) - np.repeat(np.cumsum(counts) - counts, counts)
        grid[t_row, col + 1] = t
    f: Any = value([v[:, None] for v in c], grid)  # elementwise: an array
    rows, roots = [np.flatnonzero(f[:, 0] == 0.0)], [lo[f[:, 0] == 0.0]]
    fa, fb = f[:, :-1], f[:, 1:]
    at_b = fb == 0.0
    r, j = np.nonzero(at_b)
    rows.append(r)
    roots.append(grid[r, j + 1])
    cross = ~at_b & (fa != 0.0) & ((fa < 0.0) != (fb < 0.0))
    r, j = np.nonzero(cross)
    if r.size:
        rows.append(r)
        roots.append(_bracketed_v(np, [v[r] for v in c], grid[r, j], grid[r, j + 1],
                                  fa[r, j], fb[r, j]))
    return keep[np.concatenate(rows)], np.concatenate(roots)


#: :func:`_bracketed_v` finishes this many rows or fewer one by one (a round of numpy
#: operations costs more than a few rows' scalar rounds).
SCALAR_TAIL = 12


def _bracketed_v(np, c: list, a, b, fa, fb):
    """:func:`..sightevents.bracketed` elementwise (its regula falsi's rounds, each row until
    its own end)."""
    a, b, fa, fb = a.copy(), b.copy(), fa.copy(), fb.copy()
    side = np.zeros(a.size, dtype=np.int8)
    out = np.full(a.size, np.nan)
    act = np.arange(a.size)
    for done_rounds in range(200):
        if act.size <= SCALAR_TAIL:  # the last few rows' rounds one by one: the same floats
            for n in act.tolist():
                out[n] = bracketed([float(v[n]) for v in c], float(a[n]), float(b[n]),
                                   float(fa[n]), float(fb[n]), int(side[n]), 200 - done_rounds)
            return out
        done = b[act] - a[act] <= ROOT_TOLERANCE_M
        if done.any():
            end = act[done]
            out[end] = 0.5 * (a[end] + b[end])
            act = act[~done]
        if not act.size:
            break
        ta, tb, tfa, tfb, ts = a[act], b[act], fa[act], fb[act], side[act]
        cc = [v[act] for v in c]
        width = tb - ta
        m = np.where(tfa != tfb, ta + (tb - ta) * (tfa / (tfa - tfb)), 0.5 * (ta + tb))
        m = np.where((ta < m) & (m < tb), m, 0.5 * (ta + tb))
        fm = value(cc, m)
        same = (fm < 0.0) == (tfa < 0.0)
        na, nfa = np.where(same, m, ta), np.where(same, fm, np.where(ts == 2, tfa * 0.5, tfa))
        nb, nfb = np.where(same, tb, m), np.where(same, np.where(ts == 1, tfb * 0.5, tfb), fm)
        ns = np.where(same, 1, 2).astype(np.int8)
        second = (fm != 0.0) & (nb - na > 0.5 * width)
        s = np.flatnonzero(second)
        m2 = 0.5 * (na[s] + nb[s])
        fm2 = value([v[s] for v in cc], m2)
        same2 = (fm2 < 0.0) == (nfa[s] < 0.0)
        na[s], nfa[s] = np.where(same2, m2, na[s]), np.where(same2, fm2, nfa[s])
        nb[s], nfb[s] = np.where(same2, nb[s], m2), np.where(same2, nfb[s], fm2)
        found = fm == 0.0
        out[act[found]] = m[found]
        found2 = np.zeros(act.size, dtype=bool)
        found2[s[fm2 == 0.0]] = True
        out[act[found2]] = m2[fm2 == 0.0]
        a[act], b[act], fa[act], fb[act], side[act] = na, nb, nfa, nfb, ns
        act = act[~found & ~found2]
    out[act] = 0.5 * (a[act] + b[act])
    return out
