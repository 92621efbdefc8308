import numpy as np
import pytest

from alignment_check import fit, gradeline
from alignment_check.geometry import build as build_geometry
from alignment_check.model import PVI, Profile


def prof(*pvis, kind="pvi"):
    return Profile("t", "A", "FG", tuple(pvis), kind=kind)


def test_segments_run_pvi_to_pvi():
    g = build_geometry(prof(PVI(0, 100), PVI(600, 124, 45, 45), PVI(950, 110)))
    assert [(s.start_m, s.end_m) for s in g.segments] == [(0, 600), (600, 950)]
    assert g.segments[0].grade == pytest.approx(0.04)
    assert g.segments[1].grade == pytest.approx(-0.04)
    (c,) = g.curves
    assert (c.start_m, c.end_m, c.kind) == (555, 645, "crest")
    assert c.radius_m == pytest.approx(90 / 0.08)  # R = L / |Δg|


def test_near_collinear_pvis_merge_and_are_reported():
    g = build_geometry(prof(PVI(0, 0), PVI(100, 5.0), PVI(200, 10.0004), PVI(300, 15.0), PVI(400, 10)))
    assert [(s.start_m, s.end_m) for s in g.segments] == [(0, 300), (300, 400)]
    assert sum(i.code == "PVI-MERGED" for i in g.issues) == 2


def test_radius_only_gives_length():
    g = build_geometry(prof(PVI(0, 0), PVI(300, 12, radius_m=2000, curve_type="circular"), PVI(700, 4)))
    assert g.curves[0].length_m == pytest.approx(2000 * 0.06)
    assert g.curves[0].radius_m == 2000


def _z(pieces, x):
    for p in pieces:
        if p.start_m - 1e-9 <= x <= p.end_m + 1e-9:
            return p.elevation_at(x), p.grade_at(x)
    raise AssertionError(x)


@pytest.mark.parametrize("lin,lout", [(50, 50), (40, 80), (90, 20)])
def test_grade_line_is_continuous_and_meets_tangents(lin, lout):
    g = build_geometry(prof(PVI(0, 0), PVI(400, 20, lin, lout, curve_type="unsymmetric"), PVI(900, 0)))
    pcs = g.pieces
    for a, b in zip(pcs, pcs[1:]):
        assert a.end_m == pytest.approx(b.start_m)
        assert a.elevation_at(a.end_m) == pytest.approx(b.elevation_at(b.start_m), abs=1e-9)
        assert a.grade_at(a.end_m) == pytest.approx(b.grade_at(b.start_m), abs=1e-12)
    assert _z(pcs, 400 - lin) == pytest.approx((20 - 0.05 * lin, 0.05))
    assert _z(pcs, 400 + lout) == pytest.approx((20 - 0.04 * lout, -0.04))
    # The unsymmetric curve's offset at the PVI: e = l1·l2·Δg / (2(l1 + l2)), by hand.
    e = lin * lout * 0.09 / (2 * (lin + lout))
    assert _z(pcs, 400)[0] == pytest.approx(20 - e)


def test_overlapping_curves_are_an_error_finding_and_clipped_for_the_grade_line():
    from alignment_check import rules, ruleset
    from alignment_check.rules import Context

    g = build_geometry(prof(PVI(0, 0), PVI(100, 5, 60, 60), PVI(180, 1, 50, 50), PVI(400, 10)))
    rs = ruleset.load("jtg")
    (f,) = rules.run(rs, Context(g, 40, rs.between_rows, rs.beyond_last_row, rs.tolerance), ("VC-OVERLAP",))
    # 60 m + 50 m of curve on an 80 m tangent: 110 m > 80 m.
    assert (f.code, f.severity, f.value, f.limit) == ("VC-OVERLAP", "error", 110, 80)
    assert "K0+100.000" in f.message and "K0+180.000" in f.message and "110.0 m of its 80.0 m" in f.message
    assert all(p.end_m > p.start_m for p in g.pieces)


def _sample(pvis, step, noise, seed=1):
    g = build_geometry(prof(*pvis))
    x = np.arange(pvis[0].station_m, pvis[-1].station_m + 1e-9, step)
    z = np.array([_z(g.pieces, xi)[0] for xi in x])
    rng = np.random.default_rng(seed)
    return x, z + rng.normal(0, noise, len(x)) if noise else z


DESIGN = [PVI(0, 1200), PVI(400, 1224, 40, 40), PVI(950, 1270.75, 50, 50), PVI(1250, 1264.75, 60, 60),
          PVI(1600, 1301.5, 60, 60), PVI(2000, 1313.5, 50, 50), PVI(2300, 1291, 40, 40), PVI(2800, 1271)]


@pytest.mark.parametrize("step,noise", [(5.0, 0.0), (2.0, 0.0), (5.0, 0.01), (10.0, 0.005)])
def test_dense_points_recover_tangents_and_curves(step, noise):
    x, z = _sample(DESIGN, step, noise)
    pts = tuple(PVI(float(a), float(b)) for a, b in zip(x, z))
    g = build_geometry(prof(*pts, kind="points"))
    assert len(g.pvis) == len(DESIGN)
    for got, want in zip(g.pvis[1:-1], DESIGN[1:-1]):
        assert got.station_m == pytest.approx(want.station_m, abs=2.0)
    truth = build_geometry(prof(*DESIGN))
    for got, want in zip(g.segments, truth.segments):
        assert 100 * got.grade == pytest.approx(100 * want.grade, abs=0.05)
    for got, want in zip(g.curves, truth.curves):
        assert got.length_m == pytest.approx(want.length_m, abs=max(10.0, 0.25 * want.length_m))
        assert got.kind == want.kind


def test_dense_points_with_large_radius_curves():
    # R = 5000, 5000 and 15 000 m (L = R·|Δg| = 400, 300, 300 m): long flat curves whose
    # straight-looking runs must not be taken for tangents.
    design = [PVI(0, 500), PVI(600, 530, 200, 200), PVI(1100, 515, 150, 150), PVI(1700, 533, 150, 150),
              PVI(2300, 539)]
    x, z = _sample(design, 5.0, 0.0)
    g = build_geometry(prof(*tuple(PVI(float(a), float(b)) for a, b in zip(x, z)), kind="points"))
    truth = build_geometry(prof(*design))
    assert len(g.pvis) == len(design)
    for got, want in zip(g.pvis[1:-1], design[1:-1]):
        assert got.station_m == pytest.approx(want.station_m, abs=2.0)
    for got, want in zip(g.segments, truth.segments):
        assert 100 * got.grade == pytest.approx(100 * want.grade, abs=0.05)
    assert [round(c.radius_m, -2) for c in g.curves] == [5000, 5000, 15000]


@pytest.mark.parametrize("noise", [0.0, 0.01])
def test_curve_length_fit_is_the_least_squares_length(noise):
    """The prefix-sum curve-length search finds the length a brute-force least-squares scan finds."""
    rng = np.random.default_rng(5)
    s, zp, ga, gb, true_length = 500.0, 100.0, 0.04, -0.03, 120.0
    x = np.arange(380.0, 620.0, 2.5)
    z = fit.curves.parabola_model(x, s, zp, ga, gb, true_length) + rng.normal(0, noise, len(x))
    got = float(fit.curves.fit_lengths(x, z, [(s, zp, ga, gb, 380.0, 617.5, None)])[0])
    grid = np.arange(1.0, 235.0, 0.01)
    sse = [float(((z - fit.curves.parabola_model(x, s, zp, ga, gb, L)) ** 2).sum()) for L in grid]
    best = float(grid[int(np.argmin(sse))])
    assert got == pytest.approx(best, abs=0.2)
    assert got == pytest.approx(true_length, abs=0.5 if noise else 0.05)


def test_straight_runs_is_straight_for_every_run():
    """The batched straightness test accepts exactly the windows the rule, applied one run at a
    time with numpy's polyfit, accepts."""
    rng = np.random.default_rng(11)
    pvis = [PVI(0.0, 100.0), PVI(400.0, 116.0, 60.0, 60.0), PVI(700.0, 101.0, 80.0, 80.0),
            PVI(1300.0, 131.0, 40.0, 40.0), PVI(1500.0, 127.0)]
    geo = build_geometry(Profile("t", "A", "FG", tuple(pvis)))
    x = np.arange(0.0, 1500.0, 5.0)
    z = np.array([next(p for p in geo.pieces if p.start_m <= s <= p.end_m).elevation_at(s) for s in x])
    z += rng.normal(0, 0.01, len(x))
    runs = fit.curves.line_runs(x, z, 0.04)

    def straight(i0, i1, eps=0.04):  # the rule, one run at a time, with numpy's own polyfit
        n = i1 - i0
        for a, b in ((i0, i1), (i0 + n // 4, i1), (i0, i1 - n // 4), (i0 + n // 4, i1 - n // 4)):
            xs, zs = x[a:b + 1], z[a:b + 1]
            if len(xs) < 5 or xs[-1] - xs[0] < gradeline.MIN_TANGENT_M:
                continue
            c2 = np.polyfit(xs - xs.mean(), zs, 2)[0]
            if abs(c2) * ((xs[-1] - xs[0]) / 2) ** 2 <= 0.75 * eps:
                return (a, b)
        return None

    want = [straight(i0, i1) for i0, i1 in runs]
    assert fit.curves.straight_runs(x, z, runs, 0.04, gradeline.MIN_TANGENT_M, block=7) == want
    assert any(w is not None for w in want) and any(w is None for w in want)


def test_dense_fit_does_not_import_numpy_ma():
    """numpy.median imports numpy.ma (15 ms of a run's start-up) to check for NaNs; the fit's
    own median does not."""
    import subprocess
    import sys

    code = ("import sys, numpy as np\n"
            "from alignment_check import fit\n"
            "x = np.arange(0.0, 2000.0, 5.0); z = 100 + 0.03 * x - 0.06 * np.maximum(x - 1000, 0)\n"
            "fit.fit_points(x, z)\n"
            "print('numpy.ma' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


# --- issue 15, item 4: the fit's deviation is the true one, and the fit refines -----------------

def _fitted(design, step, noise=0.0):
    x, z = _sample(design, step, noise)
    if x[-1] < design[-1].station_m - 1e-9:  # the end point too
        x = np.append(x, design[-1].station_m)
        z = np.append(z, _z(build_geometry(prof(*design)).pieces, design[-1].station_m)[0])
    return x, z, build_geometry(prof(*tuple(PVI(float(a), float(b)) for a, b in zip(x, z)), kind="points"))


def _stated_mm(g):
    import re

    (msg,) = [i.message for i in g.issues if i.code == "FITTED"]
    return float(re.search(r"within ([\d.]+) mm", msg).group(1))


@pytest.mark.parametrize("step", [2.0, 5.0, 10.0])
def test_short_end_tangents_and_curves_near_both_ends_survive(step):
    """A 30 m sag and a 30 m crest 27 m from the ends, with 12 m end tangents beyond them
    (grades −0.5, 1, −1, 1, −0.5 %): the end tangents and their curves are kept, the fitted grade
    line lies on the points (it ended 189 mm off them, stating 2 mm), and FITTED states the
    deviation build measures."""
    design = [PVI(0, 100), PVI(27, 99.865, 15, 15), PVI(600, 105.595, 150, 150), PVI(1100, 100.595, 100, 100),
              PVI(1500, 104.595, 15, 15), PVI(1527, 104.46)]
    x, z, g = _fitted(design, step)
    truth = build_geometry(prof(*design))
    assert len(g.pvis) == len(design), [(round(p.station_m, 1), round(p.curve_length_m, 1)) for p in g.pvis]
    for got, want in zip(g.segments, truth.segments):
        assert 100 * got.grade == pytest.approx(100 * want.grade, abs=0.05)
    for got, want in zip(g.curves, truth.curves):
        assert got.length_m == pytest.approx(want.length_m, abs=3.0) and got.kind == want.kind
    assert g.fit_deviation_m < 0.005
    assert _stated_mm(g) == pytest.approx(1000 * g.fit_deviation_m, abs=0.051)


def test_fit_states_its_true_deviation_where_it_cannot_reach_the_points():
    """A grade line with a vertical step in it (no tangents-and-curves model reaches it): the fit
    states how far it is off, as build measures it, and warns."""
    x = np.arange(0.0, 1000.0, 5.0)
    z = 100 + 0.02 * x + np.where(x > 500, 0.3, 0.0)
    g = build_geometry(prof(*tuple(PVI(float(a), float(b)) for a, b in zip(x, z)), kind="points"))
    assert g.fit_deviation_m > 0.05
    assert _stated_mm(g) == pytest.approx(1000 * g.fit_deviation_m, abs=0.051)
    assert any(i.code == "FIT-DEVIATION" for i in g.issues)


def test_small_grade_change_survives_the_fit():
    """0.2 % between two 600 m tangents with a 60 m curve (a bow of 1.5 cm): two tangents."""
    design = [PVI(0, 100), PVI(600, 106, 30, 30), PVI(1200, 113.2)]
    _, _, g = _fitted(design, 5.0)
    assert [round(100 * s.grade, 2) for s in g.segments] == [1.0, 1.2]
    assert g.fit_deviation_m < 0.002


def test_two_level_tangents_at_different_heights_stay_two():
    """Level, then −1 %, then level 1.5 m lower: the two level tangents have the same grade but
    do not meet; merging them made one line 330 mm off the points (a case the round trip found)."""
    design = [PVI(0, 200), PVI(150, 200, 41, 41), PVI(300, 198.5, 25, 25), PVI(450, 198.5)]
    _, _, g = _fitted(design, 2.0)
    assert [round(p.station_m, 1) for p in g.pvis] == [0, 150, 300, 450]
    assert [round(c.length_m, 1) for c in g.curves] == [82.0, 50.0]
    assert g.fit_deviation_m < 0.001


def _points(*design):
    """A dense profile (every 5 m) on the grade line of ``design``'s PVIs."""
    truth = build_geometry(prof(*design))
    x = np.arange(0.0, design[-1].station_m + 0.1, 5.0)
    return prof(*(PVI(float(a), _z(truth.pieces, a)[0]) for a in x), kind="points")


@pytest.mark.parametrize("design, said, curves", [
    # a grade break with no curve (the trial's 3D centreline): it was "2 tangents and 1 vertical
    # curves", while VC-L said the grade break has no vertical curve
    ((PVI(0, 100), PVI(500, 125), PVI(1000, 115)),
     "201 points fitted as 2 tangents and 0 vertical curves, 1 grade break fitted with no curve (", 0),
    ((PVI(0, 100), PVI(500, 125, 50, 50), PVI(1000, 115)),
     "201 points fitted as 2 tangents and 1 vertical curve (", 1),            # singular
    ((PVI(0, 100), PVI(300, 103)), "61 points fitted as 1 tangent and 0 vertical curves (", 0),
])
def test_the_fitted_note_counts_the_curves_the_rules_judge(design, said, curves):
    """#23 (second look, C): the FITTED note counts the grade line's curves (those VC-R and VC-L
    judge) and the grade breaks fitted with none apart, each count singular or plural."""
    from alignment_check import words

    g = build_geometry(_points(*design))
    (note,) = [i for i in g.issues if i.code == "FITTED"]
    assert note.message.startswith(said) and len(g.curves) == curves
    zh = words.issue_text(note, "zh")
    assert zh.startswith(f"{len(_points(*design).pvis)} 个点拟合为 ") and "curve" not in zh
    if curves == 0 and len(design) == 3:
        assert "0 个竖曲线，1 处变坡点拟合为无竖曲线（" in zh


def test_a_curve_too_short_for_its_curvature_to_be_a_float_is_a_kink():
    """A vertical curve of 2.2e-218 m (hypothesis found it: l1·(l1 + l2) underflows to 0) was a
    ZeroDivisionError, an internal error of the file; the grade line kinks at its PVI instead,
    and the curve is still judged (VC-L, VC-R: errors)."""
    from alignment_check import ruleset as rs_mod
    from alignment_check.pipeline import Options, check_profile

    c = 2.2007641857854645e-218
    prof = Profile("t", "A", "FG", (PVI(0, 300), PVI(30, 300, c / 2, c / 2), PVI(60, 301.875)))
    pieces = build_geometry(prof).pieces
    assert [(p.start_m, p.end_m, p.k_per_m) for p in pieces] == [(0, 30, 0.0), (30, 60, 0.0)]
    rep = check_profile(prof, rs_mod.load("jtg"), Options(design_speed_kmh=40))
    assert rep.error is None and {"VC-L", "VC-R"} <= {f.code for f in rep.findings}
