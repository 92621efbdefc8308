"""Issue 23, item 11: the Chinese (and English) a reviewer reads. The paper's Table 3 is not 规范表;
切线长 is a curve's T, not a grade segment; the MLS/LSL passing clause reads whole in both
languages; the simulation's side is a loss (降速), not a speed; the bundled rulesets' own texts
have Chinese; no half-English issue lines."""

import re
import tomllib

import pytest
from conftest import SAMPLES, landxml

from alignment_check import ruleset
from alignment_check.config.files import data_dir
from alignment_check.errors import ConfigError
from alignment_check.model import Finding
from alignment_check.phrasebook import template
from alignment_check.rules import evidence

ENGLISH = re.compile(r"[A-Za-z]{3,}")
# what may stay Latin in Chinese: codes, units, options, standards' and tools' names, file texts
ALLOWED = re.compile(r"JTG D20-2017|JTG B01|MLS|LSL|IVL|MVL|km/h|--[a-z-]+|free_grade_percent|"
                     r"Experimental-Numerical Study of Indexation of Scenic Road Vertical Alignment in China|"
                     r"jinlong-xmq6801g|jtg|scenic|[A-Z]{2,}(-[A-Z]+)*|Lmax|[a-z]+(_[a-z]+)+|[\w/.-]+\.(?:py|md)|FILE|"
                     r"\bft\b|\bm\b")


def _chinese_only(text: str) -> bool:
    return not ENGLISH.search(ALLOWED.sub("", text))


def test_summary_and_evidence_say_tabulated_limits_not_the_code(run):
    _, out, _ = run(SAMPLES / "huashan-scenic.xml", "--lang", "zh")
    assert "规范表" not in out
    assert out.splitlines()[-1].startswith("aligncheck：1 个文件") and "2 处表列限值与仿真结论不一致" in out
    assert "此处表列限值更严" in out


def _table_finding(loss):
    return Finding("LSL", "error", 0, 100, 1, 1, "m", "c", "m",
                   simulated={"vehicle": "bus", "direction": "forward", "min_speed_kmh": 40 - loss,
                              "loss_kmh": loss, "agrees": False})


def test_the_simulated_side_is_a_loss_not_a_speed():
    assert evidence.describe(_table_finding(6.3), "zh").startswith("仿真：降速 6.3 km/h（bus 正向，最低 33.7 km/h）")
    assert evidence.describe(_table_finding(0.0), "zh").startswith("仿真：未降速（bus 正向，最低 40.0 km/h）")
    assert evidence.describe(_table_finding(6.3)).startswith("simulated: a loss of 6.3 km/h (bus forward")
    assert evidence.describe(_table_finding(0.0)).startswith("simulated: no speed loss (bus forward")


def test_vc_overlap_names_the_grade_segment_not_the_tangent_length():
    zh = template("finding.VC-OVERLAP", "zh")
    assert "切线" not in zh and "坡段 {from}–{to}" in zh and "坡段长 {limit} m" in zh


def test_passing_clause_reads_whole_in_both_languages(run, write):
    for lang, none in (("en", "MLS/LSL fail at every tabulated speed"), ("zh", "MLS/LSL 在表列各速度下均不通过")):
        _, out, err = run(SAMPLES / "huashan-scenic.xml", "--lang", lang, "-v")
        text = out + err
        assert none in text and "none of the tabulated" not in text and "通过的最高速度 无" not in text
    gentle = write("gentle.xml", landxml("<PVI>0 100</PVI><PVI>1000 110</PVI>"))
    _, out, err = run(gentle, "--ruleset", "jtg", "--design-speed", "80", "-v")
    assert "MLS/LSL pass at up to 120 km/h" in out + err


# The ruleset texts a reviewer reads: the header's prose and each rule's clause and source.
PROSE = ("title", "source", "default_speed_reason", "between_rows_reason", "beyond_last_row_reason",
         "limit_tolerance_reason", "speed_column_reason", "altitude_reason", "clause")


@pytest.mark.parametrize("name", ["jtg", "scenic"])
def test_bundled_rulesets_have_chinese_for_their_texts(name):
    data = tomllib.loads((data_dir("rulesets") / f"{name}.toml").read_text("utf-8"))
    rs = ruleset.load(name)
    texts = [v for k, v in data["ruleset"].items() if k in PROSE]
    texts += [v for t in data["rules"].values() for k, v in t.items() if k in PROSE]
    assert texts
    for text in texts:
        zh = rs.text(text, "zh")
        assert zh != text or text.startswith("JTG D20-2017 §"), text  # a bare clause number reads the same
        assert _chinese_only(zh), zh
        assert rs.text(text, "en") == text
    assert all(_chinese_only(rs.text(n, "zh")) and rs.text(n, "zh") != n for n in rs.notes)


def test_a_zh_key_naming_no_text_is_refused(tmp_path):
    jtg = (data_dir("rulesets") / "jtg.toml").read_text("utf-8").split("\n[zh]\n")[0]
    path = tmp_path / "own.toml"
    path.write_text(jtg + '\n[zh]\n"rules.MLS.sorce" = "错"\n', "utf-8")
    with pytest.raises(ConfigError, match=r"\[zh\]: 'rules.MLS.sorce' names no text of this file"):
        ruleset.load(str(path))
    path.write_text(jtg + '\n[zh]\n"rules.MLS.clause" = "条款"\n', "utf-8")
    rs = ruleset.load(str(path))
    assert rs.text("JTG D20-2017 §8.2", "zh") == "条款" and rs.text(rs.source, "zh") == rs.source


def test_speed_default_and_rule_notes_read_in_chinese(run, write):
    _, out, err = run(SAMPLES / "scenic.zdm", "--lang", "zh", "-v", "--reconstruction")
    lines = [ln for ln in (out + err).splitlines() if "SPEED-DEFAULT" in ln or "RULE-NOTE" in ln]
    assert len(lines) >= 2  # the default speed, the allowance not used (and what the file lacks)
    for ln in lines:
        assert _chinese_only(ln.split(": ", 3)[-1]), ln
    # the altitude note quotes the ruleset's reason: in Chinese too
    path = write("high.xml", landxml("<PVI>0 3100</PVI><PVI>500 3120</PVI>"))
    _, out, err = run(path, "--lang", "zh", "-v", "--design-speed", "40")
    notes = [ln for ln in (out + err).splitlines() if "RULE-NOTE" in ln]
    assert any("道路最高达 3120 m：最大纵坡未作高原折减（景区规则集的限值取自电动客车" in n for n in notes)
    assert all(_chinese_only(n.split(": ", 3)[-1]) for n in notes), notes


def test_cover_and_ruleset_sheet_in_chinese(run, tmp_path):
    from openpyxl import load_workbook

    out = tmp_path / "zh.xlsx"
    run(SAMPLES / "huashan-scenic.xml", "--lang", "zh", "--out", out, "-q")
    wb = load_workbook(out)
    info = {r[0].value: r[1].value for r in wb["报告信息"].iter_rows() if r[0].value}
    assert info["规则集来源"].startswith("《Experimental-Numerical Study") and "表 2、表 3" in info["规则集来源"]
    assert info["规则集"].startswith("scenic") and info["规则集"].endswith(": 电动客车景区道路（论文表 3，理论值）＋其余按 JTG D20-2017")
    cells = [c.value for row in wb["规则集"].iter_rows() for c in row if isinstance(c.value, str)]
    assert "景区道路论文表 3（LSL，理论值）" in cells
    assert not any("paper Table 3" in c for c in cells)


def test_no_issue_of_the_samples_and_corpus_is_left_in_english():
    """Every issue the samples and the corpus raise (LandXML, CSV, .zdm, DXF, IFC) has its Chinese
    twin: no half-English issue line under --lang zh."""
    from pathlib import Path

    from conftest import CORPUS

    from alignment_check.pipeline import Options, check_file
    from alignment_check.words import issue_text

    rs = ruleset.load("scenic")
    files = [p for p in [*SAMPLES.iterdir(), *CORPUS.iterdir(), *(CORPUS / "ifc").iterdir()]
             if p.is_file() and p.suffix.lower() in (".xml", ".csv", ".zdm", ".dxf", ".ifc")]
    assert len(files) >= 10
    seen = set()
    for path in files:
        fr = check_file(str(path), rs, Options())
        for i in [*fr.issues, *(i for p in fr.profiles for i in p.issues)]:
            seen.add(i.code)
            assert i.words and issue_text(i, "zh") != i.message, (Path(path).name, i.code, i.message)
    assert {"DXF-MODE", "IFC-SCHEMA", "SPEED-DEFAULT", "COLUMN-UNUSED", "CHAIN"} <= seen


def test_the_findings_clauses_read_in_chinese_in_the_text_under_lang_zh(run):
    """The ruleset's clause of each finding in the report's language (its [zh] text; the
    new-user trial read "scenic-road paper Table 3 (LSL, Theo.)" in a Chinese report); English
    unchanged."""
    from conftest import SAMPLES

    _, zh, _ = run(SAMPLES / "huashan-scenic.xml", "--lang", "zh")
    _, en, _ = run(SAMPLES / "huashan-scenic.xml")
    assert "(景区道路论文表 3（LSL，理论值）)" in zh and "Theo." not in zh
    assert "(scenic-road paper Table 3 (LSL, Theo.))" in en


def test_the_findings_clauses_read_in_chinese_in_the_workbook_under_lang_zh(run, tmp_path):
    """The workbook's Findings rows carry the clause in the report's language too, in one file's
    run and in a batch's workers alike."""
    import shutil

    from openpyxl import load_workbook

    from conftest import SAMPLES

    folder = tmp_path / "in"
    folder.mkdir()
    for name in ("a.xml", "b.xml"):
        shutil.copy(SAMPLES / "huashan-scenic.xml", folder / name)
    for target, jobs in ((SAMPLES / "huashan-scenic.xml", "1"), (folder, "2")):
        out = tmp_path / f"zh-{jobs}.xlsx"
        run(target, "--lang", "zh", "--jobs", jobs, "--out", out)
        cells = {c.value for ws in load_workbook(out).worksheets[:4] for row in ws.iter_rows() for c in row}
        assert "景区道路论文表 3（LSL，理论值）" in cells and "scenic-road paper Table 3 (LSL, Theo.)" not in cells


def test_every_severity_setting_of_the_ruleset_sheet_reads_in_chinese():
    """A rule's severities (severity, general_severity, rounding_severity, ...) are words of the
    sheet's language (the trial read "warning" on a Chinese Ruleset sheet)."""
    from alignment_check.writers.xlsx.tables import _setting

    for key in ("general_severity", "rounding_severity"):
        assert _setting(key, "warning", "zh") == "警告"
        assert _setting(key, "warning", "en") == "warning"


def test_the_fits_notes_read_in_chinese(run):
    """A drawn profile's points fitted (RESAMPLED, FITTED): their notes in Chinese under
    --lang zh, the English unchanged."""
    from conftest import SAMPLES

    _, zh, _ = run(SAMPLES / "huashan-profile.dxf", "--lang", "zh", "-v")
    _, en, _ = run(SAMPLES / "huashan-profile.dxf", "-v")
    assert "FITTED: 2801 个点拟合为 7 条直坡段与 6 个竖曲线" in zh and "points fitted as" not in zh
    assert "RESAMPLED: 点距不均" in zh
    assert "FITTED: 2801 points fitted as 7 tangents and 6 vertical curves (line tolerance 2.0 mm" in en
