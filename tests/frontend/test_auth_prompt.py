"""The dashboard against a keyed service: it asks for the API key once, keeps it, runs a job and
shows its result; a user who cancels the prompt is not asked again."""

import hashlib
from collections.abc import Iterator

import pytest
from frontend.browser_support import run_through_ui, wait_for_view
from support import Service, service_env

KEY = "dashboard-test-key-0123456789"
EXAMPLE = "geometry--table2.1-modified-helical"
UNAUTHORIZED_LOAD = "401 (Unauthorized)"


@pytest.fixture(scope="module")
def keyed(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Service]:
    data = tmp_path_factory.mktemp("keyed-dashboard")
    entry = "sha256:" + hashlib.sha256(KEY.encode()).hexdigest()
    running = Service(service_env(data, GEARVIB_API_KEYS=entry), data / "serve.log").start()
    yield running
    running.stop()


def open_page(
    browser: object, url: str, answer: str | None
) -> tuple[object, object, list[str], list[str]]:
    """A page on the dashboard that answers every prompt with ``answer`` (None: cancel)."""
    context = browser.new_context(viewport={"width": 1280, "height": 800})
    page = context.new_page()
    page.set_default_timeout(15_000)
    prompts: list[str] = []
    errors: list[str] = []

    def on_dialog(dialog: object) -> None:
        prompts.append(dialog.message)
        dialog.accept(answer) if answer is not None else dialog.dismiss()

    page.on("dialog", on_dialog)
    page.on(
        "console",
        lambda m: m.type == "error" and UNAUTHORIZED_LOAD not in m.text and errors.append(m.text),
    )
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.goto(url + "/")
    page.wait_for_selector("body[data-ready=true]")
    return context, page, prompts, errors


def test_the_dashboard_asks_for_the_key_once_and_works(browser: object, keyed: Service) -> None:
    context, page, prompts, errors = open_page(browser, keyed.url, KEY)
    try:
        page.wait_for_function("localStorage.getItem('gearvib.apiKey') !== null")
        assert page.evaluate("localStorage.getItem('gearvib.apiKey')") == KEY
        job_id = run_through_ui(page, EXAMPLE, force=True)
        wait_for_view(page, job_id)
        page.reload()
        page.wait_for_selector("body[data-ready=true]")
        page.wait_for_selector(f"#jobs-table tr[data-job-id='{job_id}']", state="attached")
        assert len(prompts) == 1 and "API key" in prompts[0], prompts
        assert not errors, errors
    finally:
        context.close()


def test_a_cancelled_prompt_is_not_repeated(browser: object, keyed: Service) -> None:
    context, page, prompts, _ = open_page(browser, keyed.url, None)
    try:
        page.wait_for_selector(".notices *", state="attached")
        page.wait_for_load_state("networkidle")
        assert len(prompts) == 1, prompts
        assert page.evaluate("localStorage.getItem('gearvib.apiKey')") is None
    finally:
        context.close()
