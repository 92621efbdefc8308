"""Speed rules from the climb simulation: ideal (IVL) and maximum (MVL) velocity loss.

The paper defines the IVL (10 km/h, travellers' comfort and efficiency) and the MVL (50 % of
the operating speed, safety). Here they are judged on the simulated speed of the real vehicle
along the real profile, in each direction of travel: the measured value is the speed lost
below the operating speed, the limit the loss the rule allows.
"""

from __future__ import annotations

from collections.abc import Iterator

from ..hermite import crossing
from ..model import SpeedTrace
from .phrases import Phrase
from .spec import FLOAT, MAX, Context, Measurement, RuleSpec, Tier
from .spec import SPEED, SPEED_FRACTION  # the parameters' ranges


def stretches_below(trace: SpeedTrace, threshold_kmh: float) -> list[tuple[float, float, float, float | None]]:
    """Stretches where the speed is below a threshold: (first, last station [m], min speed, where).

    A stretch begins and ends where the speed crosses the threshold: on the integrator's own
    solution, the root of the step's cubic Hermite interpolant (its dense output, the trace's
    ``slopes_kmh_per_m``: ``hermite.crossing``), so that the stations are those of the
    simulated motion, not of a straight line between samples up to 50 m apart; linear between
    samples only for a trace without slopes. The lowest speed is a sample's: the integrator
    puts one where the speed turns within a step.
    """
    out = []
    xs, vs, slopes = trace.station_m, trace.speed_kmh, trace.slopes_kmh_per_m
    dense = len(slopes) == len(xs) - 1

    def crossed(i: int) -> float:
        """The station [m] where the speed crosses the threshold between samples i-1 and i."""
        x0, x1, v0, v1 = xs[i - 1], xs[i], vs[i - 1], vs[i]
        h = abs(x1 - x0)
        if dense and h > 0.0:
            k0, k1 = slopes[i - 1]
            f = crossing(v0, v1, k0, k1, h, threshold_kmh)
        else:
            f = (threshold_kmh - v0) / (v1 - v0)
        return x0 + f * (x1 - x0)

    start = None
    vmin, at = float("inf"), None
    for i in range(len(xs)):
        below = vs[i] < threshold_kmh
        if below and start is None:
            start = xs[0] if i == 0 else crossed(i)
            vmin, at = float("inf"), None
        if below and vs[i] < vmin:
            vmin, at = vs[i], xs[i]
        if not below and start is not None:
            out.append((start, crossed(i), vmin, at))
            start = None
    if start is not None:
        out.append((start, xs[-1], vmin, at))
    return out


def allowed_loss_kmh(code: str, speed_kmh: float, p: dict) -> float:
    """The speed loss [km/h] a speed rule allows at an operating speed [km/h]."""
    return p["ivl_kmh"] if code == "IVL" else speed_kmh * p["mvl_fraction"]


def _losses(spec: RuleSpec, ctx: Context, p: dict, what: Phrase) -> Iterator[Measurement]:
    allowed = allowed_loss_kmh(spec.code, ctx.speed_kmh, p)
    for t in ctx.traces:
        # The stretches below the threshold with the slack: a loss that is the allowed loss at
        # its precision is not one.
        threshold = t.entry_speed_kmh - allowed - spec.slack(allowed, ctx.tolerance)
        for a, b, vmin, at in stretches_below(t, threshold):
            stall = Phrase("stall", (ctx.stationing.show(t.stalled_at_m),)) if t.stalled_at_m is not None else ""
            yield Measurement(min(a, b), max(a, b), t.entry_speed_kmh - vmin, (Tier(allowed),),
                              {"vehicle": t.vehicle, "direction": Phrase(t.direction), "min_speed": f"{vmin:.1f}",
                               "at": ctx.stationing.show(a if at is None else at), "what": what, "stall": stall}, t.direction)


def measure_ivl(ctx: Context, p: dict) -> Iterator[Measurement]:
    return _losses(IVL, ctx, p, Phrase("ivl", (p["ivl_kmh"],)))


def measure_mvl(ctx: Context, p: dict) -> Iterator[Measurement]:
    return _losses(MVL, ctx, p, Phrase("mvl", (100 * p["mvl_fraction"], ctx.speed_kmh)))


IVL = RuleSpec(
    code="IVL", family="speed", summary="Ideal velocity loss: the simulated speed falls more than ivl_kmh below the operating speed",
    measures="simulated speed loss below the operating speed", unit="km/h", comparison=MAX, func=measure_ivl, params={"ivl_kmh": FLOAT},
    lookup="one value for every speed", decimals=1, needs_simulation=True,
    ranges={"ivl_kmh": SPEED})

MVL = RuleSpec(
    code="MVL", family="speed", summary="Maximum velocity loss: the simulated speed falls below (1 − mvl_fraction) of the operating speed",
    measures="simulated speed loss below the operating speed", unit="km/h", comparison=MAX, func=measure_mvl, params={"mvl_fraction": FLOAT},
    lookup="a fraction of the operating speed", decimals=1, needs_simulation=True,
    ranges={"mvl_fraction": SPEED_FRACTION})


def thresholds_kmh(specs: dict, ruleset, speed_kmh: float) -> dict[str, float]:
    """The speed [km/h] below which each simulation rule of a ruleset reports (chart lines)."""
    return {code: speed_kmh - allowed_loss_kmh(code, speed_kmh, rc.params)
            for code, rc in ruleset.rules.items() if specs[code].family == "speed"}
