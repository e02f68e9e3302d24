"""Benchmark of the command's start (issue 14): CLI start to the first output of
``gearvib analyses`` — target under 1 s.

Each run is a new process (``python -m gearvib analyses``) timed from its start to the first
byte on stdout; the figure is the median of 5 runs after one warm-up run (the operating system's
file cache warm, as for a user who runs the command twice). ``python -X importtime`` then names
the imports that take longest (cumulative, top level of the gearvib packages and the libraries).

Run: .venv/bin/python bench/bench_cli_start.py
"""

import re
import statistics
import subprocess
import sys
import time

RUNS = 5
TARGET_S = 1.0
COMMAND = [sys.executable, "-m", "gearvib", "analyses"]
IMPORTTIME = re.compile(r"import time:\s+(\d+) \|\s+(\d+) \|(\s*)(\S+)")


def first_output_s() -> float:
    """Seconds from the process start to its first byte on stdout."""
    start = time.perf_counter()
    with subprocess.Popen(COMMAND, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL) as process:
        assert process.stdout is not None
        process.stdout.read(1)
        elapsed = time.perf_counter() - start
        process.stdout.read()
    if process.returncode != 0:
        raise SystemExit(f"{' '.join(COMMAND[1:])} exited {process.returncode}")
    return elapsed


def slowest_imports(count: int = 12) -> list[tuple[float, str]]:
    """The top-level imports (nesting depth 1) with the largest cumulative time, ms."""
    done = subprocess.run(
        [sys.executable, "-X", "importtime", *COMMAND[1:]],
        capture_output=True,
        text=True,
        check=True,
    )
    found = []
    for match in IMPORTTIME.finditer(done.stderr):
        cumulative_us, indent, name = int(match.group(2)), len(match.group(3)), match.group(4)
        if indent <= 2 or name.startswith(("gearvib.", "app.", "worker.")):
            found.append((cumulative_us / 1e3, name))
    return sorted(found, reverse=True)[:count]


def main() -> None:
    first_output_s()
    times = [first_output_s() for _ in range(RUNS)]
    median = statistics.median(times)
    print(
        f"gearvib analyses, start to first output: median {median:.3f} s of {RUNS} "
        f"(min {min(times):.3f}, max {max(times):.3f}); target < {TARGET_S:.0f} s: "
        f"{'met' if median < TARGET_S else 'NOT met'}"
    )
    print("slowest imports (cumulative ms):")
    for ms, name in slowest_imports():
        print(f"  {ms:8.1f}  {name}")


if __name__ == "__main__":
    main()
