"""Benchmark: nonlinear sweep of the Table 2.1/2.2 pair, 200 mesh frequencies, up and down.

The frequencies (log-spaced 300–7500 Hz) span the twist (≈ 430–550 Hz), its subharmonic and the
mesh-deflection (≈ 6.2–6.8 kHz) resonances; every point is run to steady state. The same plan
of fan-out chunks runs in one process pool with 1 worker and then with 2 workers, in one run.
Prints the wall times, the 2-worker speed-up, and the resonance peaks found.

    .venv/bin/python bench/bench_pair_response.py [points]
"""

import json
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

from gearvib.analyses.base import no_progress
from gearvib.analyses.pair_dynamics import ANALYSES
from gearvib.schemas.gear_pair import GearPairDesign

RESPONSE = next(a for a in ANALYSES if a.name == "pair-response")
EXAMPLE = (
    Path(__file__).resolve().parent.parent
    / "examples"
    / "pair-response--table2.1-modified-helical.json"
)


def _spec(points: int) -> tuple[GearPairDesign, Any]:
    document = json.loads(EXAMPLE.read_text())
    design = GearPairDesign.model_validate(document["design"])
    options = RESPONSE.options_model.model_validate(
        {
            "mesh_frequency_start_Hz": 300.0,
            "mesh_frequency_stop_Hz": 7500.0,
            "points": points,
            "spacing": "log",
            "sweeps": ["up", "down"],
            "damping_ratio": 0.02,
            "points_per_band": 20,
            "overlap_points": 4,
        }
    )
    return design, options


def _chunk(args: tuple[int, dict[str, Any]]) -> dict[str, Any]:
    points, chunk = args
    design, options = _spec(points)
    return RESPONSE.run_chunk(design, options, chunk, no_progress)


def _warm(_: int) -> None:
    design, options = _spec(2)
    RESPONSE.run_chunk(design, options, {"sweep": "up", "start": 0, "stop": 1}, no_progress)


def run(points: int, workers: int) -> tuple[float, list[dict[str, Any]]]:
    """Wall time of the whole plan on a pool of ``workers`` (JIT caches warmed first)."""
    design, options = _spec(points)
    chunks = RESPONSE.plan(design, options)
    with ProcessPoolExecutor(workers) as pool:
        list(pool.map(_warm, range(workers)))
        start = time.perf_counter()
        results = list(pool.map(_chunk, [(points, c) for c in chunks]))
        elapsed = time.perf_counter() - start
    return elapsed, results


def main() -> None:
    points = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    one, results = run(points, 1)
    two, _ = run(points, 2)
    design, options = _spec(points)
    result = RESPONSE.assemble(design, options, results)
    print(f"{points} frequencies × up/down, {len(RESPONSE.plan(design, options))} chunks")
    print(f"1 worker: {one:.1f} s   2 workers: {two:.1f} s   speed-up {one / two:.2f}×")
    print(f"unsteady points: {result.unsteady_points}")
    for sweep in ("up", "down"):
        pts = [p for p in result.points if p.sweep == sweep]
        twist = max((p for p in pts if p.mesh_frequency_Hz < 800), key=lambda p: p.rms_twist_deg)
        sub = max(
            (p for p in pts if 800 < p.mesh_frequency_Hz < 1500),
            key=lambda p: p.subharmonic_twist_deg,
        )
        dte = max((p for p in pts if p.mesh_frequency_Hz > 4000), key=lambda p: p.rms_dte_um)
        print(
            f"{sweep:>4}: twist peak {twist.mesh_frequency_Hz:.0f} Hz "
            f"({twist.rms_twist_deg * 1e3:.2f} mdeg), largest subharmonic "
            f"{sub.mesh_frequency_Hz:.0f} Hz ({sub.subharmonic_twist_deg * 1e3:.3f} mdeg), "
            f"mesh-deflection peak {dte.mesh_frequency_Hz:.0f} Hz ({dte.rms_dte_um:.2f} µm, "
            f"contact loss {dte.contact_loss_fraction:.2f})"
        )


if __name__ == "__main__":
    main()
