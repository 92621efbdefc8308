"""Rules: each declared by a :class:`~.spec.RuleSpec` (the single source of its code, what it
measures, its comparison, its look-up and its words), measured by a pure function and judged
by the engine (``engine.py``); limits and severities come from the ruleset files.

The registry is the explicit tuple :data:`SPECS`, one module per family (``grade``,
``climbs``, ``curves``, ``speed``, ``trucks``). Nothing outside this package spells a rule's
code: the pipeline, the CLI, the writers and ``derive`` ask the specs (:func:`with_summary`,
:func:`symbol`, ...).
"""

from __future__ import annotations

# the families, read as rules.<name>
from . import engine, evidence, grade, sight, speed, trucks  # noqa: F401
from .registry import RULES, SPECS, speed_thresholds_kmh
from .spec import (BOOL, COMMON_PARAMS, FLOAT, FLOAT_LIST, INT, MAX, MIN, OPTIONAL_COMMON, SEVERITIES,
                   SPEED_GRADE_TABLE, SPEED_TABLE, STR, Context, Measurement, RuleSpec, Tier)


__all__ = ["BOOL", "COMMON_PARAMS", "FLOAT", "FLOAT_LIST", "INT", "MAX", "MIN", "OPTIONAL_COMMON", "RULES",
           "SEVERITIES", "SPECS", "SPEED_GRADE_TABLE", "SPEED_TABLE", "STR", "Context", "Measurement", "RuleSpec",
           "Tier", "load_all", "run", "with_summary", "symbol", "notes", "longest_steep_m",
           "speed_thresholds_kmh", "truck_minimum_kmh"]


def load_all() -> dict[str, RuleSpec]:
    """Every rule spec by code."""
    return RULES


def run(ruleset, ctx: Context, codes=None, speed_rules: bool = False) -> list:
    """Every enabled rule's findings, sorted by station; ``speed_rules`` also runs disabled
    simulation rules (``--vehicle``)."""
    found = list(engine.run(RULES, ruleset, ctx, codes, speed_rules))
    return sorted(_past_the_maximum(found), key=lambda f: (f.start_m, f.end_m, f.code))


def _past_the_maximum(findings: list) -> list:
    """The findings without an LSL on a slope the MLS reports as an error: a slope steeper than
    the maximum grade is the MLS's error, and its length is not judged — the standard gives
    lengths for the grades it allows, and a limit extrapolated past the maximum (to 0 m, or not)
    would say the maximum's verdict twice, and at some grades not at all (a 9.4 % slope had an
    LSL error where a 9.6 % one, its limit at 0 m, had none). LSL-SUM counts such a slope at the
    maximum grade. Kept where no MLS error covers the slope (a ruleset without MLS)."""
    too_steep = {(f.start_m, f.end_m) for f in findings if f.code == "MLS" and f.severity == "error"}
    if not too_steep:
        return findings
    return [f for f in findings if not (f.code == "LSL" and (f.start_m, f.end_m) in too_steep)]


def with_summary(summary: str) -> tuple[str, ...]:
    """The codes of the rules that feed a per-profile summary (``passing_speed``, ...)."""
    return tuple(s.code for s in SPECS if summary in s.summaries)


def about_curves() -> tuple[str, ...]:
    """The codes of the rules whose findings are about a PVI's vertical curve."""
    return tuple(s.code for s in SPECS if s.about == "curve")


def code_with_param(name: str) -> str:
    """The code of the first rule that declares the parameter ``name`` (``max_grade_percent``:
    MLS), for code that builds a ruleset's tables (``derive``)."""
    return next(s.code for s in SPECS if name in s.params)


def simulation_codes() -> tuple[str, ...]:
    return tuple(s.code for s in SPECS if s.needs_simulation)


def symbol(code: str) -> str:
    """``>`` or ``<``: how a finding of this rule compares value and limit."""
    spec = RULES.get(code)
    return spec.symbol if spec else ">"


#: the notes' phrases that answer an option the user gave (an allowance asked for that does not
#: apply, ``--snow-ice`` where the composite grade is not checked): the text shows them by default
ASKED_NOTES = frozenset({"note_allowance", "note_snow_ice_unused", "note_se_partial_given",
                         "note_se_apart_given"})


def notes(ruleset, ctx: Context, lang: str = "en") -> list[str]:
    """The rules' notes for one profile (allowances asked for that do not apply, ...) in
    ``lang``: a hook's Phrase in that language, the ruleset's own texts in it in that language
    too (``Ruleset.translated``); a hook's plain text as it is."""
    return [text for text, _ in noted(ruleset, ctx, lang)]


def noted(ruleset, ctx: Context, lang: str = "en") -> list[tuple[str, bool]]:
    """:func:`notes`, each with whether it answers an option the user gave (``ASKED_NOTES``)."""
    return [(texts[0], asked) for texts, asked in noted_in(ruleset, ctx, (lang,))]


def noted_in(ruleset, ctx: Context, langs: tuple[str, ...]) -> list[tuple[tuple[str, ...], bool]]:
    """:func:`noted` in each of ``langs`` from one run of the rules' note hooks (the pipeline
    words every profile's notes in English and Chinese): each note's texts in those languages,
    and whether it answers an option the user gave."""
    out: list[tuple[tuple[str, ...], bool]] = []
    seen: set[str] = set()
    for code, rc in ruleset.rules.items():
        hook = RULES[code].notes
        if hook is not None and rc.params.get("enabled", True):
            for n in hook(ctx, rc.params):
                worded = hasattr(n, "text")
                english = n.text("en") if worded else n
                if english in seen:  # once each: rules that share a reason not to run (no plan) share its note
                    continue
                seen.add(english)
                out.append((tuple(ruleset.translated(n.text(lang) if worded else n, lang) for lang in langs),
                            getattr(n, "key", None) in ASKED_NOTES))
    return out


def longest_steep_m(ruleset, ctx: Context) -> float | None:
    """The longest segment steep enough to have a slope-length limit at the speed."""
    from .lookup import slope_limit

    for code in with_summary("longest_steep"):
        rc = ruleset.rules.get(code)
        if rc is None:
            continue
        rows = grade.lsl_grid(ctx, rc.params)
        steep = [s.length_m for s in ctx.geometry.segments
                 if slope_limit(rows, 100 * s.grade, ctx.between_rows, ctx.beyond_last_row, ctx.tolerance)[0] is not None]
        return max(steep) if steep else None
    return None


def truck_minimum_kmh(ruleset, speed_kmh: float) -> float | None:
    """The speed [km/h] below which the design truck warrants a climbing lane (chart line)."""
    return trucks.minimum_speed_kmh(ruleset, speed_kmh)


def describe(ruleset=None, lang: str = "en") -> list[str]:
    """``aligncheck rules``: every rule with what it measures, its comparison and look-up; with
    a ruleset, the ruleset's policies and each rule's values per speed; last, the guidance no
    rule checks, and why; in ``lang``."""
    from .engine import describe_lines
    from .plan import not_checked_lines

    return describe_lines(SPECS, ruleset, lang) + not_checked_lines(lang)


def message(finding, lang: str = "en") -> str:
    """A finding's message in ``lang`` (``en``: as the engine worded it; ``zh``: from the
    Chinese templates of the phrasebook)."""
    from .phrases import render

    params = dict(finding.params)
    key = params.get("template")
    if lang == "en" or not key or finding.code not in RULES:
        return finding.message
    return render(key, params, lang)
