"""Batch benchmark (run by hand; results in docs/performance.md).

  python benchmarks/batch.py [--n 300]

A nested folder of N profiles in three formats (LandXML, GBK CSV, .zdm; 10 km mountain roads),
two broken files and a stray text file; one command audits it with a workbook. Compared with
checking a single one of the files, in the same run.
"""

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import make_profiles  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=300)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        root = Path(d) / "submissions"
        for i in range(a.n):
            p = make_profiles.road(10, seed=i)
            sub = root / f"institute-{i % 7}" / f"project-{i % 13}"
            sub.mkdir(parents=True, exist_ok=True)
            kind = i % 3
            if kind == 0:
                (sub / f"road{i}.xml").write_text(make_profiles.landxml(p))
            elif kind == 1:
                rows = "".join(f"K{int(s // 1000)}+{s % 1000:07.3f},{z:.3f},{0 if L == 0 else 2000}\n" for s, z, L in p)
                (sub / f"road{i}.csv").write_bytes(("桩号,设计高程,竖曲线半径\n" + rows).encode("gbk"))
            else:
                (sub / f"road{i}.zdm").write_text("HINTCAD5.83_ZDM_SHUJU\n%d\n" % len(p) +
                                                  "".join(f"{s:.3f} {z:.3f} {0 if L == 0 else 2000} 0\n" for s, z, L in p))
        (root / "broken1.xml").write_text("<LandXML><Alignments>")
        (root / "broken2.csv").write_bytes(b"\x00\x01\x02" * 100)
        (root / "notes.txt").write_text("cover letter")
        single = next(root.rglob("road0.xml"))
        cmd = [sys.executable, "-m", "alignment_check.cli"]
        t = time.perf_counter()
        subprocess.run(cmd + [str(single), "--format", "json", "-q"], stdout=subprocess.DEVNULL)
        t_single = time.perf_counter() - t
        t = time.perf_counter()
        r = subprocess.run(cmd + [str(root), "--format", "json", "-q", "--out", str(Path(d) / "review.xlsx")],
                           stdout=subprocess.PIPE)
        t_batch = time.perf_counter() - t
        t = time.perf_counter()
        subprocess.run(cmd + [str(root), "--format", "json", "-q"], stdout=subprocess.DEVNULL)
        print(f"batch without the workbook: {time.perf_counter() - t:.2f} s")
        import json
        rep = json.loads(r.stdout)
        print(f"single file: {t_single:.2f} s; batch of {a.n} profiles + 2 broken + 1 stray: {t_batch:.2f} s "
              f"({t_batch / t_single:.1f}x), exit {r.returncode}, files {rep['summary']['files']}, "
              f"failed {rep['summary']['failed']}, skipped {rep['summary']['skipped']}, profiles {rep['summary']['profiles']}")


if __name__ == "__main__":
    main()
