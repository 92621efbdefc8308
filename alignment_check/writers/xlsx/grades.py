"""The 纵坡竖曲线表 (Grades): per detail profile its PVIs with grades, slope lengths, curves and the
findings on them."""

from __future__ import annotations


from bisect import bisect_left

from ...numbers import settled
from ...report import RunReport
from ...rules import about_curves, catalogue
from .book import A3, Book, rounded as _r
from .words import SEP, SHEETS, text as _t, word as _w


G_COLS = [("no", 5, "int"),
          ("pvi_k", 12, "text"), ("elevation", 10, "num3"), ("i1", 8, "num3"), ("i2", 8, "num3"), ("di", 8, "num3"),
          ("slope_len", 11, "num3"), ("kind", 9, "text"), ("radius", 10, "num1"), ("tangent", 9, "num3"),
          ("external", 8, "num3"), ("vc_start", 12, "text"), ("vc_end", 12, "text"), ("on_pvi", 44, "wrap")]


CURVE_CODES = about_curves()  # findings on a PVI's curve; the others are on the slopes they cover


def grades_sheet(book: Book, report: RunReport, detailed: list[int]) -> None:
    """The 纵坡竖曲线表 of the detail profiles (the limit of the detail sheets: a batch of
    hundreds would otherwise write tens of thousands of rows nobody pages), with a totals row
    (the slope lengths added up) after each profile."""
    lang = book.lang
    rows: list[list] = []
    special: dict[int, list] = {}
    unsym = False
    title = [book.title_row] * len(G_COLS)
    total = [book.total[kind] for _, _, kind in G_COLS]
    for i in detailed:
        fr, pr = report.profiles[i]
        # A title row per profile (one cell: its text runs on over the empty ones beside it).
        special[len(rows)] = title
        rows.append([f"{fr.row_label(lang)} · {pr.alignment} · {pr.profile} · {pr.design_speed_kmh:g} km/h"])
        prof_rows, has_unsym = grade_rows(pr, lang)
        unsym |= has_unsym
        rows += prof_rows
        special[len(rows)] = total
        segments = pr.geometry.segments if pr.geometry else ()  # the detailed ones have their geometry
        slopes_m: float = sum(s.length_m for s in segments)
        rows.append([_w("total", lang), None, None, None, None, None, round(slopes_m, 3)] + [None] * 7)
    ws = book.table(_t("grades", lang, SHEETS), G_COLS, rows, paper=A3, special=special, filter=False)
    below = len(rows) + 2
    if unsym:
        ws.write_string(below, 0, _w("unsym", lang))
        below += 1
    checked = sum(p.error is None for _, p in report.profiles)
    if checked > len(detailed):  # the sheet says what it leaves out (the Summary names each)
        ws.write_string(below, 0, _w("grades_more", lang, n=checked - len(detailed), shown=len(detailed)))


def grade_rows(pr, lang: str) -> tuple[list[list], bool]:
    """One profile's rows of the 纵坡竖曲线表, and whether it has an unsymmetric curve.

    Per PVI: i₁ the grade before it, i₂ after it, Δi = i₂ − i₁ (> 0 sag, < 0 crest), the slope
    length to the next PVI; for its curve R (the geometry's), T = L/2 and E = T²/(2R) (the
    parabola's external distance; for a circular curve the same to the small-angle order the
    grades have). An unsymmetric curve shows T₁ / T₂ and E = T₁·T₂·|Δi| / (2(T₁+T₂)), the
    parabola's offset at the PVI.

    The curves are the ones the file draws (what VC-R and VC-L judge); where curves overlap and
    the grade line shortens one, its row says so and the length it has there.
    """
    g = pr.geometry
    curves = {round(c.pvi_m, 6): c for c in g.curves_as_drawn}
    shortened = g.shortened_curves()
    on = _findings_by_pvi(g, pr.findings, lang)
    rows, unsym = [], False
    # The slope before and after each PVI (None before the first, after the last).
    for k, (p, before, after) in enumerate(zip(g.pvis, (None, *g.segments), (*g.segments, None))):
        c = curves.get(round(p.station_m, 6))
        rows.append([k + 1, pr.stationing.show(p.station_m), round(p.elevation_m, 3), *_slope_cells(before, after),
                     *_curve_cells(pr, c, lang), _on_pvi(on.get(k, ""), shortened.get(round(p.station_m, 6)), lang)])
        unsym |= c is not None and c.curve_type == "unsymmetric"
    return _with_chains(rows, pr, lang), unsym


def _on_pvi(findings: str, built, lang: str) -> str:
    """A row's last cell: the findings on it, then, where the grade line shortens its curve
    (``built``, the curve it has there), that the row's curve is as drawn and how long the
    grade line's is."""
    if built is None:
        return findings
    note = _w("shortened", lang, length=f"{settled(built.length_m, 3):.3f}")
    return _t("clauses", lang, SEP).join(filter(None, (findings, note)))


def _with_chains(rows: list[list], pr, lang: str) -> list[list]:
    """The PVI rows with a row for each station equation (断链) where it falls: after the PVI
    whose slope it lies on (before the first PVI, after the last, where it lies beyond them),
    saying the chain and that the slope's length is its length on the road, not the difference
    of its stations."""
    st, g = pr.stationing, pr.geometry
    xs = [p.station_m for p in g.pvis]
    out = list(rows)
    for eq in sorted(st.equations, key=lambda e: e.internal_m, reverse=True):  # from the end: indexes hold
        size_m = eq.back_m - eq.ahead_m
        if abs(size_m) < 5e-4:
            continue
        k = bisect_left(xs, eq.internal_m)  # PVIs before the equation (one at it is shown ahead of it)
        text = _w("chain_row", lang, back=st.written(eq.back_m), ahead=st.written(eq.ahead_m),
                  kind=_w("chain_long" if size_m > 0 else "chain_short", lang), size=st.length_text(abs(size_m)))
        if 0 < k < len(xs):
            a, b = xs[k - 1], xs[k]
            text += _w("chain_slope", lang, a=st.show(a), b=st.show(b), length=st.length_text(b - a),
                       diff=st.length_text(st.shown_m(b) - st.shown_m(a)))
        out.insert(k, [None, _w("chain", lang), *[None] * (len(G_COLS) - 3), text])
    return out


def _slope_cells(before, after) -> list:
    """A PVI's i₁, i₂, Δi [%] and slope length to the next PVI [m], from the segments before and
    after it (None at a profile end: the cells it has not)."""
    return [_r(100 * before.grade, 3) if before is not None else None,
            _r(100 * after.grade, 3) if after is not None else None,
            round(100 * (after.grade - before.grade), 3) if before is not None and after is not None else None,
            round(after.length_m, 3) if after is not None else None]


def _curve_cells(pr, c, lang: str) -> list:
    if c is None:
        return [None] * 6
    kind = catalogue.word("kind", c.kind, lang)
    tangent, external = tangent_external(c)
    return [kind, round(c.radius_m, 1), tangent, external, pr.stationing.show(c.start_m), pr.stationing.show(c.end_m)]


def tangent_external(c) -> tuple:
    """A curve's T [m] (T₁ / T₂ as text for an unsymmetric one) and E [m] (None: no radius),
    each to the mm by the one rounding (:func:`..numbers.settled`): two curves of the same
    size read the same E wherever the reports show it."""
    t1, t2 = c.pvi_m - c.start_m, c.end_m - c.pvi_m
    if c.curve_type == "unsymmetric" and abs(t1 - t2) > 1e-6:
        return (f"{settled(t1, 3):.3f} / {settled(t2, 3):.3f}",
                settled(t1 * t2 * abs(c.grade_out - c.grade_in) / (2 * (t1 + t2)), 3))
    t = c.length_m / 2
    return settled(t, 3), settled(t * t / (2 * c.radius_m), 3) if c.radius_m else None


def _findings_by_pvi(g, findings, lang: str) -> dict[int, str]:
    """Row k: the findings on PVI k's curve (VC-R, VC-L: at or around the PVI) and on the slope
    from PVI k to the next one (the others: every slope their stretch overlaps)."""
    xs = [p.station_m for p in g.pvis]
    out: dict[int, list[str]] = {}
    for f in findings:
        text = f"{f.code} {catalogue.severity(f.severity, lang)}"
        for k in _finding_rows(f, xs):
            if text not in out.setdefault(k, []):
                out[k].append(text)
    return {k: _t("clauses", lang, SEP).join(v) for k, v in out.items()}


def _finding_rows(f, xs: list[float]) -> list[int]:
    """The rows (PVIs at stations ``xs``) a finding is listed on: a curve's, the PVI nearest its
    middle; another, every slope its stretch overlaps."""
    if f.code in CURVE_CODES:
        middle_m = 0.5 * (f.start_m + f.end_m)
        return [min(range(len(xs)), key=lambda k: abs(xs[k] - middle_m))]
    return [k for k in range(len(xs) - 1) if min(f.end_m, xs[k + 1]) - max(f.start_m, xs[k]) > 1e-6]
