"""Numba's compiler lock reaches across processes (gearvib.solver.compile_lock)."""

import subprocess
import sys
import threading

from numba import njit
from numba.core.compiler_lock import global_compiler_lock

import gearvib.solver  # noqa: F401 - registers the machine-wide lock

HOLDER = """
import sys
import gearvib.solver
from numba.core.compiler_lock import global_compiler_lock
with global_compiler_lock:
    print("held", flush=True)
    sys.stdin.readline()
"""


def test_a_compilation_waits_while_another_process_compiles() -> None:
    holder = subprocess.Popen(
        [sys.executable, "-c", HOLDER], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True
    )
    try:
        assert holder.stdout is not None and holder.stdout.readline().strip() == "held"
        compiled = threading.Event()

        def compile_here() -> None:
            njit(lambda x: x + 1)(1)
            compiled.set()

        thread = threading.Thread(target=compile_here, daemon=True)
        thread.start()
        assert not compiled.wait(2.0), "compiled while another process held the compiler lock"
        assert holder.stdin is not None
        holder.stdin.write("\n")
        holder.stdin.flush()
        assert compiled.wait(120.0)
    finally:
        holder.kill()
        holder.wait()


def test_the_lock_is_reentrant_as_numbas_is() -> None:
    with global_compiler_lock, global_compiler_lock:
        assert njit(lambda x: 2 * x)(3) == 6
