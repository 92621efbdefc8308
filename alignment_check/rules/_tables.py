"""Table look-ups shared by the rules: speed columns and grade rows with the between-rows policy."""

from __future__ import annotations


def speed_value(table: dict, speed_kmh: float):
    return table[str(int(round(speed_kmh)))]


def grid(rows: dict) -> tuple[tuple[float, float], ...]:
    """A speed's rows as sorted (grade [%], limit [m]) pairs (sort once per rule run, not per segment)."""
    return tuple(sorted((float(g), float(v)) for g, v in rows.items()))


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
    grid_ = grid(rows) if isinstance(rows, dict) else rows
    g = abs(grade_percent)
    if g < grid_[0][0] - resolution_percent:
        return None, f"below the first tabulated grade {grid_[0][0]:g} %" if explain else ""
    for gr, v in grid_:
        if abs(g - gr) <= resolution_percent:
            return v, f"{gr:g} % row" if explain else ""
    if g > grid_[-1][0]:
        gr, v = grid_[-1]
        return v, f"steeper than the last tabulated row; the {gr:g} % row applies" if explain else ""
    for (g0, v0), (g1, v1) in zip(grid_, grid_[1:]):
        if g0 < g < g1:
            if policy == "linear":
                lim = v0 + (v1 - v0) * (g - g0) / (g1 - g0)
                return lim, f"linear between the {g0:g} % and {g1:g} % rows" if explain else ""
            return v1, f"next-steeper row {g1:g} %" if explain else ""
    raise AssertionError("unreachable")  # pragma: no cover
