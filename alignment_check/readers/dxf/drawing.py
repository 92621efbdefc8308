"""A profile drawing's pieces to one profile: snapped and joined end to end, checked for extent."""

from __future__ import annotations

import math

from ...frozen import replace
from ...model import PVI, DrawnArc, Profile
from ...words import both, failure, issue
from ..cleanup import ELEVATION_RANGE_M, MAX_PROFILE_LENGTH_M, looks_dense


#: Gaps and overlaps between pieces closed silently below this and with an issue up to JOIN_M.
EXACT_M = 1e-6
JOIN_M = 0.5


#: Elevations [m] beyond which a drawn line is refused (a datum-shifted drawing is flagged
#: outside −500…9000 m, as the tables are; beyond 10⁵ m the scales or units are wrong, and a
#: grade of "inf %" would follow).
MAX_ELEVATION_M = 1e5


#: Scales of the two axes closer than this fraction (or than their labels fix them) draw a
#: circle in metres as a circle (1:1 in shape); beyond it a drawn arc is an ellipse in metres,
#: its radius no curve's.
SAME_SCALE = 1e-6


def profile_drawing(path, layer, pieces, axes, issues, arcs=()) -> Profile:
    """The profile a drawing's pieces draw on its axes; ``arcs``: (``Arc``, where) of the
    circular arcs among them, the vertical curves of those carried as drawn (``DrawnArc``)."""
    xa, ya = axes

    def st(x):
        return xa.offset + (x - xa.origin_m) / xa.scale

    def el(y):
        return ya.offset + (y - ya.origin_m) / ya.scale

    chains = [_advancing(path, layer, [(st(x), el(y)) for x, y, _ in p]) for p in pieces]
    chains.sort(key=lambda c: c[0][0])
    profile = as_profile(path, layer, "design", _chain(path, layer, chains, issues), issues)
    drawn = _vertical_arcs(layer, arcs, xa, ya, issues)
    return replace(profile, drawn_arcs=drawn) if drawn else profile


def _vertical_arcs(layer, arcs, xa, ya, issues) -> tuple[DrawnArc, ...]:
    """The arcs that are vertical curves (no vertical tangent on them: all above or all below
    their centre) in stations and elevations, where the axes' scales are the same; where they
    differ, none (the arcs are fitted as the other points are), said in a note."""
    if not arcs:
        return ()
    if abs(ya.scale / xa.scale - 1) > SAME_SCALE + xa.scale_band + ya.scale_band:
        issues.append(issue("DXF-ARCS-SCALED", "dxf-arcs-scaled", len(arcs), f"{xa.scale:g}", f"{ya.scale:g}",
                            location=f"layer {layer}"))
        return ()
    out = [c for a, where in arcs if (c := _vertical_arc(a, where, xa, ya)) is not None]
    return tuple(sorted(out))


def _vertical_arc(a, where, xa, ya) -> DrawnArc | None:
    """A circular arc (axes of one scale) as a vertical curve: its ends, where its end tangents
    meet, its end grades (each perpendicular to the radius there), its radius in metres and
    that radius's band from the axes' scale bands (an arc of radius r drawn at h along and v
    up has the radius r·v/h² at its top, r/h at one scale: δR/R = 2·δh + δv). None for an arc
    with a vertical tangent."""
    a0 = a.a0 % (2 * math.pi)
    sweep = (a.a1 - a.a0) % (2 * math.pi)
    upper = 0 < a0 and a0 + sweep < math.pi
    lower = math.pi < a0 and a0 + sweep < 2 * math.pi
    if sweep <= 0 or not (upper or lower):
        return None
    ends = []
    for t in (a0, a0 + sweep):
        x, y = a.end(t)
        s = xa.offset + (x - xa.origin_m) / xa.scale
        z = ya.offset + (y - ya.origin_m) / ya.scale
        ends.append((s, z, -(x - a.cx) / (y - a.cy) * xa.scale / ya.scale))  # drawn slope·h/v
    (s1, z1, g1), (s2, z2, g2) = sorted(ends)
    if g1 == g2 or s2 <= s1:
        return None
    pvi = (z2 - z1 + g1 * s1 - g2 * s2) / (g1 - g2)
    radius = a.r * ya.scale / xa.scale ** 2
    return DrawnArc(s1, s2, pvi, g1, g2, radius, radius * (2 * xa.scale_band + ya.scale_band), where)


def _advancing(path, layer, q):
    """A piece's (station, elevation) points in the order of the station (reversed where drawn
    the other way); one that runs backwards is refused."""
    if q[-1][0] < q[0][0]:
        q.reverse()
    for a, b in zip(q, q[1:]):
        if b[0] < a[0] - 1e-6:
            raise failure(path, "file.dxf-backwards", repr(layer), f"{a[0]:.3f}", location=f"layer {layer}")
    return q


def _chain(path, layer, chains, issues):
    """Pieces sorted by station joined end to start (sorting: n log n)."""
    pts = list(chains[0])
    for c in chains[1:]:
        gap = c[0][0] - pts[-1][0]
        dz = c[0][1] - pts[-1][1]
        if abs(gap) <= EXACT_M and abs(dz) <= EXACT_M:
            pts.extend(c[1:])
            continue
        kind = "gap" if gap > 0 else "overlap"
        if not (-JOIN_M <= gap <= JOIN_M and abs(dz) <= JOIN_M / 10):
            raise failure(path, "file.dxf-broken", repr(layer), f"{pts[-1][0]:.3f}", both("arg." + kind),
                          f"{abs(gap):.3f}", f"{dz:+.3f}", JOIN_M, location=f"layer {layer}")
        issues.append(issue("DXF-JOINED", "dxf-joined", both("arg." + kind), f"{abs(gap):.3f}",
                            f"{dz:+.3f}", f"{pts[-1][0]:.3f}", location=f"layer {layer}", severity="warning"))
        pts.extend(_trimmed(c, gap, pts[-1][0]))
    return pts


def _trimmed(c, gap: float, end_station: float):
    """The next piece as it joins a line ending at ``end_station``: over an overlap, without
    the points it overlaps (its last point at least); over a gap, without its first point
    where that is within EXACT_M of the end's station."""
    if gap < 0:
        return [q for q in c if q[0] > end_station + 1e-6] or c[-1:]
    return c[1:] if gap <= EXACT_M else c


def _check_extent(path, layer, pts, issues) -> None:
    """Stations within 2000 km, elevations within 10⁵ m (refused: the scales or units are
    wrong) and flagged outside −500…9000 m."""
    if abs(pts[0][0]) > MAX_PROFILE_LENGTH_M or pts[-1][0] - pts[0][0] > MAX_PROFILE_LENGTH_M:
        raise failure(path, "file.dxf-too-long", f"{pts[0][0]:.6g}", f"{pts[-1][0]:.6g}",
                      f"{MAX_PROFILE_LENGTH_M / 1000:.0f}", location=f"layer {layer}")
    _check_elevations(path, layer, pts, issues)


def _check_elevations(path, layer, pts, issues) -> None:
    """Elevations within 10⁵ m (refused) and flagged outside −500…9000 m."""
    z_lo, z_hi = min(p[1] for p in pts), max(p[1] for p in pts)
    if not (-MAX_ELEVATION_M <= z_lo and z_hi <= MAX_ELEVATION_M):
        raise failure(path, "file.dxf-elevations", f"{z_lo:.6g}", f"{z_hi:.6g}", location=f"layer {layer}")
    if not (ELEVATION_RANGE_M[0] <= z_lo and z_hi <= ELEVATION_RANGE_M[1]):
        issues.append(issue("ELEVATION-RANGE", "elevation-range", f"{z_lo:.3f}", f"{z_hi:.3f}",
                            f"{ELEVATION_RANGE_M[0]:g}", f"{ELEVATION_RANGE_M[1]:g}", location=f"layer {layer}",
                            severity="warning"))


def as_profile(path, layer, name, pts, issues, sampled: bool = False) -> Profile:
    pts = _distinct_stations(pts)
    if len(pts) < 2:
        raise failure(path, "file.dxf-few-stations", repr(layer), location=f"layer {layer}")
    _check_extent(path, layer, pts, issues)
    pvis = tuple(PVI(float(s), float(z), location=f"layer {layer}, vertex {i + 1}") for i, (s, z) in enumerate(pts))
    return Profile(source=path, alignment=layer if name == "design" else f"{layer} {name}", name=name, pvis=pvis,
                   kind="points" if (sampled and len(pvis) > 3) or looks_dense(pvis) else "pvi")


def _distinct_stations(pts):
    """The points each more than a micrometre further along the station than the point before."""
    return [p for i, p in enumerate(pts) if i == 0 or p[0] > pts[i - 1][0] + 1e-6]


def _snap_ends(chains, layer, issues) -> None:
    """Ends closer than JOIN_M snapped to one point (reported when more than a micrometre apart):
    linemerge joins exactly coincident ends only. A grid of JOIN_M cells holds the ends, so each
    end is compared with the few in its own and the neighbouring cells: linear time (the
    all-pairs comparison took two minutes on 20 000 LINE pieces)."""
    grid: dict = {}
    joined = 0
    for k, chain in enumerate(chains):
        for e in (0, -1):
            a = chain[e]
            cx, cy = math.floor(a[0] / JOIN_M), math.floor(a[1] / JOIN_M)
            hit = _end_near(grid, k, a, cx, cy)
            if hit is not None:
                joined += math.dist(hit, a) > EXACT_M
                chain[e] = hit
            grid.setdefault((cx, cy), []).append((k, chain[e]))
    if joined:
        issues.append(issue("DXF-JOINED", "dxf-snapped", joined, JOIN_M, location=f"layer {layer}", severity="warning"))


def _end_near(grid: dict, k: int, a, cx: int, cy: int):
    """The nearest end of another piece than ``k`` within JOIN_M of ``a``, from the cells around
    ``a``'s cell (cx, cy), or None."""
    near = min(((math.dist(o[1], a), o[1]) for dx in (-1, 0, 1) for dy in (-1, 0, 1)
                for o in grid.get((cx + dx, cy + dy), ()) if o[0] != k), default=None)
    return near[1] if near is not None and near[0] <= JOIN_M else None


def join_pieces(chains, layer, issues):
    """Join centreline pieces whose ends meet, in either orientation (shapely's linemerge). Z is
    carried through."""
    from shapely.geometry import MultiLineString  # type: ignore[import-untyped]
    from shapely.ops import linemerge  # type: ignore[import-untyped]

    if len(chains) == 1:
        return chains
    _snap_ends(chains, layer, issues)
    merged = linemerge(MultiLineString([c for c in chains if len(c) >= 2]))
    lines = list(merged.geoms) if hasattr(merged, "geoms") else [merged]
    return [[tuple(pt) for pt in line.coords] for line in lines]
