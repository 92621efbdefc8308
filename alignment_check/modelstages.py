"""The values the stages after the readers make (:mod:`.model`): the :class:`Geometry` of a
profile (its :class:`GradeSegment`, :class:`VerticalCurve` and :class:`Piece` values, the
dense fit's :class:`FitErrors`), the rules' :class:`Finding`, the climb's :class:`SpeedTrace`
and the :class:`Vehicle` it runs."""

from __future__ import annotations

from .frozen import NamedTuple, dataclass, fields

from .modelprofile import PVI, Issue, Precision


class GradeSegment(NamedTuple):
    """A straight grade between two adjacent PVIs (JTG slope length is their horizontal distance).

    Make one with :meth:`between`: the length and the grade are stored, not recomputed (the
    rules read them many times per segment).
    """

    start_m: float
    end_m: float
    start_elevation_m: float
    end_elevation_m: float
    length_m: float
    grade: float

    @classmethod
    def between(cls, start_m: float, end_m: float, start_elevation_m: float,
                end_elevation_m: float) -> GradeSegment:
        length = end_m - start_m
        return cls(start_m, end_m, start_elevation_m, end_elevation_m, length,
                   (end_elevation_m - start_elevation_m) / length)


class VerticalCurve(NamedTuple):
    """A vertical curve at a PVI. ``kind`` is ``crest`` or ``sag`` (from the adjacent grades)."""

    pvi_m: float
    pvi_elevation_m: float
    start_m: float
    end_m: float
    grade_in: float
    grade_out: float
    radius_m: float
    curve_type: str
    kind: str

    @property
    def length_m(self) -> float:
        return self.end_m - self.start_m


class Piece(NamedTuple):
    """A stretch of the finished grade line with z(x) = z0 + g0·d + k·d²/2, d = x − start_m."""

    start_m: float
    end_m: float
    z0_m: float
    g0: float
    k_per_m: float

    def grade_at(self, x_m: float) -> float:
        return self.g0 + self.k_per_m * (x_m - self.start_m)

    def elevation_at(self, x_m: float) -> float:
        d = x_m - self.start_m
        return self.z0_m + self.g0 * d + 0.5 * self.k_per_m * d * d


class FitErrors(NamedTuple):
    """How well dense points fix the values of the grade line fitted to them (``fit.errors``:
    the least-squares covariance of the fit, scaled by the points' scatter about it).

    Each entry is a pair (standard error, offset) in the value's unit: the standard error of
    the least-squares solution, and how far the fit's own value lies from that solution (its
    tangents are found first, then each curve). ``grade`` [fraction] and ``length_m`` per
    segment; ``curve_length_m``, ``curve_radius_m`` and ``elevation_m`` per PVI ((0, 0) where
    it has no curve); ``scatter_m`` the points' residual scatter (σ) about the grade line.
    """

    grade: tuple[tuple[float, float], ...]
    length_m: tuple[tuple[float, float], ...]
    curve_length_m: tuple[tuple[float, float], ...]
    curve_radius_m: tuple[tuple[float, float], ...]
    elevation_m: tuple[tuple[float, float], ...]
    scatter_m: float


@dataclass(frozen=True)
class Geometry:
    """The vertical geometry of one profile: PVI-to-PVI segments, curves and the grade line."""

    pvis: tuple[PVI, ...]
    segments: tuple[GradeSegment, ...]
    curves: tuple[VerticalCurve, ...]
    pieces: tuple[Piece, ...]
    issues: tuple[Issue, ...] = ()
    #: Dense points only: the largest vertical distance [m] between the built grade line and
    #: the points it was fitted to (None where the file gave PVIs).
    fit_deviation_m: float | None = None
    #: (before, after) lengths [m] of each PVI's curve as the file gives them; ``curves`` and
    #: ``pieces`` have them shortened where curves overlap (the VC-OVERLAP rule reads these).
    drawn_sides_m: tuple[tuple[float, float], ...] = ()
    #: The curves as the file draws them (from ``drawn_sides_m``): the ones VC-R and VC-L judge.
    #: They differ from ``curves`` only where curves overlap (the grade line shortens those to
    #: meet, for the simulation); empty in a Geometry made without them: read ``curves``.
    drawn_curves: tuple[VerticalCurve, ...] = ()
    #: Dense points only: the standard errors of the fitted values (None where the file gave
    #: PVIs). The rules derive each fitted value's uncertainty band from them.
    fit_errors: FitErrors | None = None
    #: PVI files: how finely the file writes its values (``Profile.precision``), from which the
    #: rules take the rounding a value may carry (None: not recorded, or fitted points).
    precision: Precision | None = None
    #: The PVI stations [m] whose curves the grade line shortens (overlapping curves, beyond
    #: the float noise of curves that meet end to end): ``curves`` has them shortened.
    shortened_m: tuple[float, ...] = ()

    @property
    def curves_as_drawn(self) -> tuple[VerticalCurve, ...]:
        """The curves as the file draws them: the ones every rule on a curve judges and every
        report shows (``curves`` in a Geometry made without ``drawn_curves``)."""
        return self.drawn_curves or self.curves

    def shortened_curves(self) -> dict[float, VerticalCurve]:
        """The grade line's curve at each PVI whose drawn curve it shortens (overlapping
        curves, for the simulation), by the PVI's station rounded to 6 decimals."""
        if not self.shortened_m:
            return {}
        at = {round(x, 6) for x in self.shortened_m}
        return {round(c.pvi_m, 6): c for c in self.curves if round(c.pvi_m, 6) in at}

    @property
    def start_m(self) -> float:
        return self.pvis[0].station_m

    @property
    def end_m(self) -> float:
        return self.pvis[-1].station_m


class Finding(NamedTuple):
    """One rule violation. ``value``/``limit`` carry the unit the rule names in ``unit``.

    ``message`` is the English text the engine rendered from the rule's template with
    ``params`` (name, value pairs), so a writer can render it again in another language
    (``rules.catalogue``). ``uncertainty`` (the unit of ``value``) is set where the value was
    fitted from sampled points; ``simulated`` is what the simulated vehicle did on the stretch
    (the interface's optional ``simulated`` block), where a ruleset runs one.
    """

    code: str
    severity: str
    start_m: float
    end_m: float
    value: float
    limit: float
    unit: str
    clause: str
    message: str
    direction: str | None = None
    uncertainty: float | None = None
    simulated: dict | None = None
    params: tuple = ()
    #: (eye, object) stations [m] of the limiting sight line (the sight-distance rules)
    sight_line: tuple[float, float] | None = None
    #: the plan element's stretch [m] a plan-and-profile finding is about (COMBO-…)
    plan_m: tuple[float, float] | None = None


@dataclass(frozen=True)
class SpeedTrace:
    """A simulated run in one direction. Stations ascending for forward, descending for reverse."""

    vehicle: str
    direction: str
    entry_speed_kmh: float
    station_m: tuple[float, ...]
    speed_kmh: tuple[float, ...]
    stalled_at_m: float | None = None
    #: traction energy of the run [kWh] at the power source, regeneration netted as the vehicle
    #: states (``climb.energy``); None where it was not computed
    energy_kwh: float | None = None
    #: the integrator's dense output: per interval between samples, the speed's slope [km/h per
    #: m travelled] at its start and at its end (the step's cubic Hermite interpolant,
    #: ``hermite``); () where unknown (a trace not from the integrator: linear between samples)
    slopes_kmh_per_m: tuple[tuple[float, float], ...] = ()

    @property
    def min_speed_kmh(self) -> float:
        return min(self.speed_kmh)

    @property
    def max_drop_kmh(self) -> float:
        return self.entry_speed_kmh - self.min_speed_kmh


@dataclass(frozen=True)
class Vehicle:
    """Parameters of eqs. (1)-(7) of the climb model (``vehicles/*.toml``, each with its source).

    Units in the names; ``eta``, ``cd``, ``cr``, ``mu`` dimensionless.
    """

    name: str
    mass_kg: float               # M, total mass (eqs. 3, 4, 6)
    power_kw: float              # P_e, output power held on a climb (eq. 1)
    eta: float                   # η_T, transmission efficiency (eq. 1)
    cd: float                    # C_d, air resistance coefficient (eq. 2)
    frontal_area_m2: float       # A (eq. 2)
    cr: float                    # C_r, rolling factor of the surface (eq. 3)
    c1: float                    # rolling coefficient, constant part (eq. 3)
    c2: float                    # rolling coefficient per km/h (eq. 3)
    mu: float                    # μ, tyre-road adhesion (eq. 1)
    drive_axle_mass_kg: float    # M_ta, mass on the driven axle (eq. 1)
    mass_factor: float           # δ, rotating-mass factor (1.0 reproduces the paper, eq. 6)
    xi: float                    # ξ, altitude coefficient of air density [1/m] (eq. 2)
    gravity_m_s2: float          # g as the paper writes it (eqs. 1, 3, 4)
    air_divisor: float           # 21.15 of eq. (2): V in km/h, force in N
    # the share of the wheels' braking energy returned to the source (the energy only)
    regen_fraction: float = 0.0
    title: str = ""
    path: str = ""
    #: the driver's eye height above the road [m] (the sight rules that take it from the
    #: vehicle); optional in a vehicle file, not a simulation parameter
    driver_eye_height_m: float | None = None

    def params(self) -> dict[str, str | float]:
        """Every parameter the simulation uses, with the interface's key names."""
        return {k: getattr(self, k) for k in VEHICLE_PARAMS}


#: The vehicle's optional numeric parameters (a file may leave them out: the default holds; where
#: a file gives one, it needs its source too). ``regen_fraction`` serves only the energy.
VEHICLE_OPTIONAL: tuple[str, ...] = ("regen_fraction",)
#: The vehicle's numeric parameters (every one needs a source in its file).
VEHICLE_NUMERIC: tuple[str, ...] = tuple(f.name for f in fields(Vehicle)
                                         if f.name not in ("name", "title", "path",
                                                           "driver_eye_height_m",
                                                           *VEHICLE_OPTIONAL))
#: What :meth:`Vehicle.params` gives (the interface's ``vehicle`` block).
VEHICLE_PARAMS: tuple[str, ...] = ("name", *VEHICLE_NUMERIC, *VEHICLE_OPTIONAL)
