"""``aligncheck derive``: the paper's Table 3 method for any vehicle, as a table or a ruleset."""

from __future__ import annotations

import math

from . import climb
from . import ruleset as ruleset_mod
from .vehicles import Vehicle
from .writers import atomic_write


def default_losses(ivl_kmh: float | None, mvl_fraction: float | None) -> tuple[float, float]:
    """IVL and MVL: the options, or the scenic ruleset's values (paper Table 2)."""
    if ivl_kmh is None or mvl_fraction is None:
        rs = ruleset_mod.load("scenic")
        ivl_kmh = rs.rules["IVL"].params["ivl_kmh"] if ivl_kmh is None else ivl_kmh
        mvl_fraction = rs.rules["MVL"].params["mvl_fraction"] if mvl_fraction is None else mvl_fraction
    return float(ivl_kmh), float(mvl_fraction)


def derive(vehicle: Vehicle, speeds: list[int], ivl_kmh: float, mvl_fraction: float,
           elevation_m: float = 0.0) -> dict:
    rows = []
    for s in speeds:
        r = climb.derive_row(float(s), vehicle, ivl_kmh, mvl_fraction, elevation_m)
        rows.append({"speed_kmh": s, "mls_percent": round(r["mls_percent"], 3),
                     "lsl_m": {g: (None if d is None else round(d, 1)) for g, d in r["lsl_m"].items()}})
    return {"vehicle": vehicle.params(), "ivl_kmh": ivl_kmh, "mvl_fraction": mvl_fraction,
            "elevation_m": elevation_m, "rows": rows}


def render_text(table: dict) -> list[str]:
    grades = sorted({int(g) for r in table["rows"] for g in r["lsl_m"]})
    head = f"{'speed km/h':>10} {'MLS %':>7} " + " ".join(f"{str(g) + ' %':>7}" for g in grades)
    lines = [f"{table['vehicle']['name']}: IVL {table['ivl_kmh']:g} km/h, MVL {100 * table['mvl_fraction']:g} %, "
             f"elevation {table['elevation_m']:g} m; LSL in metres ('-' no limit, blank above the MLS)", head]
    for r in table["rows"]:
        cells = []
        for g in grades:
            if str(g) not in r["lsl_m"]:
                cells.append(f"{'':>7}")
            else:
                d = r["lsl_m"][str(g)]
                cells.append(f"{'-' if d is None else f'{d:.0f}':>7}")
        lines.append(f"{r['speed_kmh']:>10} {r['mls_percent']:>7.2f} " + " ".join(cells))
    return lines


def write_ruleset(table: dict, vehicle_ref: str, path: str) -> None:
    """A ruleset file: MLS floored to 0.01 % and LSL floored to whole metres (conservative);
    everything else from JTG through ``extends``. Speeds JTG lacks use its next higher column."""
    jtg = ruleset_mod.load("jtg")
    speeds = [r["speed_kmh"] for r in table["rows"]]
    column = {}
    for s in speeds:
        if s not in jtg.speeds_kmh:
            higher = [j for j in jtg.speeds_kmh if j > s]
            column[str(s)] = min(higher) if higher else max(jtg.speeds_kmh)
    v = table["vehicle"]
    q = '"'
    lines = [
        f"# Derived by `aligncheck derive` for {v['name']} (IVL {table['ivl_kmh']:g} km/h, MVL "
        f"{100 * table['mvl_fraction']:g} %, elevation {table['elevation_m']:g} m).",
        "# MLS: grade whose equilibrium speed (eq. 5) is V·(1 − MVL); LSL: distance at which the vehicle",
        "# entering at V on a constant grade has lost the IVL (eqs. 6-7). Vehicle parameters:",
        *[f"#   {k} = {val}" for k, val in v.items()],
        "", "[ruleset]", f'name = "derived-{v["name"]}"', 'extends = "jtg"',
        f'title = "Derived MLS/LSL for {v["name"]} + JTG D20-2017 for the rest"',
        'source = "aligncheck derive, the scenic-road paper\'s Table 3 method (eqs. 1-7) with the vehicle above"',
        f"speeds_kmh = [{', '.join(map(str, speeds))}]",
        f"default_speed_kmh = {speeds[len(speeds) // 2]}",
        'default_speed_reason = "the middle of the derived speeds"',
    ]
    if column:
        lines.append("inherited_speed_column = { " + ", ".join(f'{q}{k}{q} = {val}' for k, val in column.items()) + " }")
        lines.append('speed_column_reason = "speeds JTG D20-2017 lacks use its next higher (stricter) column"')
    lines.append(f"vehicle = {_toml_str(vehicle_ref)}")
    mls = ", ".join(f'"{r["speed_kmh"]}" = {math.floor(r["mls_percent"] * 100) / 100:g}' for r in table["rows"])
    lines += ["", "[rules.MLS]", 'clause = "derived (paper Table 3 method, MLS)"',
              'source = "aligncheck derive: equilibrium speed of eq. (5) equals the MVL bound; floored to 0.01 %"',
              f"max_grade_percent = {{ {mls} }}", "reconstruction_speeds_kmh = []",
              "", "[rules.LSL]", 'clause = "derived (paper Table 3 method, LSL)"',
              'source = "aligncheck derive: distance to lose the IVL on a constant grade; floored to whole metres"',
              "[rules.LSL.max_length_m]"]
    for r in table["rows"]:
        cells = {g: d for g, d in r["lsl_m"].items() if d is not None}
        if not cells:
            # No grade up to the MLS costs the IVL: a row beyond the MLS keeps the table valid.
            cells = {str(int(math.floor(r["mls_percent"])) + 1): 0.0}
        lines.append(f'"{r["speed_kmh"]}" = {{ ' + ", ".join(f'"{g}" = {math.floor(d)}' for g, d in cells.items()) + " }")
    lines += ["", "[rules.IVL]", 'severity = "warning"', 'clause = "derived (IVL)"',
              'source = "aligncheck derive --ivl"', f"ivl_kmh = {table['ivl_kmh']:g}",
              "", "[rules.MVL]", 'severity = "error"', 'clause = "derived (MVL)"',
              'source = "aligncheck derive --mvl-fraction"', f"mvl_fraction = {table['mvl_fraction']:g}", ""]
    def save(tmp: str) -> None:
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write("\n".join(lines))

    atomic_write(path, save)


def _toml_str(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'
