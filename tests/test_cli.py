"""The command-line and JSON contract (shared/spec/interface.md), the workbook, exit codes."""

import os
import zipfile

from conftest import CORPUS, SAMPLES, landxml


def test_json_report_shape(run_json):
    code, rep, err = run_json(SAMPLES / "huashan-scenic.xml", "--ruleset", "scenic")
    assert code == 1
    assert rep["schema_version"] == 1
    assert rep["tool"]["name"] == "aligncheck"
    assert rep["ruleset"]["name"] == "scenic" and rep["ruleset"]["policy"]["between_rows"] == "next-steeper"
    f = rep["files"][0]
    assert set(f) >= {"path", "status", "error", "issues", "profiles"}
    p = f["profiles"][0]
    assert set(p) >= {"alignment", "profile", "design_speed_kmh", "issues", "segments", "curves", "findings", "simulations"}
    assert set(p["segments"][0]) >= {"start_m", "end_m", "grade_percent", "length_m"}
    assert set(p["curves"][0]) >= {"pvi_m", "start_m", "end_m", "length_m", "radius_m", "kind"}
    assert set(p["findings"][0]) >= {"code", "severity", "start_m", "end_m", "value", "limit", "clause", "message"}
    sim = p["simulations"][0]
    assert set(sim["vehicle"]) >= {"name", "mass_kg", "power_kw", "eta", "cd", "frontal_area_m2", "cr", "c1", "c2",
                                   "mu", "drive_axle_mass_kg", "mass_factor", "xi"}
    assert {s["direction"] for s in p["simulations"]} == {"forward", "reverse"}
    assert rep["summary"]["files"] == 1 and rep["summary"]["errors"] == 2 and rep["summary"]["warnings"] == 2
    assert "aligncheck:" in err  # the summary line goes to stderr with --format json


def test_text_lines_are_parsable(run):
    code, out, _ = run(SAMPLES / "huashan-scenic.xml")
    lines = out.strip().splitlines()
    assert f"{SAMPLES / 'huashan-scenic.xml'}:Scenic-A:K0+400.000–K0+950.000: LSL error 550.00 m > 427.00 m" in out
    assert all(ln.startswith(str(SAMPLES / "huashan-scenic.xml") + ":Scenic-A:K") for ln in lines[:-1])
    assert lines[-1].startswith("aligncheck: 1 file(s), 1 profile(s), 0 failed, 2 error(s)")


def test_exit_0_when_clean(run, write):
    path = write("ok.xml", landxml("<PVI>0 100</PVI><ParaCurve length='100'>400 112</ParaCurve><PVI>900 102</PVI>"))
    code, out, _ = run(path, "--ruleset", "jtg", "--design-speed", "60")
    assert code == 0, out


def test_exit_2_unknown_speed_lists_speeds(run):
    code, _, err = run(SAMPLES / "scenic.zdm", "--design-speed", "45")
    assert code == 2
    assert "60, 50, 40, 30" in err


def test_speed_from_file_not_tabulated_fails_profile(run_json):
    code, rep, _ = run_json(CORPUS / "landxml_road_sample.xml", "--ruleset", "jtg")
    assert code == 2
    p = rep["files"][0]["profiles"][0]
    assert p["status"] == "failed" and "96.6 km/h from the file (60 mph: an Imperial file)" in p["error"] and "--design-speed" in p["error"]


def test_exit_2_for_unreadable_file_and_batch_goes_on(run_json, write, tmp_path):
    bad = write("bad.xml", "<LandXML><Alignments>")
    code, rep, _ = run_json(bad, SAMPLES / "scenic.zdm")
    assert code == 2
    assert [f["status"] for f in rep["files"]] == ["failed", "ok"]
    assert "not well-formed" in rep["files"][0]["error"] and "line" in rep["files"][0]["error"]
    assert rep["files"][1]["profiles"][0]["findings"]


def test_folder_walk_counts_skipped(run_json, tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "a" / "road.ZDM").write_text((SAMPLES / "scenic.zdm").read_text())
    (tmp_path / "notes.txt").write_text("hello")
    code, rep, _ = run_json(tmp_path)
    assert len(rep["files"]) == 1 and rep["summary"]["skipped"] == 1


def test_ruleset_error_is_exit_2(run, tmp_path):
    p = tmp_path / "r.toml"
    p.write_text("[ruleset]\nname = 1\n")
    code, _, err = run(SAMPLES / "scenic.zdm", "--ruleset", p)
    assert code == 2 and str(p) in err and "Traceback" not in err


def test_alignment_option(run_json):
    code, rep, _ = run_json(CORPUS / "subdivision.xml", "--ruleset", "jtg", "--alignment", "loop", "--design-speed", "40")
    assert [p["alignment"] for p in rep["files"][0]["profiles"]] == ["loop"]
    code, rep, _ = run_json(CORPUS / "subdivision.xml", "--alignment", "nope")
    assert code == 2 and "1stave" in rep["files"][0]["error"]


def test_listing_commands(run):
    code, out, _ = run("rulesets")
    assert code == 0 and "scenic (extends jtg)" in out and "Table 3" in out
    code, out, _ = run("vehicles")
    assert code == 0 and "jinlong-xmq6801g" in out and "87 kg/kW" in out
    code, out, _ = run("rules")
    assert code == 0 and "MLS" in out and "IVL" in out


def test_workbook(run, tmp_path):
    from openpyxl import load_workbook

    out = tmp_path / "r.xlsx"
    code, _, _ = run(SAMPLES / "huashan-scenic.xml", "--out", out)
    assert code == 1
    wb = load_workbook(out)
    assert wb.sheetnames == ["Report", "Summary", "Findings", "Grades", "Issues", "Failed files", "Ruleset", "Profile 1"]
    s = wb["Summary"]
    assert s["B2"].value == "Scenic-A" and s["O2"].value == "error"
    assert s.freeze_panes == "A2" and s.auto_filter.ref
    g = wb["Grades"]
    assert [g.cell(row=r, column=5).value for r in range(3, 10)] == [6.0, 8.5, -2.0, 10.5, 3.0, -7.5, -4.0]
    with zipfile.ZipFile(out) as z:  # the profile, the speed and the sight chart
        assert len([n for n in z.namelist() if n.startswith("xl/charts/chart")]) == 3
    assert not list(tmp_path.glob(".aligncheck-*"))  # no temporary file left
    umask = os.umask(0)
    os.umask(umask)
    assert out.stat().st_mode & 0o777 == 0o666 & ~umask  # not the temporary file's private 0600


def test_workbook_chinese_headers(run, tmp_path):
    from openpyxl import load_workbook

    out = tmp_path / "r.xlsx"
    run(SAMPLES / "scenic-pvi-gbk.csv", "--out", out, "--lang", "zh")
    wb = load_workbook(out)
    assert "纵坡竖曲线表" in wb.sheetnames
    assert wb["纵坡竖曲线表"]["B1"].value == "变坡点桩号"


def test_formula_in_alignment_name_stays_text(run, write, tmp_path):
    from openpyxl import load_workbook

    path = write("f.xml", landxml("<PVI>0 100</PVI><PVI>300 130</PVI>", name="=SUM(1,2)+cmd|' /C calc'!A0"))
    out = tmp_path / "r.xlsx"
    run(path, "--out", out, "--ruleset", "jtg")
    wb = load_workbook(out)
    for ws in wb.worksheets:
        for row in ws.iter_rows():
            for c in row:
                assert c.data_type != "f", (ws.title, c.coordinate, c.value)
    assert wb["Summary"]["B2"].value.startswith("=SUM(1,2)")


def test_out_refuses_input_and_missing_folder(run, tmp_path):
    target = tmp_path / "x.xlsx"
    target.write_bytes(b"keep")
    code, _, err = run(target, "--out", target)
    assert code == 2 and "input" in err and target.read_bytes() == b"keep"
    code, _, err = run(SAMPLES / "scenic.zdm", "--out", tmp_path / "nope" / "r.xlsx")
    assert code == 2 and "does not exist" in err


def test_simulate_command(run, run_json):
    code, out, _ = run("simulate", SAMPLES / "huashan-scenic.xml", "--vehicle", "jinlong-xmq6801g", "--speed", "60")
    assert code == 0
    assert "forward: jinlong-xmq6801g enters at 60 km/h, minimum" in out
    code, rep, _ = run_json("simulate", SAMPLES / "huashan-scenic.xml", "--vehicle", "wuling-wlq2110", "--speed", "30",
                            "--direction", "reverse")
    (sim,) = rep["files"][0]["profiles"][0]["simulations"]
    assert sim["direction"] == "reverse" and sim["vehicle"]["power_kw"] == 28.5
    assert sim["station_m"][0] == 2800 and sim["station_m"][-1] == 0


def test_derive_json_and_ruleset_roundtrip(run, run_json, tmp_path):
    code, rep, _ = run_json("derive", "--vehicle", "jinlong-xmq6801g", "--speeds", "60,40")
    assert code == 0
    assert rep["ivl_kmh"] == 10 and rep["mvl_fraction"] == 0.5
    assert [r["speed_kmh"] for r in rep["rows"]] == [60, 40]
    first = rep["rows"][0]
    assert list(first["lsl_m"])[0] == "3" and int(list(first["lsl_m"])[-1]) == int(first["mls_percent"])
    out = tmp_path / "derived.toml"
    code, text, _ = run("derive", "--vehicle", "jinlong-xmq6801g", "--speeds", "60,50,40,30", "--out", out)
    assert code == 0 and "MLS %" in text
    code, rep2, _ = run_json(SAMPLES / "scenic.zdm", "--ruleset", out, "--design-speed", "50")
    assert code in (0, 1)
    assert rep2["ruleset"]["name"] == "derived-jinlong-xmq6801g"


def test_simulate_at_an_untabulated_speed_and_jtg_with_vehicle(run_json):
    code, rep, _ = run_json("simulate", SAMPLES / "huashan-scenic.xml", "--vehicle", "wuling-wlq2110", "--speed", "45")
    assert code == 0
    p = rep["files"][0]["profiles"][0]
    assert p["error"] is None and any(i["code"] == "SPEED-NOT-TABULATED" for i in p["issues"])
    assert all(f["code"] in ("IVL", "MVL") for f in p["findings"])
    # in Chinese too (t2's review: the note was English in a Chinese report)
    from alignment_check import ruleset as rs_mod
    from alignment_check.pipeline import _rule_scope
    from alignment_check.words import issue_text

    _, (note,) = _rule_scope(rs_mod.load("scenic"), None, 45.0, False)  # type: ignore[arg-type]
    assert issue_text(note, "zh") == "规则集 'scenic' 中没有 45 km/h：仅应用仿真规则（IVL, MVL）"
    # JTG names no vehicle: no simulation unless --vehicle, which also turns the speed rules on.
    _, rep, _ = run_json(SAMPLES / "huashan-scenic.xml", "--ruleset", "jtg")
    assert rep["files"][0]["profiles"][0]["simulations"] == []
    _, rep, _ = run_json(SAMPLES / "huashan-scenic.xml", "--ruleset", "jtg", "--vehicle", "design-truck-120")
    p = rep["files"][0]["profiles"][0]
    assert {s["direction"] for s in p["simulations"]} == {"forward", "reverse"}
    assert any(f["code"] in ("IVL", "MVL") for f in p["findings"])  # a heavy truck on 10.5 % loses speed
