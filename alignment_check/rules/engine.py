"""The engine: runs a ruleset's rules on one profile and judges what they measured.

A measurement exceeds a bound only by more than its slack: the smallest of half the step the
rule's limits are stated in (JTG: whole metres), the ruleset's tolerance fraction of the bound
(at most 0.1 %) and, where the file's decimals are known (``Measurement.rounding``), the
rounding of what the file wrote: 49.998 m against 50 m is at the limit, 1100.4 m against
1100 m too, 1101 m is not; 6.005 % against 6 % is at it where the grade is known no better
(stations to the metre), an error where the file writes elevations to 0.1 mm over 500 m. A
fitted value (``Measurement.uncertainty``) that exceeds its error bound by no more than its
uncertainty is not an error: it is a warning "at the limit within the fit's uncertainty"
(a warning-level bound so exceeded becomes a note, ``info``). A measurement the rule could not
place within its scope (``Measurement.judged`` false: AVG where no road class is given) is a
note whatever its excess: shown with its numbers, never an error. The engine words every finding
from the rule's template, so no message can print a value and a limit that read the same.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator

from ..model import Finding
from ..numbers import apart
from ..phrasebook import BOOK, say
from .phrases import Phrase, render
from .spec import MAX, Context, Measurement, RuleSpec, Tier

#: One step milder, for a violation within a fitted value's uncertainty.
_MILDER = {"error": "warning", "warning": "info", "info": "info"}


def excess(spec: RuleSpec, value: float, bound: float) -> float:
    """How far ``value`` lies beyond ``bound`` in the direction the rule forbids (≤ 0: within)."""
    return value - bound if spec.comparison == MAX else bound - value


def judge(spec: RuleSpec, p: dict, m: Measurement, ctx: Context, column=None) -> Finding | None:
    """The finding for one measurement, or None where every bound holds (at its precision);
    ``column``: the parent ruleset's column the limits came from (its message names it)."""
    verdict = _verdict(spec, p, m, ctx)
    if verdict is None:
        return None
    tier, severity, uncertain = verdict
    return _finding(spec, p, m, tier, severity, uncertain, column)


def _verdict(spec: RuleSpec, p: dict, m: Measurement, ctx: Context) -> tuple[Tier, str, bool] | None:
    """``(tier, severity, uncertain)`` of the first bound ``m`` exceeds (beyond its slack), or
    None where every bound holds: what :func:`judge` words."""
    maximum = spec.comparison == MAX
    value = m.value
    for tier in m.tiers:
        over = value - tier.bound if maximum else tier.bound - value  # excess(), inline
        # The slack is never negative (half a step, a fraction of the bound, a rounding at
        # least 0): a value on the right side of its bound holds without asking for it.
        if over <= 0.0 or over <= spec.slack(tier.bound, ctx.tolerance, m.rounding):
            continue
        severity = p[tier.severity_key]
        uncertain = m.uncertainty is not None and over <= m.uncertainty
        if uncertain:
            severity = _MILDER[severity]
        if not m.judged:  # outside what the rule is known to cover: shown, not judged
            severity = "info"
        return tier, severity, uncertain
    return None


def _finding(spec: RuleSpec, p: dict, m: Measurement, tier, severity: str, uncertain: bool,
             column=None) -> Finding:
    value_s, limit_s = apart(m.value, tier.bound, spec.decimals, spec.decimals + 3)
    u = m.uncertainty
    # One dict display (the measurement's params, then the engine's in this order), not a copy
    # and an update by keywords.
    params = {**(m.params() if callable(m.params) else m.params), "value": value_s, "limit": limit_s,
              "unit": spec.unit, "word": tier.word, "uncertain": uncertain,
              "uncertainty": None if u is None else _band(u, spec.decimals)}
    if column is not None:
        params["column"] = column
    params["template"] = key = f"{spec.code}:{m.template}" if m.template else spec.code
    text = render(key, params, "en")
    # Every field in Finding's order through tuple.__new__: no keyword matching in its
    # constructor (a batch words ten thousand findings).
    return _new(Finding, (spec.code, severity, m.start_m, m.end_m, m.value, tier.bound, spec.unit, p["clause"],
                          text, m.direction, u, None, tuple(params.items()), m.sight_line, m.plan_m))


_new = tuple.__new__


def _band(u: float, decimals: int) -> str:
    """An uncertainty as printed: to the rule's decimals, rounded up (a band that reaches the limit
    reads so: 41.6 m ± 8.4 m against 50 m, never ± 8.3 m), or to one significant digit, rounded
    up too, where it is smaller than they show (±0.004 m, not ±0.0 m)."""
    if u >= 10.0 ** -decimals or u == 0:
        return f"{math.ceil(round(u * 10 ** decimals, 6)) / 10 ** decimals:.{decimals}f}"
    # one significant digit, rounded up as above and written out (±0.000008 %, never ±8e-06 %)
    digits = -math.floor(math.log10(u))
    up = math.ceil(round(u * 10 ** digits, 6))
    if up == 10:  # 0.0096 → 0.01
        up, digits = 1, digits - 1
    return f"{up / 10 ** digits:.{digits}f}"


def findings(spec: RuleSpec, p: dict, ctx: Context, measurements: Iterable[Measurement],
             column=None) -> Iterator[Finding]:
    maximum = spec.comparison == MAX
    for m in measurements:
        # Most measurements hold every bound by a margin: told so here, without a call
        # (:func:`_verdict`'s first test, inline).
        value = m.value
        for t in m.tiers:
            if (value - t.bound if maximum else t.bound - value) > 0.0:
                break
        else:
            continue
        verdict = _verdict(spec, p, m, ctx)
        if verdict is not None:
            yield _finding(spec, p, m, *verdict, column)


def severities(specs: dict[str, RuleSpec], ruleset, ctx: Context, codes: Iterable[str]) -> Iterator[str]:
    """The severity of every finding :func:`run` would give for ``codes``, without wording them
    (``passing_speed`` asks only whether one is an error)."""
    wanted = set(codes)
    for code, rc in ruleset.rules.items():
        spec = specs[code]
        if code in wanted and enabled(spec, rc.params, ctx, False):
            maximum = spec.comparison == MAX
            for m in spec.func(ctx, rc.params):
                value = m.value
                for t in m.tiers:  # held by a margin: told without a call, as in findings()
                    if (value - t.bound if maximum else t.bound - value) > 0.0:
                        break
                else:
                    continue
                verdict = _verdict(spec, rc.params, m, ctx)
                if verdict is not None:
                    yield verdict[1]


def enabled(spec: RuleSpec, p: dict, ctx: Context, speed_rules: bool) -> bool:
    """Whether a rule runs: enabled in the ruleset (or a simulation rule asked for with
    ``--vehicle``), and for a simulation rule only where there are traces."""
    if not p.get("enabled", True) and not (speed_rules and spec.needs_simulation):
        return False
    return bool(ctx.traces) or not spec.needs_simulation


def run(specs: dict[str, RuleSpec], ruleset, ctx: Context, codes: Iterable[str] | None = None,
        speed_rules: bool = False) -> Iterator[Finding]:
    """The findings of every enabled rule of ``ruleset`` (or of ``codes``), rule after rule."""
    wanted = ruleset.rules.keys() if codes is None else set(codes)
    for code, rc in ruleset.rules.items():
        spec = specs[code]
        if code not in wanted:
            continue
        if enabled(spec, rc.params, ctx, speed_rules):
            yield from findings(spec, rc.params, ctx, spec.func(ctx, rc.params), column_phrase(ruleset, code, ctx.speed_kmh))


def column_phrase(ruleset, code: str, speed_kmh: float) -> Phrase | None:
    """Where rule ``code``'s limits at ``speed_kmh`` are a parent ruleset's column of another
    speed (``inherited_speed_column``: the scenic 50 km/h takes JTG's 60 km/h), the words naming
    that column, the keys it fills where the rule has others of its own, and why."""
    borrowed = getattr(ruleset, "borrowed_column", None)
    found = borrowed(code, speed_kmh) if borrowed else None
    if found is None:
        return None
    src, parent, keys = found
    rc = ruleset.rules[code]
    own = [k for k, v in rc.params.items() if isinstance(v, dict) and k not in keys and str(src) in v]
    which = Phrase("column_keys", (", ".join(keys),)) if own else ""
    why = ruleset.column_reason
    return Phrase("column", (speed_kmh, src, parent, which,
                             Phrase("column_why", (why,)) if why else Phrase("column_none", (parent, speed_kmh))))


#: ``aligncheck rules``' opening: how every limit is judged (phrasebook ids).
PRINCIPLES = ("rules.principles", "rules.precision", "rules.uncertainty", "rules.look-up")


def _value_text(value, lang: str = "en") -> str:
    if isinstance(value, dict):
        return ", ".join(f"{k}: {_value_text(v, lang)}" for k, v in value.items())
    if isinstance(value, list):
        return "[" + ", ".join(_value_text(v, lang) for v in value) + "]"
    if isinstance(value, bool):
        return say(f"rules.{str(value).lower()}", lang)
    return f"{value:g}" if isinstance(value, float) else str(value)


def _word(section: str, word: str, lang: str) -> str:
    """A word of ``aligncheck rules`` (a family, a unit, a parameter kind) in ``lang``: the
    phrasebook's ``rules.SECTION.WORD`` where it has one, else as it is."""
    key = f"{section}.{word}" if section == "severity" else f"rules.{section}.{word}"
    return say(key, lang) if key in BOOK else word


def _ruleset_lines(ruleset, lang: str = "en") -> list[str]:
    t = ruleset.text

    def why(policy: str, reason: str) -> str:  # in Chinese the file's policy word glossed first
        return t(reason, lang) if lang != "zh" else say("rules.policy-why", lang, _policy(policy, lang), t(reason, lang))
    return ["", say("rules.ruleset", lang, ruleset.name, t(ruleset.title, lang)),
            say("rules.policies", lang, ", ".join(map(str, ruleset.speeds_kmh)), ruleset.between_rows,
                why(ruleset.between_rows, ruleset.between_rows_reason), ruleset.beyond_last_row,
                why(ruleset.beyond_last_row, ruleset.beyond_last_row_reason),
                f"{ruleset.tolerance:g}", t(ruleset.tolerance_reason, lang))]


def _policy(policy: str, lang: str) -> str:
    key = "word.policy." + policy
    return say(key, lang) if key in BOOK else policy


def _spec_lines(spec, lang: str = "en") -> list[str]:
    def own(field: str, english: str) -> str:  # the rule's own words, Chinese from the phrasebook
        key = f"spec.{spec.code}.{field}"
        return say(key, lang) if lang == "zh" and key in BOOK else english

    unit = _word("unit", spec.unit, lang)
    params = {**spec.params, **spec.optional}.items()
    return ["", say("rules.head", lang, spec.code, _word("family", spec.family, lang), own("summary", spec.summary)),
            say("rules.measures", lang, own("measures", spec.measures), unit,
                say("rules.at-most" if spec.comparison == MAX else "rules.at-least", lang), f"{spec.precision:g}",
                say("rules.needs-simulation", lang) if spec.needs_simulation else ""),
            say("rules.limit", lang, own("lookup", spec.lookup)),
            say("rules.parameters", lang, ", ".join(say("rules.parameter", lang, k, _word("kind", t, lang))
                                                    for k, t in params))]


def state_key(params: dict, speed_rule: bool = False) -> str:
    """The phrasebook's id of a rule's state in a ruleset: enabled, switched off (not checked)
    or, for a simulation rule (``speed_rule``), switched off but run where a vehicle is given
    (``aligncheck rules`` and ``aligncheck rulesets`` say it alike)."""
    if params.get("enabled", True):
        return "rules.enabled"
    return "rules.switched-off-speed" if speed_rule else "rules.switched-off"


def _values_lines(rc, ruleset, lang: str = "en", speed_rule: bool = False) -> list[str]:
    """A rule's state and values under ``ruleset``. A rule the ruleset switches off says so: not
    checked, its values not applied; a simulation rule (``speed_rule``) runs all the same where
    a vehicle is given (``--vehicle``)."""
    state = state_key(rc.params, speed_rule)
    words = say(state, lang) + (say("rules.not-applied", lang) if state == "rules.switched-off" else "")
    lines = [say("rules.state", lang, words,
                 _word("severity", rc.params["severity"], lang), ruleset.text(rc.params["clause"], lang))]
    speeds = {str(v) for v in ruleset.speeds_kmh}
    for key, value in rc.params.items():
        if key not in ("severity", "clause", "enabled"):
            shown = ruleset.text(value, lang) if isinstance(value, str) else _value_text(_at_speeds(value, speeds), lang)
            if lang == "zh" and key.endswith("_severity") and f"severity.{value}" in BOOK:  # the file's word glossed
                shown = say("rules.policy-gloss", lang, value, say(f"severity.{value}", lang))
            lines.append(say("rules.value", lang, key, shown))
    # The speeds whose values are a parent ruleset's column of another speed, and why.
    for speed, (src, parent, keys) in getattr(ruleset, "borrowed", {}).get(rc.code, {}).items():
        why = say("rules.borrowed-why", lang, ruleset.text(ruleset.column_reason, lang)) if ruleset.column_reason \
            else say("rules.borrowed-none", lang, parent, speed)
        lines.append(say("rules.borrowed", lang, speed, parent, src, ", ".join(keys), why))
    return lines


def _at_speeds(value, speeds: set[str]):
    """A parameter's value as shown: a speed table only at the ruleset's ``speeds``."""
    if isinstance(value, dict) and set(value) >= speeds:
        return {k: v for k, v in value.items() if k in speeds}
    return value


def describe_lines(specs, ruleset=None, lang: str = "en") -> list[str]:
    """Every rule's lines after the principles; with a ruleset, its policies and the values of
    the rules it has (those it has not are left out); in ``lang``."""
    head = [say(key, lang) for key in PRINCIPLES]
    if ruleset is None:
        return head + [line for spec in specs for line in _spec_lines(spec, lang)]
    lines = head + _ruleset_lines(ruleset, lang)
    off = []
    for spec in specs:
        rc = ruleset.rules.get(spec.code)
        if rc is not None:
            lines += _spec_lines(spec, lang) + _values_lines(rc, ruleset, lang, spec.needs_simulation)
            if not rc.params.get("enabled", True):
                off.append(spec.code)
    if off:  # what a reviewer reads this ruleset does not check, in one place
        lines += ["", say("rules.off-list", lang, ruleset.name, ", ".join(off))]
    return lines
