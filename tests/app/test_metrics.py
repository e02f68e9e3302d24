"""/metrics (Prometheus text format) and /health figures of a live service, the access rule of a
scrape (open on loopback without keys, keyed like job status otherwise), and the JSON event log
that follows one job through its chunks."""

import json
from pathlib import Path

import httpx
from prometheus_client.parser import text_string_to_metric_families
from support import Service, load_example, service_env, wait_for_job

from app.auth import hash_key


def scrape(
    client: httpx.Client, **headers: str
) -> dict[tuple[str, tuple[tuple[str, str], ...]], float]:
    """Every sample of /metrics by name and labels."""
    response = client.get("/metrics", headers=headers)
    assert response.status_code == 200, response.text
    assert response.headers["content-type"].startswith("text/plain")
    return {
        (sample.name, tuple(sorted(sample.labels.items()))): sample.value
        for family in text_string_to_metric_families(response.text)
        for sample in family.samples
    }


def test_metrics_health_and_event_log_follow_a_job(tmp_path: Path) -> None:
    service = Service(service_env(tmp_path, GEARVIB_LOCAL_WORKERS="1"), tmp_path / "serve.log")
    service.start()
    try:
        with httpx.Client(base_url=service.url, timeout=30) as client:
            job = client.post(
                "/api/v1/jobs", json=load_example("geometry--table2.1-modified-helical")
            ).json()
            assert wait_for_job(client, job["id"])["status"] == "succeeded"
            client.get(f"/api/v1/jobs/{job['id']}")
            samples = scrape(client)
            health = client.get("/health").json()
    finally:
        service.stop()
    chunks = job["chunk_count"]
    geometry = (("analysis", "geometry"),)
    assert samples[("gearvib_jobs", (("analysis", "geometry"), ("status", "succeeded")))] == 1
    assert samples[("gearvib_chunk_duration_seconds_count", geometry)] == chunks
    assert samples[("gearvib_chunk_duration_seconds_bucket", (*geometry, ("le", "+Inf")))] == chunks
    assert 0 < samples[("gearvib_chunk_duration_seconds_sum", geometry)] < 60
    assert samples[("gearvib_chunk_retries_total", ())] == 0
    assert samples[("gearvib_chunks_lost_total", ())] == 0
    assert samples[("gearvib_chunks_queued", ())] == 0
    assert samples[("gearvib_oldest_queued_chunk_age_seconds", ())] == 0
    assert samples[("gearvib_workers_live", ())] == 1, "the embedded pool's heartbeat"
    status_route = (("method", "GET"), ("route", "/api/v1/jobs/{job_id}"), ("status", "200"))
    assert samples[("gearvib_http_request_duration_seconds_count", status_route)] >= 2
    assert health["live_workers"] == 1
    assert health["queue"] == {"chunks_queued": 0, "chunks_running": 0, "oldest_queued_s": 0.0}

    events = [json.loads(line) for line in service.log.read_text().splitlines() if line[:1] == "{"]
    mine = [e for e in events if e.get("job_id") == job["id"]]
    names = [e["event"] for e in mine]
    assert names[0] == "job.submitted" and names[-1] == "job.finished", names
    assert names.count("chunk.started") == names.count("chunk.finished") == chunks
    finished = [e for e in mine if e["event"] == "chunk.finished"]
    for event in finished:
        assert {"job_id", "chunk", "attempt", "worker", "duration_s", "time", "level"} <= set(event)
        assert event["attempt"] == 1 and event["duration_s"] > 0
    assert sorted(e["chunk"] for e in finished) == list(range(chunks))


def test_a_keyed_service_wants_a_key_for_a_scrape(tmp_path: Path) -> None:
    key = "scrape-key"
    env = service_env(tmp_path, GEARVIB_API_KEYS=hash_key(key), GEARVIB_LOG_FORMAT="text")
    service = Service(env, tmp_path / "serve.log").start()
    try:
        with httpx.Client(base_url=service.url, timeout=30) as client:
            refused = client.get("/metrics")
            assert refused.status_code == 401 and "WWW-Authenticate" in refused.headers
            assert client.get("/metrics", headers={"X-API-Key": "wrong"}).status_code == 401
            samples = scrape(client, authorization=f"Bearer {key}")
            assert samples[("gearvib_workers_live", ())] == 1
            assert client.get("/health").status_code == 200, "health stays open"
    finally:
        service.stop()
    assert not any(line.startswith("{") for line in service.log.read_text().splitlines()), (
        "GEARVIB_LOG_FORMAT=text writes no JSON lines"
    )
