"""DXF drawings: profile drawings (纵断面图) and 3D centrelines, read through ezdxf's recover loader.

Two kinds of drawing (``dxf_mode``):

* ``profile``: the design grade line drawn in a profile view, x along the station and y up the
  elevation, usually exaggerated vertically: ``station = station0 + (x − x0)·u / hscale`` and
  ``elevation = datum + (y − y0)·u / vscale``, with u the drawing unit in metres ($INSUNITS)
  and hscale/vscale the drawing length per real length (1/2000 and 1/200 for a 1:2000 / 1:200
  drawing in metres; 1.0 for a 1:1 drawing). Findings never come from drawing units: each
  axis's scale is the option's (``--dxf-hscale``, ``--dxf-vscale``) or, where the drawing
  carries them, read from its labels — station labels (K0+100, …) along x and elevation labels
  (1180, 1190, …) along y, a least-squares line of label position to value giving the scale
  and the origin (``_label_axis``); with neither the drawing is refused, naming the options.
* ``3d``: a 3D centreline (POLYLINE, LINE pieces, LWPOLYLINE at an elevation): station is the
  cumulative plan length, elevation is z. Pieces that meet end to end are joined; others are
  separate profiles, reported.

``auto`` takes ``3d`` when the chosen entities vary in z, ``profile`` otherwise. Entities inside
blocks count (INSERTs are exploded with their transforms; a block that inserts itself is
refused naming the cycle, and so is a drawing whose nested inserts multiply beyond
``MAX_EXPLODED``, counted before anything is exploded). The layer is ``dxf_layer`` (``A,B``
joins the pieces of several layers), or the only candidate, or the one whose name marks a
design line, or the one whose content stands out (``_rank``); otherwise an error lists the
candidates with what they hold — never a guess among several. Arcs and bulges (vertical
curves) and dense vertices are sampled into points and fitted by ``segments.fit_points``.
"""

from __future__ import annotations

import math
import re
from collections import Counter
from typing import NamedTuple

from ..errors import InputError
from ..model import PVI, Issue, Profile, ReadResult
from ..stations import parse_station
from ._common import ELEVATION_RANGE_M, MAX_PROFILE_LENGTH_M, looks_dense

# $INSUNITS codes to metres (DXF reference, HEADER section).
INSUNITS_M = {1: 0.0254, 2: 0.3048, 3: 1609.344, 4: 0.001, 5: 0.01, 6: 1.0, 7: 1000.0, 8: 2.54e-8, 9: 2.54e-5,
              10: 0.9144, 14: 0.1, 21: 1200.0 / 3937.0}
_CURVES = ("LINE", "ARC", "LWPOLYLINE", "POLYLINE")
# Design-line layer names in several languages: English, German (Achse, Gradiente), Italian
# (asse, tracciato, livelletta), French (axe, tracé), Spanish/Portuguese (eje, eixo, rasante),
# Chinese (设计线, 中线, 中心线, 路线, 线路, 纵断面, 拉坡).
_DESIGN = re.compile(r"(^|[^a-z])(fg|pgl|design|profile|prof|grade|vertical|centerline|centreline|cl|c_l|alignment|"
                     r"align|axis|achse|gradiente|asse|tracciato|livelletta|axe|trac[eé]|eje|eixo|rasante)([^a-z]|$)|"
                     r"设计|纵断|纵坡|拉坡|中线|中心线|路线|线路", re.IGNORECASE)
_NOT_DESIGN = re.compile(r"ground|(^|[^a-z])(eg|og|exist\w*|terrain|survey)([^a-z]|$)|grid|text|dim|frame|border|"
                         r"title|label|anno|defpoints|gelände|terreno|地面|网格|标注|文字|原地|图框|坐标|表格", re.IGNORECASE)
MAX_DXF_BYTES = 512 * 1024 * 1024
#: Gaps and overlaps between pieces closed silently below this and with an issue up to JOIN_M.
EXACT_M = 1e-6
JOIN_M = 0.5
#: Entities a drawing may hold once its blocks are exploded: a profile drawing or a centreline
#: has tens of thousands; nested inserts that multiply (3 inserts a level, 14 levels: 4.8
#: million) would exhaust the memory and the time. Counted from the block table first.
MAX_EXPLODED = 500_000
#: Blocks nested deeper than this are refused (no drawing needs it; a chain of distinct blocks
#: would otherwise recurse without bound).
MAX_DEPTH = 16
#: No drawing coordinate is farther from the origin than this [m] (national grid coordinates
#: are below 10⁷ m); beyond it a number is garbage (1e300), refused like other formats refuse it.
MAX_COORD_M = 1e8
#: Elevations [m] beyond which a drawn line is refused (a datum-shifted drawing is flagged
#: outside −500…9000 m, as the tables are; beyond 10⁵ m the scales or units are wrong, and a
#: grade of "inf %" would follow).
MAX_ELEVATION_M = 1e5


class Drawn(NamedTuple):
    """One drawn entity as points [m], with what the layer ranking needs."""

    points: list
    closed: bool
    in_block: bool
    where: str


def read(path: str, dxf_mode: str = "auto", dxf_layer: str | None = None, dxf_origin=None,
         dxf_station0: float | None = None, dxf_datum: float | None = None, dxf_hscale: float | None = None,
         dxf_vscale: float | None = None, **options) -> ReadResult:
    path = str(path)
    _check_options(path, dxf_origin, dxf_station0, dxf_datum, dxf_hscale, dxf_vscale)
    doc, auditor = _load(path)
    issues = _audit_issues(auditor)
    unit = _unit(doc, issues)
    by_layer, texts = _collect(path, doc, unit)
    if not by_layer:
        raise InputError(path, "no LINE, ARC, LWPOLYLINE or POLYLINE entity in model space"
                         + ("; the file ends without the EOF marker: truncated?" if not _has_eof(path) else ""))
    layers = _choose_layers(path, by_layer, dxf_layer, issues)
    layer = "+".join(layers)
    drawn = [d for name in layers for d in by_layer[name]]
    pieces = [d.points for d in drawn if len(d.points) >= 2]
    if not pieces:
        raise InputError(path, f"layer {layer!r} has no drawable line", f"layer {layer}")
    mode = _mode(path, dxf_mode, layer, pieces, len(drawn), issues)
    if mode == "profile":
        axes = _axes(path, texts, unit, dxf_origin, dxf_station0, dxf_datum, dxf_hscale, dxf_vscale, issues)
        profiles = [_profile_drawing(path, layer, pieces, axes, issues)]
    elif mode == "3d":
        for name, val in (("--dxf-hscale", dxf_hscale), ("--dxf-vscale", dxf_vscale)):
            if val not in (None, 1.0):
                issues.append(Issue("DXF-OPTION-IGNORED", f"{name} applies to profile drawings only", "", "info"))
        profiles = _centrelines(path, layer, pieces, dxf_station0 or 0.0, issues)
    return ReadResult(tuple(profiles), tuple(issues))


def _mode(path, dxf_mode, layer, pieces, n_entities, issues) -> str:
    """``profile`` or ``3d``: as asked, or ``3d`` where the chosen lines vary in z."""
    mode = dxf_mode or "auto"
    if mode == "auto":
        zs = [pt[2] for p in pieces for pt in p]
        mode = "3d" if (max(zs) - min(zs)) > 1e-9 else "profile"
        issues.append(Issue("DXF-MODE", f"read as a {'3D centreline' if mode == '3d' else 'profile drawing'} "
                            f"(layer {layer!r}, {n_entities} entities)", f"layer {layer}", "info"))
    if mode not in ("profile", "3d"):
        raise InputError(path, f"dxf mode must be auto, profile or 3d, not {mode!r}")
    return mode


def _check_options(path, origin, station0, datum, hscale, vscale) -> None:
    """Every number from an option finite, the scales positive: never silently 1.0."""
    for name, value in (("--dxf-hscale", hscale), ("--dxf-vscale", vscale)):
        if value is not None and not (math.isfinite(value) and value > 0):
            raise InputError(path, f"{name} {value!r}: a scale must be a positive finite number "
                             "(drawing length per real length, e.g. 0.0005 for 1:2000 in metres)")
    for name, value in (("--dxf-station0", station0), ("--dxf-datum", datum)):
        if value is not None and not (math.isfinite(value) and abs(value) <= MAX_PROFILE_LENGTH_M):
            raise InputError(path, f"{name} {value!r}: must be a finite number of metres")
    if origin is not None and not all(math.isfinite(v) and abs(v) <= MAX_COORD_M for v in origin):
        raise InputError(path, f"--dxf-origin {origin!r}: must be two finite drawing coordinates")


def _load(path: str):
    import os

    import ezdxf
    from ezdxf import recover

    import stat

    try:
        st = os.stat(path)
    except OSError as exc:
        raise InputError(path, f"cannot read: {exc.strerror or exc}") from None
    if not stat.S_ISREG(st.st_mode):
        # A FIFO would block the reader and a device (/dev/zero) reports size 0 and never ends.
        raise InputError(path, "not a regular file (a device, FIFO, socket or folder): not read")
    size = st.st_size
    if size > MAX_DXF_BYTES:
        # ezdxf holds a drawing in memory (several times its size): refuse what cannot be a
        # profile drawing rather than exhaust the machine.
        raise InputError(path, f"{size / 2**20:.0f} MB: larger than the {MAX_DXF_BYTES // 2**20} MB a profile "
                         "drawing is allowed")
    try:
        return recover.readfile(path)
    except IOError as exc:
        raise InputError(path, f"cannot read: {exc}") from None
    except ezdxf.DXFStructureError as exc:
        raise InputError(path, f"not a readable DXF file ({exc})") from None
    except Exception as exc:  # ezdxf may raise others on garbage; the batch must go on
        raise InputError(path, f"not a readable DXF file ({type(exc).__name__}: {str(exc)[:120]})") from None


def _audit_issues(auditor) -> list[Issue]:
    """The auditor's errors and repairs as counts by kind (a damaged file has hundreds of the
    same repair), each with its first message and place as the example."""
    out = []
    for entries, code, severity, verb in ((auditor.errors, "DXF-AUDIT-ERROR", "warning", "unrepaired"),
                                          (auditor.fixes, "DXF-AUDIT-FIX", "info", "repaired")):
        kinds: dict = {}
        for e in entries:
            kinds.setdefault(getattr(e, "code", None), []).append(e)
        for kind, group in kinds.items():
            name = getattr(kind, "name", str(kind)).replace("_", " ").lower()
            first = group[0]
            out.append(Issue(code, f"{verb}: {len(group)} × {name} (first: {first.message})", _where(first),
                             severity))
    return out


def _unit(doc, issues) -> float:
    code = doc.header.get("$INSUNITS", 0)
    unit = INSUNITS_M.get(code)
    if unit is None:
        unit = 1.0
        issues.append(Issue("UNITS-ASSUMED", f"$INSUNITS = {code} ({'unitless' if code == 0 else 'unsupported'}): "
                            "drawing units read as metres", "HEADER/$INSUNITS", "info"))
    return unit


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


# --- exploding blocks ---------------------------------------------------------------------

def _repeats(insert) -> int:
    """How many copies an INSERT (or MINSERT, rows × columns) places."""
    try:
        return max(1, int(insert.dxf.get("row_count", 1))) * max(1, int(insert.dxf.get("column_count", 1)))
    except (TypeError, ValueError):
        return 1


def _exploded_size(path: str, doc, container, chain: tuple = (), memo: dict | None = None) -> int:
    """The number of entities ``container`` holds once every INSERT is exploded, from the block
    table without exploding anything (each block counted once: linear in the drawing's size).
    A block that inserts itself, directly or through others, is refused naming the cycle."""
    memo = {} if memo is None else memo
    total = 0
    for e in container:
        if e.dxftype() != "INSERT":
            total += 1
            continue
        name = e.dxf.get("name", "")
        if name in chain:
            cycle = " → ".join(chain[chain.index(name):] + (name,))
            raise InputError(path, f"block {name!r} inserts itself ({cycle}): a drawing without end", f"block {name}")
        if len(chain) >= MAX_DEPTH:
            raise InputError(path, f"blocks nested more than {MAX_DEPTH} deep ({' → '.join(chain[:4])} → …)",
                             f"block {name}")
        if name not in memo:
            block = doc.blocks.get(name)
            memo[name] = 0 if block is None else _exploded_size(path, doc, block, chain + (name,), memo)
        total += _repeats(e) * memo[name]
        if total > MAX_EXPLODED:
            break  # enough to refuse; no need to count the rest
    return total


def _explode(container, depth=0):
    for e in container:
        if e.dxftype() == "INSERT":
            # A station tick is often a block with the station as an attribute (ATTRIB).
            yield from ((a, True) for a in getattr(e, "attribs", ()))
            try:
                yield from ((v, True) for v, _ in _explode(e.virtual_entities(), depth + 1))
            except InputError:
                raise
            except Exception:
                continue  # a broken block reference: skipped (the auditor reports it)
        else:
            yield e, depth > 0


def _collect(path: str, doc, unit: float):
    """The line entities by layer (as points) and the texts (value, x, y [m]) of model space."""
    msp = doc.modelspace()
    size = _exploded_size(path, doc, msp)
    if size > MAX_EXPLODED:
        raise InputError(path, f"more than {MAX_EXPLODED:,} entities once its blocks are exploded (nested inserts "
                         "that multiply): not a profile drawing or a centreline")
    by_layer: dict[str, list[Drawn]] = {}
    texts: list[tuple[str, float, float]] = []
    for k, (e, in_block) in enumerate(_explode(msp)):
        kind = e.dxftype()
        if kind in _CURVES:
            where = _entity_where(e, k)
            pts = _points(e, unit)
            _check_points(path, pts, where)
            by_layer.setdefault(e.dxf.layer, []).append(Drawn(pts, _is_closed(e), in_block, where))
        elif kind in ("TEXT", "MTEXT", "ATTRIB"):
            label = _text(e, unit)
            if label is not None:
                texts.append(label)
    return by_layer, texts


def _entity_where(e, k: int) -> str:
    handle = e.dxf.get("handle", None)
    return f"{e.dxftype()} handle {handle}" if handle else f"{e.dxftype()} (entity {k + 1}, inside a block)"


def _check_points(path, pts, where) -> None:
    """Every vertex finite and on this planet: a NaN or 1e300 vertex is refused naming its entity
    (never dropped with its neighbour)."""
    for i, p in enumerate(pts):
        if not all(math.isfinite(c) and abs(c) <= MAX_COORD_M for c in p):
            raise InputError(path, f"vertex {i + 1} ({', '.join(f'{c:.6g}' for c in p)}) is "
                             f"{'not finite' if not all(map(math.isfinite, p)) else 'farther than any drawing reaches'}"
                             f" (limit {MAX_COORD_M:.0e} m from the origin)", where)


def _is_closed(e) -> bool:
    try:
        return bool(e.closed) if e.dxftype() == "LWPOLYLINE" else bool(e.dxftype() == "POLYLINE" and e.is_closed)
    except Exception:
        return False


def _text(e, unit: float):
    try:
        value = e.plain_text() if e.dxftype() == "MTEXT" else e.dxf.text
        point = e.dxf.insert if e.dxftype() == "MTEXT" else e.get_placement()[1]
    except Exception:
        return None
    value = value.strip()
    if not value or len(value) > 40:
        return None
    return value, point[0] * unit, point[1] * unit


def _points(e, unit: float) -> list[tuple[float, float, float]]:
    """Sample an entity into WCS points [m]; arcs every ~1/64 of their sweep (at least)."""
    from ezdxf import path as ezpath

    kind = e.dxftype()
    if kind == "LINE":
        s, t = e.dxf.start, e.dxf.end
        return [(s.x * unit, s.y * unit, s.z * unit), (t.x * unit, t.y * unit, t.z * unit)]
    if kind == "POLYLINE" and (e.is_3d_polyline or not any(v.dxf.hasattr("bulge") and v.dxf.bulge for v in e.vertices)):
        return _polyline_vertices(e, unit)
    raw = _defining_points(e)
    if any(not all(math.isfinite(c) and abs(c) * unit <= MAX_COORD_M for c in v) for v in raw):
        # A NaN drops out of ezdxf's path (or fails it) and a huge arc flattens into millions of
        # points: the defining points as they are, for _check_points to refuse.
        return [(x * unit, y * unit, 0.0) for x, y in raw]
    try:
        p = ezpath.make_path(e)
    except Exception:
        return []
    pts = list(p.flattening(distance=_flattening_distance(raw, unit), segments=64))
    return [(v.x * unit, v.y * unit, v.z * unit) for v in pts]


def _flattening_distance(raw, unit: float) -> float:
    """The largest distance [drawing units] of a flattened curve from the true one: 0.1 mm, or
    1e-7 of the entity's size where that is more (a curve of 10⁸ m at 0.1 mm: 10⁶ points)."""
    extent = max((max(c) - min(c) for c in zip(*raw)), default=0.0) if raw else 0.0
    return max(1e-4 / unit if unit < 1 else 1e-4, 1e-7 * extent)


def _defining_points(e) -> list[tuple[float, float]]:
    """The points that define an ARC or a bulged polyline (an arc's centre widened by its radius
    both ways), in drawing units."""
    try:
        if e.dxftype() == "ARC":
            c, r = e.dxf.center, e.dxf.radius
            return [(c.x - r, c.y - r), (c.x + r, c.y + r)]
        if e.dxftype() == "LWPOLYLINE":
            return [(x, y) for x, y, _ in e.get_points("xyb")]
        return [(v.dxf.location.x, v.dxf.location.y) for v in e.vertices]
    except Exception:
        return []


def _polyline_vertices(e, unit: float) -> list[tuple[float, float, float]]:
    """A POLYLINE without bulges: its vertices as they are (z from the entity for a 2D one)."""
    pts = [v.dxf.location for v in e.vertices]
    if e.is_closed and pts:
        pts.append(pts[0])
    if not e.is_3d_polyline:
        elev = e.dxf.elevation.z if e.dxf.hasattr("elevation") else 0.0
        return [(p.x * unit, p.y * unit, elev * unit) for p in pts]
    return [(p.x * unit, p.y * unit, p.z * unit) for p in pts]


def _dedupe(pts):
    out = [pts[0]]
    for p in pts[1:]:
        if abs(p[0] - out[-1][0]) > 1e-9 or abs(p[1] - out[-1][1]) > 1e-9 or abs(p[2] - out[-1][2]) > 1e-9:
            out.append(p)
    return out


# --- choosing the layer -------------------------------------------------------------------

def _choose_layers(path: str, by_layer: dict, wanted: str | None, issues: list[Issue]) -> list[str]:
    if wanted is not None:
        return _named_layers(path, by_layer, wanted, issues)
    if len(by_layer) == 1:
        return [next(iter(by_layer))]
    marked = [n for n in by_layer if _DESIGN.search(n) and not _NOT_DESIGN.search(n)]
    if len(marked) == 1:
        return marked
    # Otherwise the one layer left once grids, ground lines, frames and annotation are set aside,
    # or the one whose content stands out.
    rest = [n for n in by_layer if not _NOT_DESIGN.search(n)]
    if len(rest) == 1 and not marked:
        return rest
    ranked = _rank(marked or rest or list(by_layer), by_layer)
    if ranked is not None:
        issues.append(Issue("DXF-LAYER-RANKED", f"layer {ranked[0]!r} chosen by what it holds: {ranked[1]}",
                            f"layer {ranked[0]}", "info"))
        return [ranked[0]]
    raise InputError(path, f"several layers could hold the design line: {_listing(by_layer)}; "
                     "choose one with --dxf-layer (A,B joins several)")


def _named_layers(path: str, by_layer: dict, wanted: str, issues: list[Issue]) -> list[str]:
    """The layers ``--dxf-layer A,B`` names (case-insensitive), their pieces read as one line."""
    out: list[str] = []
    whole = [n for n in by_layer if n.casefold() == wanted.strip().casefold()]
    parts = [wanted.strip()] if whole else [w.strip() for w in wanted.split(",") if w.strip()]
    for part in parts:  # a layer whose own name has a comma is taken whole
        hit = [n for n in by_layer if n.casefold() == part.casefold()]
        if not hit:
            raise InputError(path, f"no line entities on layer {part!r}; layers with lines: {_listing(by_layer)}")
        out += [h for h in hit if h not in out]
    if not out:
        raise InputError(path, f"--dxf-layer {wanted!r} names no layer")
    if len(out) > 1:
        issues.append(Issue("DXF-LAYERS-JOINED", f"the pieces of layers {', '.join(map(repr, out))} read as one "
                            "line", "", "info"))
    return out


#: The best layer's line length must exceed every other's this many times to be chosen unasked.
RANK_MARGIN = 5.0


def _line_length(d: Drawn) -> float:
    return sum(math.dist(a[:2], b[:2]) for a, b in zip(d.points, d.points[1:]))


def _varies_in_z(drawn: list[Drawn]) -> bool:
    return any(max(p[2] for p in d.points) - min(p[2] for p in d.points) > 1e-6 for d in drawn if len(d.points) >= 2)


def _open_line(drawn: list[Drawn]) -> tuple[float, int]:
    """Length [m] and vertex count of what can be a design line: open lines, not small symbols
    inserted from blocks (closed shapes and block symbols are markers, not the line)."""
    lines = [d for d in drawn if not d.closed and not (d.in_block and len(d.points) <= 5)]
    return sum(_line_length(d) for d in lines), sum(len(d.points) for d in lines)


def _rank(names: list[str], by_layer: dict):
    """(layer, why) where one layer's open lines are at least RANK_MARGIN times as long as any
    other's (in a 3D drawing only layers varying in z compete); None when none stands out."""
    varies = {n: _varies_in_z(by_layer[n]) for n in names}
    pool = [n for n in names if varies[n]] or names
    score = {n: _open_line(by_layer[n]) for n in pool}
    order = sorted(pool, key=lambda n: -score[n][0])
    best = order[0]
    second = score[order[1]][0] if len(order) > 1 else 0.0
    if score[best][0] <= 0 or score[best][0] < RANK_MARGIN * second:
        return None
    why = (f"{score[best][0]:.0f} m of open line in {score[best][1]} vertices"
           + (", varying in z" if varies[best] else "")
           + (f", against at most {second:.0f} m on any other candidate layer" if len(order) > 1 else ""))
    return best, why


def _listing(by_layer: dict) -> str:
    return ", ".join(f"{n!r} ({len(v)} entities, {sum(_line_length(d) for d in v):.0f} m)"
                     for n, v in sorted(by_layer.items()))


# --- profile drawings: the axes -----------------------------------------------------------

class Axis(NamedTuple):
    """value = offset + (coordinate [m] − origin [m]) / scale."""

    offset: float
    origin_m: float
    scale: float


def _axes(path, texts, unit, origin, station0, datum, hscale, vscale, issues) -> tuple[Axis, Axis]:
    """The station axis and the elevation axis: each from its options or the drawing's labels."""
    # Labels are in the drawing's length unit where it is a foot (stations as 100-ft stations,
    # 11+00 = 1100 ft), in metres otherwise (K notation).
    label_m = unit if unit in (INSUNITS_M[2], INSUNITS_M[21]) else 1.0
    x_axis = _axis(path, "station", texts, 0, hscale, origin, station0, unit, issues, label_m)
    y_axis = _axis(path, "elevation", texts, 1, vscale, origin, datum, unit, issues, label_m)
    return x_axis, y_axis


_OPTIONS = {"station": ("--dxf-hscale", "--dxf-station0"), "elevation": ("--dxf-vscale", "--dxf-datum")}


def _axis(path, what, texts, k, scale, origin, offset, unit, issues, label_m=1.0) -> Axis:
    fitted = _label_axis(texts, what, label_m)
    scale_opt, offset_opt = _OPTIONS[what]
    if scale is not None:
        return _option_axis(what, k, fitted, scale, origin, offset, unit, issues)
    if fitted is None:
        raise InputError(path, f"profile drawing without a {what} scale: no {scale_opt} given and no {what} labels "
                         f"({'K0+100, …' if k == 0 else '1180, 1190, …'}) to read it from; give {scale_opt}, "
                         f"--dxf-origin and {offset_opt} (findings are never made in drawing units)")
    axis, n, lo, hi, misfit = fitted
    if origin is not None or offset is not None:
        issues.append(Issue("DXF-OPTION-IGNORED", f"{what} axis read from its labels: --dxf-origin / {offset_opt} "
                            f"apply with {scale_opt} only", "", "info"))
    issues.append(Issue("DXF-SCALE-DERIVED", f"{what} axis read from {n} labels ({lo} … {hi}): 1 drawing unit = "
                        f"{unit / axis.scale:.6g} m ({scale_opt} {axis.scale:.6g}), "
                        f"{'x' if k == 0 else 'y'} = 0 is {what} {axis.offset:.3f} m, largest label misfit "
                        f"{misfit:.3f} m" + (" (labels in feet, stations as 100-ft stations)" if label_m != 1.0 else ""),
                        "", "info"))
    return axis


def _option_axis(what, k, fitted, scale, origin, offset, unit, issues) -> Axis:
    """An axis from the options; what was not given (origin, station0, datum) is 0, stated."""
    scale_opt, offset_opt = _OPTIONS[what]
    if fitted is not None and abs(fitted[0].scale - scale) > 0.01 * scale:
        issues.append(Issue("DXF-SCALE-DISAGREES", f"{scale_opt} {scale:g} differs from the {what} labels' "
                            f"{fitted[0].scale:g}; the option is used", "", "warning"))
    missing = [name for name, value in (("--dxf-origin", origin), (offset_opt, offset)) if value is None]
    if missing:
        issues.append(Issue("DXF-ORIGIN-ASSUMED", f"{what} axis: {' and '.join(missing)} not given: "
                            f"{'x' if k == 0 else 'y'} = {(origin or (0.0, 0.0))[k]:g} read as {what} "
                            f"{offset or 0.0:g} m", "", "info"))
    return Axis(offset or 0.0, (origin or (0.0, 0.0))[k] * unit, scale)


def _label_values(texts, what, label_m=1.0):
    """(value [m], coordinate [m], text) of the labels of one axis: stations (K notation, or
    100-ft stations where the labels are in feet: ``label_m`` ≠ 1) along x, plain numbers in
    the elevation range along y."""
    out = []
    for text, x, y in texts:
        t = text.replace(" ", "")
        if what == "station":
            if "+" not in t and "＋" not in t:
                continue
            try:
                out.append((parse_station(t, 1000.0 if label_m == 1.0 else 100.0) * label_m, x, text))
            except ValueError:
                continue
        else:
            try:
                value = float(t) * label_m
            except ValueError:
                continue
            if math.isfinite(value) and ELEVATION_RANGE_M[0] <= value <= ELEVATION_RANGE_M[1]:
                out.append((value, y, text))
    return out


#: Labels read for one axis at most (a drawing repeats its grid labels on every sheet).
MAX_LABELS = 400


def _label_axis(texts, what, label_m=1.0):
    """(Axis, labels used, first, last, largest misfit [m]) from the labels of one axis, or None.

    Robust before least squares: the line through a pair of labels that most other labels
    agree with (within 5 % of the labels' usual step) picks the inliers (annotation that
    happens to be a number or a station is left out); the inliers' least-squares line of value
    against position gives the scale and the origin. At least three labels must agree, on
    distinct positions, with values rising along the axis."""
    labels = _label_values(texts, what, label_m)[:MAX_LABELS]
    values = sorted({v for v, _, _ in labels})
    if len(values) < 3:
        return None
    steps = sorted(b - a for a, b in zip(values, values[1:]))
    tol = max(0.05 * steps[len(steps) // 2], 1e-3)
    inliers = _consensus(labels, tol)
    if inliers is None:
        return None
    import numpy as np

    v = np.array([p[0] for p in inliers])
    c = np.array([p[1] for p in inliers])
    slope, intercept = np.polyfit(c, v, 1)
    if not slope > 0:
        return None
    misfit = float(np.max(np.abs(v - (intercept + slope * c))))
    ordered = sorted(inliers)
    return (Axis(float(intercept), 0.0, float(1.0 / slope)), len(inliers), ordered[0][2], ordered[-1][2], misfit)


def _consensus(labels, tol):
    """The labels on the line through the pair of labels (of the first 60) that most labels
    agree with, all pairs at once (a pairs × labels array), or None under three."""
    import numpy as np

    v = np.array([p[0] for p in labels])
    c = np.array([p[1] for p in labels])
    i, j = np.triu_indices(min(len(labels), 60), 1)
    dc, dv = c[j] - c[i], v[j] - v[i]
    keep = (np.abs(dc) > 1e-9) & (np.abs(dv) >= tol)
    i, j, dc, dv = i[keep], j[keep], dc[keep], dv[keep]
    slope = dv / dc
    rising = slope > 0
    if not rising.any():
        return None
    i, slope = i[rising], slope[rising]
    agree = np.abs(v[None, :] - (v[i][:, None] + slope[:, None] * (c[None, :] - c[i][:, None]))) <= tol
    best = agree[int(np.argmax(agree.sum(axis=1)))]
    chosen = [p for p, ok in zip(labels, best.tolist()) if ok]
    positions = {round(p[1], 9) for p in chosen}
    return chosen if len(chosen) >= 3 and len(positions) >= 3 else None


# --- profile drawings: the line -----------------------------------------------------------

def _profile_drawing(path, layer, pieces, axes, issues) -> Profile:
    xa, ya = axes

    def st(x):
        return xa.offset + (x - xa.origin_m) / xa.scale

    def el(y):
        return ya.offset + (y - ya.origin_m) / ya.scale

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
    return _as_profile(path, layer, "design", _chain(path, layer, chains, issues), issues)


def _chain(path, layer, chains, issues):
    """Pieces sorted by station joined end to start (sorting: n log n)."""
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
    return pts


def _check_extent(path, layer, pts, issues) -> None:
    """Stations within 2000 km, elevations within 10⁵ m (refused: the scales or units are
    wrong) and flagged outside −500…9000 m."""
    if abs(pts[0][0]) > MAX_PROFILE_LENGTH_M or pts[-1][0] - pts[0][0] > MAX_PROFILE_LENGTH_M:
        raise InputError(path, f"stations {pts[0][0]:.6g} to {pts[-1][0]:.6g} m: longer than any road "
                         f"({MAX_PROFILE_LENGTH_M / 1000:.0f} km); check the scales and units", f"layer {layer}")
    z_lo, z_hi = min(p[1] for p in pts), max(p[1] for p in pts)
    if not (-MAX_ELEVATION_M <= z_lo and z_hi <= MAX_ELEVATION_M):
        raise InputError(path, f"elevations {z_lo:.6g} to {z_hi:.6g} m: no road is there; check the scales, the "
                         "datum and the units", f"layer {layer}")
    if not (ELEVATION_RANGE_M[0] <= z_lo and z_hi <= ELEVATION_RANGE_M[1]):
        issues.append(Issue("ELEVATION-RANGE", f"elevations {z_lo:.3f} to {z_hi:.3f} m reach outside "
                            f"{ELEVATION_RANGE_M[0]:g}..{ELEVATION_RANGE_M[1]:g} m", f"layer {layer}"))


def _as_profile(path, layer, name, pts, issues, sampled: bool = False) -> Profile:
    pts = [p for i, p in enumerate(pts) if i == 0 or p[0] > pts[i - 1][0] + 1e-6]
    if len(pts) < 2:
        raise InputError(path, f"the line on layer {layer!r} has fewer than two distinct stations", f"layer {layer}")
    _check_extent(path, layer, pts, issues)
    pvis = tuple(PVI(float(s), float(z), location=f"layer {layer}, vertex {i + 1}") for i, (s, z) in enumerate(pts))
    return Profile(source=path, alignment=layer if name == "design" else f"{layer} {name}", name=name, pvis=pvis,
                   kind="points" if (sampled and len(pvis) > 3) or looks_dense(pvis) else "pvi")


# --- 3D centrelines -----------------------------------------------------------------------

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
            hit = None
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    for other in grid.get((cx + dx, cy + dy), ()):
                        if other[0] != k and math.dist(other[1], a) <= JOIN_M:
                            hit = other[1]
                            break
            if hit is not None:
                joined += math.dist(hit, a) > EXACT_M
                chain[e] = hit
            grid.setdefault((cx, cy), []).append((k, chain[e]))
    if joined:
        issues.append(Issue("DXF-JOINED", f"{joined} centreline piece end(s) up to {JOIN_M} m apart snapped together",
                            f"layer {layer}", "warning"))


def _join_pieces(chains, layer, issues):
    """Join centreline pieces whose ends meet, in either orientation (shapely's linemerge). Z is
    carried through."""
    from shapely.geometry import MultiLineString
    from shapely.ops import linemerge

    if len(chains) == 1:
        return chains
    _snap_ends(chains, layer, issues)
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
