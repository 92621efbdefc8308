"""Table look-ups shared by the rules: speed columns and grade rows with the between-rows policy."""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from typing import NamedTuple


def speed_value(table: dict, speed_kmh: float):
    return table[str(int(round(speed_kmh)))]


class Grid(NamedTuple):
    """A speed's rows, sorted: grades [%] and their limits [m]."""

    grades: tuple[float, ...]
    limits: tuple[float, ...]


def grid(rows: dict) -> Grid:
    """A speed's rows as a :class:`Grid` (sorted once per rule run, not per segment)."""
    pairs = sorted((float(g), float(v)) for g, v in rows.items())
    return Grid(tuple(g for g, _ in pairs), tuple(v for _, v in pairs))


def grade_limit(rows, grade_percent: float, policy: str, resolution_percent: float, explain: bool = True):
    """The slope-length limit [m] for a grade magnitude [%] in one speed's rows.

    Returns ``(limit_m, row_text)`` or ``(None, reason)`` when the grade has no limit.
    Below the first row there is no limit (JTG's "–" above a column; the paper: those grades
    never cost the IVL). Between rows: ``next-steeper`` takes the steeper row (conservative);
    ``linear`` interpolates between the two rows. Steeper than the last row (possible where
    the maximum grade lies beyond the table, e.g. scenic 60 km/h: rows to 7 %, MLS 7.8 %): the
    last row applies and the message says so. ``explain=False`` leaves the reason ``""``
    (a rule words only the places that fail).
    """
    grades, limits = grid(rows) if isinstance(rows, dict) else rows
    g = abs(grade_percent)
    res = resolution_percent
    if g < grades[0] - res:
        return None, f"below the first tabulated grade {grades[0]:g} %" if explain else ""
    # A row within the resolution: the first such, in ascending order.
    i = bisect_left(grades, g - res)
    for j in (i - 1, i):
        if 0 <= j < len(grades) and abs(g - grades[j]) <= res:
            return limits[j], f"{grades[j]:g} % row" if explain else ""
    if g > grades[-1]:
        return limits[-1], f"steeper than the last tabulated row; the {grades[-1]:g} % row applies" if explain else ""
    j = bisect_right(grades, g)  # grades[j - 1] < g < grades[j]
    g0, g1, v0, v1 = grades[j - 1], grades[j], limits[j - 1], limits[j]
    if policy == "linear":
        lim = v0 + (v1 - v0) * (g - g0) / (g1 - g0)
        return lim, f"linear between the {g0:g} % and {g1:g} % rows" if explain else ""
    return v1, f"next-steeper row {g1:g} %" if explain else ""
