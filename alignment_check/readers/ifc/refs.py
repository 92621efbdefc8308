"""Units and referents of an IFC file: the length unit, which alignment owns a vertical
alignment, the horizontal range, and the stationing (IfcReferent) with its station equations."""

from __future__ import annotations

import math
from typing import Any

from ...errors import InputError
from ...model import Issue, StationEquation
from .entities import _GAP_TOL_M, _by_id, _children, _is, _name, _nested_parameters, _number, _where
from .step import _RawStep


def _length_unit(model, path: str, issues: list[Issue]) -> float:
    """Metres per length unit of the project (IfcSIUnit with its prefix, or a conversion-based
    unit such as the foot), through IfcOpenShell's unit utilities."""
    import ifcopenshell.util.unit as unit

    projects = model.by_type("IfcProject")
    assignment: Any = projects[0].UnitsInContext if projects else None
    units = assignment.Units if _is(assignment, "IfcUnitAssignment") else ()
    lengths = [u for u in units or () if _is(u, "IfcNamedUnit") and u.UnitType == "LENGTHUNIT"]
    if not lengths:
        issues.append(Issue("UNITS-ASSUMED", "no length unit declared (IfcProject.UnitsInContext): lengths "
                            "read as metres", "IfcProject", "warning"))
        return 1.0
    try:
        factor = float(unit.calculate_unit_scale(model, "LENGTHUNIT"))
    except Exception as exc:  # a conversion-based unit without its factor, say
        raise InputError(path, f"cannot work out the length unit ({type(exc).__name__}: {exc})",
                         f"#{lengths[0].id()}") from None
    if not (math.isfinite(factor) and factor > 0):
        raise InputError(path, f"length unit factor {factor!r} is not a positive number", f"#{lengths[0].id()}")
    if factor != 1.0:
        issues.append(Issue("UNITS", f"length unit {unit.get_full_unit_name(lengths[0])} = {factor:g} m",
                            f"#{lengths[0].id()}", "info"))
    return factor


def _owners(model, verticals, raw: _RawStep, issues: list[Issue]) -> dict:
    """The IfcAlignment of each vertical: nested (ADD2), aggregated (RC2), or referenced through
    an IfcAlignmentCurve (draft); the only alignment of the file otherwise, said so."""
    alignments = model.by_type("IfcAlignment")
    out = {}
    for v in verticals:
        owner = _related_alignment(v)
        if owner is None:
            owner = _referencing_alignment(v, alignments, raw)
        if owner is None and len(alignments) == 1 and len(verticals) == 1:
            owner = alignments[0]
            issues.append(Issue("IFC-LINK-ASSUMED", f"{_where(v)} is not linked to an IfcAlignment: taken as "
                                f"the vertical of the file's only alignment {_name(owner)!r}", _where(v), "warning"))
        if owner is None:
            issues.append(Issue("IFC-LINK-MISSING", f"{_where(v)} belongs to no IfcAlignment: named after "
                                "itself", _where(v), "warning"))
        out[v.id()] = owner
    return out


def _related_alignment(v):
    for rel in tuple(getattr(v, "Nests", ()) or ()) + tuple(getattr(v, "Decomposes", ()) or ()):
        parent = getattr(rel, "RelatingObject", None)
        if _is(parent, "IfcAlignment"):
            return parent
    return None


def _referencing_alignment(v, alignments, raw: _RawStep):
    """The alignment whose written attributes reference the vertical directly or through one
    instance IfcOpenShell did not know (the draft's IfcAlignmentCurve)."""
    for a in alignments:
        found = raw.args(a.id())
        if found is None:
            continue
        for ref in (r for arg in found[1] for r in raw.refs(arg)):
            if ref == v.id():
                return a
            inner = raw.args(ref)
            if inner is not None and inner[0] == "IFCALIGNMENTCURVE" and \
                    v.id() in [r for arg in inner[1] for r in raw.refs(arg)]:
                return a
    return None


def _horizontal_range(alignment, raw: _RawStep, f: float) -> tuple[float | None, float | None]:
    """Start and end distance along of the alignment's horizontal layout, where known: RC2's
    StartDistAlong attribute plus the segment lengths (ADD2 has no start attribute: 0)."""
    for h in _children(alignment, "IfcAlignmentHorizontal") if alignment is not None else ():
        start, segments = 0.0, {}
        found = raw.args(h.id())
        if found is not None and len(found[1]) >= 9 and len(found[1]) > len(h):  # RC2: ..., StartDistAlong, (Segments)
            try:
                start = float(found[1][7])
            except ValueError:
                start = 0.0
            segments = {r: _by_id(h, r) for r in raw.refs(found[1][8])}
        segments.update((seg.id(), seg) for seg in _nested_parameters(h, "IfcAlignmentHorizontalSegment"))
        values: list[Any] = [getattr(x, "wrappedValue", x) for x in (getattr(s, "SegmentLength", None) for s in segments.values())]
        if not values or any(isinstance(x, bool) or not isinstance(x, (int, float)) for x in values):
            return start * f, None
        return start * f, (start + sum(values)) * f
    return None, None


def _stationing(alignment, f: float, first_m: float, path: str, issues: list[Issue]):
    """The station offset and equations from the alignment's IfcReferents (Pset_Stationing)."""
    if alignment is None:
        return 0.0, []
    marks = []
    for ref in _children(alignment, "IfcReferent"):
        mark = _referent(ref, f, path)
        if mark is not None:
            marks.append(mark)
    if not marks:
        return 0.0, []
    marks.sort()
    d0, station0, _, where0 = marks[0]
    offset = station0 - d0
    issues.append(Issue("IFC-STATIONING", f"stations from {where0}: station {station0:.3f} m at distance along "
                        f"{d0:.3f} m", where0, "info"))
    equations, shift = [], offset
    for d, station, incoming, where in marks[1:]:
        running = d + shift
        back = incoming if incoming is not None else running
        if abs(station - back) <= _GAP_TOL_M and abs(back - running) <= _GAP_TOL_M:
            continue
        if incoming is not None and abs(incoming - running) > _GAP_TOL_M:
            issues.append(Issue("IFC-STATIONING", f"IncomingStation {incoming:.3f} m of {where} differs from the "
                                f"running station {running:.3f} m", where, "warning"))
        equations.append(StationEquation(d + offset, back, station))
        shift = station - d
    return offset, equations


def _referent(ref, f: float, path: str):
    """(distance along, Station, IncomingStation, where) of a referent with a station, or None."""
    import ifcopenshell.util.element as element

    pset = element.get_psets(ref).get("Pset_Stationing", {})
    station = pset.get("Station")
    if station is None:
        return None
    where = _where(ref)
    placement = getattr(ref, "ObjectPlacement", None)
    rel = getattr(placement, "RelativePlacement", None) if _is(placement, "IfcLinearPlacement") else None
    location: Any = getattr(rel, "Location", None)
    if not _is(location, "IfcPointByDistanceExpression"):
        raise InputError(path, "a referent with a Station but no linear placement (IfcPointByDistanceExpression)", where)
    d = _number(location.DistanceAlong, path, where, "DistanceAlong") * f
    incoming = pset.get("IncomingStation")
    return (d, _number(station, path, where, "Station") * f,
            None if incoming is None else _number(incoming, path, where, "IncomingStation") * f, where)
