"""Units and referents of an IFC file: the length unit, which alignment owns a vertical
alignment, the horizontal range, and the stationing (IfcReferent) with its station equations."""

from __future__ import annotations

import math
from typing import Any

from ...model import Issue, StationEquation
from ...words import failure, issue
from .entities import (
    GAP_TOL_M, by_id, children, entity_name, is_entity, is_number, location_of, nested_parameters, number,
    relations)
from .step import RawStep


def model_length_unit(model, path: str, issues: list[Issue]) -> float:
    """Metres per length unit of the project (IfcSIUnit with its prefix, or a conversion-based
    unit such as the foot), through IfcOpenShell's unit utilities."""
    import ifcopenshell.util.unit as unit

    lengths = _declared_length_units(model)
    if not lengths:
        issues.append(issue("UNITS-ASSUMED", "ifc-units-assumed", "IfcProject.UnitsInContext", location="IfcProject",
                            severity="warning"))
        return 1.0
    factor = _unit_scale(model, lengths[0], path)
    if factor != 1.0:
        issues.append(issue("UNITS", "ifc-units", unit.get_full_unit_name(lengths[0]), f"{factor:g}",
                            location=f"#{lengths[0].id()}"))
    return factor


def _declared_length_units(model) -> list:
    """The length units (IfcNamedUnit of LENGTHUNIT) the first IfcProject's UnitsInContext assigns."""
    projects = model.by_type("IfcProject")
    assignment: Any = projects[0].UnitsInContext if projects else None
    units = assignment.Units if is_entity(assignment, "IfcUnitAssignment") else ()
    return [u for u in units or () if is_entity(u, "IfcNamedUnit") and u.UnitType == "LENGTHUNIT"]


def _unit_scale(model, length_unit, path: str) -> float:
    """IfcOpenShell's metres per project length unit: an InputError where it cannot work it out
    or it is not a positive number (``length_unit``, the declared one, is where)."""
    import ifcopenshell.util.unit as unit

    try:
        factor = float(unit.calculate_unit_scale(model, "LENGTHUNIT"))
    except Exception as exc:  # a conversion-based unit without its factor, say
        raise failure(path, "file.ifc-unit", f"{type(exc).__name__}: {exc}", location=f"#{length_unit.id()}") from None
    if not (math.isfinite(factor) and factor > 0):
        raise failure(path, "file.ifc-unit-factor", repr(factor), location=f"#{length_unit.id()}")
    return factor


def alignment_owners(model, verticals, raw: RawStep, issues: list[Issue]) -> dict:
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
            issues.append(issue("IFC-LINK-ASSUMED", "ifc-link-assumed", location_of(v), repr(entity_name(owner)),
                                location=location_of(v), severity="warning"))
        if owner is None:
            issues.append(issue("IFC-LINK-MISSING", "ifc-link-missing", location_of(v), location=location_of(v),
                                severity="warning"))
        out[v.id()] = owner
    return out


def _related_alignment(v):
    for rel in relations(v, "Nests", "Decomposes"):
        parent = getattr(rel, "RelatingObject", None)
        if is_entity(parent, "IfcAlignment"):
            return parent
    return None


def _referencing_alignment(v, alignments, raw: RawStep):
    """The alignment whose written attributes reference the vertical directly or through one
    instance IfcOpenShell did not know (the draft's IfcAlignmentCurve)."""
    for a in alignments:
        for ref in raw.references(a.id())[1]:
            if ref == v.id():
                return a
            name, inner = raw.references(ref)
            if name == "IFCALIGNMENTCURVE" and v.id() in inner:
                return a
    return None


def horizontal_range(alignment, raw: RawStep, f: float) -> tuple[float | None, float | None]:
    """Start and end distance along of the alignment's (first) horizontal layout, where known:
    RC2's StartDistAlong attribute plus the segment lengths (ADD2 has no start attribute: 0)."""
    horizontals = children(alignment, "IfcAlignmentHorizontal")  # none without an alignment
    if not horizontals:
        return None, None
    h = horizontals[0]
    start, segments = rc2_horizontal(h, raw)
    segments.update((seg.id(), seg) for seg in nested_parameters(h, "IfcAlignmentHorizontalSegment"))
    length = _summed_length(segments.values())
    return start * f, (None if length is None else (start + length) * f)


def rc2_horizontal(h, raw: RawStep) -> tuple[float, dict]:
    """RC2's StartDistAlong (0 where it is not a number) and Segments of the horizontal, the
    attributes IfcOpenShell's schema lacks, from the file's text; 0 and none in an ADD2 file."""
    found = raw.args(h.id())
    if found is None or len(found[1]) < 9 or len(found[1]) <= len(h):  # RC2: ..., StartDistAlong, (Segments)
        return 0.0, {}
    try:
        start = float(found[1][7])
    except ValueError:
        start = 0.0
    if not math.isfinite(start):  # "nan" and "inf" parse as floats: no more a start than a word
        start = 0.0
    return start, {r: by_id(h, r) for r in raw.refs(found[1][8])}


def _summed_length(segments) -> float | None:
    """The sum of the segments' SegmentLength; None where there is none or one is not a number."""
    values: list[Any] = [getattr(x, "wrappedValue", x) for x in (getattr(s, "SegmentLength", None) for s in segments)]
    if not values or not all(is_number(x) and math.isfinite(x) for x in values):
        return None
    return sum(values)


def referent_stationing(alignment, f: float, first_m: float, path: str, issues: list[Issue]):
    """The station offset and equations from the alignment's IfcReferents (Pset_Stationing)."""
    # (no referents without an alignment)
    referents = (_referent(ref, f, path) for ref in children(alignment, "IfcReferent"))
    marks = sorted(m for m in referents if m is not None)
    if not marks:
        return 0.0, []
    d0, station0, _, where0 = marks[0]
    offset = station0 - d0
    issues.append(issue("IFC-STATIONING", "ifc-stationing", where0, f"{station0:.3f}", f"{d0:.3f}", location=where0))
    return offset, _equations(marks[1:], offset, issues)


def _equations(marks: list, offset: float, issues: list[Issue]) -> list[StationEquation]:
    """The station equations of the referents after the first, in order: one where a Station is
    not the running station, or an IncomingStation is given and is not it (said so)."""
    equations, shift = [], offset
    for d, station, incoming, where in marks:
        running = d + shift
        back = incoming if incoming is not None else running
        if abs(station - back) <= GAP_TOL_M and abs(back - running) <= GAP_TOL_M:
            continue
        if incoming is not None and abs(incoming - running) > GAP_TOL_M:
            issues.append(issue("IFC-STATIONING", "ifc-incoming", "IncomingStation", f"{incoming:.3f}", where,
                                f"{running:.3f}", location=where, severity="warning"))
        equations.append(StationEquation(d + offset, back, station))
        shift = station - d
    return equations


def _referent(ref, f: float, path: str):
    """(distance along, Station, IncomingStation, where) of a referent with a station, or None."""
    import ifcopenshell.util.element as element

    pset = element.get_psets(ref).get("Pset_Stationing", {})
    station = pset.get("Station")
    if station is None:
        return None
    where = location_of(ref)
    placement = getattr(ref, "ObjectPlacement", None)
    rel = getattr(placement, "RelativePlacement", None) if is_entity(placement, "IfcLinearPlacement") else None
    location: Any = getattr(rel, "Location", None)
    if not is_entity(location, "IfcPointByDistanceExpression"):
        raise failure(path, "file.ifc-referent", location=where)
    d = number(location.DistanceAlong, path, where, "DistanceAlong") * f
    incoming = pset.get("IncomingStation")
    return (d, number(station, path, where, "Station") * f,
            None if incoming is None else number(incoming, path, where, "IncomingStation") * f, where)
