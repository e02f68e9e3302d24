"""Benchmark: the periodic-orbit continuation of the Table 2.1/2.2 pair against the time sweeps.

Both cover 300–7500 Hz at 200 N·m, ζ = 0.02 in one process (one core), in one run: the time
sweeps are bench_pair_response.py's 200 log-spaced mesh frequencies up and down (every point
integrated to steady state), the continuation the `method: continuation` of pair-response (the
period-1 curve with Floquet stability, folds and bifurcations, and the period-2 branches of its
period doublings). The static mesh cycle and the JIT compilation are done before the clocks
start. Prints both wall and CPU times, the continuation's share of the time sweeps' (target at
most 0.1) with and without the period-2 branches, the load average, the points traced and the
bifurcations found. BLAS runs on one thread (as the time sweeps' numba kernels, one core).

    .venv/bin/python bench/bench_pair_continuation.py [time-sweep points] [step_max]
"""

import json
import os
import sys
import time
from pathlib import Path
from typing import Any

# one core, as the time sweeps' numba kernels: BLAS threads would contend for it
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from gearvib.analyses.base import no_progress
from gearvib.analyses.pair_dynamics import ANALYSES
from gearvib.schemas.gear_pair import GearPairDesign

RESPONSE = next(a for a in ANALYSES if a.name == "pair-response")
EXAMPLE = (
    Path(__file__).resolve().parent.parent
    / "examples"
    / "pair-response--table2.1-modified-helical.json"
)
RANGE_HZ = (300.0, 7500.0)


def _options(**fields: Any) -> Any:
    return RESPONSE.options_model.model_validate(
        {
            "mesh_frequency_start_Hz": RANGE_HZ[0],
            "mesh_frequency_stop_Hz": RANGE_HZ[1],
            "damping_ratio": 0.02,
            **fields,
        }
    )


def _run(design: GearPairDesign, options: Any) -> tuple[float, float, list[dict[str, Any]]]:
    start, cpu = time.perf_counter(), time.process_time()
    results = [
        RESPONSE.run_chunk(design, options, chunk, no_progress)
        for chunk in RESPONSE.plan(design, options)
    ]
    return time.perf_counter() - start, time.process_time() - cpu, results


def main() -> None:
    points = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    step_max = float(sys.argv[2]) if len(sys.argv) > 2 else 3.0
    design = GearPairDesign.model_validate(json.loads(EXAMPLE.read_text())["design"])
    sweeps = _options(points=points, spacing="log", sweeps=["up", "down"])
    continuation = _options(method="continuation", continuation={"step_max": step_max})
    period_one = _options(
        method="continuation",
        continuation={"step_max": step_max, "period_doubled_branches": False},
    )
    warm = _options(mesh_frequency_stop_Hz=310.0, points=2, sweeps=["up"])
    _run(design, warm)
    _run(design, _options(mesh_frequency_stop_Hz=305.0, method="continuation"))
    load = os.getloadavg()[0]
    c_wall, c_cpu, (traced,) = _run(design, continuation)
    p_wall, p_cpu, (single,) = _run(design, period_one)
    t_wall, t_cpu, _ = _run(design, sweeps)
    print(f"load average before: {load:.1f}, after: {os.getloadavg()[0]:.1f}")
    print(f"time sweeps ({points} frequencies up and down): wall {t_wall:.1f} s, CPU {t_cpu:.1f} s")
    print(
        f"continuation (step_max {step_max:g}): wall {c_wall:.1f} s, CPU {c_cpu:.1f} s, "
        f"{sum(len(b['points']) for b in traced['branches'])} points in "
        f"{len(traced['branches'])} branches, converged {traced['converged']}"
    )
    print(f"continuation / time sweeps: wall {c_wall / t_wall:.3f}, CPU {c_cpu / t_cpu:.3f}")
    print(
        f"period-1 curve alone: wall {p_wall:.1f} s, CPU {p_cpu:.1f} s, "
        f"{len(single['branches'][0]['points'])} points; / time sweeps: wall "
        f"{p_wall / t_wall:.3f}, CPU {p_cpu / t_cpu:.3f}"
    )
    for b in traced["bifurcations"]:
        print(f"  {b['type']} at {b['mesh_frequency_Hz']:.1f} Hz (branch {b['branch']})")


if __name__ == "__main__":
    main()
