"""One numba compilation at a time on this machine, so that processes share its disk cache safely.

The solver's kernels are compiled with ``cache=True``; numba's cache is not safe for several
processes compiling the same functions at once (numba issues 4807 and 10128): a process can load
a callee another process is writing and fail with "no compiled object yet", as seen on a cold
cache with the API and two Celery nodes starting together. Numba loads, compiles and saves every
cached function under its in-process compiler lock and broadcasts the ``"numba:compiler_lock"``
event around each acquisition; a listener on that event holds a file lock for the same span,
which extends the compiler lock to every process of the machine using the same installation.
The file lock is re-entrant, as the compiler lock is; a process that dies holding it releases it.
"""

import hashlib
import tempfile
from pathlib import Path

from filelock import FileLock
from numba.core import event

PACKAGE_DIR = Path(__file__).resolve().parent
LOCK_PATH = Path(tempfile.gettempdir()) / (
    "gearvib-numba-" + hashlib.sha256(str(PACKAGE_DIR).encode()).hexdigest()[:16] + ".lock"
)
"""One lock per installation (its kernels' cache lives beside its sources)."""


class MachineCompilerLock(event.Listener):
    """Holds :data:`LOCK_PATH` while numba's compiler lock is held in this process."""

    def __init__(self, path: Path = LOCK_PATH) -> None:
        self.lock = FileLock(path)

    def on_start(self, event: event.Event) -> None:
        """Numba is about to take its compiler lock."""
        self.lock.acquire()

    def on_end(self, event: event.Event) -> None:
        """Numba released its compiler lock."""
        self.lock.release()


MACHINE_LOCK = MachineCompilerLock()
event.register("numba:compiler_lock", MACHINE_LOCK)
