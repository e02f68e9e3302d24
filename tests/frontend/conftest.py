"""Browser fixtures: one headless Chromium per session, a fresh page per test that records
console errors and page errors, and screenshots under test-output/screenshots/."""

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from support import REPO, Service

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--headless=new",
    "--disable-gpu",
    "--enable-unsafe-swiftshader",
    "--use-angle=swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
SCREENSHOTS = REPO / "test-output" / "screenshots"


@dataclass
class Dashboard:
    """A page on the dashboard and what its console reported."""

    page: object
    url: str
    errors: list[str] = field(default_factory=list)
    allowed: list[str] = field(default_factory=list)

    def unexpected_errors(self) -> list[str]:
        return [
            error
            for error in self.errors
            if not any(fragment in error for fragment in self.allowed)
        ]

    def screenshot(self, name: str) -> Path:
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        path = SCREENSHOTS / f"{name}.png"
        self.page.screenshot(path=str(path), full_page=True)
        return path


@pytest.fixture(scope="session")
def browser() -> Iterator[object]:
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        chromium = playwright.chromium.launch(
            executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True
        )
        yield chromium
        chromium.close()


@contextmanager
def dashboard_at(browser: object, url: str) -> Iterator[Dashboard]:
    """A fresh 1280×800 page on the dashboard at ``url``, recording console and page errors."""
    context = browser.new_context(viewport={"width": 1280, "height": 800}, accept_downloads=True)
    page = context.new_page()
    page.set_default_timeout(15_000)
    board = Dashboard(page=page, url=url)
    page.on(
        "console",
        lambda message: message.type == "error" and board.errors.append(f"console: {message.text}"),
    )
    page.on("pageerror", lambda error: board.errors.append(f"pageerror: {error}"))
    page.goto(url + "/")
    page.wait_for_selector("body[data-ready=true]")
    try:
        yield board
    finally:
        context.close()


@pytest.fixture
def dashboard(browser: object, service: Service) -> Iterator[Dashboard]:
    """The dashboard at 1280×800; fails the test on any console error not explicitly allowed."""
    with dashboard_at(browser, service.url) as board:
        yield board
    assert not board.unexpected_errors(), board.unexpected_errors()
