"""Jobs over HTTP against a live ``gearvib serve`` on the embedded default."""

import re
import time
import uuid

import httpx
from fault_injection import slow_sweep
from support import load_example, wait_for_job


def test_submit_poll_result_and_dedup(client: httpx.Client) -> None:
    spec = load_example("geometry--table2.1-modified-helical")
    spec["design"]["torque_Nm"] = 200 + uuid.uuid4().int % 10_000 / 100
    created = client.post("/api/v1/jobs", json=spec)
    assert created.status_code == 202
    job = created.json()
    assert created.headers["location"] == f"/api/v1/jobs/{job['id']}"
    assert job["status"] in ("queued", "running", "succeeded") and 0 <= job["progress"] <= 1
    final = wait_for_job(client, job["id"])
    assert final["status"] == "succeeded" and final["progress"] == 1.0 and final["finished_at"]
    result = client.get(f"/api/v1/jobs/{job['id']}/result").json()
    assert abs(result["contact_ratio_transverse"] - 1.424) < 5e-4
    again = client.post("/api/v1/jobs", json=spec)
    assert again.status_code == 200 and again.json()["id"] == job["id"]
    forced = client.post("/api/v1/jobs", json={**spec, "force": True})
    assert forced.status_code == 202 and forced.json()["id"] != job["id"]
    listed = {j["id"]: j for j in client.get("/api/v1/jobs").json()}
    polled = client.get(f"/api/v1/jobs/{job['id']}")
    assert polled.headers["content-type"] == "application/json"
    assert polled.json() == listed[job["id"]] == final, "a poll serves what the list serves"
    assert client.get(f"/api/v1/jobs/{job['id']}/spec").json()["design"]["pinion"]["teeth"] == 27


def test_job_from_stored_design(client: httpx.Client) -> None:
    design = load_example("geometry--table2.1-unmodified-spur")["design"]
    design_id = client.post("/api/v1/designs", json=design).json()["id"]
    job = client.post(
        "/api/v1/jobs", json={"analysis": "geometry", "design_id": design_id, "force": True}
    ).json()
    assert wait_for_job(client, job["id"])["status"] == "succeeded"
    assert client.get(f"/api/v1/jobs/{job['id']}/result").json()["contact_ratio_overlap"] == 0
    missing = client.post("/api/v1/jobs", json={"analysis": "geometry", "design_id": "nope"})
    assert missing.status_code == 404


def test_bad_jobs_are_422_with_the_field(client: httpx.Client) -> None:
    before = client.get("/api/v1/jobs").json()
    spec = load_example("geometry--table2.1-modified-helical")
    cases = [
        (b"{not json", ["body", 1]),
        (b'{"analysis": "warp-drive", "design": {}}', ["body"]),
        (
            b'{"analysis": "geometry", "design": {"kind": "gear-pair", "torque_Nm": NaN}}',
            ["body", "design", "torque_Nm"],
        ),
    ]
    for body, loc_prefix in cases:
        response = client.post(
            "/api/v1/jobs", content=body, headers={"content-type": "application/json"}
        )
        assert response.status_code == 422, body
        entries = response.json()["detail"]
        assert all({"loc", "msg", "type"} <= set(e) for e in entries)
        assert any(e["loc"][: len(loc_prefix)] == loc_prefix for e in entries), entries
    spec["design"]["pinion"]["teeth"] = 2
    response = client.post("/api/v1/jobs", json=spec)
    assert response.status_code == 422
    assert response.json()["detail"][0]["loc"] == ["body", "design", "pinion", "teeth"]
    spec["design"]["pinion"]["teeth"] = 27
    spec["design"]["gear"]["tip_diameter_mm"] = 130.0
    rule = client.post("/api/v1/jobs", json=spec).json()["detail"][0]
    assert (
        rule["loc"] == ["body", "design", "gear", "tip_diameter_mm"]
        and "interference" in rule["msg"]
    )
    assert client.get("/api/v1/jobs").json() == before, "a bad request stores nothing"


def refused_until_succeeded(
    client: httpx.Client, job_id: str, timeout_s: float = 300
) -> tuple[list[dict], httpx.Response]:
    """Poll the job's status, then its result, until it has succeeded: every result read while
    the job is queued or running must be a 409 with an error body naming that state (a 200 is
    allowed only if the job has succeeded by the time it is checked). Returns the statuses seen
    with a refused read and the first result served."""
    refused = []
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        status = client.get(f"/api/v1/jobs/{job_id}").json()
        response = client.get(f"/api/v1/jobs/{job_id}/result")
        if status["status"] == "succeeded":
            return refused, response
        assert status["status"] in ("queued", "running"), status
        if response.status_code == 200:
            after = client.get(f"/api/v1/jobs/{job_id}").json()["status"]
            assert after == "succeeded", (
                f"a result was served while the job was {after}: {response.text[:100]}"
            )
            return refused, response
        assert response.status_code == 409 and set(response.json()) == {"detail"}, response.text
        message = response.json()["detail"][0]["msg"]
        assert re.search(r"is (queued|running), it has no result", message), message
        refused.append(status)
        time.sleep(0.05)
    raise AssertionError(f"job {job_id} did not succeed within {timeout_s} s")


def test_unknown_job_is_404_and_unfinished_result_409(client: httpx.Client) -> None:
    """Reads of the result of a multi-chunk job while it is queued or running, with some chunks
    done (progress between 0 and 1), are all 409 with an error body, never a partial document;
    the first read after success is the complete result."""
    unknown = client.get("/api/v1/jobs/nope")
    assert unknown.status_code == 404 and unknown.json()["detail"][0]["type"] == "not_found"
    assert client.get("/api/v1/jobs/nope/result").json()["detail"][0]["type"] == "not_found"
    assert client.post("/api/v1/jobs/nope/cancel").status_code == 404
    job = client.post("/api/v1/jobs", json=slow_sweep(4, periods=500)).json()
    refused, final = refused_until_succeeded(client, job["id"])
    partial = [s["progress"] for s in refused if 0 < s["progress"] < 1]
    assert partial, f"no result read while chunks were done: {[s['progress'] for s in refused]}"
    assert final.status_code == 200 and len(final.json()["numerical"]) > 0
    again = client.get(f"/api/v1/jobs/{job['id']}/result")
    assert again.status_code == 200 and again.json() == final.json(), "the whole result"


def test_oversized_body_is_413(client: httpx.Client) -> None:
    response = client.post(
        "/api/v1/jobs", content=b"x" * 6_000_000, headers={"content-type": "application/json"}
    )
    assert response.status_code == 413
    assert response.json()["detail"][0]["type"] == "too_large"
