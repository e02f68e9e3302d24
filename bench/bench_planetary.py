"""Benchmark of the planetary modal analysis (issue 6).

* p = 5 (48 DOF): full modal analysis with classification — target under 20 ms on one core;
* p = 20: reduced eigenproblems (5.76), (5.97), (5.105) against the full eigenproblem (5.26),
  both from the same SI model (stiffness assembly included in both) — target at least 10× faster,
  measured in this one run.

Run: .venv/bin/python bench/bench_planetary.py
"""

import json
import os
import time
from collections.abc import Callable
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from gearvib.schemas.planetary import PlanetaryDesign
from gearvib.solver.planetary.mode_classification import classify_modes
from gearvib.solver.planetary.model import planetary_model
from gearvib.solver.planetary.modes import planetary_modes
from gearvib.solver.planetary.reduced import reduced_eigenvalues, reduced_modes

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "planetary-modes--table5.1-p5.json"


def best_ms(work: Callable[[], object], repeat: int = 30) -> float:
    work()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        work()
        times.append(time.perf_counter() - start)
    return 1e3 * min(times)


def main() -> None:
    document = json.loads(EXAMPLE.read_text())["design"]
    design5 = PlanetaryDesign.model_validate(document)

    def full5() -> object:
        model = planetary_model(design5)
        return classify_modes(model, planetary_modes(model))

    t5 = best_ms(full5)
    print(f"p=5  full modal analysis + classification: {t5:7.2f} ms  (target < 20 ms)")

    design20 = PlanetaryDesign.model_validate({**document, "planet_count": 20})
    model20 = planetary_model(design20)
    t_full = best_ms(lambda: planetary_modes(model20), 10)
    t_full_cls = best_ms(lambda: classify_modes(model20, planetary_modes(model20)), 10)
    t_red = best_ms(lambda: reduced_eigenvalues(model20))
    t_red_shapes = best_ms(lambda: reduced_modes(model20), 10)
    print(f"p=20 full eigenproblem (K assembly + eigh):  {t_full:7.2f} ms")
    print(f"p=20 full eigenproblem + classification:     {t_full_cls:7.2f} ms")
    print(
        f"p=20 reduced problems (frequencies, types):  {t_red:7.2f} ms  -> "
        f"{t_full / t_red:5.1f}x faster (target >= 10x)"
    )
    print(
        f"p=20 reduced problems + rebuilt full shapes: {t_red_shapes:7.2f} ms  -> "
        f"{t_full / t_red_shapes:5.1f}x faster"
    )


if __name__ == "__main__":
    main()
