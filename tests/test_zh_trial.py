"""What a new user's trial under ``--lang zh`` still found half-English (#23 item 11), one test
per family: the ruleset's grade policy, a conflict's unit, the rulesets' sources citing the
project's own files, a mistyped path, calibrate's and suggest --fixed's input errors, and the
commands and lines a Chinese reviewer meets beyond ``check``. English stays as it was (the JSON
keeps its English messages)."""

import re

import pytest

from conftest import SAMPLES

HUASHAN = SAMPLES / "huashan-scenic.xml"

#: Latin text a Chinese line may hold: paths, option names and values, rule and issue codes,
#: units, the tool's name, a quoted name, a vehicle's name.
KEPT = re.compile(r"/\S+|--[a-z-]+([= ][^\s：]+)?|'[^']*'|\b[A-Z][A-Za-z0-9]*(-[A-Z0-9]+)*\b|"
                  r"km/h|aligncheck|\.xlsx|\.toml|\.csv|[a-z0-9]+(-[a-z0-9]+)+|\bkWh\b|\bkW\b|"
                  r"\bkg\b|\bm\b")


def english_words(line: str) -> list[str]:
    return re.findall(r"[A-Za-z]{3,}", KEPT.sub("", line))


# -- 1. the ruleset's policy between table rows ------------------------------------------------

def test_the_grade_policy_is_worded_in_the_summary_and_the_workbook(run, tmp_path):
    import openpyxl

    out = tmp_path / "r.xlsx"
    _, text, _ = run(HUASHAN, "--lang", "zh", "--out", out, "--jobs", "1")
    summary = [ln for ln in text.splitlines() if "规则集" in ln]
    assert summary and summary[-1].endswith("[规则集 scenic，表列之间取较陡行]")
    wb = openpyxl.load_workbook(out)
    cells = [c.value for ws in wb for row in ws.iter_rows() for c in row
             if isinstance(c.value, str)]
    assert not [v for v in cells if "next-steeper" in v]
    assert any(v.startswith("取较陡行：") for v in cells)  # the cover: the policy and why
    _, text, _ = run(HUASHAN)  # English as before
    assert text.splitlines()[-1].endswith("[ruleset scenic, next-steeper]")


def test_rules_glosses_the_ruleset_files_policy_words(run):
    _, out, _ = run("rules", "--ruleset", "jtg", "--lang", "zh")
    assert "between_rows next-steeper（取较陡行：" in out
    assert "beyond_last_row extrapolate（外推：" in out
    _, en, _ = run("rules", "--ruleset", "jtg")
    assert "between_rows next-steeper (the standard gives" in en


# -- 4. a path that names nothing ---------------------------------------------------------------

@pytest.mark.parametrize("name", ["nosuchdir", "nosuch.doc"])
def test_a_missing_path_is_no_such_file_in_both_languages(run, tmp_path, name):
    path = tmp_path / name
    _, out, _ = run(path, "-q")
    assert f"{path}: failed: cannot read: No such file or directory" in out.splitlines()
    _, out, _ = run(path, "-q", "--lang", "zh")
    assert f"{path}: 失败: 无法读取：文件或文件夹不存在" in out.splitlines()


def test_an_existing_file_of_another_type_is_still_unsupported(run, tmp_path):
    path = tmp_path / "notes.doc"
    path.write_text("x")
    _, out, _ = run(path, "-q", "--lang", "zh")
    supported = ".csv, .dxf, .ifc, .txt, .xml, .zdm"
    assert f"{path}: 失败: 不支持的文件类型 '.doc'（支持：{supported}）" in out.splitlines()


# -- 2. what a conflict must give, in its unit ---------------------------------------------------

CLIMB = "station,elevation\n0,1000\n500,1030\n1000,1060\n1500,1090\n2000,1120\n2500,1150\n"


def test_a_conflicts_unit_and_rule_are_worded_in_the_text_and_the_sheet(run, write, tmp_path):
    import openpyxl

    road = write("climb.csv", CLIMB)
    fixed = write("fixed.csv", "station,elevation,tolerance\n0,1000,0.01\n2500,1150,0.01\n")
    book = tmp_path / "changes.xlsx"
    args = ("suggest", road, "--ruleset", "jtg", "--design-speed", "60", "--fixed", fixed, "-q")
    _, out, _ = run(*args, "--lang", "zh", "--out", book)
    assert re.search(r"LSL-SUM K0\+\d{3}\.000–K\d\+\d{3}\.000：需放宽 \d\.\d{3}（比值", out), out
    assert "share" not in out
    rows = list(openpyxl.load_workbook(book).active.iter_rows(values_only=True))
    why = "在限制范围内没有满足全部规则的设计（起终点高程保持不变）"
    assert ("原因", why) in [r[:2] for r in rows]
    assert any(r[1] == "LSL-SUM" and r[5] == "比值" for r in rows)
    _, en, _ = run(*args)  # English as before
    assert re.search(r"LSL-SUM K0\+\d{3}\.000–K\d\+\d{3}\.000: must give \d\.\d{3} share", en)


def test_a_fixed_point_in_the_sheet_of_conflicts_is_worded(run, write, tmp_path):
    import openpyxl

    fixed = write("fixed.csv", "station,elevation,tolerance\nK0+950,1300.0,0.01\n")
    book = tmp_path / "changes.xlsx"
    run("suggest", HUASHAN, "--ruleset", "jtg", "--fixed", fixed, "--out", book, "-q",
        "--lang", "zh")
    rows = list(openpyxl.load_workbook(book).active.iter_rows(values_only=True))
    assert any(r[1] == "控制点" and r[2] == "K0+950.000" for r in rows)


# -- 5. calibrate's traces and suggest's fixed points: input errors from the phrasebook ---------

TRACES = [
    ("x,y\n0,40\n10,40\n",
     "第 1 行：速度记录须有 'station'（桩号，m）列与 'speed'（速度，km/h）列；"
     "表头为 ['x', 'y']",
     "row 1: a trace needs a 'station' (m) and a 'speed' (km/h) column; the header is ['x', 'y']"),
    ("station,speed\n0,40\n", "速度记录须有表头行及至少两个采样点",
     "a trace needs a header row and at least two samples"),
    ("station,speed\n0,40\n10,abc\n", "第 3 行：桩号与速度须为数字，而不是 ['10', 'abc']",
     "row 3: station and speed must be numbers, not ['10', 'abc']"),
    ("station,speed\n0,40\n10,-5\n", "第 3 行：速度 '-5' km/h 须为正数",
     "row 3: speed '-5' km/h must be a positive number"),
    ("station,speed\n0,40\n10,40\n5,40\n",
     "第 4 行：桩号 5 m 未从 10 m 继续增大：一条速度记录只能沿"
     "道路单向行驶（每个方向各作一条记录）",
     "row 4: station 5 m does not go on up from 10 m: a trace runs one way along the road (make "
     "each direction its own trace)"),
    ("station,speed\n0,40\n10,40\n99999,40\n",
     "第 4 行：桩号 99999 m 不在纵断面范围内（0～2800 m）",
     "row 4: station 99999 m is off the profile (0-2800 m)"),
    (b"station,speed\n0,40\n\xff\xfe,40\n",
     "无法读取速度记录：不是 UTF-8 文本（偏移 19 处字节无效）",
     "cannot read the trace: 'utf-8' codec can't decode byte 0xff in position 19: "
     "invalid start byte"),
]


@pytest.mark.parametrize("data,zh,en", TRACES)
def test_calibrates_trace_errors_in_chinese(run, write, data, zh, en):
    trace = write("t.csv", data)
    args = ("calibrate", "--vehicle", "jinlong-xmq6801g", "--profile", HUASHAN, "--trace", trace,
            "--fit", "power_kw")
    code, out, err = run(*args, "--lang", "zh")
    assert (code, out, err.splitlines()) == (2, "", [f"aligncheck：{trace}：{zh}"])
    code, _, err = run(*args)
    assert (code, err.splitlines()) == (2, [f"aligncheck: {trace}: {en}"])


FIXED = [
    ("a,b\n1,2\n", "第 1 行：没有桩号列（表头应含桩号、高程、容差，或 'station'、'elevation'、"
     "'tolerance'）",
     "line 1: no station column (the header names station, elevation, tolerance)"),
    ("station,tolerance\n1,2\n", "第 1 行：没有高程列（表头应含桩号、高程、容差，或 'station'、"
     "'elevation'、'tolerance'）",
     "line 1: no elevation column (the header names station, elevation, tolerance)"),
    ("", "第 1 行：文件为空：应有表头，含桩号、高程、容差三列（或 'station'、'elevation'、"
     "'tolerance'）",
     "line 1: empty: expected a header with station, elevation, tolerance"),
    ("station,elevation,tolerance\nK0+100,x,1\n", "第 2 行：应为桩号、高程与容差 [m]",
     "line 2: expected a station, an elevation and a tolerance [m]"),
    ("station,elevation,tolerance\nK0+100,1000,-1\n", "第 2 行：高程须为有限数，容差须不小于 0",
     "line 2: the elevation must be finite and the tolerance 0 or more"),
    ("station,elevation,tolerance\n", "第 2 行：文件中没有控制点",
     "line 2: no fixed point in the file"),
    (None, "无法读取：文件或文件夹不存在", "cannot read: No such file or directory"),
]


@pytest.mark.parametrize("data,zh,en", FIXED)
def test_suggests_fixed_file_errors_in_chinese(run, write, tmp_path, data, zh, en):
    fixed = write("fixed.csv", data) if data is not None else str(tmp_path / "none.csv")
    args = ("suggest", HUASHAN, "--fixed", fixed, "-q")
    code, out, err = run(*args, "--lang", "zh")
    assert (code, out, err.splitlines()) == (2, "", [f"aligncheck：{fixed}：{zh}"])
    code, _, err = run(*args)
    assert (code, err.splitlines()) == (2, [f"aligncheck: {fixed}: {en}"])


# -- 3. the bundled files' sources cite publications, not the project's own files ----------------

def test_no_bundled_source_or_title_cites_a_file_of_the_project():
    """What ``rules``, ``vehicles``, the cover and the Ruleset sheet show of a ruleset or vehicle
    file (its titles, sources, reasons and their Chinese) names the standard's clause or the
    paper, never a path of the project's checkout (shared/reference/..., docs/, scripts/)."""
    import tomllib
    from pathlib import Path

    root = Path(__file__).parent.parent
    internal = re.compile(r"\b(shared|docs|scripts|tests)/|\.(md|py)\b|参考资料|the reference\b")

    def strings(value):
        if isinstance(value, str):
            yield value
        elif isinstance(value, dict):
            for v in value.values():
                yield from strings(v)
        elif isinstance(value, list):
            for v in value:
                yield from strings(v)

    files = sorted((root / "rulesets").glob("*.toml")) + sorted((root / "vehicles").glob("*.toml"))
    found = [(f.name, s) for f in files for s in strings(tomllib.loads(f.read_text()))
             if internal.search(s)]
    assert not found, found


def test_no_text_of_the_phrasebook_cites_a_file_of_the_project():
    from alignment_check.phrasebook import BOOK

    internal = re.compile(r"\b(shared|docs|scripts|tests)/|\.md\b")
    assert not [k for k, pair in BOOK.items() if any(internal.search(t) for t in pair)]


# -- the run through: what a Chinese reviewer still met in English -------------------------------

def test_an_issues_place_is_worded_in_the_text_and_the_sheet(run, tmp_path):
    import openpyxl

    gbk = SAMPLES / "scenic-pvi-gbk.csv"
    out = tmp_path / "r.xlsx"
    _, text, _ = run(gbk, "--lang", "zh", "-v", "--out", out, "--jobs", "1")
    (line,) = [ln for ln in text.splitlines() if "COLUMN-UNUSED" in ln]
    assert line.endswith("[第 1 行第 4 列]")
    issues = openpyxl.load_workbook(out)["读入说明"]
    places = [r[4] for r in issues.iter_rows(values_only=True)]
    assert "第 1 行第 4 列" in places and "line 1, column 4" not in places
    _, en, _ = run(gbk, "-v")
    assert any(ln.endswith("[line 1, column 4]") for ln in en.splitlines())


def test_the_places_of_issues_and_errors_in_both_languages():
    from alignment_check.words import place_text

    cases = {"internal station 148292.430 m": "实际里程 148292.430 m", "row 3": "第 3 行",
             "layer FG, vertex 4": "图层 FG 第 4 个顶点", "block PROFILE": "图块 PROFILE",
             "alignment 'A-1'": "路线 'A-1'", "A: fitted plan": "A：拟合的平面线形"}
    assert {k: place_text(k, "zh") for k in cases} == cases
    assert all(place_text(k, "en") == k for k in cases)


def test_a_fitted_shares_uncertainty_is_worded():
    from alignment_check.rules.phrases import render

    params = {"uncertainty": "3e-06", "unit": "share"}
    zh = render("LSL-SUM", {**params, **_lsl_sum_params()}, "zh")
    assert zh.endswith("（拟合值，±3e-06 比值）")
    assert render("LSL-SUM", {**params, **_lsl_sum_params()}, "en").endswith(
        " (fitted value, ±3e-06 share)")


def _lsl_sum_params():
    import string

    from alignment_check.phrasebook import template

    names = {f for _, f, _, _ in string.Formatter().parse(template("finding.LSL-SUM", "en")) if f}
    return dict.fromkeys(names, "x")


def test_derive_says_its_table_in_chinese(run, tmp_path):
    out = tmp_path / "d.toml"
    code, text, err = run("derive", "--vehicle", "jinlong-xmq6801g", "--speeds", "40",
                          "--lang", "zh", "--out", out)
    lines = text.splitlines()
    assert code == 0 and lines[0].startswith("jinlong-xmq6801g：IVL 10 km/h，MVL 50 %，海拔 0 m；")
    assert lines[1].split()[:4] == ["速度", "km/h", "MLS", "%"]
    assert lines[-2].startswith("纵坡临界长度：") and lines[-1].startswith("  以 40 km/h 驶入：")
    assert err.splitlines() == [f"aligncheck：规则集已写入 {out}（使用时加 --ruleset {out}）"]
    assert not [ln for ln in lines if english_words(ln)]
    _, en, _ = run("derive", "--vehicle", "jinlong-xmq6801g", "--speeds", "40")
    assert en.splitlines()[0].startswith("jinlong-xmq6801g: IVL 10 km/h, MVL 50 %, elevation 0 m; ")


def test_calibrate_says_its_fit_in_chinese(run, write, tmp_path):
    import json

    _, doc, _ = run("simulate", HUASHAN, "--vehicle", "jinlong-xmq6801g", "--speed", "40",
                    "--direction", "forward", "--format", "json")
    sim = json.loads(doc)["files"][0]["profiles"][0]["simulations"][0]
    trace = write("t.csv", "station,speed\n" + "".join(
        f"{x:.1f},{v + 0.1 * (-1) ** k:.2f}\n"
        for k, (x, v) in enumerate(zip(sim["station_m"], sim["speed_kmh"]))))
    args = ("calibrate", "--vehicle", "jinlong-xmq6801g", "--profile", HUASHAN, "--trace", trace,
            "--fit", "power_kw")
    code, text, _ = run(*args, "--lang", "zh")
    lines = text.splitlines()
    head = (r"jinlong-xmq6801g-calibrated：迭代 \d+ 次完成拟合，"
            r"均方根误差 [\d.]+ km/h（95 % 置信区间）")
    assert code == 0 and re.fullmatch(head, lines[0])
    assert lines[-1].startswith(f"  速度记录 {trace}：") and "个点，正向，驶入 " in lines[-1]
    _, en, _ = run(*args)
    assert re.match(r"jinlong-xmq6801g-calibrated: fitted in \d+ iteration\(s\), rms ", en)


def test_rulesets_are_listed_in_chinese(run):
    _, text, _ = run("rulesets", "--lang", "zh")
    speeds = "120, 100, 80, 60, 40, 30, 20"
    assert f"  速度 {speeds} km/h，默认 40；表列之间：取较陡行；车辆：无" in text
    assert "  MLS      错误       JTG D20-2017 §8.2" in text.splitlines()
    _, en, _ = run("rulesets")
    assert "between rows: next-steeper; vehicle: none" in en


def test_rulesets_mark_the_rules_a_ruleset_switches_off(run):
    """#23: `rulesets` listed scenic's SSD-TRUCK, CLIMB-LANE, DOWNGRADE and jtg's IVL/MVL with a
    severity and nothing more, where `rules` says SWITCHED OFF; now in the same words."""
    _, en, _ = run("rulesets")
    jtg, scenic = en.split("\nscenic (extends jtg): ")
    off = "; SWITCHED OFF by this ruleset: not checked"
    speed = "; SWITCHED OFF by this ruleset: run only where a vehicle is given (--vehicle)"
    def line(listing: str, code: str) -> str:
        return next(x for x in listing.splitlines() if x.startswith(f"  {code} "))

    for code in ("IVL", "MVL"):
        assert line(jtg, code).endswith(speed) and "SWITCHED" not in line(scenic, code)
    for code in ("SSD-TRUCK", "CLIMB-LANE", "DOWNGRADE"):
        assert line(scenic, code).endswith(off) and "SWITCHED" not in line(jtg, code)
    assert sum("SWITCHED OFF" in x for x in en.splitlines()) == 5
    _, zh, _ = run("rulesets", "--lang", "zh")
    assert "  SSD-TRUCK 警告       JTG D20-2017 §7.9；本规则集已停用：不检查" in zh.splitlines()


USAGE = [
    (("derive", "--vehicle", "jinlong-xmq6801g", "--speeds", "4x"),
     "aligncheck：--speeds 须为以逗号分隔的整数 km/h，而不是 '4x'"),
    (("derive", "--vehicle", "jinlong-xmq6801g", "--speeds", "0"),
     "aligncheck：--speeds 的速度须大于 0 且不超过 200 km/h"),
    (("derive", "--vehicle", "jinlong-xmq6801g", "--out", "x.txt"),
     "aligncheck：--out x.txt：规则集文件须以 .toml 结尾"),
    (("derive", "--vehicle", "jinlong-xmq6801g", "--ivl", "100", "--speeds", "30"),
     "aligncheck：jinlong-xmq6801g 从 30 km/h 驶入，在 100 % 及以下的任何纵坡上都不会损失 "
     "100 km/h：请给出低于该速度的 --ivl"),
    (("calibrate", "--vehicle", "jinlong-xmq6801g", "--profile", HUASHAN, "--alignment", "nope",
      "--trace", HUASHAN, "--fit", "power_kw"),
     f"aligncheck：--profile {HUASHAN}：没有相符的纵断面；请用 --alignment 选择一个"
     "（文件中有：Scenic-A/Design）"),
    (("suggest", SAMPLES), f"aligncheck：{SAMPLES} 是文件夹：aligncheck suggest 只处理单个文件"),
    (("suggest", HUASHAN, "--out", "x.pdf"),
     "aligncheck：--out x.pdf：aligncheck suggest 只写出 .csv, .xml, .zdm, .ifc"),
    (("suggest", HUASHAN, "--out", "a.csv", "--out", "b.csv"),
     "aligncheck：--out：至多一个建议纵断面文件和一个工作簿（.xlsx）"),
    ((HUASHAN, "--truck"),
     "aligncheck：--truck：规则集 'scenic' 未启用货车规则（爬坡车道检查属于规则集 'jtg'）"),
    ((HUASHAN, "--truck", "--no-simulation"),
     "aligncheck：--truck 要对设计货车进行仿真：不能与 --no-simulation 同用"),
]


@pytest.mark.parametrize("args,zh", USAGE)
def test_the_commands_usage_errors_in_chinese(run, args, zh):
    code, _, err = run(*args, "--lang", "zh")
    assert (code, err.splitlines()) == (2, [zh])
    code, _, err = run(*args)
    assert code == 2 and err.startswith("aligncheck: ") and english_words(err)


def test_a_calibration_that_cannot_tell_its_parameters_apart_in_chinese():
    from alignment_check import calibrate
    from alignment_check.errors import UsageError
    from alignment_check.words import said

    with pytest.raises(UsageError) as exc:
        calibrate.fit(_bus(), _pieces(), [_trace()], ["power_kw", "eta"])
    assert said(exc.value, "zh").startswith("--fit：这些速度记录无法区分 ")
    assert "（式 (1) 中只出现二者之积）" in said(exc.value, "zh")
    assert said(exc.value).startswith("--fit: these traces cannot tell ")


def _bus():
    from alignment_check.config import vehicle

    return vehicle.load("jinlong-xmq6801g")


def _pieces():
    from alignment_check import geometry, readers

    return geometry.build(readers.read(str(HUASHAN)).profiles[0]).pieces


def _trace():
    import numpy as np

    from alignment_check import calibrate

    xs = np.arange(0.0, 1000.0, 20.0)
    return calibrate.Trace("t.csv", xs, np.full(xs.size, 40.0) - 0.001 * xs)


_COLUMNS = ("path, file, 文件, 路径, design speed, design_speed, speed, design_speed_kmh, "
            "设计速度, ruleset, 规则集, alignment, 路线")
MANIFESTS = [
    ("m.csv", b"speed,ruleset\n1,2\n", "表头 ['speed', 'ruleset'] 中没有 'path' 列",
     "no 'path' column in the header ['speed', 'ruleset']"),
    ("u.csv", b"path,rulset\nh.xml,jtg\n", f"表头中有未知的列 'rulset'（允许：{_COLUMNS}）",
     f"unknown column 'rulset' in the header (allowed: {_COLUMNS})"),
    ("e.csv", b"", "文件为空", "empty"),
    ("m.xlsx", b"PK\x03\x04junk", "不是可读取的工作簿（不是 ZIP 文件）",
     "not a readable workbook (File is not a zip file)"),
    ("none.csv", None, "无法读取：文件或文件夹不存在", "cannot read: No such file or directory"),
]


@pytest.mark.parametrize("name,data,zh,en", MANIFESTS)
def test_a_manifest_that_cannot_be_read_in_chinese(run, tmp_path, name, data, zh, en):
    path = tmp_path / name
    if data is not None:
        path.write_bytes(data)
    code, _, err = run("--manifest", path, "--lang", "zh")
    assert (code, err.splitlines()) == (2, [f"aligncheck：--manifest {path}：{zh}"])
    code, _, err = run("--manifest", path)
    assert (code, err.splitlines()) == (2, [f"aligncheck: --manifest {path}: {en}"])


def test_vehicles_are_listed_in_chinese(run):
    """Each bundled vehicle's title and sources in Chinese (its file's ``[zh]`` table): the
    parameter names and the publications' names (Rakha, GB 1589, AASHTO) stay as they are."""
    _, text, _ = run("vehicles", "--lang", "zh")
    lines = text.splitlines()
    assert "cn-six-axle-49t：国产六轴铰接列车，满载（49 t，5.2 kW/t）" in lines
    assert not [ln for ln in lines if english_words(ln[24:] if ln.startswith("  ") else ln)]
    _, en, _ = run("vehicles")
    title = "Chinese six-axle articulated truck, fully loaded (49 t, 5.2 kW/t)"
    assert f"cn-six-axle-49t: {title}" in en


def test_a_vehicle_files_chinese_must_name_its_texts(tmp_path):
    from alignment_check.config import vehicle
    from alignment_check.errors import ConfigError

    bundled = (SAMPLES.parent / "vehicles" / "wuling-wlq2110.toml").read_text()
    path = tmp_path / "v.toml"
    path.write_text(bundled + '"sources.nope" = "无"\n')
    with pytest.raises(ConfigError, match="'sources.nope' names no text of this file"):
        vehicle.load(str(path))
    path.write_text(bundled)
    assert vehicle.chinese(str(path))["vehicle.title"].startswith("五菱 WLQ2110")


@pytest.mark.parametrize("args,code", [(("rules",), 0), ((HUASHAN, "-q"), 1)])
def test_a_closed_pipe_ends_quietly_in_chinese_too(monkeypatch, capsys, args, code):
    import sys

    from alignment_check.cli import main

    class Closed:
        encoding = "utf-8"

        def write(self, text):
            raise BrokenPipeError(32, "Broken pipe")

        def flush(self):
            pass

    monkeypatch.setattr(sys, "stdout", Closed())
    assert main([str(a) for a in args] + ["--lang", "zh"]) == code  # the report's code, quietly
    assert capsys.readouterr().err.strip() == ""


def test_rules_gloss_a_ruleset_files_severity_word(run):
    _, text, _ = run("rules", "--ruleset", "jtg", "--lang", "zh")
    assert "    general_severity = warning（警告）" in text.splitlines()
    _, en, _ = run("rules", "--ruleset", "jtg")
    assert "    general_severity = warning" in en.splitlines()


def test_a_findings_simulation_is_joined_with_chinese_punctuation(run):
    _, text, _ = run(HUASHAN, "--lang", "zh")
    assert "（取较陡的 9% 行，40 km/h）；仿真：未降速" in text and "）; 仿真" not in text


def test_an_ifc_that_suggest_cannot_rewrite_is_said_in_chinese(run, tmp_path):
    road = SAMPLES.parent / "tests" / "data" / "corpus" / "ifc" / "UT_Road_1.ifc"
    out = tmp_path / "o.ifc"
    args = ("suggest", road, "--ruleset", "jtg", "--out", out, "-q")
    _, _, err = run(*args, "--lang", "zh")
    assert err.splitlines()[-1] == (
        f"aligncheck：--out {out}：文件含 IfcGradientCurve（路线的几何表达）："
        "只改写各段会使二者不符；未写出任何文件（--out FILE.csv 可写出变坡点表）")
    _, _, err = run(*args)
    assert err.splitlines()[-1] == (
        f"aligncheck: --out {out}: the file has an IfcGradientCurve (the alignment's geometric "
        "representation): rewriting the segments alone would leave it disagreeing; nothing "
        "written (--out FILE.csv writes a PVI table)")


BAD_VALUES = [
    ('name = "wuling-wlq2110"', "name = 7", "[vehicle]：键 'name' 须为字符串，而不是 int 7",
     "[vehicle]: key 'name' must be a string, not int 7"),
    ("mass_kg = 1624.5", "mass_kg = -3", "[vehicle]：键 'mass_kg' 须为正数，而不是 int -3",
     "[vehicle]: key 'mass_kg' must be a positive number, not int -3"),
]


@pytest.mark.parametrize("old,new,zh,en", BAD_VALUES)
def test_a_vehicle_files_wrong_value_in_chinese(run, tmp_path, old, new, zh, en):
    bundled = (SAMPLES.parent / "vehicles" / "wuling-wlq2110.toml").read_text()
    path = tmp_path / "v.toml"
    path.write_text(bundled.replace(old, new))
    args = ("simulate", HUASHAN, "--vehicle", path, "--speed", "40")
    _, _, err = run(*args, "--lang", "zh")
    assert err.splitlines() == [f"aligncheck：规则集或车辆文件错误：{path}：{zh}"]
    _, _, err = run(*args)
    assert err.splitlines() == [f"aligncheck: ruleset/vehicle error: {path}: {en}"]


def test_a_ruleset_files_wrong_table_in_chinese(run, tmp_path):
    jtg = (SAMPLES.parent / "rulesets" / "jtg.toml").read_text()
    path = tmp_path / "r.toml"
    path.write_text(jtg.replace('"120" = { "3" = 900, "4" = 700 }', '"120" = { "3" = "a" }', 1))
    _, _, err = run(HUASHAN, "--ruleset", path, "--lang", "zh")
    assert err.splitlines() == [f"aligncheck：规则集或车辆文件错误：{path}：[rules.LSL]：键 "
                                "'max_length_m' 120.3：'a' 须为以米计的数值"]
    path.write_text(jtg.replace("max_grade_percent = {", "max_grade_percent = 5 #", 1))
    _, _, err = run(HUASHAN, "--ruleset", path, "--lang", "zh")
    table = '须为“速度 = 数值”的表，如 {"60" = 6.0}'
    assert err.splitlines()[-1].endswith(f"键 'max_grade_percent' {table}")


@pytest.mark.parametrize("args,said", [
    (("--bogus",), "aligncheck：错误：无法识别的参数：--bogus"),
    (("--ruleset",), "aligncheck：错误：参数 --ruleset：需要一个值"),
    (("--dxf-mode", "x"),
     "aligncheck：错误：参数 --dxf-mode：无效的选项：'x'（可选：'auto', 'profile', '3d'）"),
    (("--design-speed", "abc"), "aligncheck：错误：参数 --design-speed：'abc' 不是数值"),
    (("-q", "-v"), "aligncheck：错误：参数 -v/--verbose：不能与参数 -q/--quiet 同时使用"),
])
def test_argparse_usage_errors_are_chinese_under_lang_zh(run, args, said):
    """The second trial found argparse's usage errors English under --lang zh; in English they
    stay argparse's own."""
    from conftest import SAMPLES

    code, _, err = run(SAMPLES / "huashan-scenic.xml", "--lang", "zh", *args)
    assert code == 2 and err.rstrip().splitlines()[-1] == said
    # the usage line above it too (the fourth trial: "usage:" stayed English), its options'
    # continuation lines under the first option as in English
    zh_usage = err.splitlines()[:2]
    code, _, err = run(SAMPLES / "huashan-scenic.xml", *args)
    assert code == 2 and err.rstrip().splitlines()[-1].startswith("aligncheck: error: ")
    en_usage = err.splitlines()[:2]
    assert zh_usage[0] == "用法： " + en_usage[0].removeprefix("usage: ")
    assert zh_usage[1] == en_usage[1]
