"""The geometry's former home, kept so that ``from alignment_check import segments`` and
``segments.build(...)`` keep working: PVIs → segments, curves and pieces are in :mod:`.geometry`,
the dense-point fit in :mod:`.fit` (its numerics in :mod:`.fit_curves`, its joint polish in
:mod:`.fit_polish`).

The fit's names are re-exported lazily (PEP 562 ``__getattr__``): importing this module, like
importing :mod:`.geometry`, does not import numpy; a PVI file's run never needs it.
"""

from __future__ import annotations

from importlib import import_module

from .geometry import (  # noqa: F401 (re-exported, the private ones for the tests)
    CURVE_AGREEMENT, CURVE_AGREEMENT_M, MERGE_TOLERANCE, MIN_TANGENT_M, PVI_MERGE_TOLERANCE,
    _clip, _curve_sides, _curves, _merge, _pieces, _radius_agrees, _with_radius, build)

#: The fit's names, with the module that holds each (imported on first use).
_LAZY = {
    **dict.fromkeys(("fit_points", "REFITS", "MAX_REFINEMENTS", "REFINE_GAIN", "grade_line_deviation_m", "_assemble",
                     "_end_run", "_misses", "_refine", "_resampled", "_Fit"), ".fit"),
    **dict.fromkeys(("POLISH_MAX_PVIS", "POLISH_POINTS", "_from_params", "_jacobian", "_polish"), ".fit_polish"),
    **dict.fromkeys(("_at", "_curve_offset", "_fit_block", "_fit_lengths", "_gap_residuals", "_grade_line", "_line", "_median",
                     "_merge_tangents", "_padded", "_parabola_model", "_pvi_between", "_runs", "_straight_runs",
                     "_tangent_lines"), ".fit_curves"),
}

__all__ = ["CURVE_AGREEMENT", "CURVE_AGREEMENT_M", "MERGE_TOLERANCE", "MIN_TANGENT_M", "PVI_MERGE_TOLERANCE",
           "build", "fit_points", "grade_line_deviation_m"]


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(import_module(module, __package__), name)
