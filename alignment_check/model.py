"""Frozen values passed between the pipeline stages.

Every length and station is in metres, every grade a fraction (0.05 = 5 %), speeds km/h.
Readers produce :class:`Profile` values inside a :class:`ReadResult`; nothing downstream
changes them.

The values made many times per profile (points, segments, curves, grade-line pieces,
findings, issues) are named tuples, not dataclasses: a tuple is built several times faster
(a frozen dataclass sets each field through ``object.__setattr__``), pickles faster between
batch processes, and is just as immutable.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple


class Issue(NamedTuple):
    """Something a stage repaired, assumed or could not use.

    ``severity`` is ``info`` (a note), ``warning`` (repaired or assumed) or ``error`` (a
    profile or part of the file could not be used).
    """

    code: str
    message: str
    location: str = ""
    severity: str = "warning"


class PVI(NamedTuple):
    """A point of vertical intersection with its vertical curve, if any.

    A named tuple, not a dataclass: a dense survey has tens of thousands of points, and a
    tuple is built ten times faster while being just as immutable.

    ``length_in_m``/``length_out_m`` are the horizontal lengths of the curve before and after
    the PVI (equal for a symmetric parabola or a circular curve). When a file gives only the
    radius (``radius_m`` with zero lengths), the geometry stage derives L = R·|Δg|.
    ``curve_type`` is ``None``, ``"parabolic"``, ``"unsymmetric"`` or ``"circular"``.
    """

    station_m: float
    elevation_m: float
    length_in_m: float = 0.0
    length_out_m: float = 0.0
    radius_m: float | None = None
    curve_type: str | None = None
    location: str = ""

    @property
    def curve_length_m(self) -> float:
        return self.length_in_m + self.length_out_m


@dataclass(frozen=True)
class StationEquation:
    """A station equation: from ``internal_m`` on, displayed stations read ``ahead_m`` + (s − internal)."""

    internal_m: float
    back_m: float
    ahead_m: float


@dataclass(frozen=True)
class Profile:
    """One design vertical profile (a LandXML ProfAlign, a CSV table, a drawn grade line).

    ``kind`` is ``"pvi"`` (PVIs with curves) or ``"points"`` (dense sampled points with no
    curve information, fitted into tangents and curves by ``segments.fit_points``).
    """

    source: str
    alignment: str
    name: str
    pvis: tuple[PVI, ...]
    kind: str = "pvi"
    design_speed_kmh: float | None = None
    alignment_start_m: float | None = None
    alignment_end_m: float | None = None
    station_equations: tuple[StationEquation, ...] = ()
    issues: tuple[Issue, ...] = ()


@dataclass(frozen=True)
class ReadResult:
    """What a reader returns: the profiles it found and what it repaired or assumed."""

    profiles: tuple[Profile, ...]
    issues: tuple[Issue, ...] = field(default_factory=tuple)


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
    def between(cls, start_m: float, end_m: float, start_elevation_m: float, end_elevation_m: float) -> "GradeSegment":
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


@dataclass(frozen=True)
class Geometry:
    """The vertical geometry of one profile: PVI-to-PVI segments, curves and the grade line."""

    pvis: tuple[PVI, ...]
    segments: tuple[GradeSegment, ...]
    curves: tuple[VerticalCurve, ...]
    pieces: tuple[Piece, ...]
    issues: tuple[Issue, ...] = ()
    #: Dense points only: the largest vertical distance [m] between the built grade line and
    #: the points it was fitted to (None where the file gave PVIs). The rules derive each fitted
    #: value's uncertainty from it.
    fit_deviation_m: float | None = None
    #: (before, after) lengths [m] of each PVI's curve as the file gives them; ``curves`` and
    #: ``pieces`` have them shortened where curves overlap (the VC-OVERLAP rule reads these).
    drawn_sides_m: tuple[tuple[float, float], ...] = ()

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


@dataclass(frozen=True)
class SpeedTrace:
    """A simulated run in one direction. Stations ascending for forward, descending for reverse."""

    vehicle: str
    direction: str
    entry_speed_kmh: float
    station_m: tuple[float, ...]
    speed_kmh: tuple[float, ...]
    stalled_at_m: float | None = None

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
    title: str = ""
    path: str = ""

    def params(self) -> dict[str, str | float]:
        """Every parameter the simulation uses, with the interface's key names."""
        return {k: getattr(self, k) for k in VEHICLE_PARAMS}


#: The vehicle's numeric parameters (every one needs a source in its file).
VEHICLE_NUMERIC: tuple[str, ...] = tuple(f for f in Vehicle.__dataclass_fields__ if f not in ("name", "title", "path"))
#: What :meth:`Vehicle.params` gives (the interface's ``vehicle`` block).
VEHICLE_PARAMS: tuple[str, ...] = ("name", *VEHICLE_NUMERIC)
