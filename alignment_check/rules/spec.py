"""The rule contract: what a rule declares (:class:`RuleSpec`), what it sees (:class:`Context`)
and what it returns (:class:`Measurement`).

A rule measures; the engine (``rules.engine``) judges. A rule function returns one
:class:`Measurement` per place it looks at — a segment, a curve, a climb, a stretch of a speed
trace — with the measured value and the limit that applies there; the engine compares the two
with the ruleset's tolerance and the value's uncertainty and, where the limit is exceeded,
stamps code, severity and clause and words the message from the rule's template (the
phrasebook's ``finding.CODE``).

A rule may leave out a place whose value lies on the allowed side of every one of its bounds
(at most each bound for ``max``, at least each for ``min``): the engine passes such a place
without a look at its slack or uncertainty (``engine.findings``' first test), so it can never
be a finding, and most places of a batch are such. Where the rule's measurements serve
another caller (MLS's limits, ``suggest``), it returns them all.
"""

from __future__ import annotations

import math

from ..frozen import dataclass, field
from enum import StrEnum
from ..frozen import NamedTuple
from collections.abc import Callable, Iterable

from ..model import CrossFall, Geometry, PlanElement, SpeedTrace, Stationing
from .phrases import Phrase

# Parameter types a rule may declare.
class Kind(StrEnum):
    """The kinds of parameter a rule may declare (the ruleset validator checks each value
    against its kind; ``config.schema.KINDS``)."""

    FLOAT = "float"
    INT = "int"
    BOOL = "bool"
    STR = "str"
    FLOAT_LIST = "float_list"
    SPEED_TABLE = "speed_table"              # {"60" = 7.8, ...}
    SPEED_GRADE_TABLE = "speed_grade_table"  # {"60" = {"5" = 955, ...}, ...}


FLOAT, INT, BOOL, STR = Kind.FLOAT, Kind.INT, Kind.BOOL, Kind.STR
FLOAT_LIST, SPEED_TABLE, SPEED_GRADE_TABLE = Kind.FLOAT_LIST, Kind.SPEED_TABLE, Kind.SPEED_GRADE_TABLE

class Range(NamedTuple):
    """The values a numeric parameter may take (every number of it: a list's items, a speed
    table's entries): finite, above ``low`` (at least it where ``low_closed``) and at most
    ``high`` (below it where not ``high_closed``). The ruleset validator refuses any other value
    as the file's error (``ruleset._check_ranges``)."""

    low: float = 0.0
    low_closed: bool = False
    high: float = math.inf
    high_closed: bool = True

    def holds(self, value: float) -> bool:
        if not math.isfinite(value):
            return False
        above = value >= self.low if self.low_closed else value > self.low
        below = value <= self.high if self.high_closed else value < self.high
        return above and below


# The ranges by what a parameter is (each numeric parameter of a spec declares one in its
# ``ranges``; tests/test_ruleset.py checks that every one does).
#: a grade [%], a length or radius [m], a height above the road [m] (an eye, a headlight), a speed
#: or speed loss [km/h], a ratio or factor: above 0
POSITIVE = Range()
GRADE = LENGTH = HEIGHT = SPEED = RATIO = POSITIVE
#: may be 0 (none): an allowance or reduction of grade [%], a free grade [%], an object's height
#: [m] (on the road), an altitude [m], a length that may be none (a counter-grade, a window's least
#: height difference), a count
NON_NEGATIVE = Range(low_closed=True)
ALLOWANCE = ALTITUDE = COUNT = OBJECT_HEIGHT = NON_NEGATIVE
#: a fraction of a speed (MVL's bound): above 0, at most the whole speed
SPEED_FRACTION = Range(high=1.0)
#: a share of a distance that may be 0 (the sight table's rounding): 0 or more, below the whole
SHARE = Range(low_closed=True, high=1.0, high_closed=False)
#: a share in percent of a length (a vertical curve within its horizontal curve): above 0, at most 100
PERCENT_SHARE = Range(high=100.0)
#: a beam's angle above the vehicle's axis [°]: 0 or more, below a right angle
ANGLE = Range(low_closed=True, high=90.0, high_closed=False)
#: a JTG road class (``--road-class``): 1 to 4
ROAD_CLASS = Range(low=1.0, low_closed=True, high=4.0)


#: Keys every rule table has. ``enabled`` is optional (default true).
COMMON_PARAMS = {"severity": STR, "clause": STR, "source": STR}
OPTIONAL_COMMON = {"enabled": BOOL, "note": STR}


class Severity(StrEnum):
    """A finding's severity (the interface's words), most severe first."""

    ERROR = "error"
    WARNING = "warning"
    INFO = "info"


SEVERITIES = tuple(Severity)

#: The relative noise of the arithmetic on a value (a grade from two elevations' difference):
#: the least rounding a value has, however many digits its file writes.
FLOAT_NOISE = 1e-9

#: The comparisons a rule's limit can make: the value must stay at most (``max``) or at least
#: (``min``) the limit.


class Comparison(StrEnum):
    """How a rule compares its value with its limit: ``max``, the value must stay at most the
    limit; ``min``, at least."""

    MAX = "max"
    MIN = "min"


MAX, MIN = Comparison.MAX, Comparison.MIN


class Tier(NamedTuple):
    """One bound of a measurement: the ``bound`` in the rule's unit, the key of the rule table
    that holds its severity (``severity`` or ``general_severity``) and the word for it (a
    :class:`~.phrases.Phrase`)."""

    bound: float
    severity_key: str = "severity"
    word: object = Phrase("limit")


class Measurement(NamedTuple):
    """What a rule measured at one place.

    ``tiers`` are the bounds, strictest (the error bound) first. ``params`` are the values the
    message template needs beside ``value`` and ``limit`` (a dict, or a callable returning one:
    a rule need not word the places that pass). ``uncertainty`` [the rule's unit] is set where
    the value was fitted from sampled points. ``template`` picks a variant of the rule's
    message (``finding.CODE:template``; ``""``: the main one). ``rounding`` [the rule's unit]
    is how far the value may lie from the true one by the decimals the file writes (``rules.rounding``; None: unknown): the
    slack is at most that.
    """

    start_m: float
    end_m: float
    value: float
    tiers: tuple[Tier, ...]
    params: dict | Callable[[], dict]
    direction: str | None = None
    uncertainty: float | None = None
    template: str = ""
    #: False where the place may lie outside the rule's scope (AVG on a road whose class is not
    #: given): the engine reports what exceeds the limit as a note (``info``), never an error
    judged: bool = True
    #: (eye, object) stations [m] of the limiting sight line (the sight-distance rules)
    sight_line: tuple[float, float] | None = None
    #: the plan element's stretch [m] a plan-and-profile measurement is about
    plan_m: tuple[float, float] | None = None
    #: the rounding [same unit as the value] of what the file wrote, where the rule knows it
    rounding: float | None = None


@dataclass(frozen=True)
class Context:
    """What a rule sees of one profile.

    ``tolerance`` is the ruleset's ``limit_tolerance_fraction``: a value within that fraction
    of its limit is at the limit (the file's own rounding). ``stationing`` shows a station as drawn.
    """

    geometry: Geometry
    speed_kmh: float
    between_rows: str
    beyond_last_row: str
    tolerance: float
    traces: tuple[SpeedTrace, ...] = ()
    options: dict = field(default_factory=dict)
    stationing: Stationing = Stationing()
    #: the available sight distances (``sight.Run`` per kind and direction) where the pipeline
    #: computed them once for the rules and the report; None: the sight rules compute their own
    sight: tuple | None = None
    #: the horizontal alignment and the superelevation runs, where known (``Profile``)
    horizontal: tuple[PlanElement, ...] = ()
    superelevation: tuple[tuple[CrossFall, ...], ...] = ()
    #: the design truck's runs (the truck rules' evidence; empty where no truck was run)
    truck_traces: tuple[SpeedTrace, ...] = ()


@dataclass(frozen=True, kw_only=True)
class RuleSpec:
    """The single source of a rule's code, what it measures, its comparison and its words.

    ``measures``/``unit``: the quantity and its unit; ``comparison``: ``max`` (the value must
    stay at most the limit) or ``min`` (at least); ``decimals``: the decimals the values are
    shown with (more where needed to tell value and limit apart); ``precision``: the step the
    limits are stated in (a value exceeds its limit only by more than the smaller of half a
    step and the ruleset's tolerance fraction of the limit); ``lookup``: how the limit
    is found for a speed, in words (``aligncheck rules`` prints it); ``summaries``: the
    per-profile summaries the rule feeds (``passing_speed``: the highest tabulated speed
    without an error of this rule; ``longest_steep``: the longest slope with a length limit).
    Its words are the phrasebook's: ``finding.CODE`` and ``finding.CODE:variant`` (a
    measurement's ``template``), English and Chinese, filled with the measurement's params,
    ``value``, ``limit``, ``unit`` and ``word``.
    """

    code: str
    family: str
    summary: str
    measures: str
    unit: str
    comparison: str
    func: Callable[[Context, dict], Iterable[Measurement]]
    params: dict[str, str]
    lookup: str = ""
    decimals: int = 2
    #: the step the rule's limits are stated in (JTG: whole metres, 0.1 %): a value that lies
    #: within half a step of its limit is at it, up to the ruleset's tolerance fraction
    precision: float = 0.1
    optional: dict[str, str] = field(default_factory=dict)
    needs_simulation: bool = False
    #: the values each numeric parameter (``params``, ``optional``) may take
    ranges: dict[str, Range] = field(default_factory=dict)
    #: parameters taken from another rule of the same ruleset when the rule's table lacks them
    shared: dict[str, str] = field(default_factory=dict)
    summaries: tuple[str, ...] = ()
    #: what a finding is about: ``stretch`` (a segment, a climb, a stretch of a run) or ``curve``
    #: (a PVI's vertical curve: the grades table shows it on that PVI)
    about: str = "stretch"

    def slack(self, bound: float, tolerance: float, rounding: float | None = None) -> float:
        """How far a value may pass ``bound`` and still be at it [the rule's unit]: half the step
        the limits are stated in, at most the tolerance fraction of the bound, at most the
        value's own ``rounding`` where it is known."""
        flat = min(self.precision / 2, tolerance * abs(bound))
        if rounding is None:
            return flat
        # A file that writes every digit of its floats (…99999999983) is known no better than the
        # arithmetic on them: its rounding is at least FLOAT_NOISE of the bound.
        return min(flat, max(rounding, FLOAT_NOISE * abs(bound)))

    #: notes for the report (allowances asked for that do not apply, ...): ``(ctx, params) ->
    #: [Phrase | str]``, a Phrase worded in the report's language, a str as it is
    notes: Callable[[Context, dict], list] | None = None

    @property
    def symbol(self) -> str:
        """How a violation reads: ``value > limit`` for a maximum, ``value < limit`` for a minimum."""
        return ">" if self.comparison == MAX else "<"
