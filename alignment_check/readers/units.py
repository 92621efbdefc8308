"""The readers' length units and numbers: unit names to metres, a number cell parsed (an
error naming the file and the place), and how finely a table writes its columns."""

from __future__ import annotations

import math

from ..errors import InputError
from ..model import Issue, Precision, written_step
from ..words import Both, failure, issue, joined, term

# Length units to metres. Exact by definition: international foot 0.3048 m, US survey foot
# 1200/3937 m (US Metric Law of 1866), inch 0.0254 m, mile 1609.344 m.
UNIT_TO_M = {
    "millimeter": 0.001,
    "millimetre": 0.001,
    "mm": 0.001,
    "centimeter": 0.01,
    "centimetre": 0.01,
    "cm": 0.01,
    "meter": 1.0,
    "metre": 1.0,
    "m": 1.0,
    "kilometer": 1000.0,
    "kilometre": 1000.0,
    "km": 1000.0,
    "foot": 0.3048,
    "feet": 0.3048,
    "ft": 0.3048,
    "ussurveyfoot": 1200.0 / 3937.0,
    "usft": 1200.0 / 3937.0,
    "inch": 0.0254,
    "in": 0.0254,
    "mile": 1609.344,
}


def unit_factor(name: str, path: str, location: str) -> float:
    key = name.strip().replace(" ", "").replace("_", "").lower()
    if key not in UNIT_TO_M:
        raise failure(path, "file.unknown-unit", repr(name),
                      "millimeter, centimeter, meter, kilometer, foot, USSurveyFoot, inch, mile",
                      location=location)
    return UNIT_TO_M[key]


def parse_number(text: str, path: str, location: str, what: str = "") -> float:
    """A finite float from text such as ``0.``, ``\\n 12.5``; InputError naming the place (and
    ``what`` the number is, where given) otherwise."""
    s = text.strip()
    try:
        value = float(s)
    except ValueError:
        raise _not_a_number(path, "file.nan", s, location, what) from None
    if not math.isfinite(value):
        raise _not_a_number(path, "file.infinite", s, location, what)
    return value


def _not_a_number(path: str, key: str, s: str, location: str, what: str) -> InputError:
    """The error for text ``s`` that is no (finite) number, naming what it is where given."""
    named = joined((term(what), repr(s[:40])), " ", " ") if what else repr(s[:40])
    return failure(path, key, named, location=location)


def column_precision(rows, cols: dict, factor: float) -> Precision:
    """How finely a table writes stations, elevations, curve lengths and radii [m]: the finest
    last decimal (``model.written_step``) of each of those columns, in metres (``factor``)."""
    out = []
    for key in ("station", "elevation", "length", "radius"):
        i = cols.get(key)
        step = None if i is None else finest_step(r[i] for r in rows if i < len(r))
        out.append(None if step is None else step * factor)
    return Precision(*out)


def finest_step(texts) -> float | None:
    """The least ``model.written_step`` of the texts that are not blank (None where all are),
    without a call a cell: a number written without an exponent steps 10^-decimals, and the
    least of those is the one of the most decimals (``10.0 ** -d`` falls as d rises); a number
    with one takes ``written_step`` (tested against the least of ``written_step``)."""
    most = -1  # the most decimals of a number written without an exponent
    least = math.inf  # the least step of one written with an exponent
    for text in texts:
        t = text.strip()
        if not t:
            continue
        if "e" in t or "E" in t:
            step = written_step(t)
            if step < least:
                least = step
            continue
        dot = t.rfind(".")
        decimals = len(t) - dot - 1 if dot >= 0 else 0
        if decimals > most:
            most = decimals
    if most < 0:
        return None if least == math.inf else least
    plain = 10.0 ** -most
    return least if least < plain else plain


def units_not_applied(units: str | None, factor_m: float, stated: str | Both,
                      location: str = "") -> list[Issue]:
    """``--units`` on a file that states its own length unit (``factor_m`` metres, as
    ``stated``): a warning where they differ (the file's unit is used), else nothing."""
    if not units or UNIT_TO_M.get(units) == factor_m:
        return []
    return [issue("UNITS-OPTION-IGNORED", "units-option-ignored", units, stated, location=location,
                  severity="warning")]
