"""JSON output: the interface's schema_version 1 report."""

from __future__ import annotations

import json

from ..report import Report, to_dict


def render(report: Report) -> str:
    return json.dumps(to_dict(report), ensure_ascii=False)
