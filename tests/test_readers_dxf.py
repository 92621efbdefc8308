"""DXF reader: drawings built with ezdxf from a known design; findings as for the LandXML sample."""


import ezdxf
import pytest

from alignment_check import readers, segments
from alignment_check.errors import InputError

from dxfdraw import centreline_points, draw_profile, geometry

TRUTH = geometry()
#: A profile drawn 1:1 (the scales must be stated: findings never come from drawing units).
ONE_TO_ONE = {"dxf_hscale": 1.0, "dxf_vscale": 1.0, "dxf_origin": (0.0, 0.0), "dxf_station0": 0.0, "dxf_datum": 0.0}


def _check_same_geometry(profile):
    g = segments.build(profile)
    assert len(g.pvis) == len(TRUTH.pvis), [round(p.station_m, 1) for p in g.pvis]
    for got, want in zip(g.pvis[1:-1], TRUTH.pvis[1:-1]):
        assert got.station_m == pytest.approx(want.station_m, abs=2.0)
    for got, want in zip(g.segments, TRUTH.segments):
        assert 100 * got.grade == pytest.approx(100 * want.grade, abs=0.05)
    return g


def _decoys(msp):
    msp.add_lwpolyline([(0, 0), (3000, 0)], dxfattribs={"layer": "GRID"})
    msp.add_line((0, 0), (0, 1500), dxfattribs={"layer": "GRID"})
    msp.add_lwpolyline([(0, 10), (1000, 250), (2800, 600)], dxfattribs={"layer": "地面线"})
    msp.add_text("K0+000", dxfattribs={"layer": "TEXT"})


def test_profile_drawing_exaggerated_offset_origin(tmp_path):
    doc = ezdxf.new()
    doc.header["$INSUNITS"] = 6
    msp = doc.modelspace()
    _decoys(msp)
    draw_profile(msp, "设计线", h=1.0, v=10.0, x0=1000.0, y0=500.0, station0=0.0, datum=1150.0)
    path = tmp_path / "p.dxf"
    doc.saveas(path)
    r = readers.read(path, dxf_origin=(1000.0, 500.0), dxf_datum=1150.0, dxf_hscale=1.0, dxf_vscale=10.0)
    (p,) = r.profiles
    assert p.kind == "points"
    _check_same_geometry(p)


def test_profile_line_and_arc_pieces_mm_units_1_2000(tmp_path):
    doc = ezdxf.new()
    doc.header["$INSUNITS"] = 4  # millimetres on paper: 1:2000 horizontal, 1:200 vertical
    msp = doc.modelspace()
    draw_profile(msp, "PROFILE", h=1 / 2000, v=1 / 200, x0=0.05, y0=0.02, station0=0.0, datum=1180.0,
                 pieces=True, scale=1000.0)
    msp.add_line((0, 0), (2000, 0), dxfattribs={"layer": "GROUND"})
    path = tmp_path / "mm.dxf"
    doc.saveas(path)
    r = readers.read(path, dxf_mode="profile", dxf_origin=(50.0, 20.0), dxf_datum=1180.0,
                     dxf_hscale=1 / 2000, dxf_vscale=1 / 200)
    _check_same_geometry(r.profiles[0])


def test_several_candidate_layers_is_an_error_listing_them(tmp_path):
    doc = ezdxf.new()
    msp = doc.modelspace()
    msp.add_lwpolyline([(0, 0), (100, 5)], dxfattribs={"layer": "A"})
    msp.add_lwpolyline([(0, 0), (100, 6)], dxfattribs={"layer": "B"})
    path = tmp_path / "two.dxf"
    doc.saveas(path)
    with pytest.raises(InputError, match=r"'A' \(1 entities, 100 m\), 'B' \(1 entities, 100 m\)"):
        readers.read(path, **ONE_TO_ONE)
    (p,) = readers.read(path, dxf_layer="b", **ONE_TO_ONE).profiles
    assert p.pvis[-1].elevation_m == 6


def test_gap_closed_and_reported_large_gap_names_station(tmp_path):
    doc = ezdxf.new()
    msp = doc.modelspace()
    msp.add_line((0, 0), (100, 5), dxfattribs={"layer": "FG"})
    msp.add_line((100.2, 5.0), (300, 15), dxfattribs={"layer": "FG"})
    ok = tmp_path / "gap.dxf"
    doc.saveas(ok)
    r = readers.read(ok, **ONE_TO_ONE)
    assert any(i.code == "DXF-JOINED" and "0.200 m" in i.message for i in r.issues)
    msp.add_line((400, 15), (500, 20), dxfattribs={"layer": "FG"})
    bad = tmp_path / "broken.dxf"
    doc.saveas(bad)
    with pytest.raises(InputError, match="broken at station 300.000"):
        readers.read(bad, **ONE_TO_ONE)


def test_3d_centreline_curving_in_plan(tmp_path):
    doc = ezdxf.new()
    doc.header["$INSUNITS"] = 6
    msp = doc.modelspace()
    msp.add_polyline3d(centreline_points(5.0), dxfattribs={"layer": "CL"})
    _decoys(msp)
    path = tmp_path / "cl.dxf"
    doc.saveas(path)
    (p,) = readers.read(path, dxf_layer="CL").profiles
    g = _check_same_geometry(p)
    assert g.end_m == pytest.approx(2800, abs=0.1)


def test_3d_centreline_inside_a_block_in_two_pieces(tmp_path):
    doc = ezdxf.new()
    pts = centreline_points(5.0)
    blk = doc.blocks.new("ROAD")
    blk.add_polyline3d(pts[:301], dxfattribs={"layer": "CL"})
    blk.add_polyline3d(pts[300:], dxfattribs={"layer": "CL"})
    msp = doc.modelspace()
    msp.add_blockref("ROAD", (1000.0, 2000.0, 0.0), dxfattribs={"layer": "CL", "rotation": 30})
    path = tmp_path / "blk.dxf"
    doc.saveas(path)
    (p,) = readers.read(path).profiles  # joined: the pieces meet
    _check_same_geometry(p)


def test_3d_pieces_that_do_not_meet_are_separate_profiles(tmp_path):
    doc = ezdxf.new()
    msp = doc.modelspace()
    msp.add_polyline3d([(0, 0, 100), (100, 0, 104), (200, 0, 108)], dxfattribs={"layer": "CL"})
    msp.add_polyline3d([(500, 0, 120), (600, 0, 121), (700, 0, 122)], dxfattribs={"layer": "CL"})
    path = tmp_path / "sep.dxf"
    doc.saveas(path)
    r = readers.read(path)
    assert len(r.profiles) == 2
    assert any(i.code == "DXF-PIECES" for i in r.issues)
    g = segments.build(r.profiles[0])
    assert 100 * g.segments[0].grade == pytest.approx(4.0)


def test_damaged_dxf_never_crashes(tmp_path):
    doc = ezdxf.new()
    draw_profile(doc.modelspace(), "FG")
    path = tmp_path / "ok.dxf"
    doc.saveas(path)
    data = path.read_bytes()
    half = tmp_path / "half.dxf"
    half.write_bytes(data[: len(data) // 2])
    try:
        readers.read(half)
    except InputError as exc:
        assert "half.dxf" in str(exc)
    junk = tmp_path / "junk.dxf"
    junk.write_bytes(b"\x00\x01garbage" * 100)
    with pytest.raises(InputError):
        readers.read(junk)


def test_railway_like_centreline_gentle_grades_large_curves(tmp_path):
    """A railway-like 3D centreline: ±1.2 % grades, R = 15 000 m curves, a vertex every 20 m,
    curving in plan, in a block and in two pieces that meet."""
    from alignment_check.model import PVI

    from dxfdraw import centreline_points

    design = [PVI(0, 50), PVI(900, 60.8, 165, 165), PVI(2000, 47.6, 180, 180), PVI(2800, 52.4)]
    pts = centreline_points(20.0, design)
    doc = ezdxf.new()
    blk = doc.blocks.new("RAIL")
    blk.add_polyline3d(pts[:70], dxfattribs={"layer": "轨道中心线"})
    blk.add_polyline3d(pts[69:], dxfattribs={"layer": "轨道中心线"})
    doc.modelspace().add_blockref("RAIL", (5000.0, 0.0, 0.0))
    path = tmp_path / "rail.dxf"
    doc.saveas(path)
    (p,) = readers.read(path).profiles
    g = segments.build(p)
    truth = geometry(design)
    assert [round(100 * s.grade, 2) for s in g.segments] == pytest.approx([100 * s.grade for s in truth.segments], abs=0.05)
    for got, want in zip(g.pvis[1:-1], truth.pvis[1:-1]):
        assert got.station_m == pytest.approx(want.station_m, abs=2.0)


def test_layer_left_after_setting_aside_ground_grid_and_frame(tmp_path):
    doc = ezdxf.new()
    msp = doc.modelspace()
    _decoys(msp)
    msp.add_lwpolyline([(0, 0), (1, 1), (0, 1)], dxfattribs={"layer": "FRAME"})
    msp.add_lwpolyline([(0, 100), (300, 112), (700, 104)], dxfattribs={"layer": "ROAD-A"})
    path = tmp_path / "l.dxf"
    doc.saveas(path)
    (p,) = readers.read(path, **ONE_TO_ONE).profiles
    assert p.alignment == "ROAD-A" and [x.elevation_m for x in p.pvis] == [100, 112, 104]
