"""Designs over HTTP: create, list, get, replace, delete; validation before storage."""

import httpx
from support import load_example


def test_design_crud(client: httpx.Client) -> None:
    design = load_example("geometry--table2.1-modified-helical")["design"]
    created = client.post("/api/v1/designs", json=design)
    assert created.status_code == 201
    stored = created.json()
    assert stored["kind"] == "gear-pair" and created.headers["location"].endswith(stored["id"])
    assert client.get(f"/api/v1/designs/{stored['id']}").json()["design"]["pinion"]["teeth"] == 27
    changed = {**design, "torque_Nm": 100.0}
    replaced = client.put(f"/api/v1/designs/{stored['id']}", json=changed)
    assert replaced.status_code == 200 and replaced.json()["design"]["torque_Nm"] == 100.0
    assert stored["id"] in [d["id"] for d in client.get("/api/v1/designs").json()]
    assert client.delete(f"/api/v1/designs/{stored['id']}").status_code == 204
    assert client.get(f"/api/v1/designs/{stored['id']}").status_code == 404
    assert client.delete(f"/api/v1/designs/{stored['id']}").status_code == 404


def test_invalid_replacement_keeps_the_stored_design(client: httpx.Client) -> None:
    design = load_example("geometry--table2.1-modified-helical")["design"]
    design_id = client.post("/api/v1/designs", json=design).json()["id"]
    bad = {**design, "torque_Nm": -5}
    response = client.put(f"/api/v1/designs/{design_id}", json=bad)
    assert response.status_code == 422
    assert any(e["loc"][-1] == "torque_Nm" for e in response.json()["detail"])
    assert client.get(f"/api/v1/designs/{design_id}").json()["design"]["torque_Nm"] == 200.0


def test_kind_is_inferred_when_absent(client: httpx.Client) -> None:
    design = load_example("geometry--table2.1-modified-helical")["design"]
    design.pop("kind")
    assert client.post("/api/v1/designs", json=design).json()["kind"] == "gear-pair"


def test_allow_names_the_documented_methods_of_the_most_concrete_path(
    client: httpx.Client,
) -> None:
    """A method the path does not take is 405 with the OpenAPI document's methods for it; the
    concrete ``/designs/import`` is matched before ``/designs/{design_id}`` (OpenAPI 3)."""
    imported = client.request("OPTIONS", "/api/v1/designs/import")
    assert imported.status_code == 405 and imported.headers["allow"] == "POST"
    design = client.request("OPTIONS", "/api/v1/designs/0123abcd")
    assert design.status_code == 405 and design.headers["allow"] == "DELETE, GET, PUT"
