"""Jobs in the browser: launch with options from the analysis's schema, live progress,
cancel, results that reopen after a reload, JSON and CSV downloads."""

import csv
import io
import json
from pathlib import Path

import httpx
from frontend.browser_support import open_example, plot, run_through_ui, wait_for_view


def test_run_open_download_and_reopen_after_reload(dashboard) -> None:
    page = dashboard.page
    job_id = run_through_ui(page, "geometry--table2.1-unmodified-spur")
    wait_for_view(page, job_id)
    result = httpx.get(f"{dashboard.url}/api/v1/jobs/{job_id}/result").json()

    with page.expect_download() as download:
        page.click("#download-json")
    assert json.loads(Path(download.value.path()).read_text()) == result

    page.select_option(
        "#csv-table",
        label=page.eval_on_selector(
            "#csv-table", "s => [...s.options].find(o => o.text.startsWith('scalars')).text"
        ),
    )
    with page.expect_download() as download:
        page.click("#download-csv")
    rows = list(csv.reader(io.StringIO(Path(download.value.path()).read_text())))
    assert rows[0] == ["quantity", "value"]
    values = {row[0]: row[1] for row in rows[1:]}
    assert float(values["contact_ratio_transverse"]) == result["contact_ratio_transverse"]

    page.reload()
    page.wait_for_selector("body[data-ready=true]")
    page.wait_for_selector("#result-view[data-state=rendered]")
    traces = plot(page, "contact-ratios")["traces"]
    assert traces[0]["y"][0] == result["contact_ratio_transverse"]
    assert (
        page.locator(f"#jobs-table tr[data-job-id='{job_id}'][data-status=succeeded]").count() == 1
    )


def test_live_progress_and_cancel(dashboard) -> None:
    page = dashboard.page
    slow = {
        "numerical_Omega_step": "0.0002",
        "numerical_bands": "1",
        "steps_per_period": "2048",
        "max_periods": "100000",
        "settle_tolerance": "1e-9",
    }
    job_id = run_through_ui(page, "multiple-scales--fig4.4", slow, force=True)
    row = page.locator(f"#jobs-table tr[data-job-id='{job_id}']")
    row.wait_for()
    page.wait_for_selector(
        f"#jobs-table tr[data-job-id='{job_id}'][data-status=running]", timeout=60_000
    )
    page.wait_for_function(
        '() => document.querySelector("#jobs-table '
        f"tr[data-job-id='{job_id}'] progress\").value > 0",
        timeout=60_000,
    )
    assert row.locator(".elapsed").inner_text().endswith("s")
    assert row.locator(".remaining").inner_text() != ""
    dashboard.screenshot("jobs-running")
    spec = httpx.get(f"{dashboard.url}/api/v1/jobs/{job_id}/spec").json()
    assert spec["options"]["numerical_Omega_step"] == 0.0002
    row.locator("button.cancel-job").click()
    page.wait_for_selector(
        f"#jobs-table tr[data-job-id='{job_id}'][data-status=cancelled]", timeout=30_000
    )
    assert httpx.get(f"{dashboard.url}/api/v1/jobs/{job_id}").json()["status"] == "cancelled"
    assert row.locator("button.open-job").is_hidden()


def test_rejected_job_is_shown_at_the_design_field(dashboard) -> None:
    dashboard.allowed.append("status of 422")
    page = dashboard.page
    open_example(page, "geometry--table2.1-modified-helical")
    page.fill(".field[data-path='pinion.tip_diameter_mm'] input", "300")
    page.click("nav.tabs button[data-tab=jobs]")
    page.select_option("#launch-analysis", "geometry")
    page.click("#launch-run")
    page.wait_for_selector("#launch-errors:not([hidden])")
    assert "interference" in page.inner_text("#launch-errors")
    page.click("nav.tabs button[data-tab=design]")
    assert "interference" in page.inner_text(
        ".field[data-path='pinion.tip_diameter_mm'] .field-error"
    )


def test_compare_overlays_two_jobs(dashboard) -> None:
    page = dashboard.page
    first = run_through_ui(page, "geometry--table2.1-modified-helical")
    wait_for_view(page, first)
    second = run_through_ui(page, "geometry--table2.1-unmodified-spur")
    wait_for_view(page, second)
    page.click("nav.tabs button[data-tab=jobs]")
    for job_id in (first, second):
        page.check(f"#jobs-table tr[data-job-id='{job_id}'] input.compare-select")
    page.click("nav.tabs button[data-tab=compare]")
    page.click("#compare-run")
    page.wait_for_selector("#compare-view[data-state=rendered]")
    ratios = plot(page, "contact-ratios", root="#compare-view")
    assert len(ratios["traces"]) == 2
    overlaps = sorted(trace["y"][1] for trace in ratios["traces"])
    assert overlaps[0] == 0.0 and overlaps[1] > 1
    assert ratios["traces"][0]["name"] != ratios["traces"][1]["name"]
    assert page.locator("#compare-view table[data-table=values] th").count() == 3
    dashboard.screenshot("compare-geometry")
