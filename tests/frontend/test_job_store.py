"""Jobs the dashboard reads back from the job store: a job that failed shows its error, and
results reopen after the service restarts on the same data directory."""

import uuid
from pathlib import Path

import httpx
from frontend.browser_support import plot, run_through_ui, wait_for_view
from frontend.conftest import dashboard_at
from support import Service, load_example, service_env

from gearvib.jobs.store import JobStore


def store_of(service: Service) -> JobStore:
    return JobStore(f"sqlite:///{Path(service.env['GEARVIB_DATA_DIR']) / 'gearvib.sqlite3'}")


def test_failed_job_shows_its_error(dashboard, service) -> None:
    message = "static solution raised: matrix is singular at mesh position 3 (test)"
    store = store_of(service)
    spec = load_example("geometry--table2.1-unmodified-spur")
    job = store.create_job("geometry", spec, f"failed-{uuid.uuid4().hex}", [{"index": 0}])
    store.fail_job(job.id, message)
    assert httpx.get(f"{dashboard.url}/api/v1/jobs/{job.id}").json()["error"] == message

    page = dashboard.page
    page.click("nav.tabs button[data-tab=jobs]")
    row = f"#jobs-table tr[data-job-id='{job.id}'][data-status=failed]"
    page.wait_for_selector(row, timeout=20_000)
    assert page.inner_text(f"{row} .job-error") == f"Error: {message}"
    page.click(f"{row} button.open-job")
    page.wait_for_selector("#result-view[data-state=no-result]")
    assert page.inner_text("#result-view .view-missing") == f"The job failed: {message}"
    assert page.evaluate("location.hash") == f"#job={job.id}"
    assert page.is_disabled("#download-json")
    dashboard.screenshot("jobs-failed")


def test_results_reopen_after_a_service_restart(browser, tmp_path) -> None:
    log = tmp_path / "serve.log"
    first = Service(service_env(tmp_path), log).start()
    try:
        with dashboard_at(browser, first.url) as board:
            page = board.page
            job_id = run_through_ui(page, "geometry--table2.1-modified-helical")
            wait_for_view(page, job_id)
            before = plot(page, "path-of-contact")
            page.goto("about:blank")
        assert not board.unexpected_errors(), board.unexpected_errors()
    finally:
        first.stop()

    second = Service(service_env(tmp_path), log).start()
    try:
        assert second.url != first.url
        with dashboard_at(browser, second.url) as board:
            page = board.page
            page.goto(f"{second.url}/#job={job_id}")
            page.reload()
            page.wait_for_selector("body[data-ready=true]")
            page.wait_for_selector("#result-view[data-state=rendered]")
            assert plot(page, "path-of-contact")["traces"] == before["traces"]
            page.click("nav.tabs button[data-tab=jobs]")
            reopened = f"#jobs-table tr[data-job-id='{job_id}'][data-status=succeeded]"
            page.wait_for_selector(reopened)
            page.evaluate("document.getElementById('result-view').dataset.state = 'stale'")
            page.click(f"{reopened} button.open-job")
            page.wait_for_selector("#result-view[data-state=rendered]")
            assert plot(page, "path-of-contact")["traces"] == before["traces"]
            board.screenshot("jobs-reopened-after-restart")
        assert not board.unexpected_errors(), board.unexpected_errors()
    finally:
        second.stop()
