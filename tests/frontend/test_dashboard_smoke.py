"""Browser smoke test: the dashboard loads, lists the registered analyses, no console errors."""

import httpx


def test_dashboard_lists_analyses(dashboard) -> None:
    page = dashboard.page
    expected = {
        analysis["name"] for analysis in httpx.get(f"{dashboard.url}/api/v1/analyses").json()
    }
    assert "geometry" in expected
    page.wait_for_selector("#analyses-list li[data-analysis]")
    shown = set(
        page.eval_on_selector_all(
            "#analyses-list li[data-analysis]", "items => items.map(i => i.dataset.analysis)"
        )
    )
    assert shown == expected
    assert page.locator("#examples-list button").count() == len(
        httpx.get(f"{dashboard.url}/api/v1/examples").json()
    )
    assert page.evaluate("typeof window.Plotly") == "object"
    assert "service ok" in page.locator("#health").inner_text()
    dashboard.screenshot("dashboard")
