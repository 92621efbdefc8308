"""JSON output: the interface's schema_version 1 report."""

from __future__ import annotations

import math

import orjson

from ..report import Report, Samples, header_dict, to_dict


def _samples(obj):
    if isinstance(obj, Samples):
        values = obj.values
        if not all(map(math.isfinite, values)):  # never from the simulator: null, as orjson writes
            return [round(x, obj.decimals) if math.isfinite(x) else None for x in values]
        return orjson.Fragment("[" + ",".join([f"%.{obj.decimals}f"] * len(values)) % tuple(values) + "]")
    raise TypeError(f"not JSON-serialisable: {type(obj).__name__}")


def encode(obj) -> str:
    """Compact UTF-8 JSON (orjson: dicts, lists, str, int, float, None; a non-finite float is null)."""
    return orjson.dumps(obj, default=_samples).decode("utf-8")


def render(report: Report) -> str:
    """The schema_version 1 report; file entries the batch workers encoded are spliced in."""
    if report.file_json is None:
        return encode(to_dict(report))
    head = encode(header_dict(report))
    summary = encode({**report.summary(), "skipped": report.skipped})
    return f'{head[:-1]},"files":[{",".join(report.file_json)}],"summary":{summary}}}'

