import pytest

from alignment_check.errors import InputError
from alignment_check.readers import read
from alignment_check import segments

from conftest import CORPUS

FT = 0.3048


def test_freecad_trails_table_layout_name_and_station_equation():
    r = read(CORPUS / "il2_vc.csv", units="ft")
    (p,) = r.profiles
    assert p.alignment == "IL 72"
    assert len(p.pvis) == 63
    codes = {i.code for i in r.issues}
    assert {"TABLE-NAME", "STATION-EQUATION", "STATION-EQUATION-APPLIED", "NO-HEADER"} <= codes
    # Row 3: 113100, VC 100, elevation 723.45
    assert p.pvis[0].station_m == pytest.approx(113100 * FT)
    assert p.pvis[0].elevation_m == pytest.approx(723.45 * FT)
    # After 147751.22 the stations restart at 180: internal = 148292.43 + 180
    after = next(x for x in p.pvis if x.location == "line 45")
    assert after.station_m == pytest.approx((148292.43 + 180) * FT)
    stations = [x.station_m for x in p.pvis]
    assert stations == sorted(stations)
    # The file's own grade columns check the geometry: grade out of row 3 is 0.3 %.
    g = segments.build(p)
    assert 100 * g.segments[0].grade == pytest.approx(0.296, abs=0.01)


def test_chinese_header_gbk_k_stations_radius(write):
    text = "变坡点桩号,设计高程,竖曲线半径\nK0+000,100.000,0\nK0+300.000,112.000,2000\nK0+700,104.000,0\n"
    r = read(write("t.csv", text, encoding="gbk"))
    (p,) = r.profiles
    assert [x.station_m for x in p.pvis] == [0.0, 300.0, 700.0]
    g = segments.build(p)
    # L = R·|Δg| = 2000 × |−2 % − 4 %| = 120 m
    assert g.curves[0].length_m == pytest.approx(120.0)
    assert g.curves[0].kind == "crest"
    assert any(i.code == "ENCODING" for i in r.issues)


@pytest.mark.parametrize("sep", [";", "\t", "   "])
def test_delimiters_and_english_aliases(write, sep):
    rows = ["Chainage (m)", "Level", "L"], ["0", "50", "0"], ["200", "54", "80"], ["500", "48", "0"]
    text = "\ufeff" + "\r\n".join(sep.join(r) for r in rows)
    (p,) = read(write("t.csv", text)).profiles
    assert p.pvis[1].curve_length_m == 80.0
    assert p.pvis[2].elevation_m == 48.0


def test_no_header_default_layout_and_units(write):
    (p,) = read(write("t.txt", "0 10\n100 12\n250 11.5\n"), units="usft").profiles
    assert p.pvis[1].station_m == pytest.approx(100 * 1200 / 3937)


@pytest.mark.parametrize("text,match", [
    ("station,elevation\n0,1\n100,abc\n", r"line 3, column 2"),
    ("station,elevation\n0,1\n100,nan\n", "not a finite number"),
    ("station,elevation\n0,1\n200,3\n100,2\n", "comes after 200.000 m"),
    ("station,elevation\n0,1\n", "at least two"),
    ("", "empty"),
    ("station,elevation\n0,1\n100,2\n100,3\n", "two PVIs at station 100.000"),
])
def test_bad_tables(write, text, match):
    with pytest.raises(InputError, match=match):
        read(write("bad.csv", text))


def test_duplicate_station_same_elevation_merged(write):
    r = read(write("d.csv", "station,elevation\n0,1\n100,2\n100,2\n200,1\n"))
    assert len(r.profiles[0].pvis) == 3


def test_binary_junk(write):
    with pytest.raises(InputError):
        read(write("junk.csv", bytes(range(256)) * 4))


def test_headers_by_substring_ground_column_ignored(write):
    text = "序号\t变坡点里程桩号\t地面高程\t设计高程(m)\t竖曲线半径R\n1\tK0+000\t98.1\t100.0\t0\n2\tK0+300\t115.2\t112.0\t2000\n3\tK0+700\t101.0\t104.0\t0\n"
    (p,) = read(write("t.txt", text, encoding="gbk")).profiles
    assert [x.elevation_m for x in p.pvis] == [100.0, 112.0, 104.0]
    assert p.pvis[1].radius_m == 2000
