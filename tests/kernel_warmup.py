"""Compile, in one process before the suite's processes start, the numba kernels of the jobs the
service tests run in several worker processes at once.

Numba's disk cache is not safe for processes compiling the same functions at the same time
(numba issues 4807 and 10128): on a cold cache (a fresh clone), two Celery pool processes
starting the same sweep together once failed with "no compiled object yet". With the kernels
compiled and cached here first, the later processes only load them. On a warm cache this takes
a few seconds; on a cold one it is compilation the suite would do anyway.
"""

from typing import Any

from chaos_driver import chaos_specs
from fault_injection import slow_sweep

from gearvib.jobs.inline import run_job_inline


def warmup_specs() -> list[dict[str, Any]]:
    """One job of each kind the service tests submit: geometry, planetary geometry and modes, and
    the multiple-scales closed form with its numerical sweep (short and long steps)."""
    kinds = chaos_specs(3, cancel_every=10**6, numerical_every=3)
    quick = slow_sweep(2, periods=20)
    quick["options"].update(numerical_Omega_step=0.1)
    specs = [{k: v for k, v in spec.items() if k not in ("_cancel", "force")} for spec in kinds]
    return specs + [{k: v for k, v in quick.items() if k != "force"}]


def warm_kernels() -> None:
    """Run :func:`warmup_specs` in this process (each result is discarded)."""
    for spec in warmup_specs():
        run_job_inline(spec)
