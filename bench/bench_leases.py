"""What the lease machinery costs a chunk: the same numerical-sweep chunk run through
``execute_chunk`` (claim under a lease, progress, completion) with no heartbeat, and with a
heartbeat thread renewing and sweeping every 0.25 s in the computing process itself — harsher
than production, where the node's heartbeat (every lease / 4 = 15 s) runs in another process.
Wall-clock and CPU time (of the computing process, its heartbeat thread included) are both
reported with every run: on a machine whose cores other work shares, identical runs differ by
far more than 2 % in either clock, and only the spread of the runs tells whether an overhead
was measured. So it also times the lease work itself, which noise cannot hide: a claim under a
lease against a plain claim, one heartbeat (record the node, renew its process's lease) and one
sweep, each averaged over many calls, and adds up what the default settings ask during one
chunk (one claim; a beat every ``GEARVIB_CHUNK_HEARTBEAT_S`` and a sweep every
``SWEEP_INTERVAL_S``, counted in full although the node runs them in its own process), as a
share of the chunk's time. Also prints the longest gap of that in-process heartbeat during the
chunk's compiled calls: the reason leases are renewed by the node, not by the computing process.

    .venv/bin/python bench/bench_leases.py [--repeats 3] [--points 3] [--periods 3000]
"""

import argparse
import os
import statistics
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

from fault_injection import slow_sweep

from gearvib.analyses import REGISTRY
from gearvib.config import get_settings
from gearvib.jobs.execution import execute_chunk
from gearvib.jobs.leases import SWEEP_INTERVAL_S, Heartbeat, node_id, process_owner
from gearvib.jobs.spec import parse_spec, spec_hash
from gearvib.jobs.store import JobStore

BAND = 1
"""The chunk timed: the first numerical sweep band."""


class GapMeter(Heartbeat):
    """A heartbeat that also records the longest time between two of its ticks."""

    def __init__(self, store: JobStore) -> None:
        super().__init__(store, "bench", 1, lambda *_: None, node=node_id(os.getppid()))
        self.period_s = 0.25
        self.ticks: list[float] = []

    def beat(self) -> None:
        self.ticks.append(time.monotonic())
        super().beat()

    def longest_gap_s(self) -> float:
        return max((b - a for a, b in zip(self.ticks, self.ticks[1:])), default=0.0)


def run_band(
    store: JobStore, document: dict[str, object], heartbeat: bool
) -> tuple[float, float, float]:
    """Seconds to run the band of a fresh job, wall clock and CPU of this process (the
    heartbeat thread's included), and the longest heartbeat gap (0 without)."""
    spec = parse_spec(document)
    analysis = REGISTRY[spec.analysis]
    descriptors = analysis.plan(spec.design, spec.options)
    job = store.create_job(
        spec.analysis, spec.model_dump(mode="json"), spec_hash(spec), descriptors
    )
    meter = GapMeter(store) if heartbeat else None
    if meter is not None:
        meter.start()
    start, cpu_start = time.perf_counter(), time.process_time()
    execute_chunk(store, job.id, BAND)
    elapsed, cpu = time.perf_counter() - start, time.process_time() - cpu_start
    gap = 0.0
    if meter is not None:
        meter.stop()
        gap = meter.longest_gap_s()
    assert store.pending_chunks(job.id) == [i for i in range(len(descriptors)) if i != BAND]
    return elapsed, cpu, gap


def mean_s(call: Callable[[int], object], count: int) -> tuple[float, float]:
    """Mean wall-clock and CPU seconds of ``count`` calls of ``call`` (given the call number)."""
    start, cpu = time.perf_counter(), time.process_time()
    for number in range(count):
        call(number)
    return (time.perf_counter() - start) / count, (time.process_time() - cpu) / count


def lease_work_s(store: JobStore, count: int = 200) -> dict[str, tuple[float, float]]:
    """Mean wall-clock and CPU seconds of a plain claim, a claim under a lease, a heartbeat and a
    sweep, on jobs of one chunk in ``store``, ``count`` of them running under this process's
    lease (renewed by each heartbeat)."""
    plain = [store.create_job("bench", {}, "p" * 64, [{}]).id for _ in range(count)]
    leased = [store.create_job("bench", {}, "l" * 64, [{}]).id for _ in range(count)]
    lease_s = get_settings().chunk_lease_s
    claim = mean_s(lambda n: store.start_chunk(plain[n], 0), count)
    claim_leased = mean_s(
        lambda n: store.start_chunk(leased[n], 0, process_owner(), lease_s), count
    )
    beat = GapMeter(store)
    return {
        "claim": claim,
        "claim under a lease": claim_leased,
        "heartbeat": mean_s(lambda _: beat.beat(), count),
        "sweep": mean_s(lambda _: beat.sweep(), count),
    }


def lease_share(work: dict[str, tuple[float, float]], chunk_s: float) -> float:
    """The lease work the default settings ask during a chunk of ``chunk_s``, over ``chunk_s``:
    the claim's extra wall time (in the chunk's process) and the CPU of the node's beats and
    sweeps (another process, competing for the cores)."""
    settings = get_settings()
    extra = work["claim under a lease"][0] - work["claim"][0]
    extra += (chunk_s / settings.heartbeat_s + 1) * work["heartbeat"][1]
    extra += (chunk_s / SWEEP_INTERVAL_S + 1) * work["sweep"][1]
    return extra / chunk_s


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--points", type=int, default=4, help="frequencies in the band")
    parser.add_argument("--periods", type=int, default=3000, help="periods per frequency")
    args = parser.parse_args()
    document = slow_sweep(args.points, periods=args.periods)
    with tempfile.TemporaryDirectory(prefix="gearvib-leases-") as data:
        store = JobStore(f"sqlite:///{Path(data) / 'jobs.sqlite3'}")
        run_band(store, document, heartbeat=False)  # compile and warm up
        plain, beating, gaps = [], [], []
        for _ in range(args.repeats):
            plain.append(run_band(store, document, heartbeat=False)[:2])
            elapsed, cpu, gap = run_band(store, document, heartbeat=True)
            beating.append((elapsed, cpu))
            gaps.append(gap)
        threads = threading.active_count()
        work = lease_work_s(store)
    print(f"band of {args.points} frequencies x {args.periods} periods, {args.repeats} repeats")
    for clock, column in (("wall", 0), ("CPU", 1)):
        base = statistics.median(run[column] for run in plain)
        with_beat = statistics.median(run[column] for run in beating)
        for label, median, runs in (("without", base, plain), ("with", with_beat, beating)):
            listed = ", ".join(f"{run[column]:.3f}" for run in runs)
            print(f"{clock:>4} {label:>7} heartbeat: median {median:.3f} s  (runs {listed})")
        print(f"{clock:>4} overhead: {100 * (with_beat - base) / base:+.2f} % (target < 2 %)")
    print(
        f"in-process heartbeat (0.25 s period): longest gap {max(gaps):.2f} s during the compiled "
        f"calls; threads at the end: {threads}"
    )
    listed = ", ".join(f"{k} {1e3 * w:.2f} / {1e3 * c:.2f}" for k, (w, c) in work.items())
    print(f"lease work, mean of 200 calls, wall / CPU ms: {listed}")
    chunk_s = statistics.median(run[0] for run in plain)
    print(
        f"lease work during one {chunk_s:.2f} s chunk with the default settings (the claim's "
        f"extra wall time, the CPU of every beat and sweep): {100 * lease_share(work, chunk_s):.3f}"
        " % of the chunk (target < 2 %)"
    )


if __name__ == "__main__":
    main()
