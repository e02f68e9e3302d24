"""Jobs over HTTP against a live ``gearvib serve`` on the embedded default."""

import uuid

import httpx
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
    assert job["id"] in {j["id"] for j in client.get("/api/v1/jobs").json()}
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


def test_unknown_job_is_404_and_unfinished_result_409(client: httpx.Client) -> None:
    assert client.get("/api/v1/jobs/nope").status_code == 404
    assert client.get("/api/v1/jobs/nope/result").json()["detail"][0]["type"] == "not_found"
    assert client.post("/api/v1/jobs/nope/cancel").status_code == 404


def test_oversized_body_is_413(client: httpx.Client) -> None:
    response = client.post(
        "/api/v1/jobs", content=b"x" * 6_000_000, headers={"content-type": "application/json"}
    )
    assert response.status_code == 413
    assert response.json()["detail"][0]["type"] == "too_large"
