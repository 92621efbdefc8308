"""``aligncheck suggest`` (issue #28), the rest: ``--out FIXED.ifc`` (the suggestion written into
the IFC file's vertical segments through IfcOpenShell: the written file opens in IfcOpenShell,
reads back as the suggested grade line, its PVIs within 1 mm, with no error, and every instance
that is not a vertical segment is as it was, entity by entity and byte for byte), ``--fixed`` on
a profile in feet, the workbook sheet of changes, cut and fill against the ground line and the
third stage that prefers the grade line nearer the ground."""

from __future__ import annotations

import re

import pytest
from conftest import CORPUS

import alignment_check
from alignment_check import geometry, readers
from alignment_check.errors import AlignCheckError

IFC = CORPUS / "ifc"


def _open(path):
    """The file in IfcOpenShell as the reader opens it (RC2 read as IFC4X3_ADD2)."""
    import ifcopenshell

    text = path.read_text(encoding="latin-1")
    text = re.sub(r"FILE_SCHEMA\s*\(\s*\('[^']*'\)\)", "FILE_SCHEMA(('IFC4X3_ADD2'))", text)
    return ifcopenshell.file.from_string(text)


def _instances(text: str) -> dict[int, str]:
    """Each instance's text by its id (whitespace as written)."""
    return {
        int(m.group(1)): m.group(0)
        for m in re.finditer(r"^#(\d+)\s*=.*?;\s*$", text, re.M)
    }


def _suggest(src, out, **kw):
    return alignment_check.suggest(src, ruleset="jtg", design_speed_kmh=30, out=out, **kw)


def _assert_round_trip(res, out):
    assert res.exit_code == 0 and res.written == str(out)
    (back,) = readers.read(str(out)).profiles
    want, got = geometry.build(res.suggestion.profile), geometry.build(back)
    assert len(want.pvis) == len(got.pvis)
    for a, b in zip(want.pvis, got.pvis):
        assert abs(a.station_m - b.station_m) <= 1e-3 and abs(a.elevation_m - b.elevation_m) <= 1e-3
        assert abs(a.length_in_m + a.length_out_m - b.length_in_m - b.length_out_m) <= 1e-3
    report = alignment_check.check(out, ruleset="jtg", design_speed_kmh=30).to_dict()
    assert report["summary"]["errors"] == 0


@pytest.mark.parametrize("name", ["UT_Alignment_12d_7.ifc", "UT_Alignment_12d_6.ifc"])
def test_ifc_out_changes_only_the_vertical_segments_and_reads_back_as_suggested(tmp_path, name):
    """12d's crest (R 75) and sag (R 110), parabolas in _7, true circles in _6: at 30 km/h they
    break MLS, VC-R, VC-L...; the suggestion lengthens the crest and makes the sag's PVI
    collinear (its segment removed, the tangent before it reaching to the PVI)."""
    src = IFC / name
    out = tmp_path / "fixed.ifc"
    res = _suggest(src, out)
    assert res.suggestion.before.errors > 0
    _assert_round_trip(res, out)
    before, after = _open(src), _open(out)
    segments = {e.id() for e in before.by_type("IfcAlignmentVerticalSegment")}
    for e in before:
        if e.id() not in segments:
            assert after.by_id(e.id()).to_string() == e.to_string()
    gone = {e.id() for e in before.by_type("IfcAlignmentVerticalSegment")} - {
        e.id() for e in after.by_type("IfcAlignmentVerticalSegment")}
    assert gone == {39}  # the sag's segment, merged into the tangent before it
    assert len(list(after)) == len(list(before)) - 1
    kinds = {e.PredefinedType for e in after.by_type("IfcAlignmentVerticalSegment")}
    assert kinds <= {"CONSTANTGRADIENT", "PARABOLICARC", "CIRCULARARC"}
    if "_6" in name:  # circles stay circles
        assert "CIRCULARARC" in kinds and "PARABOLICARC" not in kinds
    old_text, new_text = src.read_text(), out.read_text()
    old, new = _instances(old_text), _instances(new_text)
    assert old_text.split("DATA;")[0] == new_text.split("DATA;")[0]  # the header as it was
    assert {i: t for i, t in old.items() if i not in segments | {35}} == {
        i: t for i, t in new.items() if i not in segments | {35}
    }
    assert new[35] == old[35].replace("#38, #39, #40", "#38, #40")  # the list, as it was written


def test_a_curve_the_file_has_no_segment_for_is_a_new_listed_segment(tmp_path):
    """Two tangents meeting at a 2 % → 4 % kink (12d_7 cut down to two segments): VC-L wants a
    25 m curve at 30 km/h. The tangents are shortened and a new PARABOLICARC instance, numbered
    after the file's last, is listed between them in the RC2 vertical's segment list (written
    as the file writes the list: ", " between)."""
    text = (IFC / "UT_Alignment_12d_7.ifc").read_text()
    text = re.sub(r"^#3[89] = .*\n|^#40 = .*\n", "", text, flags=re.M)
    text = text.replace("(#36, #37, #38, #39, #40)", "(#36, #37)")
    text = re.sub(
        r"^#36 = .*$",
        "#36 = IFCALIGNMENTVERTICALSEGMENT($, $, 0., 100., 10., 0.02, 0.02, $, "
        ".CONSTANTGRADIENT.);",
        text,
        flags=re.M,
    )
    text = re.sub(
        r"^#37 = .*$",
        "#37 = IFCALIGNMENTVERTICALSEGMENT($, $, 100., 83.7136, 12., 0.04, 0.04, $, "
        ".CONSTANTGRADIENT.);",
        text,
        flags=re.M,
    )
    src = tmp_path / "kink.ifc"
    src.write_text(text)
    out = tmp_path / "fixed.ifc"
    res = _suggest(src, out)
    assert {f.code for f in res.suggestion.before.findings if f.severity == "error"} == {"VC-L"}
    _assert_round_trip(res, out)
    after = _open(out)
    segs = after.by_type("IfcAlignmentVerticalSegment")
    kinds = [s.PredefinedType for s in segs]
    assert kinds == ["CONSTANTGRADIENT", "CONSTANTGRADIENT", "PARABOLICARC"]
    new = max(s.id() for s in segs)
    assert new > 37 and f"(#36, #{new}, #37)" in out.read_text()  # as the file writes lists
    curve = after.by_id(new)
    assert curve.StartDistAlong == pytest.approx(100 - curve.HorizontalLength / 2)
    assert curve.RadiusOfCurvature == pytest.approx(curve.HorizontalLength / 0.02)


def test_a_file_with_a_gradient_curve_is_refused_and_nothing_written(tmp_path):
    """UT_LinearPlacement_3 carries an IfcGradientCurve (the geometric form the chevron signs are
    placed on): rewriting the segments alone would leave it disagreeing, so nothing is written."""
    src = CORPUS / "ifc" / "UT_LinearPlacement_3_geometrygym.ifc"
    out = tmp_path / "fixed.ifc"
    with pytest.raises(AlignCheckError, match="IfcGradientCurve"):
        alignment_check.suggest(src, ruleset="jtg", design_speed_kmh=20, out=out)
    assert not out.exists()


def test_fixed_points_of_a_profile_in_feet_are_metres_and_hold(tmp_path):
    """--fixed is in metres (the interface) whatever the profile's unit: Civil 3D's sample road
    is in feet (PVI 10+48.21 = 1048.21 ft = 319.494 m). A plain station and a K station are
    metres, a 100-ft station (the notation the file's drawings use) is feet: all three name the
    same point; the elevation 106.9 and the tolerance are metres, and the suggestion holds them."""
    from alignment_check.suggest.fixed import read_fixed
    from alignment_check.suggest.solve import elevation_at

    src = CORPUS / "landxml_road_sample.xml"
    (prof,) = readers.read(str(src)).profiles
    assert prof.stationing.notation == "100ft"
    fixed = tmp_path / "fixed.csv"
    stations = []
    for station in ("319.494408", "K0+319.494408", "10+48.21"):
        fixed.write_text(f"station,elevation,tolerance\n{station},106.9,0.01\n")
        (fp,) = read_fixed(str(fixed), prof.stationing)
        assert (fp.elevation_m, fp.tolerance_m) == (106.9, 0.01)
        stations.append(fp.station_m)
    assert max(stations) - min(stations) < 1e-6 and abs(stations[0] - 1048.21 * 0.3048) < 1e-6
    res = alignment_check.suggest(src, ruleset="jtg", design_speed_kmh=100, fixed=fixed)
    assert res.exit_code == 0
    after = res.suggestion.after
    assert abs(elevation_at(after.geometry.pieces, stations[0]) - 106.9) <= 0.01 + 1e-9


def _cells(path):
    import openpyxl

    ws = openpyxl.load_workbook(path).worksheets[0]
    return ws.title, [list(row) for row in ws.iter_rows(values_only=True)]


def test_the_workbook_sheet_of_changes_in_both_languages(tmp_path, capsys):
    """--out CHANGES.xlsx (the workbook option of the other commands; given twice with the
    profile): the changes as the JSON gives them, the before/after summaries, in Chinese under
    --lang zh."""
    import json

    from alignment_check.cli import main
    from conftest import SAMPLES

    src = str(SAMPLES / "huashan-scenic.xml")
    book, fixed = tmp_path / "changes.xlsx", tmp_path / "fixed.xml"
    args = ["suggest", src, "--ruleset", "jtg", "--out", str(book), "--out", str(fixed)]
    assert main([*args, "--format", "json"]) == 0
    said = capsys.readouterr()
    doc = json.loads(said.out)
    assert f"workbook written to {book}" in said.err
    assert fixed.is_file() and doc["written"] == str(fixed)
    title, rows = _cells(book)
    assert title == "Changes"
    head = rows.index(["No.", "PVI station", "Elevation old m", "Elevation new m", "Level shift m",
                       "Curve length old m", "Curve length new m", "Clears"])
    table = rows[head + 1:]
    assert len(table) == len(doc["changes"])
    for row, c in zip(table, doc["changes"]):  # as the text shows them: to the mm
        assert row[1] == c["pvi_display"] and row[2:4] == [round(z, 3) for z in c["elevation_m"]]
        assert row[5:7] == [round(v, 3) for v in c["curve_length_m"]]
        assert row[7] == ", ".join(c["clears"])
    errors = next(r for r in rows if r[0] == "Errors")
    assert errors[1:3] == [doc["before"]["errors"], doc["after"]["errors"]]
    assert ["File", src] == rows[2][:2]
    assert main([*args[:-2], "--lang", "zh", "-q"]) == 0
    capsys.readouterr()
    title, rows = _cells(book)
    assert title == "修改建议" and any(r[:3] == ["序号", "变坡点桩号", "原高程 m"] for r in rows)


def test_the_workbook_of_an_infeasible_case_lists_what_conflicts(tmp_path, capsys):
    from alignment_check.cli import main
    from conftest import SAMPLES

    fixed = tmp_path / "fixed.csv"
    fixed.write_text("station,elevation,tolerance\nK0+950,1300.0,0.01\n")
    book = tmp_path / "changes.xlsx"
    code = main(["suggest", str(SAMPLES / "huashan-scenic.xml"), "--ruleset", "jtg", "--fixed",
                 str(fixed), "--out", str(book), "-q"])
    capsys.readouterr()
    assert code == 1
    _, rows = _cells(book)
    head = rows.index(["No.", "Rule", "From", "To", "Must give", "Unit", "What it needs"])
    assert any(r[1] == "fixed" and r[2] == "K0+950.000" for r in rows[head + 1:])
    # each conflict's sentence, as the text says it (the second trial: the sheet kept only the
    # number, so two LSL "m" rows meant different things)
    needs = [r[6] for r in rows[head + 1:] if len(r) > 6 and r[6]]
    assert needs and all(n.startswith(("LSL ", "MLS ", "LSL-SUM ", "fixed point ", "shift cap "))
                         for n in needs)


def test_cut_and_fill_areas_closed_form_and_against_a_fine_sampling():
    """A level line at 10 m over ground rising 9 → 11 m in 100 m: cut = fill = ½·50·1 = 25 m²;
    the parabola z = x²/2000 over flat ground: fill = ∫₀¹⁰⁰ x²/2000 dx = 166.667 m². On Civil 3D's
    road (ground from its ProfSurf) the suggestion's areas agree with a 1 cm sampling of both
    lines to 0.1 %."""
    import numpy as np

    from alignment_check.model import Ground, Piece
    from alignment_check.suggest.ground import cut_fill
    from alignment_check.suggest.render import ground

    assert cut_fill([Piece(0, 100, 10, 0, 0)], Ground((0, 100), (9, 11))) == pytest.approx((25, 25))
    assert cut_fill([Piece(0, 100, 0, 0, 0.001)], Ground((0, 100), (0, 0))) == pytest.approx(
        (0, 1e6 / 6000)
    )
    res = alignment_check.suggest(CORPUS / "landxml_road_sample.xml", ruleset="jtg",
                                  design_speed_kmh=100)
    s = res.suggestion
    g = s.before.ground
    cf = ground(s)
    for k, report in enumerate((s.before, s.after)):
        pieces = report.geometry.pieces
        lo, hi = max(g.station_m[0], pieces[0].start_m), min(g.station_m[-1], pieces[-1].end_m)
        x = np.linspace(lo, hi, int((hi - lo) / 0.01) + 1)
        design = np.array([next(p for p in pieces if p.start_m <= v <= p.end_m).elevation_at(v)
                           for v in x])
        d = design - np.interp(x, g.station_m, g.elevation_m)
        fill = np.trapezoid(np.maximum(d, 0), x)
        cut = np.trapezoid(np.maximum(-d, 0), x)
        assert cf["cut_m2"][k] == pytest.approx(cut, rel=1e-3, abs=0.01)
        assert cf["fill_m2"][k] == pytest.approx(fill, rel=1e-3, abs=0.01)
    assert res.to_dict()["ground"] == cf


def test_with_a_ground_line_the_split_of_a_free_change_goes_nearer_the_ground():
    """A 9 % slope from the start (PVI 200 must drop 4 m: the largest shift) and an 8.5 % slope
    600-800 whose fix can be shared between PVI 600 (up) and PVI 800 (down) at the same summed
    shift. A ground line with a dip around 800 takes it all at 800 (down), one with a bump
    around 600 all at 600 (up); the largest and the summed shift stay the least (the ground
    only chooses among equal changes, to GROUND_TIE_M), the area between the line and the
    ground is no larger than the groundless answer's, a change the ground chose says so
    (``cut/fill``), and the suggestion re-checks clean."""
    from dataclasses import replace

    import numpy as np

    from alignment_check import pipeline
    from alignment_check import ruleset as rs_mod
    from alignment_check.model import PVI, Ground, Profile
    from alignment_check.suggest.ground import cut_fill
    from alignment_check.suggest.nearer import GROUND_TIE_M
    from alignment_check.suggest.solve import suggest_profile

    rs, opts = rs_mod.load("jtg"), pipeline.Options()
    pts = [(0, 100), (200, 118), (400, 120), (600, 122), (800, 139), (1000, 141), (1200, 143)]
    curves = [0, 100, 100, 100, 100, 100, 0]
    prof = Profile("generated", "A", "FG", tuple(PVI(x, z, c / 2, c / 2)
                                                 for (x, z), c in zip(pts, curves)),
                   design_speed_kmh=40)
    free = suggest_profile(prof, rs, opts)

    def line(x):
        return float(np.interp(x, [p[0] for p in pts], [p[1] for p in pts]))

    dip = [0, 200, 400, 600, 700, 800, 900, 1000, 1200]
    bump = [0, 200, 400, 500, 600, 700, 800, 1000, 1200]
    cases = [
        (Ground(tuple(dip), tuple(line(x) - 5 * (700 <= x <= 900) for x in dip), "dip"), 800, -1),
        (Ground(tuple(bump), tuple(line(x) + 5 * (500 <= x <= 700) for x in bump), "bump"), 600, 1),
    ]
    chose = 0
    for ground, moved, sign in cases:
        sg = suggest_profile(replace(prof, ground=ground), rs, opts)
        assert sg.feasible and abs(sg.max_shift_m - free.max_shift_m) <= 1e-4
        assert sg.total_shift_m <= free.total_shift_m + GROUND_TIE_M + 1e-6
        shift = {c.pvi_m: c.elevation_m[1] - c.elevation_m[0] for c in sg.changes}
        other = 600 if moved == 800 else 800
        assert sign * shift[moved] > 2.5 and abs(shift.get(other, 0.0)) < 1e-9
        free_shift = {c.pvi_m: c.elevation_m[1] - c.elevation_m[0] for c in free.changes}
        chosen = abs(free_shift.get(moved, 0.0) - shift[moved]) > 1e-3
        assert ("cut/fill" in next(c for c in sg.changes if c.pvi_m == moved).why) == chosen
        chose += chosen
        assert not [f for f in pipeline.check_profile(sg.profile, rs, opts).findings
                    if f.severity == "error"]
        area = sum(cut_fill(sg.after.geometry.pieces, ground))
        assert area <= sum(cut_fill(free.after.geometry.pieces, ground)) + 1e-6
    assert chose == 1  # the groundless answer is one of the two; the other is the ground's


def test_radii_are_signed_as_the_file_signs_them():
    """12d and Novapoint write every radius positive (crest and sag): a curve that turns from
    crest to sag stays positive. A file with a negative radius on a sag signs sags negative."""
    from types import SimpleNamespace as E

    from alignment_check.suggest.ifcwrite import Seg, _convention, _sign

    crest = E(RadiusOfCurvature=400.0, PredefinedType="PARABOLICARC", StartGradient=0.005,
              EndGradient=-0.02)
    sag = Seg("PARABOLICARC", 0, 20, 0, -0.04, -0.005, 600.0)
    assert _sign(_convention([crest]), sag) == 1.0
    signed = E(RadiusOfCurvature=-300.0, PredefinedType="PARABOLICARC", StartGradient=-0.02,
               EndGradient=0.01)
    assert _sign(_convention([crest, signed]), sag) == -1.0
    assert _sign(_convention([signed]), Seg("PARABOLICARC", 0, 20, 0, 0.02, -0.01, 600.0)) == 1.0


def test_the_api_writes_the_workbook_too(tmp_path):
    from conftest import SAMPLES

    book = tmp_path / "changes.xlsx"
    res = alignment_check.suggest(SAMPLES / "huashan-scenic.xml", ruleset="jtg", workbook=book,
                                  lang="zh")
    assert res.exit_code == 0 and _cells(book)[0] == "修改建议"
    from alignment_check.errors import UsageError

    with pytest.raises(UsageError, match="xlsx"):  # a ValueError before #23 (trial 11)
        alignment_check.suggest(SAMPLES / "huashan-scenic.xml", workbook=tmp_path / "x.csv")


def test_a_zero_length_segment_stays_where_it_was(tmp_path):
    """A layout ending in a zero-length segment (as ADD2 ends every layout) and one between two
    segments: each is kept, at the end of the segment before it, with that one's gradient."""
    text = (IFC / "UT_Alignment_12d_7.ifc").read_text()
    end = 115.070225930507 + 68.6434193760125
    z_end = 0.711622812543136 + 6.25012469730128e-2 * 68.6434193760125
    text = text.replace("(#36, #37, #38, #39, #40)", "(#36, #41, #37, #38, #39, #40, #42)")
    text = text.replace("ENDSEC;\nEND-ISO", (
        "#41 = IFCALIGNMENTVERTICALSEGMENT($, $, 70.3100530541009, 0., 3.0801796240901, "
        "7.41263910362581E-2, 7.41263910362581E-2, $, .CONSTANTGRADIENT.);\n"
        f"#42 = IFCALIGNMENTVERTICALSEGMENT($, $, {end!r}, 0., {z_end!r}, 6.25012469730128E-2, "
        "6.25012469730128E-2, $, .CONSTANTGRADIENT.);\nENDSEC;\nEND-ISO"))
    src = tmp_path / "zeros.ifc"
    src.write_text(text)
    out = tmp_path / "fixed.ifc"
    res = _suggest(src, out)
    _assert_round_trip(res, out)
    after = _open(out)
    first, zero, curve = (after.by_id(i) for i in (36, 41, 37))
    assert zero.HorizontalLength == 0 and curve.HorizontalLength > 0
    assert zero.StartDistAlong == pytest.approx(first.StartDistAlong + first.HorizontalLength)
    assert zero.StartDistAlong == pytest.approx(curve.StartDistAlong)
    last = after.by_id(42)
    assert last.HorizontalLength == 0 and last.StartDistAlong == pytest.approx(end, abs=1e-6)
    assert last.StartHeight == pytest.approx(res.suggestion.profile.pvis[-1].elevation_m, abs=1e-6)


ADD2_KINK = """ISO-10303-21;
HEADER;
FILE_DESCRIPTION(('ViewDefinition [Alignment-basedView]'),'2;1');
FILE_NAME('kink-add2.ifc','2026-12-22T00:00:00',(''),(''),'aligncheck test','aligncheck test','');
FILE_SCHEMA(('IFC4X3_ADD2'));
ENDSEC;
DATA;
#1=IFCPROJECT('0YvctVUKr0kugbFTf53O9L',$,'P',$,$,$,$,(#14),#9);
#9=IFCUNITASSIGNMENT((#10));
#10=IFCSIUNIT(*,.LENGTHUNIT.,$,.METRE.);
#14=IFCGEOMETRICREPRESENTATIONCONTEXT($,'Model',3,1.E-6,#16,$);
#16=IFCAXIS2PLACEMENT3D(#17,$,$);
#17=IFCCARTESIANPOINT((0.,0.,0.));
#26=IFCALIGNMENT('34Dz5xq4DDggI$Z3npg3oa',$,'A',$,$,$,$,$);
#27=IFCRELAGGREGATES('2$rjVQ4vH2pPczVl44IHbH',$,$,$,#1,(#26));
#35=IFCALIGNMENTVERTICAL('0BoqVrJALCiOIbFIvJPa6L',$,'V',$,$,$,$);
#28=IFCRELNESTS('1N2zlDRX17WvmZlqOPCij2',$,$,$,#26,(#35));
#50=IFCRELNESTS('0GNhYFugz4Gh44$8$Fqko$',$,$,$,#35,(#51,#52,#53));
#51=IFCALIGNMENTSEGMENT('3E$tla2_HEjwuYtnE$6PY3',$,$,$,$,$,$,#36);
#52=IFCALIGNMENTSEGMENT('3urAc_nzz8NQSN_mifiGIX',$,$,$,$,$,$,#37);
#53=IFCALIGNMENTSEGMENT('2LJesmETv6W9jWXnI$q1Aj',$,$,$,$,$,$,#38);
#36=IFCALIGNMENTVERTICALSEGMENT($,$,0.,100.,10.,0.02,0.02,$,.CONSTANTGRADIENT.);
#37=IFCALIGNMENTVERTICALSEGMENT($,$,100.,83.7136,12.,0.04,0.04,$,.CONSTANTGRADIENT.);
#38=IFCALIGNMENTVERTICALSEGMENT($,$,183.7136,0.,15.348544,0.04,0.04,$,.CONSTANTGRADIENT.);
ENDSEC;
END-ISO-10303-21;
"""


def test_an_add2_file_nests_the_new_curve_in_a_new_alignment_segment(tmp_path):
    """IFC4X3_ADD2 (written here: the corpus has no ADD2 vertical without a gradient curve): the
    vertical nests IfcAlignmentSegments whose DesignParameters are the segments, the layout ends
    in a zero-length one. The 2 % → 4 % kink's new 25 m curve becomes a new
    IfcAlignmentSegment (a new GlobalId) nested between the two tangents'; the rest unchanged."""
    import ifcopenshell

    src = tmp_path / "kink.ifc"
    src.write_text(ADD2_KINK)
    out = tmp_path / "fixed.ifc"
    res = _suggest(src, out)
    _assert_round_trip(res, out)
    before, after = ifcopenshell.open(str(src)), ifcopenshell.open(str(out))
    (nest,) = [
        r for r in after.by_type("IfcRelNests") if r.RelatingObject.is_a("IfcAlignmentVertical")
    ]
    kinds = [o.DesignParameters.PredefinedType for o in nest.RelatedObjects]
    assert kinds == ["CONSTANTGRADIENT", "PARABOLICARC", "CONSTANTGRADIENT", "CONSTANTGRADIENT"]
    new = nest.RelatedObjects[1]
    assert new.id() > 53 and new.GlobalId not in {e.GlobalId for e in before.by_type("IfcRoot")}
    assert nest.RelatedObjects[3].DesignParameters.HorizontalLength == 0
    changed = {36, 37, 50}  # the two tangents and the nest
    for e in before:
        if e.id() not in changed:
            assert after.by_id(e.id()).to_string() == e.to_string()


def test_a_segment_with_a_representation_is_refused(tmp_path):
    """An IfcAlignmentSegment with a Representation (its geometry) would disagree with new
    segment parameters: refused, nothing written."""
    src = tmp_path / "kink.ifc"
    src.write_text(ADD2_KINK.replace("'3urAc_nzz8NQSN_mifiGIX',$,$,$,$,$,$,#37",
                                     "'3urAc_nzz8NQSN_mifiGIX',$,$,$,$,$,#60,#37").replace(
        "ENDSEC;\nEND-ISO", "#60=IFCPRODUCTDEFINITIONSHAPE($,$,());\nENDSEC;\nEND-ISO"))
    out = tmp_path / "fixed.ifc"
    with pytest.raises(AlignCheckError, match="IfcAlignmentSegment #52 has a geometric"):
        _suggest(src, out)
    assert not out.exists()


def test_nothing_to_change_writes_the_ifc_file_as_it_was(tmp_path):
    """VESTRA's file (a tangent written ``.LINE.``, a literal the schema lacks, its EndGradient
    unset) has no error: the fixed file is the file byte for byte, the tangent not rewritten as
    a CONSTANTGRADIENT one in passing (review, 2026-12-22)."""
    src = IFC / "IfcAlignment_IfcCourse_IfcSectionedSolidHorizontel.ifc"
    out = tmp_path / "fixed.ifc"
    res = alignment_check.suggest(src, ruleset="scenic", out=out)
    assert res.exit_code == 0 and not res.suggestion.changes
    assert out.read_bytes() == src.read_bytes()


def test_the_sheet_of_changes_writes_counts_as_whole_numbers(tmp_path):
    """Errors and warnings before/after are counts: number format 0, not 0.000 (review)."""
    import openpyxl

    from conftest import SAMPLES

    book = tmp_path / "changes.xlsx"
    alignment_check.suggest(SAMPLES / "huashan-scenic.xml", ruleset="jtg", workbook=book)
    ws = openpyxl.load_workbook(book).worksheets[0]
    rows = {row[0].value: row for row in ws.iter_rows() if row[0].value in ("Errors", "Warnings",
                                                                             "Cut area m²")}
    for key in ("Errors", "Warnings"):
        assert [c.number_format for c in rows[key][1:3]] == ["0", "0"]
    assert rows["Cut area m²"][1].number_format == "0.0"  # m² to 0.1, as the text shows them


def test_a_warning_the_suggestion_creates_is_named(tmp_path, capsys):
    """Raising K0+795 (−8 % in, +0.4 % out) to ease the −8 % grade flattens the last slope
    from (89.772 − 88.360)/353 = +0.40 % to below JTG's 0.3 % drainage minimum: a DRAIN warning
    the design as given does not have. The text names it under "after", the JSON lists it in
    ``new_warnings``; a warning where the given design had a finding of that code (an error
    eased to a warning) is not new."""
    import json

    from alignment_check.cli import main

    src = tmp_path / "nw.csv"
    src.write_text("station,elevation,radius\n0,100.000,0\n215,100.860,2000\n554,107.640,2000\n"
                   "795,88.360,2000\n1148,89.772,0\n")
    assert main(["suggest", str(src), "--ruleset", "jtg", "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert [(w["code"], w["start_m"], w["end_m"]) for w in doc["new_warnings"]] == [
        ("DRAIN", 795.0, 1148.0)]
    assert main(["suggest", str(src), "--ruleset", "jtg"]) == 0
    assert "new warning DRAIN K0+795.000–K1+148.000" in capsys.readouterr().out
    eased = tmp_path / "eased.csv"
    eased.write_text("station,elevation,radius\n0,100.000,0\n271,101.084,2000\n"
                     "581,107.284,2000\n879,129.634,2000\n1045,116.354,0\n")
    assert main(["suggest", str(eased), "--ruleset", "jtg", "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["after"]["warnings"] == 1 and doc["new_warnings"] == []
