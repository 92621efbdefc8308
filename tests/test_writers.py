"""Writers: the JSON encoder's sample runs and the workbook's bulk-row serialiser."""

import io
import json
import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from alignment_check.writers import _sheetxml
from alignment_check.numbers import rounded as _rounded, rounded_parts
from alignment_check.writers.json import encode


def test_rounded_numbers_print_as_round_gives():
    values = (1.23456, -0.00001, 40.0, 12345.6785, 0.0005, 7.9999999) * 20  # long: the numpy way
    got = json.loads(encode({"v": _rounded(values, 3)}))["v"]
    assert got == [round(x, 3) for x in values]  # the same numbers round() gives
    assert json.loads(encode(rounded_parts([[1.26, 2.0], [0.04, -3.15]], 1))) == [[1.3, 2.0], [0.0, -3.1]]  # -3.15 is -3.1499…
    assert json.loads(encode(_rounded((), 3))) == []
    assert encode(_rounded((600.0, 0.1 + 0.2), 3)) == b"[600.0,0.3]"  # shortest form, no float noise


@given(st.lists(st.floats(-1e7, 1e7) | st.integers(-10**7, 10**7).map(lambda n: n / 2000), max_size=200),
       st.sampled_from([0, 1, 3, 4]), st.booleans())
def test_rounded_agrees_with_round(values, decimals, numpy_loaded):
    """Either way (numpy loaded or not), also at the halves (n/2000: x.xxx5 to 3 decimals),
    where scaling alone would differ."""
    import types

    from alignment_check import numbers

    real = numbers.sys
    if not numpy_loaded:
        numbers.sys = types.SimpleNamespace(modules={})  # as if numpy were never imported
    try:
        got = _rounded(values, decimals)
        assert got == [round(x, decimals) for x in values]
        assert all(type(x) is float and math.copysign(1.0, x) > 0 for x in got if x == 0)  # no -0.0
    finally:
        numbers.sys = real


def test_non_finite_numbers_are_null():
    assert json.loads(encode({"v": _rounded((1.0, math.nan, math.inf) * 30, 3)}))["v"] == [1.0, None, None] * 30
    assert json.loads(encode({"v": _rounded((1.0, math.nan, math.inf, -math.inf), 3)}))["v"] == [1.0, None, None, None]
    assert encode(_rounded((-0.0001, -0.0), 3)) == b"[0.0,0.0]"


def test_rows_xml_cells():
    xml = _sheetxml.rows_xml([["a & <b>", 3, 2.5, True, None, " x "], ["=SUM(A1)", -1e-07]], 2, [None, 7])
    assert '<row r="2">' in xml and '<row r="3">' in xml
    assert '<c r="A2" t="inlineStr"><is><t>a &amp; &lt;b&gt;</t></is></c>' in xml
    assert '<c r="B2" s="7"><v>3</v></c>' in xml and '<c r="C2"><v>2.5</v></c>' in xml
    assert '<c r="D2" t="b"><v>1</v></c>' in xml and 'r="E2"' not in xml  # None: no cell
    assert '<t xml:space="preserve"> x </t>' in xml
    assert '<c r="A3" t="inlineStr"><is><t>=SUM(A1)</t></is></c>' in xml  # text, never a formula
    assert "<v>-1e-07</v>" in xml


def test_rows_xml_drops_what_xml_cannot_carry():
    xml = _sheetxml.rows_xml([["bad\x01name\x0b", math.nan, math.inf]], 1)
    assert "bad\ufffdname\ufffd" in xml and "nan" not in xml.lower() and "inf" not in xml.lower()
    assert _sheetxml.column_letters(28)[-3:] == ["Z", "AA", "AB"]


def test_splice_into_an_openpyxl_workbook(tmp_path):
    from openpyxl import Workbook, load_workbook
    from openpyxl.cell import WriteOnlyCell

    wb = Workbook(write_only=True)
    ws = wb.create_sheet("Data 1")
    ws.append(["head", "num"])
    c = WriteOnlyCell(ws, 0)
    c.number_format = "0.000"
    style = c.style_id
    wb.create_sheet("Empty").append(["only the header"])
    buf = io.BytesIO()
    wb.save(buf)
    rows = [["x\x02", 1.5], ["y", 2]]
    out = tmp_path / "w.xlsx"
    _sheetxml.splice(buf.getvalue(), {"Data 1": _sheetxml.rows_xml(rows, 2, [None, style])}, str(out))
    back = load_workbook(out)
    got = [[c.value for c in r] for r in back["Data 1"].iter_rows()]
    assert got == [["head", "num"], ["x\ufffd", 1.5], ["y", 2]]
    assert back["Data 1"]["B2"].number_format == "0.000"
    assert [[c.value for c in r] for r in back["Empty"].iter_rows()] == [["only the header"]]
    ro = load_workbook(out, read_only=True)  # the streaming reader sees the same rows
    assert [list(r) for r in ro["Data 1"].iter_rows(values_only=True)] == got


@pytest.mark.parametrize("n", [1, 26, 27, 52, 53, 702, 703])
def test_column_letters_match_openpyxl(n):
    from openpyxl.utils import get_column_letter

    assert _sheetxml.column_letters(n)[-1] == get_column_letter(n)


def test_findings_with_and_without_direction_keep_their_order():
    from alignment_check.model import Finding
    from alignment_check.report import ProfileReport
    from alignment_check.writers.json import profile_dict
    fs = (Finding("LSL", "error", 0.0, 100.0, 700.0, 600.0, "m", "JTG 8.3.2", 'a "quoted" message'),
          Finding("IVL", "warning", 50.0, 120.0, 11.0, 10.0, "km/h", "paper", "m2", "reverse"),
          Finding("MLS", "error", 200.0, 300.0, 9.0, 8.0, "%", "JTG 8.3.1", "m3"))
    got = json.loads(encode(profile_dict(ProfileReport("A", "FG", 40.0, "option", (), None, fs))))["findings"]
    assert got[0]["value"] == 700.0 and got[1]["limit"] == 10.0 and got[2]["end_m"] == 300.0
    assert [f["code"] for f in got] == ["LSL", "IVL", "MLS"]
    assert "direction" not in got[0] and got[1]["direction"] == "reverse" and "direction" not in got[2]
    assert list(got[1]) == ["code", "severity", "start_m", "end_m", "value", "limit", "unit", "clause", "message",
                            "direction", "start_display", "end_display"]
    assert got[0]["message"] == 'a "quoted" message' and got[1]["start_display"] == "K0+050.000"
    assert got[2]["end_display"] == "K0+300.000"


@pytest.mark.parametrize("labels,counts", [
    (("Forward speed km/h", "Reverse speed km/h", "Elevation m", "Station m", ("IVL", "MVL")), (200, 57, 98)),
    (("正向速度 km/h", None, "设计高程 m", "桩号 m", ("IVL",)), (12, 0, 5)),
])
def test_speed_chart_from_its_template_is_the_chart_openpyxl_builds(labels, counts):
    from openpyxl.xml.functions import tostring

    from alignment_check.writers import excel

    charts = excel._SpeedCharts()
    for sheet, title, lo, hi in (("Speed 3", "A&B <x>: speed and elevation", 12.5, 10345.678),
                                 ("Speed 12", "线路一: 速度与高程", 0.0, 987654.321)):
        got = charts.chart(sheet, title, labels, counts, lo, hi)
        want = excel._build_speed_chart(sheet, title, labels, counts, lo, hi)
        assert type(got) is charts._rendered  # from the template, not built again
        assert tostring(got._write()) == tostring(want._write())
