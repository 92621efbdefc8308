"""Many files through the one pipeline: folders, manifests, parallel processes, stable order."""

from __future__ import annotations

import csv
import os
import time
from dataclasses import dataclass, replace

from .errors import UsageError
from .pipeline import Options, check_file
from .report import FileReport, Report
from .ruleset import Ruleset
from . import ruleset as ruleset_mod


@dataclass(frozen=True)
class ManifestRow:
    path: str
    design_speed_kmh: float | None
    ruleset: str | None
    alignment: str | None


_MANIFEST_COLUMNS = {"path": "path", "file": "path", "文件": "path", "路径": "path",
                     "design speed": "speed", "design_speed": "speed", "speed": "speed", "design_speed_kmh": "speed",
                     "设计速度": "speed", "ruleset": "ruleset", "规则集": "ruleset",
                     "alignment": "alignment", "路线": "alignment"}


def read_manifest(path: str) -> list[ManifestRow]:
    """A CSV (or XLSX) manifest: path, design speed, ruleset, alignment; paths relative to it."""
    base = os.path.dirname(os.path.abspath(path))
    if path.lower().endswith(".xlsx"):
        from openpyxl import load_workbook
        try:
            ws = load_workbook(path, read_only=True, data_only=True).active
            rows = [["" if c is None else str(c) for c in r] for r in ws.iter_rows(values_only=True)]
        except Exception as exc:
            raise UsageError(f"--manifest {path}: cannot read the workbook ({type(exc).__name__})") from None
    else:
        try:
            with open(path, newline="", encoding="utf-8-sig") as fh:
                rows = list(csv.reader(fh))
        except (OSError, UnicodeDecodeError) as exc:
            raise UsageError(f"--manifest {path}: cannot read ({exc})") from None
    if not rows:
        raise UsageError(f"--manifest {path}: empty")
    cols = {}
    for i, h in enumerate(rows[0]):
        key = _MANIFEST_COLUMNS.get(h.strip().lower())
        if key:
            cols[key] = i
    if "path" not in cols:
        raise UsageError(f"--manifest {path}: no 'path' column in the header {rows[0]}")
    out = []
    for n, r in enumerate(rows[1:], start=2):
        def cell(k):
            i = cols.get(k)
            return r[i].strip() if i is not None and i < len(r) else ""
        p = cell("path")
        if not p:
            continue
        if os.path.isabs(p) or os.path.normpath(p).startswith(".."):
            # Manifest entries must stay inside the manifest's folder (no path tricks).
            resolved = os.path.abspath(os.path.join(base, p))
            if not resolved.startswith(base + os.sep):
                raise UsageError(f"--manifest {path}: line {n}: path {p!r} leaves the manifest's folder")
        speed = cell("speed")
        try:
            speed_v = float(speed) if speed else None
        except ValueError:
            raise UsageError(f"--manifest {path}: line {n}: design speed {speed!r} is not a number") from None
        out.append(ManifestRow(os.path.join(base, p), speed_v, cell("ruleset") or None, cell("alignment") or None))
    return out


_CONFIGS: dict = {}  # in a worker: configuration key -> (ruleset, options), sent once
_RENDER: list = [False, False, 0, "en"]  # in a worker: encode JSON, render workbook rows, files kept whole, lang


def _init_worker(configs: dict, render: tuple[bool, bool, int, str]) -> None:
    _CONFIGS.update(configs)
    _RENDER[:] = render


def _run_chunk(chunk: list[tuple[int, str, int]]) -> list[tuple[int, FileReport, bytes | None, dict | None]]:
    """Check a chunk of files in a worker; each file's config is looked up, not re-sent.

    The worker also renders what the parent will write, in parallel instead of all at the end:
    each file's JSON entry, its workbook rows (Findings, Issues; the speed sheets of the files
    kept whole). Only the first ``keep_whole``
    files come back with their geometry and speed traces (the workbook's detail sheets need
    them; the JSON has them already): the rest are light, which is most of the pickling saved.
    """
    from .writers.json import file_entry

    encode_json, render_sheets, keep_whole, lang = _RENDER
    if render_sheets:  # the workbook writer only where a workbook is written
        from .writers.excel import file_rows
    out = []
    for i, path, key in chunk:
        rs, opts = _CONFIGS[key]
        fr = check_file(path, rs, opts)
        text = file_entry(fr) if encode_json else None
        rows = file_rows(fr, lang, rs if i < keep_whole else None) if render_sheets else None
        if i >= keep_whole:
            # The findings only where the parent still renders them (text output).
            fr = replace(fr, profiles=tuple(p.light(findings=not encode_json) for p in fr.profiles))
        out.append((i, fr, text, rows))
    return out


def run_batch(files: list[str], ruleset: Ruleset, options: Options, jobs: int = 0, skipped: int = 0,
              manifest: list[ManifestRow] | None = None, progress=None, encode_json: bool = False,
              render_sheets: bool = False, detail_sheets: int = 0, meanwhile=None, lang: str = "en") -> Report:
    """Check every file. Parallel workers also encode the files' JSON entries (``encode_json``)
    and render their workbook rows (``render_sheets``; the detail files' speed sheets too, in
    ``lang``). The geometry and speed traces come back
    only for the profiles the workbook details (``detail_sheets``; none for JSON or text).
    ``meanwhile``: called in the parent once the workers are running (it is idle until their
    results come), e.g. to load the workbook writer."""
    per_file: list[tuple[str, Ruleset, Options]] = []
    by_path = {m.path: m for m in (manifest or [])}
    cache: dict[str, Ruleset] = {}
    for f in files:
        m = by_path.get(f)
        rs, opts = ruleset, options
        if m is not None:
            if m.ruleset:
                rs = cache.get(m.ruleset) or ruleset_mod.load(m.ruleset)
                cache[m.ruleset] = rs
            if m.design_speed_kmh is not None:
                if not rs.has_speed(m.design_speed_kmh):
                    raise UsageError(f"manifest: {f}: design speed {m.design_speed_kmh:g} km/h is not in ruleset "
                                     f"{rs.name!r} ({', '.join(map(str, rs.speeds_kmh))} km/h)")
                opts = replace(opts, design_speed_kmh=m.design_speed_kmh)
            if m.alignment:
                opts = replace(opts, alignment=m.alignment)
        per_file.append((f, rs, opts))
    jobs = jobs or os.cpu_count() or 1
    results: list[FileReport | None] = [None] * len(per_file)
    texts: list[bytes | None] = [None] * len(per_file)
    sheets: list[dict | None] = [None] * len(per_file)
    started = time.monotonic()
    failed = 0
    last = 0.0
    parallel = not (jobs <= 1 or len(per_file) <= 1)
    if not parallel:
        if meanwhile:
            meanwhile()
        for i, (f, rs, opts) in enumerate(per_file):
            results[i] = check_file(f, rs, opts)
            failed += results[i].status == "failed"
            if progress and len(per_file) > 1 and (time.monotonic() - last > 2 or i == len(per_file) - 1):
                progress(i + 1, len(per_file), failed, started)
                last = time.monotonic()
    else:
        from concurrent.futures import ProcessPoolExecutor, as_completed

        # The rulesets and options go to each worker once; tasks carry a key. Files go in
        # chunks: one inter-process round trip per chunk, not per file.
        keys: dict[tuple[int, int], int] = {}
        configs: dict[int, tuple] = {}
        tasks = []
        for i, (f, rs, opts) in enumerate(per_file):
            k = keys.setdefault((id(rs), id(opts)), len(keys))
            configs[k] = (rs, opts)
            tasks.append((i, f, k))
        workers = min(jobs, len(per_file))
        # Chunks of up to 16 files, shrinking towards the end (a quarter of what is left per
        # worker) so that the workers finish together instead of one waiting on the other's
        # last big chunk.
        chunks, k = [], 0
        while k < len(tasks):
            size = max(1, min(16, (len(tasks) - k) // (workers * 4)))
            chunks.append(tasks[k:k + size])
            k += size
        done = 0
        with ProcessPoolExecutor(max_workers=workers, initializer=_init_worker,
                                 initargs=(configs, (encode_json, render_sheets, detail_sheets, lang))) as pool:
            futures = {pool.submit(_run_chunk, c): c for c in chunks}
            try:
                if meanwhile:  # after the submits: the workers are forked and busy
                    meanwhile()
                for fut in as_completed(futures):
                    chunk = futures[fut]
                    try:
                        pairs = fut.result()
                    except Exception as exc:  # a crashed worker: its files fail, the batch goes on
                        pairs = [(i, FileReport(f, "failed", f"internal error ({type(exc).__name__}: {exc})"),
                                  None, None) for i, f, _ in chunk]
                    for i, fr, text, rows in pairs:
                        results[i] = fr
                        texts[i] = text
                        sheets[i] = rows
                        failed += fr.status == "failed"
                    done += len(chunk)
                    if progress and (time.monotonic() - last > 2 or done == len(per_file)):
                        progress(done, len(per_file), failed, started)
                        last = time.monotonic()
            except KeyboardInterrupt:
                for fut in futures:
                    fut.cancel()
                pool.shutdown(wait=False, cancel_futures=True)
                raise
    if parallel and detail_sheets:
        # The workers kept whole the first files; a detail profile further on (where files
        # before it failed or had no profile) is checked again here for its geometry and traces.
        report = Report(ruleset, tuple(results), skipped)
        owner = [i for i, fr in enumerate(results) for _ in fr.profiles]
        for k in report.detail_profiles(detail_sheets):
            i = owner[k]
            if any(p.geometry is None and p.error is None for p in results[i].profiles):
                results[i] = check_file(*per_file[i])
    file_json = file_sheets = None
    if parallel and encode_json:
        from .writers.json import file_entry

        file_json = tuple(t if t is not None else file_entry(fr) for t, fr in zip(texts, results))
    if parallel and render_sheets:
        from .writers.excel import file_rows

        file_sheets = tuple(r if r is not None else file_rows(fr, lang) for r, fr in zip(sheets, results))
    return Report(ruleset, tuple(results), skipped, file_json=file_json, file_sheets=file_sheets)
