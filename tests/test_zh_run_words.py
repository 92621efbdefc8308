"""A run under ``--lang zh`` says its own words in Chinese (#23 item 11's gaps): a file's failure
(cannot read, malformed XML, merge-conflict markers, binary data, a wrong format, no such
alignment) in the text, the Summary and the Failed sheet; the progress lines and "workbook
written" on stderr; the usage errors caught after argparse. The JSON keeps the English, and an
English run is worded as before. argparse's own messages (``error: argument --design-speed:
...``, ``usage: ...``) stay English."""

import json
import re

import pytest

from conftest import SAMPLES

HUASHAN = SAMPLES / "huashan-scenic.xml"

#: Latin text a Chinese line of ours may hold: paths, option names and values, rule and issue
#: codes, units, the tool's name, the ruleset's policy word, a quoted name.
KEPT = re.compile(r"/\S+|--[a-z-]+([= ][^\s：]+)?|'[^']*'|\b[A-Z][A-Z0-9-]*\b|km/h|aligncheck|"
                  r"next-steeper|\.xlsx|X,Y")


def english_words(line: str) -> list[str]:
    return re.findall(r"[A-Za-z]{3,}", KEPT.sub("", line))


FAILURES = [
    ("missing.xml", None, "无法读取：文件或文件夹不存在"),
    ("c.ifc", b"<<<<<<< HEAD\nISO-10303-21;\n",
     "第 1 行：git 合并冲突标记 '<<<<<<<'：文件中含两个版本，请先解决冲突"),
    ("t.ifc", b"ISO-10303-21;\nDATA;\n", "第 3 行：文件不完整：未以 END-ISO-10303-21; 结尾"),
    ("b.csv", b"x\x00y\n", "第 1 行第 2 列：二进制数据（含 NUL 字节）：不是文本表格"),
    ("x.csv", b'<?xml version="1.0"?><x/>',
     "这是 XML 文件（LandXML？），不是文本表格：请使用 .xml 扩展名"),
    ("d.csv", b"0\nSECTION\n", "这是 DXF 图形，不是文本表格：请使用 .dxf 扩展名"),
    ("n.xml", b'<?xml version="1.0"?><LandXML></LandXML>', "文件中没有 <Alignment>"),
    ("n.csv", b"station,elevation\n0,100\n100,abc\n", "第 3 行第 2 列：高程 'abc' 不是数字"),
    ("s.csv", b"station,elevation\n100,100\n50,101\n",
     "第 3 行：桩号 K0+050.000 位于 K0+100.000（第 2 行）之后：桩号须递增"),
    ("h.zdm", b"HELLO\n1\n", "第 1 行：第一行不是 HINTCAD<version>_ZDM_SHUJU"),
    ("e.csv", b"station,elevation\n", "没有数据行"),
    ("p.csv", b"station,elevation\n0,100\n", "表格：仅 1 个不同的点：纵断面至少需要两个"),
    ("g.csv", b"\xff\xfe\xfd\xfc\n",
     "第 1 行第 1 列：既不是 UTF-8 也不是 GBK/GB18030 文本（偏移 0 处字节无效）"),
]


@pytest.mark.parametrize("name,data,zh", FAILURES, ids=[f[0] for f in FAILURES])
def test_a_file_that_cannot_be_read_fails_in_chinese(run, tmp_path, name, data, zh):
    path = tmp_path / name
    if data is not None:
        path.write_bytes(data)
    code, out, err = run(path, "--lang", "zh", "-q")
    assert code == 2 or code == 0 or code == 1
    (line,) = [ln for ln in out.splitlines() if ln.startswith(str(path))]
    assert line == f"{path}: 失败: {zh}"
    code, doc, _ = run(path, "--format", "json", "--lang", "zh", "-q")
    (f,) = json.loads(doc)["files"]
    assert f["status"] == "failed" and not re.search("[\u4e00-\u9fff]", f["error"])  # JSON: English
    code, en, _ = run(path, "-q")
    (line,) = [ln for ln in en.splitlines() if ln.startswith(str(path))]
    assert line.startswith(f"{path}: failed: ") and line.endswith(f["error"])


def test_malformed_xml_names_its_place_in_chinese(run, write):
    path = write("bad.xml", "<LandXML><Alignments")
    _, out, _ = run(path, "--lang", "zh", "-q")
    assert f"{path}: 失败: 第 1 行第 9 列：XML 格式不正确（标记未闭合）" in out.splitlines()
    _, out, _ = run(path, "-q")
    english = f"{path}: failed: line 1, column 9: not well-formed XML (unclosed token)"
    assert english in out.splitlines()


def test_no_such_alignment_in_chinese(run):
    _, out, _ = run(HUASHAN, "--alignment", "nope", "--lang", "zh", "-q")
    assert f"{HUASHAN}: 失败: 没有名为 'nope' 的路线（文件中有：Scenic-A）" in out.splitlines()


def test_the_workbook_shows_a_failed_file_in_chinese(run, tmp_path):
    import openpyxl

    conflict = tmp_path / "c.ifc"
    conflict.write_bytes(b"<<<<<<< HEAD\nISO-10303-21;\n")
    out = tmp_path / "r.xlsx"
    code, _, err = run(HUASHAN, conflict, "--lang", "zh", "--out", out, "--jobs", "1")
    wb = openpyxl.load_workbook(out)
    failed = [c.value for row in wb["失败文件"].iter_rows() for c in row
              if isinstance(c.value, str)]
    assert "第 1 行：git 合并冲突标记 '<<<<<<<'：文件中含两个版本，请先解决冲突" in failed
    summary = [c.value for row in wb["汇总"].iter_rows() for c in row if isinstance(c.value, str)]
    assert any("git 合并冲突标记" in v for v in summary)
    lines = err.splitlines()
    assert lines[-1] == f"aligncheck：审查报告已写入 {out}"
    progress = [ln for ln in lines if "预计还需" in ln]
    assert progress and all(ln.startswith("aligncheck：") and "个文件" in ln for ln in progress)
    assert all(not english_words(ln) for ln in lines), lines


def test_an_english_run_says_its_stderr_lines_as_before(run, tmp_path):
    out = tmp_path / "r.xlsx"
    _, _, err = run(HUASHAN, tmp_path / "missing.xml", "--out", out, "--jobs", "1")
    lines = err.splitlines()
    assert lines[-1] == f"aligncheck: workbook written to {out}"
    assert re.fullmatch(r"aligncheck: 2/2 files, 1 failed, ETA 0 s", lines[1]), lines


USAGE = [
    ((HUASHAN, "--design-speed", "55"),
     "aligncheck：--design-speed 55 km/h 不在规则集 'scenic' 中；"
     "该规则集有 60, 50, 40, 30 km/h（不在速度之间内插）"),
    ((), "aligncheck：请至少给出一个 PATH 或 --manifest FILE（见 aligncheck --help）"),
    ((HUASHAN, "--out", "/nonexistent-folder/r.xlsx"),
     "aligncheck：--out /nonexistent-folder/r.xlsx：文件夹 /nonexistent-folder 不存在"),
    ((HUASHAN, "--out", "r.txt"), "aligncheck：--out r.txt：审查报告须以 .xlsx 结尾"),
    ((HUASHAN, "--out", HUASHAN.with_suffix(".xlsx").parent),
     f"aligncheck：--out {HUASHAN.parent} 是文件夹"),
    ((HUASHAN, "--dxf-origin", "1,q"),
     "aligncheck：--dxf-origin 须为 X,Y（有限数，在 ±2e+06 以内），而不是 '1,q'"),
]


@pytest.mark.parametrize("args,zh", USAGE)
def test_usage_errors_in_chinese(run, args, zh):
    code, out, err = run(*args, "--lang", "zh")
    assert code == 2 and out == ""
    assert err.splitlines() == [zh]
    assert not english_words(zh)
    code, _, err_en = run(*args)  # in English as before, worded from the same entry
    assert code == 2 and err_en.startswith("aligncheck: ") and english_words(err_en)


def test_no_input_files_in_chinese(run, tmp_path):
    (tmp_path / "notes.txt").write_text("x")
    code, _, err = run(tmp_path, "--lang", "zh")
    assert (code, err.strip()) == (2, f"aligncheck：在 {tmp_path} 中未找到输入文件（跳过了 1 个其他文件）")  # noqa: E501
    _, _, err = run(tmp_path)
    assert err.strip() == f"aligncheck: no input files found in {tmp_path} (1 other files skipped)"


def test_the_lang_is_read_from_the_command_line_as_argparse_would():
    from alignment_check.cli import _lang

    assert _lang(["a.xml", "--lang", "zh"]) == "zh" and _lang(["--lang=zh"]) == "zh"
    assert _lang(["a.xml"]) == "en" and _lang(["--", "--lang", "zh"]) == "en"


def test_a_system_reason_is_chinese_for_the_usual_errors():
    import errno

    from alignment_check.files import os_reason

    r = os_reason(OSError(errno.EACCES, "Permission denied"))
    assert r == ("Permission denied", "没有访问权限")
    odd = os_reason(OSError(errno.EXDEV, "Invalid cross-device link"))
    # the system's words where the book has none
    assert odd.zh == odd.en == "Invalid cross-device link"



# -- The readers' own reasons, the batch's, a manifest row's, a ruleset file's and `rules` (#23
# item 11): each in Chinese under --lang zh, in English as before. ----------------------------

SEGMENT_HEAD = (b"Entity,PredefinedType,Start Dist Along,Horizontal Length,Start Height,"
                b"Start Gradient,End Gradient,RadiusOfCurvature\n")
SEGMENT = b"IfcAlignmentVerticalSegment,"
OLD_IFC = (b"ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nFILE_SCHEMA(('IFC2X3'));\n"
           b"ENDSEC;\nDATA;\nENDSEC;\nEND-ISO-10303-21;\n")


def _landxml(profile: str, plan: str = "") -> bytes:
    return ('<?xml version="1.0"?>\n<LandXML xmlns="http://www.landxml.org/schema/LandXML-1.2">'
            '<Units><Metric linearUnit="meter"/></Units><Alignments>'
            f'<Alignment name="A" staStart="0" length="1000">{plan}<Profile name="P">{profile}'
            '</Profile></Alignment></Alignments></LandXML>').encode()


PA = "Alignment[A]/Profile[P]/ProfAlign[PA]"
READER_FAILURES = [
    ("neg.xml", _landxml('<ProfAlign name="PA"><PVI>0 100</PVI><ParaCurve length="-50">'
                         '500 110</ParaCurve><PVI>1000 100</PVI></ProfAlign>'),
     f"{PA}/ParaCurve[1]：属性 'length' 为负：-50"),
    ("empty.xml", _landxml('<ProfAlign name="PA"></ProfAlign>'),
     f"{PA}：ProfAlign 中没有变坡点，也没有竖曲线"),
    ("pvi.xml", _landxml('<ProfAlign name="PA"><PVI>0</PVI></ProfAlign>'),
     f"{PA}/PVI[1]：应为“桩号 高程”，实为 '0'"),
    ("root.xml", b'<?xml version="1.0"?>\n<Foo/>\n', "根元素是 <Foo>，不是 <LandXML>"),
    ("plus.csv", b"station,elevation\n0+000,100\n0+1500,101\n",
     "第 3 行第 1 列：桩号 '0+1500'：'+' 之后的部分须小于 1000"),
    ("cell.csv", b"station,elevation\n0,100\n100,\n",
     "第 3 行：缺少高程（第 2 列）：该单元格为空"),
    ("huge.csv", b"station,elevation\n0,100\n100,1e7\n",
     "第 3 行：高程 1e+07 m：超出 ±2000 公里，不可能有道路；请检查单位与列"),
    ("type.csv", SEGMENT_HEAD + SEGMENT + b".CLOTHOID.,0,100,100,0.01,0.02,\n",
     "第 2 行：不支持竖向线元类型 'CLOTHOID'（支持 CONSTANTGRADIENT、PARABOLICARC、CIRCULARARC）"),
    ("height.csv", SEGMENT_HEAD + SEGMENT + b".CONSTANTGRADIENT.,0,100,,0.01,0.01,\n",
     "第 2 行：缺少起点高程（StartHeight）"),
    ("ratio.csv", SEGMENT_HEAD + SEGMENT + b".CONSTANTGRADIENT.,0,100,100,5,5,\n",
     "第 2 行：起点坡度 5：IFC 的坡度为比值（0.05 = 5%）；大于 1 不可能是道路（是否为百分数？）"),
    ("old.ifc", OLD_IFC,
     "HEADER/FILE_SCHEMA：模式 IFC2X3 中没有 IfcAlignmentVertical（仅 IFC 4.3 有；更早的文件以 "
     "IfcAlignment2DVertical 描述纵断面）"),
]


@pytest.mark.parametrize("name,data,zh", READER_FAILURES, ids=[f[0] for f in READER_FAILURES])
def test_a_readers_reason_is_chinese(run, tmp_path, name, data, zh):
    path = tmp_path / name
    path.write_bytes(data)
    _, out, _ = run(path, "--lang", "zh", "-q")
    assert f"{path}: 失败: {zh}" in out.splitlines()
    _, doc, _ = run(path, "--format", "json", "-q")
    (f,) = json.loads(doc)["files"]
    # the JSON keeps the English, which the English text shows as before
    assert f["status"] == "failed" and not re.search("[\u4e00-\u9fff]", f["error"])
    _, en, _ = run(path, "-q")
    assert f"{path}: failed: {f['error']}" in en.splitlines() and english_words(f["error"])


def test_a_dxf_reason_is_chinese(run, tmp_path):
    import ezdxf

    path = tmp_path / "empty.dxf"
    ezdxf.new().saveas(path)
    _, out, _ = run(path, "--lang", "zh", "-q")
    zh = "模型空间中没有 LINE、ARC、LWPOLYLINE 或 POLYLINE 实体"
    assert f"{path}: 失败: {zh}" in out.splitlines()
    _, out, _ = run(path, "-q")
    en = "no LINE, ARC, LWPOLYLINE or POLYLINE entity in model space"
    assert f"{path}: failed: {en}" in out.splitlines()


def test_a_plan_that_cannot_be_read_is_a_chinese_issue(run, tmp_path):
    path = tmp_path / "rot.xml"
    path.write_bytes(_landxml(
        '<ProfAlign name="PA"><PVI>0 100</PVI><PVI>1000 100</PVI></ProfAlign>',
        '<CoordGeom><Curve rot="left" radius="500" length="100"><Start>0 0</Start>'
        '<Center>0 500</Center><End>100 10</End></Curve></CoordGeom>'))
    at = "[Alignment[A]/CoordGeom/Curve[1]@rot]"
    _, out, _ = run(path, "--lang", "zh", "-q")
    zh = "未使用平面线形：rot 'left'：应为 cw（顺时针）或 ccw（逆时针）"
    assert f"{path}: 警告: PLAN-ERROR: {zh} {at}" in out.splitlines()
    _, out, _ = run(path, "-q")
    en = "the plan is not used: rot 'left': expected cw or ccw"
    assert f"{path}: warning: PLAN-ERROR: {en} {at}" in out.splitlines()


def test_a_failed_profile_beside_a_good_one_is_chinese(run, tmp_path):
    path = tmp_path / "two.xml"
    path.write_bytes(_landxml('<ProfAlign name="good"><PVI>0 100</PVI><PVI>1000 101</PVI>'
                              '</ProfAlign><ProfAlign name="bad"></ProfAlign>'))
    at = "Alignment[A]/Profile[P]/ProfAlign[bad]"
    _, out, _ = run(path, "--lang", "zh", "-q")
    (line,) = [ln for ln in out.splitlines() if "失败" in ln and ln.startswith(str(path))]
    assert line.endswith(f"失败: {at}：ProfAlign 中没有变坡点，也没有竖曲线")
    _, out, _ = run(path, "-q")
    en = f"failed: {at}: ProfAlign has no PVI or curve"
    assert any(ln.endswith(en) for ln in out.splitlines())


def test_a_cross_fall_table_error_is_chinese(run, tmp_path):
    sx = tmp_path / "sx.csv"
    sx.write_bytes(b"station,left,right\n0,2,2\n100,40,2\n")
    code, _, err = run(HUASHAN, "--superelevation", sx, "--lang", "zh")
    zh = "第 3 行：左侧横坡 40%：超过 30%，不是行车道的横坡（该列以百分数计）"
    assert code == 2 and err.splitlines() == [f"aligncheck：--superelevation {sx}：{zh}"]
    _, _, err = run(HUASHAN, "--superelevation", sx)
    en = ("line 3: left cross-fall 40 %: more than 30 % is no carriageway's (the column is in "
          "percent)")
    assert err.splitlines() == [f"aligncheck: --superelevation {sx}: {en}"]


def test_a_manifests_rows_fail_in_chinese(run, tmp_path):
    import shutil

    shutil.copy(HUASHAN, tmp_path / "h.xml")
    manifest = tmp_path / "m.csv"
    manifest.write_text("path,design speed,ruleset\n../x.xml,,\nh.xml,fast,\nh.xml,,nope\n"
                        "h.xml,55,\n")
    _, out, _ = run("--manifest", manifest, "--lang", "zh", "-q", "--jobs", "1")
    lines = out.splitlines()
    at, h = f"失败: 清单文件 {manifest}", f"{tmp_path}/h.xml"
    assert (f"{tmp_path}/../x.xml: {at} 第 2 行：路径 '../x.xml' "
            "超出清单文件所在的文件夹（已解析符号链接）") in lines
    # h.xml's three rows told apart by their line, ruleset and speed
    assert f"{h} [第 3 行，scenic]: {at} 第 3 行：设计速度 'fast' 不是正数" in lines
    # the row's ruleset as it wrote it, named once (it read "[第 4 行，-]", the path twice)
    assert (f"{h} [第 4 行，nope]: {at} 第 4 行：规则集 'nope' 既不是清单文件所在文件夹中的文件，"
            "也不是内置规则集（jtg, scenic）") in lines
    assert (f"{h} [第 5 行，scenic，55 km/h]: {at} 第 5 行：设计速度 55 km/h 不在规则集 'scenic' 中"
            "（该规则集有 60, 50, 40, 30 km/h）") in lines
    _, out, _ = run("--manifest", manifest, "-q", "--jobs", "1")
    assert (f"{h} [line 5, scenic, 55 km/h]: failed: manifest {manifest}, line 5: design speed "
            "55 km/h is not in ruleset 'scenic' (60, 50, 40, 30 km/h)") in out.splitlines()


def test_a_ruleset_files_error_is_chinese(run, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[rules]\n")
    cases = [((HUASHAN, "--ruleset", bad), f"{bad}：缺少 [ruleset] 表",
              f"{bad}: missing [ruleset] table"),
             ((HUASHAN, "--ruleset", "nope"),
              "未知的规则集 'nope'；内置的有：jtg, scenic（或给出 .toml 文件的路径）",
              "unknown ruleset 'nope'; bundled: jtg, scenic (or give the path of a .toml file)")]
    for args, zh, en in cases:
        code, _, err = run(*args, "--lang", "zh")
        assert (code, err.splitlines()) == (2, [f"aligncheck：规则集或车辆文件错误：{zh}"])
        code, _, err = run(*args)
        assert (code, err.splitlines()) == (2, [f"aligncheck: ruleset/vehicle error: {en}"])


def test_the_batchs_own_failures_are_chinese():
    from alignment_check.batch import _death, _failed
    from alignment_check.words import worded

    died = _failed("a.xml", "file.worker-died", _death(-9))
    assert died.error == ("the worker process checking it died twice (killed by SIGKILL, as the "
                          "out-of-memory killer does); not checked")
    assert worded(died.error, died.error_words, "zh") == \
        "检查该文件的工作进程两次意外终止（被 SIGKILL 终止（系统内存不足时即如此终止进程））；" \
        "未检查"
    stopped = _failed("a.xml", "file.stopped", "300")
    assert stopped.error == "stopped after 300 s (a file takes seconds at most): not checked"
    assert worded(stopped.error, stopped.error_words, "zh") == \
        "300 秒后已停止（一个文件至多需要数秒）：未检查"
    assert worded("", _failed("a", "file.worker-died", _death(3)).error_words, "zh") == \
        "检查该文件的工作进程两次意外终止（退出状态 3）；未检查"


def test_internal_errors_and_memory_are_chinese(run, monkeypatch):
    from alignment_check import cli, pipeline, readers

    def boom(*args, **kwargs):
        raise ValueError("boom")

    def no_memory(*args, **kwargs):
        raise MemoryError

    monkeypatch.setattr(readers, "read", boom)
    _, out, _ = run(HUASHAN, "--lang", "zh", "-q", "--jobs", "1")
    assert f"{HUASHAN}: 失败: 读取时发生内部错误（ValueError: boom）" in out.splitlines()
    _, out, _ = run(HUASHAN, "-q", "--jobs", "1")
    assert f"{HUASHAN}: failed: internal error while reading (ValueError: boom)" in out.splitlines()
    monkeypatch.undo()
    monkeypatch.setattr(pipeline, "check_profile", no_memory)
    _, out, _ = run(HUASHAN, "--lang", "zh", "-q", "--jobs", "1")
    zh = "内存不足，无法检查（MemoryError）：对本机而言文件过大或格式有误"
    assert f"{HUASHAN}:Scenic-A: 失败: {zh}" in out.splitlines()
    monkeypatch.undo()
    monkeypatch.setattr(cli, "_run", no_memory)
    assert run(HUASHAN, "--lang", "zh")[2] == \
        "aligncheck：内存不足（MemoryError）：未写出任何文件\n"
    assert run(HUASHAN)[2] == "aligncheck: out of memory (MemoryError): nothing written\n"
    monkeypatch.setattr(cli, "_run", boom)
    assert run(HUASHAN, "--lang", "zh")[2] == \
        "aligncheck：内部错误（ValueError: boom）；加 -v 可显示回溯信息\n"
    assert run(HUASHAN)[2] == \
        "aligncheck: internal error (ValueError: boom); -v shows the traceback\n"


#: What `aligncheck rules --lang zh` may hold in Latin letters: rule codes, option names with their
#: argument, parameter keys and the ruleset's values (names, policy words, paths, severities).
RULES_KEPT = re.compile(r"--[a-z-]+( [A-Z]+)?|\b[a-z0-9]+([_-][a-z0-9]+)+\b|[\w/.-]+\.md|"
                        r"^\s+\w+ = .*$|\b[A-Z][a-z]*[A-Z][A-Za-z0-9]*|\b[A-Z][A-Z0-9-]*\b")


@pytest.mark.parametrize("ruleset", [(), ("--ruleset", "scenic"), ("--ruleset", "jtg")],
                         ids=["none", "scenic", "jtg"])
def test_rules_in_chinese(run, ruleset):
    code, zh, _ = run("rules", *ruleset, "--lang", "zh")
    assert code == 0
    lines = zh.splitlines()
    assert lines[0] == "限值的判定方法："
    assert "未检查（平纵组合设计要求中无可据以判定的数值者）：" in lines
    assert "  纵断面上不设断背曲线（两个同向竖曲线——凸接凸或凹接凹——之间夹短坡段）" in lines
    assert "MLS［纵坡］最大纵坡：坡段（上坡或下坡）陡于该速度的最大纵坡" in lines
    # no sentence of ours in English: at most a lone identifier between the Chinese
    english = re.compile(r"[A-Za-z]{3,}[ ,]+[A-Za-z]{3,}")
    assert [ln for ln in lines if english.search(RULES_KEPT.sub("", ln))] == []
    code, en, _ = run("rules", *ruleset)
    assert run("rules", *ruleset, "--lang", "en")[1] == en
    assert en.splitlines()[0] == "How limits are judged:" and len(en.splitlines()) == len(lines)


def test_every_rule_is_described_in_chinese():
    from alignment_check.phrasebook import BOOK
    from alignment_check.rules import SPECS
    from alignment_check.rules.plan import NOT_CHECKED

    ids = [(s, f, f"spec.{s.code}.{f}") for s in SPECS for f in ("summary", "measures", "lookup")]
    assert [key for _, _, key in ids if key not in BOOK] == []
    assert all(BOOK[key][0] == getattr(s, f) for s, f, key in ids)  # the spec's English as it is
    assert all(f"rules.not-checked.{n}" in BOOK and f"rules.not-checked.{n}.why" in BOOK
               for n in NOT_CHECKED)
