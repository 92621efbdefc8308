"""Rulesets: TOML files in ``rulesets/``, loaded by name or path, validated strictly.

A ruleset has a ``[ruleset]`` table (name, title, source, speeds, default speed, policy) and
one ``[rules.CODE]`` table per rule. ``extends = "jtg"`` takes every rule of the parent; a
rule table in the child replaces the parent's keys it names (yamllint style). Speed tables of
inherited rules that lack one of the child's speeds take the column named in
``inherited_speed_column`` (the scenic 50 km/h has no JTG column).

Any unknown key, missing value or wrong type is a :class:`ConfigError` naming the file, the
rule and the key.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from .errors import ConfigError
from .rules import (BOOL, COMMON_PARAMS, FLOAT, INT, OPTIONAL_COMMON, SEVERITIES, SPEED_GRADE_TABLE,
                    SPEED_TABLE, STR, load_all)
from .rules.lookup import BETWEEN_ROWS, BEYOND_LAST_ROW

POLICIES = BETWEEN_ROWS
#: The largest tolerance a ruleset may state: 0.1 % of a limit.
MAX_TOLERANCE = 0.001

_HEADER = {
    "name": STR, "title": STR, "source": STR, "speeds_kmh": "speed_list", "default_speed_kmh": INT,
    "default_speed_reason": STR, "between_rows": STR, "between_rows_reason": STR,
    "beyond_last_row": STR, "beyond_last_row_reason": STR,
    "limit_tolerance_fraction": FLOAT, "limit_tolerance_reason": STR,
}
#: Header keys a child ruleset inherits from its parent.
_INHERITED = ("between_rows", "between_rows_reason", "beyond_last_row", "beyond_last_row_reason",
              "limit_tolerance_fraction", "limit_tolerance_reason")
_HEADER_OPTIONAL = {"extends": STR, "inherited_speed_column": "speed_map", "vehicle": STR,
                    "speed_column_reason": STR, "note": STR}


def data_dir(kind: str) -> Path:
    """The bundled ``rulesets``/``vehicles`` folder: inside the wheel, or the source checkout."""
    here = Path(__file__).resolve().parent
    for cand in (here / "_data" / kind, here.parent / kind):
        if cand.is_dir():
            return cand
    raise ConfigError(f"bundled {kind} folder not found (looked in {here / '_data' / kind})")


def bundled(kind: str) -> dict[str, Path]:
    return {p.stem: p for p in sorted(data_dir(kind).glob("*.toml"))}


def resolve(name_or_path: str, kind: str) -> Path:
    p = Path(name_or_path)
    if p.suffix.lower() == ".toml" or p.exists():
        if not p.is_file():
            raise ConfigError(f"{kind[:-1]} file {name_or_path} not found")
        return p
    found = bundled(kind)
    if name_or_path not in found:
        raise ConfigError(f"unknown {kind[:-1]} {name_or_path!r}; bundled: {', '.join(found)} "
                          "(or give the path of a .toml file)")
    return found[name_or_path]


def read_toml(path: Path, tables: tuple[str, ...] = ()) -> dict:
    """A TOML file's data; with ``tables``, any other top-level key is an error."""
    try:
        with open(path, "rb") as fh:
            data = tomllib.load(fh)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{path}: not valid TOML: {exc}") from None
    except RecursionError:  # tomllib parses nested arrays and tables by recursion
        raise ConfigError(f"{path}: not valid TOML: arrays or tables nested too deeply") from None
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read: {exc.strerror or exc}") from None
    unknown = set(data) - set(tables) if tables else set()
    if unknown:
        raise ConfigError(f"{path}: unknown top-level key(s) {sorted(unknown)} (allowed: {', '.join(tables)})")
    return data


@dataclass(frozen=True)
class RuleConfig:
    code: str
    params: dict
    origin: str  # the file the rule's values came from (child or parent)
    shared_keys: frozenset = frozenset()  # filled from another rule (refilled by a child ruleset)


@dataclass(frozen=True)
class Ruleset:
    name: str
    title: str
    source: str
    path: str
    speeds_kmh: tuple[int, ...]
    default_speed_kmh: int
    default_speed_reason: str
    between_rows: str
    between_rows_reason: str
    beyond_last_row: str
    beyond_last_row_reason: str
    tolerance: float
    tolerance_reason: str
    rules: dict[str, RuleConfig]
    vehicle: str | None = None
    extends: str | None = None
    notes: tuple[str, ...] = field(default_factory=tuple)
    #: the [ruleset] table as merged with the parent's (what a child inherits)
    header: dict = field(default_factory=dict)

    def has_speed(self, speed_kmh: float) -> bool:
        return any(abs(speed_kmh - s) < 1e-6 for s in self.speeds_kmh)


def load(name_or_path: str, _seen: tuple[str, ...] = ()) -> Ruleset:
    path = resolve(name_or_path, "rulesets")
    if str(path.resolve()) in _seen:
        raise ConfigError(f"{path}: 'extends' loops back to itself")
    data = read_toml(path, ("ruleset", "rules"))
    where = str(path)
    head = data.get("ruleset")
    if not isinstance(head, dict):
        raise ConfigError(f"{where}: missing [ruleset] table")
    parent = None
    if "extends" in head:
        _check_type(where, "[ruleset]", "extends", head["extends"], STR)
        parent = load(head["extends"], _seen + (str(path.resolve()),))
    spec = dict(_HEADER)
    required = set(_HEADER) if parent is None else {"name", "title", "source", "speeds_kmh",
                                                     "default_speed_kmh", "default_speed_reason"}
    merged_head = {}
    if parent is not None:
        merged_head = {k: v for k, v in parent.header.items() if k in _INHERITED}
    for key, value in head.items():
        if key not in spec and key not in _HEADER_OPTIONAL:
            raise ConfigError(f"{where}: [ruleset]: unknown key {key!r} (allowed: "
                              f"{', '.join(sorted(set(spec) | set(_HEADER_OPTIONAL)))})")
        _check_type(where, "[ruleset]", key, value, spec.get(key) or _HEADER_OPTIONAL[key])
        merged_head[key] = value
    for key in sorted(required):
        if key not in head:
            raise ConfigError(f"{where}: [ruleset]: missing key {key!r}")
    for key, allowed in (("between_rows", POLICIES), ("beyond_last_row", BEYOND_LAST_ROW)):
        if merged_head[key] not in allowed:
            raise ConfigError(f"{where}: [ruleset]: {key} must be one of {', '.join(allowed)}, "
                              f"not {merged_head[key]!r}")
    if not 0 <= merged_head["limit_tolerance_fraction"] <= MAX_TOLERANCE:
        raise ConfigError(f"{where}: [ruleset]: limit_tolerance_fraction must be between 0 and {MAX_TOLERANCE} "
                          f"(0.1 % of a limit), not {merged_head['limit_tolerance_fraction']!r}")
    speeds = tuple(int(s) for s in merged_head["speeds_kmh"])
    if merged_head["default_speed_kmh"] not in speeds:
        raise ConfigError(f"{where}: [ruleset]: default_speed_kmh {merged_head['default_speed_kmh']} is not "
                          f"one of speeds_kmh {list(speeds)}")

    specs = load_all()
    rules_data = data.get("rules", {})
    if not isinstance(rules_data, dict):
        raise ConfigError(f"{where}: [rules] must be a table")
    rules: dict[str, RuleConfig] = {}
    if parent is not None:
        for code, rc in parent.rules.items():
            rules[code] = RuleConfig(code, {k: v for k, v in rc.params.items() if k not in rc.shared_keys}, rc.origin)
    for code, table in rules_data.items():
        if code not in specs:
            raise ConfigError(f"{where}: [rules.{code}]: unknown rule (known: {', '.join(sorted(specs))})")
        if not isinstance(table, dict):
            raise ConfigError(f"{where}: [rules.{code}] must be a table")
        base = dict(rules[code].params) if code in rules else {}
        base.update(table)
        rules[code] = RuleConfig(code, base, where)
    for code, rc in rules.items():
        for key, source_rule in specs[code].shared.items():
            if key not in rc.params and source_rule in rules and key in rules[source_rule].params:
                rc.params[key] = rules[source_rule].params[key]
                rc = rules[code] = RuleConfig(code, rc.params, rc.origin, rc.shared_keys | {key})
    notes = []
    column_map = {int(k): int(v) for k, v in merged_head.get("inherited_speed_column", {}).items()}
    for code, rc in rules.items():
        rs = specs[code]
        declared = {**COMMON_PARAMS, **rs.params}
        allowed = {**declared, **OPTIONAL_COMMON, **rs.optional}
        ctx = f"{rc.origin}: [rules.{code}]"
        for key, value in rc.params.items():
            if key not in allowed:
                raise ConfigError(f"{ctx}: unknown key {key!r} (allowed: {', '.join(sorted(allowed))})")
        for key in declared:
            if key not in rc.params:
                raise ConfigError(f"{ctx}: missing key {key!r}")
        for key, value in rc.params.items():
            _check_type(rc.origin, f"[rules.{code}]", key, value, allowed[key])
        if rc.params["severity"] not in SEVERITIES:
            raise ConfigError(f"{ctx}: severity must be one of {', '.join(SEVERITIES)}, not {rc.params['severity']!r}")
        for key, kind in allowed.items():
            if kind not in (SPEED_TABLE, SPEED_GRADE_TABLE) or key not in rc.params:
                continue
            table = dict(rc.params[key])
            for s in speeds:
                if str(s) in table:
                    continue
                src = column_map.get(s)
                if src is not None and str(src) in table and key not in rules_data.get(code, {}):
                    table[str(s)] = table[str(src)]
                    notes.append(f"{code}.{key}: {s} km/h uses the {src} km/h column of {Path(rc.origin).stem}")
                    continue
                raise ConfigError(f"{ctx}: key {key!r} has no entry for {s} km/h (speeds_kmh = {list(speeds)})")
            rc.params[key] = table
        _check_rows(ctx, rc.params)
    return Ruleset(
        name=merged_head["name"], title=merged_head["title"], source=merged_head["source"], path=where,
        speeds_kmh=speeds, default_speed_kmh=int(merged_head["default_speed_kmh"]),
        default_speed_reason=merged_head["default_speed_reason"], between_rows=merged_head["between_rows"],
        between_rows_reason=merged_head["between_rows_reason"],
        beyond_last_row=merged_head["beyond_last_row"], beyond_last_row_reason=merged_head["beyond_last_row_reason"],
        tolerance=float(merged_head["limit_tolerance_fraction"]),
        tolerance_reason=merged_head["limit_tolerance_reason"], rules=rules,
        vehicle=merged_head.get("vehicle", parent.vehicle if parent else None),
        extends=head.get("extends"), notes=tuple(notes), header=dict(merged_head))


def _check_rows(ctx: str, params: dict) -> None:
    """Slope-length rows: a steeper grade never gets a longer length, and the free grade lies
    at or below the first row (the look-up principle, ``rules.lookup``)."""
    for key, table in params.items():
        if not (isinstance(table, dict) and table and all(isinstance(r, dict) for r in table.values())):
            continue
        for speed, row in table.items():
            pairs = sorted((float(g), v) for g, v in row.items())
            for (g0, v0), (g1, v1) in zip(pairs, pairs[1:]):
                if v1 > v0:
                    raise ConfigError(f"{ctx}: {key}.{speed}: the {g1:g} % row ({v1:g} m) is longer than the "
                                      f"{g0:g} % row ({v0:g} m): a steeper grade may not get a longer length")
            free = params.get("free_grade_percent", {}).get(speed)
            if free is not None and pairs and free > pairs[0][0]:
                raise ConfigError(f"{ctx}: free_grade_percent.{speed} = {free:g} % lies above the first row "
                                  f"({pairs[0][0]:g} %) of {key}")


def _is_num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _check_type(where: str, table: str, key: str, value, kind: str) -> None:
    def fail(expected: str):
        raise ConfigError(f"{where}: {table}: key {key!r} must be {expected}, not {type(value).__name__} {value!r}"[:300])

    if kind == FLOAT:
        if not _is_num(value):
            fail("a number")
    elif kind == INT:
        if not isinstance(value, int) or isinstance(value, bool):
            fail("an integer")
    elif kind == BOOL:
        if not isinstance(value, bool):
            fail("true or false")
    elif kind == STR:
        if not isinstance(value, str):
            fail("a string")
    elif kind == "float_list":
        if not isinstance(value, list) or not all(_is_num(v) for v in value):
            fail("a list of numbers")
    elif kind == "speed_list":
        if not isinstance(value, list) or not value or not all(isinstance(v, int) and not isinstance(v, bool) and v > 0 for v in value):
            fail("a non-empty list of positive whole km/h")
    elif kind == "speed_map":
        if not isinstance(value, dict) or not all(k.isdigit() and isinstance(v, int) for k, v in value.items()):
            fail('a table like {"50" = 60}')
    elif kind == SPEED_TABLE:
        if not isinstance(value, dict) or not value:
            fail('a table of speed = value, like {"60" = 6.0}')
        for k, v in value.items():
            if not k.isdigit() or not _is_num(v):
                raise ConfigError(f"{where}: {table}: key {key!r}: entry {k!r} = {v!r} must be \"<km/h>\" = number")
    elif kind == SPEED_GRADE_TABLE:
        if not isinstance(value, dict) or not value:
            fail('a table of speed = {grade % = metres}')
        for k, row in value.items():
            if not k.isdigit() or not isinstance(row, dict):
                raise ConfigError(f"{where}: {table}: key {key!r}: entry {k!r} must be \"<km/h>\" = {{\"<grade %>\" = metres}}")
            for g, v in row.items():
                try:
                    float(g)
                except ValueError:
                    raise ConfigError(f"{where}: {table}: key {key!r}.{k}: grade {g!r} is not a number") from None
                if not _is_num(v):
                    raise ConfigError(f"{where}: {table}: key {key!r}.{k}.{g}: {v!r} must be a number of metres")
    else:  # pragma: no cover - a declaration bug
        raise AssertionError(kind)
