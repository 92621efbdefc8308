"""Overlapping vertical curves are shown as drawn wherever a reviewer reads a curve (issue #23,
"second look", item A): the JSON ``curves``, the 纵坡竖曲线表 and the COMBO rules, as VC-R and
VC-L judge them; the grade line's shortened curves only marked as such.

Hand-made road at 40 km/h (JTG): the plan of ``test_plan`` (arc R 300 m left 200–500, arc R 300 m
right 500–800); the profile +1 % from 0 (z 100) to a crest PVI 300 (z 103, L 40), 0 % to a sag PVI
310 (z 103, L 40), +1 % to a crest PVI 700 (z 106.9, L 40), −1 % to 1000 (z 103.9).

As drawn: the crest 280–320 and the sag 290–330, R = 40/0.01 = 4000 m each; the crest at 700,
680–720, R = 40/0.02 = 2000 m. The two at 300 and 310 take 20 + 20 m of their 10 m tangent, so
the grade line shortens each inner side to 5 m: curves of 25 m, unsymmetric, whose sharper side
has R = l_short·(l1 + l2)/(|Δg|·l_long) = 5 × 25/(0.01 × 20) = 625 m.

COMBO-RATIO-LOW (vertical/horizontal at least 10): as drawn 4000/300 = 13.3 passes (the shortened
625/300 = 2.08 would not); 2000/300 = 6.67 at 700 does not.
"""

from __future__ import annotations

import pytest
from test_plan import HAND_PLAN, _landxml

import alignment_check
from alignment_check.writers.xlsx.grades import grade_rows

PVIS = ('<PVI>0 100</PVI><ParaCurve length="40">300 103</ParaCurve>'
        '<ParaCurve length="40">310 103</ParaCurve><ParaCurve length="40">700 106.9</ParaCurve>'
        '<PVI>1000 103.9</PVI>')


@pytest.fixture
def report(write):
    path = write("o.xml", _landxml(HAND_PLAN, PVIS))
    return alignment_check.check(path, ruleset="jtg", design_speed_kmh=40)


def _profile(report):
    (f,) = report.to_dict()["files"]
    (p,) = f["profiles"]
    return p


def test_json_curves_are_as_drawn_and_the_shortened_length_marked(report):
    curves = _profile(report)["curves"]
    got = [(c["pvi_m"], c["start_m"], c["end_m"], c["length_m"], c["radius_m"]) for c in curves]
    assert got == [(300, 280, 320, 40, 4000), (310, 290, 330, 40, 4000), (700, 680, 720, 40, 2000)]
    # only where the grade line shortens a curve, the length it has there: 20 + 5 m
    assert [c.get("shortened_length_m") for c in curves] == [25, 25, None]
    assert "shortened_length_m" not in curves[2]


def test_combo_ratio_reads_the_drawn_radius(report):
    findings = _profile(report)["findings"]
    ratio = [(f["code"], f["start_m"], round(f["value"], 2))
             for f in findings if f["code"].startswith("COMBO-RATIO")]
    assert ratio == [("COMBO-RATIO-LOW", 680, 6.67)]  # not 625/300 = 2.08 at 300 and 310
    vc_r = [f for f in findings if f["code"] == "VC-R"]
    assert not vc_r  # as drawn, 4000 m and 2000 m, above the 700 m general value
    (overlap,) = [f for f in findings if f["code"] == "VC-OVERLAP"]
    assert (overlap["value"], overlap["limit"]) == (40, 10)


@pytest.mark.parametrize("lang, words", [("en", "the grade line shortens it to 25.000 m"),
                                         ("zh", "设计线将其缩短为 25.000 m")])
def test_grades_sheet_shows_the_drawn_curve_and_marks_the_shortened(report, lang, words):
    (fr, pr), = report.records.profiles
    rows = {r[1]: r for r in grade_rows(pr, lang)[0]}
    # R, T, E (T²/2R), curve start and end: the drawn 40 m curves
    assert rows["K0+300.000"][8:13] == [4000, 20, 0.05, "K0+280.000", "K0+320.000"]
    assert rows["K0+310.000"][8:13] == [4000, 20, 0.05, "K0+290.000", "K0+330.000"]
    assert rows["K0+700.000"][8:13] == [2000, 20, 0.1, "K0+680.000", "K0+720.000"]
    assert words in rows["K0+300.000"][-1] and words in rows["K0+310.000"][-1]
    assert "VC-OVERLAP" in rows["K0+300.000"][-1]  # the findings first, then the note
    assert rows["K0+300.000"][-1].index("VC-OVERLAP") < rows["K0+300.000"][-1].index(words)
    assert "25.000" not in rows["K0+700.000"][-1]


def test_curves_frame_has_the_shortened_length_where_one_is(report):
    pytest.importorskip("pandas")
    frame = report.curves_frame()
    assert frame["length_m"].tolist() == [40, 40, 40]
    got = frame["shortened_length_m"].tolist()
    assert got[:2] == [25, 25] and got[2] != got[2]  # NaN: the curve at 700 fits its tangents
