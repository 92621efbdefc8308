"""The batch's render protocol (``alignment_check.render``, issue #14): a renderer the caller
gives runs in the worker that checked each file, and the parent assembles the results in the
files' order; the batch imports no writer (``tests/test_architecture.py``)."""

import os
from dataclasses import dataclass, replace

from conftest import SAMPLES

from alignment_check import api, ruleset
from alignment_check.batch import run_batch
from alignment_check.pipeline import Options

FILES = [str(SAMPLES / n) for n in ("huashan-scenic.xml", "scenic-pvi-gbk.csv", "scenic.zdm")]


@dataclass(frozen=True)
class Recorder:
    """Renders what it was called with, where; its assemble keeps what it got as the notes."""

    findings_rendered: bool = False

    def render_file(self, report, index, rs):
        return (os.getpid(), index, report.path, rs.name)

    def assemble(self, report, rendered):
        return replace(report, notes=tuple(rendered))


def test_rendered_in_the_workers_assembled_in_order():
    refused = str(SAMPLES / "refused.xml")
    files = FILES[:2] + [refused] + FILES[2:]
    rep = run_batch(files, ruleset.load("scenic"), Options(), jobs=2, renderers=[Recorder()],
                    refused={refused: "not to be opened"})
    parts = rep.notes
    assert [p and p[1:] for p in parts] == [(0, FILES[0], "scenic"), (1, FILES[1], "scenic"), None,
                                            (3, FILES[2], "scenic")]  # the refused file: never in a worker
    assert all(p[0] != os.getpid() for p in parts if p)
    assert [f.status for f in rep.files] == ["ok", "ok", "failed", "ok"]


def test_findings_stay_unless_a_renderer_has_them():
    rs = ruleset.load("scenic")
    kept = run_batch(FILES, rs, Options(), jobs=2, renderers=[Recorder(False)])
    gone = run_batch(FILES, rs, Options(), jobs=2, renderers=[Recorder(False), Recorder(True)])
    assert sum(len(p.findings) for _, p in kept.profiles) > 0
    assert sum(len(p.findings) for _, p in gone.profiles) == 0
    # the counts stay: the summary is the same either way
    assert kept.summary() == gone.summary() and kept.summary()["errors"] + kept.summary()["warnings"] > 0


def test_api_run_json_the_same_in_parallel_as_serial():
    from alignment_check.writers import json as json_writer

    plan = api.prepare(FILES)
    serial = api.run(plan, jobs=1, encode_json=True)
    parallel = api.run(plan, jobs=2, encode_json=True, render_sheets=True, detail_sheets=1)
    assert serial.file_json is None  # a serial run renders nothing ahead
    assert parallel.file_json is not None and parallel.file_sheets is not None
    assert "detail" in parallel.file_sheets[0] and "detail" not in parallel.file_sheets[1]
    assert json_writer.render(parallel) == json_writer.render(serial)


def test_the_parents_collector_is_left_as_it_was():
    """The batch freezes the parent's objects only for each worker's fork (the worker's
    collections then pass over them): a caller's process has no frozen objects after it, and
    one that froze its own keeps them frozen (its count unchanged)."""
    import gc

    rs = ruleset.load("scenic")
    before = gc.get_freeze_count()  # 0 unless a test before this one froze objects
    run_batch(FILES, rs, Options(), jobs=2, renderers=[Recorder()])
    assert gc.get_freeze_count() == before
    gc.freeze()
    try:
        frozen = gc.get_freeze_count()
        run_batch(FILES, rs, Options(), jobs=2, renderers=[Recorder()])
        assert gc.get_freeze_count() == frozen
    finally:
        gc.unfreeze()
