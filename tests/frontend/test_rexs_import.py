"""REXS import in the dashboard: a REXS file dropped on the saved designs is imported through the
API, stored, listed and opened in the editor with its estimates listed; a malformed file is
reported and nothing is stored."""

import base64
import json
from pathlib import Path

import httpx
import pytest
from support import SHARED_REFERENCE

FVA = SHARED_REFERENCE / "rexs" / "FVA_Planetary_stage_-_Minus_gearing_1.1.rexs"

DROP = """async ([name, data]) => {
    const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0));
    const transfer = new DataTransfer();
    transfer.items.add(new File([bytes], name));
    const section = document.getElementById("designs-list").closest("section");
    section.dispatchEvent(new DragEvent("dragover", { dataTransfer: transfer, bubbles: true }));
    section.dispatchEvent(new DragEvent("drop", { dataTransfer: transfer, bubbles: true }));
}"""


def _drop(page, name: str, content: bytes) -> None:
    page.wait_for_selector("#rexs-drop")
    page.evaluate(DROP, [name, base64.b64encode(content).decode()])


def test_dropped_rexs_file_is_imported_stored_and_opened(dashboard, service) -> None:
    if not FVA.exists():
        pytest.skip(f"the shared REXS reference data is not here ({FVA.parent})")
    page = dashboard.page
    _drop(page, FVA.name, Path(FVA).read_bytes())
    page.wait_for_selector("#rexs-drop[data-state=imported]")
    assert page.locator("#rexs-warnings li").count() > 3
    page.wait_for_selector("#designs-list button:has-text('Planetenstufe [9]')")
    opened = json.loads(page.input_value("#design-json"))
    assert opened["kind"] == "planetary" and opened["ring_teeth"] == 61
    stored = httpx.get(f"{service.url}/api/v1/designs").json()
    assert any("Planetenstufe [9]" in design["name"] for design in stored)


def test_malformed_file_is_reported_and_nothing_stored(dashboard, service) -> None:
    dashboard.allowed.append("status of 422")
    page = dashboard.page
    before = len(httpx.get(f"{service.url}/api/v1/designs").json())
    _drop(page, "broken.rexs", b"<model version='1.6'><components>")
    page.wait_for_selector("#rexs-drop[data-state=failed]")
    assert "XML line 1" in page.inner_text("body")
    assert len(httpx.get(f"{service.url}/api/v1/designs").json()) == before
