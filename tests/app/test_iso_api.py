"""``POST /api/v1/designs/iso/convert``: ISO 21771 input converted, stored on request, 422."""

import json
from typing import Any

import httpx
from support import EXAMPLES

ISO_DESIGN: dict[str, Any] = json.loads(
    (EXAMPLES / "iso21771" / "table2.1-modified-helical.json").read_text()
)["design"]


def test_an_iso_design_converts_and_runs_as_a_gear_pair(client: httpx.Client) -> None:
    answer = client.post("/api/v1/designs/iso/convert", json=ISO_DESIGN)
    assert answer.status_code == 200, answer.text
    body = answer.json()
    assert body["design"]["kind"] == "gear-pair" and body["design_id"] is None
    assert abs(body["geometry"]["contact_ratio_overlap"] - 1.303) < 5e-4
    job = client.post("/api/v1/jobs", json={"analysis": "geometry", "design": body["design"]})
    assert job.status_code in (200, 201, 202), job.text


def test_save_stores_the_converted_design(client: httpx.Client) -> None:
    answer = client.post("/api/v1/designs/iso/convert", params={"save": "true"}, json=ISO_DESIGN)
    assert answer.status_code == 200, answer.text
    design_id = answer.json()["design_id"]
    assert answer.headers["Location"] == f"/api/v1/designs/{design_id}"
    stored = client.get(f"/api/v1/designs/{design_id}").json()
    assert stored["kind"] == "gear-pair"
    assert stored["design"] == answer.json()["design"]


def test_geometry_only_input_gives_the_table(client: httpx.Client) -> None:
    pair = {
        "normal_module_mm": 3.0,
        "pinion": {"teeth": 20, "face_width_mm": 20.0},
        "gear": {"teeth": 60, "internal": True, "profile_shift": -0.5, "face_width_mm": 20.0},
    }
    body = client.post("/api/v1/designs/iso/convert", json=pair).json()
    assert body["design"] is None and body["geometry"]["internal"] is True


def test_a_broken_rule_is_a_422_naming_the_field(client: httpx.Client) -> None:
    design = {**ISO_DESIGN, "pinion": {**ISO_DESIGN["pinion"], "teeth": 8}}
    answer = client.post("/api/v1/designs/iso/convert", json=design, params={"save": "true"})
    assert answer.status_code == 422
    (entry,) = answer.json()["detail"]
    assert entry["loc"] == ["body", "pinion", "profile_shift"] and "undercut" in entry["msg"]


def test_a_malformed_design_is_a_422(client: httpx.Client) -> None:
    answer = client.post("/api/v1/designs/iso/convert", json={**ISO_DESIGN, "torque_Nm": "a lot"})
    assert answer.status_code == 422
    assert any(entry["loc"][-1] == "torque_Nm" for entry in answer.json()["detail"])
