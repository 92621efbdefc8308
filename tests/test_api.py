"""The Python API: the CLI's JSON for the same files and options, its frames, typed options,
docs/api.md as doctests, python -m alignment_check."""

import doctest
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import alignment_check
from alignment_check.errors import UsageError
from conftest import CORPUS, SAMPLES

ROOT = Path(__file__).parent.parent
# Child Pythons import the package this test imports (the installed wheel in CI, a checkout
# under PYTHONPATH in development).
PACKAGE_PARENT = str(Path(alignment_check.__file__).resolve().parent.parent)
DXF = ["--dxf-origin", "100,50", "--dxf-station0", "0", "--dxf-datum", "1180", "--dxf-hscale", "0.0005",
       "--dxf-vscale", "0.005", "--design-speed", "40"]
DXF_KW = dict(dxf_origin=(100, 50), dxf_station0=0, dxf_datum=1180, dxf_hscale=0.0005, dxf_vscale=0.005,
              design_speed_kmh=40)

# (paths, CLI arguments, the same as API keywords)
CASES = [
    ([SAMPLES / "huashan-scenic.xml"], [], {}),
    ([SAMPLES / "huashan-scenic.xml", SAMPLES / "scenic.zdm", SAMPLES / "scenic-pvi-gbk.csv"],
     ["--ruleset", "jtg", "--vehicle", "jinlong-xmq6801g", "--design-speed", "40"],
     dict(ruleset="jtg", vehicle="jinlong-xmq6801g", design_speed_kmh=40)),
    ([SAMPLES / "huashan-profile.dxf"], DXF, DXF_KW),
    ([CORPUS / "ifc"], ["--ruleset", "jtg", "--design-speed", "60", "--road-class", "2"],
     dict(ruleset="jtg", design_speed_kmh=60, road_class=2)),
    ([CORPUS / "landxml_road_sample.xml"], ["--ruleset", "jtg", "--no-simulation", "--reconstruction"],
     dict(ruleset="jtg", simulation=False, reconstruction=True)),
]


def _cli(run, paths, args):
    code, out, err = run(*paths, *args, "--format", "json", "--jobs", "1", "-q")
    return code, out


@pytest.mark.parametrize("paths, args, kw", CASES)
def test_to_json_is_the_cli_document(run, paths, args, kw):
    code, out = _cli(run, paths, args)
    report = alignment_check.check([str(p) for p in paths], **kw)
    assert report.to_json() + "\n" == out
    assert report.exit_code() == code


@pytest.mark.parametrize("paths, args, kw", CASES)
def test_frames_hold_exactly_the_cli_json(run, paths, args, kw):
    """Each frame, row by row, is the CLI's JSON list for that profile with path, alignment and
    profile in front; nothing more, nothing less (a finding's absent key is a missing value)."""
    import pandas as pd

    doc = json.loads(_cli(run, paths, args)[1])
    report = alignment_check.check([str(p) for p in paths], **kw)
    for key, frame in (("findings", report.findings_frame()), ("segments", report.segments_frame()),
                       ("curves", report.curves_frame())):
        expected = [{"path": f["path"], "alignment": p["alignment"], "profile": p["profile"], **item}
                    for f in doc["files"] for p in f["profiles"] for item in p[key]]
        rows = [{k: v for k, v in row.items() if not (not isinstance(v, (list, dict)) and pd.isna(v))}
                for row in frame.to_dict("records")]
        assert rows == expected, key
    issues = []  # per file: its own issues, then its profiles'
    for f in doc["files"]:
        issues += [{"path": f["path"], "alignment": None, "profile": None, **i} for i in f["issues"]]
        issues += [{"path": f["path"], "alignment": p["alignment"], "profile": p["profile"], **i}
                   for p in f["profiles"] for i in p["issues"]]
    frame = report.issues_frame()
    assert frame.astype(object).where(frame.notna(), None).to_dict("records") == issues
    samples = [(f["path"], p["alignment"], s["direction"], x, v) for f in doc["files"] for p in f["profiles"]
               for s in p["simulations"] for x, v in zip(s["station_m"], s["speed_kmh"])]
    speed = report.speed_frame()
    assert list(speed[["path", "alignment", "direction", "station_m", "speed_kmh"]].itertuples(index=False, name=None)) == samples
    if samples:
        assert set(speed["vehicle"]) == {s["vehicle"]["name"] for f in doc["files"] for p in f["profiles"]
                                         for s in p["simulations"]}


def test_findings_frame_has_the_findings_optional_fields(monkeypatch):
    """uncertainty and simulated (Finding's optional fields) fill their columns where present, even
    before the JSON writer writes them; absent, the column is there with missing values."""
    report = alignment_check.check(str(SAMPLES / "huashan-scenic.xml"))
    assert report.findings_frame()["uncertainty"].isna().all()
    (fr,) = report.records.files
    (pr,) = fr.profiles
    first = pr.findings[0]._replace(uncertainty=0.4, simulated={"vehicle": "x", "direction": "forward", "min_speed_kmh": 33.7, "loss_kmh": 6.3, "agrees": False})
    from dataclasses import replace

    changed = alignment_check.Report(replace(report.records, files=(replace(fr, profiles=(
        replace(pr, findings=(first,) + pr.findings[1:]),)),)))
    frame = changed.findings_frame()
    assert frame.loc[0, "uncertainty"] == 0.4 and frame.loc[0, "simulated"]["agrees"] is False
    assert frame["uncertainty"].isna().sum() == len(frame) - 1


def test_simulate_and_derive_mirror_their_commands(run):
    code, out, _ = run("simulate", SAMPLES / "huashan-scenic.xml", "--vehicle", "jinlong-xmq6801g", "--speed", "35",
                       "--format", "json")
    assert alignment_check.simulate(str(SAMPLES / "huashan-scenic.xml"), "jinlong-xmq6801g", 35).to_json() + "\n" == out
    code, out, _ = run("derive", "--vehicle", "jinlong-xmq6801g", "--speeds", "40,30", "--format", "json")
    assert alignment_check.derive("jinlong-xmq6801g", [40, 30]) == json.loads(out)


def test_folders_and_paths(tmp_path):
    report = alignment_check.check(CORPUS / "ifc")  # a PathLike folder, walked for .ifc too
    names = [Path(f["path"]).name for f in report.to_dict()["files"]]
    assert "UT_Alignment_12d_7.ifc" in names and "UT_Align_1.IFC" in names
    assert report.to_dict()["summary"]["skipped"] == 1  # SOURCES.md


@pytest.mark.parametrize("kw, error", [
    (dict(speed=40), TypeError),
    (dict(design_speed_kmh="40"), TypeError),
    (dict(design_speed_kmh=True), TypeError),
    (dict(simulation="no"), TypeError),
    (dict(road_class=2.5), TypeError),
    (dict(road_class=5), UsageError),
    (dict(units="yards"), UsageError),
    (dict(dxf_origin=(1,)), TypeError),
    (dict(jobs=-1), UsageError),
    (dict(design_speed_kmh=45), UsageError),
])
def test_options_are_typed(kw, error):
    with pytest.raises(error):
        alignment_check.check(str(SAMPLES / "huashan-scenic.xml"), **kw)


def test_numpy_numbers_are_numbers():
    import numpy as np

    report = alignment_check.check(str(SAMPLES / "huashan-scenic.xml"), design_speed_kmh=np.float64(40), jobs=np.int64(1))
    assert report.to_dict()["files"][0]["profiles"][0]["design_speed_kmh"] == 40


def test_to_excel(tmp_path):
    from openpyxl import load_workbook

    out = tmp_path / "r.xlsx"
    alignment_check.check(str(SAMPLES / "huashan-scenic.xml")).to_excel(out)
    wb = load_workbook(out, read_only=True)
    assert {"Summary", "Findings", "Grades", "Issues"} <= set(wb.sheetnames)


def test_pandas_only_in_the_frame_methods():
    code = ("import sys, alignment_check as a; r = a.check('samples/huashan-scenic.xml'); r.to_json(); "
            "assert 'pandas' not in sys.modules; r.findings_frame(); assert 'pandas' in sys.modules; "
            "assert 'ifcopenshell' not in sys.modules")
    env = {**os.environ, "PYTHONPATH": PACKAGE_PARENT}
    subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT, env=env, timeout=120)


def test_python_dash_m_runs_the_cli():
    env = {**os.environ, "PYTHONPATH": PACKAGE_PARENT}
    done = subprocess.run([sys.executable, "-m", "alignment_check", "samples/huashan-scenic.xml", "--format", "json",
                           "-q"], cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 1  # error-level findings
    assert json.loads(done.stdout)["summary"]["errors"] == 2


def test_docs_api_examples_run(monkeypatch):
    monkeypatch.chdir(ROOT)
    result = doctest.testfile(str(ROOT / "docs" / "api.md"), module_relative=False,
                              optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.attempted >= 20 and result.failed == 0


def _copies(tmp_path, src):
    """``src`` copied into tmp_path, with a symlink and a hard link to the copy."""
    import shutil

    data = tmp_path / ("in" + Path(src).suffix)
    shutil.copy(src, data)
    (tmp_path / ("sym" + data.suffix)).symlink_to(data)
    os.link(data, tmp_path / ("hard" + data.suffix))
    return data, [data, tmp_path / ("sym" + data.suffix), tmp_path / ("hard" + data.suffix)]


def test_api_outputs_never_replace_their_inputs(tmp_path):
    """to_excel, simulate().to_excel, derive(out=) and suggest(workbook=) refuse an input (by
    name, symlink or hard link) as the CLI's --out does: the same check, the same message (#23)."""
    import shutil

    data, names = _copies(tmp_path, SAMPLES / "huashan-scenic.xml")
    before = data.read_bytes()
    report = alignment_check.check(str(data))
    sim = alignment_check.simulate(str(data), "jinlong-xmq6801g", 40)
    for target in names:
        for rep in (report, sim):
            with pytest.raises(UsageError, match="names an input file; inputs are never overwritten"):
                rep.to_excel(target)
    assert data.read_bytes() == before
    bus = tmp_path / "bus.toml"
    shutil.copy(ROOT / "vehicles" / "jinlong-xmq6801g.toml", bus)
    (tmp_path / "bus-sym.toml").symlink_to(bus)
    vehicle = bus.read_bytes()
    for target in (bus, tmp_path / "bus-sym.toml"):
        with pytest.raises(UsageError, match="names an input file"):
            alignment_check.derive(str(bus), [40], out=target)
    # a bundled vehicle by name: the file the package reads it from (in an installed package,
    # site-packages', not the checkout's); put back whatever happens, so that a refusal that
    # fails cannot leave the package's own vehicle overwritten for the tests after this one
    from alignment_check.config.files import resolve

    bundled = resolve("jinlong-xmq6801g", "vehicles")
    original = bundled.read_bytes()
    try:
        with pytest.raises(UsageError, match="names an input file"):
            alignment_check.derive("jinlong-xmq6801g", [40], out=str(bundled))
    finally:
        if bundled.read_bytes() != original:
            Path(str(bundled)).write_bytes(original)
    assert bundled.read_bytes() == original
    assert bus.read_bytes() == vehicle
    manifest = tmp_path / "m.csv"
    manifest.write_text("path,design_speed\nin.xml,40\n", encoding="utf-8")
    (tmp_path / "m.xlsx").symlink_to(manifest)
    with pytest.raises(UsageError, match="names an input file"):
        alignment_check.check(manifest=manifest).to_excel(tmp_path / "m.xlsx")
    assert manifest.read_text(encoding="utf-8").startswith("path,")


def test_suggest_workbook_is_checked_as_the_clis(tmp_path):
    kink = tmp_path / "k.csv"
    kink.write_text("station,elevation\n0,100\n500,110\n1000,100\n")
    with pytest.raises(UsageError, match="must end in .xlsx"):
        alignment_check.suggest(str(kink), "jtg", 60, workbook=tmp_path / "x.zdm")
    with pytest.raises(UsageError):
        alignment_check.suggest(str(kink), "jtg", 60, lang="fr")


_FRAMES = {"findings": "findings_frame", "segments": "segments_frame", "curves": "curves_frame",
           "horizontal": "horizontal_frame", "issues": "issues_frame", "speed": "speed_frame",
           "failed": "failed_frame"}


def _assert_documented(frame, key):
    from alignment_check.api import FLOAT_COLUMNS, FRAME_COLUMNS

    assert list(frame.columns) == list(FRAME_COLUMNS[key]), key
    assert {c: str(t) for c, t in frame.dtypes.items()} == {
        c: "float64" if c in FLOAT_COLUMNS else "object" for c in FRAME_COLUMNS[key]}, key


def test_every_frame_keeps_its_documented_columns_and_dtypes(tmp_path):
    """Whether a frame has rows or none, and whatever the findings hold: findings_frame gained
    sight_line only where a sight finding existed, FRAME_COLUMNS lacked horizontal and failed,
    an empty horizontal_frame had object radii (#23, trial 11)."""
    from alignment_check.api import FRAME_COLUMNS

    assert set(_FRAMES) == set(FRAME_COLUMNS)
    kink = tmp_path / "kink.csv"  # a 2 %/-2 % kink: sight findings (sight_line)
    kink.write_text("station,elevation\n0,100\n500,110\n1000,100\n")
    sight = alignment_check.check(str(kink), ruleset="jtg", design_speed_kmh=60)
    assert sight.findings_frame()["sight_line"].notna().any()
    plain = alignment_check.check(str(SAMPLES / "huashan-scenic.xml"))
    assert sight.horizontal_frame().empty and plain.failed_frame().empty  # empty frames too
    for report in (sight, plain):
        for key, method in _FRAMES.items():
            _assert_documented(getattr(report, method)(), key)


def test_failed_files_and_profiles_are_rows_of_failed_frame(tmp_path):
    """A file that could not be checked was in no frame: check(["nope.csv", good]) said
    failed: 1 and every frame showed only the good file (#23, trial 11)."""
    good = str(SAMPLES / "huashan-scenic.xml")
    report = alignment_check.check([str(tmp_path / "nope.csv"), good])
    assert report.summary()["failed"] == 1
    failed = report.failed_frame()
    assert failed[["path", "alignment", "profile"]].values.tolist() == [[str(tmp_path / "nope.csv"), None, None]]
    assert "No such file" in failed.loc[0, "error"]
    assert alignment_check.check(good).failed_frame().empty


def test_api_refuses_what_the_cli_refuses(run, tmp_path):
    """derive --speeds 40,40 wrote speeds_kmh = [40, 40]; check({path: 1}) iterated the dict's
    keys; check(dxf_hscale=0) was a failed file where --dxf-hscale 0 is a usage error (#23)."""
    dxf = str(SAMPLES / "huashan-profile.dxf")
    with pytest.raises(UsageError, match="give each speed once"):
        alignment_check.derive("jinlong-xmq6801g", [40, 40], out=tmp_path / "d.toml")
    assert not (tmp_path / "d.toml").exists()
    code, _, err = run("derive", "--vehicle", "jinlong-xmq6801g", "--speeds", "40,40")
    assert code == 2 and "give each speed once" in err
    with pytest.raises(TypeError, match="not dict"):
        alignment_check.check({dxf: 1})
    for kw in (dict(dxf_hscale=0), dict(dxf_vscale=1e10), dict(dxf_station0=float("nan")),
               dict(dxf_datum=3e6), dict(dxf_origin=(0, float("inf")))):
        with pytest.raises(UsageError):
            alignment_check.check(dxf, **kw)
        option, value = next(iter(kw.items()))
        text = ",".join(map(str, value)) if isinstance(value, tuple) else str(value)
        code, _, _ = run(dxf, "--" + option.replace("_", "-"), text)
        assert code == 2, kw
