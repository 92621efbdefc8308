"""A profile drawing's two axes (station along x, elevation along y): scale and origin from the
options or fitted to the drawing's station and elevation labels."""

from __future__ import annotations

import math
from ...frozen import NamedTuple

from ...model import Stationing
from ...phrasebook import say
from ...words import Both, both, failure, issue, listed, term
from ..cleanup import ELEVATION_RANGE_M


class Axis(NamedTuple):
    """value = offset + (coordinate [m] − origin [m]) / scale; ``scale_band``: the scale's 95 %
    band as a fraction of it (0 for a scale the options give)."""

    offset: float
    origin_m: float
    scale: float
    scale_band: float = 0.0


def read_axes(path, texts, unit, origin, station0, datum, hscale, vscale, issues) -> tuple[Axis, Axis]:
    """The station axis and the elevation axis: each from its options or the drawing's labels."""
    # Labels are in the drawing's length unit where it is a foot (stations as 100-ft stations,
    # 11+00 = 1100 ft), in metres otherwise (K notation).
    label_m = Stationing.for_unit(unit).unit_m
    x_axis = _axis(path, "station", texts, 0, hscale, origin, station0, unit, issues, label_m)
    y_axis = _axis(path, "elevation", texts, 1, vscale, origin, datum, unit, issues, label_m)
    return x_axis, y_axis


# Per axis: its scale option, its offset option and labels as a drawing writes them.
_OPTIONS = {"station": ("--dxf-hscale", "--dxf-station0", "K0+100, …"),
            "elevation": ("--dxf-vscale", "--dxf-datum", "1180, 1190, …")}


def _axis(path, what, texts, k, scale, origin, offset, unit, issues, label_m=1.0) -> Axis:
    """The axis ``k`` (0: x, 1: y) from its options where its scale is given, else from its labels."""
    fitted = _label_axis(texts, what, label_m)
    if scale is not None:
        return _option_axis(what, k, fitted, scale, origin, offset, unit, issues)
    if fitted is None:
        scale_opt, offset_opt, example = _OPTIONS[what]
        raise failure(path, "file.dxf-no-scale", term(what), scale_opt, example, offset_opt)
    return _fitted_axis(what, k, fitted, origin is not None or offset is not None, unit, issues, label_m)


def _fitted_axis(what, k, fitted, options_given, unit, issues, label_m) -> Axis:
    """The axis fitted to its labels, said (with the origin options it ignores, where given)."""
    scale_opt, offset_opt, _ = _OPTIONS[what]
    axis, n, lo, hi, misfit, left_out = fitted
    if options_given:
        issues.append(issue("DXF-OPTION-IGNORED", "dxf-option-labels", _axis_name(what), "--dxf-origin", offset_opt,
                            scale_opt, asked=True))
    feet = both("arg.dxf-feet") \
        if label_m != 1.0 else ""
    issues.append(issue("DXF-SCALE-DERIVED", "dxf-scale-derived", _axis_name(what), n, lo, hi, f"{unit / axis.scale:.6g}",
                        scale_opt, f"{axis.scale:.6g}", "xy"[k], f"{axis.offset:.3f}", f"{misfit:.3f}", feet))
    if left_out:
        issues.append(_left_out_issue(what, k, left_out, unit))
    return axis


#: Labels left out of an axis named one by one at most (the rest counted).
MAX_NAMED_LABELS = 10


def _left_out_issue(what, k, left_out, unit):
    """The warning naming the labels of an axis's row (or column) that the axis leaves out:
    each label's text, its position [drawing units] and how far its value misses the axis."""
    named = listed([both("arg.dxf-label-left-out", repr(text), "xy"[k], f"{coord / unit:.3f}", f"{miss:+.3f}")
                    for text, coord, miss in left_out], MAX_NAMED_LABELS)
    return issue("DXF-LABEL-LEFT-OUT", "dxf-labels-left-out", _axis_name(what), len(left_out), named,
                 severity="warning")


def _option_axis(what, k, fitted, scale, origin, offset, unit, issues) -> Axis:
    """An axis from the options; what was not given (origin, station0, datum) is 0, stated."""
    offset_opt = _OPTIONS[what][1]
    _check_option_scale(what, scale, fitted, issues)
    at = (origin or (0.0, 0.0))[k]  # drawing units
    offset_m = offset or 0.0
    missing = [name for name, value in (("--dxf-origin", origin), (offset_opt, offset)) if value is None]
    if missing:
        # where the drawing's own labels give the axis, the assumed origin overrides them: a
        # warning (every station or level may be off by it), said by default
        key = "dxf-origin-over-labels" if fitted is not None else "dxf-origin-assumed"
        issues.append(issue("DXF-ORIGIN-ASSUMED", key, _axis_name(what),
                            Both(say("sep.and", "en").join(missing), say("sep.and", "zh").join(missing)), "xy"[k], f"{at:g}",
                            f"{offset_m:g}", severity="warning" if fitted is not None else "info", asked=True))
    return Axis(offset_m, at * unit, scale)


def _check_option_scale(what, scale, fitted, issues) -> None:
    """A warning where the axis's labels give a scale more than 1 % off the option's (which is used)."""
    if fitted is not None and abs(fitted[0].scale - scale) > 0.01 * scale:
        issues.append(issue("DXF-SCALE-DISAGREES", "dxf-scale-disagrees", _OPTIONS[what][0], f"{scale:g}", _axis_name(what),
                            f"{fitted[0].scale:g}", severity="warning"))


def _axis_name(what: str) -> Both:
    """An axis's name in both languages: station (桩号) or elevation (高程)."""
    return both("arg." + what)


def _label_values(texts, what, label_m=1.0):
    """(value [m], coordinate [m], text) of the labels of one axis: stations (K notation, or
    100-ft stations where the labels are in feet: ``label_m`` ≠ 1) along x, plain numbers in
    the elevation range along y."""
    return _station_labels(texts, label_m) if what == "station" else _elevation_labels(texts, label_m)


def _station_labels(texts, label_m):
    """(station [m], x [m], text, y [m]) of the texts that are stations (written with a '+')."""
    stationing = Stationing.for_unit(label_m)
    out = []
    for text, x, y in texts:
        t = text.replace(" ", "")
        if "+" not in t and "＋" not in t:
            continue
        try:
            out.append((stationing.parse(t) * label_m, x, text, y))
        except ValueError:
            continue
    return out


def _elevation_labels(texts, label_m):
    """(elevation [m], y [m], text, x [m]) of the texts that are numbers in the elevation range."""
    out = []
    for text, x, y in texts:
        try:
            value = float(text.replace(" ", "")) * label_m
        except ValueError:
            continue
        if math.isfinite(value) and ELEVATION_RANGE_M[0] <= value <= ELEVATION_RANGE_M[1]:
            out.append((value, y, text, x))
    return out


#: Labels read for one axis at most (a drawing repeats its grid labels on every sheet).
MAX_LABELS = 400


def _label_axis(texts, what, label_m=1.0):
    """(Axis, labels used, first, last, largest misfit [m], labels left out) from the labels of
    one axis, or None.

    Robust before least squares: the line through a pair of labels that most other labels
    agree with (within 5 % of the labels' usual step) picks the inliers (annotation that
    happens to be a number or a station is left out); the inliers' least-squares line of value
    against position gives the scale and the origin. At least three labels must agree, on
    distinct positions, with values rising along the axis."""
    labels = _label_values(texts, what, label_m)[:MAX_LABELS]
    values = sorted({p[0] for p in labels})
    if len(values) < 3:
        return None
    steps = sorted(b - a for a, b in zip(values, values[1:]))
    tol = max(0.05 * steps[len(steps) // 2], 1e-3)
    inliers = _consensus(labels, tol)
    if inliers is None:
        return None
    import numpy as np

    v, c = _arrays(inliers)
    slope, intercept = np.polyfit(c, v, 1)
    if not slope > 0:
        return None
    resid = v - (intercept + slope * c)
    misfit = float(np.max(np.abs(resid)))
    ordered = sorted(inliers)
    axis = Axis(float(intercept), 0.0, float(1.0 / slope), _slope_band(c, resid, float(slope)))
    left_out = _left_out(labels, inliers, float(intercept), float(slope))
    return (axis, len(inliers), ordered[0][2], ordered[-1][2], misfit, left_out)


def _left_out(labels, inliers, intercept: float, slope: float):
    """(text, position [m], miss [m]) of the labels in the inliers' row (their other coordinate
    within the inliers' spread, widened by 2 % of their extent along the axis) that the axis
    leaves out, in the order of their position: a label written wrong (K1+550 for K1+500) is
    named, not dropped silently; numbers elsewhere in the drawing are not the axis's labels."""
    kept = {id(p) for p in inliers}
    others = [p[3] for p in inliers]
    coords = [p[1] for p in inliers]
    widen = 0.02 * (max(coords) - min(coords))
    lo, hi = min(others) - widen, max(others) + widen
    out = [(p[2], p[1], p[0] - (intercept + slope * p[1])) for p in labels
           if id(p) not in kept and lo <= p[3] <= hi]
    return sorted(out, key=lambda t: t[1])


def _slope_band(c, resid, slope: float) -> float:
    """The 95 % band of a least-squares slope as a fraction of it: 1.96·SE, SE² = Σr²/(n − 2) /
    Σ(c − c̄)² (the straight-line regression's standard error); the same fraction for its
    reciprocal, the scale."""
    import numpy as np

    n = len(c)
    spread = float(np.sum((c - c.mean()) ** 2))
    if n <= 2 or spread <= 0:
        return 0.0
    from statistics import NormalDist

    se = math.sqrt(float(resid @ resid) / (n - 2) / spread)
    return NormalDist().inv_cdf(0.975) * se / abs(slope)


def _consensus(labels, tol):
    """The labels on the line through the pair of labels (of the first 60) that most labels
    agree with, all pairs at once (a pairs × labels array), or None under three."""
    import numpy as np

    v, c = _arrays(labels)
    i, j = np.triu_indices(min(len(labels), 60), 1)
    dc, dv = c[j] - c[i], v[j] - v[i]
    keep = (np.abs(dc) > 1e-9) & (np.abs(dv) >= tol)
    i, j, dc, dv = i[keep], j[keep], dc[keep], dv[keep]
    slope = dv / dc
    rising = slope > 0
    if not rising.any():
        return None
    i, slope = i[rising], slope[rising]
    agree = np.abs(v[None, :] - (v[i][:, None] + slope[:, None] * (c[None, :] - c[i][:, None]))) <= tol
    best = agree[int(np.argmax(agree.sum(axis=1)))]
    chosen = [p for p, ok in zip(labels, best.tolist()) if ok]
    positions = {round(p[1], 9) for p in chosen}
    return chosen if len(chosen) >= 3 and len(positions) >= 3 else None


def _arrays(labels):
    """The labels' values and positions [m] as two arrays."""
    import numpy as np

    return np.array([p[0] for p in labels]), np.array([p[1] for p in labels])
