"""The paper's constant-power climb model, eqs. (1)-(7), and the integrator along a profile.

Pure functions, one per equation; speeds V in km/h, forces in N, masses in kg, power in kW,
grades as fractions. The integrator is separate from the equations.

Departures from the paper, and why:

* Eq. (5): the paper prints a = C_d·C_h·A/(77400·η) and b = C_r·c2·M/(367308·η), which do not
  follow from its own force equations (1)-(4): those give 21.15·3600 = 76140 and
  3.6e6/9.8066 ≈ 367099. The force equations are followed here (and eq. 5 is solved from them).
* Eq. (3) prints 9.8006 where eqs. (1) and (4) print 9.8066: 9.8066 (standard gravity) is used
  throughout; the vehicle file states it.
* Eq. (7) is explicit Euler in time; here the motion is integrated in distance with an
  embedded Bogacki-Shampine 3(2) scheme whose error is controlled (``atol_kmh``), so a grade
  change or a vertical curve is met exactly where it is. The driver's switches (holding the
  operating speed, reaching it again) are located as events rather than stepped over, so the
  steps see a smooth right-hand side. Convergence is tested.
* A rotating-mass factor δ multiplies M in eq. (6); δ = 1 reproduces the paper.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .model import Piece, SpeedTrace
from .vehicles import Vehicle

_KMH = 3.6  # km/h per m/s (unit conversion, not a model parameter)


# --- eqs. (1)-(6) -------------------------------------------------------------------------

def tractive_force_n(speed_kmh: float, power_kw: float, eta: float) -> float:
    """Driving force at constant power [N]: F_t = 3600·P_e·η_T / V. P_e [kW], V [km/h]."""
    return 3600.0 * power_kw * eta / speed_kmh  # Eq. (1)


def max_traction_n(drive_axle_mass_kg: float, mu: float, gravity_m_s2: float) -> float:
    """Adhesion limit of the driven axle [N]: F_max = g·M_ta·μ. M_ta [kg]."""
    return gravity_m_s2 * drive_axle_mass_kg * mu  # Eq. (1)


def driving_force_n(speed_kmh: float, v: Vehicle, power_kw: float | None = None) -> float:
    """Force at the wheels [N]: the smaller of eq. (1)'s power and adhesion limits."""
    p = v.power_kw if power_kw is None else power_kw
    return min(tractive_force_n(speed_kmh, p, v.eta), max_traction_n(v.drive_axle_mass_kg, v.mu, v.gravity_m_s2))


def altitude_factor(elevation_m: float, xi: float) -> float:
    """Air-density factor [-]: C_h = 1 − ξ·H. H [m], ξ [1/m]."""
    return 1.0 - xi * elevation_m  # Eq. (2)


def air_resistance_n(speed_kmh: float, cd: float, frontal_area_m2: float, ch: float, air_divisor: float) -> float:
    """Air resistance [N]: R_a = C_d·C_h·A·V² / 21.15. V [km/h], A [m²]."""
    return cd * ch * frontal_area_m2 * speed_kmh * speed_kmh / air_divisor  # Eq. (2)


def rolling_resistance_n(speed_kmh: float, mass_kg: float, cr: float, c1: float, c2: float,
                         gravity_m_s2: float) -> float:
    """Rolling resistance [N]: R_r = g·C_r·(c1 + c2·V)·M/1000. V [km/h], M [kg]."""
    return gravity_m_s2 * cr * (c1 + c2 * speed_kmh) * mass_kg / 1000.0  # Eq. (3)


def grade_resistance_n(mass_kg: float, grade: float, gravity_m_s2: float) -> float:
    """Grade resistance [N]: R_g = g·M·i (the paper's small-angle sin α ≈ i). i [fraction]."""
    return gravity_m_s2 * mass_kg * grade  # Eq. (4)


def resistance_n(speed_kmh: float, grade: float, elevation_m: float, v: Vehicle) -> float:
    """R = R_a + R_r + R_g [N] for a vehicle at V [km/h] on grade i at elevation H [m]."""
    ch = altitude_factor(elevation_m, v.xi)
    return (air_resistance_n(speed_kmh, v.cd, v.frontal_area_m2, ch, v.air_divisor)
            + rolling_resistance_n(speed_kmh, v.mass_kg, v.cr, v.c1, v.c2, v.gravity_m_s2)
            + grade_resistance_n(v.mass_kg, grade, v.gravity_m_s2))


def equilibrium_speed_kmh(grade: float, v: Vehicle, elevation_m: float = 0.0, power_kw: float | None = None,
                          upper_kmh: float = 400.0) -> float:
    """Steady speed on a long grade at full power [km/h]: F(V) = R_a + R_r + R_g.

    Eq. (5) written as forces (see the module note on its constants). F − R decreases with V,
    so the root is unique; 0.0 when even the adhesion limit cannot overcome the grade.
    """
    def f(speed):
        return driving_force_n(speed, v, power_kw) - resistance_n(speed, grade, elevation_m, v)  # Eq. (5)

    lo, hi = 1e-9, upper_kmh
    if f(lo) <= 0:
        return 0.0
    if f(hi) > 0:
        return hi
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(mid) > 0:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-12:
            break
    return 0.5 * (lo + hi)


def grade_for_equilibrium(speed_kmh: float, v: Vehicle, elevation_m: float = 0.0) -> float:
    """The grade [fraction] whose equilibrium speed is V: eq. (5) solved for i (MLS method)."""
    ch = altitude_factor(elevation_m, v.xi)
    rest = (air_resistance_n(speed_kmh, v.cd, v.frontal_area_m2, ch, v.air_divisor)
            + rolling_resistance_n(speed_kmh, v.mass_kg, v.cr, v.c1, v.c2, v.gravity_m_s2))
    return (driving_force_n(speed_kmh, v) - rest) / (v.gravity_m_s2 * v.mass_kg)  # Eq. (5)


def acceleration_m_s2(force_n: float, resistance: float, mass_kg: float, mass_factor: float = 1.0) -> float:
    """a = (F − R) / (δ·M) [m/s²]."""
    return (force_n - resistance) / (mass_factor * mass_kg)  # Eq. (6)


# --- the driver and the integrator --------------------------------------------------------

def speed_slope(speed_kmh: float, grade: float, elevation_m: float, v: Vehicle, target_kmh: float) -> float:
    """dV/ds [km/h per m] for the driver of the climb model.

    Holds the target speed wherever full power could exceed it (less power, or brakes
    downhill); below it, or where it cannot be held, full power P_e (eqs. 1, 6, 7 with
    dV/ds = (dV/dt)/(ds/dt)).
    """
    a = acceleration_m_s2(driving_force_n(speed_kmh, v), resistance_n(speed_kmh, grade, elevation_m, v),
                          v.mass_kg, v.mass_factor)
    if a >= 0.0 and speed_kmh >= target_kmh - 1e-9:
        return 0.0
    return _KMH * _KMH * a / speed_kmh  # Eq. (7) in distance: dV/ds = 3.6² a / V


@dataclass(frozen=True)
class Coefficients:
    """The vehicle's force terms as coefficients, read off the equation functions above.

    Each term is linear in its variable (R_r in V, R_a in C_h·V², R_g in i, F_t in 1/V), so
    evaluating each equation once at 1 (and 0) gives them exactly; the integrator then needs no
    function calls per step. :func:`_piece_rhs` is :func:`speed_slope` in this form (tested equal).
    """

    power_term: float      # F_t·V [N·km/h]        eq. (1)
    traction_max_n: float  # F_max [N]             eq. (1)
    air_term: float        # R_a / (C_h·V²)        eq. (2)
    xi: float              # ξ [1/m]               eq. (2)
    roll0_n: float         # R_r at V = 0 [N]      eq. (3)
    roll1: float           # dR_r/dV [N per km/h]  eq. (3)
    grade_term_n: float    # R_g / i [N]           eq. (4)
    inv_mass: float        # 3.6²/(δ·M)            eqs. (6), (7)


def coefficients(v: Vehicle) -> Coefficients:
    r0 = rolling_resistance_n(0.0, v.mass_kg, v.cr, v.c1, v.c2, v.gravity_m_s2)
    return Coefficients(
        power_term=tractive_force_n(1.0, v.power_kw, v.eta),
        traction_max_n=max_traction_n(v.drive_axle_mass_kg, v.mu, v.gravity_m_s2),
        air_term=air_resistance_n(1.0, v.cd, v.frontal_area_m2, 1.0, v.air_divisor),
        xi=v.xi,
        roll0_n=r0,
        roll1=rolling_resistance_n(1.0, v.mass_kg, v.cr, v.c1, v.c2, v.gravity_m_s2) - r0,
        grade_term_n=grade_resistance_n(v.mass_kg, 1.0, v.gravity_m_s2),
        inv_mass=_KMH * _KMH / (v.mass_factor * v.mass_kg),
    )


def _piece_rhs(c: Coefficients, target_kmh: float, g0: float, k: float, z0: float, d0: float, sign: float,
               hold: bool = True):
    """``slope`` along one piece as a function of (distance travelled s [m], V [km/h]): the
    grade and elevation of the piece folded in, so each Runge-Kutta stage is one call.

    ``hold=False``: full power everywhere, the smooth right-hand side the integrator steps
    with; it handles holding the target itself (``_hold_end``, ``_crossing``)."""
    pt, fmax, air, xi, r0, r1, gt, inv = (c.power_term, c.traction_max_n, c.air_term, c.xi, c.roll0_n, c.roll1,
                                          c.grade_term_n, c.inv_mass)
    held = target_kmh - 1e-9 if hold else math.inf
    half_k = 0.5 * k

    def rhs(s: float, V: float) -> float:
        if V < 1e-6:
            V = 1e-6
        d = d0 + sign * s  # distance from the piece's start, in stations
        f = pt / V
        if f > fmax:
            f = fmax
        a = f - (air * (1.0 - xi * (z0 + g0 * d + half_k * d * d)) * V * V + r0 + r1 * V + gt * sign * (g0 + k * d))
        if a >= 0.0 and V >= held:
            return 0.0
        return inv * a / V

    return rhs


def _hold_terms(c: Coefficients, target_kmh: float) -> tuple[float, float]:
    """At the target speed: full power less rolling resistance [N], and R_a/C_h [N] (eqs. 1-3)."""
    f = c.power_term / target_kmh
    if f > c.traction_max_n:
        f = c.traction_max_n
    return f - (c.roll0_n + c.roll1 * target_kmh), c.air_term * target_kmh * target_kmh


def _hold_end(c: Coefficients, target_kmh: float, pc: Piece, d0: float, sign: float, s: float,
              length: float, terms: tuple[float, float] | None = None) -> float:
    """How far along the piece [m travelled] the driver holds ``target_kmh`` from ``s``.

    Holding lasts while full power at the target speed is at least the resistance (the
    acceleration of :func:`speed_slope` at V = target is then ≥ 0 and it returns 0). That
    acceleration is a quadratic in the distance (the grade is linear along a piece and the
    elevation in C_h quadratic), so where it turns negative is a root: returns that root,
    ``s`` when it is negative already, or ``length`` when holding lasts to the piece's end.
    ``terms``: :func:`_hold_terms`, when the caller has them.
    """
    f, air = terms if terms is not None else _hold_terms(c, target_kmh)
    g0, k, gt, xi = pc.g0, pc.k_per_m, c.grade_term_n, c.xi
    # a(d) = f − air·(1 − ξ·(z0 + g0·d + k·d²/2)) − gt·sign·(g0 + k·d), d = d0 + sign·u (eqs. 1-4, 6)
    A = f - air * (1.0 - xi * pc.z0_m) - gt * sign * g0
    B = air * xi * g0 - gt * sign * k
    C = 0.5 * air * xi * k
    P, Q, R = A + B * d0 + C * d0 * d0, sign * (B + 2.0 * C * d0), C  # a(u) = P + Q·u + R·u²
    if P + s * (Q + R * s) < 0.0:
        return s
    # The common case first: a ≥ 0 at the end and, for a convex a, at its lowest point.
    if P + length * (Q + R * length) >= 0.0:
        low = -0.5 * Q / R if R > 0.0 else length
        if not s < low < length or P + low * (Q + R * low) >= 0.0:
            return length
    if R == 0.0:
        roots = (-P / Q,) if Q != 0.0 else ()
    else:
        disc = Q * Q - 4.0 * R * P
        if disc < 0.0:
            return length
        q = -0.5 * (Q + math.copysign(math.sqrt(disc), Q))
        roots = tuple(sorted((q / R, P / q))) if q != 0.0 else (0.0,)
    for r in roots:
        if r >= s - 1e-9 and Q + 2.0 * R * r < 0.0:  # falling through zero: holding ends here
            return min(max(r, s), length)
    return length


def _hermite(v0: float, v1: float, k0: float, k1: float, h: float) -> tuple[float, float, float]:
    """The cubic Hermite interpolant of a step (end speeds ``v0``, ``v1``, slopes ``k0``, ``k1``
    per m, length ``h`` [m]) as p(t) = v0 + c1·t + c2·t² + c3·t³, t the fraction of the step:
    returns (c1, c2, c3). Its error within the step is of 4th order, below the step's own."""
    return h * k0, 3.0 * (v1 - v0) - h * (2.0 * k0 + k1), 2.0 * (v0 - v1) + h * (k0 + k1)


def _crossing(v0: float, v1: float, k0: float, k1: float, h: float, target_kmh: float) -> float:
    """Where in a step [fraction] the speed rises through ``target_kmh``: the root of the step's
    Hermite interpolant (:func:`_hermite`).

    Newton's method from the straight-line guess, kept inside the bracket [0, 1] (where the
    interpolant is below, then at or above the target) by bisecting when a Newton step would
    leave it; to 1e-12 of the step. Over one step the interpolant is nearly straight, so two or
    three iterations do."""
    c1, c2, c3 = _hermite(v0, v1, k0, k1, h)
    lo, hi = 0.0, 1.0
    t = (target_kmh - v0) / (v1 - v0) if v1 > v0 else 0.5
    for _ in range(60):
        f = v0 + t * (c1 + t * (c2 + t * c3)) - target_kmh
        if f < 0.0:
            lo = t
        else:
            hi = t
        slope = c1 + t * (2.0 * c2 + 3.0 * t * c3)
        nxt = t - f / slope if slope > 0.0 else -1.0
        if not lo <= nxt <= hi:
            nxt = 0.5 * (lo + hi)
        done = abs(nxt - t) < 1e-12
        t = nxt
        if done:
            break
    return t


def _extremum(v0: float, v1: float, k0: float, k1: float, h: float) -> tuple[float, float]:
    """The lowest (or highest) speed within a step whose end slopes ``k0``, ``k1`` differ in
    sign: (fraction of the step, speed [km/h]), where the Hermite interpolant's slope is 0."""
    c1, c2, c3 = _hermite(v0, v1, k0, k1, h)
    # p'(t) = c1 + 2·c2·t + 3·c3·t², one root in (0, 1) since p'(0) and p'(1) differ in sign
    a, b = 3.0 * c3, 2.0 * c2
    if abs(a) < 1e-12 * (abs(b) + abs(c1)):
        t = -c1 / b
    else:
        disc = math.sqrt(max(b * b - 4.0 * a * c1, 0.0))
        q = -0.5 * (b + math.copysign(disc, b))
        roots = [r for r in ((q / a, c1 / q) if q != 0.0 else (-b / (2.0 * a),)) if 0.0 <= r <= 1.0]
        t = roots[0] if roots else (0.0 if abs(k0) < abs(k1) else 1.0)
    t = min(max(t, 0.0), 1.0)
    return t, v0 + t * (c1 + t * (c2 + t * c3))


def _held_sample(stations: list[float], speeds: list[float], x: float, V: float) -> None:
    """The trace's sample at ``x``, held at V since the last: one sample at each end of a held
    stretch (the speed is constant between), so a held sample replaces a held one before it."""
    if len(speeds) > 1 and speeds[-1] == V and speeds[-2] == V:
        stations[-1] = x
    else:
        stations.append(x)
        speeds.append(V)


# Bogacki-Shampine 3(2) (Bogacki & Shampine 1989): stages at 0, 1/2, 3/4 and 1 of the step,
# the 3rd-order solution, and the weights of its difference from the embedded 2nd-order one.
# The last stage is the next step's first (FSAL). Third order is enough: steps are capped at
# ``max_step_m`` for the trace's sake, and at that length a 5th-order step was far more
# accurate than asked, at twice the evaluations.
_B3 = (2 / 9, 1 / 3, 4 / 9)
_E3 = (2 / 9 - 7 / 24, 1 / 3 - 1 / 4, 4 / 9 - 1 / 3, -1 / 8)
b1, b2, b3 = _B3
e1, e2, e3, e4 = _E3


@dataclass(frozen=True)
class Settings:
    """Integrator settings: absolute speed tolerance per step [km/h], largest step [m] (the
    trace's resolution), the speed [km/h] taken as a stall."""

    atol_kmh: float = 1e-3
    max_step_m: float = 50.0
    stall_kmh: float = 1.0


def simulate(pieces: tuple[Piece, ...], v: Vehicle, speed_kmh: float, direction: str = "forward",
             settings: Settings = Settings()) -> SpeedTrace:
    """Speed along the profile in one direction, entering at the operating speed.

    ``pieces`` is the grade line (``segments.build``); reverse travel runs from the last
    station to the first, where every grade changes sign. Integrated piece by piece so that
    no step straddles a change of grade or curvature. The trace has a sample at every step, where
    the speed turns within a step (its lowest point in a dip), and at both ends of every stretch
    held at the operating speed (the speed is constant between).
    """
    if direction not in ("forward", "reverse"):
        raise ValueError(direction)
    sign = 1.0 if direction == "forward" else -1.0
    order = pieces if direction == "forward" else tuple(reversed(pieces))
    stations = [order[0].start_m if sign > 0 else order[0].end_m]
    speeds = [float(speed_kmh)]
    V = float(speed_kmh)
    h = 1.0
    coeffs = coefficients(v)
    target = float(speed_kmh)
    terms = _hold_terms(coeffs, target)
    atol, hmax = settings.atol_kmh, settings.max_step_m
    # Where holding the operating speed would end on each piece entered at it (its length:
    # the whole piece), so that a run of such pieces is passed over in one go.
    lengths = [pc.end_m - pc.start_m for pc in order]
    entered = [_hold_end(coeffs, target, pc, 0.0 if sign > 0 else length, sign, 0.0, length, terms)
               for pc, length in zip(order, lengths)]
    j, n = 0, len(order)
    while j < n:
        if V >= target - 1e-9 and entered[j] >= lengths[j]:
            while j < n and entered[j] >= lengths[j]:
                j += 1
            V = target
            last = order[j - 1]
            _held_sample(stations, speeds, last.end_m if sign > 0 else last.start_m, V)
            continue
        pc, length = order[j], lengths[j]
        j += 1
        x0, x1 = (pc.start_m, pc.end_m) if sign > 0 else (pc.end_m, pc.start_m)
        d0 = x0 - pc.start_m
        rhs = None
        k1 = None
        s = 0.0
        while s < length - 1e-9:
            if V >= target - 1e-9:
                # At the operating speed: held (less power, or brakes downhill) until full
                # power no longer suffices; no integration while held.
                V = target
                u = entered[j - 1] if s == 0.0 else _hold_end(coeffs, target, pc, d0, sign, s, length, terms)
                if u > s + 1e-9:
                    s = u
                    _held_sample(stations, speeds, x1 if s >= length - 1e-9 else x0 + sign * s, V)
                    k1 = None
                    continue
            if rhs is None:
                rhs = _piece_rhs(coeffs, target, pc.g0, pc.k_per_m, pc.z0_m, d0, sign, hold=False)
            if k1 is None:
                k1 = rhs(s, V)
            # The step is cut to end on the piece's end; ``h`` keeps the size the error
            # control asked for, so the next piece does not start from the cut step.
            h = min(h, hmax)
            h_asked = h
            h = min(h, length - s)
            cut = h < h_asked
            # One Bogacki-Shampine 3(2) step, stages written out (the hot loop of a batch).
            k2 = rhs(s + 0.5 * h, V + 0.5 * h * k1)
            k3 = rhs(s + 0.75 * h, V + 0.75 * h * k2)
            V_next = V + h * (b1 * k1 + b2 * k2 + b3 * k3)
            k4 = rhs(s + h, V_next)
            err = abs(h * (e1 * k1 + e2 * k2 + e3 * k3 + e4 * k4))
            if err <= atol or h < 1e-6:
                if V_next >= target and V < target - 1e-9:
                    # Back up to the operating speed within the step (the full-power solution
                    # would go on above it): the step is redone to end about where it is
                    # reached, then the interpolant places the point within that short step.
                    theta = _crossing(V, V_next, k1, k4, h, target)
                    if theta < 0.999 and theta * h > 1e-3:
                        h *= theta * (1.0 + 1e-6)
                        continue
                    s += theta * h
                    V, k1 = target, None
                else:
                    if (k1 < 0.0) != (k4 < 0.0):
                        # The speed turns within the step (the bottom of a dip on a crest curve,
                        # say): a sample there, or the trace, the rules and the lowest speed
                        # would see only the step's ends, up to tenths of a km/h off.
                        theta, v_turn = _extremum(V, V_next, k1, k4, h)
                        if 1e-6 < theta < 1.0 - 1e-6:
                            stations.append(x0 + sign * (s + theta * h))
                            speeds.append(min(v_turn, target))
                    s += h
                    V, k1 = (V_next, k4) if V_next < target else (target, None)
                stations.append(x0 + sign * s)
                speeds.append(V)
                if V < settings.stall_kmh:
                    return SpeedTrace(v.name, direction, target, tuple(stations), tuple(speeds),
                                      stalled_at_m=stations[-1])
            fac = 0.9 * (atol / err) ** (1.0 / 3.0) if err > 0 else 5.0
            grown = h * (5.0 if fac > 5.0 else (0.2 if fac < 0.2 else fac))
            h = max(grown, h_asked) if cut and err <= atol else grown
    return SpeedTrace(v.name, direction, target, tuple(stations), tuple(speeds))


# --- derive: the paper's Table 3 method ----------------------------------------------------

def mls_grade(speed_kmh: float, v: Vehicle, mvl_fraction: float, elevation_m: float = 0.0) -> float:
    """Maximum longitudinal slope [fraction]: the grade whose equilibrium speed is V·(1 − MVL)."""
    return grade_for_equilibrium(speed_kmh * (1.0 - mvl_fraction), v, elevation_m)


def distance_to_lose_m(speed_kmh: float, loss_kmh: float, grade: float, v: Vehicle,
                       elevation_m: float = 0.0, rtol: float = 1e-10) -> float | None:
    """Distance [m] at which a vehicle entering a constant grade at V has lost ``loss_kmh``.

    ``None`` when it never does (it holds V, or its equilibrium speed stays above V − loss).
    On a constant grade ds = δ·M·u·du / (F − R) with u in m/s (eqs. 6-7), integrated here by
    adaptive Simpson quadrature between V − loss and V.
    """
    target = speed_kmh - loss_kmh
    if target <= 0:
        return None

    def excess(V):
        return driving_force_n(V, v) - resistance_n(V, grade, elevation_m, v)

    if excess(speed_kmh) >= 0 or excess(target) >= 0:
        return None

    def integrand(V):  # ds/dV [m per km/h]
        u = V / _KMH
        return v.mass_factor * v.mass_kg * u / (-excess(V)) / _KMH

    return _simpson(integrand, target, speed_kmh, rtol)


def _simpson(f, a, b, rtol):
    fa, fm, fb = f(a), f(0.5 * (a + b)), f(b)
    whole = (b - a) * (fa + 4 * fm + fb) / 6
    return _simpson_rec(f, a, b, fa, fm, fb, whole, rtol * abs(whole), 50)


def _simpson_rec(f, a, b, fa, fm, fb, whole, tol, depth):
    m = 0.5 * (a + b)
    lm, rm = 0.5 * (a + m), 0.5 * (m + b)
    flm, frm = f(lm), f(rm)
    left = (m - a) * (fa + 4 * flm + fm) / 6
    right = (b - m) * (fm + 4 * frm + fb) / 6
    if depth <= 0 or abs(left + right - whole) <= 15 * tol:
        return left + right + (left + right - whole) / 15
    return (_simpson_rec(f, a, m, fa, flm, fm, left, tol / 2, depth - 1)
            + _simpson_rec(f, m, b, fm, frm, fb, right, tol / 2, depth - 1))


def derive_row(speed_kmh: float, v: Vehicle, ivl_kmh: float, mvl_fraction: float,
               elevation_m: float = 0.0, first_grade_percent: int = 3) -> dict:
    """One Table-3 row: MLS [%] and, per whole-percent grade from 3 % to the MLS, the LSL [m]."""
    mls = 100.0 * mls_grade(speed_kmh, v, mvl_fraction, elevation_m)
    lsl: dict[str, float | None] = {}
    for g in range(first_grade_percent, int(math.floor(mls + 1e-9)) + 1):
        d = distance_to_lose_m(speed_kmh, ivl_kmh, g / 100.0, v, elevation_m)
        lsl[str(g)] = d
    return {"speed_kmh": speed_kmh, "mls_percent": mls, "lsl_m": lsl}
