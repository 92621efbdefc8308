"""An IFC vertical alignment's segments, read and repaired (zero-length, split curves, gradient
gaps, joints), and turned into PVIs."""

from __future__ import annotations

from ...model import PVI, Issue
from ...words import Both, both, failure, issue
from ..ifcsegments import CURVES, GRADE_TOL, TANGENT, Segment, end_height, pvis
from .entities import GAP_TOL_M, is_entity, nested_parameters, number, location_of
from .step import RawStep


#: Curve segments with radii within this fraction of each other count as one curve's pieces.
_SAME_RADIUS = 1e-3


def segment_entities(v, model, raw: RawStep, path: str) -> list:
    """The vertical's IfcAlignmentVerticalSegments in order: nested (ADD2: through
    IfcAlignmentSegment.DesignParameters; some RC2 exporters nest them directly), or the RC2
    attribute IfcOpenShell's schema lacks, read from the text."""
    out = nested_parameters(v, "IfcAlignmentVerticalSegment")
    found = None if out else raw.args(v.id())
    if found is None or len(found[1]) <= len(v):
        return out
    name, args, line = found
    extra = args[len(v):]  # what IfcOpenShell's schema does not have: RC2's segment list
    return [_listed_segment(model, ident, f"{name} #{v.id()}", path, f"line {line}")
            for arg in extra for ident in raw.refs(arg)]


def _listed_segment(model, ident: int, lister: str, path: str, where: str):
    """The instance ``#ident`` an RC2 vertical (``lister``) lists: an InputError unless the file
    defines it as an IfcAlignmentVerticalSegment."""
    try:
        seg = model.by_id(ident)
    except RuntimeError:
        raise failure(path, "file.ifc-undefined", lister, ident, location=where) from None
    if not is_entity(seg, "IfcAlignmentVerticalSegment"):
        raise failure(path, "file.ifc-not-vertical", lister, ident, seg.is_a(), location=where)
    return seg


def segments(entities, raw: RawStep, f: float, path: str, issues: list[Issue]) -> list[Segment]:
    out = []
    for e in entities:
        where = location_of(e)
        start = number(e.StartDistAlong, path, where, "StartDistAlong") * f
        length = number(e.HorizontalLength, path, where, "HorizontalLength") * f
        height = number(e.StartHeight, path, where, "StartHeight") * f
        g1 = number(e.StartGradient, path, where, "StartGradient")
        g2 = number(e.EndGradient, path, where, "EndGradient", required=False)
        radius = number(e.RadiusOfCurvature, path, where, "RadiusOfCurvature", required=False)
        kind = e.PredefinedType
        if kind is None:
            kind = _unknown_type(e, raw, g1, g2, radius, issues)
        if g2 is None:
            g2 = _unset_end_gradient(kind, g1, path, where, issues)
        if length < -GAP_TOL_M:  # within float noise of zero (-0.00016 m): dropped as zero-length
            raise failure(path, "file.ifc-negative-length", "HorizontalLength", f"{length:g}", location=where)
        out.append(Segment(start, length, height, g1, g2, None if radius is None else abs(radius) * f, kind, where))
    return out


def _unset_end_gradient(kind: str, g1: float, path: str, where: str, issues: list[Issue]) -> float:
    """A constant-gradient segment without an EndGradient ends at its StartGradient (said so);
    any other segment needs one."""
    if kind != "CONSTANTGRADIENT":
        raise failure(path, "file.ifc-end-unset", kind, location=where)
    issues.append(issue("IFC-GRADIENT-UNSET", "ifc-gradient-unset", "EndGradient", "StartGradient", f"{100 * g1:.4f}",
                        location=where))
    return g1


def _unknown_type(e, raw: RawStep, g1, g2, radius, issues: list[Issue]) -> str:
    """The type of a segment whose PredefinedType IfcOpenShell could not read (a literal the
    schema lacks, e.g. VESTRA's .LINE.): constant gradient if the gradients say so."""
    found = raw.args(e.id())
    literal = found[1][-1] if found and found[1] else "$"
    straight = radius is None and (g2 is None or abs(g2 - g1) <= GRADE_TOL)
    kind, why = (("CONSTANTGRADIENT", both("arg.ifc-equal-gradients")) if straight else
                 ("PARABOLICARC", both("arg.ifc-gradients-change")))
    issues.append(issue("IFC-TYPE-ASSUMED", "ifc-type-assumed", "PredefinedType", literal,
                        "IfcAlignmentVerticalSegmentTypeEnum", kind, why, location=location_of(e), severity="warning"))
    return kind


def drop_zero(segs: list[Segment], issues: list[Issue]) -> list[Segment]:
    out = []
    for s in segs:
        if s.length_m <= GAP_TOL_M:
            key = "ifc-zero-length-noise" if s.length_m < 0 else "ifc-zero-length"
            issues.append(issue("IFC-ZERO-LENGTH", key, s.kind, f"{s.length_m:.6f}", f"{s.start_m:.3f}",
                                location=s.where))
            continue
        out.append(s)
    return out


def _same_curve(a: Segment, b: Segment) -> bool:
    """Two adjacent curve segments that are pieces of one curve: the same type and radius,
    grade changes that do not reverse (a crest and a sag of equal radius stay apart)."""
    if a.kind != b.kind or a.kind not in CURVES or a.radius_m is None or b.radius_m is None:
        return False
    if abs(a.radius_m - b.radius_m) > _SAME_RADIUS * max(a.radius_m, b.radius_m):
        return False
    da, db = a.g2 - a.g1, b.g2 - b.g1
    return da * db >= 0 and abs(b.start_m - a.end_m) <= GAP_TOL_M


def merge_split(segs: list[Segment], issues: list[Issue]) -> list[Segment]:
    """Curves exported in pieces become one curve. Align_1 (TcpMDT) splits each curve in two
    halves, the first carrying the whole curve's gradient change, the second none: each half on
    its own misses the next start height, the two together are the curve the LandXML export of
    the same road gives. The gradient out is fixed later from the segment after it."""
    out: list[Segment] = []
    for s in segs:
        if out and _same_curve(out[-1], s):
            issues.append(_split_issue(out[-1], s))
            out[-1] = _one_curve(out[-1], s)
        else:
            out.append(s)
    return out


def _one_curve(a: Segment, s: Segment) -> Segment:
    """The curve two pieces make, from a's start to s's end: it ends at s's gradient where the
    pieces meet in gradient, else at that of the piece carrying the larger gradient change."""
    g2 = s.g2 if abs(s.g1 - a.g2) <= GRADE_TOL else (a.g2 if abs(a.g2 - a.g1) > abs(s.g2 - s.g1) else s.g2)
    return Segment(a.start_m, s.end_m - a.start_m, a.height_m, a.g1, g2, a.radius_m, a.kind, a.where)


def _split_issue(a: Segment, s: Segment) -> Issue:
    """The issue saying two pieces are read as one curve: a warning, with the mismatch, where the
    pieces do not meet in gradient and height or do not match their lengths at their radius."""
    ra, rs = a.radius_m, s.radius_m
    assert ra is not None and rs is not None  # _same_curve: both curves have a radius
    miss = end_height(a) - s.height_m
    own = [abs(abs(a.g2 - a.g1) - a.length_m / ra), abs(abs(s.g2 - s.g1) - s.length_m / rs)]
    sound = abs(s.g1 - a.g2) <= GRADE_TOL and abs(miss) <= GAP_TOL_M and max(own) <= 1e-4
    changes = (f"{100 * (a.g2 - a.g1):+.4f}", f"{100 * (s.g2 - s.g1):+.4f}", f"{100 * a.length_m / ra:.4f}",
               f"{miss:+.3f}")
    detail = "" if sound else both("arg.ifc-split-unsound", *changes)
    return issue("IFC-CURVE-SPLIT", "ifc-curve-split", a.kind, a.where, s.where, f"{a.radius_m:g}",
                 f"{a.start_m:.3f}", f"{s.end_m:.3f}", detail, location=s.where, severity="info" if sound else "warning")


def fix_gradients(segs: list[Segment], issues: list[Issue]) -> list[Segment]:
    """A curve ends at the gradient the next segment starts with; a tangent keeps one gradient."""
    out = []
    for i, s in enumerate(segs):
        if s.kind == "CONSTANTGRADIENT":
            s = _one_gradient(s, issues)
        elif i + 1 < len(segs) and abs(segs[i + 1].g1 - s.g2) > GRADE_TOL:
            s = _curve_ending_at(s, segs[i + 1].g1, issues)
        out.append(s)
    return out


def _one_gradient(s: Segment, issues: list[Issue]) -> Segment:
    """A constant-gradient segment with two gradients keeps its StartGradient (said so)."""
    if abs(s.g2 - s.g1) <= GRADE_TOL:
        return s
    issues.append(issue("IFC-GRADIENT", "ifc-gradient", f"{100 * s.g1:.4f}", f"{100 * s.g2:.4f}", "StartGradient",
                        location=s.where, severity="warning"))
    return Segment(s.start_m, s.length_m, s.height_m, s.g1, s.g1, s.radius_m, s.kind, s.where)


def _curve_ending_at(s: Segment, g2: float, issues: list[Issue]) -> Segment:
    """A curve whose end gradient is not ``g2``, the next segment's start gradient, ends at ``g2``
    (said so, with whether its radius agrees)."""
    note: Both | str = ""
    if s.radius_m:
        implied = s.length_m / s.radius_m
        agrees = abs(implied - abs(g2 - s.g1)) <= 1e-3 * max(implied, 1e-9) + 1e-6
        parts = (f"{s.radius_m:g}", f"{s.length_m:.3f}", f"{100 * implied:.4f}")
        note = both("arg.ifc-radius-agrees" if agrees else "arg.ifc-radius-disagrees", *parts)
    issues.append(issue("IFC-CURVE-GRADIENT", "ifc-curve-gradient", s.kind, f"{100 * s.g2:.4f}", f"{100 * g2:.4f}", note,
                        location=s.where, severity="warning"))
    return Segment(s.start_m, s.length_m, s.height_m, s.g1, g2, s.radius_m, s.kind, s.where)


def joints(segs: list[Segment], issues: list[Issue]) -> None:
    """Report where a segment does not end where the next begins (station, height)."""
    for a, b in zip(segs, segs[1:]):
        gap = b.start_m - a.end_m
        if abs(gap) > GAP_TOL_M:
            issues.append(issue("IFC-STATION-GAP", "ifc-station-gap", a.where, f"{a.end_m:.3f}", b.where, f"{b.start_m:.3f}",
                                both("arg.gap" if gap > 0 else "arg.overlap"), f"{abs(gap):.3f}",
                                location=b.where, severity="warning"))
        dz = end_height(a) - b.height_m
        if abs(dz) > GAP_TOL_M and a.kind in ("CONSTANTGRADIENT", *CURVES):
            issues.append(issue("IFC-HEIGHT-GAP", "ifc-height-gap", a.where, f"{end_height(a):.3f}", b.where,
                                f"{b.height_m:.3f}", f"{dz:+.3f}", location=b.where, severity="warning"))


def approximated(segs: list[Segment], issues: list[Issue]) -> None:
    """Curve types other than parabolic and circular arcs (CLOTHOID, ...) become parabolas."""
    for i, s in enumerate(segs):
        if s.kind in ("CONSTANTGRADIENT", *CURVES):
            continue
        if i + 1 < len(segs):
            by = f"{end_height(s) - segs[i + 1].height_m:+.3f}"
            miss = both("arg.ifc-end-misses", by)
        else:
            miss = both("arg.ifc-last-segment")
        issues.append(issue("IFC-APPROXIMATED", "ifc-approximated", s.kind, f"{s.start_m:.3f}", f"{s.end_m:.3f}",
                            f"{100 * s.g1:.4f}", f"{100 * s.g2:.4f}", miss, location=s.where, severity="warning"))


def segment_pvis(segs: list[Segment]) -> list[PVI]:
    """PVIs where the tangents meet (:func:`..ifcsegments.pvis`); each joint of two tangents is a
    PVI without a curve, at the end of the first."""
    return pvis(segs, _tangent_joint)


def _tangent_joint(before: Segment | None, s: Segment) -> list[PVI]:
    if before is None or before.kind != TANGENT or s.kind != TANGENT:
        return []
    return [PVI(before.end_m, end_height(before), location=before.where)]


def coverage(segs: list[Segment], start: float | None, end: float | None, where: str) -> list[Issue]:
    """The profile against the horizontal layout (before its start, past its end, off it)."""
    if start is None:
        return []
    v0, v1 = segs[0].start_m, segs[-1].end_m
    if end is not None and (v1 <= start or v0 >= end):
        return [issue("IFC-OFF-HORIZONTAL", "ifc-off-horizontal", f"{v0:.3f}", f"{v1:.3f}", f"{start:.3f}", f"{end:.3f}",
                      f"{start:+.3f}", location=where, severity="warning")]
    out = []
    if v0 < start - GAP_TOL_M:
        out.append(issue("PROFILE-BEFORE-START", "ifc-before-start", f"{v0:.3f}", f"{start:.3f}", location=where))
    if end is not None:
        out += _short_or_past_end(v0, v1, start, end, where)
    return out


def _short_or_past_end(v0: float, v1: float, start: float, end: float, where: str) -> list[Issue]:
    """A profile ``v0``–``v1`` overlapping the horizontal ``start``–``end``: past its end, or
    covering part of it."""
    out = []
    if v1 > end + GAP_TOL_M:
        out.append(issue("PROFILE-AFTER-END", "ifc-after-end", f"{v1:.3f}", f"{end:.3f}", location=where))
    if v0 > start + GAP_TOL_M or v1 < end - GAP_TOL_M:
        out.append(issue("PROFILE-PARTIAL", "ifc-partial", f"{v0:.3f}", f"{v1:.3f}", f"{start:.3f}", f"{end:.3f}",
                         location=where))
    return out
