import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from alignment_check.errors import InputError
from alignment_check.readers import read
from alignment_check.geometry import build as build_geometry


def test_zdm_rows_and_radius(write):
    text = "HINTCAD6.00_ZDM_SHUJU\n3\n0.000 100.000 0 0\n300.000 112.000 2000 0 0\n700.000 104.000 0\n"
    r = read(write("a.zdm", text))
    (p,) = r.profiles
    g = build_geometry(p)
    assert [s.length_m for s in g.segments] == [300.0, 400.0]
    assert g.curves[0].radius_m == 2000.0
    assert g.curves[0].length_m == pytest.approx(120.0)  # 2000 × 6 %


def test_zdm_more_rows_than_announced_are_read_with_a_warning(write):
    r = read(write("a.zdm", "HINTCAD5.83_ZDM_SHUJU\n2\n0 100 0\n100 101 0\n300 99 0\n"))
    assert [i.code for i in r.issues if i.code == "ZDM-COUNT"] == ["ZDM-COUNT"]
    assert len(r.profiles[0].pvis) == 3


def test_zdm_fewer_rows_than_announced_is_a_truncated_file(write, run):
    """A .zdm cut short (the trial: samples/scenic.zdm's first 150 bytes, 4 of 8 PVIs) was
    checked as a shorter road with a warning (exit 1); it is a failed file, exit 2."""
    with pytest.raises(InputError, match=r"line 2: the count says 5 PVIs, the file has 2: truncated"):
        read(write("a.zdm", "HINTCAD5.83_ZDM_SHUJU\n5\n0 100 0\n100 101 0\n"))
    from conftest import SAMPLES

    cut = write("cut.zdm", (SAMPLES / "scenic.zdm").read_bytes()[:150].decode())
    code, out, _ = run(cut)
    assert code == 2 and "failed: line 2: the count says 8 PVIs, the file has 4: truncated" in out


@pytest.mark.parametrize("text,match", [("hello\n", "HINTCAD"), ("HINTCAD5_ZDM_SHUJU\n2\n0 x 0\n1 2 0\n", "line 3")])
def test_zdm_bad(write, text, match):
    with pytest.raises(InputError, match=match):
        read(write("b.zdm", text))


def test_zdm_radius_signs_are_said(write):
    """A .zdm's radius sign is read as its magnitude and said, as a CSV's (crest at 200, sag
    at 500: negative on both follows no convention, a warning naming the odd line)."""
    r = read(write("r.zdm", "HINTCAD5.83_ZDM_SHUJU\n4\n0 100 0\n200 104 -1000\n500 101 -1500\n800 106 0\n"))
    (note,) = [i for i in r.issues if i.code == "RADIUS-SIGN"]
    assert note.severity == "warning" and "the odd ones at lines 5" in note.message
    assert [p.radius_m for p in r.profiles[0].pvis[1:3]] == [1000, 1500]
    r = read(write("c.zdm", "HINTCAD5.83_ZDM_SHUJU\n4\n0 100 0\n200 104 -1000\n500 101 1500\n800 106 0\n"))
    assert [i.severity for i in r.issues if i.code == "RADIUS-SIGN"] == ["info"]


@pytest.mark.parametrize("end", ["\r", "\r\n", "\n"])
def test_zdm_lines_may_end_in_cr_alone(write, end):
    """The second trial: a .zdm with old-Mac line ends (CR alone) failed as "first line is not
    HINTCAD…" (the CSV reader took it); every line end reads the same rows."""
    text = end.join(["HINTCAD6.00_ZDM_SHUJU", "3", "0.000 100.000 0 0", "300.000 112.000 2000 0 0",
                     "700.000 104.000 0", ""])
    (p,) = read(write("a.zdm", text)).profiles  # written as bytes: the line ends kept
    assert [(v.station_m, v.elevation_m, v.radius_m) for v in p.pvis] == [
        (0.0, 100.0, None), (300.0, 112.0, 2000.0), (700.0, 104.0, None)]
    assert [v.location for v in p.pvis] == ["line 3", "line 4", "line 5"]


@settings(max_examples=300, deadline=None)
@given(st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr),
                 st.text(alphabet="0123456789.eE+-_ainfINF", max_size=12), st.text(max_size=8)))
def test_a_rows_number_reads_as_parse_number_reads_it(text):
    """``zdm._number`` (the place worded only for an error) gives what ``units.parse_number``
    gives for a cell split off a row: the same float, or the same error at the same place."""
    from alignment_check.readers.units import parse_number
    from alignment_check.readers.zdm import _number

    cell = text.split()[0] if text.split() else "x"  # cells have no whitespace (split)

    def outcome(f, *args):
        try:
            return ("value", f(cell, "f.zdm", *args))
        except InputError as exc:
            return ("error", str(exc), exc.words)

    assert outcome(_number, 7, 2) == outcome(parse_number, "line 7, column 2")
