"""LandXML reader: the real corpus files, and tiny inline files for each quirk."""

import pytest

from alignment_check import rules, ruleset
from alignment_check.rules import Context

from alignment_check.errors import InputError
from alignment_check.readers import landxml, read
from alignment_check.geometry import build as build_geometry

from conftest import CORPUS, landxml as lx

FT = 0.3048
USFT = 1200 / 3937


def test_civil3d_feet_trailing_dots_and_speed():
    r = read(CORPUS / "landxml_road_sample.xml")
    (p,) = r.profiles
    assert (p.alignment, p.name) == ("Main Road", "Main Road Layout")
    assert len(p.pvis) == 7
    assert p.pvis[0].station_m == 0.0
    assert p.pvis[1].station_m == pytest.approx(458.2832708594 * FT)
    assert p.pvis[1].elevation_m == pytest.approx(347.203698864483 * FT)
    assert p.pvis[1].curve_length_m == pytest.approx(150 * FT)
    # SpeedStation 60 in an Imperial file is mph.
    assert p.design_speed_kmh == pytest.approx(60 * 1.609344, abs=1e-3)
    assert any(i.code == "SPEED-MPH" for i in r.issues)


def test_openroads_us_survey_feet_bom_offset_start():
    (p,) = read(CORPUS / "PR_Twin_Branch_section_alignment.xml").profiles
    assert p.pvis[0].station_m == pytest.approx(2103.7224673486326 * USFT)
    assert p.alignment_start_m == pytest.approx(2103.7205600000002 * USFT)
    assert [round(x.curve_length_m / USFT, 2) for x in p.pvis[1:5]] == [346.28, 500.0, 400.0, 15.0]
    assert any(i.code == "PROFILE-AFTER-END" for i in p.issues)


def test_inframodel_namespace_circcurves_positive_radii():
    (p,) = read(CORPUS / "TOI-M14334-0000A.XML").profiles
    assert len(p.pvis) == 8
    assert p.pvis[0].station_m == pytest.approx(135.557)
    g = build_geometry(p)
    # Two plain PVIs at the same elevation: a level 11.5 m segment, kept.
    assert g.segments[3].grade == 0.0
    kinds = [c.kind for c in g.curves]
    # Radii are all positive in the file; crest/sag must come from the grades.
    assert kinds == ["crest", "crest", "crest", "sag"]
    assert [c.radius_m for c in g.curves] == [1300, 1300, 5000, 1300]


def test_negative_first_station():
    (p,) = read(CORPUS / "TOI-Y3-0000A.XML").profiles
    assert p.pvis[0].station_m == pytest.approx(-1.544812)
    assert any(i.code == "PROFILE-BEFORE-START" for i in p.issues)
    g = build_geometry(p)
    assert g.curves[0].kind == "sag"


def test_aplitop_grads_metric():
    (p,) = read(CORPUS / "UT-Alignment-Aplitop-1.xml").profiles
    g = build_geometry(p)
    # (372 - 365.8) / 79 and (350.7 - 346) / 40.067, by hand
    assert 100 * g.segments[0].grade == pytest.approx(6.2 / 79 * 100)
    assert 100 * g.segments[2].grade == pytest.approx(4.7 / 40.067 * 100)


def test_subdivision_six_alignments_and_overlaps():
    r = read(CORPUS / "subdivision.xml")
    assert [p.alignment for p in r.profiles] == ["1stave", "2ndave", "3rdave", "4thave", "loop", "mainst"]
    loop = next(p for p in r.profiles if p.alignment == "loop")
    g = build_geometry(loop)
    rs = ruleset.load("jtg")
    ctx = Context(g, 40, rs.between_rows, rs.beyond_last_row, rs.tolerance)
    overlaps = rules.run(rs, ctx, ("VC-OVERLAP",))
    assert len(overlaps) == 2 and overlaps[0].severity == "error"
    # PVIs 478.59 ft (L=150) and 645.42 ft (L=200): the curves take 175 ft of a 166.83 ft tangent
    assert overlaps[0].value == pytest.approx(175 * 0.3048, abs=1e-3)
    assert overlaps[0].limit == pytest.approx(166.83 * 0.3048, abs=1e-3)


def test_units_millimetre_kilometre_and_missing(write):
    mm = write("mm.xml", lx("<PVI>0 100000</PVI><PVI>100000 105000</PVI>", '<Units><Metric linearUnit="millimeter"/></Units>'))
    (p,) = read(mm).profiles
    assert p.pvis[1].station_m == pytest.approx(100.0) and p.pvis[1].elevation_m == pytest.approx(105.0)
    km = write("km.xml", lx("<PVI>0 1</PVI><PVI>1 1.05</PVI>", '<Units><Metric linearUnit="kilometer"/></Units>'))
    assert read(km).profiles[0].pvis[1].station_m == pytest.approx(1000.0)
    none = write("none.xml", lx("<PVI>0 1</PVI><PVI>100 2</PVI>", ""))
    r = read(none)
    assert r.profiles[0].pvis[1].station_m == 100.0
    assert any(i.code == "UNITS-ASSUMED" for i in r.issues)


def test_landxml_2_namespace_unsym_and_ground_only(write):
    body = ('<PVI>0 100</PVI><UnsymParaCurve lengthIn="40" lengthOut="60">300 112</UnsymParaCurve><PVI>600 100</PVI>')
    xml = lx(body, ns="http://www.landxml.org/schema/LandXML-2.0").replace(
        "</Alignments>", '<Alignment name="G"><Profile><ProfSurf name="eg"><PntList2D>0 1 5 2</PntList2D>'
        "</ProfSurf></Profile></Alignment></Alignments>")
    r = read(write("v2.xml", xml))
    (p,) = r.profiles
    assert (p.pvis[1].length_in_m, p.pvis[1].length_out_m) == (40.0, 60.0)
    assert any(i.code == "GROUND-ONLY" and "'G'" in i.message for i in r.issues)


def test_quirks_newline_text_duplicate_pvi_latin1(write):
    body = "<PVI>\n  0. 100.</PVI><PVI>100 102</PVI><PVI>100 102</PVI><PVI>200 101</PVI>"
    path = write("q.xml", lx(body).replace('<?xml version="1.0"?>', '<?xml version="1.0" encoding="ISO-8859-1"?>')
                 .replace('name="A"', 'name="Tie\xe4"'), encoding="latin-1")
    r = read(path)
    (p,) = r.profiles
    assert p.alignment == "Tie\xe4"
    assert [x.station_m for x in p.pvis] == [0.0, 100.0, 200.0]
    assert any(i.code == "PVI-DUPLICATE" for i in p.issues)


def test_duplicate_station_different_elevation_is_error(write):
    r_path = write("d.xml", lx("<PVI>0 100</PVI><PVI>100 102</PVI><PVI>100 103</PVI><PVI>200 101</PVI>"))
    with pytest.raises(InputError, match=r"two PVIs at station K0\+100\.000 "):
        read(r_path)


@pytest.mark.parametrize("content,match", [
    ('<?xml version="1.0"?><!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;">]>'
     '<LandXML><Alignments/></LandXML>', "DTD or entities"),
    ('<?xml version="1.0"?><!DOCTYPE x SYSTEM "http://example.invalid/x.dtd"><LandXML/>', "DTD or entities"),
    ("<LandXML><Alignments><Alignment", "not well-formed"),
    ("<Other/>", "root element is <Other>"),
    ("", "not well-formed"),
])
def test_hostile_xml_refused(write, content, match):
    with pytest.raises(InputError, match=match):
        landxml.read(write("h.xml", content))


def test_bulk_outside_alignments_is_not_kept(write):
    # 100 000 points before the alignment: held whole, ElementTree would need tens of MB;
    # streamed, each point is dropped as it ends.
    import tracemalloc

    points = "".join(f'<CgPoint name="{i}">{i} {i + 1} {i + 2}</CgPoint>' for i in range(100000))
    xml = lx("<PVI>0 100</PVI><PVI>100 101</PVI>").replace("<Alignments>", f"<CgPoints>{points}</CgPoints><Alignments>")
    path = write("big.xml", xml)
    tracemalloc.start()
    r = landxml.read(path)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert len(r.profiles) == 1
    assert peak < 5_000_000, peak


_TRICKY = ('<?xml version="1.0"?>\n<!-- a <Surfaces> in a comment is text --><LandXML xmlns="x">'
           '<?pi <Surfaces>?><![CDATA[<Surfaces>]]><lx:Surfaces xmlns:lx="x" note="a>b"><lx:Surface>'
           '<P>1 2 3</P></lx:Surface></lx:Surfaces  ><Surfaces/><Surfaces >\n<Surface><F>1 2 3</F></Surface>'
           '</Surfaces><Alignments/></LandXML>')
_TRICKY_WITHOUT = ('<?xml version="1.0"?>\n<!-- a <Surfaces> in a comment is text --><LandXML xmlns="x">'
                   '<?pi <Surfaces>?><![CDATA[<Surfaces>]]><lx:Surfaces xmlns:lx="x" note="a>b"></lx:Surfaces  >'
                   '<Surfaces/><Surfaces ></Surfaces><Alignments/></LandXML>')


@pytest.mark.parametrize("size", [1, 2, 3, 5, 8, 64, 1 << 16])
def test_surfaces_are_left_out_before_parsing(size):
    """The surfaces' content goes, whatever the read size; comments, CDATA, processing
    instructions and quoted attributes are passed through as they are."""
    import io

    f = landxml.SkipSurfaces(io.BytesIO(_TRICKY.encode()))
    got = b""
    while chunk := f.read(size):
        got += chunk
    assert got.decode() == _TRICKY_WITHOUT and f.skipped


def test_surface_scan_holds_little_whatever_the_input():
    """Hostile or broken input (an unclosed comment, a huge start tag) is passed on as it
    comes, never gathered whole; a comment start inside CDATA is CDATA."""
    import io

    big = b"x" * 2_000_000
    cases = [(b"<!--" + big, b"<!--" + big, False),
             (b"<Surfaces a='" + big + b"'><P>1</P></Surfaces>", b"<Surfaces a='" + big + b"'><P>1</P></Surfaces>", False),
             (b"<![CDATA[<!--]]><Surfaces><P>1 2 3</P></Surfaces><!-- -->",
              b"<![CDATA[<!--]]><Surfaces></Surfaces><!-- -->", True)]
    for doc, want, skipped in cases:
        f = landxml.SkipSurfaces(io.BytesIO(doc))
        got, held = b"", 0
        while chunk := f.read(16384):
            got += chunk
            held = max(held, len(f._buf))
        assert got == want and f.skipped == skipped and held < 200_000, (doc[:20], held)


def test_tin_surfaces_are_not_parsed_and_a_misleading_one_is(write, monkeypatch):
    pvis = "<PVI>0 100</PVI><PVI>100 101</PVI>"
    surface = '<Surfaces><Surface name="EG"><Definition surfType="TIN"><Pnts><P id="1">0 0 1</P></Pnts></Definition></Surface></Surfaces>'
    plain = landxml.read(write("plain.xml", lx(pvis))).profiles
    # The parser never sees the surface's elements...
    seen = []
    real = landxml._parse

    def spy(fh, path):
        out = real(fh, path)
        seen.append(type(fh).__name__)
        return out
    monkeypatch.setattr(landxml, "_parse", spy)
    with_tin = landxml.read(write("tin.xml", lx(pvis).replace("<Alignments>", surface + "<Alignments>"))).profiles
    assert [p.pvis for p in with_tin] == [p.pvis for p in plain] and seen == ["SkipSurfaces"]
    # ...unless the scan is misled (an end tag in a comment inside it): then the file as it is.
    seen.clear()
    odd = surface.replace('<Pnts>', '<!-- </Surfaces> --><Pnts>')
    r = landxml.read(write("odd.xml", lx(pvis).replace("<Alignments>", odd + "<Alignments>")))
    assert [p.pvis for p in r.profiles] == [p.pvis for p in plain] and seen == ["BufferedReader"]
    # A broken file after a surface: the error's line is the file's own.
    broken = lx(pvis).replace("<Alignments>", surface + "\n\n<Alignments>").replace("</Alignments>", "</Alignment>")
    with pytest.raises(InputError) as e:
        landxml.read(write("broken.xml", broken))
    assert "line 4," in str(e.value)


def test_us_survey_feet_with_ground_decoy_findings(run_json, write):
    """A profile in US survey feet whose metric values are round: grades 4 %, 8.5 % × 500 m,
    −3 %; the ground line (ProfSurf) climbs at 20 % and must not be checked."""
    k = 3937 / 1200  # feet per metre
    design = [(0, 100), (600, 124), (1100, 166.5), (1500, 154.5)]
    pvis = "".join(f"<PVI>{s * k!r} {z * k!r}</PVI>" for s, z in design)
    ground = f'<ProfSurf name="EG"><PntList2D>0 {100 * k} {500 * k} {200 * k} {1500 * k} {300 * k}</PntList2D></ProfSurf>'
    xml = lx(pvis, '<Units><Imperial linearUnit="USSurveyFoot"/></Units>').replace("<Profile>", "<Profile>" + ground)
    path = write("usft.xml", xml)
    (p,) = read(path).profiles
    assert [round(x.station_m, 6) for x in p.pvis] == [0, 600, 1100, 1500]
    for rs, expected in (("scenic", [("LSL", 600, 1100)]), ("jtg", [("MLS", 600, 1100)])):
        code, rep, _ = run_json(path, "--ruleset", rs, "--design-speed", "40")
        got = sorted((f["code"], round(f["start_m"]), round(f["end_m"])) for f in rep["files"][0]["profiles"][0]["findings"]
                     if f["code"] in ("MLS", "LSL"))
        assert got == sorted(expected), rs


def test_station_equation_is_for_display_only(run_json, run, write):
    eq = '<StaEquation staInternal="1000" staBack="1000" staAhead="5000"/>'
    path = write("eq.xml", lx("<PVI>0 100</PVI><PVI>1000 110</PVI><PVI>1400 142</PVI>", extra=eq))
    (p,) = read(path).profiles
    assert p.stationing.equations[0].ahead_m == 5000
    code, rep, _ = run_json(path, "--ruleset", "jtg", "--design-speed", "40")
    seg = rep["files"][0]["profiles"][0]["segments"][1]
    assert (seg["start_m"], seg["end_m"], seg["length_m"]) == (1000.0, 1400.0, 400.0)  # lengths from internal stations
    assert (seg["start_display"], seg["end_display"]) == ("K5+000.000", "K5+400.000")
    code, out, _ = run(path, "--ruleset", "jtg", "--design-speed", "40")
    assert ":K5+000.000–K5+400.000: MLS error 8.00 %" in out


def test_undeclared_latin1_is_read_and_said(write):
    body = "<PVI>0 100</PVI><PVI>100 102</PVI>"
    path = write("l1.xml", lx(body).replace('name="A"', 'name="Tiev\xe4"'), encoding="latin-1")
    r = read(path)
    assert r.profiles[0].alignment == "Tiev\xe4"
    assert any(i.code == "ENCODING-ASSUMED" for i in r.issues)


def test_station_order_error_in_an_imperial_file_names_100ft_stations(write):
    """Reader messages name stations as the file writes them (100-ft stations in feet), the
    internal metres beside them."""
    xml = lx("<PVI>0 100</PVI><PVI>1200 102</PVI><PVI>1150 103</PVI>", '<Units><Imperial linearUnit="foot"/></Units>')
    with pytest.raises(InputError, match=r"station 11\+50\.00 \(350\.520 m\) comes after 12\+00\.00 \(365\.760 m\)"):
        read(write("f.xml", xml))


def _two_fg(first: str, second: str) -> str:
    """An alignment 'A' of two <Profile>s (their attributes given), each with a ProfAlign "FG"."""
    fg = '<ProfAlign name="FG"><PVI>0 100</PVI><PVI>1000 {0}</PVI></ProfAlign>'
    return ('<?xml version="1.0"?><LandXML xmlns="http://www.landxml.org/schema/LandXML-1.2" version="1.2">'
            '<Units><Metric linearUnit="meter"/></Units><Alignments><Alignment name="A" staStart="0" length="1000">'
            f'<Profile {first}>{fg.format(110)}</Profile><Profile {second}>{fg.format(190)}</Profile>'
            '</Alignment></Alignments></LandXML>')


@pytest.mark.parametrize("first, second, names", [
    ('name="P1"', 'name="P2"', ["FG (P1)", "FG (P2)"]),   # by their <Profile>'s names
    ("", 'name="P2"', ["FG (1)", "FG (2)"]),             # one unnamed: in the file's order
    ('name="P"', 'name="P"', ["FG (1)", "FG (2)"]),       # the same name: in the file's order
])
def test_two_profiles_each_with_a_profalign_fg_are_told_apart(write, first, second, names):
    """#23 (second look, B): both were reported as "A/FG", the lines not told apart."""
    r = read(write("two.xml", _two_fg(first, second)))
    assert [p.name for p in r.profiles] == names
    assert [p.pvis[-1].elevation_m for p in r.profiles] == [110, 190]
    (note,) = [i for i in r.issues if i.code == "PROFILE-NAME-SHARED"]
    assert note.message == (f"2 design profiles of the alignment are named 'FG': reported as '{names[0]}', "
                            f"'{names[1]}' (--alignment ALIGNMENT/PROFILE picks one by that name)")
    assert note.location == "Alignment[A]" and note.severity == "info"


def test_alignment_picks_one_of_two_profiles_of_the_same_name(run_json, write):
    path = write("two.xml", _two_fg('name="P1"', 'name="P2"'))
    _, doc, _ = run_json(path, "--alignment", "A/FG (P2)")
    (prof,) = doc["files"][0]["profiles"]
    assert prof["profile"] == "FG (P2)"
    _, doc, _ = run_json(path)
    assert [p["profile"] for p in doc["files"][0]["profiles"]] == ["FG (P1)", "FG (P2)"]
