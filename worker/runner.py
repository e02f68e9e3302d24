"""The distributed runner: chunks become Celery tasks on the broker."""

from typing import Any

from kombu.exceptions import OperationalError

from gearvib.jobs.execution import RunnerUnavailable
from gearvib.jobs.leases import Sweeper
from gearvib.jobs.store import JobStore
from worker.celery_app import (
    BROKER_CONNECT_TIMEOUT_S,
    TASK_RUN_CHUNK,
    broker_backlog,
    celery_app,
)


class CeleryRunner:
    """Sends each chunk as a ``gearvib.run_chunk`` task; workers may be on any machine.

    The API also sweeps the store for chunks whose lease expired or whose message was lost and
    sends them again, so that a lost node's chunks come back even while no other worker node
    runs a heartbeat, and a job submitted while the broker was down is sent once it is back.
    """

    name = "celery"

    def __init__(self, store: JobStore) -> None:
        self._sweeper = Sweeper(store, self.submit, backlog=broker_backlog).start()

    def shutdown(self) -> None:
        """Stop sweeping."""
        self._sweeper.stop()

    def submit(self, job_id: str, chunk_indices: list[int]) -> None:
        """Queue one task per chunk; :class:`RunnerUnavailable`
        when the broker does not take them."""
        try:
            for idx in chunk_indices:
                celery_app.send_task(TASK_RUN_CHUNK, args=[job_id, idx])
        except (OperationalError, OSError) as error:
            raise RunnerUnavailable(job_id, f"the broker is unavailable: {error}") from error

    def health(self) -> dict[str, Any]:
        """Whether the broker answers, and how many workers reply to a ping."""
        try:
            with celery_app.connection_for_write() as connection:
                connection.ensure_connection(
                    max_retries=1, interval_start=0, timeout=BROKER_CONNECT_TIMEOUT_S
                )
        except Exception as error:  # noqa: BLE001 - any broker failure is "not ok"
            return {"mode": self.name, "ok": False, "error": str(error)}
        replies = celery_app.control.ping(timeout=0.5) or []
        return {"mode": self.name, "ok": True, "workers": len(replies)}
