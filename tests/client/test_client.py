"""``gearvib.client.Client`` against a live ``gearvib serve``: submit, progress, typed results,
designs, and the typed error of each refusal carrying the service's error document."""

import json
import subprocess
import sys
import uuid
from collections.abc import Iterator

import httpx
import pytest
from fault_injection import slow_sweep
from support import Service, load_example, service_env

from gearvib.client import (
    ApiError,
    Client,
    Conflict,
    InvalidInput,
    JobFailed,
    JobStatus,
    JobTimeout,
    NotFound,
    PayloadTooLarge,
    ServerError,
    ServiceUnavailable,
    ServiceUnreachable,
    Unauthorized,
)
from gearvib.jobs.spec import parse_spec
from gearvib.schemas.multiple_scales_analysis import MultipleScalesResult

KEY = "client-test-key"


@pytest.fixture
def client(service: Service) -> Iterator[Client]:
    with Client(service.url) as connected:
        yield connected


def fresh_geometry() -> dict:
    spec = load_example("geometry--table2.1-modified-helical")
    spec["design"]["torque_Nm"] = 200 + uuid.uuid4().int % 10_000 / 100
    return spec


def test_progress_callback_typed_result_and_early_read(client: Client) -> None:
    seen: list[JobStatus] = []
    job = client.submit(slow_sweep(4, periods=400))
    with pytest.raises(Conflict) as early:
        client.result_json(job.id)
    assert early.value.status == 409 and f"job {job.id} is" in early.value.detail[0]["msg"]
    final = client.wait(job.id, timeout_s=120, callback=seen.append)
    progress = [status.progress for status in seen]
    assert final.status == "succeeded" and seen[-1] == final and progress[-1] == 1.0
    assert progress == sorted(progress) and any(0 < p < 1 for p in progress), progress
    assert all(status.status in ("queued", "running") for status in seen[:-1])
    raw = client.result_json(job.id)
    typed = client.result(job.id)
    assert isinstance(typed, MultipleScalesResult) and len(typed.numerical) > 0
    assert typed.model_dump(mode="json") == raw
    assert client.result(job.id, MultipleScalesResult) == typed


def test_spec_model_design_model_and_stored_design(client: Client) -> None:
    spec = parse_spec(fresh_geometry())
    job = client.submit(spec)
    assert client.wait(job.id, 60).status == "succeeded"
    assert client.submit(spec).id == job.id, "an identical spec returns the earlier job"
    assert client.submit(spec, force=True).id != job.id
    stored = client.create_design(spec.design)
    assert client.design(stored["id"])["design"] == spec.design.model_dump(mode="json")
    renamed = client.replace_design(stored["id"], {**stored["design"], "name": "client pair"})
    assert renamed["name"] == "client pair" and stored["id"] in {d["id"] for d in client.designs()}
    from_store = client.submit_design("geometry", stored["id"], force=True)
    assert client.wait(from_store.id, 60).status == "succeeded"
    assert client.result_json(from_store.id) == client.result_json(job.id)
    assert client.job_spec(from_store.id)["design"]["name"] == "client pair"
    assert job.id in {listed.id for listed in client.jobs(limit=50)}
    client.delete_design(stored["id"])
    with pytest.raises(NotFound):
        client.design(stored["id"])
    assert {"geometry", "review"} <= {analysis["name"] for analysis in client.analyses()}
    assert any(example["analysis"] == "mesh" for example in client.examples())
    assert client.health()["status"] == "ok"


def test_invalid_input_names_the_field(client: Client) -> None:
    spec = fresh_geometry()
    spec["design"]["pinion"]["teeth"] = 2
    with pytest.raises(InvalidInput) as refused:
        client.submit(spec)
    assert refused.value.status == 422
    assert refused.value.detail[0]["loc"] == ["body", "design", "pinion", "teeth"]
    assert "body.design.pinion.teeth" in str(refused.value)
    options = {"points": -1}
    with pytest.raises(InvalidInput) as bad_options:
        client.submit_design(
            "mesh", load_example("mesh--table2.1-unmodified-spur")["design"], options
        )
    assert bad_options.value.detail[0]["loc"][:3] == ["body", "options", "points"]


def test_not_found_conflict_and_too_large(client: Client) -> None:
    for call in (client.job, client.result_json, client.cancel, client.junit):
        with pytest.raises(NotFound) as missing:
            call("no-such-job")
        assert missing.value.detail[0]["type"] == "not_found"
    geometry = client.submit(fresh_geometry())
    client.wait(geometry.id, 60)
    with pytest.raises(Conflict, match="only review jobs"):
        client.junit(geometry.id)
    with pytest.raises(PayloadTooLarge) as large:
        client.submit({"analysis": "geometry", "design": {"padding": "x" * 6_000_000}})
    assert large.value.detail[0]["type"] == "too_large"


def test_wait_timeout_names_the_job_and_cancelled_or_failed_jobs_raise(client: Client) -> None:
    job = client.submit(slow_sweep(150))
    with pytest.raises(JobTimeout) as expired:
        client.wait(job.id, timeout_s=0.5)
    assert expired.value.job_id == job.id and job.id in str(expired.value)
    assert expired.value.job.status in ("queued", "running")
    assert client.cancel(job.id).status == "cancelled"
    with pytest.raises(JobFailed) as cancelled:
        client.wait(job.id, 10)
    assert cancelled.value.job.status == "cancelled"
    review = load_example("review--table5.1-p4")
    review["options"]["baseline_job_id"] = "no-such-job"
    with pytest.raises(JobFailed) as failed:
        client.wait(client.submit(review).id, 120)
    assert failed.value.job.status == "failed" and "baseline_job_id" in str(failed.value)


def test_api_keys_bearer_and_environment(tmp_path, monkeypatch: pytest.MonkeyPatch) -> None:
    keyed = Service(service_env(tmp_path, GEARVIB_API_KEYS=KEY), tmp_path / "serve.log").start()
    try:
        monkeypatch.delenv("GEARVIB_API_KEY", raising=False)
        with Client(keyed.url) as anonymous, pytest.raises(Unauthorized) as refused:
            anonymous.jobs()
        assert refused.value.detail[0]["loc"] == ["header", "authorization"]
        with Client(keyed.url, api_key="wrong") as wrong, pytest.raises(Unauthorized):
            wrong.designs()
        monkeypatch.setenv("GEARVIB_API_KEY", KEY)
        with Client(keyed.url) as from_env:
            assert from_env.jobs() == []
    finally:
        keyed.stop()


def answering(status: int, body: bytes, headers: dict[str, str] | None = None) -> Client:
    """A client whose every request is answered with ``status`` and ``body``."""
    reply = httpx.Response(status, content=body, headers=headers)
    return Client("http://gearvib.invalid", transport=httpx.MockTransport(lambda _: reply))


def test_server_errors_and_unreachable_service() -> None:
    document = json.dumps(
        {"detail": [{"loc": ["runner"], "msg": "not queued", "type": "runner_unavailable"}]}
    ).encode()
    with pytest.raises(ServiceUnavailable) as unavailable:
        answering(503, document, {"Retry-After": "10"}).submit(fresh_geometry())
    assert unavailable.value.retry_after_s == 10 and unavailable.value.detail[0]["loc"] == [
        "runner"
    ]
    with pytest.raises(ServerError) as crashed:
        answering(500, b"Internal Server Error").job("a")
    assert crashed.value.detail == [{"loc": [], "msg": "Internal Server Error", "type": "http_500"}]
    with pytest.raises(ApiError) as other:
        answering(405, b'{"detail": "Method Not Allowed"}').job("a")
    assert type(other.value) is ApiError and other.value.detail[0]["msg"] == "Method Not Allowed"
    with Client("http://127.0.0.1:9", timeout_s=2) as nowhere, pytest.raises(ServiceUnreachable):
        nowhere.jobs()


def test_importing_the_client_stays_light() -> None:
    heavy = ["gearvib.analyses", "gearvib.solver", "numpy", "fastapi", "celery", "sqlalchemy"]
    code = f"import sys, gearvib.client; print([m for m in {heavy!r} if m in sys.modules])"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "[]"
