"""``aligncheck derive``: the paper's Table 3 method for any vehicle, as a table or a ruleset.

The table holds the values the ruleset file gets, rounded as the file states them: the MLS
floored to 0.01 % and every LSL floored to whole metres (conservative: a limit never above what
the vehicle does), so the printed table (text or JSON) and the file agree to the digit. Per
speed, ``free_grade_percent`` is the steepest whole-percent grade with no length limit, computed:
the vehicle never loses the IVL on it (nor, then, on any gentler grade; the look-up principle of
``rules.lookup``). Where the first grade examined (3 %) is already limited, the gentler grades
are computed down to the first that never costs the IVL, and each that does is a limited row:
a grade is never declared free without the simulation saying so.
"""

from __future__ import annotations

import math

from .model import Vehicle
from .phrasebook import say
from .words import usage

#: The steepest grade [%] examined past the MLS for a first limited row (see :func:`row`).
_STEEPEST_PERCENT = 100


def default_losses(ivl_kmh: float | None, mvl_fraction: float | None) -> tuple[float, float]:
    """IVL and MVL: the options, or the scenic ruleset's values (paper Table 2)."""
    if ivl_kmh is None or mvl_fraction is None:
        from . import ruleset as ruleset_mod

        from .rules import code_with_param

        rs = ruleset_mod.load("scenic")
        if ivl_kmh is None:
            ivl_kmh = rs.rules[code_with_param("ivl_kmh")].params["ivl_kmh"]
        if mvl_fraction is None:
            mvl_fraction = rs.rules[code_with_param("mvl_fraction")].params["mvl_fraction"]
    return float(ivl_kmh), float(mvl_fraction)


def default_critical(loss_kmh: float | None) -> tuple[float, list[float]]:
    """The speed loss [km/h] that defines the critical length of grade and the grades [%] it is
    listed for: the option, or the JTG ruleset's climbing-lane rule (AASHTO's 15 km/h)."""
    from . import ruleset as ruleset_mod
    from .rules import trucks

    jtg = ruleset_mod.load("jtg")
    loss = trucks.critical_speed_loss_kmh(jtg) if loss_kmh is None else loss_kmh
    return float(loss if loss is not None else 0.0), trucks.critical_grades_percent(jtg)


def critical_lengths_m(speed_kmh: float, vehicle: Vehicle, loss_kmh: float,
                       grades_percent: list[float],
                       elevation_m: float = 0.0) -> dict[str, float | None]:
    """The critical length of grade per grade [m, floored to whole metres]: the length of a
    constant grade at which the vehicle entering at ``speed_kmh`` has lost ``loss_kmh`` (AASHTO's
    definition; None: it never does)."""
    from . import climb

    return {f"{g:g}": _whole_m(climb.distance_to_lose_m(float(speed_kmh), loss_kmh, g / 100.0,
                                                        vehicle, elevation_m))
            for g in grades_percent}


def critical_rule_lines(ruleset, lang: str = "en") -> list[str]:
    """``aligncheck rules``' lines for a ruleset with a climbing-lane rule: its design truck's
    critical length of grade per grade at each design speed's entry speed."""
    from .config import vehicle as vehicles
    from .rules import trucks

    name, loss = trucks.design_truck(ruleset), trucks.critical_speed_loss_kmh(ruleset)
    if name is None or not loss:
        return []
    truck = vehicles.load(name)
    lines = ["", say("rules.critical", lang, name, f"{loss:g}")]
    for design, entry in trucks.truck_speeds_kmh(ruleset):
        cells = critical_lengths_m(entry, truck, loss, trucks.critical_grades_percent(ruleset))
        lines.append(say("rules.critical-row", lang, f"{design:g}", f"{entry:g}", _cells(cells)))
    return lines


def floor_to(value: float, step: float) -> float:
    """``value`` floored to a multiple of ``step`` (a hair below a multiple counts as on it:
    14.41 computed as 14.409999999 is 14.41)."""
    return math.floor(value / step + 1e-9) * step


def row(speed_kmh: int, vehicle: Vehicle, ivl_kmh: float, mvl_fraction: float, elevation_m: float = 0.0) -> dict:
    """One derived row as the ruleset states it: MLS [%] floored to 0.01 %, LSL [m] floored to
    whole metres per whole-percent grade from 3 % to the MLS (``None``: no limit), and the free
    grade [%].

    Where no grade up to the MLS costs the IVL, the grades past the MLS are examined up to the
    first that does: the slope-length look-up needs one limited row per speed (a grade above
    the free grade takes the first row), and that row is what the vehicle does there.
    """
    from . import climb  # imported where used: `import alignment_check` stays light

    raw = climb.derive_row(float(speed_kmh), vehicle, ivl_kmh, mvl_fraction, elevation_m)
    if raw["mls_percent"] <= 0.0:
        raise usage("usage.cannot-hold", vehicle.name, speed_kmh * (1 - mvl_fraction), speed_kmh)
    lsl: dict[str, float | None] = {g: _whole_m(d) for g, d in raw["lsl_m"].items()}
    _rows_past_mls(lsl, raw["mls_percent"], speed_kmh, vehicle, ivl_kmh, elevation_m)
    if all(d is None for d in lsl.values()):
        raise usage("usage.never-loses", vehicle.name, ivl_kmh, speed_kmh, _STEEPEST_PERCENT)
    free = _free_grade(lsl, speed_kmh, vehicle, ivl_kmh, elevation_m)
    return {"speed_kmh": speed_kmh, "mls_percent": round(floor_to(raw["mls_percent"], 0.01), 2),
            "free_grade_percent": free, "lsl_m": dict(sorted(lsl.items(), key=lambda kv: int(kv[0])))}


def _free_grade(lsl: dict[str, float | None], speed_kmh: int, vehicle: Vehicle, ivl_kmh: float,
                elevation_m: float) -> int:
    """The steepest whole-percent grade below the first limited row on which the vehicle never
    loses the IVL, computed: gentler grades not in ``lsl`` are simulated (rows added in place)
    down to the first that never costs it; a vehicle that loses it even on the level is refused
    (no grade is free of a length limit)."""
    from . import climb

    grade = min(int(g) for g, d in lsl.items() if d is not None) - 1
    while grade >= 0:
        key = str(grade)
        if key not in lsl:
            lsl[key] = _whole_m(climb.distance_to_lose_m(float(speed_kmh), ivl_kmh, grade / 100.0,
                                                         vehicle, elevation_m))
        if lsl[key] is None:
            return grade
        grade -= 1
    raise usage("usage.loses-on-level", vehicle.name, ivl_kmh, speed_kmh)


def _whole_m(distance_m: float | None) -> float | None:
    """An LSL floored to whole metres (``None``, no limit, kept)."""
    return None if distance_m is None else floor_to(distance_m, 1.0)


def _rows_past_mls(lsl: dict[str, float | None], mls_percent: float, speed_kmh: int, vehicle: Vehicle,
                   ivl_kmh: float, elevation_m: float) -> None:
    """Where no row of ``lsl`` is limited, rows added (in place) for the whole-percent grades
    past the last, up to the first that costs the IVL or ``_STEEPEST_PERCENT``."""
    from . import climb

    grade = max((int(g) for g in lsl), default=int(math.floor(mls_percent)))
    while all(d is None for d in lsl.values()) and grade < _STEEPEST_PERCENT:
        grade += 1
        lsl[str(grade)] = _whole_m(climb.distance_to_lose_m(float(speed_kmh), ivl_kmh, grade / 100.0, vehicle,
                                                            elevation_m))


def derive(vehicle: Vehicle, speeds: list[int], ivl_kmh: float, mvl_fraction: float,
           elevation_m: float = 0.0, critical: tuple[float, list[float]] | None = None) -> dict:
    """The derived table (``aligncheck derive --format json`` prints it); ``critical`` (speed loss
    [km/h], grades [%]): each row also states its critical lengths of grade
    (``critical_length_m``)."""
    rows = [row(s, vehicle, ivl_kmh, mvl_fraction, elevation_m) for s in speeds]
    table = {"vehicle": vehicle.params(), "ivl_kmh": ivl_kmh, "mvl_fraction": mvl_fraction,
             "elevation_m": elevation_m, "rows": rows}
    if critical is not None and critical[0] > 0 and critical[1]:
        table["critical_loss_kmh"] = critical[0]
        for r in rows:
            r["critical_length_m"] = critical_lengths_m(r["speed_kmh"], vehicle, critical[0],
                                                        critical[1], elevation_m)
    return table


def render_text(table: dict, lang: str = "en") -> list[str]:
    """The table as text: exactly the values the ruleset file gets."""
    grades = sorted({int(g) for r in table["rows"] for g in r["lsl_m"]})
    head = (f"{say('derive.speed', lang):>10} {'MLS %':>7} {say('derive.free', lang):>7} "
            + " ".join(f"{str(g) + ' %':>7}" for g in grades))
    lines = [say("derive.head", lang, table["vehicle"]["name"], table["ivl_kmh"], 100 * table["mvl_fraction"],
                 table["elevation_m"]), head]
    for r in table["rows"]:
        lowest = min(int(g) for g in r["lsl_m"])  # gentler than a row's first grade: free
        cells = [_lsl_cell(r["lsl_m"].get(str(g), None if g < lowest else "")) for g in grades]
        lines.append(f"{r['speed_kmh']:>10} {r['mls_percent']:>7.2f} {r['free_grade_percent']:>7} " + " ".join(cells))
    return lines + _critical_lines(table, lang)


def _critical_lines(table: dict, lang: str = "en") -> list[str]:
    """The critical lengths of grade, where the table has them: one line per entry speed."""
    if "critical_loss_kmh" not in table:
        return []
    lines = [say("derive.critical", lang, table["critical_loss_kmh"])]
    for r in table["rows"]:
        lines.append(say("derive.critical-row", lang, r["speed_kmh"], _cells(r["critical_length_m"])))
    return lines


def _cells(lengths: dict) -> str:
    """Critical lengths as printed: ``3 %: 430, 4 %: 308`` (``-``: never)."""
    return ", ".join(f"{g} %: {'-' if d is None else f'{d:.0f}'}" for g, d in lengths.items())


def _lsl_cell(d: float | None | str) -> str:
    """One LSL cell of the text table: blank above the MLS (``""``), ``-`` for no limit, else metres."""
    return f"{'' if d == '' else '-' if d is None else f'{d:.0f}':>7}"


def ruleset_data(table: dict, vehicle_ref: str, jtg_speeds_kmh: tuple[int, ...]) -> dict:
    """The derived ruleset as TOML data: MLS, LSL (with the free grades), IVL and MVL from the
    table; everything else from JTG through ``extends``. Speeds JTG lacks use its next higher
    (stricter) column."""
    by_speed = {str(r["speed_kmh"]): r for r in table["rows"]}
    from .rules import code_with_param as code  # the rules' codes from their specs

    return {"ruleset": _ruleset_head(table, vehicle_ref, jtg_speeds_kmh), "rules": {
        code("max_grade_percent"): {"clause": "derived (paper Table 3 method, MLS)",
                "source": "aligncheck derive: equilibrium speed of eq. (5) equals the MVL bound; floored to 0.01 %",
                "max_grade_percent": {s: r["mls_percent"] for s, r in by_speed.items()},
                "reconstruction_speeds_kmh": []},
        code("max_length_m"): _lsl_rule(by_speed),
        code("ivl_kmh"): {"enabled": True, "severity": "warning", "clause": "derived (IVL)", "source": "aligncheck derive --ivl",
                "ivl_kmh": table["ivl_kmh"]},
        code("mvl_fraction"): {"enabled": True, "severity": "error", "clause": "derived (MVL)", "source": "aligncheck derive --mvl-fraction",
                "mvl_fraction": table["mvl_fraction"]}}}


def _ruleset_head(table: dict, vehicle_ref: str, jtg_speeds_kmh: tuple[int, ...]) -> dict:
    """The derived ruleset's [ruleset] table."""
    v = table["vehicle"]
    speeds = [r["speed_kmh"] for r in table["rows"]]
    head: dict = {
        "name": f"derived-{v['name']}", "extends": "jtg",
        "title": f"Derived MLS/LSL for {v['name']} + JTG D20-2017 for the rest",
        "source": "aligncheck derive, the scenic-road paper's Table 3 method (eqs. 1-7) with the vehicle above",
        "speeds_kmh": speeds, "default_speed_kmh": speeds[len(speeds) // 2],
        "default_speed_reason": "the middle of the derived speeds"}
    column = _jtg_columns(speeds, jtg_speeds_kmh)
    if column:
        head["inherited_speed_column"] = column
        head["speed_column_reason"] = "speeds JTG D20-2017 lacks use its next higher (stricter) column"
    head["vehicle"] = vehicle_ref
    return head


def _jtg_columns(speeds: list[int], jtg_speeds_kmh: tuple[int, ...]) -> dict[str, int]:
    """Per speed JTG lacks, the JTG column it takes: the next higher (stricter) speed, or JTG's
    highest above them all."""
    return {str(s): min((j for j in jtg_speeds_kmh if j > s), default=max(jtg_speeds_kmh))
            for s in speeds if s not in jtg_speeds_kmh}


def _lsl_rule(by_speed: dict[str, dict]) -> dict:
    """The derived LSL rule's table: the limited rows per speed and the free grades."""
    return {
        "clause": "derived (paper Table 3 method, LSL)",
        "source": "aligncheck derive: distance to lose the IVL on a constant grade; floored to whole metres; "
                  "free grade the steepest whole-percent grade that never costs the IVL (simulated)",
        "max_length_m": {s: {g: int(d) for g, d in r["lsl_m"].items() if d is not None} for s, r in by_speed.items()},
        "free_grade_percent": {s: r["free_grade_percent"] for s, r in by_speed.items()}}


def write_ruleset(table: dict, vehicle_ref: str, path: str) -> None:
    """The derived ruleset file (tomli_w: any vehicle name round-trips), with the method and the
    vehicle's parameters as a comment."""
    from . import ruleset as ruleset_mod
    from .config import write_toml

    jtg = ruleset_mod.load("jtg")
    comment = "\n".join([
        f"Derived by `aligncheck derive` for the vehicle below (IVL {table['ivl_kmh']:g} km/h, MVL "
        f"{100 * table['mvl_fraction']:g} %, elevation {table['elevation_m']:g} m).",
        "MLS: grade whose equilibrium speed (eq. 5) is V·(1 − MVL); LSL: distance at which the vehicle",
        "entering at V on a constant grade has lost the IVL (eqs. 6-7). IVL and MVL are enabled",
        "(jtg, which this extends, has them off): the ruleset names the vehicle, whose simulated",
        "speed loss they judge. Vehicle parameters:",
        *[f"  {k} = {val!r}" for k, val in table["vehicle"].items()]])
    write_toml(path, ruleset_data(table, vehicle_ref, jtg.speeds_kmh), comment)
