"""The IFC 4.3 reader: the real exports of tests/data/corpus/ifc/ (SOURCES.md), the same roads
read from LandXML, hand-built IFC4X3_ADD2 files (units, referents), each defect kind, and
hostile STEP text."""

import math
import re

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from alignment_check.geometry import build as build_geometry
from alignment_check.errors import AlignCheckError, InputError
from alignment_check.readers import read
from conftest import CORPUS

IFC = CORPUS / "ifc"

# Every IFC file of the corpus: ("ok", the profiles' alignment names) or ("failed", the reason).
EXPECTED = {
    "IfcAlignment_IfcCourse_IfcSectionedSolidHorizontel.ifc": ("ok", ["Achse Nr. 1"]),
    "UT_Align_1.IFC": ("ok", ["UT_Align_1"]),
    "UT_Alignment_12d_10.ifc": ("ok", ["RS02 long VG"]),
    "UT_Alignment_12d_11.ifc": ("ok", ["RS02 short VG"]),
    "UT_Alignment_12d_2.ifc": ("ok", ["RS01 VG arc"]),
    "UT_Alignment_12d_3.ifc": ("failed", "line 4: git merge-conflict marker '<<<<<<<'"),
    "UT_Alignment_12d_6.ifc": ("ok", ["RS01 VG arc"]),
    "UT_Alignment_12d_7.ifc": ("ok", ["RS01 VG parabola"]),
    "UT_Alignment_12d_8.ifc": ("ok", ["RS01 VG parabola"]),
    "UT_Alignment_3.ifc": ("ok", ["DefaultAlignment"]),
    "UT_Georeferencing_Alignment_Tin_12d_1_Map_Coords_1.ifc": ("ok", ["A1", "BAUSTR", "PROV2", "KREIS2", "KREIS1"]),
    "UT_IfcAlignment_IfcCourse_IfcSectionedSolidHorizontal.ifc": ("ok", ["Achse Nr. 1"]),
    "UT_IfcAlignment_IfcCourse_IfcSectionedSolidHorizontel.ifc": ("ok", ["Achse Nr. 1"]),
    "UT_LinearPlacement_3_geometrygym.ifc": ("ok", ["Horizontal"]),  # the alignment's own name
    "UT_Road_1.ifc": ("ok", ["DefaultAlignment"]),
    "UT_Superelevation_1.IFC": ("ok", ["Superelevation_1_Alignment"]),
}


def _codes(result):
    return [i.code for i in result.issues] + [i.code for p in result.profiles for i in p.issues]


def _issues(prof, code):
    return [i for i in prof.issues if i.code == code]


def test_corpus_is_complete():
    assert sorted(p.name for p in IFC.iterdir() if p.suffix.lower() == ".ifc") == sorted(EXPECTED)


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_every_corpus_file_reads_or_fails_cleanly(run_json, name):
    status, what = EXPECTED[name]
    code, rep, err = run_json(IFC / name, "--ruleset", "jtg", "--design-speed", "40")
    assert "Traceback" not in err
    (f,) = rep["files"]
    assert f["status"] == status, f
    if status == "failed":
        assert code == 2 and what in f["error"]
    else:
        assert [p["alignment"] for p in f["profiles"]] == what
        assert all(p["error"] is None for p in f["profiles"])


def test_rc2_is_read_as_add2_and_says_so():
    res = read(IFC / "UT_Alignment_12d_7.ifc")
    (schema,) = [i for i in res.issues if i.code == "IFC-SCHEMA"]
    assert "IFC4X3_RC2 read as IFC4X3_ADD2" in schema.message and schema.severity == "warning"
    # The RC2 segment list (the vertical's 8th attribute, which ADD2 lacks) was read from the text.
    assert "#35" in next(i.message for i in res.issues if i.code == "IFC-ATTRIBUTES")


# --- the same road as LandXML -----------------------------------------------------------------


def _geometry(path, **kw):
    (prof,) = read(path, **kw).profiles
    return build_geometry(prof)


def _same_profile(a, b, tol_m):
    """Same PVIs (station, elevation), grades and curves (ends, lengths, radii) within tol_m."""
    assert len(a.pvis) == len(b.pvis)
    for p, q in zip(a.pvis, b.pvis):
        assert p.station_m == pytest.approx(q.station_m, abs=tol_m)
        assert p.elevation_m == pytest.approx(q.elevation_m, abs=tol_m)
    for s, t in zip(a.segments, b.segments):
        assert s.grade == pytest.approx(t.grade, abs=2e-5)  # 0.002 %: mm over the shortest tangent
    assert len(a.curves) == len(b.curves)
    for c, d in zip(a.curves, b.curves):
        assert (c.start_m, c.end_m, c.length_m) == pytest.approx((d.start_m, d.end_m, d.length_m), abs=tol_m)
        assert c.radius_m == pytest.approx(d.radius_m, rel=1e-4) and c.kind == d.kind


@pytest.mark.parametrize("name", ["UT_Align_1.IFC", "UT_LinearPlacement_3_geometrygym.ifc", "UT_Superelevation_1.IFC"])
def test_the_aplitop_road_reads_as_its_landxml(name):
    """Align_1 (split curves), its clean rebuild by GeometryGym and Superelevation_1 (curves with
    no grade change) are the road of UT-Alignment-Aplitop-1.xml (LandXML, MDT 8.0): PVIs at 0,
    79, 467 and 507.067 m, curves of 129.487 and 47.922 m. The LandXML gives 3 decimals; the
    IFC exports round their own way (LinearPlacement_3 starts the crest at 14.2565 m, not
    14.256): agreement within 2 mm."""
    _same_profile(_geometry(IFC / name), _geometry(CORPUS / "UT-Alignment-Aplitop-1.xml"), 2e-3)


def test_the_vestra_road_reads_as_its_landxml():
    for ifc in ("IfcAlignment_IfcCourse_IfcSectionedSolidHorizontel.ifc",
                "UT_IfcAlignment_IfcCourse_IfcSectionedSolidHorizontel.ifc"):
        _same_profile(_geometry(IFC / ifc), _geometry(IFC / "IfcAlignment_IfcCourse_IfcSectionedSolidHorizontel.XML"), 1e-6)
    # The second folder's LandXML is not well-formed (a missing quote): the LandXML reader says so.
    with pytest.raises(InputError, match="not well-formed XML"):
        read(IFC / "UT_IfcAlignment_IfcCourse_IfcSectionedSolidHorizontel.XML")


# --- hand calculations on the 12d files --------------------------------------------------------

def _tangents_12d_6():
    """(StartDistAlong, HorizontalLength, StartHeight, StartGradient) of the file's tangents."""
    text = (IFC / "UT_Alignment_12d_6.ifc").read_text()
    rows = re.findall(r"IFCALIGNMENTVERTICALSEGMENT\(\$, \$, ([^,]+), ([^,]+), ([^,]+), ([^,]+), [^,]+, \$, "
                      r"\.CONSTANTGRADIENT\.\)", text)
    return [tuple(map(float, r)) for r in rows]


def test_circular_arcs_have_their_pvi_where_the_tangents_meet():
    """Each PVI is the intersection of the tangents before and after the arc, worked out here from
    the file's own numbers; the radii are the file's, the curves circular."""
    t = _tangents_12d_6()
    assert len(t) == 3
    (prof,) = read(IFC / "UT_Alignment_12d_6.ifc").profiles
    inner = prof.pvis[1:-1]
    assert len(inner) == 2
    for (s1, _, z1, g1), (s2, _, z2, g2), pvi, radius in zip(t, t[1:], inner, (75.0, 110.0)):
        x = (z2 - g2 * s2 - z1 + g1 * s1) / (g1 - g2)
        assert pvi.station_m == pytest.approx(x, abs=1e-9)
        assert pvi.elevation_m == pytest.approx(z1 + g1 * (x - s1), abs=1e-9)
        assert pvi.curve_type == "circular" and pvi.radius_m == pytest.approx(radius, rel=1e-9)
    last = t[-1]
    assert prof.pvis[-1].station_m == pytest.approx(last[0] + last[1])
    assert prof.pvis[-1].elevation_m == pytest.approx(last[2] + last[3] * last[1])


def test_12d_parabolas_and_arcs_give_the_same_grades():
    """12d_7 is 12d_6 with parabolas for arcs: the same tangents, so the same grades."""
    arcs = build_geometry(read(IFC / "UT_Alignment_12d_6.ifc").profiles[0])
    parabolas = build_geometry(read(IFC / "UT_Alignment_12d_7.ifc").profiles[0])
    assert [round(100 * s.grade, 3) for s in arcs.segments] == [7.413, -15.536, 6.250]
    assert [s.grade for s in parabolas.segments] == pytest.approx([s.grade for s in arcs.segments], abs=1e-9)
    assert [c.curve_type for c in parabolas.curves] == ["parabolic", "parabolic"]
    # A parabola's radius is its length over the grade change: the file's 75 and 110 m.
    assert [c.radius_m for c in parabolas.curves] == pytest.approx([75.0, 110.0], rel=1e-6)


# --- the defects -----------------------------------------------------------------------------


def test_split_curves_are_merged_and_reported():
    (prof,) = read(IFC / "UT_Align_1.IFC").profiles
    split = _issues(prof, "IFC-CURVE-SPLIT")
    assert len(split) == 2 and all(i.severity == "warning" for i in split)
    # Worked out on its own the crest's first half (#69) ends at 366.91883 + (0.0784810 - 0.0670103)
    # / 2 * 64.744 = 367.29016 m, the second half (#70) starts at 369.64506: 2.355 m below it; the
    # sag's (#72) ends at 347.60563 + 0.0502932 / 2 * 23.961 = 348.20817 m, 1.104 m above the start
    # of #73 (SOURCES.md gives the same gaps, signed the other way round).
    assert "by -2.355 m" in split[0].message and "by +1.104 m" in split[1].message
    assert [round(p.curve_length_m, 3) for p in prof.pvis] == [0.0, 129.488, 47.922, 0.0]


def test_curves_with_no_grade_change_take_the_next_gradient():
    (prof,) = read(IFC / "UT_Superelevation_1.IFC").profiles
    fixed = _issues(prof, "IFC-CURVE-GRADIENT")
    assert len(fixed) == 2
    assert all("agreeing" in i.message and "not agreeing" not in i.message for i in fixed)
    assert "ends at gradient 7.8481 % but the next starts at -6.7010 %" in fixed[0].message


def test_undefined_references_are_reported_not_fatal():
    res = read(IFC / "IfcAlignment_IfcCourse_IfcSectionedSolidHorizontel.ifc")
    parse = [i.message for i in res.issues if i.code == "IFC-PARSE"]
    assert any("Instance reference #0 used by instance #40" in m and "(line 47)" in m for m in parse)
    # The draft's IfcAlignment -> IfcAlignmentCurve -> IfcAlignmentVertical link was followed.
    assert "IFC-LINK-ASSUMED" not in _codes(res)
    (prof,) = res.profiles
    assert _issues(prof, "IFC-TYPE-ASSUMED") and _issues(prof, "IFC-GRADIENT-UNSET")


def test_profiles_before_and_past_the_plan_are_reported():
    (long_,) = read(IFC / "UT_Alignment_12d_10.ifc").profiles
    assert {i.code for i in long_.issues} >= {"PROFILE-BEFORE-START", "PROFILE-AFTER-END"}
    assert long_.pvis[0].station_m == pytest.approx(-26.126, abs=1e-3)
    (short,) = read(IFC / "UT_Alignment_12d_11.ifc").profiles
    assert "25.000–125.000 m of the horizontal's 0.000–139.124 m" in _issues(short, "PROFILE-PARTIAL")[0].message


def test_a_vertical_off_the_horizontal_keeps_its_distances_and_says_so():
    """12d_8: horizontal StartDistAlong 1000, the vertical from 0: the distances are kept (as in
    the Georeferencing file, whose vertical starts with its horizontal at -75.932), reported."""
    (prof,) = read(IFC / "UT_Alignment_12d_8.ifc").profiles
    (off,) = _issues(prof, "IFC-OFF-HORIZONTAL")
    assert off.severity == "warning" and "+1000.000 m" in off.message
    assert prof.pvis[0].station_m == 0.0 and prof.alignment_start_m == 1000.0


def test_grade_breaks_without_a_curve_are_pvis():
    """Georeferencing PROV2 has one grade break with no vertical curve (gradient change 0.032)."""
    profs = {p.alignment: p for p in read(IFC / "UT_Georeferencing_Alignment_Tin_12d_1_Map_Coords_1.ifc").profiles}
    g = build_geometry(profs["PROV2"])
    breaks = [(a.grade, b.grade) for a, b in zip(g.segments, g.segments[1:])
              if not any(abs(c.pvi_m - a.end_m) < 1e-6 for c in g.curves)]
    assert len(breaks) == 1 and abs(breaks[0][1] - breaks[0][0]) == pytest.approx(0.032, abs=5e-4)
    assert profs["A1"].pvis[0].station_m == pytest.approx(-75.932)


def _edited_12d_7(tmp_path, name, old, new, count=1):
    text = (IFC / "UT_Alignment_12d_7.ifc").read_text()
    assert text.count(old) >= count
    p = tmp_path / name
    p.write_text(text.replace(old, new, count))
    return p


def test_zero_length_segments_are_dropped_and_reported(tmp_path):
    p = _edited_12d_7(tmp_path, "zero.ifc", "(#36, #37, #38, #39, #40));",
                      "(#36, #37, #41, #38, #39, #40));\n#41 = IFCALIGNMENTVERTICALSEGMENT($, $, 87.5217469458991, 0., "
                      "2.38107099841015, -1.55362860854384E-1, -1.55362860854384E-1, $, .CONSTANTGRADIENT.);")
    (prof,) = read(p).profiles
    assert _issues(prof, "IFC-ZERO-LENGTH")
    assert [q[:4] for q in prof.pvis] == [q[:4] for q in read(IFC / "UT_Alignment_12d_7.ifc").profiles[0].pvis]


def test_undefined_segment_reference_fails_naming_the_line(tmp_path):
    p = _edited_12d_7(tmp_path, "undef.ifc", "(#36, #37, #38, #39, #40));", "(#36, #37, #938, #39, #40));")
    with pytest.raises(InputError, match=r"line 42: .*lists #938, which the file does not define"):
        read(p)


# --- hand-built IFC4X3_ADD2 files ------------------------------------------------------------


def _add2(segments_rows, length_unit="#20", referents=()):
    """An IFC4X3_ADD2 file: one alignment nesting a vertical that nests IfcAlignmentSegments with
    the given (start, length, height, g1, g2, radius, type) rows; referents (distance, Station,
    IncomingStation or None) nested in the alignment with Pset_Stationing."""
    lines = ["#1=IFCPROJECT('0000000000000000000001',$,'P',$,$,$,$,$,#2);",
             f"#2=IFCUNITASSIGNMENT(({length_unit}));",
             "#20=IFCSIUNIT(*,.LENGTHUNIT.,$,.METRE.);",
             "#21=IFCSIUNIT(*,.LENGTHUNIT.,.MILLI.,.METRE.);",
             "#22=IFCDIMENSIONALEXPONENTS(1,0,0,0,0,0,0);",
             "#23=IFCMEASUREWITHUNIT(IFCLENGTHMEASURE(0.3048),#20);",
             "#24=IFCCONVERSIONBASEDUNIT(#22,.LENGTHUNIT.,'FOOT',#23);",
             "#10=IFCALIGNMENT('0000000000000000000010',$,'Road 1',$,$,$,$,$);",
             "#11=IFCALIGNMENTVERTICAL('0000000000000000000011',$,'Design',$,$,$,$);"]
    nested = []
    for k, (s, length, z, g1, g2, r, kind) in enumerate(segments_rows):
        a, b = 100 + 2 * k, 101 + 2 * k
        lines.append(f"#{b}=IFCALIGNMENTVERTICALSEGMENT($,$,{s!r},{length!r},{z!r},{g1!r},{g2!r},"
                     f"{'$' if r is None else repr(r)},.{kind}.);")
        lines.append(f"#{a}=IFCALIGNMENTSEGMENT('00000000000000000{a:05d}',$,$,$,$,$,$,#{b});")
        nested.append(f"#{a}")
    lines.append(f"#12=IFCRELNESTS('0000000000000000000012',$,$,$,#11,({','.join(nested)}));")
    children = ["#11"]
    for k, (d, station, incoming) in enumerate(referents):
        base = 300 + 10 * k
        props = [f"#{base + 5}=IFCPROPERTYSINGLEVALUE('Station',$,IFCLENGTHMEASURE({station!r}),$);"]
        refs = [f"#{base + 5}"]
        if incoming is not None:
            props.append(f"#{base + 6}=IFCPROPERTYSINGLEVALUE('IncomingStation',$,IFCLENGTHMEASURE({incoming!r}),$);")
            refs.append(f"#{base + 6}")
        lines += [f"#{base + 1}=IFCPOINTBYDISTANCEEXPRESSION(IFCLENGTHMEASURE({d!r}),$,$,$,#50);",
                  f"#{base + 2}=IFCAXIS2PLACEMENTLINEAR(#{base + 1},$,$);",
                  f"#{base + 3}=IFCLINEARPLACEMENT($,#{base + 2},$);",
                  f"#{base}=IFCREFERENT('00000000000000000{base:05d}',$,'R{k}',$,$,#{base + 3},$,.STATION.);",
                  *props,
                  f"#{base + 4}=IFCPROPERTYSET('00000000000000000{base + 4:05d}',$,'Pset_Stationing',$,({','.join(refs)}));",
                  f"#{base + 7}=IFCRELDEFINESBYPROPERTIES('00000000000000000{base + 7:05d}',$,$,$,(#{base}),#{base + 4});"]
        children.append(f"#{base}")
    lines += ["#50=IFCPOLYLINE((#51,#52));", "#51=IFCCARTESIANPOINT((0.,0.));", "#52=IFCCARTESIANPOINT((300.,0.));",
              f"#13=IFCRELNESTS('0000000000000000000013',$,$,$,#10,({','.join(children)}));"]
    return ("ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('ViewDefinition [Alignment-basedView]'),'2;1');\n"
            "FILE_NAME('t.ifc','2026-01-01T00:00:00',(''),(''),'','','');\nFILE_SCHEMA(('IFC4X3_ADD2'));\nENDSEC;\n"
            "DATA;\n" + "\n".join(lines) + "\nENDSEC;\nEND-ISO-10303-21;\n")


# +2 % from (0, 100) for 100, a crest parabola to -2 % over 100 (R 2500), -2 % for 100:
# PVIs (0, 100), (150, 103) with a 100 curve, (300, 100).
ROAD = [(0.0, 100.0, 100.0, 0.02, 0.02, None, "CONSTANTGRADIENT"),
        (100.0, 100.0, 102.0, 0.02, -0.02, 2500.0, "PARABOLICARC"),
        (200.0, 100.0, 102.0, -0.02, -0.02, None, "CONSTANTGRADIENT")]


def test_add2_file_with_nested_segments(write):
    res = read(write("road.ifc", _add2(ROAD)))
    (prof,) = res.profiles
    assert "IFC-SCHEMA" not in _codes(res)
    assert prof.alignment == "Road 1" and prof.name == "Design"
    assert [p[:4] for p in prof.pvis] == [(0.0, 100.0, 0.0, 0.0), (150.0, 103.0, 50.0, 50.0), (300.0, 100.0, 0.0, 0.0)]


@pytest.mark.parametrize("unit, factor", [("#21", 0.001), ("#24", 0.3048)])
def test_length_units(write, unit, factor):
    (prof,) = read(write("u.ifc", _add2(ROAD, unit))).profiles
    assert [p.station_m for p in prof.pvis] == pytest.approx([0.0, 150 * factor, 300 * factor])
    assert [p.elevation_m for p in prof.pvis] == pytest.approx([100 * factor, 103 * factor, 100 * factor])
    assert prof.pvis[1].curve_length_m == pytest.approx(100 * factor)


def test_referents_give_the_start_station_and_equations(write):
    """Station 1000 at distance 0; at distance 200 the stationing jumps from 1200 to 1500."""
    (prof,) = read(write("r.ifc", _add2(ROAD, referents=[(0.0, 1000.0, None), (200.0, 1500.0, 1200.0)]))).profiles
    assert [p.station_m for p in prof.pvis] == pytest.approx([1000.0, 1150.0, 1300.0])
    (eq,) = prof.stationing.equations
    assert (eq.internal_m, eq.back_m, eq.ahead_m) == pytest.approx((1200.0, 1200.0, 1500.0))
    assert prof.stationing.shown_m(1300.0) == pytest.approx(1600.0)
    assert prof.stationing.show(1300.0) == "K1+600.000"


def test_clothoid_is_approximated_by_how_much(write):
    """A vertical clothoid from 0 to +6 % over 60 m, its curvature growing linearly from zero:
    g(x) = 0.06 (x/60)^2, so it rises 0.06·60/3 = 1.2 m; the parabola with the same end
    gradients rises 0.06·60/2 = 1.8 m: 0.600 m too high where the next tangent starts."""
    rows = [(0.0, 50.0, 10.0, 0.0, 0.0, None, "CONSTANTGRADIENT"),
            (50.0, 60.0, 10.0, 0.0, 0.06, 1000.0, "CLOTHOID"),
            (110.0, 100.0, 11.2, 0.06, 0.06, None, "CONSTANTGRADIENT")]
    (prof,) = read(write("c.ifc", _add2(rows))).profiles
    (approx,) = _issues(prof, "IFC-APPROXIMATED")
    assert "CLOTHOID" in approx.message and "by +0.600 m" in approx.message


def test_height_gaps_are_reported(write):
    rows = [ROAD[0], (100.0, 100.0, 102.5, 0.02, -0.02, 2500.0, "PARABOLICARC"), ROAD[2]]  # 0.5 m too high
    (prof,) = read(write("g.ifc", _add2(rows))).profiles
    gaps = _issues(prof, "IFC-HEIGHT-GAP")
    assert len(gaps) == 2 and "gap -0.500 m" in gaps[0].message and "gap +0.500 m" in gaps[1].message


# --- hostile and malformed STEP ----------------------------------------------------------------


HEAD = (b"ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nFILE_NAME('','',(''),(''),'','','');\n"
        b"FILE_SCHEMA(('%s'));\nENDSEC;\nDATA;\n")
TAIL = b"ENDSEC;\nEND-ISO-10303-21;\n"


@pytest.mark.parametrize("content, reason", [
    (b"", "not a STEP file"),
    (b"\x00\x01binary" * 100, "binary data"),
    (b"PK\x03\x04 a zip, not STEP" * 10, "not a STEP file"),
    (HEAD % b"IFC4X3_RC2" + b"#1=IFCPROJECT(", "truncated"),
    (HEAD.replace(b"FILE_SCHEMA(('%s'));\n", b"") + TAIL, "no FILE_SCHEMA"),
    (HEAD % b"IFC2X3" + TAIL, "schema IFC2X3 has no IfcAlignmentVertical"),
    (HEAD % b"IFC5" + TAIL, "schema 'IFC5' is not IFC 4.3"),
    (HEAD % b"IFC4X3_ADD2" + TAIL, "no IfcAlignmentVertical"),
    (b"ISO-10303-21;\nHEADER;\nFILE_SCHEMA(('IFC4X3_ADD2'));\nENDSEC;\nDATA;\n" + TAIL,
     "HEADER: IfcOpenShell cannot read it: Expected FILE_DESCRIPTION"),
    (HEAD % b"IFC4X3_ADD2" + b"#1=IFCPROJECT(" * 5000 + b"\n" + TAIL, "no IfcAlignmentVertical"),
    (HEAD % b"IFC4X3_ADD2" + b"#1=IFCALIGNMENTVERTICAL('x',$,$,$,$,$,$);\n" + TAIL,
     "IfcAlignmentVertical has no IfcAlignmentVerticalSegment"),
])
def test_malformed_step_is_an_input_error(write, content, reason):
    with pytest.raises(InputError, match=re.escape(reason)):
        read(write("bad.ifc", content))


def test_truncated_real_file_names_the_problem(write):
    text = (IFC / "UT_Alignment_12d_7.ifc").read_bytes()
    with pytest.raises(InputError, match="truncated"):
        read(write("half.ifc", text[:len(text) // 2]))


def test_a_file_too_large_is_refused_before_parsing(write, monkeypatch):
    from alignment_check.readers import ifc

    monkeypatch.setattr(ifc, "MAX_IFC_BYTES", 1000)
    with pytest.raises(InputError, match="larger than an alignment file"):
        read(IFC / "UT_Alignment_12d_7.ifc")


SEEDS = [IFC / "UT_Alignment_12d_7.ifc", IFC / "UT_Align_1.IFC", IFC / "IfcAlignment_IfcCourse_IfcSectionedSolidHorizontel.ifc"]


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=st.sampled_from(SEEDS), cuts=st.lists(st.tuples(st.integers(0, 10 ** 6), st.integers(32, 126)), max_size=6))
def test_mutated_ifc_only_raises_aligncheck_errors(tmp_path, seed, cuts):
    data = bytearray(seed.read_bytes())
    for pos, byte in cuts:
        data[pos % len(data)] = byte
    p = tmp_path / "m.ifc"
    p.write_bytes(bytes(data))
    try:
        res = read(p)
    except AlignCheckError:
        return
    for prof in res.profiles:
        assert all(math.isfinite(q.station_m) and math.isfinite(q.elevation_m) for q in prof.pvis)


def _crashing_text():
    """UT_Alignment_12d_8.ifc with two lines damaged as the fuzzer found them: together they crash
    IfcOpenShell 0.9's parser (a segmentation fault)."""
    lines = (IFC / "UT_Alignment_12d_8.ifc").read_text().split("\n")
    assert lines[4] == "FILE_SCHEMA (('IFC4X3_RC2'));" and lines[46].startswith("#40 = IFCALIGNMENTVERTICALSEGMENT($, $, ")
    lines[4] = "FILE_SCHEMA (('IFC4X3_RC2')3;"
    lines[46] = lines[46].replace("#40 = IFCALIGNMENTVERTICALSEGMENT($", "#40")
    return "\n".join(lines)


def test_a_broken_file_schema_line_is_refused(write):
    with pytest.raises(InputError, match=r"line 5: FILE_SCHEMA is not"):
        read(write("crash.ifc", _crashing_text()))


def test_ifcopenshell_crashing_is_an_input_error(write):
    """Past the header check (called directly here), IfcOpenShell crashes: in the child process
    it runs in, so the reader raises an InputError and the batch goes on."""
    from alignment_check.readers import ifc

    text = _crashing_text()
    m = re.search(r"FILE_SCHEMA\s*\(\s*\(\s*'([^']*)'", text)
    with pytest.raises(InputError, match="IfcOpenShell crashed reading the file"):
        ifc.isolated(write("crash.ifc", text), text, m.group(1), m.span(1))


@pytest.mark.parametrize("name", ["UT_Alignment_12d_2.ifc", "UT_Alignment_12d_6.ifc", "UT_Alignment_12d_7.ifc",
                                  "UT_LinearPlacement_3_geometrygym.ifc",
                                  "UT_Georeferencing_Alignment_Tin_12d_1_Map_Coords_1.ifc"])
def test_clean_exports_raise_no_false_alarms(name):
    """SOURCES.md: these join up in station, height and gradient (to 1e-12). The arcs of 12d_6 are
    true circles: worked out as parabolas they would miss the next start by 9 and 13 mm, more
    than the 1 mm a height gap is reported at."""
    for prof in read(IFC / name).profiles:
        assert not {i.code for i in prof.issues} & {"IFC-HEIGHT-GAP", "IFC-STATION-GAP", "IFC-CURVE-SPLIT",
                                                     "IFC-CURVE-GRADIENT", "IFC-GRADIENT", "IFC-APPROXIMATED"}, prof.issues


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.binary(max_size=3000), head=st.booleans())
def test_random_bytes_only_raise_aligncheck_errors(tmp_path, data, head):
    p = tmp_path / "junk.ifc"
    p.write_bytes((HEAD % b"IFC4X3_ADD2" if head else b"") + data + (TAIL if head else b""))
    try:
        read(p)
    except AlignCheckError:
        pass


def _resolved(text: str, keep: int) -> str:
    """The text with each git conflict resolved to its first (0) or second (1) side."""
    out, side = [], None
    for line in text.split("\n"):
        if line.startswith("<<<<<<< "):
            side = 0
        elif line == "=======" and side is not None:
            side = 1
        elif line.startswith(">>>>>>> "):
            side = None
        elif side is None or side == keep:
            out.append(line)
    return "\n".join(out)


def test_both_sides_of_the_conflicted_12d_3_read_alike(write):
    """12d_3 resolved either way: one side nests the segments (IfcRelNests) and types the radius
    (IFCPOSITIVELENGTHMEASURE(500.)), the other lists them and writes a plain 500.: the same
    profile, +7.413 % -> crest parabola R 500 -> -6.856 % (SOURCES.md)."""
    text = (IFC / "UT_Alignment_12d_3.ifc").read_text()
    sides = [read(write(f"side{k}.ifc", _resolved(text, k))).profiles for k in (0, 1)]
    (a,), (b,) = sides
    assert [v for p in a.pvis for v in p[:4]] == pytest.approx([v for p in b.pvis for v in p[:4]])
    g = build_geometry(a)
    assert [round(100 * s.grade, 3) for s in g.segments] == [7.413, -6.856]
    (curve,) = g.curves
    assert curve.radius_m == pytest.approx(500.0, rel=1e-6) and curve.kind == "crest"


def test_a_horizontal_length_that_is_no_finite_number_gives_no_extent():
    """SegmentLength inf or NaN (RC2 text parses them as floats) is no length: no alignment end."""
    from types import SimpleNamespace

    from alignment_check.readers.ifc.refs import _summed_length

    seg = SimpleNamespace
    assert _summed_length([seg(SegmentLength=100.0), seg(SegmentLength=50.0)]) == 150.0
    assert _summed_length([seg(SegmentLength=100.0), seg(SegmentLength=float("inf"))]) is None
    assert _summed_length([seg(SegmentLength=float("nan"))]) is None


@pytest.mark.parametrize("token", ["1.#INF", "-1.#IND", "1.#QNAN", "1e400", "12.5.3"])
@pytest.mark.parametrize("name,entity", [
    ("UT_Georeferencing_Alignment_Tin_12d_1_Map_Coords_1.ifc", "#119"),  # a vertical segment
    ("UT_Alignment_12d_7.ifc", "#29"),  # a horizontal segment
])
def test_a_value_ifcopenshell_cannot_lex_fails_the_file_naming_it(tmp_path, run_json, name, entity, token):
    """The fourth trial: MSVC's infinity (1.#INF) or 12.5.3 in one segment made IfcOpenShell stop
    reading there: three of five alignments, the units and the links after it vanished, named
    nowhere (the report said 2 profiles, 1 failed), or a false "no IfcAlignmentVertical". The file
    now fails, naming the value and its line."""
    text = (IFC / name).read_text()
    start = text.index(f"\n{entity} = ") + 1
    line = text.count("\n", 0, start) + 1
    end = text.index(";", start)
    head, args = text[start:end].split("(", 1)
    parts = args.rsplit(")", 1)[0].split(", ")
    number = next(i for i, p in enumerate(parts) if re.fullmatch(r"-?\d+\.\d+", p))  # its first plain number
    parts[number] = token
    bad = tmp_path / name
    bad.write_text(text[:start] + head + "(" + ", ".join(parts) + ")" + text[end:])
    code, rep, _ = run_json(bad)
    assert code == 2
    (f,) = rep["files"]
    assert f["status"] == "failed" and not f["profiles"]
    assert f["error"] == (f"line {line}: not valid STEP: the value '{token}' cannot be read (IfcOpenShell "
                          "stops reading there: every instance after it would be lost)")
