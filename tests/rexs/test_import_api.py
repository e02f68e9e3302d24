"""``POST /api/v1/designs/import``: designs of a REXS body, stored with ``?save=true``; a bad
file is a 422 naming the element, and nothing is stored."""

import httpx
from rexs.rexs_files import fva_file, zipped


def _design_count(client: httpx.Client) -> int:
    return len(client.get("/api/v1/designs").json())


def test_import_returns_the_designs_without_storing(client: httpx.Client) -> None:
    before = _design_count(client)
    response = client.post(
        "/api/v1/designs/import",
        content=fva_file(".rexs").read_bytes(),
        headers={"content-type": "application/xml"},
    )
    assert response.status_code == 200, response.text
    body = response.json()
    assert body["designs"][0]["kind"] == "planetary" and body["warnings"]
    assert body["design_ids"] == [] and _design_count(client) == before


def test_save_stores_each_design(client: httpx.Client) -> None:
    response = client.post(
        "/api/v1/designs/import",
        params={"save": "true", "format": "zip"},
        content=zipped({"stage.rexsj": fva_file(".rexsj").read_bytes()}),
    )
    assert response.status_code == 200, response.text
    (design_id,) = response.json()["design_ids"]
    stored = client.get(f"/api/v1/designs/{design_id}").json()
    assert stored["kind"] == "planetary" and "Planetenstufe [9]" in stored["name"]


def test_bad_file_is_422_naming_the_element_and_nothing_is_stored(client: httpx.Client) -> None:
    before = _design_count(client)
    response = client.post(
        "/api/v1/designs/import",
        params={"save": "true"},
        content=b'<model version="1.6"><components><component id="1" type="warp"/>'
        b"</components></model>",
        headers={"content-type": "application/xml"},
    )
    assert response.status_code == 422
    (entry,) = response.json()["detail"]
    assert entry["loc"] == ["body", "component 1 (warp)"] and "not a component type" in entry["msg"]
    assert _design_count(client) == before
