"""Health, analyses, examples and the OpenAPI document."""

import httpx


def test_health_reports_store_and_runner(client: httpx.Client) -> None:
    body = client.get("/api/v1/health").json()
    assert body["status"] == "ok"
    assert body["job_store"]["ok"] and body["job_store"]["url"].startswith("sqlite")
    assert body["broker"] == {"mode": "embedded", "ok": True, "workers": 2}
    assert client.get("/health").status_code == 200


def test_analyses_and_examples_are_listed(client: httpx.Client) -> None:
    names = {a["name"] for a in client.get("/api/v1/analyses").json()}
    assert "geometry" in names
    examples = client.get("/api/v1/examples").json()
    assert all(e["analysis"] in names for e in examples)
    assert {"geometry--table2.1-modified-helical"} <= {e["name"] for e in examples}


def test_openapi_publishes_design_options_and_result_schemas(client: httpx.Client) -> None:
    document = client.get("/openapi.json").json()
    schemas = document["components"]["schemas"]
    assert {
        "GearPairDesign",
        "PlanetaryDesign",
        "GeometryOptions",
        "PairGeometryResult",
        "JobStatus",
    } <= set(schemas)
    assert "face_width_mm" in schemas["GearBody"]["properties"]
    assert client.get("/docs").status_code == 200


def test_dashboard_and_local_plotly_are_served(client: httpx.Client) -> None:
    assert client.get("/").status_code == 200
    bundle = client.get("/vendor/plotly.min.js")
    assert bundle.status_code == 200 and len(bundle.content) > 1_000_000
