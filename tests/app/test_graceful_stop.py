"""SIGTERM on ``gearvib serve`` (embedded pool): a request still arriving is served to its end
(uvicorn drains), the running chunk is handed back (lease ended, no owner), and after a restart
both the interrupted job and the drained one succeed — no job lost."""

import json
import signal
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
from fault_injection import attempts, running_sweep_chunks, slow_sweep
from sqlalchemy import select
from support import Service, load_example, service_env, wait_for, wait_for_job

from gearvib.jobs.store import JobStore, chunks


def slow_body(document: dict[str, object], seconds: float) -> Iterator[bytes]:
    """``document`` as JSON sent in pieces over ``seconds``."""
    text = json.dumps(document).encode()
    pieces = 10
    step = -(-len(text) // pieces)
    for start in range(0, len(text), step):
        yield text[start : start + step]
        time.sleep(seconds / pieces)


def test_sigterm_drains_requests_and_hands_running_chunks_back(tmp_path: Path) -> None:
    env = service_env(tmp_path, GEARVIB_LOCAL_WORKERS="1")
    service = Service(env, tmp_path / "serve.log").start()
    store = JobStore(f"sqlite:///{tmp_path / 'gearvib.sqlite3'}")
    with httpx.Client(base_url=service.url, timeout=60) as client:
        job = client.post("/api/v1/jobs", json=slow_sweep(6, periods=10_000)).json()
        wait_for(lambda: running_sweep_chunks(store, job["id"]), 120, service.log)
        (handed,) = running_sweep_chunks(store, job["id"])
        answers: list[httpx.Response] = []
        late = load_example("geometry--table2.1-unmodified-spur") | {"force": True}
        sender = threading.Thread(
            target=lambda: answers.append(
                client.post(
                    "/api/v1/jobs",
                    content=slow_body(late, 2.0),
                    headers={"content-type": "application/json"},
                )
            )
        )
        sender.start()
        time.sleep(0.5)
        assert service.process is not None
        service.process.send_signal(signal.SIGTERM)
        sender.join(60)
        service.process.wait(60)
    assert [answer.status_code for answer in answers] == [202], "the request was drained"
    drained = answers[0].json()["id"]
    with store.engine.connect() as connection:
        owner = connection.execute(
            select(chunks.c.lease_owner).where(chunks.c.job_id == job["id"], chunks.c.idx == handed)
        ).scalar()
    assert owner is None, "the running chunk was handed back"

    restarted = Service(env, tmp_path / "serve.log").start()
    try:
        with httpx.Client(base_url=restarted.url, timeout=30) as client:
            assert wait_for_job(client, job["id"], 300)["status"] == "succeeded"
            assert wait_for_job(client, drained, 120)["status"] == "succeeded"
    finally:
        restarted.stop()
    assert attempts(store, job["id"])[handed] == 2, "the handed-back chunk ran again once"
    store.engine.dispose()
