"""An IFC alignment's plan (``IfcAlignmentHorizontal`` segments) and its superelevation
(``IfcAnnotation`` events with ``Pset_Superelevation``), in the profile's stations.

Segments: LINE, CIRCULARARC and CLOTHOID as they are; the other transition curves (CUBIC,
HELMERTCURVE, BLOSSCURVE, COSINECURVE, SINECURVE, VIENNESEBEND) as the clothoid between the
same radii (curvature linear along the segment), said in an issue. A radius of 0 is infinite.
The sense of the radii: IFC 4.3 counts + counter-clockwise (left); one exporter in the corpus
(TcpMDT 8.5) writes the opposite. Where the segments' own StartDirections turn the other way
than their radii say (Δθ = L·(1/R₀ + 1/R₁)/2 on each curved segment), the radii are read
with the sign the directions give, said in an issue.

Superelevation events (RC2, TcpMDT): each gives, at its distance along, the cross slope of
``LEFT``, ``RIGHT`` or ``BOTH`` sides (``Superelevation``, a ratio, negative where the surface
falls away from the centreline) and how it goes on to the next event of that side (``LINEAR``
or ``CONST``).
"""

from __future__ import annotations

import itertools
import math
import re
from typing import Any

from ...model import CrossFall, Issue, PlanElement
from ...words import failure, issue
from .entities import GAP_TOL_M, children, is_entity, nested_parameters, number, location_of
from .refs import rc2_horizontal
from .step import RawStep

_KINDS = {"LINE": "line", "CIRCULARARC": "arc", "CLOTHOID": "spiral"}
#: a direction that misses what the radii say by more than this [rad] is no vote either way
_TURN_TOL_RAD = 1e-3


def read_plan(model, alignment, raw: RawStep, f: float, offset_m: float, path: str,
              issues: list[Issue]) -> tuple[PlanElement, ...]:
    """The plan elements [m] of the alignment's (first) horizontal layout, or none."""
    h = _horizontal(model, alignment)
    if h is None:
        return ()
    start, listed = rc2_horizontal(h, raw)
    segments = list(listed.values()) or nested_parameters(h, "IfcAlignmentHorizontalSegment")
    segments = [s for s in segments if is_entity(s, "IfcAlignmentHorizontalSegment")]
    if not segments:
        return ()
    angle = _angle_unit(model)
    read = [_segment(s, path, f, angle, issues) for s in segments]
    flip = _flipped(read, issues, location_of(h))
    out, at = [], start * f + offset_m
    for kind, length, r0, r1, _, where in read:
        if length <= GAP_TOL_M:
            continue
        if flip:
            r0, r1 = (None if r0 is None else -r0), (None if r1 is None else -r1)
        out.append(PlanElement(kind, at, at + length, r0, r1, where))
        at += length
    return tuple(out)


def _horizontal(model, alignment):
    """The alignment's horizontal layout: nested or aggregated, else the file's only one where
    the file has one alignment (the draft links it through an IfcAlignmentCurve)."""
    found = children(alignment, "IfcAlignmentHorizontal")
    if found:
        return found[0]
    every = model.by_type("IfcAlignmentHorizontal")
    return every[0] if len(every) == 1 and len(model.by_type("IfcAlignment")) <= 1 else None


def _angle_unit(model) -> float:
    """Radians per plane-angle unit of the project (radians where none is declared)."""
    from ifcopenshell.util import unit

    try:
        scale = float(unit.calculate_unit_scale(model, "PLANEANGLEUNIT"))
    except Exception:  # noqa: BLE001 (no usable unit: IFC's default, the radian)
        return 1.0
    return scale if math.isfinite(scale) and scale > 0 else 1.0


def _segment(s, path: str, f: float, angle: float, issues: list[Issue]):
    """(kind, length [m], start radius, end radius [m, None infinite], start direction [rad], where)."""
    where = location_of(s)
    length = number(s.SegmentLength, path, where, "SegmentLength") * f
    if length < 0:
        raise failure(path, "file.ifc-negative-length", "SegmentLength", f"{length:g}", location=where)
    r0 = _radius(number(s.StartRadiusOfCurvature, path, where, "StartRadiusOfCurvature", required=False), f)
    r1 = _radius(number(s.EndRadiusOfCurvature, path, where, "EndRadiusOfCurvature", required=False), f)
    direction = number(s.StartDirection, path, where, "StartDirection", required=False)
    kind = _KINDS.get(str(s.PredefinedType))
    if kind is None:
        issues.append(issue("IFC-PLAN-APPROXIMATED", "ifc-plan-spiral", str(s.PredefinedType), location=where,
                            severity="warning"))
        kind = "spiral"
    if kind == "line":
        r0 = r1 = None
    elif kind == "arc":
        r1 = r0
    return kind, length, r0, r1, None if direction is None else direction * angle, where


def _radius(value: float | None, f: float) -> float | None:
    return None if value is None or value == 0 else value * f


def _turn(length: float, r0: float | None, r1: float | None) -> float:
    """The direction change [rad] along a segment whose curvature is linear from 1/r0 to 1/r1."""
    k0 = 0.0 if r0 is None else 1.0 / r0
    k1 = 0.0 if r1 is None else 1.0 / r1
    return length * (k0 + k1) / 2


def _wrapped(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi


def _flipped(read: list, issues: list[Issue], where: str) -> bool:
    """Whether the segments' directions say their radii have the sign opposite to IFC's
    (+ counter-clockwise): a vote of the curved segments that have a next direction."""
    same = flip = 0
    for (_, length, r0, r1, d0, _), nxt in itertools.pairwise(read):
        d1 = nxt[4]
        expected = _turn(length, r0, r1)
        if d0 is None or d1 is None or abs(expected) <= 10 * _TURN_TOL_RAD:
            continue
        turned = d1 - d0
        same += abs(_wrapped(turned - expected)) <= _TURN_TOL_RAD * max(1.0, abs(expected))
        flip += abs(_wrapped(turned + expected)) <= _TURN_TOL_RAD * max(1.0, abs(expected))
    if flip > same:
        issues.append(issue("IFC-PLAN-SENSE", "ifc-plan-sense", flip, same + flip, location=where, severity="warning"))
        return True
    return False


_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def read_superelevation(model, raw: RawStep, f: float, offset_m: float, path: str,
                        issues: list[Issue]) -> tuple[tuple[CrossFall, ...], ...]:
    """The superelevation events' cross-falls (one run), where the file has any."""
    from ifcopenshell.util import element

    events: dict[str, list[tuple[float, float, str, str]]] = {"LEFT": [], "RIGHT": []}
    for ann in model.by_type("IfcAnnotation"):
        pset = element.get_psets(ann).get("Pset_Superelevation")
        if not pset or "Superelevation" not in pset:
            continue
        where = location_of(ann)
        d = _distance_along(ann, raw, path, where) * f + offset_m
        value = -number(pset["Superelevation"], path, where, "Superelevation")  # IFC: negative falls away
        side = str(pset.get("Side") or "BOTH").upper()
        transition = str(pset.get("Transition") or "LINEAR").upper()
        for name in (("LEFT", "RIGHT") if side == "BOTH" else (side,)):
            if name in events:
                events[name].append((d, value, transition, where))
    if not events["LEFT"] or not events["RIGHT"]:
        if events["LEFT"] or events["RIGHT"]:
            issues.append(issue("SUPERELEVATION-IGNORED", "ifc-superelevation-one-side", location="Pset_Superelevation",
                                severity="warning"))
        return ()
    left, right = _side(events["LEFT"]), _side(events["RIGHT"])
    stations = sorted({s for s, _ in left} | {s for s, _ in right})
    run = []
    for s in stations:
        for lv, rv in _values_at(left, right, s):
            run.append(CrossFall(s, lv, rv))
    issues.append(issue("SUPERELEVATION", "ifc-superelevation", len(events["LEFT"]) + len(events["RIGHT"]),
                        "Pset_Superelevation", location="IfcAnnotation"))
    return (tuple(run),)


def _side(events: list[tuple[float, float, str, str]]) -> list[tuple[float, float]]:
    """One side's (station, cross-fall) breakpoints, linear between: a CONST event holds its
    value up to the next event (two points at that station: a step)."""
    events = sorted(events, key=lambda e: e[0])
    out: list[tuple[float, float]] = []
    for (d, v, transition, _), nxt in zip(events, events[1:] + [None]):
        out.append((d, v))
        if nxt is not None and transition == "CONST" and nxt[0] > d:
            out.append((nxt[0], v))
    return out


def _at(points: list[tuple[float, float]], s: float) -> list[float]:
    """The side's value(s) at a station: two where it steps there (before, after), else one;
    outside its events the nearest end's."""
    here = [v for x, v in points if x == s]
    if here:
        return [here[0], here[-1]] if len(here) > 1 else here
    if s <= points[0][0]:
        return [points[0][1]]
    if s >= points[-1][0]:
        return [points[-1][1]]
    for (x0, v0), (x1, v1) in itertools.pairwise(points):
        if x0 < s < x1:
            return [v0 + (v1 - v0) * (s - x0) / (x1 - x0)]
    return [points[-1][1]]


def _values_at(left, right, s: float) -> list[tuple[float, float]]:
    lv, rv = _at(left, s), _at(right, s)
    if len(lv) == len(rv) == 1:
        return [(lv[0], rv[0])]
    return [(lv[0], rv[0]), (lv[-1], rv[-1])]


def _distance_along(ann, raw: RawStep, path: str, where: str) -> float:
    """The DistanceAlong of an annotation's linear placement: through the attributes (ADD2), or
    the first IfcPointByDistanceExpression the placement's text reaches (RC2)."""
    placement = getattr(ann, "ObjectPlacement", None)
    rel = getattr(placement, "RelativePlacement", None)
    location: Any = getattr(rel, "Location", None)
    if is_entity(location, "IfcPointByDistanceExpression"):
        return number(location.DistanceAlong, path, where, "DistanceAlong")
    if placement is not None:
        todo, seen = [placement.id()], set[int]()
        while todo and len(seen) < 50:
            ident = todo.pop(0)
            if ident in seen:
                continue
            seen.add(ident)
            found = raw.args(ident)
            if found is None:
                continue
            if found[0] == "IFCPOINTBYDISTANCEEXPRESSION" and found[1]:
                m = _NUMBER.search(found[1][0].split("(", 1)[-1])
                if m:
                    return float(m.group(0))
            todo += [r for arg in found[1] for r in raw.refs(arg)]
    raise failure(path, "file.ifc-super-no-distance", location=where)
