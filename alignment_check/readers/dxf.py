"""DXF drawings: profile drawings (纵断面图) and 3D centrelines, read through ezdxf's recover loader.

Two kinds of drawing (``dxf_mode``):

* ``profile``: the design grade line drawn in a profile view, x along the station and y up the
  elevation, usually exaggerated vertically: ``station = station0 + (x − x0)·u / hscale`` and
  ``elevation = datum + (y − y0)·u / vscale``, with u the drawing unit in metres ($INSUNITS)
  and hscale/vscale the drawing length per real length (1/2000 and 1/200 for a 1:2000 / 1:200
  drawing in metres; 1.0 for a 1:1 drawing).
* ``3d``: a 3D centreline (POLYLINE, LINE pieces, LWPOLYLINE at an elevation): station is the
  cumulative plan length, elevation is z. Pieces that meet end to end are joined; others are
  separate profiles, reported.

``auto`` takes ``3d`` when the chosen entities vary in z, ``profile`` otherwise. Entities inside
blocks count (INSERTs are exploded with their transforms). The layer is ``dxf_layer``, or the
only candidate, or the one whose name marks a design line; otherwise an error lists the
candidates — never a guess among several. Arcs and bulges (vertical curves) and dense vertices
are sampled into points and fitted into tangents and curves by ``segments.fit_points``.
"""

from __future__ import annotations

import math
import re

from ..errors import InputError
from ..model import PVI, Issue, Profile, ReadResult
from ._common import looks_dense

# $INSUNITS codes to metres (DXF reference, HEADER section).
INSUNITS_M = {1: 0.0254, 2: 0.3048, 3: 1609.344, 4: 0.001, 5: 0.01, 6: 1.0, 7: 1000.0, 8: 2.54e-8, 9: 2.54e-5,
              10: 0.9144, 14: 0.1, 21: 1200.0 / 3937.0}
_CURVES = ("LINE", "ARC", "LWPOLYLINE", "POLYLINE")
_DESIGN = re.compile(r"(^|[^a-z])(fg|pgl|design|profile|prof|grade|vertical|centerline|centreline|cl|alignment|"
                     r"align)([^a-z]|$)|设计|纵断|纵坡|拉坡|中线|中心线", re.IGNORECASE)
_NOT_DESIGN = re.compile(r"ground|(^|[^a-z])(eg|og|exist\w*|terrain|survey)([^a-z]|$)|grid|text|dim|axis|frame|border|"
                         r"title|label|anno|defpoints|地面|网格|标注|文字|原地|图框|坐标|表格", re.IGNORECASE)
MAX_DXF_BYTES = 512 * 1024 * 1024
#: Gaps and overlaps between pieces closed silently below this and with an issue up to JOIN_M.
EXACT_M = 1e-6
JOIN_M = 0.5


def read(path: str, dxf_mode: str = "auto", dxf_layer: str | None = None, dxf_origin=(0.0, 0.0),
         dxf_station0: float | None = None, dxf_datum: float | None = None, dxf_hscale: float | None = None,
         dxf_vscale: float | None = None, **options) -> ReadResult:
    import ezdxf
    from ezdxf import recover

    path = str(path)
    import os

    try:
        size = os.path.getsize(path)
    except OSError as exc:
        raise InputError(path, f"cannot read: {exc.strerror or exc}") from None
    if size > MAX_DXF_BYTES:
        # ezdxf holds a drawing in memory (several times its size): refuse what cannot be a
        # profile drawing rather than exhaust the machine.
        raise InputError(path, f"{size / 2**20:.0f} MB: larger than the {MAX_DXF_BYTES // 2**20} MB a profile "
                         "drawing is allowed")
    try:
        doc, auditor = recover.readfile(path)
    except IOError as exc:
        raise InputError(path, f"cannot read: {exc}") from None
    except ezdxf.DXFStructureError as exc:
        raise InputError(path, f"not a readable DXF file ({exc})") from None
    except Exception as exc:  # ezdxf may raise others on garbage; the batch must go on
        raise InputError(path, f"not a readable DXF file ({type(exc).__name__}: {str(exc)[:120]})") from None
    issues = [Issue("DXF-AUDIT-ERROR", f"{e.message}", _where(e), "warning") for e in auditor.errors]
    issues += [Issue("DXF-AUDIT-FIX", f"repaired: {e.message}", _where(e), "info") for e in auditor.fixes]

    code = doc.header.get("$INSUNITS", 0)
    unit = INSUNITS_M.get(code)
    if unit is None:
        unit = 1.0
        issues.append(Issue("UNITS-ASSUMED", f"$INSUNITS = {code} ({'unitless' if code == 0 else 'unsupported'}): "
                            "drawing units read as metres", "HEADER/$INSUNITS", "info"))

    by_layer: dict[str, list] = {}
    for e in _explode(doc.modelspace(), 0):
        if e.dxftype() in _CURVES:
            by_layer.setdefault(e.dxf.layer, []).append(e)
    if not by_layer:
        raise InputError(path, "no LINE, ARC, LWPOLYLINE or POLYLINE entity in model space"
                         + ("; the file ends without the EOF marker: truncated?" if not _has_eof(path) else ""))
    layer = _choose_layer(path, by_layer, dxf_layer)
    entities = by_layer[layer]
    pieces = [_points(e, unit) for e in entities]
    pieces = [p for p in pieces if len(p) >= 2]
    if not pieces:
        raise InputError(path, f"layer {layer!r} has no drawable line", f"layer {layer}")
    zs = [pt[2] for p in pieces for pt in p]
    mode = dxf_mode or "auto"
    if mode == "auto":
        mode = "3d" if (max(zs) - min(zs)) > 1e-9 else "profile"
        issues.append(Issue("DXF-MODE", f"read as a {'3D centreline' if mode == '3d' else 'profile drawing'} "
                            f"(layer {layer!r}, {len(entities)} entities)", f"layer {layer}", "info"))
    if mode == "profile":
        profiles = [_profile_drawing(path, layer, pieces, unit, dxf_origin or (0.0, 0.0), dxf_station0 or 0.0,
                                     dxf_datum or 0.0, dxf_hscale or 1.0, dxf_vscale or 1.0, issues)]
    elif mode == "3d":
        for name, val in (("--dxf-hscale", dxf_hscale), ("--dxf-vscale", dxf_vscale)):
            if val not in (None, 1.0):
                issues.append(Issue("DXF-OPTION-IGNORED", f"{name} applies to profile drawings only", "", "info"))
        profiles = _centrelines(path, layer, pieces, dxf_station0 or 0.0, issues)
    else:
        raise InputError(path, f"dxf mode must be auto, profile or 3d, not {mode!r}")
    return ReadResult(tuple(profiles), tuple(issues))


def _has_eof(path: str) -> bool:
    try:
        with open(path, "rb") as fh:
            fh.seek(0, 2)
            fh.seek(max(0, fh.tell() - 64))
            return b"EOF" in fh.read()
    except OSError:
        return False


def _where(entry) -> str:
    ent = getattr(entry, "entity", None)
    if ent is None:
        return ""
    try:
        return f"{ent.dxftype()} handle {ent.dxf.handle}"
    except Exception:
        return ""


def _explode(container, depth):
    for e in container:
        if e.dxftype() == "INSERT":
            if depth > 16:
                continue
            try:
                yield from _explode(e.virtual_entities(), depth + 1)
            except Exception:
                continue  # a broken block reference: skipped (the auditor reports it)
        else:
            yield e


def _choose_layer(path: str, by_layer: dict, wanted: str | None) -> str:
    if wanted is not None:
        for name in by_layer:
            if name.casefold() == wanted.casefold():
                return name
        raise InputError(path, f"no line entities on layer {wanted!r}; layers with lines: {_listing(by_layer)}")
    if len(by_layer) == 1:
        return next(iter(by_layer))
    marked = [n for n in by_layer if _DESIGN.search(n) and not _NOT_DESIGN.search(n)]
    if len(marked) == 1:
        return marked[0]
    # Otherwise the one layer left once grids, ground lines, frames and annotation are set aside.
    rest = [n for n in by_layer if not _NOT_DESIGN.search(n)]
    if len(rest) == 1 and not marked:
        return rest[0]
    raise InputError(path, f"several layers could hold the design line: {_listing(by_layer)}; "
                     "choose one with --dxf-layer")


def _listing(by_layer: dict) -> str:
    return ", ".join(f"{n!r} ({len(v)} entities)" for n, v in sorted(by_layer.items()))


def _points(e, unit: float) -> list[tuple[float, float, float]]:
    """Sample an entity into WCS points [m]; arcs every ~1/64 of their sweep (at least)."""
    from ezdxf import path as ezpath

    kind = e.dxftype()
    if kind == "LINE":
        s, t = e.dxf.start, e.dxf.end
        return [(s.x * unit, s.y * unit, s.z * unit), (t.x * unit, t.y * unit, t.z * unit)]
    if kind == "POLYLINE" and (e.is_3d_polyline or not any(v.dxf.hasattr("bulge") and v.dxf.bulge for v in e.vertices)):
        pts = [v.dxf.location for v in e.vertices]
        if e.is_closed and pts:
            pts.append(pts[0])
        if not e.is_3d_polyline:
            elev = e.dxf.elevation.z if e.dxf.hasattr("elevation") else 0.0
            return [(p.x * unit, p.y * unit, elev * unit) for p in pts]
        return [(p.x * unit, p.y * unit, p.z * unit) for p in pts]
    try:
        p = ezpath.make_path(e)
    except Exception:
        return []
    pts = list(p.flattening(distance=1e-4 / unit if unit < 1 else 1e-4, segments=64))
    return [(v.x * unit, v.y * unit, v.z * unit) for v in pts]


def _dedupe(pts):
    out = [pts[0]]
    for p in pts[1:]:
        if abs(p[0] - out[-1][0]) > 1e-9 or abs(p[1] - out[-1][1]) > 1e-9 or abs(p[2] - out[-1][2]) > 1e-9:
            out.append(p)
    return out


def _profile_drawing(path, layer, pieces, unit, origin, station0, datum, hscale, vscale, issues) -> Profile:
    if hscale <= 0 or vscale <= 0:
        raise InputError(path, "--dxf-hscale and --dxf-vscale must be positive")
    x0, y0 = origin[0] * unit, origin[1] * unit

    def st(x):
        return station0 + (x - x0) / hscale

    def el(y):
        return datum + (y - y0) / vscale

    chains = []
    for p in pieces:
        q = [(st(x), el(y)) for x, y, _ in p]
        if q[-1][0] < q[0][0]:
            q.reverse()
        for a, b in zip(q, q[1:]):
            if b[0] < a[0] - 1e-6:
                raise InputError(path, f"the line on layer {layer!r} runs backwards near station {a[0]:.3f} m: "
                                 "a grade line must advance along the station", f"layer {layer}")
        chains.append(q)
    chains.sort(key=lambda c: c[0][0])
    pts = list(chains[0])
    for c in chains[1:]:
        gap = c[0][0] - pts[-1][0]
        dz = c[0][1] - pts[-1][1]
        if abs(gap) <= EXACT_M and abs(dz) <= EXACT_M:
            pts.extend(c[1:])
            continue
        if -JOIN_M <= gap <= JOIN_M and abs(dz) <= JOIN_M / 10:
            issues.append(Issue("DXF-JOINED", f"{'gap' if gap > 0 else 'overlap'} of {abs(gap):.3f} m "
                                f"(elevation {dz:+.3f} m) between pieces closed at station {pts[-1][0]:.3f} m",
                                f"layer {layer}", "warning"))
            if gap < 0:
                c = [q for q in c if q[0] > pts[-1][0] + 1e-6] or c[-1:]
            else:
                c = c[1:] if gap <= EXACT_M else c
            pts.extend(c)
            continue
        raise InputError(path, f"the grade line on layer {layer!r} is broken at station {pts[-1][0]:.3f} m: "
                         f"{'gap' if gap > 0 else 'overlap'} of {abs(gap):.3f} m, elevation step {dz:+.3f} m "
                         f"(more than the {JOIN_M} m the reader closes)", f"layer {layer}")
    return _as_profile(path, layer, "design", [(s, z) for s, z in pts], issues)


def _as_profile(path, layer, name, pts, issues, sampled: bool = False) -> Profile:
    pts = [p for i, p in enumerate(pts) if i == 0 or p[0] > pts[i - 1][0] + 1e-6]
    if len(pts) < 2:
        raise InputError(path, f"the line on layer {layer!r} has fewer than two distinct stations", f"layer {layer}")
    pvis = tuple(PVI(float(s), float(z), location=f"layer {layer}, vertex {i + 1}") for i, (s, z) in enumerate(pts))
    return Profile(source=path, alignment=layer if name == "design" else f"{layer} {name}", name=name, pvis=pvis,
                   kind="points" if (sampled and len(pvis) > 3) or looks_dense(pvis) else "pvi")


def _join_pieces(chains, layer, issues):
    """Join centreline pieces whose ends meet, in either orientation (shapely's linemerge).

    Ends closer than JOIN_M are first snapped to one point (reported when more than a
    micrometre apart): linemerge joins exactly coincident ends only. Z is carried through.
    """
    from shapely.geometry import MultiLineString
    from shapely.ops import linemerge

    if len(chains) == 1:
        return chains
    ends = [(k, 0) for k in range(len(chains))] + [(k, -1) for k in range(len(chains))]
    for n, (k, e) in enumerate(ends):
        for k2, e2 in ends[n + 1:]:
            if k2 == k:
                continue
            a, b = chains[k][e], chains[k2][e2]
            gap = math.dist(a, b)
            if EXACT_M < gap <= JOIN_M:
                issues.append(Issue("DXF-JOINED", f"centreline pieces {gap:.3f} m apart joined", f"layer {layer}",
                                    "warning"))
            if gap <= JOIN_M:
                chains[k2][e2] = a
    merged = linemerge(MultiLineString([c for c in chains if len(c) >= 2]))
    lines = list(merged.geoms) if hasattr(merged, "geoms") else [merged]
    return [[tuple(pt) for pt in line.coords] for line in lines]


def _centrelines(path, layer, pieces, station0, issues) -> list[Profile]:
    chains = _join_pieces([list(_dedupe(p)) for p in pieces], layer, issues)
    if len(chains) > 1:
        issues.append(Issue("DXF-PIECES", f"the centreline on layer {layer!r} is in {len(chains)} pieces that do "
                            "not meet: each is its own profile", f"layer {layer}", "warning"))
    out = []
    for k, c in enumerate(chains, start=1):
        s = station0
        pts = [(s, c[0][2])]
        for a, b in zip(c, c[1:]):
            s += math.hypot(b[0] - a[0], b[1] - a[1])
            pts.append((s, b[2]))
        # A centreline's vertices sample the road (plan curves too), never its PVIs: always fitted.
        out.append(_as_profile(path, layer, "centreline" if len(chains) == 1 else f"piece {k}", pts, issues,
                               sampled=True))
    return out
