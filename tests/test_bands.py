"""Fitted values' bands, the file's own precision and overlapping curves (issue 23, items 1, 2, 4).

Limits are JTG D20-2017's (rulesets/jtg.toml); every expected number is worked out beside it.
"""

import pytest
from hypothesis import given, strategies as st

from alignment_check import rules, ruleset
from alignment_check.geometry import build as build_geometry
from alignment_check.model import PVI, Profile
from alignment_check.rules import Context

JTG = ruleset.load("jtg")


def geo(pvis, kind="pvi", **profile):
    return build_geometry(Profile("t", "A", "FG", tuple(pvis), kind=kind, **profile))


def run(g, speed, codes=None, rs=JTG):
    return rules.run(rs, Context(g, speed, rs.between_rows, rs.beyond_last_row, rs.tolerance), codes)


# --- 4. overlapping curves are judged as drawn -----------------------------------------------

def test_overlapping_pair_is_judged_as_drawn_and_the_overlap_is_the_error():
    # 40 km/h (crest limit 450 m, general 700 m; length limit 35 m, general 90 m). Two crests of
    # 49.86 m over 6 % each (+6 % → 0 → −6 %): R = 49.86 / 0.06 = 831 m as drawn, which passes.
    # Their tangent is 2 m: they take 49.86 m of it, so the grade line shortens each inner side
    # from 24.93 m to 1 m: unsymmetric curves of 25.93 m (a VC-L error below 35 m) whose sharper
    # side has R = l_short·(l1 + l2)/(|Δg|·l_long) = 1 × 25.93 / (0.06 × 24.93) = 17.3 m (a VC-R
    # error) — numbers that appear nowhere in the file.
    g = geo([PVI(0, 100), PVI(300, 118, 24.93, 24.93), PVI(302, 118, 24.93, 24.93), PVI(600, 100.12)])
    assert [round(c.radius_m, 1) for c in g.curves] == [17.3, 17.3]  # what the simulation drives
    assert [round(c.radius_m) for c in g.drawn_curves] == [831, 831]
    fs = run(g, 40, ("VC-OVERLAP", "VC-R", "VC-L"))
    assert [(f.code, f.severity) for f in fs if f.severity == "error"] == [("VC-OVERLAP", "error")]
    assert not [f for f in fs if f.code == "VC-R"]
    # VC-L as drawn: 49.9 m, above the 35 m limit, below the 90 m general value: warnings.
    assert [(f.severity, round(f.value, 2)) for f in fs if f.code == "VC-L"] == [("warning", 49.86)] * 2
    (ov,) = [f for f in fs if f.code == "VC-OVERLAP"]
    assert (round(ov.value, 2), ov.limit) == (49.86, 2)
    shortened = [i for i in g.issues if i.code == "CURVES-SHORTENED"]
    assert len(shortened) == 1 and "K0+300.000, K0+302.000" in shortened[0].message  # said once


def test_curves_that_fit_have_no_shortening_note():
    g = geo([PVI(0, 100), PVI(300, 118, 25, 25), PVI(400, 118, 25, 25), PVI(700, 100)])
    assert g.drawn_curves == g.curves
    assert not [i for i in g.issues if i.code == "CURVES-SHORTENED"]


# --- 1. fitted values' bands from the fit's statistics ------------------------------------------

def _points(pvis, noise_m, seed, step_m=1.0):
    """The grade line of ``pvis`` sampled every ``step_m`` with Gaussian noise (σ ``noise_m``)."""
    import numpy as np

    from alignment_check.fit.curves import grade_line_at

    x = np.arange(pvis[0].station_m, pvis[-1].station_m + 1e-9, step_m)
    z = grade_line_at(geo(pvis).pieces, x) + np.random.default_rng(seed).normal(0, noise_m, len(x))
    return [PVI(float(a), float(b)) for a, b in zip(x, z)]


def _sag(length_m, change=0.01):
    """A sag of ``length_m`` over a grade change ``change`` (−0.5 % → +0.5 %) mid-way on 600 m."""
    return [PVI(0, 100), PVI(300, 98.5, length_m / 2, length_m / 2), PVI(600, 98.5 + 300 * (change - 0.005))]


def test_fitted_bands_cover_the_true_curve_about_95_percent_of_the_time():
    # 200 fits of one 42 m sag (1 % change, R 4200 m) sampled every metre under 2, 3, 4 and 5 mm
    # of noise: the true length and radius lie inside the band of the fitted ones in 90-99 % of
    # the fits (a 95 % band; the old band from the largest deviation, ±2·8e/|Δg| ≈ ±26 m at 5 mm,
    # covered all of them, and made 42 m "at the limit" of 50 m).
    from alignment_check.rules import fitted

    inside_l = inside_r = fits = 0
    for seed in range(200):
        noise = (0.002, 0.003, 0.004, 0.005)[seed % 4]
        g = geo(_points(_sag(42.0), noise, seed), kind="points")
        (c,) = g.curves
        fits += 1
        inside_l += abs(c.length_m - 42.0) <= fitted.curve_length(g, c)
        inside_r += abs(c.radius_m - 4200.0) <= fitted.curve_radius(g, c)
    assert 0.90 <= inside_l / fits <= 0.99 and 0.90 <= inside_r / fits <= 0.99, (inside_l, inside_r)


def _shown(f):
    """(value, limit, band) as the message prints them."""
    p = dict(f.params)
    return float(p["value"]), float(p["limit"]), float(p["uncertainty"])


def test_a_curve_15_percent_short_of_its_limit_under_5_mm_noise_stays_an_error():
    # 60 km/h: the curve length limit is 50 m; 42.5 m is 15 % short. Fitted under 5 mm of noise
    # (±0.95 m of scatter: a band of about ±1.9 m), it is an error in every fit, never "at the
    # limit" (main said "at the limit within the fit's uncertainty (±26.3 m)").
    for seed in range(12):
        g = geo(_points(_sag(42.5), 0.005, seed), kind="points")
        (f,) = run(g, 60, ("VC-L",))
        value, limit, u = _shown(f)
        assert f.severity == "error" and not dict(f.params)["uncertain"], f.message
        assert limit - value > u and "at the limit" not in f.message, f.message


def test_no_message_calls_a_value_at_the_limit_that_its_band_does_not_reach():
    # Curves of 44-50 m (limit 50 m) under 5 mm noise: where a message says "at the limit within
    # the fit's uncertainty (±u)", the value it prints lies within the band it prints of the limit
    # it prints ("length 41.6 m below the limit 50.0 m; at the limit ... (±8.4 m)" never again).
    worded = 0
    for seed, length in enumerate((44.0, 46.0, 48.0, 49.0, 50.0, 48.5, 47.0, 49.5)):
        g = geo(_points(_sag(length), 0.005, seed), kind="points")
        for f in run(g, 60, ("VC-L", "VC-R", "MLS", "LSL", "MIN-LEN", "DRAIN")):
            if "at the limit" in f.message or "at the general value" in f.message:
                value, limit, u = _shown(f)
                assert abs(limit - value) <= u + 1e-9 and "within the fit's uncertainty" in f.message, f.message
                worded += 1
    assert worded  # some of them lie within their band of the limit


# --- 2. the tolerance is the rounding of what the file wrote --------------------------------------

def _read(write, name, text):
    from alignment_check.readers import read

    (p,) = read(write(name, text)).profiles
    return p


def test_6005_percent_written_to_a_tenth_of_a_millimetre_over_500_m_is_an_mls_error(write):
    # JTG 60 km/h: the maximum grade is 6 %. 6.005 % × 500 m = 30.025 m, written to 0.1 mm, the
    # stations to the millimetre: the grade is known to (δz + |g|·δs)/L = (0.0001 + 0.06 × 0.001)
    # / 500 = 3.2e-7 (0.00003 %), far below the 0.005 % it is over: an error (the flat 0.1 % of
    # 6 % = 0.006 % let it pass).
    from conftest import landxml

    p = _read(write, "g.xml", landxml("<PVI>0.000 100.0000</PVI><PVI>500.000 130.0250</PVI>"
                                      "<PVI>1000.000 130.0250</PVI>"))
    assert p.precision.elevation_m == pytest.approx(1e-4) and p.precision.station_m == pytest.approx(1e-3)
    (f,) = run(geo(p.pvis, precision=p.precision), 60, ("MLS",))
    assert f.severity == "error" and "+6.01 % steeper than the maximum 6.00 %" in f.message


def test_a_grade_within_the_files_own_rounding_of_the_limit_is_at_the_limit(write):
    # The same 6.005 % over 100 m, stations written to the whole metre: rounding
    # (0.001 + 0.06 × 1) / 100 = 0.061 %, capped at the flat 0.006 %: 6.005 % is at the limit.
    # With the stations to the millimetre it is known to (0.001 + 0.06 × 0.001) / 100 = 0.001 %.
    p = _read(write, "c.csv", "station,elevation\n0,100.000\n100,106.005\n200,106.005\n")
    assert p.precision.station_m == 1 and p.precision.elevation_m == pytest.approx(1e-3)
    assert run(geo(p.pvis, precision=p.precision), 60, ("MLS",)) == []
    p = _read(write, "d.csv", "station,elevation\n0.000,100.000\n100.000,106.005\n200.000,106.005\n")
    (f,) = run(geo(p.pvis, precision=p.precision), 60, ("MLS",))
    assert f.severity == "error"


def test_the_rounding_bound_of_a_grade_is_never_exceeded_by_rounding():
    # The bound (δz + |g|·δs)/L holds for any rounding of the ends (hand-made: the worst case,
    # each end rounded half a unit the other way, and random ones).
    import numpy as np

    from alignment_check.model import Geometry, GradeSegment, Precision
    from alignment_check.rules import rounding

    rng = np.random.default_rng(5)
    for _ in range(500):
        ds, dz = 10.0 ** -rng.integers(0, 4), 10.0 ** -rng.integers(1, 5)
        s1, s2 = rng.uniform(0, 1000), rng.uniform(1010, 2000)
        z1, g = rng.uniform(0, 100), rng.uniform(-0.1, 0.1)
        z2 = z1 + g * (s2 - s1)
        w = [round(v / d) * d for v, d in ((s1, ds), (s2, ds), (z1, dz), (z2, dz))]
        seg = GradeSegment.between(*w)
        geom = Geometry((), (seg,), (), (), precision=Precision(ds, dz))
        assert abs(seg.grade - g) <= rounding.grade(geom, 0) * (1 + 1e-9) + 1e-15


def test_the_closed_form_jacobian_is_the_grade_lines_own_derivative():
    # The fit's grade line differentiated in closed form (symmetric parabolas) and by forward
    # differences of the grade line geometry.build makes: the same derivatives (to the
    # differences' own error, 1e-5 m steps).
    import numpy as np

    from alignment_check.fit import errors
    from alignment_check.gradeline import clip_sides, curve_sides, grade_segments

    pvis = [PVI(0, 100), PVI(300, 109, 60, 60), PVI(700, 97, 80, 80), PVI(1000, 106)]
    pts = _points(pvis, 0.003, 2)
    g = geo(pts, kind="points")
    pv = list(g.pvis)
    x = np.array([p.station_m for p in pts])
    sides = clip_sides(pv, curve_sides(pv, grade_segments(pv), []))
    centre = errors.centres(pv, sides, x)
    exact = errors.closed_form_jacobian(pv, sides, x, centre)
    differences = errors.difference_jacobian(pv, x, errors.grade_line(pv, x), centre)
    assert len(g.curves) == 2 and np.abs(exact).max() > 0.5
    assert np.abs(exact - differences).max() < 1e-5


def test_overlapping_fitted_curves_still_get_bands():
    # Curves shortened to meet (no closed form): the derivatives by differences, finite bands.
    import numpy as np

    from alignment_check.fit.errors import standard_errors

    pvis = [PVI(0, 100), PVI(300, 118, 24.93, 24.93), PVI(302, 118, 24.93, 24.93), PVI(600, 100.12)]
    x = np.arange(0.0, 600.5, 1.0)
    from alignment_check.fit.curves import grade_line_at

    z = grade_line_at(geo(pvis).pieces, x) + np.random.default_rng(4).normal(0, 0.002, len(x))
    e = standard_errors(pvis, x, z)
    assert all(np.isfinite(v).all() and v[0] > 0 for v in (e.curve_length_m[1], e.curve_length_m[2]))


def test_a_curve_length_written_to_the_millimetre_is_judged_at_its_own_precision(write):
    # JTG 60 km/h: the curve length limit is 50 m (flat slack min(0.5, 0.1 % × 50) = 0.05 m).
    # A ParaCurve written "49.980": known to ±0.0005 m, 0.02 m short: an error (main let it pass).
    # A CircCurve R 4998 m over 1 % written with length 50.000: L = R·|Δg| = 49.98 m is the curve,
    # and the 0.02 m between the written length and R·|Δg| is the file's own (arc or chord, or its
    # rounding): at the limit, only the general value's warning (120 m).
    from conftest import landxml

    curve = '<ParaCurve length="49.980">300.000 98.500</ParaCurve>'
    p = _read(write, "p.xml", landxml(f"<PVI>0.000 100.000</PVI>{curve}<PVI>600.000 100.000</PVI>"))
    assert [f.severity for f in run(geo(p.pvis, precision=p.precision), 60, ("VC-L",))] == ["error"]
    curve = '<CircCurve length="50.000" radius="4998">300.000 98.500</CircCurve>'
    p = _read(write, "c.xml", landxml(f"<PVI>0.000 100.000</PVI>{curve}<PVI>600.000 100.000</PVI>"))
    g = geo(p.pvis, precision=p.precision)
    assert g.curves[0].length_m == pytest.approx(49.98)
    assert [f.severity for f in run(g, 60, ("VC-L",))] == ["warning"]


def test_the_readers_record_the_decimals_a_file_writes(write):
    from alignment_check.model import written_step

    assert [written_step(t) for t in ("12.340", "1200", "1.5e3", "K1+234.5", " -0.25 ")] == \
        pytest.approx([0.001, 1, 100, 0.1, 0.01])
    # 纬地 .zdm: stations and elevations to 0.1 mm, 6.005 % over 500 m (60 km/h: 6 %): an error.
    p = _read(write, "g.zdm", "HINTCAD5.83_ZDM_SHUJU\n3\n0.0000 100.0000 0\n500.0000 130.0250 0\n"
                              "1000.0000 130.0250 0\n")
    assert p.precision.station_m == pytest.approx(1e-4) and p.precision.elevation_m == pytest.approx(1e-4)
    assert [f.severity for f in run(geo(p.pvis, precision=p.precision), 60, ("MLS",))] == ["error"]
    # Feet: the decimals are the file's unit's (0.01 ft = 0.003048 m).
    feet = "<PVI>0.00 100.00</PVI><PVI>500.00 130.00</PVI><PVI>1000.00 130.00</PVI>"
    p = _read(write, "f.xml", landxml_feet(feet))
    assert p.precision.station_m == pytest.approx(0.003048)


def landxml_feet(pvis):
    from conftest import landxml

    return landxml(pvis, units='<Units><Imperial linearUnit="foot"/></Units>')


@given(st.floats(min_value=1e-9, max_value=1e4), st.integers(min_value=0, max_value=3))
def test_a_printed_band_is_written_out_and_never_narrower_than_the_band(u, decimals):
    """A fitted value's ± as printed: plain decimals (a trial found '±8e-06 %' in a DXF
    message), never below the band it states (rounded up), one significant digit where the
    band is finer than the rule's decimals."""
    from alignment_check.rules.engine import _band

    text = _band(u, decimals)
    assert "e" not in text and float(text) >= u * (1 - 1e-9)
    if u < 10.0 ** -decimals:
        assert len(text.replace("0", "").replace(".", "")) == 1
        assert float(text) <= 10 * u


def test_curve_bounds_are_the_per_curve_functions_values():
    """``rounding.curve_bounds`` (each segment's grade rounding and each curve's PVI found once)
    gives what the per-curve functions give, for files with their decimals and a fitted DXF."""
    from pathlib import Path

    from alignment_check import readers
    from alignment_check.rules import fitted, rounding

    samples = Path(__file__).resolve().parents[1] / "samples"
    checked = 0
    for path in sorted(samples.iterdir()):
        for prof in readers.read(str(path)).profiles:
            g = build_geometry(prof)
            bounds = rounding.curve_bounds(g)
            for c in g.drawn_curves or g.curves:
                lr = rounding.curve_length(g, c)
                assert bounds[id(c)] == (fitted.curve_radius(g, c), rounding.curve_radius(g, c, lr),
                                         fitted.curve_length(g, c), lr)
                assert rounding.curve_radius(g, c) == bounds[id(c)][1]
                checked += any(v is not None for v in bounds[id(c)])
    assert checked > 20  # roundings and bands there to compare, not only None


_CELL = st.one_of(
    st.floats(allow_nan=False, allow_infinity=False).map(repr),         # 1e-05, 123.25, 1.5e+16
    st.decimals(min_value=-10**12, max_value=10**12, allow_nan=False, allow_infinity=False).map(str),  # 0.0010, 1E+3
    st.from_regex(r"\A\s*-?K?\d{1,3}(\+\d{3})?(\.\d{0,6})?\s*\Z"),  # stations, "12.", " 7 "
    st.sampled_from(["", " ", "1e", "2E-3", "1.5e3", "x", "."]))


@given(st.lists(_CELL, max_size=12))
def test_finest_step_is_the_least_written_step(texts):
    """``units.finest_step`` (the most decimals, no call a cell) is the least ``written_step``
    of the cells that are not blank, the same float, or None where every cell is blank."""
    from alignment_check.model import written_step
    from alignment_check.readers.units import finest_step

    steps = [written_step(t) for t in texts if t.strip()]
    assert finest_step(texts) == (min(steps) if steps else None)
