"""The drawn entities of a DXF drawing, by layer, as points in metres, and its texts."""

from __future__ import annotations

import math
import re
from ...frozen import NamedTuple

from ...errors import InputError
from ...words import both, failure
from .load import MAX_COORD_M, MAX_EXPLODED, explode, exploded_size


_CURVES = ("LINE", "ARC", "LWPOLYLINE", "POLYLINE")


class Drawn(NamedTuple):
    """One drawn entity as points [m], with what the layer ranking needs."""

    points: list
    closed: bool
    in_block: bool
    where: str
    #: the circular arcs it draws (ARC, bulges) exactly, as :data:`Arc` values [m]
    arcs: tuple = ()


class Arc(NamedTuple):
    """A drawn circular arc in the drawing's plane: centre and radius [m], counter-clockwise
    from angle ``a0`` to ``a1`` [rad]."""

    cx: float
    cy: float
    r: float
    a0: float
    a1: float

    def end(self, a: float) -> tuple[float, float]:
        """The point [m] at angle ``a``."""
        return self.cx + self.r * math.cos(a), self.cy + self.r * math.sin(a)


def collect(path: str, doc, unit: float, decoding: Decoding | None = None):
    """The line entities by layer (as points) and the texts (value, x, y [m]) of model space;
    text that did not decode as the file says read as GBK where it decodes so (``decoding``
    records which)."""
    msp = doc.modelspace()
    _check_size(path, doc, msp)
    decoding = decoding if decoding is not None else Decoding(doc)
    by_layer: dict[str, list[Drawn]] = {}
    texts: list[tuple[str, float, float]] = []
    for k, (e, in_block) in enumerate(explode(msp)):
        kind = e.dxftype()
        if kind in _CURVES:
            where = _entity_where(e, k)
            pts = _points(e, unit)
            _check_points(path, pts, where)
            layer = decoding.text(e.dxf.layer)
            by_layer.setdefault(layer, []).append(Drawn(pts, _is_closed(e), in_block, where, drawn_arcs(e, unit)))
        elif kind in ("TEXT", "MTEXT", "ATTRIB"):
            label = _text(e, unit)
            if label is not None:
                texts.append((decoding.text(label[0]), label[1], label[2]))
    return by_layer, texts


#: The characters ezdxf's loader leaves for bytes that did not decode ("surrogateescape").
_UNDECODED = re.compile("[\udc80-\udcff]")


class Decoding:
    """Text the loader could not decode as the file says (UTF-8 from DXF R2007 on, the header's
    $DWGCODEPAGE before): its bytes, kept by ezdxf as surrogates, decoded as GBK (a Chinese
    drawing written by a program that ignores the rule), as the CSV and .zdm readers fall back
    to it. ``fixed``: the strings so read; ``left``: those that do not decode as GBK either."""

    def __init__(self, doc):
        version = getattr(doc, "dxfversion", "AC1009")
        self.encoding = "utf-8" if version >= "AC1021" else (getattr(doc, "encoding", None) or "cp1252")
        self.fixed: dict[str, str] = {}
        self.left: set[str] = set()

    def text(self, s: str) -> str:
        """``s`` as GBK where it holds undecoded bytes that decode so, else as it is."""
        if not isinstance(s, str) or not _UNDECODED.search(s):
            return s
        if s in self.fixed:
            return self.fixed[s]
        try:
            out = s.encode(self.encoding, "surrogateescape").decode("gbk")
        except (UnicodeError, LookupError):
            self.left.add(s)
            return s
        self.fixed[s] = out
        return out


def _check_size(path: str, doc, msp) -> None:
    """At most MAX_EXPLODED entities once the blocks are exploded, counted before exploding any."""
    if exploded_size(path, doc, msp) > MAX_EXPLODED:
        raise failure(path, "file.dxf-exploded", f"{MAX_EXPLODED:,}")


def _entity_where(e, k: int) -> str:
    handle = e.dxf.get("handle", None)
    return f"{e.dxftype()} handle {handle}" if handle else f"{e.dxftype()} (entity {k + 1}, inside a block)"


def _check_points(path, pts, where) -> None:
    """Every vertex finite and on this planet: a NaN or 1e300 vertex is refused naming its entity
    (never dropped with its neighbour)."""
    for i, p in enumerate(pts):
        if not all(math.isfinite(c) and abs(c) <= MAX_COORD_M for c in p):
            raise _bad_vertex(path, i, p, where)


def _bad_vertex(path, i: int, p, where) -> InputError:
    """The refusal of vertex ``i`` (from 0), not finite or beyond MAX_COORD_M."""
    what = "arg.dxf-not-finite" if not all(map(math.isfinite, p)) else "arg.dxf-too-far"
    return failure(path, "file.dxf-vertex", i + 1, ", ".join(f"{c:.6g}" for c in p), both(what),
                   f"{MAX_COORD_M:.0e}", location=where)


def _is_closed(e) -> bool:
    try:
        return bool(e.closed) if e.dxftype() == "LWPOLYLINE" else bool(e.dxftype() == "POLYLINE" and e.is_closed)
    except Exception:
        return False


def _text(e, unit: float):
    try:
        if e.dxftype() == "MTEXT":
            value, point = e.plain_text(), e.dxf.insert
        else:
            value, point = e.dxf.text, e.get_placement()[1]
    except Exception:
        return None
    value = value.strip()
    if not value or len(value) > 40:
        return None
    return value, point[0] * unit, point[1] * unit


def _points(e, unit: float) -> list[tuple[float, float, float]]:
    """Sample an entity into WCS points [m]; arcs every ~1/64 of their sweep (at least)."""
    kind = e.dxftype()
    if kind == "LINE":
        s, t = e.dxf.start, e.dxf.end
        return [(s.x * unit, s.y * unit, s.z * unit), (t.x * unit, t.y * unit, t.z * unit)]
    if kind == "POLYLINE" and (e.is_3d_polyline or not _has_bulges(e)):
        return _polyline_vertices(e, unit)
    return _curve_points(e, unit)


def _has_bulges(e) -> bool:
    """Whether a POLYLINE has a bulged vertex (an arc between it and the next)."""
    return any(v.dxf.hasattr("bulge") and v.dxf.bulge for v in e.vertices)


def _curve_points(e, unit: float) -> list[tuple[float, float, float]]:
    """An ARC, an LWPOLYLINE or a bulged POLYLINE flattened into WCS points [m] by ezdxf's path."""
    from ezdxf import path as ezpath

    raw = _defining_points(e)
    if not all(math.isfinite(c) and abs(c) * unit <= MAX_COORD_M for v in raw for c in v):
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


def drawn_arcs(e, unit: float) -> tuple[Arc, ...]:
    """The circular arcs an ARC or a bulged polyline draws [m], exactly (the flattened points
    only approximate them); none for an entity off the drawing's plane (an extrusion other
    than +z: its arcs are ellipses in the WCS) or one whose numbers fail."""
    kind = e.dxftype()
    if kind not in ("ARC", "LWPOLYLINE", "POLYLINE"):
        return ()
    try:
        ex = e.dxf.get("extrusion", (0.0, 0.0, 1.0))
        if abs(ex[0]) > 1e-12 or abs(ex[1]) > 1e-12 or ex[2] <= 0:
            return ()
        if kind == "ARC":
            c, r = e.dxf.center, e.dxf.radius
            arcs = [Arc(c.x, c.y, r, math.radians(e.dxf.start_angle), math.radians(e.dxf.end_angle))]
        else:
            arcs = _bulge_arcs(e)
    except Exception:
        return ()
    return tuple(Arc(a.cx * unit, a.cy * unit, a.r * unit, a.a0, a.a1) for a in arcs
                 if all(math.isfinite(v) and abs(v) * unit <= MAX_COORD_M for v in a) and a.r > 0)


def _bulge_arcs(e) -> list[Arc]:
    """The arcs of a polyline's bulged vertices (each from its vertex to the next): ezdxf's
    ``bulge_to_arc`` gives the centre, the radius (R = c / (2·sin(2·atan|b|)) for a chord c: the
    bulge b = tan(φ/4) of the included angle φ) and the angles, counter-clockwise."""
    from ezdxf.math import bulge_to_arc

    if e.dxftype() == "LWPOLYLINE":
        verts = [(x, y, b) for x, y, b in e.get_points("xyb")]
        closed = bool(e.closed)
    elif e.is_2d_polyline:
        verts = [(v.dxf.location.x, v.dxf.location.y, v.dxf.get("bulge", 0.0)) for v in e.vertices]
        closed = bool(e.is_closed)
    else:
        return []
    pairs = list(zip(verts, verts[1:])) + ([(verts[-1], verts[0])] if closed and verts else [])
    out = []
    for (x1, y1, b), (x2, y2, _) in pairs:
        if b and (x1, y1) != (x2, y2):
            c, a0, a1, r = bulge_to_arc((x1, y1), (x2, y2), b)
            out.append(Arc(c.x, c.y, r, a0, a1))
    return out


def _polyline_vertices(e, unit: float) -> list[tuple[float, float, float]]:
    """A POLYLINE without bulges: its vertices as they are (z from the entity for a 2D one)."""
    pts = [v.dxf.location for v in e.vertices]
    if e.is_closed and pts:
        pts.append(pts[0])
    if not e.is_3d_polyline:
        elev = e.dxf.elevation.z if e.dxf.hasattr("elevation") else 0.0
        return [(p.x * unit, p.y * unit, elev * unit) for p in pts]
    return [(p.x * unit, p.y * unit, p.z * unit) for p in pts]


def dedupe(pts):
    out = [pts[0]]
    for p in pts[1:]:
        if abs(p[0] - out[-1][0]) > 1e-9 or abs(p[1] - out[-1][1]) > 1e-9 or abs(p[2] - out[-1][2]) > 1e-9:
            out.append(p)
    return out
