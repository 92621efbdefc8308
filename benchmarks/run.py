"""Run the performance benchmarks by hand and print a Markdown table (docs/performance.md).

  python benchmarks/run.py [--repeat 3]

Each case is timed as a whole command (a new Python process, best of N wall times) against
`python -c "import numpy"` (and, for the TIN file, a bare ElementTree iterparse of the same
file) measured in the same run on the same machine. Peak memory is the child's max RSS.
"""

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import make_profiles  # noqa: E402


_RSS = ("import resource, subprocess, sys; subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, "
        "stderr=subprocess.DEVNULL); print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")


def timed(cmd, repeat):
    """Best wall time of ``repeat`` runs, and the peak RSS [MB] of one more run of the command alone."""
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        best = min(best, time.perf_counter() - t)
    out = subprocess.run([sys.executable, "-c", _RSS, *cmd], capture_output=True, text=True).stdout
    return best, int(out.strip() or 0) / 1024


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    py = sys.executable
    check = [py, "-m", "alignment_check.cli"]
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        base, _ = timed([py, "-c", "import numpy"], a.repeat)
        rows = [("python -c 'import numpy'", base, None, "1.0")]
        for km in (1, 10, 100):
            p = make_profiles.road(km)
            xml = d / f"road-{km}km.xml"
            xml.write_text(make_profiles.landxml(p))
            csv = d / f"road-{km}km.csv"
            csv.write_text(make_profiles.points_csv(p))
            t, m = timed(check + [str(xml), "--format", "json", "-q"], a.repeat)
            rows.append((f"{km} km, {len(p)} PVIs, LandXML, scenic + simulation both ways", t, m, f"{t / base:.1f}"))
            t, m = timed(check + [str(csv), "--format", "json", "-q"], a.repeat)
            rows.append((f"{km} km as {int(km * 200)} dense points (CSV), fit + check", t, m, f"{t / base:.1f}"))
        tin = d / "tin.xml"
        tin.write_text(make_profiles.landxml(make_profiles.road(5), make_profiles.tin(60)))
        size = tin.stat().st_size / 1e6
        bare, bare_m = timed([py, "-c", "import sys, xml.etree.ElementTree as ET\nfor e in ET.iterparse(sys.argv[1]): pass", str(tin)], a.repeat)
        t, m = timed(check + [str(tin), "--format", "json", "-q"], a.repeat)
        rows.append((f"bare ElementTree.iterparse of the {size:.0f} MB TIN file", bare, bare_m, "-"))
        rows.append((f"{size:.0f} MB LandXML, TIN before the alignment (vs bare iterparse: {t / bare:.2f}x)", t, m, f"{t / base:.1f}"))
    print("| case | wall s (best of %d) | peak RSS MB | x import numpy |" % a.repeat)
    print("|---|---|---|---|")
    for name, t, m, ratio in rows:
        print(f"| {name} | {t:.2f} | {'' if m is None else f'{m:.0f}'} | {ratio} |")


if __name__ == "__main__":
    main()
