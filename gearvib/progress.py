"""Progress reports of a running computation, and how a report stops a cancelled job.

Shared by the analyses, the review and the job runners (which provide the callbacks), below all
of them.
"""

from typing import Protocol


class JobCancelled(Exception):
    """Raised by a progress callback when the job it reports on was cancelled."""


class Progress(Protocol):
    """Progress of one chunk: ``fraction`` in [0, 1]; may raise :class:`JobCancelled`."""

    def __call__(self, fraction: float, message: str = "") -> None: ...


def no_progress(fraction: float, message: str = "") -> None:
    """A progress callback that ignores reports (for direct library calls)."""
