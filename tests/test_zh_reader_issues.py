"""Issue 23 ("second look", A): every issue a reader makes reads in Chinese under --lang zh. Four
CSV header messages (COLUMN-ASSUMED, COLUMN-UNUSED for a grade, tangent or slope-length column
and for a second column of a field, K-VALUE) were made without their phrasebook words and stayed
English. Here every reader issue path these inputs reach — each CSV header path by a table made
for it, then the samples, every file under tests/data (the corpus, the bad inputs, the trial's
hand files) — is run, and no issue line may be English alone: each holds Chinese, or only codes,
names and numbers."""

import re

import pytest
from conftest import DATA, SAMPLES

from alignment_check import ruleset
from alignment_check.pipeline import Options, check_file
from alignment_check.words import issue_text

CJK = re.compile(r"[\u3000-\u303f\u4e00-\u9fff\uff00-\uffef]")
# What an issue line may hold beside Chinese: quoted names from the file, codes, places, numbers.
CODES = re.compile(r"'[^']*'|\b[A-Z][A-Za-z0-9]*(?:[-#][A-Za-z0-9]+)*\b|[\d.,:+%#/ -]+")


def english_only(text: str) -> bool:
    """An issue line with no Chinese of ours (a quoted name from the file is not) and more than
    codes, names and numbers."""
    ours = re.sub(r"'[^']*'", " ", text)
    return not CJK.search(ours) and bool(re.search(r"[A-Za-z]{2,}", CODES.sub(" ", ours)))


def test_english_only_tells_english_from_codes_and_chinese():
    assert english_only("column 5 'grade' is not read: grades are computed")
    assert not english_only("第 5 列 'grade' 未读取")
    assert not english_only("IfcAlignmentVertical#73 K0+100.000 12.5 %")
    assert english_only("column 3 '坡长' is not read: slope lengths are computed")


def _lines(path) -> list[tuple[str, str, str]]:
    fr = check_file(str(path), ruleset.load("scenic"), Options())
    issues = [*fr.issues, *(i for p in fr.profiles for i in p.issues)]
    return [(i.code, i.message, issue_text(i, "zh")) for i in issues]


# One table for each path of the CSV header (readers/csvheader.py): the issue code it makes and
# a word of its English message.
HEADER_PATHS = [
    ("no-value", "No.,station,elevation\n1,0,100\n2,300,106\n3,600,100\n",
     "COLUMN-UNUSED", "no design value"),
    ("ground-read", "station,elevation,EG\n0,100,99\n300,106,105\n600,100,99\n",
     "COLUMN-GROUND", "ground line"),
    ("second-ground", "station,elevation,EG,OG\n0,100,99,98\n300,106,105,104\n600,100,99,98\n",
     "COLUMN-UNUSED", "ground line is not checked"),
    ("horizontal", "station,elevation,horizontal radius\n0,100,\n300,106,500\n600,100,\n",
     "COLUMN-UNUSED", "horizontal alignment"),
    ("unknown", "station,elevation,foo\n0,100,x\n300,106,y\n600,100,z\n",
     "COLUMN-UNUSED", "no such column"),
    ("tangent", "station,elevation,tangent length\n0,100,\n300,106,40\n600,100,\n",
     "COLUMN-UNUSED", "tangent lengths"),
    ("grade", "station,elevation,grade\n0,100,\n300,106,2\n600,100,-2\n",
     "COLUMN-UNUSED", "grades are computed"),
    ("slope-length", "桩号,高程,坡长\n0,100,\n300,106,300\n600,100,300\n",
     "COLUMN-UNUSED", "slope lengths"),
    ("twin", "station,elevation,VCL,curve length\n0,100,,\n300,106,200,200\n600,100,,\n",
     "COLUMN-UNUSED", "is read as the vertical curve length"),
    ("twin-bare", "station,elevation,VCL,length\n0,100,,\n300,106,200,300\n600,100,,300\n",
     "COLUMN-UNUSED", "a bare 'length'"),
    ("twin-elevation", "station,elevation,elevation\n0,100,1\n100,101,2\n200,99,3\n",
     "COLUMN-UNUSED", "is read as the elevation"),
    ("bare-length", "station,elevation,Length\n0,100,\n300,106,200\n600,100,\n",
     "COLUMN-ASSUMED", "bare length"),
    ("bare-segment", "station,elevation,length\n0,100,\n300,106,300\n700,100,400\n",
     "COLUMN-UNUSED", "distances between PVIs"),
    ("k-value", "Station (ft);Elevation (ft);K Value\n0;1000;\n1000;1050;50\n2000;1030;\n",
     "K-VALUE", "K = L/A"),
    # an IFC segment table (its note, metres assumed, a horizontal row, a gap, a radius off L/|Δg|)
    ("ifc-table", "Entity,PredefinedType,Start Dist Along,Horizontal Length,Start Height,"
     "Start Gradient,End Gradient,RadiusOfCurvature\n"
     "IfcAlignmentHorizontalSegment,LINE,0,500,0,0,0,\n"
     "IfcAlignmentVerticalSegment,CONSTANTGRADIENT,0,100,100,0.02,0.02,\n"
     "IfcAlignmentVerticalSegment,PARABOLICARC,100,80,102.5,0.02,-0.02,5000\n"
     "IfcAlignmentVerticalSegment,CONSTANTGRADIENT,180,100,102.8,-0.02,-0.02,\n",
     "IFC-DISCONTINUITY", "from the end of the one before"),
    # a curve whose length disagrees with its radius (the grade line's issue)
    ("curve-inconsistent",
     "station,elevation,curve length,radius\n0,100,,\n300,106,100,4000\n600,100,,\n",
     "CURVE-INCONSISTENT", "disagree"),
    ("capped", "station,elevation," + ",".join(f"Foo{k}" for k in range(30))
     + "\n0,100\n300,106\n600,100\n",
     "COLUMN-UNUSED", "more COLUMN-UNUSED"),
]


@pytest.mark.parametrize("name,table,code,says", HEADER_PATHS, ids=[p[0] for p in HEADER_PATHS])
def test_every_csv_header_issue_reads_in_chinese(tmp_path, name, table, code, says):
    path = tmp_path / f"{name}.csv"
    path.write_text(table, encoding="utf-8")
    lines = _lines(path)
    assert any(c == code and says in en for c, en, _ in lines), lines  # the path is reached
    assert not [(c, zh) for c, _, zh in lines if english_only(zh)]


def _inputs() -> list:
    roots = [SAMPLES, DATA]
    suffixes = (".xml", ".csv", ".zdm", ".dxf", ".ifc")
    return sorted(p for root in roots for p in root.rglob("*")
                  if p.is_file() and p.suffix.lower() in suffixes and "trucks" not in p.parts)


def test_no_reader_issue_of_the_samples_and_test_data_is_english_only():
    """Every file of the samples and tests/data (the corpus of public files, the bad inputs, the
    trial's hand files: many.csv, kft.csv, dupcol.csv, twoprof.xml) under --lang zh."""
    files = _inputs()
    assert len(files) >= 40 and any(p.parent.name == "trial10" for p in files)
    english = [(p.name, c, zh) for p in files for c, _, zh in _lines(p) if english_only(zh)]
    assert not english


def test_the_trial_tables_say_their_columns_in_chinese(run):
    """The trial's own commands: `aligncheck many.csv -v --lang zh` and its kin."""
    _, out, _ = run(DATA / "trial10" / "many.csv", "-v", "--lang", "zh")
    assert "第 4 列 'length' 按竖曲线长度读取" in out
    assert "第 5 列 'grade' 未读取：纵坡由桩号与高程计算" in out
    _, out, _ = run(DATA / "trial10" / "kft.csv", "-v", "--lang", "zh")
    assert "第 3 列 'K Value' 按 K = L/A" in out
    _, out, _ = run(DATA / "trial10" / "dupcol.csv", "-v", "--lang", "zh")
    assert "第 3 列 'elevation' 未读取：高程取自第 2 列 'elevation'" in out


# An IFC 4.3 vertical of three segments (the kink file of test_suggest_extras), its links to an
# alignment in {links}, more entities in {more}.
IFC = """ISO-10303-21;
HEADER;
FILE_DESCRIPTION(('ViewDefinition [Alignment-basedView]'),'2;1');
FILE_NAME('t.ifc','2026-12-22T00:00:00',(''),(''),'aligncheck test','aligncheck test','');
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
{links}
#50=IFCRELNESTS('0GNhYFugz4Gh44$8$Fqko$',$,$,$,#35,(#51,#52,#53));
#51=IFCALIGNMENTSEGMENT('3E$tla2_HEjwuYtnE$6PY3',$,$,$,$,$,$,#36);
#52=IFCALIGNMENTSEGMENT('3urAc_nzz8NQSN_mifiGIX',$,$,$,$,$,$,#37);
#53=IFCALIGNMENTSEGMENT('2LJesmETv6W9jWXnI$q1Aj',$,$,$,$,$,$,#38);
#36=IFCALIGNMENTVERTICALSEGMENT($,$,0.,100.,10.,0.02,0.02,$,.CONSTANTGRADIENT.);
#37=IFCALIGNMENTVERTICALSEGMENT($,$,100.,83.7136,12.,0.04,0.04,$,.CONSTANTGRADIENT.);
#38=IFCALIGNMENTVERTICALSEGMENT($,$,183.7136,0.,15.348544,0.04,0.04,$,.CONSTANTGRADIENT.);
{more}
ENDSEC;
END-ISO-10303-21;
"""
NESTED = "#28=IFCRELNESTS('1N2zlDRX17WvmZlqOPCij2',$,$,$,#26,(#35));"
# A second alignment 'A' nesting a copy of the vertical.
TWIN = """#126=IFCALIGNMENT('14Dz5xq4DDggI$Z3npg3oa',$,'A',$,$,$,$,$);
#127=IFCRELAGGREGATES('1$rjVQ4vH2pPczVl44IHbH',$,$,$,#1,(#126));
#135=IFCALIGNMENTVERTICAL('1BoqVrJALCiOIbFIvJPa6L',$,'V',$,$,$,$);
#128=IFCRELNESTS('2N2zlDRX17WvmZlqOPCij2',$,$,$,#126,(#135));
#150=IFCRELNESTS('1GNhYFugz4Gh44$8$Fqko$',$,$,$,#135,(#151,#152));
#151=IFCALIGNMENTSEGMENT('1E$tla2_HEjwuYtnE$6PY3',$,$,$,$,$,$,#136);
#152=IFCALIGNMENTSEGMENT('1urAc_nzz8NQSN_mifiGIX',$,$,$,$,$,$,#137);
#136=IFCALIGNMENTVERTICALSEGMENT($,$,0.,100.,10.,0.02,0.02,$,.CONSTANTGRADIENT.);
#137=IFCALIGNMENTVERTICALSEGMENT($,$,100.,0.,12.,0.02,0.02,$,.CONSTANTGRADIENT.);"""
OTHER = "#226=IFCALIGNMENT('24Dz5xq4DDggI$Z3npg3oa',$,'B',$,$,$,$,$);"
LINKS = [("assumed", "", "", "IFC-LINK-ASSUMED",
          "未关联到任何 IfcAlignment：按文件中唯一的路线 'A' 的纵断面读取"),
         ("missing", "", OTHER, "IFC-LINK-MISSING",
          "IfcAlignmentVertical#35 不属于任何 IfcAlignment：以其自身命名"),
         ("shared", NESTED, TWIN, "IFC-NAME-SHARED",
          "2 条 IfcAlignment 同名 'A'：分别报告为 'A (#26)'、'A (#126)'")]


@pytest.mark.parametrize("name,links,more,code,zh", LINKS, ids=[x[0] for x in LINKS])
def test_an_ifc_alignments_links_and_names_read_in_chinese(tmp_path, name, links, more, code, zh):
    path = tmp_path / f"{name}.ifc"
    path.write_text(IFC.replace("{links}", links).replace("{more}", more))
    said = [z for c, _, z in _lines(path) if c == code]
    assert said and zh in said[0]


def test_no_reader_makes_an_issue_without_its_words():
    """The rule the four CSV messages broke, for every reader (and the grade line they feed): an
    issue is made by ``words.issue`` (its phrasebook key and arguments, so a Chinese report words
    it), never as a bare ``Issue(code, message)``, which stays English under --lang zh."""
    import ast
    from pathlib import Path

    import alignment_check

    root = Path(alignment_check.__file__).parent
    files = [*sorted((root / "readers").rglob("*.py")), root / "gradeline.py"]
    bare = [f"{path.relative_to(root)}:{node.lineno}" for path in files
            for node in ast.walk(ast.parse(path.read_text(encoding="utf-8")))
            if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "Issue"]
    assert len(files) > 20 and not bare
