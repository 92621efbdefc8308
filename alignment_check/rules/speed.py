"""Speed rules from the climb simulation: ideal (IVL) and maximum (MVL) velocity loss.

The paper defines the IVL (10 km/h, travellers' comfort and efficiency) and the MVL (50 % of
the operating speed, safety). Here they are judged on the simulated speed of the real vehicle
along the real profile, in each direction of travel.
"""

from __future__ import annotations

from ..model import Finding, SpeedTrace
from . import FLOAT, Context, rule


def stretches_below(trace: SpeedTrace, threshold_kmh: float) -> list[tuple[float, float, float, float]]:
    """Stretches where the speed is below a threshold: (first, last station [m], min speed, where).

    Crossing stations are interpolated linearly between trace samples.
    """
    out = []
    xs, vs = trace.station_m, trace.speed_kmh
    start = None
    vmin, at = float("inf"), None
    for i in range(len(xs)):
        below = vs[i] < threshold_kmh
        if below and start is None:
            if i == 0:
                start = xs[0]
            else:
                f = (vs[i - 1] - threshold_kmh) / (vs[i - 1] - vs[i])
                start = xs[i - 1] + f * (xs[i] - xs[i - 1])
            vmin, at = float("inf"), None
        if below and vs[i] < vmin:
            vmin, at = vs[i], xs[i]
        if not below and start is not None:
            f = (threshold_kmh - vs[i - 1]) / (vs[i] - vs[i - 1])
            end = xs[i - 1] + f * (xs[i] - xs[i - 1])
            out.append((start, end, vmin, at))
            start = None
    if start is not None:
        out.append((start, xs[-1], vmin, at))
    return out


def _loss_findings(code: str, ctx: Context, p: dict, threshold: float, what: str) -> list[Finding]:
    out = []
    for t in ctx.traces:
        for a, b, vmin, at in stretches_below(t, threshold):
            lo, hi = min(a, b), max(a, b)
            stall = f"; the vehicle stalls at {ctx.k(t.stalled_at_m)}" if t.stalled_at_m is not None else ""
            out.append(Finding(code, p["severity"], lo, hi, t.entry_speed_kmh - vmin, t.entry_speed_kmh - threshold,
                               "km/h", p["clause"],
                               f"{t.vehicle} {t.direction}: speed falls to {vmin:.1f} km/h at {ctx.k(at)} "
                               f"(loss {t.entry_speed_kmh - vmin:.1f} km/h > {what}){stall}", t.direction))
    return out


#: The speed [km/h] below which each rule reports, at an operating speed [km/h], from its parameters.
THRESHOLDS_KMH = {"IVL": lambda speed_kmh, p: speed_kmh - p["ivl_kmh"],
                  "MVL": lambda speed_kmh, p: speed_kmh * (1 - p["mvl_fraction"])}


@rule("IVL", {"ivl_kmh": FLOAT}, needs_simulation=True)
def check_ivl(ctx: Context, p: dict) -> list[Finding]:
    """Ideal velocity loss: the simulated speed falls more than ``ivl_kmh`` [km/h] below the operating speed.

    Pass: the bus at 40 km/h slows to 32 km/h on a short 9 % ramp. Fail: it slows to 29 km/h.
    """
    return _loss_findings("IVL", ctx, p, THRESHOLDS_KMH["IVL"](ctx.speed_kmh, p), f"IVL {p['ivl_kmh']:g} km/h")


@rule("MVL", {"mvl_fraction": FLOAT}, needs_simulation=True)
def check_mvl(ctx: Context, p: dict) -> list[Finding]:
    """Maximum velocity loss: the speed falls below (1 − ``mvl_fraction``) of the operating speed.

    Pass: at 40 km/h the bus never drops below 20 km/h. Fail: it reaches 19 km/h on a long 12 % climb.
    """
    return _loss_findings("MVL", ctx, p, THRESHOLDS_KMH["MVL"](ctx.speed_kmh, p),
                          f"MVL {100 * p['mvl_fraction']:g} % of {ctx.speed_kmh:g} km/h")
