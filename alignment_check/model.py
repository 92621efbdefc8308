"""Frozen values passed between the pipeline stages.

Every length and station is in metres, every grade a fraction (0.05 = 5 %), speeds km/h.
Readers produce :class:`Profile` values inside a :class:`ReadResult`; nothing downstream
changes them.

The values made many times per profile (points, segments, curves, grade-line pieces,
findings, issues) are named tuples, not dataclasses: a tuple is built several times faster
(a frozen dataclass sets each field through ``object.__setattr__``), pickles faster between
batch processes, and is just as immutable.

The values live in three modules by stage, each importing nothing of the package but
``frozen`` and the one before it: :mod:`.modelstations` (station notation), :mod:`.modelprofile`
(what the readers make), :mod:`.modelstages` (what the later stages make); every public name
is this module's too (``from alignment_check.model import Profile``).
"""

from __future__ import annotations

from .modelstations import StationEquation, StationError, Stationing
from .modelprofile import (GROUND_TOLERANCE_M, PVI, CrossFall, DrawnArc, FailedProfile, Ground,
                           Issue, PlanElement, Precision, Profile, ReadResult, written_step)
from .modelstages import (VEHICLE_NUMERIC, VEHICLE_OPTIONAL, VEHICLE_PARAMS, Finding, FitErrors,
                          Geometry, GradeSegment, Piece, SpeedTrace, Vehicle, VerticalCurve)

__all__ = ["GROUND_TOLERANCE_M", "PVI", "VEHICLE_NUMERIC", "VEHICLE_OPTIONAL", "VEHICLE_PARAMS",
           "CrossFall", "DrawnArc", "FailedProfile", "Finding", "FitErrors", "Geometry",
           "GradeSegment",
           "Ground", "Issue", "Piece", "PlanElement", "Precision", "Profile", "ReadResult",
           "SpeedTrace", "StationEquation", "StationError", "Stationing", "Vehicle",
           "VerticalCurve", "written_step"]
