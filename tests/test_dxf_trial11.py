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
