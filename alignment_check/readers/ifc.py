"""IFC 4.3 vertical alignments (``IfcAlignmentVertical``), read through IfcOpenShell.

Every ``IfcAlignment`` with a vertical layout becomes one profile named after the alignment.
Its ``IfcAlignmentVerticalSegment``s (tangents and curves, each given by its start distance
along, horizontal length, start height, start and end gradient and radius) are turned into PVIs
where the tangents meet: the form every other reader produces.

Schemas. IfcOpenShell 0.9 knows ``IFC4X3_ADD2`` (ISO 16739-1:2024) only; files saying
``IFC4X3``, ``IFC4X3_TC1`` or ``IFC4X3_ADD1`` are read with it (the addenda did not change the
alignment entities). Most real exports so far say ``IFC4X3_RC2`` (a release candidate) or a
draft ``IFC4X3``: IfcOpenShell has no such schema, so the file is read *as* ``IFC4X3_ADD2`` (its
header's schema name replaced in memory) and the deviations IfcOpenShell logs are used, not
hidden: the segment attributes are the same in RC2 and ADD2, but RC2 lists a vertical's
segments in an eighth attribute of ``IfcAlignmentVertical`` (ADD2 nests them) and the draft
links an ``IfcAlignment`` to its vertical through an ``IfcAlignmentCurve`` (gone in ADD2).
IfcOpenShell drops what its schema does not have and says so in its log (``Expected 7
attribute values, found 8 for instance #35``); only for those instances the reader takes the
extra attribute from the file's text (:class:`_RawStep`, a scan of that one instance's
arguments). Every schema substitution and every logged deviation is reported as an issue.

Stations: the vertical's distances along are the stations. Where the alignment has
``IfcReferent``s with ``Pset_Stationing`` (IFC 4.3 ADD2), the first one fixes the start station
(station = distance along + its Station − its distance along) and each later one whose Station
differs from the running station (or that has an ``IncomingStation``) becomes a station
equation. RC2's ``IfcAlignmentHorizontal.StartDistAlong`` is the horizontal's start station;
the vertical's own distances are kept as they are and a profile that lies off the horizontal
is reported (one exporter measures them from the horizontal's start, another in stations).

IfcOpenShell runs in a child process (forked): fuzzing found damaged files that crash its C++
parser, and a crash must fail one file, not end the batch (:func:`_isolated`).

Defects real exports carry, each repaired and reported, never silently: a vertical curve split
into pieces that carry the whole curve's gradient change (consecutive curve segments with the
same radius whose grade changes do not reverse are read as one curve); a curve segment whose
end gradient is not the next segment's start gradient (the next segment's is used, the radius
saying whether that is right); zero-length segments (dropped); constant-gradient segments
with an unset or different end gradient; curve types other than parabolic and circular arcs
(approximated by the parabola with the same end gradients, the issue saying by how much the
approximation misses the next segment's start height).
"""

from __future__ import annotations

import json
import math
import os
import re
from dataclasses import dataclass

from ..errors import InputError
from ..model import PVI, Issue, Profile, ReadResult, StationEquation
from ._common import clean_pvis

#: An IFC file holding a road's alignments is kilobytes to a few megabytes (the corpus's largest,
#: with two TIN terrains, is 0.2 MB); IfcOpenShell holds the whole file in memory, several
#: times its size. Beyond this a file is refused rather than read.
MAX_IFC_BYTES = 128 * 1024 * 1024

#: Schemas read with IfcOpenShell's IFC4X3_ADD2, and whether the substitution is exact.
_SAME_AS_ADD2 = {"IFC4X3_ADD2": None, "IFC4X3_ADD1": "info", "IFC4X3_TC1": "info", "IFC4X3": "info"}
_CANDIDATES = re.compile(r"^IFC4X3_RC\d$")
_NO_VERTICAL = ("IFC2X3", "IFC4", "IFC4X1", "IFC4X2")

#: Joints between segments: a station or height gap beyond this [m], a gradient gap beyond
#: _GRADE_TOL, is reported (the corpus's clean files agree to 1e-12).
_GAP_TOL_M = 1e-3
_GRADE_TOL = 1e-5
#: Curve segments with radii within this fraction of each other count as one curve's pieces.
_SAME_RADIUS = 1e-3

_CURVES = ("PARABOLICARC", "CIRCULARARC")


#: IfcOpenShell parses STEP in C++; a damaged file can crash it (a segmentation fault found by
#: fuzzing: a broken FILE_SCHEMA line with a broken instance). So it runs in a child process:
#: a crash or a hang there is an InputError here, not the end of the batch. Seconds allowed:
_PARSE_SECONDS = 120.0


def read(path: str, **options) -> ReadResult:
    """Read every vertical alignment of an IFC 4.3 file."""
    path = str(path)
    text = _load(path)
    schema, header_at = _schema(text, path)
    return _isolated(path, text, schema, header_at)


def _isolated(path: str, text: str, schema: str, header_at: tuple[int, int]) -> ReadResult:
    """:func:`_parse` in a child process (forked where the platform can: IfcOpenShell is imported
    first, so the child starts at once); in this process only where it may have no children."""
    import multiprocessing as mp

    if mp.current_process().daemon:  # a multiprocessing.Pool worker: no children allowed
        return _parse(path, text, schema, header_at)
    import ifcopenshell  # noqa: F401  (loaded once, inherited by every forked child)

    ctx = mp.get_context("fork" if "fork" in mp.get_all_start_methods() else "spawn")
    receive, send = ctx.Pipe(duplex=False)
    child = ctx.Process(target=_child, args=(send, path, text, schema, header_at), daemon=True)
    child.start()
    send.close()
    try:
        if not receive.poll(_PARSE_SECONDS):
            raise InputError(path, f"IfcOpenShell did not finish within {_PARSE_SECONDS:g} s")
        kind, value = receive.recv()
    except EOFError:  # the child ended without answering: it crashed
        child.join(5)
        raise InputError(path, f"IfcOpenShell crashed reading the file (exit code {child.exitcode}): "
                         "it is damaged beyond what it can parse") from None
    finally:
        receive.close()
        if child.is_alive():
            child.kill()
        child.join(5)
    if kind == "error":
        raise InputError(path, value[0], value[1])
    return value


def _child(send, path: str, text: str, schema: str, header_at: tuple[int, int]) -> None:
    import faulthandler

    faulthandler.disable()  # a crash here is reported by the parent; no dump of this process's stack
    try:
        answer = ("ok", _parse(path, text, schema, header_at))
    except InputError as exc:
        answer = ("error", (exc.reason, exc.location))
    except Exception as exc:  # a bug: reported as the pipeline reports a reader's bugs
        answer = ("error", (f"internal error while reading ({type(exc).__name__}: {exc})", None))
    send.send(answer)
    send.close()


def _parse(path: str, text: str, schema: str, header_at: tuple[int, int]) -> ReadResult:
    issues: list[Issue] = []
    model, raw, log = _open(text, schema, header_at, path, issues)
    try:
        profiles = _read_model(model, raw, path, issues)
    except RuntimeError as exc:  # IfcOpenShell: an instance it cannot parse, when it is first used
        problems = log.finish(raw=True)
        raise InputError(path, f"IfcOpenShell cannot read it: {problems[-1] if problems else exc}") from None
    finally:
        # IfcOpenShell parses instances as they are first used: its log is complete only now.
        logged = log.finish()
    if not profiles:
        raise InputError(path, "; ".join(f"{i.location}: {i.message}" for i in issues if i.code == "PROFILE-ERROR"))
    return ReadResult(tuple(profiles), tuple(issues + logged))


def _read_model(model, raw: "_RawStep", path: str, issues: list[Issue]) -> list[Profile]:
    factor = _length_unit(model, path, issues)
    verticals = model.by_type("IfcAlignmentVertical")
    if not verticals:
        raise InputError(path, "no IfcAlignmentVertical: the file has no vertical alignment"
                         f" ({len(model.by_type('IfcAlignment'))} IfcAlignment)")
    owners = _owners(model, verticals, raw, issues)
    profiles = []
    for vertical in verticals:
        alignment = owners.get(vertical.id())
        try:
            profiles.append(_profile(vertical, alignment, model, raw, factor, path))
        except InputError as exc:
            issues.append(Issue("PROFILE-ERROR", exc.reason, exc.location or _where(vertical), "error"))
    return profiles


# --- the file -----------------------------------------------------------------------------


def _load(path: str) -> str:
    """The file's text (STEP is 7-bit text; other bytes are kept as Latin-1), refusing what
    cannot be a whole STEP file before IfcOpenShell sees it."""
    try:
        size = os.path.getsize(path)
        if size > MAX_IFC_BYTES:
            raise InputError(path, f"{size / 2**20:.0f} MB: larger than an alignment file "
                             f"(limit {MAX_IFC_BYTES // 2**20} MB)")
        with open(path, "rb") as fh:
            data = fh.read()
    except OSError as exc:
        raise InputError(path, f"cannot read: {exc.strerror or exc}") from None
    if b"\x00" in data[:4096]:
        raise InputError(path, "binary data (NUL bytes): not an IFC (STEP) text file", "line 1")
    text = data.decode("latin-1")
    conflict = re.search(r"^(<<<<<<<|=======|>>>>>>>)(?:\s|$)", text, re.M)
    if conflict:
        raise InputError(path, f"git merge-conflict marker {conflict.group(1)!r}: the file holds two "
                         "versions; resolve the conflict first", f"line {_line(text, conflict.start())}")
    if not re.match(r"\s*(?:/\*.*?\*/\s*)*ISO-10303-21;", text[:65536], re.S):
        raise InputError(path, "not a STEP file (no ISO-10303-21; at the start)", "line 1")
    if not text.rstrip().endswith("END-ISO-10303-21;"):
        raise InputError(path, "truncated: the file does not end with END-ISO-10303-21;",
                         f"line {text.count(chr(10)) + 1}")
    return text


def _line(text: str, offset: int) -> int:
    return text.count("\n", 0, max(0, offset)) + 1


def _schema(text: str, path: str) -> tuple[str, tuple[int, int]]:
    """The FILE_SCHEMA name and where it stands in the text."""
    head = text[:min(len(text), 65536)]
    m = re.search(r"FILE_SCHEMA\s*\(\s*\(\s*'([^']*)'", head, re.I)
    if not m:
        raise InputError(path, "no FILE_SCHEMA in the header", "HEADER")
    if not re.match(r"\s*\)\s*\)\s*;", head[m.end():]):
        raise InputError(path, "FILE_SCHEMA is not (('<name>'));", f"line {_line(text, m.start())}")
    return m.group(1).strip().upper(), m.span(1)


def _open(text: str, schema: str, at: tuple[int, int], path: str, issues: list[Issue]):
    """The file opened with IfcOpenShell (as IFC4X3_ADD2), its log, and the raw text."""
    if schema in _NO_VERTICAL or schema.startswith("IFC4X3_RC1"):
        raise InputError(path, f"schema {schema} has no IfcAlignmentVertical (IFC 4.3 only; older "
                         "files describe profiles as IfcAlignment2DVertical)", "HEADER/FILE_SCHEMA")
    if schema not in _SAME_AS_ADD2 and not _CANDIDATES.match(schema):
        raise InputError(path, f"schema {schema!r} is not IFC 4.3", "HEADER/FILE_SCHEMA")
    level = _SAME_AS_ADD2.get(schema, "warning")
    if level:
        issues.append(Issue("IFC-SCHEMA", f"schema {schema} read as IFC4X3_ADD2 (IfcOpenShell has no "
                            f"{schema}; the alignment segments' attributes are the same; what differs "
                            "is reported below)", "HEADER/FILE_SCHEMA", level))
    import ifcopenshell

    source = text[:at[0]] + "IFC4X3_ADD2" + text[at[1]:]
    log = _Log(text, at[1], len("IFC4X3_ADD2") - (at[1] - at[0]))
    try:
        model = ifcopenshell.file.from_string(source)
        model.by_type("IfcProject")  # a header IfcOpenShell could not use leaves no schema loaded
    except Exception as exc:  # IfcOpenShell raises RuntimeError and its own error classes
        problems = log.finish(raw=True)
        why = problems[0] if problems else str(exc)
        raise InputError(path, f"IfcOpenShell cannot read it: {why}", "HEADER") from None
    return model, _RawStep(text), log


def _log_entries(log: str) -> list[dict]:
    out = []
    for line in log.splitlines():
        try:
            entry = json.loads(line)
        except ValueError:
            continue
        if isinstance(entry, dict):
            out.append({"level": str(entry.get("level", "")), "message": str(entry.get("message", ""))})
    return out


class _Log:
    """What IfcOpenShell says while it parses (it parses an instance when it is first used):
    instances with attributes its schema lacks, and problems (unknown entities, undefined
    references, invalid enumeration literals), with their line in the file. The log is the
    process's: emptied when reading starts, collected (in JSON form) when it ends."""

    _EXTRA = re.compile(r"Expected (\d+) attribute values, found (\d+) for instance #(\d+)")
    _OFFSET = re.compile(r" at offset (\d+)$")
    _SHOWN = 12  # problems listed one by one; the rest counted

    def __init__(self, text: str, header_end: int, shift: int):
        import ifcopenshell

        self.text, self.header_end, self.shift = text, header_end, shift
        ifcopenshell.get_log()  # empties it
        ifcopenshell.ifcopenshell_wrapper.set_log_format_json()

    def finish(self, raw: bool = False):
        """The issues (``raw``: the problem messages) of what was logged since the start."""
        import ifcopenshell

        entries = _log_entries(ifcopenshell.get_log())
        ifcopenshell.ifcopenshell_wrapper.set_log_format_text()
        extra: set[int] = set()
        problems: list[str] = []
        for e in entries:
            m = self._EXTRA.search(e["message"])
            if m:
                extra.add(int(m.group(3)))
            elif e["level"] == "error":
                problems.append(self._placed(e["message"]))
        if raw:
            return problems
        out = []
        if extra:
            ids = sorted(extra)
            out.append(Issue("IFC-ATTRIBUTES", f"{len(ids)} instance(s) have more attributes than IFC4X3_ADD2 gives "
                             f"them (#{', #'.join(map(str, ids[:10]))}{', ...' if len(ids) > 10 else ''}); those the "
                             "vertical alignment needs are read from the file's text", "DATA", "info"))
        return out + self._problem_issues(problems)

    def _placed(self, msg: str) -> str:
        off = self._OFFSET.search(msg)
        if not off:
            return msg
        at = int(off.group(1))  # an offset into the text IfcOpenShell read (the schema name replaced)
        at -= self.shift if at > self.header_end else 0
        return msg[:off.start()] + f" (line {_line(self.text, at)})"

    def _problem_issues(self, problems: list[str]) -> list[Issue]:
        out = []
        for msg in problems[:self._SHOWN]:
            out.append(Issue("IFC-PARSE", f"IfcOpenShell: {msg}", "DATA", "info"))
        if len(problems) > self._SHOWN:
            out.append(Issue("IFC-PARSE", f"{len(problems) - self._SHOWN} more problems IfcOpenShell "
                             "reported", "DATA", "info"))
        return out


class _RawStep:
    """The arguments of one instance as written in the file, for the attributes IfcOpenShell's
    schema does not have (RC2 and draft files). Only instances IfcOpenShell has read are looked
    up, so the text is known to be well-formed there. The instances' offsets are indexed in one
    pass over the text, the first time one is needed (ADD2 files never need it)."""

    _MAX_ARGS = 1 << 20  # characters: no instance the reader looks at is longer
    _START = re.compile(r"(?:^|;)[ \t\r\n]*#(\d+)[ \t\r\n]*=[ \t\r\n]*([A-Za-z0-9_]+)[ \t\r\n]*\(", re.M)

    def __init__(self, text: str):
        self.text = text
        self._index: dict[int, re.Match] | None = None
        self._cache: dict[int, tuple[str, list[str], int] | None] = {}

    def args(self, ident: int) -> tuple[str, list[str], int] | None:
        """(entity name, its top-level arguments, line) of ``#ident``, or None."""
        if ident not in self._cache:
            if self._index is None:
                self._index = {}
                for m in self._START.finditer(self.text):
                    self._index.setdefault(int(m.group(1)), m)
            m = self._index.get(ident)
            self._cache[ident] = None if m is None else self._split(m)
        return self._cache[ident]

    def _split(self, m: re.Match) -> tuple[str, list[str], int] | None:
        parts, depth, quote, start = [], 0, False, m.end()
        for i in range(m.end(), min(len(self.text), m.end() + self._MAX_ARGS)):
            c = self.text[i]
            if quote:
                quote = c != "'"  # '' inside a string: closes and reopens
            elif c == "'":
                quote = True
            elif c == "(":
                depth += 1
            elif c == ")":
                if depth == 0:
                    parts.append(self.text[start:i].strip())
                    return m.group(2).upper(), parts, _line(self.text, m.start(2))
                depth -= 1
            elif c == "," and depth == 0:
                parts.append(self.text[start:i].strip())
                start = i + 1
        return None

    @staticmethod
    def refs(arg: str) -> list[int]:
        return [int(r) for r in re.findall(r"#(\d+)", arg)]


# --- units --------------------------------------------------------------------------------


def _length_unit(model, path: str, issues: list[Issue]) -> float:
    """Metres per length unit of the project (IfcSIUnit with its prefix, or a conversion-based
    unit such as the foot), through IfcOpenShell's unit utilities."""
    import ifcopenshell.util.unit as unit

    projects = model.by_type("IfcProject")
    assignment = projects[0].UnitsInContext if projects else None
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


# --- which alignment a vertical belongs to --------------------------------------------------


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


def _is(value, kind: str) -> bool:
    """``value`` is an entity of that type (a damaged file may put anything anywhere)."""
    is_a = getattr(value, "is_a", None)
    return callable(is_a) and bool(is_a(kind))


def _name(entity) -> str:
    name = getattr(entity, "Name", None)
    return str(name) if name else f"{entity.is_a()} #{entity.id()}"


def _where(entity) -> str:
    return f"{entity.is_a()}#{entity.id()}"


# --- the vertical's segments ----------------------------------------------------------------


@dataclass
class _Seg:
    """One vertical segment in metres (start, length, height, gradients, radius, type)."""

    start_m: float
    length_m: float
    height_m: float
    g1: float
    g2: float
    radius_m: float | None
    kind: str
    where: str

    @property
    def end_m(self) -> float:
        return self.start_m + self.length_m


def _segment_entities(v, model, raw: _RawStep, path: str) -> list:
    """The vertical's IfcAlignmentVerticalSegments in order: nested (ADD2: through
    IfcAlignmentSegment.DesignParameters; some RC2 exporters nest them directly), or the RC2
    attribute IfcOpenShell's schema lacks, read from the text."""
    out = _nested_parameters(v, "IfcAlignmentVerticalSegment")
    found = None if out else raw.args(v.id())
    if found is None or len(found[1]) <= len(v):
        return out
    name, args, line = found
    extra = args[len(v):]  # what IfcOpenShell's schema does not have: RC2's segment list
    for ident in (r for arg in extra for r in raw.refs(arg)):
        try:
            seg = model.by_id(ident)
        except RuntimeError:
            raise InputError(path, f"{name} #{v.id()} lists #{ident}, which the file does not define",
                             f"line {line}") from None
        if not _is(seg, "IfcAlignmentVerticalSegment"):
            raise InputError(path, f"{name} #{v.id()} lists #{ident}, a {seg.is_a()}, not an "
                             "IfcAlignmentVerticalSegment", f"line {line}")
        out.append(seg)
    return out


def _nested_parameters(layout, kind: str) -> list:
    """The segment parameters a layout nests, in order: through IfcAlignmentSegment's
    DesignParameters (ADD2), or nested directly (some RC2 exporters)."""
    out = []
    for rel in getattr(layout, "IsNestedBy", ()) or ():
        for obj in getattr(rel, "RelatedObjects", None) or ():
            seg = getattr(obj, "DesignParameters", None) if _is(obj, "IfcAlignmentSegment") else obj
            if _is(seg, kind):
                out.append(seg)
    return out


def _number(value, path: str, where: str, what: str, required: bool = True) -> float | None:
    if value is None:
        if required:
            raise InputError(path, f"{what} is not set", where)
        return None
    value = getattr(value, "wrappedValue", value)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(path, f"{what} {value!r} is not a finite number", where)
    return float(value)


def _segments(entities, raw: _RawStep, f: float, path: str, issues: list[Issue]) -> list[_Seg]:
    out = []
    for e in entities:
        where = _where(e)
        start = _number(e.StartDistAlong, path, where, "StartDistAlong") * f
        length = _number(e.HorizontalLength, path, where, "HorizontalLength") * f
        height = _number(e.StartHeight, path, where, "StartHeight") * f
        g1 = _number(e.StartGradient, path, where, "StartGradient")
        g2 = _number(e.EndGradient, path, where, "EndGradient", required=False)
        radius = _number(e.RadiusOfCurvature, path, where, "RadiusOfCurvature", required=False)
        kind = e.PredefinedType
        if kind is None:
            kind = _unknown_type(e, raw, g1, g2, radius, issues)
        if g2 is None:
            if kind != "CONSTANTGRADIENT":
                raise InputError(path, f"EndGradient of a {kind} segment is not set", where)
            issues.append(Issue("IFC-GRADIENT-UNSET", f"EndGradient not set on a constant-gradient segment: "
                                f"taken as its StartGradient {100 * g1:.4f} %", where, "info"))
            g2 = g1
        if length < 0:
            raise InputError(path, f"HorizontalLength {length:g} m is negative", where)
        out.append(_Seg(start, length, height, g1, g2, None if radius is None else abs(radius) * f, kind, where))
    return out


def _unknown_type(e, raw: _RawStep, g1, g2, radius, issues: list[Issue]) -> str:
    """The type of a segment whose PredefinedType IfcOpenShell could not read (a literal the
    schema lacks, e.g. VESTRA's .LINE.): constant gradient if the gradients say so."""
    found = raw.args(e.id())
    literal = found[1][-1] if found and found[1] else "$"
    straight = radius is None and (g2 is None or abs(g2 - g1) <= _GRADE_TOL)
    kind = "CONSTANTGRADIENT" if straight else "PARABOLICARC"
    issues.append(Issue("IFC-TYPE-ASSUMED", f"PredefinedType {literal} is not an IfcAlignmentVerticalSegmentTypeEnum "
                        f"value: read as {kind} ({'equal gradients, no radius' if straight else 'the gradients change'})",
                        _where(e), "warning"))
    return kind


def _drop_zero(segs: list[_Seg], issues: list[Issue]) -> list[_Seg]:
    out = []
    for s in segs:
        if s.length_m <= _GAP_TOL_M:
            issues.append(Issue("IFC-ZERO-LENGTH", f"{s.kind} segment of length {s.length_m:.6f} m at "
                                f"{s.start_m:.3f} m dropped", s.where, "info"))
            continue
        out.append(s)
    return out


def _same_curve(a: _Seg, b: _Seg) -> bool:
    """Two adjacent curve segments that are pieces of one curve: the same type and radius,
    grade changes that do not reverse (a crest and a sag of equal radius stay apart)."""
    if a.kind != b.kind or a.kind not in _CURVES or a.radius_m is None or b.radius_m is None:
        return False
    if abs(a.radius_m - b.radius_m) > _SAME_RADIUS * max(a.radius_m, b.radius_m):
        return False
    da, db = a.g2 - a.g1, b.g2 - b.g1
    return da * db >= 0 and abs(b.start_m - a.end_m) <= _GAP_TOL_M


def _merge_split(segs: list[_Seg], issues: list[Issue]) -> list[_Seg]:
    """Curves exported in pieces become one curve. Align_1 (TcpMDT) splits each curve in two
    halves, the first carrying the whole curve's gradient change, the second none: each half on
    its own misses the next start height, the two together are the curve the LandXML export of
    the same road gives. The gradient out is fixed later from the segment after it."""
    out: list[_Seg] = []
    for s in segs:
        if out and _same_curve(out[-1], s):
            a = out[-1]
            miss = _end_height(a) - s.height_m
            own = [abs(abs(p.g2 - p.g1) - p.length_m / p.radius_m) for p in (a, s)]
            sound = abs(s.g1 - a.g2) <= _GRADE_TOL and abs(miss) <= _GAP_TOL_M and max(own) <= 1e-4
            g2 = s.g2 if abs(s.g1 - a.g2) <= _GRADE_TOL else (a.g2 if abs(a.g2 - a.g1) > abs(s.g2 - s.g1) else s.g2)
            detail = "" if sound else (
                f": their gradient changes ({100 * (a.g2 - a.g1):+.4f} %, then {100 * (s.g2 - s.g1):+.4f} %) do not "
                f"match their lengths at that radius (each {100 * a.length_m / a.radius_m:.4f} %), and the first, "
                f"worked out on its own, misses the second's start height by {miss:+.3f} m")
            issues.append(Issue("IFC-CURVE-SPLIT", f"{a.kind} segments {a.where} and {s.where} (radius "
                                f"{a.radius_m:g} m) read as one curve {a.start_m:.3f}–{s.end_m:.3f} m" + detail,
                                s.where, "info" if sound else "warning"))
            out[-1] = _Seg(a.start_m, s.end_m - a.start_m, a.height_m, a.g1, g2, a.radius_m, a.kind, a.where)
            continue
        out.append(s)
    return out


def _fix_gradients(segs: list[_Seg], issues: list[Issue]) -> list[_Seg]:
    """A curve ends at the gradient the next segment starts with; a tangent keeps one gradient."""
    out = []
    for i, s in enumerate(segs):
        if s.kind == "CONSTANTGRADIENT" and abs(s.g2 - s.g1) > _GRADE_TOL:
            issues.append(Issue("IFC-GRADIENT", f"constant-gradient segment with gradients {100 * s.g1:.4f} % and "
                                f"{100 * s.g2:.4f} %: its StartGradient is used", s.where, "warning"))
            s = _Seg(s.start_m, s.length_m, s.height_m, s.g1, s.g1, s.radius_m, s.kind, s.where)
        elif s.kind != "CONSTANTGRADIENT" and i + 1 < len(segs) and abs(segs[i + 1].g1 - s.g2) > _GRADE_TOL:
            g2 = segs[i + 1].g1
            note = ""
            if s.radius_m:
                implied = s.length_m / s.radius_m
                note = (f"; the radius {s.radius_m:g} m over {s.length_m:.3f} m gives a change of "
                        f"{100 * implied:.4f} %, {'agreeing' if abs(implied - abs(g2 - s.g1)) <= 1e-3 * max(implied, 1e-9) + 1e-6 else 'not agreeing'}")
            issues.append(Issue("IFC-CURVE-GRADIENT", f"{s.kind} segment ends at gradient {100 * s.g2:.4f} % but "
                                f"the next starts at {100 * g2:.4f} %: the curve is read as ending at "
                                f"{100 * g2:.4f} %{note}", s.where, "warning"))
            s = _Seg(s.start_m, s.length_m, s.height_m, s.g1, g2, s.radius_m, s.kind, s.where)
        out.append(s)
    return out


def _end_height(s: _Seg) -> float:
    """The height at the segment's end from its own attributes."""
    if s.kind == "CONSTANTGRADIENT":
        return s.height_m + s.g1 * s.length_m
    if s.kind == "CIRCULARARC":
        # A true circle from slope angle t1 to t2 over the horizontal length L: with curvature
        # k = (sin t2 - sin t1) / L, the rise is (cos t1 - cos t2) / k.
        t1, t2 = math.atan(s.g1), math.atan(s.g2)
        if abs(t2 - t1) < 1e-12:
            return s.height_m + s.g1 * s.length_m
        return s.height_m + s.length_m * (math.cos(t1) - math.cos(t2)) / (math.sin(t2) - math.sin(t1))
    return s.height_m + 0.5 * (s.g1 + s.g2) * s.length_m  # a parabola (and the approximation)


def _joints(segs: list[_Seg], issues: list[Issue]) -> None:
    """Report where a segment does not end where the next begins (station, height)."""
    for a, b in zip(segs, segs[1:]):
        gap = b.start_m - a.end_m
        if abs(gap) > _GAP_TOL_M:
            issues.append(Issue("IFC-STATION-GAP", f"{a.where} ends at {a.end_m:.3f} m, {b.where} starts at "
                                f"{b.start_m:.3f} m ({'gap' if gap > 0 else 'overlap'} {abs(gap):.3f} m)",
                                b.where, "warning"))
        dz = _end_height(a) - b.height_m
        if abs(dz) > _GAP_TOL_M and a.kind in ("CONSTANTGRADIENT", *_CURVES):
            issues.append(Issue("IFC-HEIGHT-GAP", f"{a.where} ends at height {_end_height(a):.3f} m by its own "
                                f"attributes, {b.where} starts at {b.height_m:.3f} m (gap {dz:+.3f} m); the PVIs "
                                "follow each segment's own start", b.where, "warning"))


def _approximated(segs: list[_Seg], issues: list[Issue]) -> None:
    """Curve types other than parabolic and circular arcs (CLOTHOID, ...) become parabolas."""
    for i, s in enumerate(segs):
        if s.kind in ("CONSTANTGRADIENT", *_CURVES):
            continue
        if i + 1 < len(segs):
            miss = f"its end height misses the next segment's start by {_end_height(s) - segs[i + 1].height_m:+.3f} m"
        else:
            miss = "the last segment: no next start height to measure the approximation against"
        issues.append(Issue("IFC-APPROXIMATED", f"{s.kind} segment {s.start_m:.3f}–{s.end_m:.3f} m approximated "
                            f"by the parabola from {100 * s.g1:.4f} % to {100 * s.g2:.4f} %: {miss}", s.where, "warning"))


def _pvis(segs: list[_Seg]) -> list[PVI]:
    """PVIs where the tangents meet: each curve's tangents intersect at its PVI (a parabola's
    halfway along; a circular arc's where its end tangents cross), each joint of two tangents is
    a PVI without a curve, and the ends of the profile are PVIs."""
    first = segs[0]
    pvis = [PVI(first.start_m, first.height_m, location=first.where)]
    for i, s in enumerate(segs):
        last = i == len(segs) - 1
        if s.kind == "CONSTANTGRADIENT":
            if last or segs[i + 1].kind == "CONSTANTGRADIENT":
                pvis.append(PVI(s.end_m, _end_height(s), location=s.where))
            continue
        dg = s.g2 - s.g1
        if abs(dg) <= _GRADE_TOL:  # no grade change left: a tangent
            if last:
                pvis.append(PVI(s.end_m, _end_height(s), location=s.where))
            continue
        x = (_end_height(s) - s.height_m - s.g2 * s.length_m) / (s.g1 - s.g2)
        x = min(max(x, 0.0), s.length_m)
        curve = "circular" if s.kind == "CIRCULARARC" else "parabolic"
        radius = s.radius_m if curve == "circular" else None
        pvis.append(PVI(s.start_m + x, s.height_m + s.g1 * x, x, s.length_m - x, radius, curve, s.where))
        if last:
            pvis.append(PVI(s.end_m, _end_height(s), location=s.where))
    return pvis


def _profile(v, alignment, model, raw: _RawStep, f: float, path: str) -> Profile:
    where = _where(v)
    entities = _segment_entities(v, model, raw, path)
    if not entities:
        raise InputError(path, "IfcAlignmentVertical has no IfcAlignmentVerticalSegment", where)
    issues: list[Issue] = []
    segs = _segments(entities, raw, f, path, issues)
    if any(b.start_m < a.start_m for a, b in zip(segs, segs[1:])):
        issues.append(Issue("IFC-SEGMENT-ORDER", "the vertical segments are not listed in the order of their "
                            "StartDistAlong: taken in that order", where, "warning"))
        segs.sort(key=lambda s: s.start_m)
    segs = _drop_zero(segs, issues)
    if not segs:
        raise InputError(path, "every vertical segment has zero length", where)
    segs = _fix_gradients(_merge_split(segs, issues), issues)
    _joints(segs, issues)
    _approximated(segs, issues)
    offset, equations = _stationing(alignment, f, segs[0].start_m, path, issues)
    pvis = [p._replace(station_m=p.station_m + offset) for p in _pvis(segs)] if offset else _pvis(segs)
    pvis, pvi_issues = clean_pvis(pvis, path, where)
    name = _name(alignment) if alignment is not None else _name(v)
    start, end = _horizontal_range(alignment, raw, f)
    issues += pvi_issues + _coverage(segs, start, end, where)
    if start is not None and offset:
        start, end = start + offset, (None if end is None else end + offset)
    return Profile(source=path, alignment=name, name=getattr(v, "Name", None) or "Vertical", pvis=tuple(pvis),
                   alignment_start_m=start, alignment_end_m=end, station_equations=tuple(equations),
                   issues=tuple(issues))


# --- stations and the horizontal ------------------------------------------------------------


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
        values = [getattr(x, "wrappedValue", x) for x in (getattr(s, "SegmentLength", None) for s in segments.values())]
        if not values or any(isinstance(x, bool) or not isinstance(x, (int, float)) for x in values):
            return start * f, None
        return start * f, (start + sum(values)) * f
    return None, None


def _by_id(entity, ident: int):
    try:
        return entity.file.by_id(ident) if hasattr(entity, "file") else None
    except RuntimeError:
        return None


def _children(alignment, kind: str) -> list:
    out = []
    for rel in tuple(getattr(alignment, "IsNestedBy", ()) or ()) + tuple(getattr(alignment, "IsDecomposedBy", ()) or ()):
        out += [o for o in getattr(rel, "RelatedObjects", None) or () if _is(o, kind)]
    return out


def _coverage(segs: list[_Seg], start: float | None, end: float | None, where: str) -> list[Issue]:
    """The profile against the horizontal layout (before its start, past its end, off it)."""
    if start is None:
        return []
    out = []
    v0, v1 = segs[0].start_m, segs[-1].end_m
    if end is not None and (v1 <= start or v0 >= end):
        out.append(Issue("IFC-OFF-HORIZONTAL", f"the vertical ({v0:.3f}–{v1:.3f} m) does not overlap the horizontal "
                         f"({start:.3f}–{end:.3f} m): its distances are read as the stations they say; an "
                         f"exporter that measures them from the horizontal's start means {start:+.3f} m more",
                         where, "warning"))
        return out
    if v0 < start - _GAP_TOL_M:
        out.append(Issue("PROFILE-BEFORE-START", f"profile starts at {v0:.3f} m, before the horizontal's start "
                         f"{start:.3f} m", where, "info"))
    if end is not None and v1 > end + _GAP_TOL_M:
        out.append(Issue("PROFILE-AFTER-END", f"profile ends at {v1:.3f} m, after the horizontal's end {end:.3f} m",
                         where, "info"))
    if end is not None and (v0 > start + _GAP_TOL_M or v1 < end - _GAP_TOL_M):
        out.append(Issue("PROFILE-PARTIAL", f"profile covers {v0:.3f}–{v1:.3f} m of the horizontal's "
                         f"{start:.3f}–{end:.3f} m", where, "info"))
    return out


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
    location = getattr(rel, "Location", None)
    if not _is(location, "IfcPointByDistanceExpression"):
        raise InputError(path, "a referent with a Station but no linear placement (IfcPointByDistanceExpression)", where)
    d = _number(location.DistanceAlong, path, where, "DistanceAlong") * f
    incoming = pset.get("IncomingStation")
    return (d, _number(station, path, where, "Station") * f,
            None if incoming is None else _number(incoming, path, where, "IncomingStation") * f, where)
