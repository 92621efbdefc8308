"""Traction energy of a simulated run: the work of the force at the wheels along the trace.

The integrator (``climb.integrator``) gives the speed along the profile; this module turns it
into energy after the run, with the same forces (eqs. 1-4 of the paper, through
``encoding.Coefficients``), so a run costs no more than before when nobody asks for energy.

Along a stretch held at the operating speed the wheel force is the resistance at that speed
(the driver holds it with less power, or brakes downhill); on a piece the resistance is a
quadratic in the distance (``encoding.PieceTerms``), so its work is integrated exactly, split
where the force changes sign (traction above, braking below). Along a stretch at full power
the force is eq. (1)'s min(3600·P_e·η/V, F_max), integrated between the trace's samples by the
trapezoidal rule (the samples are at most ``Settings.max_step_m`` apart and the speed changes
smoothly between them: the rule's error is below 0.1 % of the stretch's work).

Energy at the power source (P_e's side of the drivetrain) [1]_:

    E = W⁺ / η_T − r · W⁻

W⁺ the traction work and W⁻ the braking work at the wheels (both ≥ 0), η_T the transmission
efficiency (the paper's eq. 1), r the vehicle's ``regen_fraction`` (the share of the wheels'
braking energy returned to the source, drivetrain losses included; 0 for a diesel truck).

References
----------
.. [1] T. D. Gillespie, *Fundamentals of Vehicle Dynamics*, SAE 1992, ch. 2 (acceleration
   performance: the tractive force and the driveline efficiency between engine and wheels); the
   work W = ∫F ds is elementary mechanics.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence
from itertools import pairwise

from ..model import Piece, SpeedTrace, Vehicle
from .encoding import Coefficients, coefficients

J_PER_KWH = 3.6e6  # unit conversion, not a model parameter


def source_energy_kwh(traction_j: float, braking_j: float, eta: float,
                      regen_fraction: float) -> float:
    r"""Energy drawn from the power source for the wheels' work [1]_.

    .. math:: E = \frac{W^+}{\eta_T} - r \, W^-

    Parameters
    ----------
    traction_j : float
        Traction work at the wheels W⁺ (≥ 0). [J]
    braking_j : float
        Braking work at the wheels W⁻ (≥ 0). [J]
    eta : float
        Transmission efficiency η_T. [-]
    regen_fraction : float
        Share r of the braking work returned to the source. [-]

    Returns
    -------
    float
        E, negative where more is returned than drawn. [kWh]

    References
    ----------
    .. [1] Gillespie, *Fundamentals of Vehicle Dynamics* (1992), ch. 2: driveline efficiency.
    """
    return (traction_j / eta - regen_fraction * braking_j) / J_PER_KWH


def held_force_coefficients(c: Coefficients, pc: Piece, sign: float,
                            speed_kmh: float) -> tuple[float, float, float]:
    r"""The wheel force at a held speed along a piece as c0 + c1·d + c2·d², d [m] from the
    piece's start in stations: the resistance of eqs. (2)-(4) of [1]_ with V fixed.

    .. math:: R(d) = a V^2 (1 - \xi z(d)) + r_0 + r_1 V + s\,g_s\,(g_0 + k d),
              \quad z(d) = z_0 + g_0 d + \tfrac{k}{2} d^2

    Parameters
    ----------
    c : Coefficients
        The vehicle's force terms (``encoding.coefficients``).
    pc : Piece
        The grade-line piece (z0 [m], g0 [fraction], k [1/m]).
    sign : float
        +1 travelling forward (stations increasing), −1 reverse. [-]
    speed_kmh : float
        The held speed V. [km/h]

    Returns
    -------
    tuple of float
        (c0 [N], c1 [N/m], c2 [N/m²]).

    References
    ----------
    .. [1] The scenic-road paper (:data:`alignment_check.climb.equations.PAPER`),
       section 3, eqs. (2)-(4).
    """
    air = c.air_term * speed_kmh * speed_kmh
    gs = c.grade_term_n * sign
    c0 = air * (1.0 - c.xi * pc.z0_m) + c.roll0_n + c.roll1 * speed_kmh + gs * pc.g0
    c1 = -air * c.xi * pc.g0 + gs * pc.k_per_m
    c2 = -0.5 * air * c.xi * pc.k_per_m
    return c0, c1, c2


def split_work_j(c0: float, c1: float, c2: float, d_lo: float, d_hi: float) -> tuple[float, float]:
    r"""The work of a force c0 + c1·d + c2·d² over [d_lo, d_hi], split by the force's sign.

    .. math:: W^+ = \int \max(F, 0)\,\mathrm{d}d, \qquad W^- = \int \max(-F, 0)\,\mathrm{d}d

    Exact: where the force changes sign within the interval, it is cut at the quadratic's roots.

    Parameters
    ----------
    c0, c1, c2 : float
        The force's coefficients. [N], [N/m], [N/m²]
    d_lo, d_hi : float
        The interval, d_lo ≤ d_hi. [m]

    Returns
    -------
    tuple of float
        (W⁺, W⁻), both ≥ 0. [J]
    """
    f_lo, f_hi = c0 + d_lo * (c1 + c2 * d_lo), c0 + d_hi * (c1 + c2 * d_hi)
    vertex = -0.5 * c1 / c2 if c2 != 0.0 else d_lo
    one_sign = f_lo * f_hi > 0.0 and not (
        d_lo < vertex < d_hi and (c0 + vertex * (c1 + c2 * vertex)) * f_lo <= 0.0)
    if one_sign:  # the common case: no sign change within (a held stretch on one grade)
        w = _integral(c0, c1, c2, d_lo, d_hi)
        return (w, 0.0) if f_lo > 0.0 else (0.0, -w)
    cuts = sorted([d_lo, *(r for r in _roots(c0, c1, c2) if d_lo < r < d_hi), d_hi])
    plus = minus = 0.0
    for a, b in pairwise(cuts):
        w = _integral(c0, c1, c2, a, b)
        if w >= 0.0:
            plus += w
        else:
            minus -= w
    return plus, minus


def _integral(c0: float, c1: float, c2: float, a: float, b: float) -> float:
    """∫ (c0 + c1·d + c2·d²) dd from a to b."""
    return c0 * (b - a) + 0.5 * c1 * (b * b - a * a) + c2 * (b * b * b - a * a * a) / 3.0


def _roots(c0: float, c1: float, c2: float) -> tuple[float, ...]:
    if c2 == 0.0:
        return (-c0 / c1,) if c1 != 0.0 else ()
    disc = c1 * c1 - 4.0 * c2 * c0
    if disc < 0.0:
        return ()
    q = -0.5 * (c1 + math.copysign(math.sqrt(disc), c1))
    return (q / c2, c0 / q) if q != 0.0 else (0.0,)


def full_power_force_n(c: Coefficients, speed_kmh: float) -> float:
    r"""The wheel force at full power, eq. (1) of [1]_.

    .. math:: F = \min\!\left(\frac{3600\,P_e\,\eta_T}{V}, F_{max}\right)

    Parameters
    ----------
    c : Coefficients
        The vehicle's force terms.
    speed_kmh : float
        Speed V (at least 1e-6). [km/h]

    Returns
    -------
    float
        F. [N]

    References
    ----------
    .. [1] The scenic-road paper (:data:`alignment_check.climb.equations.PAPER`),
       section 3, eq. (1).
    """
    return min(c.power_term / max(speed_kmh, 1e-6), c.traction_max_n)


def wheel_work_j(trace: SpeedTrace, pieces: Sequence[Piece], v: Vehicle) -> tuple[float, float]:
    """Traction and braking work at the wheels along a run [J] (see the module docstring).

    Parameters
    ----------
    trace : SpeedTrace
        The run (``climb.simulate`` on ``pieces``).
    pieces : sequence of Piece
        The grade line the run was simulated on, stations ascending.
    v : Vehicle
        The vehicle of the run.

    Returns
    -------
    tuple of float
        (W⁺, W⁻), both ≥ 0. [J]
    """
    c = coefficients(v)
    sign = 1.0 if trace.direction == "forward" else -1.0
    starts = [pc.start_m for pc in pieces]
    xs, vs, target = trace.station_m, trace.speed_kmh, trace.entry_speed_kmh
    pt, fmax = c.power_term, c.traction_max_n  # full_power_force_n written out: once per sample
    plus = minus = 0.0
    f0 = min(pt / max(vs[0], 1e-6), fmax)
    for i in range(len(xs) - 1):
        x0, x1, v0, v1 = xs[i], xs[i + 1], vs[i], vs[i + 1]
        f1 = pt / (1e-6 if 1e-6 > v1 else v1)  # min(pt / max(v1, 1e-6), fmax), no calls
        if fmax < f1:
            f1 = fmax
        if x0 != x1:
            if v0 == target and v1 == target:
                lo, hi = x1 if x1 < x0 else x0, x1 if x1 > x0 else x0  # min(x0, x1), max(x0, x1)
                p, m = _held_work_j(c, pieces, starts, lo, hi, sign, target)
                plus += p
                minus += m
            else:  # full power: trapezoidal rule between the samples
                plus += 0.5 * (f0 + f1) * abs(x1 - x0)
        f0 = f1
    return plus, minus


def _held_work_j(c: Coefficients, pieces: Sequence[Piece], starts: list[float], lo: float,
                 hi: float, sign: float, speed_kmh: float) -> tuple[float, float]:
    """The work of the resistance at ``speed_kmh`` between stations lo < hi, piece by piece.

    :func:`held_force_coefficients` and :func:`split_work_j`'s one-sign case written out, locals
    only: a held run of a long road crosses hundreds of pieces (the same numbers, tested)."""
    air = c.air_term * speed_kmh * speed_kmh
    axi, gs = air * c.xi, c.grade_term_n * sign
    base = air + c.roll0_n + c.roll1 * speed_kmh
    plus = minus = 0.0
    for j in range(max(bisect.bisect_right(starts, lo) - 1, 0), len(pieces)):
        start, end, z0, g0, k = pieces[j]
        if start >= hi:
            break
        a = lo - start
        if 0.0 > a:  # max(lo - start, 0.0), min(end, hi): no calls a piece
            a = 0.0
        b = (hi if hi < end else end) - start
        if b <= a:
            continue
        c0, c1, c2 = base - axi * z0 + gs * g0, gs * k - axi * g0, -0.5 * axi * k
        f_a, f_b = c0 + a * (c1 + c2 * a), c0 + b * (c1 + c2 * b)
        if f_a * f_b > 0.0 and (c2 == 0.0 or not a < -0.5 * c1 / c2 < b):
            w = c0 * (b - a) + 0.5 * c1 * (b * b - a * a) + c2 * (b * b * b - a * a * a) / 3.0
            if f_a > 0.0:
                plus += w
            else:
                minus -= w
        else:  # the force may change sign within the piece: cut at its roots
            p, m = split_work_j(c0, c1, c2, a, b)
            plus += p
            minus += m
    return plus, minus


def traction_energy_kwh(trace: SpeedTrace, pieces: Sequence[Piece], v: Vehicle) -> float:
    """The run's energy at the power source [kWh]: :func:`wheel_work_j` through
    :func:`source_energy_kwh` with the vehicle's η_T and ``regen_fraction``."""
    plus, minus = wheel_work_j(trace, pieces, v)
    return source_energy_kwh(plus, minus, v.eta, v.regen_fraction)
