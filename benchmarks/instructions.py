"""Instructions (valgrind's cachegrind) of compare.py's commands under several trees of the code
(run by hand; results in docs/performance.md). Unlike CPU seconds they do not vary with the
machine's load.

  python benchmarks/instructions.py --tree OLD_CHECKOUT --tree NEW_CHECKOUT [--n 300]

Each tree is a source checkout, bytecode compiled first, ``PYTHONHASHSEED=0``. Cases: the small
file, the 100 km road and the folder of N roads as JSON with two workers (compare.py's). A
forked worker's count starts at its parent's count at the fork (valgrind follows the fork with
the counters as they were), so the batch's instructions are the parent's plus each worker's
less the parent's count at its fork: measured by the same command with the workers ending at
once and the parent right after forking them (``_FORK_POINT``).
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import compare  # noqa: E402
import make_profiles  # noqa: E402

#: The command with the workers ending as they start and the parent ending once it forked them:
#: each worker's count is then the parent's at its fork. The pool of 36aee75 (concurrent.futures)
#: and the package's own (batch._Pool) both.
_FORK_POINT = """
import os, runpy, sys
from alignment_check import batch
if hasattr(batch, "_Pool"):
    batch._worker = lambda *a, **k: os._exit(0)
    begin = batch._Pool.begin
    def _begin(self, chunks):
        begin(self, chunks)
        os._exit(0)
    batch._Pool.begin = _begin
else:
    import concurrent.futures.process as cfp
    cfp._process_worker = lambda *a, **k: os._exit(0)
    launch = cfp.ProcessPoolExecutor._launch_processes
    def _launch(self):
        launch(self)
        os._exit(0)
    cfp.ProcessPoolExecutor._launch_processes = _launch
sys.argv = [sys.argv[1], *sys.argv[2:]]
runpy.run_module(sys.argv[0], run_name="__main__", alter_sys=True)
"""


def refs(cmd: list[str], env: dict[str, str], cwd: str) -> list[int]:
    """The instructions of each process of the command (valgrind follows forks), in pid order."""
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "cg.%p"
        grind = ["valgrind", "--tool=cachegrind", "--cache-sim=no", f"--cachegrind-out-file={out}"]
        subprocess.run([*grind, *cmd], env=env, cwd=cwd, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, check=False)
        counts = []
        for f in sorted(Path(d).glob("cg.*"), key=lambda p: int(p.suffix[1:])):
            m = re.search(r"^summary:\s+(\d+)", f.read_text(), re.MULTILINE)
            counts.append(int(m.group(1)) if m else 0)
        return counts


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--tree", action="append", required=True, help="a source checkout (repeat)")
    ap.add_argument("--n", type=int, default=300)
    a = ap.parse_args()
    py = sys.executable
    with tempfile.TemporaryDirectory() as d:
        d = Path(d)
        compare.folder(d / "batch", a.n)
        road = d / "road-100km.xml"
        road.write_text(make_profiles.landxml(make_profiles.road(100)))
        (d / "cwd").mkdir()
        rows: dict[str, list[str]] = {"small file, whole command": [], "100 km, 425 PVIs": [],
                                      f"{a.n} profiles, JSON, two workers": []}
        for tree in a.tree:
            env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
            env.update(PYTHONPATH=str(Path(tree).resolve()), PYTHONHASHSEED="0")
            subprocess.run([py, "-m", "compileall", "-q", str(Path(tree) / "alignment_check")],
                           env=env, stdout=subprocess.DEVNULL, check=True)
            entry = ("alignment_check" if (Path(tree) / "alignment_check" / "__main__.py").is_file()
                     else "alignment_check.cli")
            cwd = str(d / "cwd")
            small = refs([py, "-m", entry, str(compare.SAMPLE), "--ruleset", "scenic"], env, cwd)
            big = refs([py, "-m", entry, str(road), "--format", "json", "-q"], env, cwd)
            batch_args = [str(d / "batch"), "--format", "json", "-q", "--jobs", "2"]
            procs = refs([py, "-m", entry, *batch_args], env, cwd)
            fork = refs([py, "-c", _FORK_POINT, entry, *batch_args], env, cwd)
            parent, workers = procs[0], procs[1:]
            at_fork = min(fork[1:]) if len(fork) > 1 else 0
            rows["small file, whole command"].append(f"{sum(small) / 1e6:,.0f} M")
            rows["100 km, 425 PVIs"].append(f"{sum(big) / 1e6:,.0f} M")
            rows[f"{a.n} profiles, JSON, two workers"].append(
                f"{(parent + sum(w - at_fork for w in workers)) / 1e6:,.0f} M")
    print("| command (instructions) | " + " | ".join(Path(t).name for t in a.tree) + " |")
    print("|---|" + "---|" * len(a.tree))
    for name, cells in rows.items():
        print(f"| {name} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
