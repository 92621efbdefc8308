"""3D centrelines: station is the cumulative plan length, elevation is z."""

from __future__ import annotations

import math
from ...frozen import replace

from ...model import Profile
from ...words import both, issue, listed
from .drawing import as_profile, join_pieces
from .entities import dedupe


def centrelines(path, layer, pieces, station0, issues) -> list[Profile]:
    chains = join_pieces([list(dedupe(p)) for p in pieces], layer, issues)
    if len(chains) > 1:
        issues.append(_pieces_issue(layer, chains, station0))
    # A centreline's vertices sample the road (plan curves too), never its PVIs: always fitted,
    # and so is its plan (the pipeline fits ``plan_points``, ``fit.plan``).
    return [replace(as_profile(path, layer, "centreline" if len(chains) == 1 else f"piece {k}",
                               _plan_stations(c, station0), issues, sampled=True),
                    plan_points=_plan_points(c, station0)) for k, c in enumerate(chains, start=1)]


def _pieces_issue(layer, chains, station0: float):
    """The warning that the centreline is in pieces: each its own profile, its stations from
    ``station0`` again (the road's length across a gap is not in the drawing: the pieces are not
    chained on a guess), each piece named by its ends in plan and its plan length."""
    named = [both("arg.dxf-piece", k, f"{c[0][0]:.3f}", f"{c[0][1]:.3f}", f"{c[-1][0]:.3f}", f"{c[-1][1]:.3f}",
                  f"{_plan_stations(c, 0.0)[-1][0]:.3f}") for k, c in enumerate(chains, start=1)]
    return issue("DXF-PIECES", "dxf-pieces", repr(layer), len(chains), f"{station0:g}", listed(named),
                 location=f"layer {layer}", severity="warning")


def _plan_stations(chain, station0: float) -> list[tuple[float, float]]:
    """(station, elevation) of a chain's vertices: the station is ``station0`` plus the plan
    length along the chain so far."""
    s = station0
    pts = [(s, chain[0][2])]
    for a, b in zip(chain, chain[1:]):
        s += math.hypot(b[0] - a[0], b[1] - a[1])
        pts.append((s, b[2]))
    return pts


def _plan_points(chain, station0: float) -> tuple[tuple[float, float, float], ...]:
    """(station, x, y) of a chain's vertices, each further along than the one before."""
    out = [(station0, float(chain[0][0]), float(chain[0][1]))]
    for (s, _z), b in zip(_plan_stations(chain, station0)[1:], chain[1:]):
        if s > out[-1][0] + 1e-6:
            out.append((s, float(b[0]), float(b[1])))
    return tuple(out)
