"""The climb along a profile: the paper's driver (eq. 7) integrated in distance, as an explicit
state machine.

States (one function each, returning the next state):

* ``PIECE``: onto the next grade-line piece (a run of pieces held at the operating speed from
  end to end is passed over in one go); ``DONE`` after the last.
* ``HOLD``: at the operating speed, held (less power, or brakes downhill) for as long as full
  power suffices: the end is a root (``encoding.hold_end``), no integration.
* ``FULL``: full power, integrated with an embedded Bogacki-Shampine 3(2) scheme whose error is
  controlled (``Settings.atol_kmh``), until the speed is back at the operating speed (``HOLD``;
  the crossing is located within the step), the piece ends (``PIECE``) or the speed falls
  below ``Settings.stall_kmh`` (``STALLED``, final).

Departure from the paper: eq. (7) is explicit Euler in time; here the motion is integrated in
distance, piece by piece, so that a grade change or a vertical curve is met exactly where it
is, and the driver's switches (holding, reaching the speed again) are events rather than
stepped over, so the steps see a smooth right-hand side. Where the speed turns within a step
(the bottom of a dip) a sample is put there, so the lowest speed is not missed. Convergence and
agreement with an independent reference are tested (``tests/test_climb.py``).
"""

from __future__ import annotations

from ..frozen import dataclass, field
from enum import Enum
from ..frozen import NamedTuple
from collections.abc import Callable

from ..hermite import crossing, extremum, slope_at
from ..model import Piece, SpeedTrace, Vehicle
from .encoding import Coefficients, PieceTerms, coefficients, hold_end, hold_force_n, piece_rhs, road_terms



class State(Enum):
    """The integrator's states (one function each, :data:`_STATES`)."""

    PIECE = "piece"
    HOLD = "hold"
    FULL = "full power"
    STALLED = "stalled"
    DONE = "done"


PIECE, HOLD, FULL, STALLED, DONE = State.PIECE, State.HOLD, State.FULL, State.STALLED, State.DONE

# Bogacki-Shampine 3(2) (Bogacki & Shampine 1989): stages at 0, 1/2, 3/4 and 1 of the step,
# the 3rd-order solution, and the weights of its difference from the embedded 2nd-order one.
# The last stage is the next step's first (FSAL). Third order is enough: steps are capped at
# ``max_step_m`` for the trace's sake, and at that length a 5th-order step was far more
# accurate than asked, at twice the evaluations.
_B3 = (2 / 9, 1 / 3, 4 / 9)
_E3 = (2 / 9 - 7 / 24, 1 / 3 - 1 / 4, 4 / 9 - 1 / 3, -1 / 8)
_EPS_M = 1e-9    # a station within this of a piece's end is at it [m]
_EPS_KMH = 1e-9  # a speed within this below the target is at it [km/h]


@dataclass(frozen=True)
class Settings:
    """Integrator settings: absolute speed tolerance per step [km/h], largest step [m] (the
    trace's resolution), the speed [km/h] taken as a stall."""

    atol_kmh: float = 1e-3
    max_step_m: float = 50.0
    stall_kmh: float = 1.0


class _Road(NamedTuple):
    """What stays fixed during one run: the pieces in the order travelled, their lengths, the
    vehicle's coefficients and, per piece, where holding would end when entered at the target."""

    order: tuple[Piece, ...]
    lengths: list[float]
    terms: list[PieceTerms]
    entered: list[float]
    sign: float
    coeffs: Coefficients
    target_kmh: float
    force: tuple[float, float]
    settings: Settings


@dataclass(slots=True)
class _Run:
    """The state of one run: the trace so far (its samples, and the speed's slopes at the two
    ends of each interval between them: the steps' dense output), the speed, the step size the
    error control asks for, and where on the current piece (``j - 1``) the vehicle is."""

    stations: list[float]
    speeds: list[float]
    slopes: list[tuple[float, float]]
    V: float
    h: float = 1.0
    j: int = 0
    s: float = 0.0
    length: float = 0.0
    x0: float = 0.0
    x1: float = 0.0
    d0: float = 0.0
    k1: float | None = None
    rhs: Callable[[float, float], float] | None = field(default=None, repr=False)


def simulate(pieces: tuple[Piece, ...], v: Vehicle, speed_kmh: float, direction: str = "forward",
             settings: Settings = Settings()) -> SpeedTrace:
    """Speed along the profile in one direction, entering at the operating speed.

    ``pieces`` is the grade line (``geometry.build``); reverse travel runs from the last
    station to the first, where every grade changes sign. The trace has a sample at every step,
    where the speed turns within a step (its lowest point in a dip), and at both ends of every
    stretch held at the operating speed (the speed is constant between).
    """
    road = _road(pieces, v, float(speed_kmh), direction, settings)
    first = road.order[0]
    run = _Run([first.start_m if road.sign > 0 else first.end_m], [road.target_kmh], [], road.target_kmh)
    state = PIECE
    while state is not DONE and state is not STALLED:
        state = _STATES[state](road, run)
    return SpeedTrace(v.name, direction, road.target_kmh, tuple(run.stations), tuple(run.speeds),
                      stalled_at_m=run.stations[-1] if state is STALLED else None,
                      slopes_kmh_per_m=tuple(run.slopes))


def _road(pieces: tuple[Piece, ...], v: Vehicle, target: float, direction: str, settings: Settings) -> _Road:
    if direction not in ("forward", "reverse"):
        raise ValueError(direction)
    sign = 1.0 if direction == "forward" else -1.0
    order = pieces if sign > 0 else tuple(reversed(pieces))
    c = coefficients(v)
    force = hold_force_n(c, target)
    lengths = [pc.end_m - pc.start_m for pc in order]
    terms = road_terms(c, order, sign)
    forward = sign > 0
    entered = [hold_end(t, force, 0.0 if forward else length, 0.0, length) for t, length in zip(terms, lengths)]
    return _Road(order, lengths, terms, entered, sign, c, target, force, settings)


def _next_piece(road: _Road, run: _Run) -> State:
    """``PIECE``: onto the next piece, past every piece held from end to end if at the target."""
    j = run.j
    if j >= len(road.order):
        return DONE
    at_target = run.V >= road.target_kmh - _EPS_KMH
    if at_target and road.entered[j] >= road.lengths[j]:
        return _past_held(road, run, j)
    pc = road.order[j]
    x0, x1 = (pc.start_m, pc.end_m) if road.sign > 0 else (pc.end_m, pc.start_m)
    run.j, run.length, run.x0, run.x1, run.d0 = j + 1, road.lengths[j], x0, x1, x0 - pc.start_m
    run.s, run.k1, run.rhs = 0.0, None, None
    return HOLD if at_target else FULL


def _past_held(road: _Road, run: _Run, j: int) -> State:
    """Past the run of pieces from ``j`` on that are held at the target from end to end, in
    one go: one held sample where it ends (``PIECE`` next)."""
    n, entered, lengths = len(road.order), road.entered, road.lengths
    while j < n and entered[j] >= lengths[j]:
        j += 1
    run.j, run.V = j, road.target_kmh
    last = road.order[j - 1]
    _held_sample(run, last.end_m if road.sign > 0 else last.start_m, run.V)
    return PIECE


def _hold(road: _Road, run: _Run) -> State:
    """``HOLD``: at the target until full power no longer suffices (``FULL``) or the piece ends."""
    if run.s >= run.length - _EPS_M:
        return PIECE
    run.V = road.target_kmh
    i = run.j - 1
    u = road.entered[i] if run.s == 0.0 else hold_end(road.terms[i], road.force, run.d0, run.s, run.length)
    if u <= run.s + _EPS_M:
        return FULL
    run.s = u
    _held_sample(run, run.x1 if u >= run.length - _EPS_M else run.x0 + road.sign * u, run.V)
    run.k1 = None
    return HOLD


def _full_power(road: _Road, run: _Run) -> State:
    """``FULL``: Bogacki-Shampine steps at full power until the target is reached again
    (``HOLD``), the piece ends (``PIECE``) or the vehicle stalls (``STALLED``).

    The step is cut to end on the piece's end; ``h`` keeps the size the error control asked
    for, so the next piece does not start from the cut step. Stages written out, locals only:
    this is the hot loop of a batch."""
    if run.rhs is None:
        run.rhs = piece_rhs(road.coeffs, road.terms[run.j - 1], road.target_kmh, run.d0, hold=False)
    rhs, s, V, h, k1, length = run.rhs, run.s, run.V, run.h, run.k1, run.length
    target, atol, hmax, stall = road.target_kmh, road.settings.atol_kmh, road.settings.max_step_m, road.settings.stall_kmh
    stations, speeds, slopes, x0, sign = run.stations, run.speeds, run.slopes, run.x0, road.sign
    b1, b2, b3 = _B3
    e1, e2, e3, e4 = _E3
    while s < length - _EPS_M:
        if k1 is None:
            k1 = rhs(s, V)
        h = h_asked = hmax if hmax < h else h  # min(h, hmax), min(h, length - s): no calls
        if length - s < h:
            h = length - s
        k2 = rhs(s + 0.5 * h, V + 0.5 * h * k1)
        k3 = rhs(s + 0.75 * h, V + 0.75 * h * k2)
        V_next = V + h * (b1 * k1 + b2 * k2 + b3 * k3)
        k4 = rhs(s + h, V_next)
        err = abs(h * (e1 * k1 + e2 * k2 + e3 * k3 + e4 * k4))
        accepted = err <= atol or h < 1e-6
        if accepted:
            theta, kept = 1.0, h  # the step kept: all of it, unless the target is reached within
            # The target is reached within the step where the speed ends at or above it, or
            # where it rises through it and falls back below within the step (the speed turns:
            # the driver holds the target there, the full-power solution would pass it).
            peak = 1.0
            if V_next < target and V < target - _EPS_KMH and k1 > 0.0 > k4:
                t_peak, v_peak = extremum(V, V_next, k1, k4, h)
                peak = t_peak if v_peak >= target else 1.0
            if (V_next >= target or peak < 1.0) and V < target - _EPS_KMH:
                theta = crossing(V, V_next, k1, k4, h, target, peak)
                if theta < 0.999 and theta * h > 1e-3:
                    # Back up to the operating speed within the step (the full-power solution
                    # would go on above it): the step is redone to end about where it is
                    # reached, then the interpolant places the point within that short step.
                    h *= theta * (1.0 + 1e-6)
                    continue
                kept = theta * h
            # the interval's slope at its start, and at its end (the step's end, or where within
            # it the operating speed is reached)
            k_start, k_end = k1, k4 if theta == 1.0 else slope_at(V, V_next, k1, k4, h, theta)
            if (k1 < 0.0) != (k4 < 0.0):
                # The bottom of a dip can lie in the very step that recovers the operating
                # speed (a short crest between two held stretches): sampled too.
                if _turn_sample(road, run, s, V, V_next, k1, k4, h, upto=theta):
                    k_start = 0.0
            s += kept
            V, k1 = (V_next, k4) if V_next < target and theta == 1.0 else (target, None)
            stations.append(x0 + sign * s)
            speeds.append(V)
            slopes.append((k_start, k_end))
            if V < stall:
                return STALLED
        # The next step size from this step's error estimate (3rd order: the cube root), within a
        # factor 0.2-5 of this one; after a step cut short by the piece's end and accepted, at
        # least the size asked for before the cut. (Inline: a call a step.)
        fac = 0.9 * (atol / err) ** (1.0 / 3.0) if err > 0 else 5.0
        grown = h * (5.0 if fac > 5.0 else (0.2 if fac < 0.2 else fac))
        h = (h_asked if h_asked > grown else grown) if h < h_asked and err <= atol else grown
        if accepted and V >= target - _EPS_KMH:
            run.s, run.V, run.h, run.k1 = s, V, h, k1
            return HOLD
    run.s, run.V, run.h, run.k1 = s, V, h, k1
    return PIECE


def _turn_sample(road: _Road, run: _Run, s: float, V: float, V_next: float, k0: float, k1: float, h: float,
                 upto: float = 1.0) -> bool:
    """Where the speed turns within an accepted step (the bottom of a dip on a crest curve, say),
    a sample there: else the trace, the rules and the lowest speed would see only the step's
    ends, up to tenths of a km/h off. Called where the end slopes differ in sign; ``upto``: the
    fraction of the step the run keeps (a step that ends where the operating speed is reached).
    The interval up to it ends with slope 0 (the interpolant turns there), as the one after it
    begins: the same cubic on both parts. Whether a sample was put."""
    theta, v_turn = extremum(V, V_next, k0, k1, h)
    if 1e-6 < theta < min(upto, 1.0) - 1e-6:
        run.stations.append(run.x0 + road.sign * (s + theta * h))
        run.speeds.append(min(v_turn, road.target_kmh))
        run.slopes.append((k0, 0.0))
        return True
    return False


_STATES: dict[State, Callable[[_Road, _Run], State]] = {PIECE: _next_piece, HOLD: _hold, FULL: _full_power}


def _held_sample(run: _Run, x: float, V: float) -> None:
    """The trace's sample at ``x``, held at V since the last: one sample at each end of a held
    stretch (the speed is constant between: slopes 0), so a held sample replaces a held one
    before it."""
    stations, speeds, slopes = run.stations, run.speeds, run.slopes
    if len(speeds) > 1 and speeds[-1] == V and speeds[-2] == V:
        stations[-1] = x
        slopes[-1] = (0.0, 0.0)
    else:
        stations.append(x)
        speeds.append(V)
        slopes.append((0.0, 0.0))
