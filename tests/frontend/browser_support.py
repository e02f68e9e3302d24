"""Helpers for browser tests: open an example, run its analysis through the UI, read plots."""

import base64
from typing import Any


def open_example(page: Any, name: str) -> None:
    page.click("nav.tabs button[data-tab=design]")
    page.click(f"#examples-list button[data-example='{name}']")
    page.wait_for_selector("#design-form fieldset.group")


def run_through_ui(
    page: Any, example: str, options: dict[str, str] | None = None, force: bool = False
) -> str:
    """Open ``example``, set option fields by path, press Run; returns the id of the job."""
    open_example(page, example)
    page.click("nav.tabs button[data-tab=jobs]")
    for path, value in (options or {}).items():
        page.fill(f"#options-form .field[data-path='{path}'] input", value)
    if force:
        page.check("#launch-force")
    with page.expect_response(
        lambda r: r.url.endswith("/api/v1/jobs") and r.request.method == "POST"
    ) as posted:
        page.click("#launch-run")
    response = posted.value
    assert response.status in (200, 202), response.text()
    return response.json()["id"]


def wait_for_view(page: Any, job_id: str, timeout_ms: int = 120_000) -> None:
    page.wait_for_selector(
        f"#jobs-table tr[data-job-id='{job_id}'][data-status=succeeded]",
        state="attached",
        timeout=timeout_ms,
    )
    page.wait_for_selector("#result-view[data-state=rendered]", timeout=timeout_ms)
    assert page.evaluate("location.hash") == f"#job={job_id}"


def run_view_with_plots(
    page: Any, example: str, options: dict[str, str], timeout_ms: int
) -> tuple[str, list[dict[str, Any]]]:
    """Run ``example`` through the UI and wait for its view; the job id and every drawn plot.

    Every plot must have traces with data and axis titles (the scene's for 3-D plots).
    """
    job_id = run_through_ui(page, example, options)
    wait_for_view(page, job_id, timeout_ms=timeout_ms)
    plots = []
    for plot_id in page.eval_on_selector_all(
        "#result-view .plot", "ps => ps.map(p => p.dataset.plotId)"
    ):
        drawn = plot(page, plot_id)
        assert drawn["traces"], plot_id
        assert all(
            (t["x"] and len(t["x"])) or (t["z"] and len(t["z"])) or (t["y"] and len(t["y"]))
            for t in drawn["traces"]
        ), plot_id
        titles = (
            [drawn["scene"]["x"], drawn["scene"]["z"]]
            if drawn["scene"]
            else [drawn["xtitle"], drawn["ytitle"]]
        )
        assert all(titles), (plot_id, titles)
        plots.append(drawn)
    return job_id, plots


def plot(page: Any, plot_id: str, root: str = "#result-view") -> dict[str, Any]:
    """Traces and axis titles Plotly drew in the plot ``plot_id`` (after data-rendered)."""
    selector = f"{root} .plot[data-plot-id='{plot_id}'][data-rendered=true]"
    page.wait_for_selector(selector)
    return page.eval_on_selector(
        selector,
        """gd => ({
            id: gd.dataset.plotId,
            traces: gd.data.map(t => ({
                type: t.type || 'scatter', name: t.name,
                x: t.x ? Array.from(t.x) : null,
                y: t.y ? Array.from(t.y) : null,
                z: t.z ? Array.from(t.z) : null,
                dash: t.line ? t.line.dash : null,
                color: t.line ? t.line.color : null,
            })),
            xtitle: gd.layout.xaxis && gd.layout.xaxis.title ? gd.layout.xaxis.title.text : null,
            ytitle: gd.layout.yaxis && gd.layout.yaxis.title ? gd.layout.yaxis.title.text : null,
            scene: gd.layout.scene ? {
                x: gd.layout.scene.xaxis.title.text,
                y: gd.layout.scene.yaxis.title.text,
                z: gd.layout.scene.zaxis.title.text,
            } : null,
            frames: gd._transitionData && gd._transitionData._frames
                ? gd._transitionData._frames.length : 0,
        })""",
    )


def missing_panels(page: Any, root: str = "#result-view") -> list[str]:
    return page.eval_on_selector_all(
        f"{root} .panel .view-missing",
        "ms => ms.map(m => m.closest('.panel').dataset.panel + ': ' + m.textContent)",
    )


def canvas_not_blank(page: Any, plot_id: str) -> int:
    """Distinct colours in a screenshot of the WebGL canvas of a 3-D plot (1 means blank).

    The pixels are read from what the browser composited (a screenshot of the canvas element),
    decoded by the page's own image decoder.
    """
    canvas = page.locator(
        f"#result-view .plot[data-plot-id='{plot_id}'] .gl-container canvas"
    ).first
    png = base64.b64encode(canvas.screenshot()).decode()
    return page.evaluate(
        """async (png) => {
            const image = new Image();
            image.src = 'data:image/png;base64,' + png;
            await image.decode();
            const copy = document.createElement('canvas');
            copy.width = image.width; copy.height = image.height;
            const ctx = copy.getContext('2d');
            ctx.drawImage(image, 0, 0);
            const pixels = ctx.getImageData(0, 0, copy.width, copy.height).data;
            const colours = new Set();
            for (let i = 0; i < pixels.length; i += 4 * 7) {
                colours.add(pixels[i] + ',' + pixels[i + 1] + ',' + pixels[i + 2]);
            }
            return colours.size;
        }""",
        png,
    )
