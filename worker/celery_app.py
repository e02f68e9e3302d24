"""The Celery application, configured for crash-safe, long-running solver chunks.

Late acks with reject-on-worker-loss redeliver at once a chunk whose pool process died. A chunk
whose whole worker node died stays unacknowledged in Redis until a live worker's periodic sweep
finds it older than the visibility timeout and hands it out again; the sweep runs every
``visibility / 4`` seconds (at most 10), and at a worker's start. The visibility timeout must
exceed the hard time limit, or a chunk still running would be handed to a second worker.
Prefetch 1 keeps long chunks from queueing behind each other on one worker. Publishing retries
briefly and then fails, so that a request never hangs on a broker that is down.
"""

from celery import Celery

from gearvib.config import Settings, get_settings

TASK_RUN_CHUNK = "gearvib.run_chunk"
BROKER_CONNECT_TIMEOUT_S = 2.0


def check_limits(settings: Settings) -> None:
    """Refuse time limits Celery would not apply as configured (ValueError naming the settings)."""
    soft, hard, visibility = (
        settings.task_soft_time_limit_s,
        settings.task_hard_time_limit_s,
        settings.visibility_timeout_s,
    )
    if soft >= hard:
        # Celery's prefork pool arms the hard limit only once the soft one has passed.
        raise ValueError(
            f"GEARVIB_TASK_SOFT_TIME_LIMIT_S ({soft}) must be below "
            f"GEARVIB_TASK_HARD_TIME_LIMIT_S ({hard})"
        )
    if visibility <= hard:
        raise ValueError(
            f"GEARVIB_BROKER_VISIBILITY_TIMEOUT_S ({visibility}) must exceed "
            f"GEARVIB_TASK_HARD_TIME_LIMIT_S ({hard}): a chunk still running would "
            "be handed to a second worker"
        )


def transport_options(settings: Settings) -> dict[str, float | int]:
    """Redis transport options: redelivery of lost chunks, connection timeouts."""
    visibility = settings.visibility_timeout_s
    return {
        "visibility_timeout": visibility,
        "unacked_restore_interval": max(1, min(10, visibility // 4)),
        "unacked_restore_throttle": 1,
        "unacked_mutex_expire": min(300, visibility),
        "socket_connect_timeout": BROKER_CONNECT_TIMEOUT_S,
        "socket_timeout": 10.0,
    }


def make_celery() -> Celery:
    """A Celery app for the configured broker (``GEARVIB_BROKER_URL``)."""
    settings = get_settings()
    check_limits(settings)
    app = Celery("gearvib", broker=settings.broker_url, include=["worker.tasks"])
    app.conf.update(
        task_acks_late=True,
        task_reject_on_worker_lost=True,
        worker_prefetch_multiplier=1,
        task_soft_time_limit=settings.task_soft_time_limit_s,
        task_time_limit=settings.task_hard_time_limit_s,
        broker_transport_options=transport_options(settings),
        broker_connection_timeout=BROKER_CONNECT_TIMEOUT_S,
        broker_connection_retry_on_startup=True,
        task_publish_retry_policy={
            "max_retries": 2,
            "interval_start": 0,
            "interval_step": 0.2,
            "interval_max": 0.5,
        },
        task_ignore_result=True,
        task_serializer="json",
        accept_content=["json"],
        worker_hijack_root_logger=False,
    )
    return app


celery_app = make_celery()
