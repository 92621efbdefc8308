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
  separate profiles, reported. Lines all at z 0 are refused (a 2D drawing gives no elevations);
  all at another one z are read as a level road, with a warning.

``auto`` takes ``3d`` when the chosen entities vary in z, ``profile`` otherwise. Entities inside
blocks count (INSERTs are exploded with their transforms; a block that inserts itself is
refused naming the cycle, and so is a drawing whose nested inserts multiply beyond
``MAX_EXPLODED``, counted before anything is exploded). The layer is ``dxf_layer`` (``A,B``
joins the pieces of several layers), or the only candidate, or the one whose name marks a
design line, or the one whose content stands out (``_rank``); otherwise an error lists the
candidates with what they hold — never a guess among several. Arcs and bulges (vertical
curves) and dense vertices are sampled into points and fitted by ``fit.fit_points``; a profile
drawing's circular arcs also ride on ``Profile.drawn_arcs`` exactly (centre and radius from the
ARC or the bulge), where both axes have one scale (an arc drawn exaggerated is an ellipse in
metres), and the fitted curve that is one of them is checked with its radius (``fit.arcs``).
"""

from __future__ import annotations

import math

from ...frozen import replace

from ...model import ReadResult, Stationing
from ...words import both, failure, issue
from ..options import DxfOptions

# The bounds, tolerances and values of the submodules are importable from here as they were from
# the one module this package replaced.
from .centreline import centrelines
from .drawing import EXACT_M, JOIN_M, MAX_ELEVATION_M, profile_drawing
from .entities import Decoding, Drawn, collect
from .layers import RANK_MARGIN, choose_layers
from .load import (
    INSUNITS_M, MAX_COORD_M, MAX_DEPTH, MAX_DXF_BYTES, MAX_EXPLODED, audit_issues, check_options,
    has_eof, load, drawing_unit)
from .scales import Axis, MAX_LABELS, read_axes

__all__ = ["read", "Axis", "Drawn", "EXACT_M", "INSUNITS_M", "JOIN_M", "MAX_COORD_M", "MAX_DEPTH", "MAX_DXF_BYTES",
           "MAX_ELEVATION_M", "MAX_EXPLODED", "MAX_LABELS", "RANK_MARGIN"]


def read(path: str, options: DxfOptions | None = None) -> ReadResult:
    """Read the design line of a DXF drawing: one profile drawing or the 3D centrelines."""
    path = str(path)
    o = options or DxfOptions()
    check_options(path, o.origin, o.station0, o.datum, o.hscale, o.vscale)
    doc, auditor = load(path)
    unit_issues: list = []
    unit = drawing_unit(doc, unit_issues)
    decoding = Decoding(doc)
    by_layer, texts = collect(path, doc, unit, decoding)
    # The auditor's decoding errors are left out where every such text was read as GBK.
    issues = audit_issues(auditor, decoded=bool(decoding.fixed) and not decoding.left) + unit_issues
    issues += _gbk_issue(doc, decoding) if decoding.fixed else []
    if not by_layer:
        raise failure(path, "file.dxf-no-lines", both("file.dxf-no-eof") if not has_eof(path) else "")
    layers = choose_layers(path, by_layer, o.layer, issues, unit)
    layer, pieces, n_entities = _layer_pieces(path, by_layer, layers)
    if _mode(path, o.mode, layer, pieces, n_entities, issues) == "profile":
        axes = read_axes(path, texts, unit, o.origin, o.station0, o.datum, o.hscale, o.vscale, issues)
        arcs = [(a, d.where) for name in layers for d in by_layer[name] for a in d.arcs]
        profiles = [profile_drawing(path, layer, pieces, axes, issues, arcs)]
    else:  # 3d
        profiles = _centreline_profiles(path, layer, pieces, o, issues)
    stationing = Stationing.for_unit(unit)  # a drawing in feet writes 100-ft stations, a metric one K
    profiles = [replace(p, stationing=stationing) for p in profiles]
    return ReadResult(tuple(profiles), tuple(issues))


def _gbk_issue(doc, decoding: Decoding) -> list:
    """The warning that text not in the file's declared encoding was read as GBK, naming it."""
    names = sorted(decoding.fixed.values())
    shown = ", ".join(map(repr, names[:5])) + (", …" if len(names) > 5 else "")
    return [issue("DXF-ENCODING", "dxf-gbk", len(names), decoding.encoding, doc.dxfversion, shown,
                  location="HEADER/$ACADVER", severity="warning")]


def _layer_pieces(path, by_layer, layers) -> tuple[str, list, int]:
    """The chosen layers' name (``A+B``), their drawable lines (two points or more) and their
    number of entities."""
    layer = "+".join(layers)
    drawn = [d for name in layers for d in by_layer[name]]
    pieces = [d.points for d in drawn if len(d.points) >= 2]
    if not pieces:
        raise failure(path, "file.dxf-not-drawable", repr(layer), location=f"layer {layer}")
    return layer, pieces, len(drawn)


def _centreline_profiles(path, layer, pieces, o: DxfOptions, issues) -> list:
    """The 3D centrelines; the profile drawings' scales, if given, noted as not applying. Lines
    all at z 0 are refused (a 2D drawing: a profile drawing read as 3D gave its drawn line's
    plan length as a flat road's, and passed); all at another one z, a level road, a warning."""
    if _auto_mode(pieces) == "profile":
        z = pieces[0][0][2]
        if z == 0:
            raise failure(path, "file.dxf-3d-flat", repr(layer), location=f"layer {layer}")
        length_m = sum(math.hypot(b[0] - a[0], b[1] - a[1]) for p in pieces for a, b in zip(p, p[1:]))
        issues.append(issue("DXF-3D-LEVEL", "dxf-3d-level", repr(layer), f"{z:g}", f"{length_m:.3f}",
                            location=f"layer {layer}", severity="warning"))
    for name, val in (("--dxf-hscale", o.hscale), ("--dxf-vscale", o.vscale)):
        if val not in (None, 1.0):
            issues.append(issue("DXF-OPTION-IGNORED", "dxf-option-profile", name, asked=True))
    return centrelines(path, layer, pieces, o.station0 or 0.0, issues)


def _mode(path, dxf_mode, layer, pieces, n_entities, issues) -> str:
    """``profile`` or ``3d``: as asked, or ``3d`` where the chosen lines vary in z."""
    mode = dxf_mode or "auto"
    if mode == "auto":
        mode = _auto_mode(pieces)
        kind = both("arg.dxf-3d" if mode == "3d" else "arg.dxf-profile")
        issues.append(issue("DXF-MODE", "dxf-mode", kind, repr(layer), n_entities, location=f"layer {layer}"))
    if mode not in ("profile", "3d"):
        raise failure(path, "file.dxf-mode", repr(mode))
    return mode


def _auto_mode(pieces) -> str:
    """``3d`` where the lines vary in z, ``profile`` where they are flat."""
    zs = [pt[2] for p in pieces for pt in p]
    return "3d" if (max(zs) - min(zs)) > 1e-9 else "profile"
