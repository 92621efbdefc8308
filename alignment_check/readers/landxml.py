"""LandXML 1.0/1.1/1.2/2.0 and Inframodel vertical profiles (``ProfAlign``), streamed.

The file is parsed with defusedxml (no DTD, no entities, no network) as a stream: the content
of ``<Surfaces>`` is left out before parsing (:class:`SkipSurfaces`), every other element
outside an ``<Alignment>`` and all text but the PVIs' is dropped as the parser reports it
(:class:`Keep`), and inside an alignment the bulky parts (ground lines, plan geometry, cross
sections) are never built, so a file whose bulk is TIN surfaces, CgPoints or whitespace is
never held whole. Namespaces are matched by local name because
exporters use landxml.org 1.x/2.0 and the Finnish Inframodel namespace alike.
"""

from __future__ import annotations

import io
import re
from ..frozen import replace
from xml.etree.ElementTree import Element, ParseError

from defusedxml import DefusedXmlException  # type: ignore[import-untyped]

from ..errors import InputError
from ..model import PVI, FailedProfile, Issue, Precision, Profile, ReadResult, StationEquation, Stationing, written_step
from ..words import Both, both, detail_both, failure, issue, issue_text, joined, listed, reason_both
from ..phrasebook import BOOK, say
from ..files import open_regular, os_reason
from .cleanup import CappedIssues, clean_pvis
from .units import UNIT_TO_M, parse_number, unit_factor, units_not_applied
from .xmlstream import Keep, local_name, SkipSurfaces
from .landxml_ground import with_ground
from .landxml_speeds import design_speeds
from .options import LandXmlOptions



def _children(elem: Element, name: str) -> list[Element]:
    return [c for c in elem if local_name(c.tag) == name]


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


def _parse(fh, path: str):
    """Stream the document: the alignments (whole) and the units; everything else dropped."""
    from defusedxml.ElementTree import DefusedXMLParser  # type: ignore[import-untyped]

    keep = Keep(path)
    parser = DefusedXMLParser(target=keep, forbid_dtd=True, forbid_entities=True, forbid_external=True)
    while chunk := fh.read(1 << 16):
        parser.feed(chunk)
    parser.close()
    return keep.units, keep.alignments


def read(path: str, options: LandXmlOptions | None = None) -> ReadResult:
    """Read every design profile (``ProfAlign``) of every alignment in a LandXML file. The file
    says its units; ``options.units`` (``--units``) gives them where it has no ``<Units>``, and
    is said not to apply where they differ from the file's."""
    path = str(path)
    issues: list[Issue] = []
    units, raw_alignments = _parse_file(path, issues)
    factor, z_factor, imperial = _factors(units, path, (options or LandXmlOptions()).units, issues)
    found: list[Profile | FailedProfile] = []
    for index, al in enumerate(raw_alignments, start=1):
        found.extend(_alignment(al, index, path, factor, z_factor, imperial, issues))
    if not raw_alignments:
        raise failure(path, "file.no-alignment")
    profiles = [p for p in found if isinstance(p, Profile)]
    # A ProfAlign that cannot be read beside others that can is a failed profile, named.
    failed = tuple(p for p in found if isinstance(p, FailedProfile))
    if not profiles:
        raise _no_profile(path, issues, failed)
    capped = CappedIssues()
    for i in issues:
        capped.append(i)
    return ReadResult(tuple(profiles), tuple(capped.result()), failed)


def expat_reason(reason: str) -> Both:
    """The XML parser's (expat's) reason in both languages: its Chinese from the phrasebook's
    ``xml.`` ids where it is a usual one, else its own words."""
    key = "xml." + re.sub(r"\W+", "-", reason).strip("-")
    return Both(reason, say(key, "zh") if key in BOOK else reason)


def _parse_file(path: str, issues: list[Issue]) -> tuple[dict[str, str], list[Element]]:
    """The units and the alignments of the file; every way it can fail is an InputError."""
    try:
        return _parse_encoded(path, issues)
    except InputError:
        raise
    except DefusedXmlException as exc:
        raise failure(path, "file.dtd-refused", type(exc).__name__) from None
    except ParseError as exc:
        line, col = getattr(exc, "position", (0, 0))
        raise failure(path, "file.bad-xml", expat_reason(str(exc).split(":")[0]),
                      location=f"line {line}, column {col}") from None
    except OSError as exc:
        raise failure(path, "file.cannot-read", os_reason(exc)) from None
    except (LookupError, ValueError) as exc:  # expat: an unknown or unsupported declared encoding
        raise failure(path, "file.xml-decode", str(exc)[:80]) from None


def _parse_encoded(path: str, issues: list[Issue]) -> tuple[dict[str, str], list[Element]]:
    """The file parsed as it declares itself, or as Windows-1252 where it declares nothing and is
    not UTF-8 (said in an issue)."""
    try:
        return _parse_skipping(path)
    except ParseError:
        if not _undeclared_non_utf8(path):
            raise
    # No encoding declared and not UTF-8: exporters that write ISO-8859-1 without
    # saying so. Read as Windows-1252 (a superset), still streamed, and say so.
    with open(path, "rb") as raw, io.TextIOWrapper(raw, encoding="cp1252", errors="replace") as fh:
        parsed = _parse(fh, path)
    issues.append(issue("ENCODING-ASSUMED", "encoding-cp1252", "Windows-1252 / ISO-8859-1", severity="warning"))
    return parsed


def _parse_skipping(path: str) -> tuple[dict[str, str], list[Element]]:
    """The file parsed with its surfaces left out; as it is where that does not parse."""
    with open_regular(path) as fh:
        skipping = SkipSurfaces(fh)
        try:
            return _parse(skipping, path)
        except ParseError:
            if not skipping.skipped:
                raise
            # Only if the surfaces were left out: parse the file as it is, for the
            # result or for the error and its position in the file. Expat alone first
            # (no Python call per element): a file of 100 MB of <Surfaces> start tags, never
            # closed, took 32 s through the target, its error found at the end.
            fh.seek(0)
            _well_formed(fh)
            fh.seek(0)
            return _parse(fh, path)


def _well_formed(fh) -> None:
    """Raise the ParseError (with its place) of a document that is not well-formed, at expat's
    speed: a bare expat parser, no handler but the one refusing a DTD (so no entity can be
    declared, as in :func:`_parse`; ElementTree's parser would call Python per element)."""
    from xml.parsers import expat

    from defusedxml import DTDForbidden  # type: ignore[import-untyped]

    def doctype(name, sysid, pubid, has_internal_subset):
        raise DTDForbidden(name, sysid, pubid)

    parser = expat.ParserCreate()
    parser.StartDoctypeDeclHandler = doctype
    try:
        while chunk := fh.read(1 << 20):
            parser.Parse(chunk, False)
        parser.Parse(b"", True)
    except expat.ExpatError as exc:
        err = ParseError(f"{expat.ErrorString(exc.code)}: line {exc.lineno}, column {exc.offset}")
        err.code, err.position = exc.code, (exc.lineno, exc.offset)
        raise err from None


def _factors(units: dict[str, str], path: str, option: str | None,
             issues: list[Issue]) -> tuple[float, float, bool]:
    """Metres per file length unit, per elevation unit, and whether the file is Imperial (its
    speeds in mph); ``option`` (``--units``) where the file states no units."""
    if not units:
        if option in UNIT_TO_M:
            issues.append(issue("UNITS-OPTION", "units-option-applied", "<Units>", option, location="LandXML/Units"))
            return UNIT_TO_M[option], UNIT_TO_M[option], option != "m"
        issues.append(issue("UNITS-ASSUMED", "landxml-units-assumed", "<Units>", location="LandXML/Units",
                            severity="warning"))
        return 1.0, 1.0, False
    lin = units.get("linearUnit") or ("meter" if units["system"] == "Metric" else "foot")
    factor = unit_factor(lin, path, f"Units/{units['system']}@linearUnit")
    elev_name = units.get("elevationUnit")
    z_factor = unit_factor(elev_name, path, f"Units/{units['system']}@elevationUnit") if elev_name else factor
    stated = both("arg.units-stated", f"{units['system']} linearUnit={lin}")
    issues += units_not_applied(option, factor, stated, location=f"LandXML/Units/{units['system']}")
    return factor, z_factor, units["system"] == "Imperial"


def _no_profile(path: str, issues: list[Issue], failed: tuple[FailedProfile, ...]) -> InputError:
    """The error for a file with alignments but no profile to check: why, from the profiles
    that could not be read and the issues."""
    if failed:
        return failure(path, "file.as-given", listed([detail_both(f.location, f.reason, f.words) for f in failed]))
    grounds = [Both(i.message, issue_text(i, "zh")) for i in issues if i.code == "GROUND-ONLY"]
    if grounds:
        return failure(path, "file.ground-only", listed(grounds))
    return failure(path, "file.no-profalign")


def _listed(messages: list[str], most: int = 10) -> str:
    """The first ``most`` messages joined, and how many more (an error message stays a line)."""
    more = f"; and {len(messages) - most} more" if len(messages) > most else ""
    return "; ".join(messages[:most]) + more


def _alignment(al: Element, index: int, path: str, f: float, fz: float, imperial: bool,
               issues: list[Issue]) -> list[Profile | FailedProfile]:
    al_name = al.get("name") or f"Alignment {index}"
    where = f"Alignment[{al_name}]"
    first_issue = len(issues)  # this alignment's issues come after (linear in the alignments)
    start_m, end_m = _extent(al, path, where, f)
    equations = tuple(_equations(al, path, where, f, issues))
    speeds = design_speeds(al, path, where, f, start_m, imperial, issues)
    # what the alignment's profiles share; each ProfAlign adds its name, PVIs and issues; of
    # several design speeds the highest is checked (its limits are the strictest), the pipeline
    # says so (``pipeline.resolve_speed``)
    base = Profile(source=path, alignment=al_name, name="", pvis=(),
                   design_speed_kmh=max((s for _, s in speeds), default=None), design_speeds=speeds,
                   speeds_in_mph=imperial and bool(speeds),
                   alignment_start_m=start_m, alignment_end_m=end_m,
                   stationing=Stationing.for_unit(f, equations))
    base = _with_plan(base, al, path, where, f, fz, start_m, issues)
    out: list[Profile | FailedProfile] = []
    holders: list[str | None] = []  # the name of each design profile's <Profile>
    grounds: list[str] = []
    for p_index, prof in enumerate(_children(al, "Profile"), start=1):
        prof_where = f"{where}/Profile[{prof.get('name') or p_index}]"
        grounds += [g.get("name", "ground") for g in _children(prof, "ProfSurf")]
        designs = _design_profiles(prof, prof_where, base, f, fz, issues)
        if designs:
            out += with_ground(designs, prof, prof_where, f, fz, issues)
            holders += [prof.get("name")] * len(designs)
    if not out:
        _nothing_checked(al_name, where, grounds, issues, first_issue)
    return _told_apart(out, holders, where, issues)


def _told_apart(designs: list[Profile | FailedProfile], holders: list[str | None], where: str,
                issues: list[Issue]) -> list[Profile | FailedProfile]:
    """An alignment's design profiles that share a name (two <Profile>s each with a ProfAlign
    "FG"), renamed so that the report and ``--alignment ALIGNMENT/PROFILE`` tell them apart:
    ``FG (P1)`` by their <Profile>'s names where those differ, else ``FG (1)``, ``FG (2)`` in
    the file's order; said in a note (as IFC alignments of one name are)."""
    by_name: dict[str, list[int]] = {}
    for k, design in enumerate(designs):
        by_name.setdefault(design.name, []).append(k)
    out = list(designs)
    for name, ks in by_name.items():
        if len(ks) < 2:
            continue
        tags = [holders[k] for k in ks]
        if None in tags or len(set(tags)) < len(tags):
            tags = [str(n) for n in range(1, len(ks) + 1)]
        for k, tag in zip(ks, tags):
            design = designs[k]
            new = f"{name} ({tag})"
            out[k] = design._replace(name=new) if isinstance(design, FailedProfile) else replace(design, name=new)
        issues.append(issue("PROFILE-NAME-SHARED", "profile-name-shared", len(ks), repr(name),
                            joined([repr(out[k].name) for k in ks], ", ", "、"), location=where))
    return out


def _with_plan(base: Profile, al: Element, path: str, where: str, f: float, fz: float, start_m: float | None,
               issues: list[Issue]) -> Profile:
    """``base`` with the alignment's plan and superelevation (``landxml_plan``); a plan that
    cannot be read is an issue, and the profile is checked without it."""
    from .landxml_plan import read_plan

    try:
        plan, superelevation, plan_issues = read_plan(al, path, where, f, start_m, fz)
    except InputError as exc:
        issues.append(issue("PLAN-ERROR", "plan-not-used", reason_both(exc), location=exc.location or where,
                            severity="warning"))
        return base
    issues.extend(plan_issues)
    return replace(base, horizontal=plan, superelevation=superelevation) if plan or superelevation else base


def _extent(al: Element, path: str, where: str, f: float) -> tuple[float | None, float | None]:
    """The alignment's start and end stations [m], where it gives them."""
    sta_start = al.get("staStart")
    start_m = parse_number(sta_start, path, where + "@staStart") * f if sta_start else None
    length = al.get("length")
    end_m = start_m + parse_number(length, path, where + "@length") * f if (length and start_m is not None) else None
    return start_m, end_m


def _equations(al: Element, path: str, where: str, f: float, issues: list[Issue]) -> list[StationEquation]:
    """The alignment's station equations; one without both stations is ignored, said so."""
    equations = []
    for k, eq in enumerate(_children(al, "StaEquation"), start=1):
        loc = f"{where}/StaEquation[{k}]"
        internal = eq.get("staInternal") or eq.get("staBack")
        ahead = eq.get("staAhead")
        if internal is None or ahead is None:
            issues.append(issue("STAEQ-IGNORED", "staeq-ignored", "staInternal/staAhead", location=loc, severity="warning"))
            continue
        back = eq.get("staBack") or internal
        equations.append(StationEquation(parse_number(internal, path, loc) * f,
                                         parse_number(back, path, loc) * f,
                                         parse_number(ahead, path, loc) * f))
    return equations


def _design_profiles(prof: Element, prof_where: str, base: Profile, f: float, fz: float,
                     issues: list[Issue]) -> list[Profile | FailedProfile]:
    """The design profiles (``ProfAlign``) of one ``Profile``: read, or failed."""
    return [_design_profile(pa, a_index, prof_where, base, f, fz, issues)
            for a_index, pa in enumerate(_children(prof, "ProfAlign"), start=1)]


def _design_profile(pa: Element, a_index: int, prof_where: str, base: Profile, f: float, fz: float,
                    issues: list[Issue]) -> Profile | FailedProfile:
    """One ``ProfAlign`` as a Profile (the alignment's values from ``base``); a failed profile,
    named, where it cannot be read."""
    pa_name = pa.get("name") or f"ProfAlign {a_index}"
    pa_where = f"{prof_where}/ProfAlign[{pa_name}]"
    try:
        pvis, pvi_issues = _prof_align(pa, base.source, pa_where, f, fz, base.stationing)
    except InputError as exc:
        return FailedProfile(base.alignment, pa_name, exc.reason, exc.location or pa_where, exc.words)
    prof_issues = list(pvi_issues) + _outside_alignment(pvis, base, pa_where)
    return replace(base, name=pa_name, pvis=tuple(pvis), issues=tuple(prof_issues), precision=_precision(pa, f, fz))


def _precision(pa: Element, f: float, fz: float) -> Precision:
    """How finely the ``ProfAlign`` writes stations, elevations, curve lengths and radii [m]: the
    finest last decimal of each (``model.written_step``)."""
    steps: dict[str, list[float]] = {"station": [], "elevation": [], "length": [], "radius": []}
    for child in pa:
        if local_name(child.tag) not in _CURVES:
            continue
        parts = (child.text or "").split()
        if len(parts) >= 2:
            steps["station"].append(written_step(parts[0]) * f)
            steps["elevation"].append(written_step(parts[1]) * fz)
        for attr in ("length", "lengthIn", "lengthOut"):
            if child.get(attr):
                steps["length"].append(written_step(child.get(attr) or "") * f)
        if child.get("radius"):
            steps["radius"].append(written_step(child.get("radius") or "") * f)
    return Precision(*(min(v) if v else None for v in steps.values()))


def _outside_alignment(pvis: list[PVI], base: Profile, where: str) -> list[Issue]:
    """Notes where the profile starts before its alignment's start or ends after its end."""
    out = []
    start_m, end_m = base.alignment_start_m, base.alignment_end_m
    show = base.stationing.show  # the stations as the drawings write them
    if start_m is not None and pvis[0].station_m < start_m - 1e-3:
        out.append(issue("PROFILE-BEFORE-START", "before-start", show(pvis[0].station_m), show(start_m), location=where))
    if end_m is not None and pvis[-1].station_m > end_m + 1e-3:
        out.append(issue("PROFILE-AFTER-END", "after-end", show(pvis[-1].station_m), show(end_m), location=where))
    return out


def _nothing_checked(al_name: str, where: str, grounds: list[str], issues: list[Issue], first_issue: int) -> None:
    """Why an alignment gave no profile: only ground lines, or none at all (a ProfAlign that
    cannot be read is a failed profile: the alignment has one then)."""
    if grounds:
        issues.append(issue("GROUND-ONLY", "ground-only", repr(al_name), ", ".join(grounds), location=where))
    else:
        issues.append(issue("NO-PROFILE", "no-profile", repr(al_name), location=where))


def _prof_align(pa: Element, path: str, where: str, f: float, fz: float,
                stationing: Stationing) -> tuple[list[PVI], list[Issue]]:
    """The PVIs of one ``ProfAlign`` [m], cleaned, and what cleaning them said (stations named as
    the alignment's ``stationing`` writes them)."""
    pvis: list[PVI] = []
    counts: dict[str, int] = {}
    for child in pa:
        name = local_name(child.tag)
        curve = _CURVES.get(name)
        if curve is None:
            continue
        counts[name] = counts.get(name, 0) + 1
        loc = f"{where}/{name}[{counts[name]}]"
        sta, z = _station_elevation(child, path, loc)
        pvis.append(curve(child, sta * f, z * fz, path, loc, f))
    if not pvis:
        raise failure(path, "file.profalign-empty", location=where)
    return clean_pvis(pvis, path, where, stationing)


def _station_elevation(child: Element, path: str, loc: str) -> tuple[float, float]:
    """The element's text, ``station elevation``, in the file's units."""
    text = child.text or ""
    parts = text.split()
    if len(parts) < 2:
        raise failure(path, "file.station-elevation", repr(text.strip()[:40]), location=loc)
    return parse_number(parts[0], path, loc), parse_number(parts[1], path, loc)


# The PVI of each element of a ProfAlign at station sta and elevation z [m] (f: metres per
# file length unit, for the curve's lengths).
def _pvi(child: Element, sta: float, z: float, path: str, loc: str, f: float) -> PVI:
    return PVI(sta, z, location=loc)


def _para_curve(child: Element, sta: float, z: float, path: str, loc: str, f: float) -> PVI:
    length = _length(child, "length", path, loc) * f
    return PVI(sta, z, length / 2, length / 2, None, "parabolic" if length else None, loc)


def _unsym_para_curve(child: Element, sta: float, z: float, path: str, loc: str, f: float) -> PVI:
    lin = _length(child, "lengthIn", path, loc) * f
    lout = _length(child, "lengthOut", path, loc) * f
    return PVI(sta, z, lin, lout, None, "unsymmetric" if lin + lout else None, loc)


def _circ_curve(child: Element, sta: float, z: float, path: str, loc: str, f: float) -> PVI:
    length = _length(child, "length", path, loc, required=False) * f
    r_text = child.get("radius")
    radius = abs(parse_number(r_text, path, loc + "@radius")) * f if r_text else None
    # Radius sign conventions differ between exporters: crest/sag comes from the grades.
    return PVI(sta, z, length / 2, length / 2, radius, "circular", loc)


_CURVES = {"PVI": _pvi, "ParaCurve": _para_curve, "UnsymParaCurve": _unsym_para_curve, "CircCurve": _circ_curve}


def _length(elem: Element, attr: str, path: str, loc: str, required: bool = True) -> float:
    text = elem.get(attr)
    if text is None:
        if required:
            raise failure(path, "file.missing-attribute", repr(attr), location=loc)
        return 0.0
    value = parse_number(text, path, f"{loc}@{attr}")
    if value < 0:
        raise failure(path, "file.negative-attribute", attr, f"{value:g}", location=loc)
    return value
