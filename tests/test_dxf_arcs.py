"""A vertical curve a profile drawing draws as a circular arc (a bulge, an ARC) is checked with
the arc's radius, not the radius of the parabola fitted through its points (#23, trial 11).

The closed form the drawings are checked against: a bulge b = tan(φ/4) on a chord c spans the
included angle φ = 4·atan|b| of a circle of radius R = (c/2) / sin(φ/2) = c / (2·sin(2·atan|b|))
(the chord subtends φ at the centre, half of it at each side of the perpendicular bisector).
An arc tangent to grades g1 and g2 turns through φ = atan g1 − atan g2, its tangent length is
T = R·tan(φ/2), and the parabola with its end points and end tangents has R·cos θ (θ = atan g)
for ±g: the bias the fit carried (1398.98 m for R 1400 over ±5 %).
"""

import math

import ezdxf
import pytest

from alignment_check import readers
from alignment_check.geometry import build as build_geometry


def _arc_design(radius_m, g1, g2, pvi=(500.0, 20.0), ends=(0.0, 1000.0)):
    """(vertices (x, y, bulge) [m], chord [m], bulge) of two grades joined by a circular arc."""
    a1, a2 = math.atan(g1), math.atan(g2)
    phi = a1 - a2  # + for a crest (turning clockwise), − for a sag
    tangent = radius_m * math.tan(abs(phi) / 2)
    bc = (pvi[0] - tangent * math.cos(a1), pvi[1] - tangent * math.sin(a1))
    ec = (pvi[0] + tangent * math.cos(a2), pvi[1] + tangent * math.sin(a2))
    p0 = (ends[0], pvi[1] - (pvi[0] - ends[0]) * g1)
    p3 = (ends[1], pvi[1] + (ends[1] - pvi[0]) * g2)
    bulge = -math.tan(phi / 4)  # a clockwise (negative) bulge for a crest
    return [(*p0, 0.0), (*bc, bulge), (*ec, 0.0), (*p3, 0.0)], math.dist(bc, ec), bulge


def _closed_form_radius(chord, bulge):
    return chord / (2 * math.sin(2 * math.atan(abs(bulge))))


def _drawing(tmp_path, verts, insunits=6, scale=1.0, arc_entity=False):
    """A profile drawing of the vertices, coordinates times ``scale`` (drawing units per metre of
    the design on paper), as one LWPOLYLINE or as LINE and ARC pieces."""
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = insunits
    msp = doc.modelspace()
    pts = [(x * scale, y * scale, b) for x, y, b in verts]
    if not arc_entity:
        msp.add_lwpolyline(pts, format="xyb", dxfattribs={"layer": "PROFILE"})
    else:
        from ezdxf.math import bulge_to_arc

        for (xa, ya, b), (xb, yb, _) in zip(pts, pts[1:]):
            if b:
                c, s, e, r = bulge_to_arc((xa, ya), (xb, yb), b)
                msp.add_arc(c, r, math.degrees(s), math.degrees(e), dxfattribs={"layer": "PROFILE"})
            else:
                msp.add_line((xa, ya), (xb, yb), dxfattribs={"layer": "PROFILE"})
    path = tmp_path / "arc.dxf"
    doc.saveas(path)
    return path


def _read(path, hscale, vscale):
    r = readers.read(path, dxf_mode="profile", dxf_hscale=hscale, dxf_vscale=vscale,
                     dxf_origin=(0.0, 0.0), dxf_station0=0.0, dxf_datum=0.0)
    return r.profiles[0], r.issues


@pytest.mark.parametrize("radius_m, g1, g2, insunits, scale", [
    (1400.0, 0.05, -0.05, 6, 1.0),       # the trial's crest, 1:1 in metres
    (3000.0, 0.03, -0.045, 6, 1.0),      # unequal grades
    (800.0, -0.06, 0.02, 6, 1.0),        # a sag
    (1400.0, 0.05, -0.05, 4, 1000.0),    # millimetres, 1:1
    (2500.0, 0.04, -0.02, 6, 1 / 1000),  # 1:1000 on both axes, in metres on paper
])
@pytest.mark.parametrize("arc_entity", [False, True])
def test_a_drawn_arc_is_checked_with_its_radius(tmp_path, radius_m, g1, g2, insunits, scale,
                                                arc_entity):
    verts, chord, bulge = _arc_design(radius_m, g1, g2)
    unit = {6: 1.0, 4: 0.001}[insunits]
    hscale = scale * unit  # drawing length [m] per real length [m]
    path = _drawing(tmp_path, verts, insunits, scale, arc_entity)
    profile, _ = _read(path, hscale, hscale)
    want = _closed_form_radius(chord, bulge)
    assert want == pytest.approx(radius_m, rel=1e-9)  # the closed form inverts the design
    (arc,) = profile.drawn_arcs
    assert arc.radius_m == pytest.approx(want, rel=1e-9)
    assert arc.radius_band_m == 0.0  # the scales are the options': exact
    g = build_geometry(profile)
    (c,) = g.curves
    assert c.curve_type == "circular"
    assert c.radius_m == pytest.approx(want, rel=1e-9)
    # L = R·|Δg|, as a .zdm radius gives
    assert c.length_m == pytest.approx(want * abs(g2 - g1), rel=1e-4)
    assert c.pvi_m == pytest.approx(500.0, abs=1e-3)
    assert any(i.code == "DXF-ARC" for i in g.issues)
    k = next(i for i, p in enumerate(g.pvis) if p.station_m == c.pvi_m)
    assert g.fit_errors.curve_radius_m[k] == (0.0, 0.0)  # no parabola-versus-arc bias in the band


def test_the_trial_crest_holds_the_limit_it_meets(tmp_path):
    """R = 1400 m on ±5 % at 60 km/h is the limit value itself: no VC-R error (the fit made it
    1398.98 ± 0.4 m, an error; the .zdm and the PVI table of the same design pass)."""
    from alignment_check import api

    verts, _, _ = _arc_design(1400.0, 0.05, -0.05)
    path = _drawing(tmp_path, verts)
    report = api.check(str(path), ruleset="jtg", design_speed_kmh=60, dxf_hscale=1.0,
                       dxf_vscale=1.0, dxf_origin=(0.0, 0.0), dxf_station0=0.0, dxf_datum=0.0)
    findings = [f for file in report.records.files for p in file.profiles for f in p.findings]
    assert not [f for f in findings if f.severity == "error"], [f.message for f in findings]
    (vcr,) = [f for f in findings if f.code == "VC-R"]
    assert vcr.value == pytest.approx(1400.0, rel=1e-9)
    # the drawn radius is exact (scales given): no fitted-value band, as the .zdm's has none
    assert vcr.uncertainty is None and "fitted value" not in vcr.message


def test_arcs_at_an_exaggerated_vertical_scale_are_fitted_and_said(tmp_path):
    """At 10× vertical exaggeration a drawn arc is an ellipse in metres: no radius of it is the
    curve's; fitted as a parabola through its points, as before, with a note."""
    exaggerated = _arc_design(140.0, 0.5, -0.5, pvi=(500.0, 200.0))[0]  # ±5 % drawn 10× steeper
    path = _drawing(tmp_path, exaggerated)
    profile, issues = _read(path, 1.0, 10.0)
    assert profile.drawn_arcs == ()
    assert [i.code for i in issues].count("DXF-ARCS-SCALED") == 1
    (c,) = build_geometry(profile).curves
    assert c.curve_type == "parabolic"


def test_scales_from_labels_give_the_radius_a_band(tmp_path):
    """Scales read from labels carry their regression's band; the radius's band follows them
    (2·δh + δv): labels a few centimetres off give a band above zero, exact ones none."""
    verts, _, _ = _arc_design(1400.0, 0.05, -0.05, pvi=(500.0, 1220.0))
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 6
    msp = doc.modelspace()
    msp.add_lwpolyline(verts, format="xyb", dxfattribs={"layer": "PROFILE"})
    for k, off in enumerate((0.0, 0.05, -0.03, 0.02, 0.0, -0.04)):
        msp.add_text(f"K0+{200 * k:03d}", dxfattribs={"insert": (200 * k + off, 1150.0)})
        msp.add_text(f"{1190 + 10 * k}", dxfattribs={"insert": (-20.0, 1190 + 10 * k)})
    path = tmp_path / "labels.dxf"
    doc.saveas(path)
    r = readers.read(path, dxf_mode="profile")
    (arc,) = r.profiles[0].drawn_arcs
    assert arc.radius_m == pytest.approx(1400.0, rel=1e-4)
    assert 0.0 < arc.radius_band_m < 1.0
