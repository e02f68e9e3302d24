"""Benchmark of ``planetary-response``: Table 5.1 with p = 5, 200 mesh frequencies × 4 harmonics.

Run: ``.venv/bin/python bench/bench_planetary_response.py`` (pins BLAS to one core).
"""

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import json
import time
from pathlib import Path

from gearvib.jobs.inline import run_job_inline

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "planetary-response--table5.1-p5.json"


def main() -> None:
    spec = json.loads(EXAMPLE.read_text())
    runs = []
    for _ in range(5):
        start = time.perf_counter()
        result = run_job_inline(spec)
        runs.append(time.perf_counter() - start)
    points = len(result["mesh_frequencies_Hz"])
    harmonics = len(result["harmonics"])
    best = min(runs)
    print(f"planetary-response p=5: {points} frequencies x {harmonics} harmonics, 48 DOF")
    print(
        f"  whole job (check, chunks, assemble; best of {len(runs)}): {best * 1e3:.1f} ms  "
        f"({best / (points * harmonics) * 1e6:.1f} us per frequency-harmonic)"
    )
    ratio = max(h["rule_check"]["max_cancellation_ratio"] for h in result["harmonics"])
    print(
        f"  largest cancelled/surviving load ratio: {ratio:.2e}; rules hold: {result['rules_hold']}"
    )


if __name__ == "__main__":
    main()
