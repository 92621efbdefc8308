"""Manifests: a CSV or .xlsx table of submissions (path, design speed, ruleset, alignment), each
row a check of its own; paths and ruleset files resolved against the manifest's folder and kept
inside it (symlinks resolved); the table read bounded (its bytes, an .xlsx's inflated parts)."""

from __future__ import annotations

import csv
import io
import math
import os
from typing import TYPE_CHECKING

from .frozen import dataclass, replace

from .errors import InputError
from .words import Both, both, detail_both, usage, worded
from . import ruleset as ruleset_mod

if TYPE_CHECKING:  # the annotation only
    from .report import FileReport


@dataclass(frozen=True)
class ManifestRow:
    path: str
    design_speed_kmh: float | None
    ruleset: str | None
    alignment: str | None
    #: what is wrong with the row (it becomes a failed row; the other rows are checked)
    error: str | None = None
    line: int = 0
    manifest: str = ""  # the manifest's own path, for messages
    #: the error in both languages (``words.Both``), None where the row has none
    error_both: Both | None = None
    #: the ruleset cell as the manifest writes it (a failed row's label names it)
    ruleset_written: str = ""


_MANIFEST_COLUMNS = {"path": "path", "file": "path", "文件": "path", "路径": "path",
                     "design speed": "speed", "design_speed": "speed", "speed": "speed", "design_speed_kmh": "speed",
                     "设计速度": "speed", "ruleset": "ruleset", "规则集": "ruleset",
                     "alignment": "alignment", "路线": "alignment"}

# A manifest is a list of files: kilobytes. Beyond these it is refused before it is read (an
# .xlsx by the sizes its parts inflate to, as the zip directory states them: zipfile never
# inflates a member past its stated size).
MAX_MANIFEST_BYTES = 16 * 2**20
MAX_MANIFEST_INFLATED_BYTES = 64 * 2**20


def inside(path: str, folder: str) -> bool:
    """True when ``path``, every symlink resolved, is inside ``folder`` (itself resolved)."""
    real, base = os.path.realpath(path), os.path.realpath(folder)
    return real == base or real.startswith(base.rstrip(os.sep) + os.sep)


def _manifest_cells(path: str) -> list[list[str]]:
    from .readers.textfile import read_bounded

    try:
        data = read_bounded(path, MAX_MANIFEST_BYTES, "manifest")
    except InputError as exc:
        raise usage("usage.manifest", path, detail_both(exc.location, exc.reason, exc.words)) from None
    if path.lower().endswith(".xlsx"):
        return _xlsx_cells(path, data)
    try:
        text = data.decode("utf-8-sig")
        return list(csv.reader(io.StringIO(text, newline=""), delimiter=_delimiter(text)))
    except (UnicodeDecodeError, csv.Error) as exc:
        raise usage("usage.manifest-cannot-read", path, str(exc)) from None


def _delimiter(text: str) -> str:
    """The manifest's delimiter, sniffed as a PVI table's is (``readers.csvrows.delimiter``: a
    comma, semicolon or tab on every line but a few); a comma where none is (one column)."""
    from .readers.csvrows import delimiter, first_lines

    return delimiter(first_lines(text))[0] or ","


def _xlsx_cells(path: str, data: bytes) -> list[list[str]]:
    _check_inflated_size(path, data)
    from openpyxl import load_workbook  # type: ignore[import-untyped]
    try:
        ws = load_workbook(io.BytesIO(data), read_only=True, data_only=True).active
        return [["" if c is None else str(c) for c in r] for r in ws.iter_rows(values_only=True)]
    except Exception as exc:
        raise usage("usage.manifest-workbook", path, type(exc).__name__) from None


def _check_inflated_size(path: str, data: bytes) -> None:
    """Refuse a workbook that is no zip, or whose parts inflate (as its zip directory states
    them) past ``MAX_MANIFEST_INFLATED_BYTES``."""
    import zipfile

    try:
        with zipfile.ZipFile(io.BytesIO(data)) as z:
            inflated = sum(i.file_size for i in z.infolist())
    except (zipfile.BadZipFile, OSError, ValueError) as exc:
        why = both("arg.not-zip") if isinstance(exc, zipfile.BadZipFile) and str(exc) == "File is not a zip file" \
            else str(exc)
        raise usage("usage.manifest-not-workbook", path, why) from None
    if inflated > MAX_MANIFEST_INFLATED_BYTES:
        raise usage("usage.manifest-inflates", path, f"{inflated / 2**20:.0f}", MAX_MANIFEST_INFLATED_BYTES // 2**20)


def read_manifest(path: str) -> list[ManifestRow]:
    """A CSV (or XLSX) manifest: path, design speed, ruleset, alignment; paths relative to it.

    Every row is a check of its own (a file listed twice is checked twice, each time with its
    row's settings). A row that is wrong — a path or ruleset file outside the manifest's folder
    once symlinks are resolved, a speed that is no number — is a failed row naming its line;
    the other rows are checked. Only an unreadable manifest or one without a path column is a
    usage error, as is a header naming a column that is no field (or one field twice)."""
    base = os.path.dirname(os.path.abspath(path))
    rows = _manifest_cells(path)
    if not rows:
        raise usage("usage.manifest-empty", path)
    cols = _columns(path, rows[0])
    out = []
    for n, r in enumerate(rows[1:], start=2):
        p = _cell(r, cols, "path")
        if p:
            out.append(_manifest_row(path, base, n, p, _cell(r, cols, "speed"), _cell(r, cols, "ruleset"),
                                     _cell(r, cols, "alignment")))
    return out


def _columns(path: str, header: list[str]) -> dict[str, int]:
    """The column of each field the header names (``_MANIFEST_COLUMNS``); a path column is
    required, and a header cell naming no field (a misspelling: ``rulset``) or a field named
    twice is a usage error naming it (and the columns allowed), as a ruleset's unknown key is."""
    cols: dict[str, int] = {}
    for i, h in enumerate(header):
        name = h.strip().lower()
        if not name:  # an empty header cell (a spreadsheet's trailing column): nothing to read
            continue
        key = _MANIFEST_COLUMNS.get(name)
        if key is None:  # a misspelt column would be ignored: the rows checked with the wrong settings
            raise usage("usage.manifest-unknown-column", path, repr(h.strip()[:40]), ", ".join(_MANIFEST_COLUMNS))
        if key in cols:
            raise usage("usage.manifest-column-twice", path, repr(h.strip()[:40]), repr(header[cols[key]].strip()[:40]))
        cols[key] = i
    if "path" not in cols:
        raise usage("usage.manifest-no-path", path, str(header[:20]))
    return cols


def _cell(row: list[str], cols: dict[str, int], field: str) -> str:
    """A row's value of ``field``, stripped; empty where the manifest has no such column or the
    row is short."""
    i = cols.get(field)
    return row[i].strip() if i is not None and i < len(row) else ""


def _manifest_row(manifest: str, base: str, n: int, p: str, speed: str, ruleset: str, alignment: str) -> ManifestRow:
    full = os.path.join(base, p)
    speed_v, speed_error = _row_speed(speed)
    rs, rs_error = _row_ruleset(base, ruleset)
    error = None
    if _leaves(full, base):
        error = both("manifest.path-leaves", repr(p))
    error = error or speed_error or rs_error
    if error:
        error = both("manifest.row", manifest, n, error)
    return ManifestRow(full, speed_v, rs, alignment or None, error.en if error else None, n, manifest, error,
                       ruleset)


def _leaves(path: str, base: str) -> bool:
    """Whether a manifest's entry leaves its folder: entries must stay inside (no ../, no
    absolute path, no symlink out; a NUL byte names no file)."""
    return "\0" in path or not inside(path, base)


def _row_speed(speed: str) -> tuple[float | None, Both | None]:
    if not speed:
        return None, None
    try:
        value = float(speed)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and value > 0):
        return None, both("manifest.speed", repr(speed[:40]))
    return value, None


def _row_ruleset(base: str, ruleset: str) -> tuple[str | None, Both | None]:
    """A bundled name (scenic, jtg; in any case: JTG) as it is; anything else a ruleset file
    relative to the manifest (not the working folder), which must stay inside its folder like
    the paths; a name that is neither is the row's error, named as the row writes it."""
    if not ruleset:
        return None, None
    rs = os.path.join(base, ruleset)
    if os.path.exists(rs) or ruleset.lower().endswith(".toml"):
        return rs, both("manifest.ruleset-leaves", repr(ruleset)) if _leaves(rs, base) else None
    names = ruleset_mod.bundled("rulesets")
    if ruleset.lower() in names:
        return ruleset.lower(), None
    return None, both("manifest.ruleset-unknown", repr(ruleset[:80]), ", ".join(names))


def row_report(fr: FileReport, row: ManifestRow | None, named: bool = False) -> FileReport:
    """A manifest row's report: its line and speed on it (the text tells rows of one file
    apart by them), and its failure — the file's, or a profile's — naming the manifest's line
    (``named``: it names it already, an error of the row itself)."""
    if row is None:
        return fr
    fr = replace(fr, manifest_line=row.line, manifest_speed_kmh=row.design_speed_kmh,
                 manifest_ruleset=row.ruleset_written or None)
    if named:
        return fr
    if fr.status == "failed":
        error, words = _at_row(row, fr.error or "", fr.error_words)
        fr = replace(fr, error=error, error_words=words)
    if any(p.error for p in fr.profiles):
        fr = replace(fr, profiles=tuple(replace(p, error=error, error_words=words) if p.error else p
                                        for p in fr.profiles
                                        for error, words in [_at_row(row, p.error or "", p.error_words)]))
    return fr


def _at_row(row: ManifestRow, error: str, words: tuple) -> tuple[str, tuple]:
    """An error with the manifest's line before it, in both languages."""
    said = both("manifest.row", row.manifest, row.line, Both(error, worded(error, words, "zh")))
    return said.en, ("file.as-given", said)
