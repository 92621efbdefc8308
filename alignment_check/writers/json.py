"""JSON output: the interface's schema_version 1 report."""

from __future__ import annotations

import json

from ..report import Report, header_dict, to_dict


def encode(obj) -> str:
    return json.dumps(obj, ensure_ascii=False)


def render(report: Report) -> str:
    """The schema_version 1 report; file entries the batch workers encoded are spliced in."""
    if report.file_json is None:
        return encode(to_dict(report))
    head = encode(header_dict(report))
    summary = encode({**report.summary(), "skipped": report.skipped})
    return f'{head[:-1]}, "files": [{", ".join(report.file_json)}], "summary": {summary}}}'

