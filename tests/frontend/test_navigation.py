"""Dashboard navigation: a job link pasted into an open tab shows the job, back and forward move
between the jobs shown, a fresh design editor is on a gear pair, and a long result page has an
index of its sections whose links scroll to them."""

import re
import uuid

from playwright.sync_api import expect
from support import load_example

from gearvib.client import Client


def succeeded_job(url: str, example: str, options: dict | None = None) -> str:
    """The id of a fresh job of ``example`` (a new torque, so never an earlier job), succeeded."""
    spec = load_example(example)
    spec["design"]["torque_Nm"] = 200 + uuid.uuid4().int % 10_000 / 100
    spec["options"] = {**spec.get("options", {}), **(options or {})}
    with Client(url) as client:
        job = client.submit(spec)
        client.wait(job.id, timeout_s=180)
    return job.id


def expect_shown(page, job_id: str) -> None:
    expect(
        page.locator(f"#result-view[data-state=rendered][data-job-id='{job_id}']")
    ).to_be_attached(timeout=30_000)
    expect(page.locator("#tab-result")).to_be_visible()
    assert page.evaluate("location.hash") == f"#job={job_id}"


def test_pasted_links_and_back_forward_show_their_jobs(dashboard) -> None:
    page = dashboard.page
    first = succeeded_job(dashboard.url, "geometry--table2.1-modified-helical")
    second = succeeded_job(dashboard.url, "geometry--table2.1-unmodified-spur")
    page.evaluate("window.sameDocument = true")
    page.goto(f"{dashboard.url}/#job={first}")
    expect_shown(page, first)
    page.goto(f"{dashboard.url}/#job={second}")
    expect_shown(page, second)
    page.go_back()
    expect_shown(page, first)
    page.go_forward()
    expect_shown(page, second)
    assert page.evaluate("window.sameDocument === true"), "the links did not reload the page"


def test_jobs_opened_in_the_dashboard_are_history_entries(dashboard) -> None:
    page = dashboard.page
    first = succeeded_job(dashboard.url, "geometry--table2.1-unmodified-spur")
    second = succeeded_job(dashboard.url, "geometry--table2.1-modified-helical")
    for job_id in (first, second):
        page.click("nav.tabs button[data-tab=jobs]")
        page.click(f"#jobs-table tr[data-job-id='{job_id}'] button.open-job")
        expect_shown(page, job_id)
    page.go_back()
    expect_shown(page, first)
    expect(page.locator(f"#jobs-table tr[data-job-id='{first}']")).to_have_class(
        re.compile(r"\bselected\b")
    )
    page.go_forward()
    expect_shown(page, second)


def test_a_fresh_design_editor_is_on_a_gear_pair(dashboard) -> None:
    page = dashboard.page
    assert page.input_value("#design-kind") == "gear-pair"
    assert page.eval_on_selector("#design-kind", "s => s.options[0].value") == "gear-pair"
    assert '"kind": "gear-pair"' in page.input_value("#design-json")
    groups = page.eval_on_selector_all(
        "#design-form fieldset.group", "gs => gs.map(g => g.dataset.group)"
    )
    assert groups[:2] == ["gears", "modifications"]


def test_long_result_page_has_a_section_index(dashboard) -> None:
    page = dashboard.page
    job_id = succeeded_job(dashboard.url, "mesh--table2.1-modified-helical", {"positions": 16})
    page.goto(f"{dashboard.url}/#job={job_id}")
    expect_shown(page, job_id)
    headings = page.eval_on_selector_all(
        "#result-view > .panel > h4", "hs => hs.map(h => h.textContent)"
    )
    links = page.locator("#result-index a")
    expect(page.locator("#result-index")).to_be_visible()
    assert len(headings) >= 6 and links.all_inner_texts() == headings
    last = page.locator("#result-view > .panel").last
    expect(last).not_to_be_in_viewport()
    links.last.click()
    expect(last.locator("h4")).to_be_in_viewport()
    expect(page.locator("#result-index")).to_be_in_viewport()
    assert page.evaluate("location.hash") == f"#job={job_id}", "a section link keeps the job"
    links.first.click()
    expect(page.locator("#result-view > .panel").first.locator("h4")).to_be_in_viewport()
    dashboard.screenshot("result-section-index")
