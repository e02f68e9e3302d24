"""Health of the job store and of the runner (local pool or Celery broker)."""

from typing import Any

from fastapi import APIRouter
from fastapi.responses import JSONResponse
from sqlalchemy.engine import make_url

from app.deps import RunnerDep, StoreDep
from app.metrics import live_worker_count, queue_figures
from gearvib import SOLVER_VERSION

router = APIRouter(tags=["health"])


@router.get("/health")
def health(store: StoreDep, runner: RunnerDep) -> JSONResponse:
    """200 when the store and the runner are reachable, 503 otherwise; with the worker nodes
    heard from within one lease and the queue's depth."""
    figures: dict[str, Any] = {}
    try:
        store_ok, store_error = store.ping(), None
        figures = {"live_workers": live_worker_count(store), "queue": queue_figures(store)}
    except Exception as error:  # noqa: BLE001 - report, do not raise
        store_ok, store_error = False, str(error)
    job_store: dict[str, Any] = {
        "ok": store_ok,
        "url": make_url(store.url).render_as_string(hide_password=True),
        **({"error": store_error} if store_error else {}),
    }
    broker = runner.health()
    ok = store_ok and broker["ok"]
    body = {
        "status": "ok" if ok else "degraded",
        "version": SOLVER_VERSION,
        "job_store": job_store,
        "broker": broker,
        **figures,
    }
    return JSONResponse(body, status_code=200 if ok else 503)
