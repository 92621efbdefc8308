"""DXF reader findings of the second new-user trial (#23, trial 11): the layer listing's lengths,
the station labels left out, GBK layer names, and the pieces of a 3D centreline."""

import ezdxf
import pytest

from alignment_check import readers
from alignment_check.errors import InputError


def _mm_drawing(tmp_path):
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4  # millimetres
    msp = doc.modelspace()
    msp.add_lwpolyline([(0, 0), (1000, 10), (1650, 0)], dxfattribs={"layer": "设计线"})
    msp.add_lwpolyline([(0, 0), (100, 0)], dxfattribs={"layer": "B"})
    path = tmp_path / "mm.dxf"
    doc.saveas(path)
    return path


def test_the_layer_listing_says_drawing_units(tmp_path):
    """A 1650 mm line in a drawing in millimetres is 1650 drawing units long, not 2."""
    path = _mm_drawing(tmp_path)
    with pytest.raises(InputError) as info:
        readers.read(path, dxf_layer="NOPE")
    assert "'设计线' (1 entities, 1650 drawing units long)" in str(info.value)
    assert "'B' (1 entities, 100 drawing units long)" in str(info.value)


def test_the_ranked_layer_says_drawing_units(tmp_path):
    """Two layers named like nothing: the longer is chosen by its length, in drawing units."""
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4
    msp = doc.modelspace()
    msp.add_lwpolyline([(0, 0), (1000, 10), (1650, 0)], dxfattribs={"layer": "A"})
    msp.add_lwpolyline([(0, 0), (100, 0)], dxfattribs={"layer": "B"})
    path = tmp_path / "ab.dxf"
    doc.saveas(path)
    r = readers.read(path, dxf_hscale=1.0, dxf_vscale=1.0, dxf_origin=(0.0, 0.0), dxf_station0=0.0,
                     dxf_datum=1000.0)
    (ranked,) = [i for i in r.issues if i.code == "DXF-LAYER-RANKED"]
    assert "1650 drawing units of open line" in ranked.message
    assert "at most 100 drawing units on any other" in ranked.message


SAMPLE = "samples/huashan-profile.dxf"


def _relabelled(tmp_path, old, new, extra=None):
    doc = ezdxf.readfile(SAMPLE)
    msp = doc.modelspace()
    for e in msp.query("TEXT"):
        if e.dxf.text == old:
            e.dxf.text = new
    if extra is not None:
        msp.add_text(extra[0], dxfattribs={"insert": extra[1]})
    path = tmp_path / "relabelled.dxf"
    doc.saveas(path)
    return path


def test_a_wrong_station_label_is_named():
    """K1+500 written K1+550: left out of the axis (which is right without it) and named with its
    position and how far it misses, in both languages; a station written far from the labels'
    row (a note in the title block) is no label of the axis and is not named."""
    import tempfile
    from pathlib import Path

    from alignment_check.words import issue_text

    with tempfile.TemporaryDirectory() as tmp:
        path = _relabelled(Path(tmp), "K1+500", "K1+550", extra=("K9+999", (100.0, 5000.0)))
        r = readers.read(path)
    (left,) = [i for i in r.issues if i.code == "DXF-LABEL-LEFT-OUT"]
    assert left.severity == "warning"
    assert "1 label(s)" in left.message and "'K1+550' at x 850.000" in left.message
    assert "+50.000 m" in left.message and "K9+999" not in left.message
    assert "'K1+550'（x 850.000 处，偏离该轴 +50.000 m）" in issue_text(left, "zh")
    (station,) = [i for i in r.issues if i.code == "DXF-SCALE-DERIVED" and "station" in i.message]
    assert "from 28 labels" in station.message


def test_the_sample_leaves_no_label_out():
    r = readers.read(SAMPLE)
    assert not [i for i in r.issues if i.code == "DXF-LABEL-LEFT-OUT"]


def test_gbk_layer_names_in_an_r2010_drawing_are_read_as_gbk(tmp_path):
    """An R2010 DXF is UTF-8 by the format; one written in GBK had its layer garbled
    ('\\udcc9\\udce8…'), a decoding warning, and --dxf-layer 设计线 could not select it."""
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 6
    msp = doc.modelspace()
    msp.add_lwpolyline([(0, 100), (500, 120), (1000, 110)], dxfattribs={"layer": "设计线"})
    msp.add_lwpolyline([(0, 0), (30, 0)], dxfattribs={"layer": "地面线"})
    utf8 = tmp_path / "utf8.dxf"
    doc.saveas(utf8)
    path = tmp_path / "gbk.dxf"
    path.write_bytes(utf8.read_text(encoding="utf-8").encode("gbk"))
    r = readers.read(path, dxf_layer="设计线", dxf_hscale=1.0, dxf_vscale=1.0)
    assert r.profiles[0].alignment == "设计线"
    (enc,) = [i for i in r.issues if i.code == "DXF-ENCODING"]
    assert enc.severity == "warning" and "'地面线'" in enc.message and "'设计线'" in enc.message
    assert "read as GBK" in enc.message and "utf-8" in enc.message
    assert not [i for i in r.issues if i.code == "DXF-AUDIT-ERROR"]
    plain = readers.read(utf8, dxf_layer="设计线", dxf_hscale=1.0, dxf_vscale=1.0)
    assert not [i for i in plain.issues if i.code == "DXF-ENCODING"]


def test_the_pieces_of_a_3d_centreline_say_their_stations_start_again(tmp_path):
    """Two pieces 20 m apart: each its own profile from station 0 (the PVI at 700 m along the
    road is K0+280 on piece 2), which the warning says, naming each piece's ends and length."""
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 6
    msp = doc.modelspace()
    cl = {"layer": "CL"}
    msp.add_polyline3d([(x, 0, 100 + 0.04 * x) for x in range(0, 401, 20)], dxfattribs=cl)
    msp.add_polyline3d([(x, 0, 116 + 0.01 * (x - 420)) for x in range(420, 1001, 20)],
                       dxfattribs=cl)
    path = tmp_path / "gap.dxf"
    doc.saveas(path)
    r = readers.read(path, dxf_station0=1000.0)
    assert [p.pvis[0].station_m for p in r.profiles] == [1000.0, 1000.0]
    (pieces,) = [i for i in r.issues if i.code == "DXF-PIECES"]
    assert "its stations starting again at 1000 m" in pieces.message
    said = pieces.message
    assert "piece 1 from (0.000, 0.000) m to (400.000, 0.000) m, 400.000 m long in plan" in said
    assert "piece 2 from (420.000, 0.000) m to (1000.000, 0.000) m, 580.000 m long in plan" in said
