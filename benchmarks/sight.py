"""Sight distance's share of a road's check (issue 25), run by hand (docs/performance.md).

  python benchmarks/sight.py [--km 100] [--speed 40] [--repeat 5]

The synthetic mountain road of ``make_profiles.road`` (LandXML, PVIs with parabolic curves) is
read once; then, taking turns, best of N: the whole profile check (``pipeline.check_profile``,
JTG, --road-class 3 so that every sight kind runs, with and without the scenic simulation) and
the sight computation alone (``rules.sight.runs``: SSD, SSD-TRUCK, MSD, HSD, both directions),
and the same with the computation as it was before it was vectorised (``tests/sight_reference.py``,
the before of docs/performance.md, checked to give the same stretches: their ends to 10 µm, their
lowest values to 1 µm). CPU seconds of this
process (``time.process_time``), so that the other core's load counts less.
"""

import argparse
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))
sys.path.insert(0, str(HERE.parent / "tests"))
import make_profiles
import sight_reference

from alignment_check import readers, rules
from alignment_check.config import vehicle as vehicles
from alignment_check.geometry import build as build_geometry
from alignment_check import ruleset as rs_mod
from alignment_check.pipeline import Options, check_profile, context


def best(fn, repeat: int) -> float:
    t = float("inf")
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        t = min(t, time.process_time() - t0)
    return t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--km", type=float, default=100)
    ap.add_argument("--speed", type=float, default=40)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "road.xml"
        path.write_text(make_profiles.landxml(make_profiles.road(a.km)))
        prof = readers.read(str(path)).profiles[0]
    jtg = rs_mod.load("jtg")
    plain = Options(design_speed_kmh=a.speed, road_class=3)
    simulated = replace(plain, vehicle=vehicles.load("jinlong-xmq6801g"))
    geometry = build_geometry(prof)
    ctx = context(prof, geometry, jtg, a.speed, plain)
    runs = rules.sight.runs(jtg, ctx)
    fast = rules.sight.analyse_all

    def before():
        rules.sight.analyse_all = lambda pieces, requests: [sight_reference.analyse(pieces, s, d) for s, d in requests]
        try:
            return rules.sight.runs(jtg, ctx)
        finally:
            rules.sight.analyse_all = fast

    old = before()
    assert [len(r.stretches) for r in old] == [len(r.stretches) for r in runs]
    # the same stretches: ends to 10 µm (each solved to 1 µm or better), lowest values to 1 µm
    assert all(abs(x.lowest_m - y.lowest_m) < 1e-6 and abs(x.start_m - y.start_m) < 1e-5 and abs(x.end_m - y.end_m) < 1e-5
               for p, q in zip(runs, old) for x, y in zip(p.stretches, q.stretches))
    times = {"check (JTG, no simulation)": [], "check (JTG + bus simulated both ways)": [], "sight alone": [],
             "sight alone, before (tests/sight_reference.py)": []}
    for _ in range(a.repeat):  # the cases take turns: the machine's speed drifts
        times["check (JTG, no simulation)"].append(best(lambda: check_profile(prof, jtg, plain), 1))
        times["check (JTG + bus simulated both ways)"].append(best(lambda: check_profile(prof, jtg, simulated), 1))
        times["sight alone"].append(best(lambda: rules.sight.runs(jtg, ctx), 1))
        times["sight alone, before (tests/sight_reference.py)"].append(best(before, 1))
    print(f"{a.km:g} km, {len(prof.pvis)} PVIs, {a.speed:g} km/h: {len(runs)} sight runs, "
          f"{sum(len(r.stretches) for r in runs)} stretches short, {sum(len(r.station_m) for r in runs)} record samples")
    sight = min(times["sight alone"])
    for name, ts in times.items():
        t = min(ts)
        extra = f"; sight is {100 * sight / t:.0f} % of it, the rest {t - sight:.3f} s" if name.startswith("check") else ""
        print(f"  {name}: {t:.3f} s CPU (best of {a.repeat}){extra}")


if __name__ == "__main__":
    main()
