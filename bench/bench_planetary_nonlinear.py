"""Per-step cost of the nonlinear planetary integration against 2p gear-pair steps.

The p = 4 helical set of tests/data/planetary_nonlinear_p4.json (geometry-p4 example, linear
model on tangent means, ring and carrier held by 1e8 N·m/rad rotation springs)
at a 1 kHz mesh frequency: one RK4 step of the 42-DOF planetary model with its 8 grid-tabulated
contact-line meshes (``planetary.nonlinear_integration``), against one RK4 step of the gear-pair
integrator (``pair.integration``) with the same sun-planet mesh kernel on the same step grid,
loaded to the same contact (the pair coordinates of the planetary static state), times 2p.
The pair's 12 × 12 matrices are those of the planet's bearings and inertias; a step's cost does
not depend on their values. CPU time, best of three runs of 20 mesh cycles each.

With ``--sweep N``: the nonlinear sweep of examples/planetary-response--nonlinear-p4.json (the
same set, 800–2000 Hz) at N mesh frequencies up and down, every point run to its steady state
(the analysis' speed-up chunk, with its linear points, and speed-down chunk): wall time of both
chunks on one worker, then on two workers at once (target: one worker ≤ 5 min at N = 100, two
≥ 1.7 × faster), with each chunk's wall and CPU time (CPU well below wall: the workers waited
for a core). The kernels are compiled before the workers fork; the load average before and
after says what else ran.

    .venv/bin/python bench/bench_planetary_nonlinear.py [--sweep 100]
"""

import argparse
import json
import multiprocessing
import os
import time
from pathlib import Path
from typing import Any

import numpy as np

from gearvib.analyses.base import no_progress
from gearvib.analyses.planetary_nonlinear import run_nonlinear_chunk
from gearvib.schemas.planetary_gears import PlanetaryGearsDesign
from gearvib.schemas.planetary_response_analysis import PlanetaryResponseOptions
from gearvib.solver.mesh.grid_force import grid_force_kernel
from gearvib.solver.pair.integration import integrate_cycles as pair_cycles
from gearvib.solver.phasing.nonlinear_rules import set_mesh_phases
from gearvib.solver.planetary.gear_design import gear_set
from gearvib.solver.planetary.nonlinear import prepare_nonlinear, static_state
from gearvib.solver.planetary.nonlinear_integration import integrate_cycles, work_buffers

MESH_FREQUENCY_HZ = 1000.0
CYCLES = 20
ROOT = Path(__file__).resolve().parents[1]


def _design() -> PlanetaryGearsDesign:
    path = ROOT / "tests" / "data" / "planetary_nonlinear_p4.json"
    return PlanetaryGearsDesign.model_validate(json.loads(path.read_text()))


def _best_cpu(run: object, repeats: int = 3) -> float:
    best = np.inf
    for _ in range(repeats):
        start = time.process_time()
        run()  # type: ignore[operator]
        best = min(best, time.process_time() - start)
    return float(best)


def main() -> None:
    gears = gear_set(_design())
    setup = prepare_nonlinear(gears, set_mesh_phases(gears), 0.05)
    steps = setup.steps_per_cycle(MESH_FREQUENCY_HZ)
    args = setup.grid_args(steps)
    q = static_state(setup, steps)
    n = setup.dof_count
    work = work_buffers(n, setup.couplings.count)
    couplings, matrices = setup.couplings_tuple(), setup.matrices()
    samples = setup.settings.samples_per_cycle

    def planetary() -> None:
        integrate_cycles(
            grid_force_kernel,
            args,
            couplings,
            matrices,
            q,
            np.zeros(n),
            MESH_FREQUENCY_HZ,
            steps,
            CYCLES,
            samples,
            work,
        )

    c = setup.couplings
    d, t = float(c.delta[0] @ q[c.dofs[0]]), float(c.tilt[0] @ q[c.dofs[0]])
    pair_q = np.zeros(12)
    pair_q[1], pair_q[9] = t, (d + c.arm_m[0] * t) / c.cos_psi[0]
    planet = setup.model.bodies[3]
    inertia = np.array([planet.j_tilt, planet.j_tilt, planet.j_polar] + [planet.mass] * 3)
    inv_mass = 1 / np.concatenate([inertia, inertia])
    stiffness = np.diag(np.full(12, 5e8))
    pair_args = args[0]

    def pair() -> None:
        pair_cycles(
            grid_force_kernel,
            pair_args,
            inv_mass,
            np.zeros((12, 12)),
            stiffness,
            np.zeros(12),
            np.zeros(12),
            pair_q,
            np.zeros(12),
            MESH_FREQUENCY_HZ,
            steps,
            CYCLES,
            samples,
        )

    planetary()
    pair()
    total = CYCLES * steps
    planetary_step = _best_cpu(planetary) / total
    pair_step = _best_cpu(pair) / total
    meshes = setup.couplings.count
    print(f"steps per cycle {steps}, {total} steps per run, {meshes} meshes, {n} DOFs")
    print(f"planetary step {planetary_step * 1e6:.2f} µs CPU")
    print(
        f"gear-pair step {pair_step * 1e6:.2f} µs CPU; "
        f"{meshes} × = {meshes * pair_step * 1e6:.2f} µs"
    )
    print(
        f"ratio planetary / (2p × pair) = {planetary_step / (meshes * pair_step):.2f}"
        " (target ≤ 1.2)"
    )


EXAMPLE = ROOT / "examples" / "planetary-response--nonlinear-p4.json"
_SWEEP: dict[str, Any] = {}


def _sweep_job(points: int) -> tuple[PlanetaryGearsDesign, PlanetaryResponseOptions]:
    spec = json.loads(EXAMPLE.read_text())
    spec["options"]["nonlinear"]["mesh_frequency_points"] = points
    design = PlanetaryGearsDesign.model_validate(spec["design"])
    return design, PlanetaryResponseOptions.model_validate(spec["options"])


def _chunk(direction: str) -> tuple[float, float, int, int]:
    """Wall and CPU time, points and steady points of one sweep direction (the forked job)."""
    design, options = _SWEEP["job"]
    start, cpu = time.perf_counter(), time.process_time()
    result = run_nonlinear_chunk(design, options, {"index": 0, "sweep": direction}, no_progress)
    points = result["points"]
    steady = sum(p["steady_state"] for p in points if p["sweep"] != "linear")
    return time.perf_counter() - start, time.process_time() - cpu, len(points), steady


def _pool_wall(workers: int) -> float:
    """Wall time of both directions on ``workers`` processes; prints each chunk."""
    start = time.perf_counter()
    with multiprocessing.get_context("fork").Pool(workers) as pool:
        chunks = pool.map(_chunk, ["up", "down"], chunksize=1)
    wall = time.perf_counter() - start
    for direction, (chunk_wall, cpu, count, steady) in zip(("up", "down"), chunks):
        print(
            f"  {workers} worker(s), {direction}: {count} points ({steady} nonlinear steady), "
            f"{chunk_wall:.1f} s wall, {cpu:.1f} s CPU"
        )
    return wall


def sweep_benchmark(points: int) -> None:
    """Up and down sweeps of ``points`` frequencies on one worker, then on two."""
    _SWEEP["job"] = _sweep_job(points)
    design, options = _sweep_job(2)
    run_nonlinear_chunk(design, options, {"index": 0, "sweep": "up"}, no_progress)
    print(f"load average before: {os.getloadavg()[0]:.2f} (1 min), {os.cpu_count()} cores")
    one = _pool_wall(1)
    two = _pool_wall(2)
    print(f"one worker {one:.1f} s (target ≤ 300 s at 100 points), two workers {two:.1f} s")
    print(f"speed-up two / one = {one / two:.2f} (target ≥ 1.7)")
    print(f"load average after: {os.getloadavg()[0]:.2f} (1 min)")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sweep", type=int, default=0, help="mesh frequencies per direction")
    sweep_points = parser.parse_args().sweep
    main()
    if sweep_points:
        sweep_benchmark(sweep_points)
