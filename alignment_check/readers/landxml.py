"""LandXML 1.0/1.1/1.2/2.0 and Inframodel vertical profiles (``ProfAlign``), streamed.

The file is parsed with defusedxml (no DTD, no entities, no network) as a stream: the content
of ``<Surfaces>`` is left out before parsing (:class:`_SkipSurfaces`), every other element
outside an ``<Alignment>`` and all text but the PVIs' is dropped as the parser reports it
(:class:`_Keep`), and inside an alignment the bulky parts (ground lines, plan geometry, cross
sections) are never built, so a file whose bulk is TIN surfaces, CgPoints or whitespace is
never held whole. Namespaces are matched by local name because
exporters use landxml.org 1.x/2.0 and the Finnish Inframodel namespace alike.
"""

from __future__ import annotations

import io
import re
from xml.etree.ElementTree import Element, ParseError

from defusedxml import DefusedXmlException

from ..errors import InputError
from ..model import PVI, Issue, Profile, ReadResult, StationEquation
from ._common import CappedIssues, clean_pvis, open_regular, parse_number, unit_factor

# Inside an Alignment these are never needed for the vertical check and can be huge.
_DROP_IN_ALIGNMENT = {"CoordGeom", "CrossSects", "Superelevation", "PlanFeatures", "Cant"}
_KMH_PER_MPH = 1.609344  # exact: 1 mile = 1609.344 m


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def _children(elem: Element, name: str) -> list[Element]:
    return [c for c in elem if _local(c.tag) == name]


def _undeclared_non_utf8(path: str) -> bool:
    """True when the XML declaration names no encoding and the bytes are not valid UTF-8."""
    import codecs

    with open(path, "rb") as fh:
        head = fh.read(512)
        if b"encoding=" in head.split(b"?>", 1)[0]:
            return False
        fh.seek(0)
        dec = codecs.getincrementaldecoder("utf-8")()
        try:
            while chunk := fh.read(1 << 20):
                dec.decode(chunk)
            dec.decode(b"", final=True)
        except UnicodeDecodeError:
            return True
    return False


# What the scan looks for: the start of a comment, CDATA section or processing instruction (a
# tag name in one is text), or of a Surfaces element (with any namespace prefix).
_TOKEN = re.compile(rb"<!--|<!\[CDATA\[|<\?|<([A-Za-z_][\w.\-]*:)?Surfaces(?=[\s/>])")
_OPAQUE_END = {b"<!--": b"-->", b"<![CDATA[": b"]]>", b"<?": b"?>"}


class _SkipSurfaces:
    """A binary file that reads as the one it wraps with the content of every ``<Surfaces>``
    element left out (an empty element stays): the TIN surfaces that make up most of many
    LandXML files, never needed for the vertical alignment, are not parsed at all instead of
    element by element (a million faces cost the parser seconds).

    A plain byte scan, aware of comments, CDATA and processing instructions (a ``<Surfaces``
    in one is text); ``skipped`` says whether anything was left out. Should the scan be
    misled (the result does not parse), the caller parses the file as it is. It holds at most
    a few bytes across reads whatever the input (an unclosed comment is passed on as it comes,
    a Surfaces start tag longer than ``_LONGEST_TAG`` ends the skipping).
    """

    _KEEP = 64  # bytes held back across reads: a tag or delimiter may straddle two
    _LONGEST_TAG = 1 << 16

    def __init__(self, raw):
        self._raw = raw
        self._buf = b""
        self._eof = False
        self._until: bytes | None = None     # in a comment, CDATA or PI: what ends it
        self._end: re.Pattern | None = None  # in a Surfaces element: its end tag
        self._plain = False                  # skipping given up: the rest as it is
        self.skipped = False

    def read(self, n: int = -1) -> bytes:
        """Some bytes (b"" only at the end)."""
        size = max(n, 1 << 16)
        if len(self._buf) < size:
            self._fill(size)
        while True:
            piece = self._scan()
            if piece or (self._eof and not self._buf):
                return piece
            if not self._eof:
                self._fill(size)  # nothing to give yet (inside a surface, say): read on

    def _fill(self, size: int) -> None:
        if not self._eof:
            chunk = self._raw.read(size)
            self._eof = not chunk
            self._buf += chunk

    def _give(self, upto: int) -> bytes:
        """The buffer up to ``upto`` given on, the rest kept."""
        out, self._buf = self._buf[:upto], self._buf[upto:]
        return out

    def _scan(self) -> bytes:
        buf, final = self._buf, self._eof
        if self._plain:
            return self._give(len(buf))
        if self._until is not None:  # in a comment, CDATA or PI: on to its end, as it is
            j = buf.find(self._until)
            if j < 0:
                return self._give(len(buf) if final else max(0, len(buf) - len(self._until) + 1))
            upto, self._until = j + len(self._until), None
            return self._give(upto)
        if self._end is not None:  # inside Surfaces: look for its end tag, drop the rest
            m = self._end.search(buf)
            if m is None:
                self._buf = b"" if final else buf[-self._KEEP:]
                return b""
            self._end = None
            self._buf = buf[m.start():]
            return b""
        m = _TOKEN.search(buf)
        if m is None:
            return self._give(len(buf) if final else max(0, len(buf) - self._KEEP))
        if m.group(0) in _OPAQUE_END:
            self._until = _OPAQUE_END[m.group(0)]
            return self._give(m.end())
        close = _tag_end(buf, m.end())
        if close < 0:
            if final or len(buf) - m.start() > self._LONGEST_TAG:
                self._plain = True
                return self._give(len(buf))
            return self._give(m.start())  # the start tag is not all here yet
        if buf[close - 1:close] != b"/":  # not <Surfaces/>: its content goes
            prefix = re.escape(m.group(1) or b"")
            self._end = re.compile(rb"</" + prefix + rb"Surfaces\s*>")
            self.skipped = True
        return self._give(close + 1)


def _tag_end(buf: bytes, at: int) -> int:
    """The index of the ``>`` closing a start tag whose attributes begin at ``at`` (a ``>``
    may stand in a quoted value), or -1 when the buffer ends first."""
    quote = None
    for i in range(at, len(buf)):
        c = buf[i]
        if quote is not None:
            if c == quote:
                quote = None
        elif c in (34, 39):  # " or '
            quote = c
        elif c == 62:  # >
            return i
    return -1


# Elements whose text is read (station and elevation); any other text is dropped as it comes.
_TEXT_ELEMENTS = {"PVI", "ParaCurve", "UnsymParaCurve", "CircCurve"}
# Text longer than this in one of them is no "station elevation" pair.
_MAX_TEXT_CHARS = 1 << 20


class _Keep:
    """The parser's target: builds the ``<Alignment>`` elements (without their bulky parts) and
    reads the units; everything else — elements outside the alignments, their text and the
    whitespace between elements — is dropped as the parser reports it, so memory is bounded
    by the alignments whatever lies outside them (400 MB of whitespace is never gathered).
    Linear in the document: one call per tag and per piece of text."""

    def __init__(self, path: str):
        from xml.etree.ElementTree import TreeBuilder

        self._builder_type = TreeBuilder
        self.path = path
        self.units: dict[str, str] = {}
        self.alignments: list[Element] = []
        self._names: list[str] = []             # local names of the open elements
        self._local: dict[str, str] = {}         # tag -> local name (tags repeat)
        self._builder = None                     # building an Alignment
        self._alignment_depth = 0
        self._skip_depth = 0                     # inside a dropped part of an alignment: its depth
        self._text = 0                           # characters of the open text element so far

    def start(self, tag: str, attrib: dict) -> None:
        name = self._local.get(tag)
        if name is None:
            name = self._local[tag] = _local(tag)
        if not self._names and name != "LandXML":
            raise InputError(self.path, f"root element is <{name}>, not <LandXML>")
        self._names.append(name)
        self._text = 0
        if self._skip_depth:
            return
        b = self._builder
        if b is not None:
            if name in _DROP_IN_ALIGNMENT:
                self._skip_depth = len(self._names)
            elif name == "ProfSurf":
                # Keep only the fact that a ground line was there, not its points.
                b.start(tag, {"name": attrib.get("name", "ground")})
                self._skip_depth = len(self._names)
            else:
                b.start(tag, attrib)
        elif name == "Alignment":
            self._builder = self._builder_type()
            self._builder.start(tag, attrib)
            self._alignment_depth = len(self._names)
        elif name in ("Metric", "Imperial") and len(self._names) > 1 and self._names[-2] == "Units":
            self.units = {"system": name, **attrib}

    def end(self, tag: str) -> None:
        depth = len(self._names)
        name = self._names.pop()
        if self._skip_depth:
            if depth == self._skip_depth:
                self._skip_depth = 0
                if name == "ProfSurf":
                    self._builder.end(tag)
            return
        if self._builder is not None:
            self._builder.end(tag)
            if depth == self._alignment_depth:
                self.alignments.append(self._builder.close())
                self._builder = None

    def data(self, text: str) -> None:
        if self._builder is None or self._skip_depth or self._names[-1] not in _TEXT_ELEMENTS:
            return
        self._text += len(text)
        if self._text > _MAX_TEXT_CHARS:
            raise InputError(self.path, f"<{self._names[-1]}> holds more than {_MAX_TEXT_CHARS} characters of "
                             "text: not a station and an elevation")
        self._builder.data(text)

    def close(self) -> None:
        return None


def _parse(fh, path: str):
    """Stream the document: the alignments (whole) and the units; everything else dropped."""
    from defusedxml.ElementTree import DefusedXMLParser

    keep = _Keep(path)
    parser = DefusedXMLParser(target=keep, forbid_dtd=True, forbid_entities=True, forbid_external=True)
    while chunk := fh.read(1 << 16):
        parser.feed(chunk)
    parser.close()
    return keep.units, keep.alignments


def read(path: str, **options) -> ReadResult:
    """Read every design profile (``ProfAlign``) of every alignment in a LandXML file."""
    path = str(path)
    issues: list[Issue] = []
    try:
        try:
            with open_regular(path) as fh:
                skipping = _SkipSurfaces(fh)
                try:
                    units, raw_alignments = _parse(skipping, path)
                except ParseError:
                    if not skipping.skipped:
                        raise
                    # Only if the surfaces were left out: parse the file as it is, for the
                    # result or for the error and its position in the file.
                    fh.seek(0)
                    units, raw_alignments = _parse(fh, path)
        except ParseError:
            if not _undeclared_non_utf8(path):
                raise
            # No encoding declared and not UTF-8: exporters that write ISO-8859-1 without
            # saying so. Read as Windows-1252 (a superset), still streamed, and say so.
            with open(path, "rb") as raw, io.TextIOWrapper(raw, encoding="cp1252", errors="replace") as fh:
                units, raw_alignments = _parse(fh, path)
            issues.append(Issue("ENCODING-ASSUMED", "no encoding declared and not UTF-8: read as "
                                "Windows-1252 / ISO-8859-1", "", "warning"))
    except InputError:
        raise
    except DefusedXmlException as exc:
        raise InputError(path, f"refused: the file declares a DTD or entities ({type(exc).__name__}); "
                         "aligncheck never expands entities or fetches external resources") from None
    except ParseError as exc:
        line, col = getattr(exc, "position", (0, 0))
        raise InputError(path, f"not well-formed XML ({str(exc).split(':')[0]})", f"line {line}, column {col}") from None
    except OSError as exc:
        raise InputError(path, f"cannot read: {exc.strerror or exc}") from None
    except (LookupError, ValueError) as exc:  # expat: an unknown or unsupported declared encoding
        raise InputError(path, f"cannot decode the XML ({str(exc)[:80]})") from None
    if units:
        lin = units.get("linearUnit") or ("meter" if units["system"] == "Metric" else "foot")
        factor = unit_factor(lin, path, f"Units/{units['system']}@linearUnit")
        elev_name = units.get("elevationUnit")
        z_factor = unit_factor(elev_name, path, f"Units/{units['system']}@elevationUnit") if elev_name else factor
        imperial = units["system"] == "Imperial"
    else:
        factor = z_factor = 1.0
        imperial = False
        issues.append(Issue("UNITS-ASSUMED", "no <Units> element: lengths read as metres", "LandXML/Units"))

    profiles: list[Profile] = []
    for index, al in enumerate(raw_alignments, start=1):
        profiles.extend(_alignment(al, index, path, factor, z_factor, imperial, issues))
    if not raw_alignments:
        raise InputError(path, "no <Alignment> in the file")
    if not profiles:
        errors = [f"{i.location}: {i.message}" for i in issues if i.code == "PROFILE-ERROR"]
        if errors:
            raise InputError(path, _listed(errors))
        grounds = [i.message for i in issues if i.code == "GROUND-ONLY"]
        if grounds:
            raise InputError(path, "no design profile to check: " + _listed(grounds))
        raise InputError(path, "no design profile (<ProfAlign>) in any alignment")
    capped = CappedIssues()
    for i in issues:
        capped.append(i)
    return ReadResult(tuple(profiles), tuple(capped.result()))


def _listed(messages: list[str], most: int = 10) -> str:
    """The first ``most`` messages joined, and how many more (an error message stays a line)."""
    more = f"; and {len(messages) - most} more" if len(messages) > most else ""
    return "; ".join(messages[:most]) + more


def _alignment(al: Element, index: int, path: str, f: float, fz: float, imperial: bool,
               issues: list[Issue]) -> list[Profile]:
    al_name = al.get("name") or f"Alignment {index}"
    where = f"Alignment[{al_name}]"
    first_issue = len(issues)  # this alignment's issues come after (linear in the alignments)
    sta_start = al.get("staStart")
    start_m = parse_number(sta_start, path, where + "@staStart") * f if sta_start else None
    length = al.get("length")
    end_m = start_m + parse_number(length, path, where + "@length") * f if (length and start_m is not None) else None

    equations = []
    for k, eq in enumerate(_children(al, "StaEquation"), start=1):
        loc = f"{where}/StaEquation[{k}]"
        internal = eq.get("staInternal") or eq.get("staBack")
        ahead = eq.get("staAhead")
        if internal is None or ahead is None:
            issues.append(Issue("STAEQ-IGNORED", "station equation without staInternal/staAhead ignored", loc))
            continue
        back = eq.get("staBack") or internal
        equations.append(StationEquation(parse_number(internal, path, loc) * f,
                                         parse_number(back, path, loc) * f,
                                         parse_number(ahead, path, loc) * f))

    speed = _speed(al, path, where, imperial, issues)

    out: list[Profile] = []
    grounds: list[str] = []
    for p_index, prof in enumerate(_children(al, "Profile"), start=1):
        prof_where = f"{where}/Profile[{prof.get('name') or p_index}]"
        grounds += [g.get("name", "ground") for g in _children(prof, "ProfSurf")]
        for a_index, pa in enumerate(_children(prof, "ProfAlign"), start=1):
            pa_name = pa.get("name") or f"ProfAlign {a_index}"
            pa_where = f"{prof_where}/ProfAlign[{pa_name}]"
            try:
                pvis, pvi_issues = _prof_align(pa, path, pa_where, f, fz)
            except InputError as exc:
                issues.append(Issue("PROFILE-ERROR", exc.reason, exc.location or pa_where, "error"))
                continue
            prof_issues = list(pvi_issues)
            if start_m is not None and pvis[0].station_m < start_m - 1e-3:
                prof_issues.append(Issue("PROFILE-BEFORE-START", f"profile starts at {pvis[0].station_m:.3f} m, "
                                         f"before the alignment start {start_m:.3f} m", pa_where, "info"))
            if end_m is not None and pvis[-1].station_m > end_m + 1e-3:
                prof_issues.append(Issue("PROFILE-AFTER-END", f"profile ends at {pvis[-1].station_m:.3f} m, "
                                         f"after the alignment end {end_m:.3f} m", pa_where, "info"))
            out.append(Profile(source=path, alignment=al_name, name=pa_name, pvis=tuple(pvis),
                               design_speed_kmh=speed, alignment_start_m=start_m, alignment_end_m=end_m,
                               station_equations=tuple(equations), issues=tuple(prof_issues)))
    if not out:
        if grounds:
            issues.append(Issue("GROUND-ONLY", f"alignment {al_name!r} has only a ground line "
                                f"({', '.join(grounds)}); ground lines are not checked", where, "info"))
        elif not any(i.code == "PROFILE-ERROR" for i in issues[first_issue:]):
            issues.append(Issue("NO-PROFILE", f"alignment {al_name!r} has no vertical profile", where, "info"))
    return out


def _speed(al: Element, path: str, where: str, imperial: bool, issues: list[Issue]) -> float | None:
    """Civil 3D's ``Feature name="SpeedStation"``: the design speed at the first station."""
    for feat in _children(al, "Feature"):
        if feat.get("name") != "SpeedStation":
            continue
        props = {p.get("label"): p.get("value") for p in _children(feat, "Property")}
        if props.get("speed") is None:
            continue
        speed = parse_number(props["speed"], path, where + "/Feature[SpeedStation]")
        if imperial:
            kmh = speed * _KMH_PER_MPH
            issues.append(Issue("SPEED-MPH", f"SpeedStation speed {speed:g} read as mph (Imperial file) = "
                                f"{kmh:.1f} km/h", where + "/Feature[SpeedStation]", "info"))
            return round(kmh, 3)
        return speed
    return None


def _prof_align(pa: Element, path: str, where: str, f: float, fz: float) -> tuple[list[PVI], list[Issue]]:
    pvis: list[PVI] = []
    counts: dict[str, int] = {}
    for child in pa:
        name = _local(child.tag)
        if name not in ("PVI", "ParaCurve", "UnsymParaCurve", "CircCurve"):
            continue
        counts[name] = counts.get(name, 0) + 1
        loc = f"{where}/{name}[{counts[name]}]"
        parts = (child.text or "").split()
        if len(parts) < 2:
            raise InputError(path, f"expected 'station elevation', got {(child.text or '').strip()[:40]!r}", loc)
        sta = parse_number(parts[0], path, loc) * f
        z = parse_number(parts[1], path, loc) * fz
        if name == "PVI":
            pvis.append(PVI(sta, z, location=loc))
        elif name == "ParaCurve":
            length = _length(child, "length", path, loc) * f
            pvis.append(PVI(sta, z, length / 2, length / 2, None, "parabolic" if length else None, loc))
        elif name == "UnsymParaCurve":
            lin = _length(child, "lengthIn", path, loc) * f
            lout = _length(child, "lengthOut", path, loc) * f
            pvis.append(PVI(sta, z, lin, lout, None, "unsymmetric" if lin + lout else None, loc))
        else:
            length = _length(child, "length", path, loc, required=False) * f
            r_text = child.get("radius")
            radius = abs(parse_number(r_text, path, loc + "@radius")) * f if r_text else None
            # Radius sign conventions differ between exporters: crest/sag comes from the grades.
            pvis.append(PVI(sta, z, length / 2, length / 2, radius, "circular", loc))
    if not pvis:
        raise InputError(path, "ProfAlign has no PVI or curve", where)
    return clean_pvis(pvis, path, where)


def _length(elem: Element, attr: str, path: str, loc: str, required: bool = True) -> float:
    text = elem.get(attr)
    if text is None:
        if required:
            raise InputError(path, f"missing attribute {attr!r}", loc)
        return 0.0
    value = parse_number(text, path, f"{loc}@{attr}")
    if value < 0:
        raise InputError(path, f"negative {attr} {value:g}", loc)
    return value
