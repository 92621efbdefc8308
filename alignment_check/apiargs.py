"""The API's typed argument checks: each keyword's type and choices, paths as str, the readers'
options from their keywords (:func:`reader_options`). Bad values raise ``TypeError`` (a wrong
type) or :class:`~alignment_check.errors.UsageError` (a value out of its choices), as the CLI's
argparse does for its text."""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from typing import Union

from .words import usage
from .readers.options import MAX_STATION_M, SCALE_RANGE, ReaderOptions

PathLike = Union[str, "os.PathLike[str]"]

UNITS = ("m", "ft", "usft")
DXF_MODES = ("auto", "profile", "3d")
LANGS = ("en", "zh")
DIRECTIONS = ("forward", "reverse", "both")


def typed(name: str, value, kinds: tuple, choices: tuple = ()):
    """``value`` unchanged if it is None or of one of ``kinds`` and, where given, one of
    ``choices``. ``float`` accepts any real number and ``int`` any integer (numpy's too), never
    a bool; the CLI's argparse does the same for its text."""
    if value is None:
        return None
    import numbers

    def fits(kind) -> bool:
        if kind is float:
            return isinstance(value, numbers.Real) and not isinstance(value, bool)
        if kind is int:
            return isinstance(value, numbers.Integral) and not isinstance(value, bool)
        return isinstance(value, kind)

    if not any(fits(k) for k in kinds):
        names = " or ".join("path" if k is os.PathLike else ("number" if k is float else k.__name__)
                            for k in kinds)
        raise TypeError(f"{name} must be {names}, not {type(value).__name__}")
    if choices and value not in choices:
        raise usage("usage.one-of", name, ", ".join(map(str, choices)), repr(value))
    return value


def path_list(paths) -> list[str]:
    """``paths`` as a list of str: one path or an iterable of them (str, bytes or os.PathLike;
    bytes as the file system encodes names, as ``os.fsdecode`` reads them); None: none."""
    if paths is None:
        return []
    if isinstance(paths, (str, bytes, os.PathLike)):
        return [os.fsdecode(paths)]
    if isinstance(paths, Mapping):  # its keys would be iterated silently, its values dropped
        raise TypeError(f"paths must be a path or a list of paths (str, bytes or os.PathLike), "
                        f"not {type(paths).__name__}")
    try:
        out = list(paths)
    except TypeError:
        raise TypeError(f"paths must be a path or a list of paths (str, bytes or os.PathLike), "
                        f"not {type(paths).__name__}") from None
    for p in out:
        if not isinstance(p, (str, bytes, os.PathLike)):
            raise TypeError(f"paths must be paths (str, bytes or os.PathLike), "
                            f"not {type(p).__name__}")
    return [os.fsdecode(p) for p in out]


def reader_options(*, units: str | None = None, dxf_layer: str | None = None,
                   dxf_mode: str | None = None, dxf_origin: tuple[float, float] | None = None,
                   dxf_station0: float | None = None, dxf_datum: float | None = None,
                   dxf_hscale: float | None = None,
                   dxf_vscale: float | None = None) -> ReaderOptions:
    """The readers' options from the API's keywords (the CLI's ``--units`` and ``--dxf-*``),
    each checked for its type: the one typed value the pipeline and every reader take."""
    opts = {"units": typed("units", units, (str,), UNITS),
            "dxf_layer": typed("dxf_layer", dxf_layer, (str,)),
            "dxf_mode": typed("dxf_mode", dxf_mode, (str,), DXF_MODES)}
    stations, scales = (-MAX_STATION_M, MAX_STATION_M), SCALE_RANGE
    for key, value, bounds in (("dxf_station0", dxf_station0, stations),
                               ("dxf_datum", dxf_datum, stations),
                               ("dxf_hscale", dxf_hscale, scales),
                               ("dxf_vscale", dxf_vscale, scales)):
        if value is not None:
            opts[key] = bounded(key, float(typed(key, value, (float,))), bounds)
    if dxf_origin is not None:
        try:
            x, y = (float(typed("dxf_origin", v, (float,))) for v in dxf_origin)
        except (TypeError, ValueError):
            raise TypeError(f"dxf_origin must be a pair of numbers (x, y), "
                            f"not {dxf_origin!r}") from None
        if not all(math.isfinite(c) and abs(c) <= MAX_STATION_M for c in (x, y)):
            raise usage("usage.dxf-origin", f"{MAX_STATION_M:g}", repr(dxf_origin))
        opts["dxf_origin"] = (x, y)
    return ReaderOptions.of(opts)


def bounded(name: str, value: float, bounds: tuple[float, float]) -> float:
    """``value`` where it is finite and within ``bounds`` (the CLI's for the same option), else
    the UsageError the CLI's refusal is (``--dxf-hscale 0``: a usage error, not a failed file)."""
    low, high = bounds
    if not (math.isfinite(value) and low <= value <= high):
        raise usage("usage.option-bounds", name, f"{low:g}", f"{high:g}", repr(value))
    return value

def fspath_or_none(value):
    return None if value is None else os.fspath(value)
