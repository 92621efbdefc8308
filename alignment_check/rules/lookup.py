"""Limit look-ups shared by the rules: a speed's column, and a grade's slope-length row.

The look-up principle (the same for LSL and LSL-SUM, under either ``between_rows`` policy):
**a steeper grade never gets a longer allowed length**, at any speed.

- A grade on a row (within the ruleset's tolerance of its grade) takes that row.
- Otherwise a grade up to the speed's ``free_grade_percent`` has no length limit (JTG's "–"
  above a column's first number; the paper's grades that never cost the IVL).
- Above it and gentler than the first row: the first row (under both policies: there is no
  gentler limited row to interpolate from).
- Between two rows: ``next-steeper`` takes the steeper row; ``linear`` interpolates.
- Steeper than the last row (the maximum grade may lie beyond the table, e.g. scenic
  60 km/h: rows to 7 %, MLS 7.8 %): ``beyond_last_row = "extrapolate"`` continues the line
  through the last two rows (never longer than the last row, never below 0 m: no length of
  such a grade is allowed, LSL reports it on its own and LSL-SUM adds no share for it);
  ``"last-row"`` keeps the last row's length.

Rows must get no longer as the grade gets steeper; ``ruleset.py`` refuses a table that does.
"""

from __future__ import annotations

from bisect import bisect_right
from ..frozen import NamedTuple

from .phrases import Phrase

BETWEEN_ROWS = ("next-steeper", "linear")
BEYOND_LAST_ROW = ("extrapolate", "last-row")


def speed_value(table: dict, speed_kmh: float):
    """A speed table's value for a tabulated speed [km/h]."""
    return table[str(int(round(speed_kmh)))]


class Grid(NamedTuple):
    """A speed's rows, sorted: grades [%], their limits [m], and the steepest free grade [%]."""

    grades: tuple[float, ...]
    limits: tuple[float, ...]
    free_percent: float


def grid(rows: dict, free_percent: float) -> Grid:
    """A speed's rows as a :class:`Grid` (sorted once per rule run, not per segment)."""
    pairs = sorted((float(g), float(v)) for g, v in rows.items())
    return Grid(tuple(g for g, _ in pairs), tuple(v for _, v in pairs), float(free_percent))


#: A phrase built as a plain tuple (every field given, in order): a named tuple's own ``__new__`` is
#: a Python function, and a batch looks up tens of thousands of slope lengths.
_new = tuple.__new__


def slope_limit(rows: Grid, grade_percent: float, policy: str, beyond: str,
                tolerance: float) -> tuple[float | None, Phrase]:
    """The slope-length limit [m] for a grade [%] (its magnitude is used) at one speed.

    Returns ``(limit_m, how)``, ``how`` the row or rule that gave it in words, or
    ``(None, how)`` (``how`` a :class:`~.phrases.Phrase`) where the grade has no length limit. ``tolerance`` is the ruleset's
    fraction: a grade within it of a row's grade is on that row.
    """
    grades, limits, free = rows
    g = abs(grade_percent)
    j = bisect_right(grades, g)  # grades[j - 1] <= g < grades[j]
    for i in (j - 1, j):
        if 0 <= i < len(grades) and abs(g - grades[i]) <= tolerance * grades[i]:
            return limits[i], _new(Phrase, ("row", (grades[i],)))
    if g <= free * (1 + tolerance):
        return None, _new(Phrase, ("free", (free,)))
    if j == 0:
        return limits[0], _new(Phrase, ("first_row", (free, grades[0])))
    if j == len(grades):
        return _beyond(rows, g, beyond)
    g0, g1, v0, v1 = grades[j - 1], grades[j], limits[j - 1], limits[j]
    if policy == "linear":
        return v0 + (v1 - v0) * (g - g0) / (g1 - g0), _new(Phrase, ("linear", (g0, g1)))
    return v1, _new(Phrase, ("next_steeper", (g1,)))


def _beyond(rows: Grid, g: float, beyond: str) -> tuple[float, Phrase]:
    grades, limits, _ = rows
    if beyond == "last-row" or len(grades) < 2:
        return limits[-1], _new(Phrase, ("last_row", (grades[-1],)))
    g0, g1, v0, v1 = grades[-2], grades[-1], limits[-2], limits[-1]
    # Rounded to the millimetre: a grade computed from feet or from elevations a hair off the
    # row gets the same length (the rows themselves are whole metres).
    extrapolated = round(v1 + (v1 - v0) * (g - g1) / (g1 - g0), 3)
    return max(0.0, min(v1, extrapolated)), _new(Phrase, ("extrapolated", (g0, g1)))
