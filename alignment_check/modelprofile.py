"""The values the readers make (:mod:`.model`): a :class:`Profile` (its PVIs, ground line,
plan, cross-falls and the precision of what the file writes) inside a :class:`ReadResult`,
the :class:`Issue` values every stage reports, and the :class:`FailedProfile` of a profile a
reader found but could not read."""

from __future__ import annotations

import sys
from .frozen import NamedTuple, dataclass, field

from .modelstations import Stationing


class Issue(NamedTuple):
    """Something a stage repaired, assumed or could not use.

    ``severity`` is ``info`` (a note), ``warning`` (repaired or assumed) or ``error`` (a
    profile or part of the file could not be used). ``words``: the message's template key and
    arguments where it has a Chinese twin (``words.issue``; the writers render it in the
    report's language), else empty. ``asked``: the note answers what the user asked for or left
    out — an option given that did not apply (``--truck`` at a speed with no climbing-lane
    check, ``--reconstruction`` at 60 km/h, ``--no-simulation``), the ruleset's default speed
    taken for one not given —: the text output shows it without ``-v`` (the JSON has it as
    every issue, by its code and severity).
    """

    code: str
    message: str
    location: str = ""
    severity: str = "warning"
    words: tuple = ()
    asked: bool = False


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


class DrawnArc(NamedTuple):
    """A vertical curve a profile drawing draws as a circular arc, in the profile's stations
    and elevations [m]: where it runs, where its tangents meet (``pvi_m``), its end grades, its
    radius as drawn and the 95 % band [m] of that radius from what the drawing leaves
    uncertain (its scales: 0 where the options give them), and the entity drawing it."""

    start_m: float
    end_m: float
    pvi_m: float
    grade_in: float
    grade_out: float
    radius_m: float
    radius_band_m: float
    location: str = ""


#: The ground line as the reports give it (JSON, charts): its points that move the line by this
#: much [m] or more (a display choice, 1 cm: below what any drawing of a ground line shows).
GROUND_TOLERANCE_M = 0.01


@dataclass(frozen=True)
class Ground:
    """The existing ground line of a profile as the file gives it (a LandXML ``ProfSurf``, a
    CSV ground column): drawn beside the design line, never checked.

    ``station_m``/``elevation_m``: its points [m] on the profile's internal stations, stations
    non-decreasing; ``source``: where in the file it came from (``ProfSurf 'EG'``, ``column 4
    '地面高程'``), as the reports name it.
    """

    station_m: tuple[float, ...]
    elevation_m: tuple[float, ...]
    source: str = ""

    def simplified(self,
                   tolerance_m: float = GROUND_TOLERANCE_M) -> tuple[list[float], list[float]]:
        """The points that matter to ``tolerance_m`` [m]: Douglas-Peucker on the vertical distance
        to the chord (what a profile drawing shows), the first and the last always kept; a point
        whose leaving out moves the line by less than the tolerance is left out.

        Parameters
        ----------
        tolerance_m : float
            The largest vertical distance [m] between the line of the kept points and any
            point left out.
        """
        if "numpy" not in sys.modules and len(self.station_m) <= 5000:
            return self._simplified_python(tolerance_m)
        import numpy as np

        x = np.asarray(self.station_m, dtype=float)
        z = np.asarray(self.elevation_m, dtype=float)
        keep = np.zeros(len(x), dtype=bool)
        keep[[0, -1]] = True
        stack = [(0, len(x) - 1)]
        while stack:
            a, b = stack.pop()
            if b - a < 2:
                continue
            span = x[b] - x[a]
            t = (x[a + 1:b] - x[a]) / span if span > 0 else np.zeros(b - a - 1)
            off = np.abs(z[a + 1:b] - (z[a] + t * (z[b] - z[a])))
            k = int(np.argmax(off))
            if off[k] >= tolerance_m:
                m = a + 1 + k
                keep[m] = True
                stack += [(a, m), (m, b)]
        return x[keep].tolist(), z[keep].tolist()

    def _simplified_python(self, tolerance_m: float) -> tuple[list[float], list[float]]:
        """:meth:`simplified` without numpy (which a PVI file does not load otherwise: 0.1 s):
        the same operations on the same floats in the same order, so the same points."""
        x = [float(v) for v in self.station_m]
        z = [float(v) for v in self.elevation_m]
        keep = [False] * len(x)
        keep[0] = keep[-1] = True
        stack = [(0, len(x) - 1)]
        while stack:
            a, b = stack.pop()
            if b - a < 2:
                continue
            span = x[b] - x[a]
            rise = z[b] - z[a]
            best, k = -1.0, 0
            for i in range(a + 1, b):
                t = (x[i] - x[a]) / span if span > 0 else 0.0
                off = abs(z[i] - (z[a] + t * rise))
                if off > best or off != off and best == best:  # numpy's argmax: the first NaN wins
                    best, k = off, i
            if best >= tolerance_m:
                keep[k] = True
                stack += [(a, k), (k, b)]
        return [v for v, kept in zip(x, keep) if kept], [v for v, kept in zip(z, keep) if kept]


class PlanElement(NamedTuple):
    """One element of the horizontal alignment (the plan), in the profile's stations [m].

    ``kind`` is ``line``, ``arc`` or ``spiral``. Radii are signed: + a curve to the left
    (counter-clockwise in the direction of stationing), − to the right; ``None`` is an infinite
    radius (a line, or a spiral's tangent end). An arc has equal start and end radii; along a
    spiral the curvature 1/R varies linearly with the station (a clothoid; other transition
    curves are read as the clothoid between the same radii, said in an issue).
    """

    kind: str
    start_m: float
    end_m: float
    start_radius_m: float | None = None
    end_radius_m: float | None = None
    location: str = ""

    @property
    def radius_m(self) -> float | None:
        """An arc's signed radius [m] (None for a line or a spiral)."""
        return self.start_radius_m if self.kind == "arc" else None

    def curvature_at(self, station_m: float) -> float:
        """The signed curvature [1/m] at a station on the element (+ left), linear along it."""
        k0 = 0.0 if self.start_radius_m is None else 1.0 / self.start_radius_m
        k1 = 0.0 if self.end_radius_m is None else 1.0 / self.end_radius_m
        length = self.end_m - self.start_m
        t = 0.0 if length <= 0 else min(1.0, max(0.0, (station_m - self.start_m) / length))
        return k0 + (k1 - k0) * t


class CrossFall(NamedTuple):
    """The cross-fall of the carriageway at a station [m]: ``left`` and ``right`` as fractions,
    positive where the surface falls away from the centreline (a normal crown is +0.02 both
    sides; a curve to the left superelevated at 6 % is left +0.06, right −0.06), linear between
    stations (only their size enters the composite grade)."""

    station_m: float
    left: float
    right: float


class Precision(NamedTuple):
    """How finely a file writes its values: the unit [m] of the last decimal written (0.001 for
    ``123.456`` metres; in the file's unit converted to metres), the finest seen in the profile
    for each kind (a writer that trims trailing zeros writes 100.5 for 100.500), None where the
    file writes none of that kind or the reader does not say. The rules take the rounding of
    what the file wrote from it (``rules.rounding``)."""

    station_m: float | None = None
    elevation_m: float | None = None
    length_m: float | None = None
    radius_m: float | None = None


def written_step(text: str) -> float:
    """The unit of the last decimal of a number as written, in its own unit: ``12.340`` → 0.001,
    ``1200`` → 1, ``1.5e3`` → 100, ``K1+234.5`` → 0.1."""
    t = text.strip()
    if "e" not in t and "E" not in t:  # the common case: no exponent (the same steps, fewer calls)
        dot = t.rfind(".")
        return 10.0 ** -(len(t) - dot - 1) if dot >= 0 else 1.0
    mantissa, _, exponent = t.replace("E", "e").partition("e")
    decimals = len(mantissa.rpartition(".")[2]) if "." in mantissa else 0
    try:
        exp = int(exponent) if exponent else 0
    except ValueError:
        exp = 0
    return 10.0 ** (exp - decimals)


@dataclass(frozen=True)
class Profile:
    """One design vertical profile (a LandXML ProfAlign, a CSV table, a drawn grade line).

    ``kind`` is ``"pvi"`` (PVIs with curves) or ``"points"`` (dense sampled points with no
    curve information, fitted into tangents and curves by ``fit.fit_points``).
    """

    source: str
    alignment: str
    name: str
    pvis: tuple[PVI, ...]
    kind: str = "pvi"
    design_speed_kmh: float | None = None
    alignment_start_m: float | None = None
    alignment_end_m: float | None = None
    stationing: Stationing = Stationing()
    issues: tuple[Issue, ...] = ()
    #: The existing ground line where the file has one (drawn, not checked).
    ground: Ground | None = None
    #: the horizontal alignment, where the file has one (LandXML CoordGeom, IFC
    #: IfcAlignmentHorizontal), in station order
    horizontal: tuple[PlanElement, ...] = ()
    #: the cross-falls (superelevation) where known: runs of stations in order, linear within a
    #: run, unknown between runs (a LandXML file states each curve's superelevation on its own)
    superelevation: tuple[tuple[CrossFall, ...], ...] = ()
    #: a 3D centreline's vertices in plan, (station [m], x [m], y [m]) in station order, where
    #: the file has no plan elements: the pipeline fits them into ``horizontal`` (``fit.plan``)
    plan_points: tuple[tuple[float, float, float], ...] = ()
    #: a profile drawing's vertical curves drawn as circular arcs (sampled into ``pvis`` for
    #: the fit, which then takes each such curve's radius as drawn: ``fit.arcs``)
    drawn_arcs: tuple[DrawnArc, ...] = ()

    #: How finely the file writes stations, elevations, curve lengths and radii (None: not
    #: recorded by its reader; the limits' flat tolerance then applies).
    precision: Precision | None = None
    #: every design speed the file states, (station [m], speed [km/h]) in station order, where
    #: it states where each applies (LandXML); ``design_speed_kmh`` is the one checked
    design_speeds: tuple[tuple[float, float], ...] = ()
    #: the file wrote its speeds in mph (an Imperial LandXML): messages say the mph it wrote
    speeds_in_mph: bool = False


class FailedProfile(NamedTuple):
    """A profile a reader found but could not read: its alignment and name, why, and where (the
    report shows it as a failed profile, counted in ``summary.failed``)."""

    alignment: str
    name: str
    reason: str
    location: str = ""
    #: the reason's phrasebook id and arguments (``InputError.words``), () where it has none
    words: tuple = ()


@dataclass(frozen=True)
class ReadResult:
    """What a reader returns: the profiles it found, what it repaired or assumed, and the
    profiles it found but could not read (``failed``)."""

    profiles: tuple[Profile, ...]
    issues: tuple[Issue, ...] = field(default_factory=tuple)
    failed: tuple[FailedProfile, ...] = ()
