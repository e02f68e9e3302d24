"""The Celery application, configured for crash-safe, long-running solver chunks.

Late acks with reject-on-worker-loss redeliver at once a chunk whose pool process died. A chunk
whose whole worker node died is dispatched again once its lease runs out
(``GEARVIB_CHUNK_LEASE_S``, :mod:`gearvib.jobs.leases`), by the heartbeat of any live node or by
the API; its message, still unacknowledged in Redis, comes back after the visibility timeout
(a live worker's sweep every ``visibility / 4`` seconds, at most 10, and at a worker's start)
and finds the chunk done. The visibility timeout must exceed the hard time limit, so that a
chunk still running is not handed out again meanwhile. Prefetch 1 keeps long chunks from
queueing behind each other on one worker. Publishing retries briefly and then fails, so that a
request never hangs on a broker that is down. Settings that contradict each other refuse to
start (:func:`gearvib.config.check_settings`).
"""

from celery import Celery

from gearvib.config import Settings, check_settings, get_settings

TASK_RUN_CHUNK = "gearvib.run_chunk"
BROKER_CONNECT_TIMEOUT_S = 2.0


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
    check_settings(settings)
    app = Celery("gearvib", broker=settings.broker_url, include=["worker.tasks", "worker.node"])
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


def broker_backlog() -> int:
    """Chunk messages waiting in the broker's queue, not yet taken by any node."""
    with celery_app.connection_for_read() as connection:
        connection.ensure_connection(max_retries=1, timeout=BROKER_CONNECT_TIMEOUT_S)
        with connection.channel() as channel:
            declared = channel.queue_declare(queue=celery_app.conf.task_default_queue)
    return int(declared.message_count)
