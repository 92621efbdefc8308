"""MLS, LSL and MIN-LEN on tiny profiles; limits from the rulesets, expected values by hand."""

import pytest
from hypothesis import given
from hypothesis import strategies as st

from alignment_check import ruleset, segments
from alignment_check.model import PVI, Profile
from alignment_check.pipeline import run_rules
from alignment_check.rules import Context
from alignment_check.rules._tables import grade_limit

JTG = ruleset.load("jtg")
SCENIC = ruleset.load("scenic")


def ctx(pvis, speed, rs, **opts):
    g = segments.build(Profile("t", "A", "FG", tuple(PVI(s, z) for s, z in pvis)))
    return Context(g, speed, rs.between_rows, rs.grade_resolution, (), opts)


def codes(findings):
    return [(f.code, round(f.start_m), round(f.end_m)) for f in findings]


def test_mls_magnitude_both_ways_and_exact_limit_passes():
    # 6 % up exactly at the 60 km/h maximum passes; 6.5 % down fails (traffic runs both ways).
    c = ctx([(0, 0), (300, 18), (600, -1.5), (1000, -1.5)], 60, JTG)
    f = run_rules(c, JTG, ("MLS",))
    assert codes(f) == [("MLS", 300, 600)]
    assert f[0].value == pytest.approx(6.5) and f[0].limit == 6


def test_lsl_next_steeper_and_linear():
    rows = JTG.rules["LSL"].params["max_length_m"]["40"]
    assert grade_limit(rows, 6.3, "next-steeper", 0.001)[0] == 500
    assert grade_limit(rows, 6.5, "linear", 0.001)[0] == pytest.approx(600)
    assert grade_limit(rows, 3.5, "next-steeper", 0.001)[0] is None  # below the 4 % row
    assert grade_limit(rows, 7.0000001, "next-steeper", 0.001)[0] == 500
    assert grade_limit(rows, 8.5, "next-steeper", 0.001)[0] == 300  # past the last row


def _limit_by_scan(rows, g, policy, res):
    """grade_limit as the table is read by eye: row by row, steepest last."""
    pairs = sorted((float(k), float(v)) for k, v in rows.items())
    g = abs(g)
    if g < pairs[0][0] - res:
        return None
    for gr, v in pairs:
        if abs(g - gr) <= res:
            return v
    if g > pairs[-1][0]:
        return pairs[-1][1]
    for (g0, v0), (g1, v1) in zip(pairs, pairs[1:]):
        if g0 < g < g1:
            return v0 + (v1 - v0) * (g - g0) / (g1 - g0) if policy == "linear" else v1


@given(st.floats(-12, 12), st.sampled_from(["next-steeper", "linear"]), st.sampled_from(["20", "40", "60", "80"]))
def test_grade_limit_reads_the_table_as_a_scan_does(g, policy, speed):
    rows = JTG.rules["LSL"].params["max_length_m"][speed]
    assert grade_limit(rows, g, policy, 0.001)[0] == _limit_by_scan(rows, g, policy, 0.001)
    for row in rows:  # at a row, within the resolution either side
        for x in (float(row) - 0.001, float(row), float(row) + 0.00099):
            assert grade_limit(rows, x, policy, 0.001)[0] == _limit_by_scan(rows, x, policy, 0.001)


def test_lsl_jtg_40():
    # 5 % × 950 m > 900 m fails; 5 % × 900 m passes (exactly at the limit); 3 % × 2000 m: no limit at 40.
    c = ctx([(0, 0), (950, 47.5), (1250, 47.5), (2150, 2.5), (2500, 2.5), (4500, 62.5)], 40, JTG)
    assert codes(run_rules(c, JTG, ("LSL",))) == [("LSL", 0, 950)]


def test_lsl_scenic_below_first_row_has_no_limit():
    # scenic 60 km/h: 4.9 % × 3000 m has no limit (first row 5 %); 5 % × 960 m > 955 m fails.
    c = ctx([(0, 0), (3000, 147), (3300, 147), (4260, 195)], 60, SCENIC)
    assert codes(run_rules(c, SCENIC, ("LSL",))) == [("LSL", 3300, 4260)]


def test_min_len_interior_only():
    c = ctx([(0, 0), (50, 1), (150, 4), (400, 9), (450, 10)], 40, JTG)
    assert codes(run_rules(c, JTG, ("MIN-LEN",))) == [("MIN-LEN", 50, 150)]  # 100 m < 120 m


def test_altitude_reduction_makes_high_grades_fail():
    # 40 km/h, 6.5 %: passes at 1000 m (max 7 %); at 3500 m the max is 7 − 1 = 6 %: fails.
    low = ctx([(0, 1000), (200, 1013)], 40, JTG)
    high = ctx([(0, 3500), (200, 3513)], 40, JTG)
    assert run_rules(low, JTG, ("MLS",)) == []
    (f,) = run_rules(high, JTG, ("MLS",))
    assert f.limit == 6 and "altitude" in f.message
    # Above 5000 m at 60 km/h: 6 − 3 = 3 %, but not below 4 %.
    top = ctx([(0, 5100), (200, 5109)], 60, JTG)
    (f,) = run_rules(top, JTG, ("MLS",))
    assert f.limit == 4


def test_reconstruction_allowance():
    c = ctx([(0, 0), (200, 15)], 40, JTG)  # 7.5 %
    assert len(run_rules(c, JTG, ("MLS",))) == 1
    c2 = ctx([(0, 0), (200, 15)], 40, JTG, reconstruction=True)
    assert run_rules(c2, JTG, ("MLS",)) == []
