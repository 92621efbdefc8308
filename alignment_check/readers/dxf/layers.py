"""Which layer of a DXF drawing holds the design line: as asked, the only candidate, the one
named like a design line, or the one whose content stands out; never a guess among several."""

from __future__ import annotations

import math
import re
from itertools import pairwise

from ...model import Issue
from ...words import Both, both, failure, issue, joined
from ..cleanup import MAX_PROFILE_LENGTH_M
from .entities import Drawn


# Design-line layer names in several languages, as whole words of the name (split at separators
# and at camelCase: "RoadCentreline", "C-ROAD-CNTR", "Eje_Principal"): English (CL, centreline,
# center line, alignment, axis, FG, PGL, profile, grade), the US National CAD Standard's CNTR,
# German (Achse and its compounds: Mittelachse, Straßenachse; Trasse, Gradiente), Italian
# (asse, tracciato, livelletta), French (axe, tracé), Spanish/Portuguese (eje, alineamiento,
# eixo, rasante), Dutch (hartlijn), pinyin ZX (中线); Chinese and Japanese by the characters
# (设计线, 中线, 中心线, 路线, 线路, 纵断面, 拉坡; 中心線, 路線, 線路).
_DESIGN_WORDS = frozenset((
    "fg", "pgl", "design", "profile", "prof", "grade", "vertical", "centerline", "centreline", "cl", "c_l",
    "alignment", "align", "axis", "cntr", "cntrln", "achse", "trasse", "gradiente", "asse", "tracciato", "livelletta",
    "axe", "trace", "tracé", "eje", "alineamiento", "alineacion", "alineación", "eixo", "rasante", "hartlijn", "zx"))
_DESIGN_PAIRS = frozenset((("centre", "line"), ("center", "line"), ("c", "l")))
_DESIGN_CJK = re.compile(r"设计|纵断|纵坡|拉坡|中线|中心线|路线|线路|中心線|路線|線路")
_CAMEL = re.compile(r"(?<=[^\W\d_])(?=[A-Z][a-z])|(?<=[a-zß-ÿ])(?=[A-Z])")
_NOT_DESIGN = re.compile(r"ground|(^|[^a-z])(eg|og|exist\w*|terrain|survey)([^a-z]|$)|grid|text|dim|frame|border|"
                         r"title|label|anno|defpoints|gelände|terreno|地面|网格|标注|文字|原地|图框|坐标|表格", re.IGNORECASE)


def choose_layers(path: str, by_layer: dict, wanted: str | None, issues: list[Issue],
                  unit: float = 1.0) -> list[str]:
    """The layers read (``unit``: the drawing unit [m]; the lines' lengths are said in it)."""
    if wanted is not None:
        return _named_layers(path, by_layer, wanted, issues, unit)
    candidates = _candidates(by_layer)
    _say_set_aside(by_layer, candidates, issues)
    if len(candidates) == 1:
        return candidates
    ranked = _rank(candidates, by_layer, unit)
    if ranked is not None:
        issues.append(issue("DXF-LAYER-RANKED", "dxf-layer-ranked", repr(ranked[0]), ranked[1], location=f"layer {ranked[0]}"))
        return [ranked[0]]
    raise failure(path, "file.dxf-several-layers", _listing(by_layer, unit))


def _candidates(by_layer: dict) -> list[str]:
    """The layers named like a design line (and not like anything else); failing those, the
    layers left once grids, ground lines, frames and annotation are set aside; failing those,
    all. One of them is the design line; among several, the one whose content stands out."""
    road = [n for n in by_layer if not _beyond_any_road(by_layer[n])] or list(by_layer)
    marked = [n for n in road if names_design_line(n) and not _NOT_DESIGN.search(n)]
    return marked or [n for n in road if not _NOT_DESIGN.search(n)] or road


def _say_set_aside(by_layer: dict, candidates: list[str], issues: list[Issue]) -> None:
    """A note for each layer whose lines are longer than any road, left out of the choice."""
    for n in sorted(by_layer):
        if n not in candidates and _beyond_any_road(by_layer[n]):
            issues.append(issue("DXF-LAYER-SET-ASIDE", "dxf-set-aside", repr(n), f"{_open_line(by_layer[n])[0] / 1000:.0f}",
                                location=f"layer {n}"))


def name_words(name: str) -> list[str]:
    """A layer name's words, lower-case: split at anything but letters and digits and at
    camelCase ("RoadCentreline" → road, centreline; "C-ROAD-CNTR" → c, road, cntr)."""
    return [w.casefold() for w in re.split(r"[\W_]+", _CAMEL.sub(" ", name)) if w]


def names_design_line(name: str) -> bool:
    """Whether a layer's name says design line, centreline or alignment (:data:`_DESIGN_WORDS`
    as a word, a plural of one, a German compound on -achse, "centre line", or the characters)."""
    if _DESIGN_CJK.search(name):
        return True
    words = name_words(name)
    for w in words:
        if w in _DESIGN_WORDS or w.endswith(("achse", "achsen")) or (
                w[-1:] == "s" and w[:-1] in _DESIGN_WORDS and len(w) > 3):
            return True
    return any(pair in _DESIGN_PAIRS for pair in pairwise(words))


def _beyond_any_road(drawn: list[Drawn]) -> bool:
    """Lines longer together than any road (map coordinates joined to a local origin, a drawing
    in the wrong units): never offered as the design line unasked."""
    return _open_line(drawn)[0] > MAX_PROFILE_LENGTH_M


def _named_layers(path: str, by_layer: dict, wanted: str, issues: list[Issue], unit: float) -> list[str]:
    """The layers ``--dxf-layer A,B`` names (case-insensitive), their pieces read as one line."""
    out: list[str] = []
    for part in _wanted_names(by_layer, wanted):
        hit = _layers_named(by_layer, part)
        if not hit:
            raise failure(path, "file.dxf-layer-empty", repr(part), _listing(by_layer, unit))
        out += [h for h in hit if h not in out]
    if not out:
        raise failure(path, "file.dxf-no-layer", repr(wanted))
    if len(out) > 1:
        issues.append(issue("DXF-LAYERS-JOINED", "dxf-layers-joined", ", ".join(map(repr, out))))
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


def _rank(names: list[str], by_layer: dict, unit: float):
    """(layer, why) where one layer's open lines are at least RANK_MARGIN times as long as any
    other's (in a 3D drawing only layers varying in z compete); None when none stands out.
    ``why`` says the lengths in drawing units (``unit`` [m])."""
    varies = {n: _varies_in_z(by_layer[n]) for n in names}
    pool = [n for n in names if varies[n]] or names
    score = {n: _open_line(by_layer[n]) for n in pool}
    order = sorted(pool, key=lambda n: -score[n][0])
    best = order[0]
    second = score[order[1]][0] if len(order) > 1 else 0.0
    if score[best][0] <= 0 or score[best][0] < RANK_MARGIN * second:
        return None
    return best, _why((score[best][0] / unit, score[best][1]), varies[best], second / unit, len(order) > 1)


def _why(score: tuple[float, int], varies_in_z: bool, second_m: float, others: bool) -> Both:
    """What the chosen layer holds, against the longest line of the others (if there are others),
    in both languages."""
    parts = [both("arg.dxf-open-line", f"{score[0]:.0f}", score[1])]
    parts += [both("arg.dxf-varies-z")] if varies_in_z else []
    parts += [both("arg.dxf-others", f"{second_m:.0f}")] if others else []
    return Both("".join(p.en for p in parts), "".join(p.zh for p in parts))


def _listing(by_layer: dict, unit: float) -> Both:
    """The layers with what they hold, their lengths in drawing units (``unit`` [m]: the points
    are in metres); those whose lines are longer than any road are set apart (in both
    languages)."""
    fit = [(n, v) for n, v in sorted(by_layer.items()) if not _beyond_any_road(v)]
    out = joined([both("arg.dxf-layer-held", repr(n), len(v), f"{sum(_line_length(d) for d in v) / unit:.0f}")
                  for n, v in fit])
    beyond = [(n, v) for n, v in sorted(by_layer.items()) if _beyond_any_road(v)]
    if beyond:
        far = both("arg.dxf-beyond", joined([both("arg.dxf-layer-km", repr(n), f"{_open_line(v)[0] / 1000:.0f}")
                                             for n, v in beyond]))
        out = Both(out.en + far.en, out.zh + far.zh)
    return out
