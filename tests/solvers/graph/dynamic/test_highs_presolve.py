"""An option master on which HiGHS 1.16's presolve cycled past its time limit (the 8-agent
random tree, α = 3/10, two adversaries, ``strict``; bench/RESULTS.md, fourteenth session):
with the masters' options it ends within its limit.  The run is a subprocess killed after
60 s, so a regression fails instead of hanging the suite."""

import subprocess
import sys
from pathlib import Path

MODEL = Path(__file__).parent / "data" / "highs_presolve_cycle.mps.gz"

_RUN = """
import gzip, shutil, sys, tempfile, time
import highspy
from solvers.graph.dynamic.master import _OPTIONS
with tempfile.NamedTemporaryFile(suffix=".mps") as f:
    with gzip.open(sys.argv[1], "rb") as src:
        shutil.copyfileobj(src, f)
    f.flush()
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.readModel(f.name)
for key, value in _OPTIONS:
    h.setOptionValue(key, value)
h.setOptionValue("time_limit", 5.0)
start = time.perf_counter()
h.run()
print(h.getModelStatus().name, time.perf_counter() - start)
"""


def test_the_master_that_cycled_in_presolve_ends_within_its_limit():
    root = Path(__file__).resolve().parents[4]
    run = [sys.executable, "-c", _RUN, str(MODEL)]
    done = subprocess.run(run, capture_output=True, text=True, timeout=60, cwd=root)
    assert done.returncode == 0, done.stderr
    status, seconds = done.stdout.splitlines()[-1].split()  # after HiGHS's banner
    assert status in ("kOptimal", "kTimeLimit") and float(seconds) < 10.0
