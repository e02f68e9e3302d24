"""The review through the API: JUnit endpoint, reuse
across forced reviews, 422s naming the field."""

from pathlib import Path
from typing import Any
from xml.etree import ElementTree as ET

import httpx
from review.xsd_subset import SchemaSubset
from support import load_example, wait_for_job

SCHEMA = SchemaSubset(Path(__file__).with_name("junit.xsd"))


def run(client: httpx.Client, spec: dict[str, Any]) -> dict[str, Any]:
    response = client.post("/api/v1/jobs", json=spec)
    assert response.status_code in (200, 202), response.text
    return wait_for_job(client, response.json()["id"], timeout_s=120)


def sub_jobs(client: httpx.Client) -> list[str]:
    return [
        job["id"]
        for job in client.get("/api/v1/jobs", params={"limit": 1000}).json()
        if job["analysis"] != "review"
    ]


def test_forced_review_reuses_stored_results_and_serves_junit(client: httpx.Client) -> None:
    spec = load_example("review--table2.1-modified-helical")
    first = run(client, {**spec, "force": True})
    assert first["status"] == "succeeded", first
    before = sub_jobs(client)
    second = run(client, {**spec, "force": True})
    assert second["status"] == "succeeded" and second["id"] != first["id"]
    report = client.get(f"/api/v1/jobs/{second['id']}/result").json()
    assert all(entry["reused"] for entry in report["checks"]) and sorted(
        sub_jobs(client)
    ) == sorted(before)
    junit = client.get(f"/api/v1/jobs/{second['id']}/junit")
    assert junit.status_code == 200 and junit.headers["content-type"].startswith("application/xml")
    suite = ET.fromstring(junit.text)
    assert SCHEMA.errors(suite) == []
    assert [case.get("name") for case in suite.iter("testcase")] == [
        entry["name"] for entry in report["checks"]
    ]


def test_junit_of_other_jobs(client: httpx.Client) -> None:
    geometry = run(client, load_example("geometry--table5.1-p4"))
    answer = client.get(f"/api/v1/jobs/{geometry['id']}/junit")
    assert answer.status_code == 409 and "only review jobs" in answer.json()["detail"][0]["msg"]
    assert client.get("/api/v1/jobs/no-such-job/junit").status_code == 404
    spec = load_example("review--table5.1-p4")
    spec["options"]["baseline_job_id"] = "no-such-job"
    failed = run(client, spec)
    assert failed["status"] == "failed" and "baseline_job_id" in failed["error"]
    assert client.get(f"/api/v1/jobs/{failed['id']}/junit").status_code == 409


def test_bad_review_options_422_naming_the_field(client: httpx.Client) -> None:
    pair = load_example("review--table2.1-modified-helical")
    cases = [
        ({"check": "resonance", "speed_range_rpm": [3000, 3000]}, pair, "speed_range_rpm"),
        ({"check": "twist-moment", "limit_percent_of_torque": -2}, pair, "limit_percent_of_torque"),
        (
            {
                "check": "phasing",
                "harmonics": [1],
                "quantities": [{"member": "sun", "quantity": "torque"}],
            },
            pair,
            "check",
        ),
    ]
    for check, spec, field in cases:
        answer = client.post("/api/v1/jobs", json={**spec, "options": {"checks": [check]}})
        assert answer.status_code == 422, answer.text
        locations = [entry["loc"] for entry in answer.json()["detail"]]
        assert all(
            loc[:4] == ["body", "options", "checks", 0] and field in loc for loc in locations
        ), locations
