"""Rules: pure functions with a small declaration; limits and severity come from the ruleset.

A rule module registers its rules with :func:`rule`. Each declaration names the rule's code,
its parameters and their types; ``ruleset.py`` validates every ruleset against these
declarations, so a rule never sees a missing or mistyped value.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from typing import Callable, Iterable

from ..model import Finding, Geometry, SpeedTrace
from ..stations import shown_k

# Parameter types a rule may declare.
FLOAT, INT, BOOL, STR = "float", "int", "bool", "str"
SPEED_TABLE = "speed_table"              # {"60" = 7.8, ...}
SPEED_GRADE_TABLE = "speed_grade_table"  # {"60" = {"5" = 955, ...}, ...}

#: Keys every rule table has. ``enabled`` is optional (default true).
COMMON_PARAMS = {"severity": STR, "clause": STR, "source": STR}
OPTIONAL_COMMON = {"enabled": BOOL, "note": STR}
SEVERITIES = ("error", "warning", "info")


@dataclass(frozen=True)
class Context:
    """What a rule sees of one profile."""

    geometry: Geometry
    speed_kmh: float
    between_rows: str
    grade_resolution: float
    traces: tuple[SpeedTrace, ...] = ()
    options: dict = field(default_factory=dict)
    equations: tuple = ()  # station equations: messages show display stations

    def k(self, station_m: float) -> str:
        """A station as the drawings show it (K notation, station equations applied)."""
        return shown_k(station_m, self.equations)


@dataclass(frozen=True)
class RuleSpec:
    code: str
    family: str
    params: dict[str, str]
    func: Callable[[Context, dict], Iterable[Finding]]  # a list or a generator
    summary: str
    optional: dict[str, str] = field(default_factory=dict)
    needs_simulation: bool = False
    #: parameters taken from another rule of the same ruleset when the rule's table lacks them
    shared: dict[str, str] = field(default_factory=dict)


RULES: dict[str, RuleSpec] = {}
_FAMILIES = ("grade", "speed", "curves")


def rule(code: str, params: dict[str, str], optional: dict[str, str] | None = None,
         needs_simulation: bool = False, shared: dict[str, str] | None = None):
    def register(func):
        doc = (func.__doc__ or "").strip().splitlines()
        RULES[code] = RuleSpec(code, func.__module__.rsplit(".", 1)[-1], params, func,
                               doc[0] if doc else code, optional or {}, needs_simulation, shared or {})
        return func
    return register


_LOADED: list[bool] = []


def load_all() -> dict[str, RuleSpec]:
    """Import every rule family once (later calls, one per rule run, return at once)."""
    if not _LOADED:
        for fam in _FAMILIES:
            importlib.import_module(f"{__name__}.{fam}")
        _LOADED.append(True)
    return RULES
