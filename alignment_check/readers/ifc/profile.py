"""One IFC vertical alignment to a Profile, and a whole model's alignments."""

from __future__ import annotations

from ...errors import InputError
from ...frozen import replace

from ...model import FailedProfile, Issue, Profile, Stationing
from ...words import failure, issue, joined, reason_both
from ..cleanup import clean_pvis
from ..ifcsegments import Segment
from .entities import children, entity_name, location_of
from .refs import horizontal_range, model_length_unit, alignment_owners, referent_stationing
from .segs import (
    approximated, coverage, drop_zero, fix_gradients, joints, merge_split, segment_pvis,
    segment_entities, segments)
from .step import RawStep


def read_model(model, raw: RawStep, path: str,
                issues: list[Issue]) -> tuple[list[Profile], list[FailedProfile]]:
    """Every vertical's profile, and those that cannot be read as failed profiles (named: the
    report counts and shows them); alignments of the same name told apart (:func:`_told_apart`)."""
    factor = model_length_unit(model, path, issues)
    verticals = model.by_type("IfcAlignmentVertical")
    if not verticals:
        raise failure(path, "file.ifc-no-vertical", len(model.by_type("IfcAlignment")))
    owners = alignment_owners(model, verticals, raw, issues)
    read: list[tuple[object, Profile | FailedProfile]] = []
    for vertical in verticals:
        alignment = owners.get(vertical.id())
        try:
            read.append((alignment, _profile(vertical, alignment, model, raw, factor, path)))
        except InputError as exc:
            name = entity_name(alignment) if alignment is not None else entity_name(vertical)
            read.append((alignment, FailedProfile(name, getattr(vertical, "Name", None) or "Vertical", exc.reason,
                                                  exc.location or location_of(vertical), exc.words)))
    read = _told_apart(read, issues)
    return ([p for _, p in read if isinstance(p, Profile)], [p for _, p in read if isinstance(p, FailedProfile)])


def _told_apart(read: list, issues: list[Issue]) -> list:
    """Profiles whose alignments share a name, renamed so that the report and ``--alignment``
    tell them apart: ``NAME (HORIZONTAL)`` where their horizontals' names differ, else
    ``NAME (#ID)`` (the IfcAlignment's instance number); said in a note."""
    by_name: dict[str, list[int]] = {}
    for k, (_, prof) in enumerate(read):
        by_name.setdefault(prof.alignment, []).append(k)
    out = list(read)
    for name, ks in by_name.items():
        owners = list(dict.fromkeys(read[k][0] for k in ks))
        if len(owners) < 2:  # one alignment's profiles (or one profile): nothing to tell apart
            continue
        by_owner = {id(a): _horizontal_name(a) for a in owners}
        if None in by_owner.values() or len(set(by_owner.values())) < len(owners):
            by_owner = {id(a): f"#{a.id()}" if a is not None else "#?" for a in owners}
        tags = [by_owner[id(read[k][0])] for k in ks]
        for k, tag in zip(ks, tags):
            out[k] = (read[k][0], read[k][1]._replace(alignment=f"{name} ({tag})")
                      if isinstance(read[k][1], FailedProfile) else replace(read[k][1], alignment=f"{name} ({tag})"))
        issues.append(issue("IFC-NAME-SHARED", "ifc-name-shared", len(ks), repr(name),
                            joined([repr(out[k][1].alignment) for k in ks], ", ", "、")))
    return out


def _horizontal_name(alignment) -> str | None:
    """The name of the alignment's IfcAlignmentHorizontal, if it has one (and it is named)."""
    horizontals = children(alignment, "IfcAlignmentHorizontal")
    name = getattr(horizontals[0], "Name", None) if horizontals else None
    return str(name) if name else None


def _profile(v, alignment, model, raw: RawStep, f: float, path: str) -> Profile:
    where = location_of(v)
    entities = segment_entities(v, model, raw, path)
    if not entities:
        raise failure(path, "file.ifc-no-segment", location=where)
    issues: list[Issue] = []
    segs = _repaired(segments(entities, raw, f, path, issues), path, where, issues)
    offset, equations = referent_stationing(alignment, f, segs[0].start_m, path, issues)
    pvis = [p._replace(station_m=p.station_m + offset) for p in segment_pvis(segs)] if offset else segment_pvis(segs)
    stationing = Stationing.for_unit(f, tuple(equations))
    pvis, pvi_issues = clean_pvis(pvis, path, where, stationing)
    name = entity_name(alignment) if alignment is not None else entity_name(v)
    start, end = horizontal_range(alignment, raw, f)
    issues += pvi_issues + coverage(segs, start, end, where)
    if start is not None and offset:
        start, end = start + offset, (None if end is None else end + offset)
    horizontal, superelevation = _plan(model, alignment, raw, f, offset, path, issues)
    return Profile(source=path, alignment=name, name=getattr(v, "Name", None) or "Vertical", pvis=tuple(pvis),
                   alignment_start_m=start, alignment_end_m=end, stationing=stationing,
                   issues=tuple(issues), horizontal=horizontal, superelevation=superelevation)


def _plan(model, alignment, raw: RawStep, f: float, offset: float, path: str, issues: list[Issue]):
    """The alignment's plan and superelevation (``plan``); one that cannot be read is an issue,
    and the profile is checked without it."""
    from .plan import read_plan, read_superelevation

    try:
        horizontal = read_plan(model, alignment, raw, f, offset, path, issues)
    except InputError as exc:
        issues.append(issue("PLAN-ERROR", "plan-not-used", reason_both(exc), location=exc.location or "",
                            severity="warning"))
        horizontal = ()
    try:
        superelevation = read_superelevation(model, raw, f, offset, path, issues) if alignment is not None else ()
    except InputError as exc:
        issues.append(issue("SUPERELEVATION-IGNORED", "superelevation-not-used", reason_both(exc),
                            location=exc.location or "", severity="warning"))
        superelevation = ()
    return horizontal, superelevation


def _repaired(segs: list[Segment], path: str, where: str, issues: list[Issue]) -> list[Segment]:
    """The segments in the order of their StartDistAlong, without zero-length ones, split curves
    joined, gradient gaps closed; joints and approximated curve types reported."""
    if any(b.start_m < a.start_m for a, b in zip(segs, segs[1:])):
        issues.append(issue("IFC-SEGMENT-ORDER", "ifc-segment-order", "StartDistAlong", location=where, severity="warning"))
        segs.sort(key=lambda s: s.start_m)
    segs = drop_zero(segs, issues)
    if not segs:
        raise failure(path, "file.ifc-all-zero", location=where)
    segs = fix_gradients(merge_split(segs, issues), issues)
    joints(segs, issues)
    approximated(segs, issues)
    return segs
