"""``aligncheck calibrate``: known parameters recovered from noisy synthetic traces.

The traces are made here independently of the simulator under test: scipy's solve_ivp on the
driver of eqs. (1)-(7) (``climb.speed_slope``: full power below the operating speed, held at it
where the power allows), piece by piece along a road with vertical curves, plus Gaussian noise
of a known size from a seeded generator. The fit must find the true values inside its 95 %
intervals, intervals of a sensible width, and an rms near the noise.
"""

import dataclasses
from dataclasses import replace

import numpy as np
import pytest
import tomllib
from scipy.integrate import solve_ivp

from alignment_check.config import vehicle as vehicles
from alignment_check import calibrate, climb
from alignment_check.geometry import build as build_geometry
from alignment_check.errors import InputError, UsageError
from alignment_check.model import PVI, Profile

BUS = vehicles.load("jinlong-xmq6801g")
# level 300 m, 9 % × 600 m, 2 % × 300 m, 11 % × 400 m, level 200 m; curves of 80-120 m at every PVI
ROAD = Profile("t", "A", "FG", (PVI(0, 1000), PVI(300, 1000, 40, 40), PVI(900, 1054, 60, 60),
                                PVI(1200, 1060, 50, 50), PVI(1600, 1104, 50, 50), PVI(1800, 1104)))
GEO = build_geometry(ROAD)
NOISE_KMH = 0.3


def reference_run(v, entry_kmh, stations, direction="forward"):
    """The driver of eqs. (1)-(7) integrated by scipy along the pieces: speeds at ``stations``."""
    sign = 1.0 if direction == "forward" else -1.0
    lo, hi = min(stations), max(stations)
    pieces = [pc for pc in GEO.pieces if pc.end_m > lo and pc.start_m < hi]
    pieces = pieces if sign > 0 else pieces[::-1]
    V, out = entry_kmh, {}
    for pc in pieces:
        a, b = max(pc.start_m, lo), min(pc.end_m, hi)
        x0, x1 = (a, b) if sign > 0 else (b, a)

        def rhs(s, y, pc=pc, x0=x0):
            x = x0 + sign * s
            return [climb.speed_slope(min(max(y[0], 1e-3), entry_kmh), sign * pc.grade_at(x), pc.elevation_at(x),
                                      v, entry_kmh)]

        sol = solve_ivp(rhs, (0.0, b - a), [V], rtol=1e-9, atol=1e-9, max_step=1.0, dense_output=True)
        for x in stations:
            if a - 1e-9 <= x <= b + 1e-9:
                out[x] = min(float(sol.sol(abs(x - x0))[0]), entry_kmh)
        V = min(float(sol.y[0][-1]), entry_kmh)
    return np.array([out[x] for x in stations])


def synthetic(truth, entry_kmh, stations, seed, direction="forward", name=None):
    rng = np.random.default_rng(seed)
    xs = np.asarray(stations, dtype=float)
    vs = reference_run(truth, entry_kmh, list(xs), direction) + rng.normal(0.0, NOISE_KMH, xs.size)
    return calibrate.Trace(name or f"trace-{seed}", xs, vs)


@pytest.fixture(scope="module")
def truth_and_traces():
    truth = replace(BUS, power_kw=81.0, mass_factor=1.08)
    forward = np.arange(0.0, 1800.1, 3.0)
    traces = [synthetic(truth, 40.0, forward, 1), synthetic(truth, 30.0, forward, 2),
              synthetic(truth, 50.0, np.arange(200.0, 1500.1, 3.0), 3),
              synthetic(truth, 40.0, np.arange(1800.0, -0.1, -3.0), 4, "reverse")]
    return truth, traces


def test_recovers_power_and_mass_factor_within_their_intervals(truth_and_traces):
    truth, traces = truth_and_traces
    cal = calibrate.fit(BUS, GEO.pieces, traces, ["power_kw", "mass_factor"])
    for name in ("power_kw", "mass_factor"):
        lo, hi = cal.intervals[name]
        assert lo < getattr(truth, name) < hi, (name, cal.fitted[name], lo, hi)
        assert hi - lo < 0.02 * getattr(truth, name)  # narrow: 2400 samples of 0.3 km/h noise
    assert cal.rms_kmh == pytest.approx(NOISE_KMH, rel=0.1)
    assert [t["direction"] for t in cal.traces] == ["forward", "forward", "forward", "reverse"]
    for t, entry in zip(cal.traces, (40.0, 30.0, 50.0, 40.0)):  # entry speeds from the traces, fitted
        assert t["entry_interval_kmh"][0] < entry < t["entry_interval_kmh"][1]
    assert cal.vehicle.power_kw == cal.fitted["power_kw"] and cal.vehicle.eta == BUS.eta


def test_recovers_the_drag_from_a_fast_trace():
    """Another parameter: C_d, from runs at 50 and 60 km/h (air resistance matters there)."""
    truth = replace(BUS, cd=0.75)
    xs = np.arange(0.0, 1800.1, 4.0)
    traces = [synthetic(truth, 60.0, xs, 11), synthetic(truth, 50.0, xs, 12)]
    cal = calibrate.fit(BUS, GEO.pieces, traces, ["cd"])
    lo, hi = cal.intervals["cd"]
    assert lo < 0.75 < hi and hi - lo < 0.1


def test_power_and_efficiency_cannot_be_told_apart(truth_and_traces):
    _, traces = truth_and_traces
    with pytest.raises(UsageError, match="cannot tell .*apart.*product"):
        calibrate.fit(BUS, GEO.pieces, traces[:1], ["power_kw", "eta"])


def test_unknown_parameter_is_refused(truth_and_traces):
    _, traces = truth_and_traces
    with pytest.raises(UsageError, match="gravity_m_s2"):
        calibrate.fit(BUS, GEO.pieces, traces[:1], ["gravity_m_s2"])


def _trace_file(tmp_path, rows, name="log.csv", header="station,speed"):
    p = tmp_path / name
    p.write_text(header + "\n" + "\n".join(f"{x},{v}" for x, v in rows) + "\n", encoding="utf-8")
    return str(p)


def test_bad_traces_are_clear_input_errors(tmp_path):
    pieces = GEO.pieces
    unsorted = calibrate.read_trace(_trace_file(tmp_path, [(0, 40), (10, 40), (5, 39), (20, 38)]))
    with pytest.raises(InputError, match=r"row 4.*station 5 m does not go on up from 10 m"):
        calibrate.fit(BUS, pieces, [unsorted], ["power_kw"])
    off = calibrate.read_trace(_trace_file(tmp_path, [(1700, 40), (1800, 40), (1900, 40), (2000, 40)]))
    with pytest.raises(InputError, match=r"row 4.*station 1900 m is off the profile \(0-1800 m\)"):
        calibrate.fit(BUS, pieces, [off], ["power_kw"])
    # the entry speed: the median of the first readings (40); 43 is 3 km/h above it, past the 2 allowed
    fast = calibrate.read_trace(_trace_file(tmp_path, [(0, 40), (10, 40.5), (20, 40), (30, 39.5), (40, 43), (50, 40)]))
    with pytest.raises(InputError, match=r"row 6.*speed 43 km/h is above the operating \(entry\) speed 40 km/h"):
        calibrate.fit(BUS, pieces, [fast], ["power_kw"])
    with pytest.raises(InputError, match=r"row 3.*must be numbers"):
        calibrate.read_trace(_trace_file(tmp_path, [(0, 40), ("x", 40), (20, 40)]))
    with pytest.raises(InputError, match=r"row 1.*'station' \(m\) and a 'speed' \(km/h\) column"):
        calibrate.read_trace(_trace_file(tmp_path, [(0, 40), (10, 40), (20, 40)], header="a,b"))


def test_command_writes_a_vehicle_file_usable_with_vehicle(run, tmp_path, truth_and_traces):
    """The CLI end to end: a road file, two trace files, the JSON document, the vehicle file read
    back by the vehicle loader and simulated with."""
    truth, traces = truth_and_traces
    road = tmp_path / "road.csv"
    road.write_text("station,elevation,curve length\n" + "\n".join(
        f"{p.station_m},{p.elevation_m},{p.curve_length_m}" for p in ROAD.pvis) + "\n", encoding="utf-8")
    paths = []
    for t in traces[:2]:
        paths.append(_trace_file(tmp_path, [(f"{x:.1f}", f"{v:.2f}") for x, v in zip(t.station_m, t.speed_kmh)],
                                 f"{t.path}.csv"))
    out = tmp_path / "fitted.toml"
    code, text, err = run("calibrate", "--vehicle", "jinlong-xmq6801g", "--profile", road, "--trace", paths[0],
                          "--trace", paths[1], "--fit", "power_kw", "--out", out, "--format", "json")
    assert code == 0, err
    import json
    doc = json.loads(text)
    assert set(doc) >= {"vehicle", "fitted", "intervals", "rms_kmh", "traces"}
    lo, hi = doc["intervals"]["power_kw"]
    assert lo < doc["fitted"]["power_kw"] < hi
    assert abs(doc["fitted"]["power_kw"] - 81.0) < 2.0  # mass_factor held at 1.0 against a true 1.08
    assert [t["points"] for t in doc["traces"]] == [len(traces[0].speed_kmh), len(traces[1].speed_kmh)]
    fitted = vehicles.load(str(out))
    assert fitted.name == "jinlong-xmq6801g-calibrated" and fitted.power_kw == doc["fitted"]["power_kw"]
    assert doc["vehicle"]["power_kw"] == fitted.power_kw and doc["vehicle"]["name"] == fitted.name
    data = tomllib.loads(out.read_text(encoding="utf-8"))
    assert "least squares" in data["sources"]["power_kw"] and data["sources"]["eta"] == vehicles.sources(
        "jinlong-xmq6801g")["eta"]
    # Every parameter the fit did not touch is the base vehicle's, with its source: the driver's
    # eye height was dropped (#23, trial 11), and the sight rules then fell back to 1.2 m.
    base, base_sources = vehicles.load("jinlong-xmq6801g"), vehicles.sources("jinlong-xmq6801g")
    for f in dataclasses.fields(base):
        if f.name not in ("name", "title", "path", "power_kw"):
            assert getattr(fitted, f.name) == getattr(base, f.name), f.name
    assert fitted.driver_eye_height_m == 1.8
    assert {k: v for k, v in data["sources"].items() if k != "power_kw"} == {
        k: v for k, v in base_sources.items() if k != "power_kw"}
    code, text, _ = run("simulate", road, "--vehicle", out, "--speed", "40")
    # simulate exits 1 exactly when the vehicle falls below the MVL (an MVL error)
    assert code == (1 if " MVL error" in text else 0) and "jinlong-xmq6801g-calibrated" in text


def test_command_bad_trace_exits_2_naming_the_file(run, tmp_path):
    road = tmp_path / "road.csv"
    road.write_text("station,elevation\n0,100\n500,140\n", encoding="utf-8")
    bad = _trace_file(tmp_path, [(0, 40), (600, 40), (700, 40)])
    code, _, err = run("calibrate", "--vehicle", "jinlong-xmq6801g", "--profile", road, "--trace", bad,
                       "--fit", "power_kw")
    assert code == 2 and "log.csv" in err and "row 3" in err and "off the profile" in err


def test_table3_bus_file_states_its_residuals_truly():
    """vehicles/jinlong-xmq6801g-table3.toml (scripts/table3.py) lists a residual per Table 3 cell in
    its header; recomputed here from eqs. (1)-(7) written out (brentq for the steady speed at sea
    level, solve_ivp for the loss after the cell's length)."""
    import re

    from scipy.optimize import brentq

    path = vehicles.available()["jinlong-xmq6801g-table3"]
    v = vehicles.load(str(path))
    g = v.gravity_m_s2

    def excess_n(V, i, h=0.0):  # F − R [N] at V [km/h] on grade i at elevation h [m]
        f = min(3600 * v.power_kw * v.eta / V, g * v.drive_axle_mass_kg * v.mu)
        ch = 1 - v.xi * h
        return f - (v.cd * ch * v.frontal_area_m2 * V * V / v.air_divisor
                    + g * v.cr * (v.c1 + v.c2 * V) * v.mass_kg / 1000 + g * v.mass_kg * i)

    cells = re.findall(r"#   (MLS|LSL) (\d+) km/h ([\d.]+) % ([\d.]+) -> ([+-][\d.]+)", path.read_text(encoding="utf-8"))
    assert len(cells) == 17
    for kind, speed, grade, value, stated in cells:
        V, i = float(speed), float(grade) / 100
        if kind == "MLS":
            got = brentq(lambda x: excess_n(x, i), 1.0, 200.0) - V / 2
        else:
            # the script's climbs start at elevation 0 and rise: C_h = 1 − ξ·i·s along them
            sol = solve_ivp(lambda s, y: [3.6 ** 2 * excess_n(y[0], i, i * s) / (v.mass_factor * v.mass_kg) / y[0]],
                            (0.0, float(value)), [V], rtol=1e-10, atol=1e-10)
            got = V - sol.y[0][-1] - 10.0
        assert got == pytest.approx(float(stated), abs=0.006), (kind, speed, grade)


def test_a_log_that_starts_on_a_climb_enters_at_its_own_first_speed():
    """Issue 23 item 17: a planted bus's log starting 30 m into the 9 % climb at 50 km/h, the
    speed already falling by 0.2 km/h a reading. The median of its first readings (47.9 km/h)
    lay 2 km/h below its first ones and the log was refused as 'above the entry speed'; the
    entry speed is the log's own first speed, fitted: the planted power and 50 km/h are both
    inside their intervals."""
    truth = replace(BUS, power_kw=81.0)
    trace = synthetic(truth, 50.0, np.arange(330.0, 900.1, 3.0), 7)
    assert trace.speed_kmh[10] < trace.speed_kmh[0] - 3.0  # the first readings do fall
    assert calibrate.entry_estimate(trace) == pytest.approx(50.0, abs=0.5)
    cal = calibrate.fit(BUS, GEO.pieces, [trace], ["power_kw"])
    lo, hi = cal.intervals["power_kw"]
    assert lo < 81.0 < hi and hi - lo < 1.0
    lo, hi = cal.traces[0]["entry_interval_kmh"]
    assert lo < 50.0 < hi


def test_max_above_must_be_finite(run, tmp_path, truth_and_traces):
    """Issue 23 item 18: `--max-above nan` was accepted, and every speed then passed the check
    against the entry speed (a comparison with nan is false)."""
    road = tmp_path / "road.csv"
    road.write_text("station,elevation\n0,100\n500,140\n", encoding="utf-8")
    log = _trace_file(tmp_path, [(0, 40), (100, 39), (200, 38)])
    for bad in ("nan", "inf", "-1"):
        code, _, err = run("calibrate", "--vehicle", "jinlong-xmq6801g", "--profile", road, "--trace", log,
                           "--fit", "power_kw", "--max-above", bad)
        assert code == 2 and "--max-above" in err and "finite" in err, (bad, err)
    _, traces = truth_and_traces
    with pytest.raises(UsageError, match="--max-above must be a finite number"):
        calibrate.fit(BUS, GEO.pieces, traces[:1], ["power_kw"], max_above_kmh=float("nan"))


@pytest.mark.parametrize("half,decimals", [(0.208, 2), (0.3, 2), (2.5, 1), (12.0, 0), (0.00049, 5),
                                           (5e-7, 8), (1e-14, 12), (0.0, 6), (float("nan"), 6)])
def test_a_fitted_value_and_its_interval_share_their_decimals(half, decimals):
    """The text's fitted parameters: value and interval to the half-width's two significant
    digits (the second trial read '1.35649 [1.148, 1.56497]')."""
    assert calibrate.shown_decimals(half) == decimals
