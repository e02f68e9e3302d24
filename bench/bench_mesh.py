"""Benchmark of the Chapter 2 mesh model (issue 3): one mesh cycle, and the numba kernel.

Run: .venv/bin/python bench/bench_mesh.py
Prints the time of one static mesh cycle of the Table 2.1/2.2 helical pair (64 positions,
40 segments per contact line, full contact iteration at every position) and the speed of the
numba generalized-force kernel against the plain-numpy reference used as the test oracle.
"""

import json
import time
from pathlib import Path

import numpy as np
from numba import njit

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.bearings import bearing_matrix
from gearvib.solver.mesh.cycle import run_mesh_cycle
from gearvib.solver.mesh.force import (
    PairMesh,
    generalized_force_kernel,
    reference_generalized_force,
)
from gearvib.solver.mesh.static_solution import solve_static

EXAMPLE = (
    Path(__file__).resolve().parent.parent / "examples" / "mesh--table2.1-modified-helical.json"
)


def best_of(repeats: int, func) -> float:  # type: ignore[no-untyped-def]
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        func()
        times.append(time.perf_counter() - start)
    return min(times)


@njit
def _kernel_loop(
    params: np.ndarray, profile: np.ndarray, lead: np.ndarray, q: np.ndarray, n: int
) -> float:
    acc = 0.0
    for k in range(n):
        acc += generalized_force_kernel(params, profile, lead, q, k / n)[2]
    return acc


def main() -> None:
    design = GearPairDesign.model_validate(json.loads(EXAMPLE.read_text())["design"])
    mesh = PairMesh.from_design(design, segments_per_line=40)
    bearings = bearing_matrix(design)
    positions = np.arange(64) / 64

    run_mesh_cycle(design, positions=4, mesh=mesh)
    warm = best_of(5, lambda: run_mesh_cycle(design, positions=64, mesh=mesh))
    cold = best_of(
        3, lambda: [solve_static(mesh, bearings, 200.0, float(p), twist_rad=0.0) for p in positions]
    )
    free_twist = best_of(
        3, lambda: [solve_static(mesh, bearings, 200.0, float(p)) for p in positions]
    )
    print("mesh cycle, Table 2.1/2.2 helical pair, 64 positions, 40 segments/line, one core:")
    print(
        f"  analysis path (warm-started contact state, with contact pattern): {warm * 1e3:8.1f} ms"
    )
    print(
        f"  every position from full contact, γ = 0 specified:                {cold * 1e3:8.1f} ms"
    )
    print(
        "  every position from full contact, twist free on bearings:         "
        f" {free_twist * 1e3:8.1f} ms"
    )
    print(f"  target < 500 ms: {'met' if max(warm, cold, free_twist) < 0.5 else 'NOT met'}")

    q = np.zeros(12)
    q[2] = 6e-6 / mesh.frame.base_radius_pinion_m
    q[1], q[7] = 2e-4, -1e-4
    n = 2000
    _kernel_loop(*mesh.kernel_args, q, 8)
    in_numba = best_of(5, lambda: _kernel_loop(*mesh.kernel_args, q, n)) / n
    from_python = best_of(3, lambda: [mesh.generalized_force(q, k / 200) for k in range(200)]) / 200
    reference = (
        best_of(3, lambda: [reference_generalized_force(mesh, q, k / 50) for k in range(50)]) / 50
    )
    print(f"generalized force g(q, position), {mesh.field.n_segments} segment slots:")
    print(f"  numba kernel inside @njit code: {in_numba * 1e6:8.2f} µs/call")
    print(f"  numba kernel called from Python: {from_python * 1e6:8.2f} µs/call")
    print(f"  plain-numpy reference (oracle):  {reference * 1e6:8.2f} µs/call")
    print(
        f"  speed-up {reference / in_numba:6.1f}x inside numba, "
        f"{reference / from_python:6.1f}x from Python (target ≥ 20x)"
    )


if __name__ == "__main__":
    main()
