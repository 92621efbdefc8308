"""``aligncheck calibrate``: the paper's field experiment as a command.

Measured speed logs along a road (the paper's photoelectric sensor output meter by meter, or a
GPS log already stationed) are matched by the simulator of ``climb`` run over the same
stretch: chosen vehicle parameters are fitted by least squares of the simulated against the
measured speeds (damped Gauss-Newton, ``lsq.gauss_newton``, on finite-difference Jacobians of the simulator; numpy
only). Each parameter gets a confidence interval from the Jacobian and the residual variance,
and the fitted vehicle is written as a vehicle file usable with ``--vehicle``, ``simulate`` and
``derive``.

Decisions where the interface is silent:

* A trace runs one way: stations strictly increasing (forward) or strictly decreasing (reverse).
  Anything else is an error naming the row (a log with both directions is two traces).
* The entry speed comes from the trace: the simulation starts at the trace's first station at
  the operating speed, which the driver of the model holds and never exceeds. It is fitted with
  the parameters, one per trace, starting from the trace's own speed at its first station: the
  straight line fitted through its first readings, taken at the first station (a single reading
  carries the sensor's noise; a median or mean of readings taken on a climb lies below the
  entry speed by half their fall). A trace whose speed rises more than ``max_above_kmh`` above
  that is refused: the model cannot go faster than its entry speed, so such a log must be cut
  where the bus accelerates.
* Intervals are the usual linearised ones, ±t·σ·√diag((JᵀJ)⁻¹), σ² = RSS/(n − p): they assume
  independent errors of one size; serially correlated sensor noise makes them too narrow.
"""

from __future__ import annotations

import csv
import math
from .frozen import dataclass, fields, replace
from statistics import NormalDist
from typing import Any

import numpy as np

from . import climb
from .files import os_reason
from .lsq import gauss_newton, positive
from .model import Piece, Stationing
from .model import VEHICLE_NUMERIC as _NUMERIC
from .model import Vehicle
from .phrasebook import say
from .words import Both, both, failure, joined, text as worded_as, usage

#: parameters that may be fitted: every numeric one but the unit constants of the equations
FITTABLE = tuple(k for k in _NUMERIC if k not in ("gravity_m_s2", "air_divisor"))
STATION_HEADERS = ("station", "station_m", "stationing", "chainage", "桩号", "里程")
SPEED_HEADERS = ("speed", "speed_kmh", "velocity", "v", "速度", "车速")
#: the integrator for calibration: steps of at most 5 m and a tight tolerance, so that the
#: simulated speeds between samples are close to straight and the finite differences of the
#: Jacobian are not lost in the integrator's own error
SETTINGS = climb.Settings(atol_kmh=1e-6, max_step_m=5.0)
LEVEL = 0.95  # confidence level of the intervals
ENTRY_READINGS = 11  # readings at the start of a trace whose straight line estimates its entry speed
#: how far [km/h] a reading may rise above the entry speed before the trace is refused: room
#: for the sensor's noise (the paper's: 0.5 % of the speed; GPS logs a few tenths of a km/h),
#: not for a vehicle speeding up, which the model's driver never does
MAX_ABOVE_KMH = 2.0


@dataclass(frozen=True)
class Trace:
    """A measured run: stations [m] in the order driven, speeds [km/h]."""

    path: str
    station_m: np.ndarray
    speed_kmh: np.ndarray

    @property
    def direction(self) -> str:
        return "forward" if self.station_m[-1] > self.station_m[0] else "reverse"


def _columns(header: list[str], path: str) -> tuple[int, int]:
    names = [h.strip().lower() for h in header]

    def find(options):
        for i, n in enumerate(names):
            if n in options or any(n.startswith((o + " ", o + "(")) for o in options):
                return i
        return None

    si, vi = find(STATION_HEADERS), find(SPEED_HEADERS)
    if si is None or vi is None:
        raise failure(path, "file.trace-columns", repr(header), location="row 1")
    return si, vi


def read_trace(path: str) -> Trace:
    """A trace file: a header row with ``station`` and ``speed`` columns (comma, semicolon or tab),
    stations in metres or K notation, speeds in km/h. Errors name the file and the row."""
    lines = _trace_lines(path)
    delim = max(",;\t", key=lines[0].count)
    rows = list(csv.reader(lines, delimiter=delim))
    si, vi = _columns(rows[0], path)
    xs, vs = _samples(path, rows, si, vi)
    return Trace(path, np.array(xs), np.array(vs))


def _trace_lines(path: str) -> list[str]:
    """The trace file's lines that are neither blank nor ``#`` comments: a header and two
    samples at least."""
    try:
        with open(path, encoding="utf-8-sig", newline="") as fh:
            text = fh.read()
    except OSError as exc:
        raise failure(path, "file.trace-cannot-read", Both(str(exc), os_reason(exc).zh)) from None
    except UnicodeDecodeError as exc:
        why = Both(str(exc), worded_as("file.trace-not-utf8", "zh", exc.start))
        raise failure(path, "file.trace-cannot-read", why) from None
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    if len(lines) < 3:
        raise failure(path, "file.trace-short")
    return lines


def _samples(path: str, rows: list[list[str]], si: int, vi: int) -> tuple[list[float], list[float]]:
    """The stations [m] and speeds [km/h] of the rows after the header (``si``, ``vi``: their
    columns); a row that is no station and positive speed is an error naming it."""
    xs, vs = [], []
    for n, row in enumerate(rows[1:], start=2):
        try:
            x = Stationing().parse(row[si])
            v = float(row[vi])
        except (ValueError, IndexError):
            raise failure(path, "file.trace-not-numbers", repr(row), location=f"row {n}") from None
        if not math.isfinite(v) or v <= 0:
            raise failure(path, "file.trace-speed", repr(row[vi]), location=f"row {n}")
        xs.append(x)
        vs.append(v)
    return xs, vs


def entry_estimate(t: Trace) -> float:
    """The operating speed the trace enters at [km/h]: the least-squares straight line through
    its first readings (up to ``ENTRY_READINGS``) against station, taken at its first station,
    so one noisy reading does not set it and a log that starts on a climb (its speeds already
    falling) is not estimated below its first speed; the fit's starting value."""
    xs, vs = t.station_m[:ENTRY_READINGS], t.speed_kmh[:ENTRY_READINGS]
    return float(np.polyfit(xs - xs[0], vs, 1)[1])


def check_trace(t: Trace, start_m: float, end_m: float, max_above_kmh: float) -> None:
    """Refuse what the model cannot match: unsorted stations, stations off the profile, speeds
    above the operating (entry) speed."""
    xs, vs = t.station_m, t.speed_kmh
    step = np.diff(xs)
    sign = 1.0 if step[0] > 0 else -1.0
    bad = np.nonzero(sign * step <= 0)[0]
    if bad.size:
        i = int(bad[0]) + 1
        raise failure(t.path, "file.trace-not-up" if sign > 0 else "file.trace-not-down", xs[i], xs[i - 1],
                      location=f"row {i + 2}")
    off = np.nonzero((xs < start_m - 1e-3) | (xs > end_m + 1e-3))[0]
    if off.size:
        i = int(off[0])
        raise failure(t.path, "file.trace-off", xs[i], start_m, end_m, location=f"row {i + 2}")
    entry = entry_estimate(t)
    above = np.nonzero(vs > entry + max_above_kmh)[0]
    if above.size:
        i = int(above[0])
        raise failure(t.path, "file.trace-above", vs[i], entry, max_above_kmh, location=f"row {i + 2}")


def cut_pieces(pieces: tuple[Piece, ...], a: float, b: float) -> tuple[Piece, ...]:
    """The grade line between stations a < b, as pieces (each cut piece keeps its curve)."""
    out = []
    for pc in pieces:
        lo, hi = max(pc.start_m, a), min(pc.end_m, b)
        if hi - lo > 1e-9:
            out.append(Piece(lo, hi, pc.elevation_at(lo), pc.grade_at(lo), pc.k_per_m))
    return tuple(out)


def simulated(pieces: tuple[Piece, ...], v: Vehicle, entry_kmh: float, t: Trace) -> np.ndarray:
    """The simulated speed [km/h] at the trace's stations, entering at its first station."""
    run = climb.simulate(pieces, v, entry_kmh, t.direction, SETTINGS)
    xs, vs = np.array(run.station_m), np.array(run.speed_kmh)
    if t.direction == "reverse":
        xs, vs = xs[::-1], vs[::-1]
    # a stall ends the run: the speed after it is taken as the last simulated one (near zero)
    return np.interp(t.station_m, xs, vs)


@dataclass(frozen=True)
class Problem:
    """What the fit varies: the base vehicle, the parameter names, the traces and their pieces."""

    base: Vehicle
    names: tuple[str, ...]
    traces: tuple[Trace, ...]
    pieces: tuple[tuple[Piece, ...], ...]
    start: np.ndarray  # starting values: the base's parameters, then each trace's entry speed

    def split(self, p: np.ndarray) -> tuple[Vehicle, np.ndarray]:
        k = len(self.names)
        changes: dict[str, Any] = {n: float(x) for n, x in zip(self.names, p[:k])}
        return replace(self.base, **changes), p[k:]

    def residuals(self, p: np.ndarray, only: int | None = None) -> list[np.ndarray]:
        """Simulated less measured speeds per trace (``only``: that trace, the others empty)."""
        v, entries = self.split(p)
        out = []
        for i, (t, pcs) in enumerate(zip(self.traces, self.pieces)):
            if only is not None and i != only:
                out.append(np.zeros(0))
                continue
            out.append(simulated(pcs, v, float(entries[i]), t) - t.speed_kmh)
        return out


def _jacobian(prob: Problem, p: np.ndarray, rel: float = 1e-3) -> np.ndarray:
    """Central differences, each parameter stepped by ``rel`` of its starting value; an entry
    speed moves only its own trace."""
    k = len(prob.names)
    sizes = [len(t.speed_kmh) for t in prob.traces]
    offsets = np.concatenate([[0], np.cumsum(sizes)])
    J = np.zeros((offsets[-1], len(p)))
    for j in range(len(p)):
        h = rel * abs(prob.start[j])
        up, down = p.copy(), p.copy()
        up[j] += h
        down[j] -= h
        only = None if j < k else j - k
        ru, rd = prob.residuals(up, only), prob.residuals(down, only)
        for i in range(len(prob.traces)):
            if only is None or i == only:
                J[offsets[i]:offsets[i + 1], j] = (ru[i] - rd[i]) / (2 * h)
    return J


def _t_quantile(level: float, dof: int) -> float:
    """Student's t quantile for a two-sided interval: the normal quantile with the Cornish-Fisher
    terms in 1/dof (within 0.3 % of the exact value from 5 degrees of freedom on)."""
    z = NormalDist().inv_cdf(0.5 + level / 2)
    return z + (z ** 3 + z) / (4 * dof) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * dof ** 2)


def _identifiable(prob: Problem, J: np.ndarray) -> None:
    """Refuse a fit whose parameters the traces cannot tell apart (e.g. power_kw with eta: only
    their product enters eq. 1), naming the combination."""
    scaled = J * prob.start
    _, s, vt = np.linalg.svd(scaled, full_matrices=False)
    if s[-1] <= 1e-7 * s[0]:
        k = len(prob.names)
        labels = list(prob.names) + [both("usage.entry-speed-of", t.path) for t in prob.traces]
        combo = [labels[i] for i in np.argsort(-np.abs(vt[-1]))[:3] if abs(vt[-1][i]) > 0.2]
        hint = both("usage.fit-product") if {"power_kw", "eta"} <= set(prob.names[:k]) else ""
        raise usage("usage.fit-apart", joined(combo), hint)


def half_widths(r: np.ndarray, J: np.ndarray, level: float = LEVEL) -> np.ndarray:
    """Half-widths of the linearised confidence intervals: t·σ·√diag((JᵀJ)⁻¹), σ² = RSS/(n − p)."""
    dof = len(r) - J.shape[1]
    cov = float(r @ r) / dof * np.linalg.pinv(J.T @ J)
    return _t_quantile(level, dof) * np.sqrt(np.clip(np.diag(cov), 0.0, None))


@dataclass(frozen=True)
class Calibration:
    vehicle: Vehicle
    fitted: dict[str, float]
    intervals: dict[str, tuple[float, float]]
    rms_kmh: float
    traces: tuple[dict, ...]   # per trace: path, points, direction, entry_speed_kmh, rms_kmh
    iterations: int

    def named(self, name: str) -> Calibration:
        """The same fit, the vehicle renamed (the fitted file's name)."""
        return replace(self, vehicle=replace(self.vehicle, name=name))

    def as_dict(self) -> dict:
        """The interface's ``calibrate --format json`` document."""
        return {"vehicle": self.vehicle.params(), "fitted": dict(self.fitted),
                "intervals": {k: list(v) for k, v in self.intervals.items()},
                "rms_kmh": self.rms_kmh, "traces": [dict(t) for t in self.traces], "iterations": self.iterations}


def fit(base: Vehicle, pieces: tuple[Piece, ...], traces: list[Trace], names: list[str],
        max_above_kmh: float = MAX_ABOVE_KMH) -> Calibration:
    """Fit ``names`` of ``base`` to the traces on the grade line ``pieces``."""
    _check_names(names)
    if not (math.isfinite(max_above_kmh) and max_above_kmh >= 0):  # nan let every speed pass
        raise usage("usage.max-above", repr(max_above_kmh))
    cuts = _trace_pieces(pieces, traces, max_above_kmh)
    n = sum(len(t.speed_kmh) for t in traces)
    k = len(names) + len(traces)
    if n <= k + 1:
        raise usage("usage.too-few-samples", n, k, len(names))
    start = np.array([getattr(base, nm) for nm in names] + [entry_estimate(t) for t in traces])
    prob = Problem(base, tuple(names), tuple(traces), tuple(cuts), start)
    J0 = _jacobian(prob, start)
    _identifiable(prob, J0)
    first = [J0]  # the first iteration's Jacobian, already made for the check above

    def jac(x: np.ndarray, _r: np.ndarray) -> np.ndarray:
        return first.pop() if first else _jacobian(prob, x)

    found = gauss_newton(positive(lambda x: np.concatenate(prob.residuals(x))), jac, start, rtol=1e-7)
    return _calibration(prob, found.p, _jacobian(prob, found.p), found.iterations)


def _check_names(names: list[str]) -> None:
    """``--fit``: distinct parameters, each one of ``FITTABLE``."""
    unknown = [n for n in names if n not in FITTABLE]
    if unknown or not names or len(set(names)) != len(names):
        raise usage("usage.fit-names", ",".join(names), ", ".join(FITTABLE))


def _trace_pieces(pieces: tuple[Piece, ...], traces: list[Trace], max_above_kmh: float) -> list[tuple[Piece, ...]]:
    """Each trace checked (:func:`check_trace`) and the grade line cut to the stretch it covers."""
    start_m, end_m = pieces[0].start_m, pieces[-1].end_m
    cuts = []
    for t in traces:
        check_trace(t, start_m, end_m, max_above_kmh)
        cuts.append(cut_pieces(pieces, float(t.station_m.min()), float(t.station_m.max())))
    return cuts


def _calibration(prob: Problem, p: np.ndarray, J: np.ndarray, iterations: int) -> Calibration:
    """The fit's result at the parameters ``p`` (Jacobian ``J``): the fitted values, their
    intervals and the residuals, in all and per trace."""
    names, traces = prob.names, prob.traces
    res = prob.residuals(p)
    r = np.concatenate(res)
    half = half_widths(r, J)
    vehicle, entries = prob.split(p)
    fitted = {nm: float(p[j]) for j, nm in enumerate(names)}
    intervals = {nm: (float(p[j] - half[j]), float(p[j] + half[j])) for j, nm in enumerate(names)}
    kk = len(names)
    per = tuple({"path": t.path, "points": len(t.speed_kmh), "direction": t.direction,
                 "entry_speed_kmh": float(entries[i]),
                 "entry_interval_kmh": [float(entries[i] - half[kk + i]), float(entries[i] + half[kk + i])],
                 "rms_kmh": float(np.sqrt(np.mean(ri ** 2)))} for i, (t, ri) in enumerate(zip(traces, res)))
    return Calibration(vehicle, fitted, intervals, float(np.sqrt(np.mean(r ** 2))), per, iterations)


def write_vehicle(cal: Calibration, base_sources: dict[str, str], name: str, path: str, road: str,
                  base_zh: dict[str, str] | None = None) -> None:
    """The fitted vehicle as a vehicle file (``config.write_toml``): the fitted parameters'
    sources say how they were fitted, with their intervals; every other parameter of the
    vehicle's own fields (the driver's eye height too) is kept as the base vehicle had it,
    with its source: the required ones always, an optional one where the base file gave it.
    ``base_zh``, the base file's ``[zh]`` table: the kept sources' Chinese kept with them, the
    title's and the fitted ones' written (``aligncheck vehicles --lang zh`` reads them)."""
    from .config import write_toml

    v = cal.vehicle
    traces = ", ".join(t["path"] for t in cal.traces)
    vehicle: dict[str, Any] = {"name": name, "title": f"{v.title or v.name}, calibrated on {road}"}
    base_zh = base_zh or {}
    zh = {"vehicle.title": say("calibrate.title", "zh", base_zh.get("vehicle.title", v.title or v.name), road)}
    sources = {}
    for k in (f.name for f in fields(Vehicle) if f.name not in ("name", "title", "path")):
        if k in cal.fitted:
            lo, hi = cal.intervals[k]
            words = (road, traces, f"{100 * LEVEL:g}", f"{lo:.6g}", f"{hi:.6g}", f"{cal.rms_kmh:.3f}")
            sources[k] = say("calibrate.source", "en", *words)
            zh[f"sources.{k}"] = say("calibrate.source", "zh", *words)
        elif k in _NUMERIC:
            sources[k] = base_sources.get(k, f"from {v.name}")
        elif k in base_sources and getattr(v, k) is not None:  # optional: where the base had it
            sources[k] = base_sources[k]
        else:
            continue
        if k not in cal.fitted and f"sources.{k}" in base_zh:
            zh[f"sources.{k}"] = base_zh[f"sources.{k}"]
        vehicle[k] = getattr(v, k)
    write_toml(path, {"vehicle": vehicle, "sources": sources, "zh": zh})


def shown_decimals(half_width: float) -> int:
    """The decimals a fitted value and its interval are shown with: the half-width's first two
    significant digits (1.36 [1.15, 1.56], not 1.35649 [1.148, 1.56497]; ξ = 8.5e-5 ± 5e-7 to
    8 decimals), 0 to 12; 6 where the interval has no width."""
    if not half_width > 0 or not math.isfinite(half_width):
        return 6
    return min(12, max(0, 1 - math.floor(math.log10(half_width))))


def render_text(cal: Calibration, lang: str = "en") -> list[str]:
    lines = [say("calibrate.head", lang, cal.vehicle.name, cal.iterations, cal.rms_kmh, 100 * LEVEL)]
    for k, val in cal.fitted.items():
        lo, hi = cal.intervals[k]
        d = shown_decimals((hi - lo) / 2)
        lines.append(f"  {k:20s} {val:12.{d}f}   [{lo:.{d}f}, {hi:.{d}f}]")
    for t in cal.traces:
        lines.append(say("calibrate.trace", lang, t["path"], t["points"], say("word.direction." + t["direction"], lang),
                         t["entry_speed_kmh"], t["rms_kmh"]))
    return lines
