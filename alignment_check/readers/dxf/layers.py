"""Which layer of a DXF drawing holds the design line: as asked, the only candidate, the one
named like a design line, or the one whose content stands out; never a guess among several."""

from __future__ import annotations

import math
import re

from ...errors import InputError
from ...model import Issue
from .entities import Drawn


# Design-line layer names in several languages: English, German (Achse, Gradiente), Italian
# (asse, tracciato, livelletta), French (axe, tracé), Spanish/Portuguese (eje, eixo, rasante),
# Chinese (设计线, 中线, 中心线, 路线, 线路, 纵断面, 拉坡).
_DESIGN = re.compile(r"(^|[^a-z])(fg|pgl|design|profile|prof|grade|vertical|centerline|centreline|cl|c_l|alignment|"
                     r"align|axis|achse|gradiente|asse|tracciato|livelletta|axe|trac[eé]|eje|eixo|rasante)([^a-z]|$)|"
                     r"设计|纵断|纵坡|拉坡|中线|中心线|路线|线路", re.IGNORECASE)
_NOT_DESIGN = re.compile(r"ground|(^|[^a-z])(eg|og|exist\w*|terrain|survey)([^a-z]|$)|grid|text|dim|frame|border|"
                         r"title|label|anno|defpoints|gelände|terreno|地面|网格|标注|文字|原地|图框|坐标|表格", re.IGNORECASE)


def _choose_layers(path: str, by_layer: dict, wanted: str | None, issues: list[Issue]) -> list[str]:
    if wanted is not None:
        return _named_layers(path, by_layer, wanted, issues)
    candidates = _candidates(by_layer)
    if len(candidates) == 1:
        return candidates
    ranked = _rank(candidates, by_layer)
    if ranked is not None:
        issues.append(Issue("DXF-LAYER-RANKED", f"layer {ranked[0]!r} chosen by what it holds: {ranked[1]}",
                            f"layer {ranked[0]}", "info"))
        return [ranked[0]]
    raise InputError(path, f"several layers could hold the design line: {_listing(by_layer)}; "
                     "choose one with --dxf-layer (A,B joins several)")


def _candidates(by_layer: dict) -> list[str]:
    """The layers named like a design line (and not like anything else); failing those, the
    layers left once grids, ground lines, frames and annotation are set aside; failing those,
    all. One of them is the design line; among several, the one whose content stands out."""
    marked = [n for n in by_layer if _DESIGN.search(n) and not _NOT_DESIGN.search(n)]
    return marked or [n for n in by_layer if not _NOT_DESIGN.search(n)] or list(by_layer)


def _named_layers(path: str, by_layer: dict, wanted: str, issues: list[Issue]) -> list[str]:
    """The layers ``--dxf-layer A,B`` names (case-insensitive), their pieces read as one line."""
    out: list[str] = []
    for part in _wanted_names(by_layer, wanted):
        hit = _layers_named(by_layer, part)
        if not hit:
            raise InputError(path, f"no line entities on layer {part!r}; layers with lines: {_listing(by_layer)}")
        out += [h for h in hit if h not in out]
    if not out:
        raise InputError(path, f"--dxf-layer {wanted!r} names no layer")
    if len(out) > 1:
        issues.append(Issue("DXF-LAYERS-JOINED", f"the pieces of layers {', '.join(map(repr, out))} read as one "
                            "line", "", "info"))
    return out


def _wanted_names(by_layer: dict, wanted: str) -> list[str]:
    """The names ``--dxf-layer`` gives: a layer whose own name has a comma is taken whole, any
    other value is split at its commas."""
    if _layers_named(by_layer, wanted.strip()):
        return [wanted.strip()]
    return [w.strip() for w in wanted.split(",") if w.strip()]


def _layers_named(by_layer: dict, name: str) -> list[str]:
    """The layers called ``name``, ignoring case."""
    return [n for n in by_layer if n.casefold() == name.casefold()]


#: The best layer's line length must exceed every other's this many times to be chosen unasked.
RANK_MARGIN = 5.0


def _line_length(d: Drawn) -> float:
    return sum(math.dist(a[:2], b[:2]) for a, b in zip(d.points, d.points[1:]))


def _varies_in_z(drawn: list[Drawn]) -> bool:
    return any(max(p[2] for p in d.points) - min(p[2] for p in d.points) > 1e-6 for d in drawn if len(d.points) >= 2)


def _open_line(drawn: list[Drawn]) -> tuple[float, int]:
    """Length [m] and vertex count of what can be a design line: open lines, not small symbols
    inserted from blocks (closed shapes and block symbols are markers, not the line)."""
    lines = [d for d in drawn if not _is_marker(d)]
    return sum(_line_length(d) for d in lines), sum(len(d.points) for d in lines)


def _is_marker(d: Drawn) -> bool:
    """A closed shape, or a small symbol (five vertices at most) inserted from a block."""
    return d.closed or (d.in_block and len(d.points) <= 5)


def _rank(names: list[str], by_layer: dict):
    """(layer, why) where one layer's open lines are at least RANK_MARGIN times as long as any
    other's (in a 3D drawing only layers varying in z compete); None when none stands out."""
    varies = {n: _varies_in_z(by_layer[n]) for n in names}
    pool = [n for n in names if varies[n]] or names
    score = {n: _open_line(by_layer[n]) for n in pool}
    order = sorted(pool, key=lambda n: -score[n][0])
    best = order[0]
    second = score[order[1]][0] if len(order) > 1 else 0.0
    if score[best][0] <= 0 or score[best][0] < RANK_MARGIN * second:
        return None
    return best, _why(score[best], varies[best], second, len(order) > 1)


def _why(score: tuple[float, int], varies_in_z: bool, second_m: float, others: bool) -> str:
    """What the chosen layer holds, against the longest line of the others (if there are others)."""
    return (f"{score[0]:.0f} m of open line in {score[1]} vertices"
            + (", varying in z" if varies_in_z else "")
            + (f", against at most {second_m:.0f} m on any other candidate layer" if others else ""))


def _listing(by_layer: dict) -> str:
    return ", ".join(f"{n!r} ({len(v)} entities, {sum(_line_length(d) for d in v):.0f} m)"
                     for n, v in sorted(by_layer.items()))
