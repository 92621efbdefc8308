"""Station notation: parse ``K12+345.678`` / ``12+345.678`` / plain numbers, format K notation."""

from __future__ import annotations

import math
import re
from functools import lru_cache

from .model import StationEquation

_PLUS = re.compile(r"^\s*([A-Za-z]{0,3})\s*(-?\d+)\s*\+\s*(\d+(?:\.\d*)?)\s*$")


def parse_station(text: str, plus_unit: float = 1000.0) -> float:
    """Parse a station string into a number in the file's length unit.

    ``K12+345.678`` is kilometre notation (12 345.678) whatever ``plus_unit`` says; without the
    ``K`` the part before ``+`` counts ``plus_unit``: 1000 by default (``12+345.678`` is
    12 345.678), 100 for US 100-ft stations (``1131+00`` is 113 100: the CSV reader passes it
    for a table in feet, the DXF reader for labels in feet). The part after ``+`` must be below
    that unit. A plain number is returned as it is. Raises ``ValueError`` for anything else.
    """
    if "+" not in text and "＋" not in text:  # a plain number (no exception raised for K notation)
        try:
            value = float(text)
        except ValueError:
            pass
        else:
            if not math.isfinite(value):
                raise ValueError(f"station {text!r} is not a finite number")
            return value
    s = text.strip().replace("\u3000", "").replace("＋", "+")
    m = _PLUS.match(s)
    if m:
        prefix, major, minor = m.groups()
        unit = 1000.0 if prefix.upper().startswith("K") else plus_unit
        if float(minor) >= unit:
            raise ValueError(f"station {text!r}: the part after '+' must be below {unit:g}")
        sign = -1.0 if major.startswith("-") else 1.0
        return sign * (abs(int(major)) * unit + float(minor))
    value = float(s)
    if not math.isfinite(value):
        raise ValueError(f"station {text!r} is not a finite number")
    return value


def display_station_m(station_m: float, equations: tuple[StationEquation, ...] = ()) -> float:
    """The station a drawing shows for an internal station, applying station equations."""
    if not equations:
        return station_m
    shown = station_m
    for eq in sorted(equations, key=lambda e: e.internal_m):
        if station_m >= eq.internal_m:
            shown = eq.ahead_m + (station_m - eq.internal_m)
    return shown


@lru_cache(maxsize=4096)
def shown_k(station_m: float, equations: tuple[StationEquation, ...] = ()) -> str:
    """An internal station as the drawings show it: station equations applied, K notation.

    Cached: the rules' messages, the JSON and the workbook rows show the same stations of a
    profile (segment ends, curve ends, findings) over and over."""
    return format_k(display_station_m(station_m, equations) if equations else station_m)


def format_k(station_m: float, decimals: int = 3) -> str:
    """``K0+600.000`` for 600 m; negative stations as ``-K0+001.545``."""
    # One correctly rounded formatting, then split at the thousands (999.9996 -> "1000.000"
    # -> K1+000.000): no separate round, floor division and second formatting.
    text = "%.*f" % (decimals, abs(station_m))  # abs: -0.0 prints "-0.000"
    width = 4 + decimals if decimals else 3  # metres within the km: "345.678"
    if len(text) > width:
        km, m = text[:-width], text[-width:]
    else:
        km, m = "0", text.rjust(width, "0")
    return ("-K" if station_m < 0 else "K") + km + "+" + m
