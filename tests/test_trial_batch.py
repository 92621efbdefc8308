"""A new user's trial of batches and options (eighth session): manifests' columns, options asked
for that do not apply, the rulesets and the default speed said in the default text, rows of
one file told apart, and the small words (an empty folder, "1 profile(s)", one curve longer
than its tangent; a closed pipe: tests/test_hostile.py, tests/test_zh_trial.py)."""

from __future__ import annotations

import shutil

import pytest

from conftest import SAMPLES
from test_ruleset import BASE

HUASHAN = SAMPLES / "huashan-scenic.xml"
BAD = SAMPLES.parent / "tests" / "data" / "bad"
#: the trial's steep.csv: a 15 % grade, no speed in the file
STEEP = "station,elevation,curve length\n0,1000,0\n200,1002,100\n900,1107,100\n1200,1110,0\n"
COLUMNS = ("path, file, 文件, 路径, design speed, design_speed, speed, design_speed_kmh, "
           "设计速度, ruleset, 规则集, alignment, 路线")


def _manifest(tmp_path, text: str):
    shutil.copy(HUASHAN, tmp_path / "h.xml")
    path = tmp_path / "m.csv"
    path.write_text(text, encoding="utf-8")
    return path


def _steep(tmp_path):
    path = tmp_path / "steep.csv"
    path.write_text(STEEP)
    return path


def _has(lines, part: str) -> bool:
    return any(part in ln for ln in lines)


# --- 1: a misspelt manifest column is a usage error -----------------------------------------

@pytest.mark.parametrize("header,bad", [("path,design speed,rulset", "rulset"),
                                        ("path,design speed,ruleset,alignement", "alignement")])
def test_an_unknown_manifest_column_is_a_usage_error_naming_it(run, tmp_path, header, bad):
    m = _manifest(tmp_path, f"{header}\nh.xml,60,jtg,Nope\n")
    code, out, err = run("--manifest", m)
    assert (code, out) == (2, "")
    assert err.strip() == (f"aligncheck: --manifest {m}: unknown column {bad!r} in the header "
                           f"(allowed: {COLUMNS})")
    code, _, err = run("--manifest", m, "--lang", "zh")
    assert (code, err.strip()) == (2, f"aligncheck：--manifest {m}：表头中有未知的列 {bad!r}"
                                      f"（允许：{COLUMNS}）")


def test_a_manifest_field_named_twice_is_a_usage_error(run, tmp_path):
    m = _manifest(tmp_path, "path,file\nh.xml,h.xml\n")
    code, _, err = run("--manifest", m)
    assert code == 2
    assert err.strip() == (f"aligncheck: --manifest {m}: columns 'path' and 'file' name the same "
                           "field")


def test_empty_header_cells_and_every_alias_are_read(run_json, tmp_path):
    m = _manifest(tmp_path, "文件,设计速度,规则集,路线,\nh.xml,60,jtg,Scenic-A,\n")
    code, doc, _ = run_json("--manifest", m)
    assert code == 1 and doc["files"][0]["ruleset"] == "jtg"
    assert doc["files"][0]["profiles"][0]["design_speed_kmh"] == 60


# --- 2: options asked for that do not apply, said in the default text -----------------------

def test_a_truck_not_run_is_said_without_verbose(run, tmp_path):
    args = (_steep(tmp_path), "--ruleset", "jtg", "--truck", "--design-speed", "40")
    _, out, _ = run(*args)
    assert _has(out.splitlines(), ": info: TRUCK-NOT-RUN: the design truck cn-six-axle-49t is not "
                                  "run at 40 km/h")
    _, out, _ = run(*args, "--lang", "zh")
    assert _has(out.splitlines(), ": 提示: TRUCK-NOT-RUN: 设计货车 cn-six-axle-49t 未在 40 km/h "
                                  "下仿真")


def test_an_allowance_not_used_is_said_by_default_other_notes_stay_in_verbose(run, tmp_path):
    args = (_steep(tmp_path), "--ruleset", "jtg", "--reconstruction", "--design-speed", "60")
    _, out, _ = run(*args)
    lines = out.splitlines()
    assert _has(lines, ": info: RULE-NOTE: the reconstruction allowance (--reconstruction) does "
                       "not apply at 60 km/h (it applies at 40, 30, 20 km/h): not used")
    assert not _has(lines, "no horizontal alignment") and not _has(lines, "SIGHT-SCOPE")  # -v only
    _, out, _ = run(*args, "-v")
    assert _has(out.splitlines(), "no horizontal alignment")


def test_no_simulation_and_snow_ice_not_applied_are_said(run, run_json, tmp_path):
    _, out, _ = run(_steep(tmp_path), "--no-simulation", "--snow-ice")
    lines = out.splitlines()
    assert _has(lines, ": info: SIMULATION-OFF: --no-simulation: no vehicle is run, so the "
                       "simulation rules (IVL, MVL) are not checked")
    assert _has(lines, "(--snow-ice) is not used: no superelevation, so no composite grade is "
                       "checked")
    _, out, _ = run(_steep(tmp_path), "--no-simulation", "--lang", "zh")
    assert _has(out.splitlines(), "SIMULATION-OFF: --no-simulation：未进行车辆仿真，故不检查"
                                  "仿真规则（IVL, MVL）")
    # JTG simulates nothing unless asked: nothing to say there
    _, doc, _ = run_json(_steep(tmp_path), "--no-simulation", "--ruleset", "jtg")
    assert "SIMULATION-OFF" not in {i["code"] for i in doc["files"][0]["profiles"][0]["issues"]}


# --- 3: the text's summary names the rulesets the JSON does ---------------------------------

def test_a_single_jtg_row_is_named_in_the_text_summary(run, run_json, tmp_path):
    m = _manifest(tmp_path, "path,design speed,ruleset\nh.xml,60,jtg\n")
    _, doc, _ = run_json("--manifest", m)
    assert doc["summary"]["rulesets"] == {"jtg": 1}
    _, out, _ = run("--manifest", m)
    assert out.splitlines()[-1].endswith(" [rulesets: jtg 1 file(s)]")


# --- 4: manifest rows name their line ------------------------------------------------------

ROWS = ("path,design speed,ruleset,alignment\nh.xml,,,\nh.xml,60,jtg,\nmissing.xml,40,jtg,\n"
        "h.xml,40,scenic,NoSuchAlign\n")


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_manifest_failures_name_their_line(run, run_json, tmp_path, jobs):
    m = _manifest(tmp_path, ROWS)
    _, out, _ = run("--manifest", m, "--jobs", jobs, "-q")
    lines = out.splitlines()
    missing = f"{tmp_path}/missing.xml"
    gone = "cannot read: No such file or directory"
    assert f"{missing}: failed: manifest {m}, line 4: {gone}" in lines
    assert (f"{tmp_path}/h.xml [line 5, scenic, 40 km/h]: failed: manifest {m}, line 5: no "
            "alignment named 'NoSuchAlign' (the file has: Scenic-A)") in lines
    _, out, _ = run("--manifest", m, "--jobs", jobs, "-q", "--lang", "zh")
    assert f"{missing}: 失败: 清单文件 {m} 第 4 行：无法读取：文件或文件夹不存在" in \
        out.splitlines()
    _, doc, _ = run_json("--manifest", m, "--jobs", jobs, "-q")
    assert [f["manifest_line"] for f in doc["files"]] == [2, 3, 4, 5]
    assert doc["files"][2]["error"] == f"manifest {m}, line 4: {gone}"


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_rows_of_one_file_are_told_apart(run, tmp_path, jobs):
    m = _manifest(tmp_path, ROWS)
    _, out, _ = run("--manifest", m, "--jobs", jobs, "-q")
    lines, h = out.splitlines(), f"{tmp_path}/h.xml"
    assert any(ln.startswith(f"{h} [line 2, scenic]:Scenic-A:") for ln in lines)
    assert any(ln.startswith(f"{h} [line 3, jtg, 60 km/h]:Scenic-A:") for ln in lines)
    assert not any(ln.startswith(f"{h}:") for ln in lines)
    _, out, _ = run("--manifest", m, "--jobs", jobs, "-q", "--lang", "zh")
    assert any(ln.startswith(f"{h} [第 3 行，jtg，60 km/h]:Scenic-A:") for ln in out.splitlines())


def test_files_not_from_a_manifest_keep_their_lines_and_json(run, run_json):
    _, doc, _ = run_json(HUASHAN)
    assert "manifest_line" not in doc["files"][0]
    _, out, _ = run(HUASHAN, HUASHAN)  # named twice, no manifest: the path as it is
    assert all(ln.startswith(f"{HUASHAN}:") for ln in out.splitlines()[:-1])


# --- 5: the default speed is said --------------------------------------------------------

def test_the_default_speed_is_said_in_the_default_text(run, tmp_path):
    _, out, _ = run(_steep(tmp_path))
    assert any(ln.startswith(f"{tmp_path}/steep.csv:steep: info: SPEED-DEFAULT: no design speed "
                             "given or found: the ruleset default 40 km/h is used (")
               for ln in out.splitlines())
    _, out, _ = run(_steep(tmp_path), "--lang", "zh")
    assert _has(out.splitlines(), "SPEED-DEFAULT: 未给出也未在文件中找到设计速度："
                                  "采用规则集默认值 40 km/h")
    _, out, _ = run(_steep(tmp_path), "--design-speed", "40")
    assert "SPEED-DEFAULT" not in out


# --- 6: the small words ------------------------------------------------------------------

def test_an_empty_folder_is_named(run, tmp_path):
    code, _, err = run(tmp_path)
    assert (code, err.strip()) == (2, f"aligncheck: no input files found in {tmp_path}")


def test_one_curve_longer_than_its_tangent_is_worded_for_one(run):
    _, out, _ = run(BAD / "curve-longer-than-tangent.xml")
    line = next(ln for ln in out.splitlines() if "VC-OVERLAP" in ln)
    assert line.endswith("vertical curve at K0+100.000 (400.0 m) is longer than the tangent "
                         "K0+000.000–K0+100.000: its side on the tangent is 200.0 m, the tangent "
                         "100.0 m (the simulation shortens it to fit)")


def test_the_workbooks_total_says_1_profile(run, tmp_path):
    openpyxl = pytest.importorskip("openpyxl")
    out = tmp_path / "r.xlsx"
    run(HUASHAN, "--out", out, "-q")
    cells = [c for ws in openpyxl.load_workbook(out).worksheets
             for r in ws.iter_rows(values_only=True) for c in r]
    assert "1 profile(s)" in cells and "1 profiles" not in cells


# --- --road-class: what it leaves out is said -------------------------------------------------

# test_ruleset's minimal ruleset (MLS only), under a name of its own
MINIMAL_RULESET = BASE.replace('name = "t"', 'name = "mls-only"', 1)


def test_road_class_says_what_it_leaves_out(run, tmp_path):
    """A road class given leaves out the rules for other classes (JTG: AVG and MSD are for
    classes 2-4, CLIMB-LANE for 1-2, SSD-TRUCK for 1-3): said by default, each with its classes;
    a ruleset with no rule depending on a class says the option changes nothing (a new user's
    trial: --road-class 1 was silent)."""
    steep = _steep(tmp_path)
    _, out, _ = run(steep, "--ruleset", "jtg", "--road-class", "1")
    assert _has(out.splitlines(), ": info: ROAD-CLASS: road class 1: AVG (2, 3, 4), MSD (2, 3, 4) "
                                  "not checked (each is for the road classes in brackets)")
    _, out, _ = run(steep, "--ruleset", "jtg", "--road-class", "4", "--lang", "zh")
    assert _has(out.splitlines(),
                "ROAD-CLASS: 公路等级 4：SSD-TRUCK (1, 2, 3), CLIMB-LANE (1, 2) 未检查")
    _, out, _ = run(steep, "--ruleset", "jtg", "--road-class", "2")
    assert not _has(out.splitlines(), "ROAD-CLASS")  # every classed rule of JTG covers class 2
    rs = tmp_path / "mls-only.toml"
    rs.write_text(MINIMAL_RULESET)
    _, out, _ = run(steep, "--ruleset", rs, "--road-class", "3")
    assert _has(out.splitlines(), ": info: ROAD-CLASS: --road-class 3: no rule of ruleset "
                                  "'mls-only' depends on the road class; it changes nothing")


def test_a_superelevation_file_over_part_of_the_road_is_said_by_default(run, tmp_path):
    """--superelevation FILE: where its cross-falls come from, and that they cover only part of
    the road (CG checked there only), are answers to the option: shown without -v, in both
    languages (a new user's trial found both -v only, and the first in English under zh)."""
    se = tmp_path / "se.csv"
    se.write_text("station,left,right\n0,-2,-2\n500,-2,-2\n")
    _, out, _ = run(HUASHAN, "--superelevation", se)
    lines = out.splitlines()
    assert _has(lines, f": info: SUPERELEVATION: cross-falls from {se} [--superelevation]")
    assert _has(lines, ": info: RULE-NOTE: --superelevation gives the cross-falls over "
                       "K0+000.000–K0+500.000 only: the composite grade (CG, CG-MIN) is checked "
                       "there only")
    _, out, _ = run(HUASHAN, "--superelevation", se, "--lang", "zh")
    assert _has(out.splitlines(), f"SUPERELEVATION: 横坡取自 {se} [--superelevation]")
    se.write_text("station,left,right\n-10,-2,-2\n5000,-2,-2\n")
    _, out, _ = run(HUASHAN, "--superelevation", se)
    assert not _has(out.splitlines(), "gives the cross-falls over")  # the whole road: nothing
    se.write_text("station,left,right\n3000,-2,-2\n3100,-2,-2\n")  # past the road's end
    _, out, _ = run(HUASHAN, "--superelevation", se)
    assert _has(out.splitlines(), ": info: RULE-NOTE: --superelevation gives the cross-falls over "
                                  "K3+000.000–K3+100.000, which does not meet the profile: the "
                                  "composite grade (CG, CG-MIN) is not checked")
    assert not _has(out.splitlines(), "nowhere")


def test_alignment_spelt_in_another_case_is_taken_and_said(run_json, run):
    code, rep, _ = run_json(HUASHAN, "--alignment", "scenic-a")
    (f,) = rep["files"]
    assert f["status"] == "ok" and [p["alignment"] for p in f["profiles"]] == ["Scenic-A"]
    assert "alignment 'scenic-a' asked for, taken as 'Scenic-A' (the file's spelling)" in [
        i["message"] for i in f["profiles"][0]["issues"]]
    _, rep, _ = run_json(HUASHAN, "--alignment", "scenic-a/design")  # alignment/profile too
    assert [p["profile"] for p in rep["files"][0]["profiles"]] == ["Design"]
    code, rep, _ = run_json(HUASHAN, "--alignment", "scenic-b")
    assert code == 2 and rep["files"][0]["status"] == "failed"


def test_simulate_says_where_it_wrote_the_workbook(run, tmp_path):
    out = tmp_path / "sim.xlsx"
    _, _, err = run("simulate", HUASHAN, "--vehicle", "jinlong-xmq6801g", "--speed", "40",
                    "--out", out)
    assert f"aligncheck: workbook written to {out}" in err and out.exists()


def test_the_summary_sheet_gives_the_trucks_lowest_speed(run, tmp_path):
    """--truck under JTG (no bus simulated): the Summary's truck column has the truck's lowest
    speed of either direction, the bus's column stays empty (a new user's trial: the truck ran
    and the Summary said nothing)."""
    from openpyxl import load_workbook

    out = tmp_path / "t.xlsx"
    _, rep, _ = run_json_of(run, HUASHAN, "--ruleset", "jtg", "--truck", "cn-six-axle-49t",
                            "--design-speed", "60", "--out", out)
    lowest = min(s["min_speed_kmh"] for s in rep["files"][0]["profiles"][0]["simulations"])
    rows = list(load_workbook(out, read_only=True)["Summary"].iter_rows(values_only=True))
    head = list(rows[0])
    bus, truck = head.index("Min simulated speed km/h"), head.index("Truck min speed km/h")
    assert rows[1][bus] is None and rows[1][truck] == pytest.approx(lowest, abs=0.005)


def run_json_of(run, *args):
    import json

    code, out, err = run(*args, "--format", "json")
    return code, json.loads(out), err


def test_vehicles_lists_the_drivers_eye_height_with_its_source(run):
    """The bus's driver's eye height (the scenic sight rules' h1) is listed with its source (a
    new user's trial found the 1.8 m behind an SSD verdict nowhere in `vehicles`)."""
    _, out, _ = run("vehicles")
    (line,) = [ln for ln in out.splitlines() if ln.strip().startswith("driver_eye_height_m")]
    assert line.split()[1] == "1.8" and "assumption, not known for this bus" in line


def test_a_ruleset_file_of_ones_own_is_named_with_its_path(run, tmp_path):
    """A modified copy of scenic.toml keeps [ruleset] name = "scenic": the summary line names
    its file, so it cannot pass for the bundled ruleset (a new user's trial)."""
    mine = tmp_path / "my.toml"
    mine.write_text((SAMPLES.parent / "rulesets" / "scenic.toml").read_text(encoding="utf-8"),
                    encoding="utf-8")
    _, out, err = run(HUASHAN, "--ruleset", mine)
    assert (out + err).rstrip().endswith(f"[ruleset scenic ({mine}), next-steeper]")
    _, out, err = run(HUASHAN)
    assert (out + err).rstrip().endswith("[ruleset scenic, next-steeper]")


def test_no_simulation_keeps_the_eye_height_its_sight_verdicts_use(run):
    """Scenic takes the driver's eye from the bus: --no-simulation runs no bus but keeps its eye
    height, so the SSD verdicts are those of a simulated run (the trials: 72.4 → 61.6 m with the
    note -v only); a vehicle without one says which eye height is used, by default."""
    def ssd(*args):
        _, out, _ = run(HUASHAN, "--design-speed", "60", *args)
        return [ln for ln in out.splitlines() if ": SSD " in ln], out

    simulated, _ = ssd()
    unsimulated, out = ssd("--no-simulation")
    assert simulated and unsimulated == simulated and "SIGHT-EYE" not in out
    _, out = ssd("--no-simulation", "--vehicle", "design-truck-120")
    assert _has(out.splitlines(), ": info: SIGHT-EYE: ")


def test_a_tiny_fitted_band_is_not_zero_in_the_json(run_json):
    """huashan-profile.dxf's MLS band is ±0.000008 % in its message: the JSON's uncertainty is
    not 0.0 (the second trial)."""
    dxf = SAMPLES / "huashan-profile.dxf"
    _, rep, _ = run_json(dxf, "--dxf-origin", "100,50", "--dxf-station0", "0", "--dxf-datum",
                         "1180", "--dxf-hscale", "0.0005", "--dxf-vscale", "0.005",
                         "--design-speed", "40")
    fits = [f for p in rep["files"][0]["profiles"] for f in p["findings"] if "uncertainty" in f]
    assert fits and all(f["uncertainty"] > 0 for f in fits)


@pytest.mark.parametrize("units,mph", [('<Metric linearUnit="foot"/>', False),
                                       ('<Imperial linearUnit="meter"/>', True)])
def test_the_mph_a_file_wrote_is_said_where_it_wrote_mph(run_json, tmp_path, units, mph):
    """A design speed the ruleset lacks: the mph said where the file wrote mph (an Imperial
    file), whatever its length unit; a metric file in feet wrote km/h (the review: it was
    guessed from the length unit)."""
    text = HUASHAN.read_text(encoding="utf-8")
    text = text.replace('<Metric linearUnit="meter"', units.rstrip("/>"))
    assert units.rstrip("/>") in text
    text = text.replace("<CoordGeom>", '<DesignSpeed staStart="0" speed="45"/><CoordGeom>', 1)
    path = tmp_path / "s.xml"
    path.write_text(text, encoding="utf-8")
    _, rep, _ = run_json(path)
    (p,) = [p for p in rep["files"][0]["profiles"] if p["alignment"] == "Scenic-A"]
    assert ("mph: an Imperial file" in (p.get("error") or "")) == mph, p.get("error")


def test_dxf_options_on_a_run_without_a_drawing_are_said(run):
    """--dxf-layer and --dxf-hscale on a LandXML: they change nothing, said on stderr (the second
    trial: --units is said, these were not); nothing said where the run has a DXF drawing."""
    _, _, err = run(HUASHAN, "--dxf-layer", "FOO", "--dxf-hscale", "2")
    assert ("aligncheck: --dxf-layer, --dxf-hscale: no file of this run is a DXF drawing; the "
            "option changes nothing") in err
    _, _, err = run(HUASHAN, SAMPLES / "huashan-profile.dxf", "--dxf-layer", "FOO")
    assert "changes nothing" not in err


def test_one_superelevation_file_over_several_files_says_it_is_shared(run, tmp_path):
    """--superelevation with two roads: the one file is every profile's, said on each so that a
    reviewer checks its stations belong to that road (the second trial)."""
    se = tmp_path / "se.csv"
    se.write_text("station,left,right\n0,-2,-2\n500,-2,-2\n")
    _, out, _ = run(HUASHAN, SAMPLES / "scenic.zdm", "--superelevation", se)
    shared = [ln for ln in out.splitlines() if "one file for every profile of this run" in ln]
    assert len(shared) == 2
    _, out, _ = run(HUASHAN, "--superelevation", se)
    assert "one file for every profile" not in out


def test_a_dxf_scale_without_its_origin_over_a_labelled_axis_is_a_warning(run):
    """--dxf-hscale alone on a drawing whose stations are labelled: x = 0 is read as station 0,
    not where the labels put it — every station may be off: a warning shown by default (the
    third trial: the findings came 200 m late with an info note under -v); an origin given
    without its scale is said too."""
    dxf = SAMPLES / "huashan-profile.dxf"
    _, out, _ = run(dxf, "--dxf-hscale", "0.0005", "--design-speed", "40")
    assert _has(out.splitlines(), ": warning: DXF-ORIGIN-ASSUMED: station axis: --dxf-origin and "
                                  "--dxf-station0 not given: x = 0 read as station 0 m, not where "
                                  "the drawing's station labels put it")
    _, out, _ = run(dxf, "--dxf-origin", "100,50", "--design-speed", "40")
    assert _has(out.splitlines(), ": info: DXF-OPTION-IGNORED: station axis read from its labels")


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_a_manifests_folder_row_and_ruleset_names_are_worded_as_written(run, tmp_path, jobs):
    """The fourth trial: a row naming a folder said "unsupported file type '(none)'"; a row's
    "JTG" was taken for a file and its error named the path twice; a failed row's label read
    "[line 3, -, 40 km/h]". A bundled name is taken in any case (on the command line too), a
    folder is said to be one, a name that is neither file nor bundled ruleset is said as written,
    and a failed row's label names the ruleset it wrote."""
    (tmp_path / "sub").mkdir()
    shutil.copy(HUASHAN, tmp_path / "h.xml")
    m = _manifest(tmp_path, "path,design speed,ruleset\nsub,40,\nh.xml,40,JTG\nh.xml,40,JTGX\n"
                            "h.xml,,x.toml\n")
    code, out, _ = run("--manifest", m, "--jobs", jobs, "-q")
    lines, h = out.splitlines(), f"{tmp_path}/h.xml"
    at = f"failed: manifest {m}, line"
    assert f"{tmp_path}/sub: {at} 2: a folder, not a regular file: not opened" in lines
    assert any(ln.startswith(f"{h} [line 3, jtg, 40 km/h]:Scenic-A:") for ln in lines)
    assert (f"{h} [line 4, JTGX, 40 km/h]: {at} 4: ruleset 'JTGX' is neither a "
            "file in the manifest's folder nor a bundled ruleset (jtg, scenic)") in lines
    assert f"{h} [line 5, x.toml]: {at} 5: ruleset file {tmp_path}/x.toml not found" in lines
    # every row counted under the ruleset it named, as written where it could not be loaded
    # (the folder's row is the batch's, scenic), failed or not: the counts add up to the rows (#23)
    assert lines[-1].endswith("[rulesets: scenic 1 file(s), jtg 1 file(s), JTGX 1 file(s), "
                              "x.toml 1 file(s)]")
    _, out, _ = run("--manifest", m, "--jobs", jobs, "-q", "--lang", "zh")
    assert (f"{h} [第 4 行，JTGX，40 km/h]: 失败: 清单文件 {m} 第 4 行：规则集 'JTGX' "
            "既不是清单文件所在文件夹中的文件，也不是内置规则集（jtg, scenic）") in out.splitlines()
    code, out, _ = run(HUASHAN, "--ruleset", "JTG", "-q")
    assert code == 1 and out.splitlines()[-1].endswith("[ruleset jtg, next-steeper]")


def test_a_manifests_rulesets_count_every_row_under_the_ruleset_it_named(run, run_json, tmp_path):
    """#23, second look: "rulesets: scenic 3, jtg 7" for 13 rows, a failed jtg row (a missing
    file) counted and a failed row with a bad speed or ruleset not; the Summary sheet's Ruleset
    said "scenic" for a row whose ruleset was `nosuchruleset`. Every row counts under the ruleset
    it named (as written where it could not be loaded; the batch's where it names none), failed
    or not, in the text, the JSON and the cover alike, and the Summary's Ruleset cell says the
    same: the counts add up to the rows."""
    from openpyxl import load_workbook

    shutil.copy(HUASHAN, tmp_path / "h.xml")
    m = _manifest(tmp_path, "path,design speed,ruleset\nh.xml,40,jtg\nmissing.xml,40,jtg\n"
                            "h.xml,abc,scenic\nh.xml,40,nosuchruleset\nh.xml,40,\nh.xml,40,scenic\n")
    out = tmp_path / "r.xlsx"
    code, text, _ = run("--manifest", m, "-q", "--out", out)
    last = text.splitlines()[-1]
    assert last.startswith("aligncheck: 6 file(s), 3 profile(s), 3 failed, ")
    assert last.endswith("[rulesets: scenic 3 file(s), jtg 2 file(s), nosuchruleset 1 file(s)]")
    _, doc, _ = run_json("--manifest", m)
    assert doc["summary"]["rulesets"] == {"scenic": 3, "jtg": 2, "nosuchruleset": 1}
    book = load_workbook(out)
    summary = {r[0].value: r[5].value for r in book["Summary"].iter_rows(min_row=2)
               if r[0].value != "Total"}
    h, mi = f"{tmp_path}/h.xml", f"{tmp_path}/missing.xml"
    assert summary == {f"{h} [line 2, jtg, 40 km/h]": "jtg",
                       f"{h} [line 6, scenic, 40 km/h]": "scenic",
                       f"{h} [line 7, scenic, 40 km/h]": "scenic",
                       f"{mi} [line 3, jtg, 40 km/h]": "jtg", f"{h} [line 4, scenic]": "scenic",
                       f"{h} [line 5, nosuchruleset, 40 km/h]": "nosuchruleset"}
    cover = {r[0].value: r[1].value for r in book.worksheets[0].iter_rows() if r[0].value}
    assert cover["Rulesets used"] == "scenic: 3 file(s), jtg: 2 file(s), nosuchruleset: 1 file(s)"
