"""The Celery application, configured for crash-safe, long-running solver chunks.

Late acks with reject-on-worker-loss redeliver a chunk whose worker died; prefetch 1 keeps long
chunks from queueing behind each other on one worker; the broker's visibility timeout exceeds
the hard time limit so a running chunk is never handed to a second worker.
"""

from celery import Celery

from gearvib.config import get_settings

TASK_RUN_CHUNK = "gearvib.run_chunk"


def make_celery() -> Celery:
    """A Celery app for the configured broker (``GEARVIB_BROKER_URL``)."""
    settings = get_settings()
    app = Celery("gearvib", broker=settings.broker_url, include=["worker.tasks"])
    app.conf.update(
        task_acks_late=True,
        task_reject_on_worker_lost=True,
        worker_prefetch_multiplier=1,
        task_soft_time_limit=settings.task_soft_time_limit_s,
        task_time_limit=settings.task_hard_time_limit_s,
        broker_transport_options={"visibility_timeout": settings.visibility_timeout_s},
        broker_connection_retry_on_startup=True,
        task_ignore_result=True,
        task_serializer="json",
        accept_content=["json"],
        worker_hijack_root_logger=False,
    )
    return app


celery_app = make_celery()
