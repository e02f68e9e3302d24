"""Benchmark of issue 7: phasing rules for P = 50, and the phasing search, 1 and 2 processes.

The search chunks of the ``phasing-search`` plan are run in turn, then on a warm 2-process
``concurrent.futures`` pool (start-up excluded). Run: .venv/bin/python bench/bench_phasing.py
"""

import json
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from statistics import median
from typing import Any

from gearvib.analyses.base import no_progress
from gearvib.analyses.phasing import ANALYSES
from gearvib.schemas.phasing_analysis import (
    PhasingOptions,
    PhasingSearchOptions,
    PhasingSearchSpace,
)
from gearvib.schemas.planetary import PlanetaryDesign
from gearvib.solver.phasing.rules import phasing_rules
from gearvib.solver.planetary.assembly import equal_angles

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
SEARCH = next(a for a in ANALYSES if a.name == "phasing-search")
PHASING = next(a for a in ANALYSES if a.name == "phasing")


def timed(call: Any, repeats: int) -> float:
    """Median wall time of ``call()`` in seconds."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return median(times)


def _chunk(args: tuple[dict, dict, dict]) -> dict:
    space, options, chunk = args
    return SEARCH.run_chunk(
        PhasingSearchSpace.model_validate(space),
        PhasingSearchOptions.model_validate(options),
        chunk,
        no_progress,
    )


def search(space: dict, options: dict, pool: ProcessPoolExecutor | None) -> tuple[float, int, int]:
    """Wall time of plan + chunks + assemble (pool already started); candidates, chunks."""
    start = time.perf_counter()
    design, opts = (
        PhasingSearchSpace.model_validate(space),
        PhasingSearchOptions.model_validate(options),
    )
    chunks = SEARCH.plan(design, opts)
    work = [(space, options, c) for c in chunks]
    outputs = (
        [_chunk(w) for w in work]
        if pool is None
        else list(pool.map(_chunk, work, chunksize=max(1, len(work) // 8)))
    )
    result = SEARCH.assemble(design, opts, outputs)
    return time.perf_counter() - start, result.candidates, len(chunks)


def main() -> None:
    rules = timed(lambda: phasing_rules(30, 70, equal_angles(4), 50), 200)
    print(f"rules, P = 50, N = 4:                 {rules * 1e3:8.3f} ms   (target < 5 ms)")
    rules8 = timed(lambda: phasing_rules(31, 73, equal_angles(8), 50), 200)
    print(f"rules, P = 50, N = 8:                 {rules8 * 1e3:8.3f} ms")
    spec = json.loads((EXAMPLES / "phasing--table5.1-p4.json").read_text())
    design = PlanetaryDesign.model_validate(spec["design"])
    for verify in (False, True):
        options = PhasingOptions(harmonics=50, verify=verify)
        full = timed(lambda o=options: PHASING.run_chunk(design, o, {}, no_progress), 20)
        print(f"phasing analysis, P = 50, verify={verify!s:5}: {full * 1e3:8.3f} ms")

    example = json.loads(
        (EXAMPLES / "phasing-search--ratio4.5-no-torque-thrust-h1-3.json").read_text()
    )
    space, options = example["design"], example["options"]
    big = space | {
        "sun_teeth_max": 400,
        "ring_teeth_max": 1200,
        "planet_count_min": 2,
        "planet_count_max": 16,
    }
    cases = [
        ("Z_s 12-60, Z_r 40-200, N 3-8 (target < 10 s)", space, options),
        ("Z_s 12-400, Z_r 40-1200, N 2-16", big, options),
    ]
    with ProcessPoolExecutor(2) as pool:
        list(
            pool.map(
                _chunk,
                [
                    (space, options, c)
                    for c in SEARCH.plan(
                        PhasingSearchSpace.model_validate(space),
                        PhasingSearchOptions.model_validate(options),
                    )
                ],
            )
        )
        for label, case_space, case_options in cases:
            runs = [search(case_space, case_options, None) for _ in range(3)]
            one, candidates, chunks = min(runs)
            two = min(search(case_space, case_options, pool)[0] for _ in range(3))
            print(f"search {label}: {candidates} candidates, {chunks} chunks")
            print(
                f"    best of 3: 1 process {one:7.3f} s, 2-process pool {two:7.3f} s, "
                f"speed-up {one / two:.2f}"
            )


if __name__ == "__main__":
    main()
