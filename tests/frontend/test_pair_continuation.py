"""The pair-response view of a continuation result in the browser: run the Table 2.1 continuation
example through the UI and check every drawn number against the API's result: the branches'
RMS DTE split into runs of one stability (stable solid, unstable dashed, a run's boundary point
drawn by both runs), one marker per bifurcation at its frequency, the largest Floquet multiplier
modulus with the |μ| = 1 line, and the surveyed motion's Poincaré section and DTE lines."""

import gzip
import itertools
import json
import math
from typing import Any

import httpx
from frontend.browser_support import missing_panels, plot, run_view_with_plots
from support import REPO

EXAMPLE = "pair-response--continuation-table2.1"
STORED = REPO / "tests" / "data" / "example_results" / f"{EXAMPLE}.json.gz"
Segment = list[tuple[float, float]]


def expected_segments(branch: dict[str, Any], stable: bool) -> list[Segment]:
    """(f, RMS DTE) of each run of ``stable`` points, each run closed by the next run's first
    point."""
    points = branch["points"]
    runs = [list(run) for _, run in itertools.groupby(points, key=lambda p: p["stable"])]
    segments = []
    for index, run in enumerate(runs):
        closing = runs[index + 1][:1] if index + 1 < len(runs) else []
        if run[0]["stable"] == stable:
            segments.append([(p["mesh_frequency_Hz"], p["rms_dte_um"]) for p in run + closing])
    return segments


def drawn_segments(trace: dict[str, Any]) -> list[Segment]:
    """The NaN-separated pieces of a drawn line."""
    segments: list[Segment] = [[]]
    for x, y in zip(trace["x"], trace["y"], strict=True):
        if math.isnan(x):
            assert math.isnan(y)
            segments.append([])
        else:
            segments[-1].append((x, y))
    return segments


def drawn_extra(page: Any, plot_id: str) -> dict[str, Any]:
    """Marker symbols, hover texts and shapes of a drawn plot (not read by browser_support.plot)."""
    return page.eval_on_selector(
        f"#result-view .plot[data-plot-id='{plot_id}'][data-rendered=true]",
        """gd => ({
            symbols: Object.fromEntries(
                gd.data.map(t => [t.name, t.marker ? t.marker.symbol : null])),
            hover: Object.fromEntries(gd.data.map(t => [t.name, t.hovertext || null])),
            shapes: (gd.layout.shapes || []).map(s => [s.y0, s.y1, s.xref]),
        })""",
    )


def test_the_continuation_view_plots_the_api_numbers(dashboard) -> None:
    page = dashboard.page
    job_id, _ = run_view_with_plots(page, EXAMPLE, {}, timeout_ms=300_000)
    result = httpx.get(f"{dashboard.url}/api/v1/jobs/{job_id}/result").json()
    assert result["points"] == [] and result["converged"]
    (branch,) = result["branches"]
    assert branch["period_cycles"] == 1
    stability = [p["stable"] for p in branch["points"]]
    assert any(stability) and not all(stability)
    _assert_branches(page, branch)
    _assert_bifurcations(page, result["bifurcations"])
    multiplier = plot(page, "orbit-multiplier")
    assert [(t["name"], t["x"], t["y"]) for t in multiplier["traces"]] == [
        (
            "period 1 (branch 0)",
            [p["mesh_frequency_Hz"] for p in branch["points"]],
            [p["max_multiplier_abs"] for p in branch["points"]],
        )
    ]
    assert drawn_extra(page, "orbit-multiplier")["shapes"] == [[1, 1, "paper"]]
    _assert_motion(page, result["motions"])
    assert not missing_panels(page), missing_panels(page)
    dashboard.screenshot("view-pair-response-continuation")


def _assert_branches(page: Any, branch: dict[str, Any]) -> None:
    """Solid exactly over the stable runs, dashed exactly over the unstable ones; together every
    point once, a boundary point twice (end of one run, start of the next)."""
    drawn = plot(page, "orbit-dte")
    traces = {t["name"]: t for t in drawn["traces"]}
    solid, dashed = traces["period 1, stable"], traces["period 1, unstable"]
    assert (solid["dash"], dashed["dash"]) == ("solid", "dash")
    solid_segments, dashed_segments = drawn_segments(solid), drawn_segments(dashed)
    assert solid_segments == expected_segments(branch, True)
    assert dashed_segments == expected_segments(branch, False)
    boundaries = sum(a != b for a, b in itertools.pairwise(p["stable"] for p in branch["points"]))
    drawn_points = sum(len(s) for s in solid_segments + dashed_segments)
    assert drawn_points == len(branch["points"]) + boundaries
    for segment in dashed_segments:
        unstable = {
            (p["mesh_frequency_Hz"], p["rms_dte_um"]) for p in branch["points"] if not p["stable"]
        }
        assert all(point in unstable for point in segment[:-1])


def _assert_bifurcations(page: Any, bifurcations: list[dict[str, Any]]) -> None:
    """One marker per located bifurcation at its frequency and RMS DTE, a symbol per type."""
    drawn = plot(page, "orbit-dte")
    extra = drawn_extra(page, "orbit-dte")
    kinds = sorted({b["type"] for b in bifurcations})
    assert kinds == ["fold", "neimark-sacker"]
    markers = {t["name"]: t for t in drawn["traces"] if t["name"] in kinds}
    assert sorted(markers) == kinds
    for kind in kinds:
        chosen = [b for b in bifurcations if b["type"] == kind]
        assert markers[kind]["x"] == [b["mesh_frequency_Hz"] for b in chosen]
        assert markers[kind]["y"] == [b["rms_dte_um"] for b in chosen]
        assert all(
            text.startswith(f"{kind} at {b['mesh_frequency_Hz']:.1f} Hz")
            for text, b in zip(extra["hover"][kind], chosen, strict=True)
        )
    assert len({extra["symbols"][kind] for kind in kinds}) == len(kinds)


def _assert_motion(page: Any, motions: list[dict[str, Any]]) -> None:
    """The 6600 Hz survey: section, DTE lines and the label with its evidence as text."""
    (motion,) = motions
    section = plot(page, "motion-1-section")
    assert "6600 Hz, quasi-periodic" in page.inner_text(
        "#result-view .panel[data-panel=motion-1-section] h4"
    )
    (trace,) = section["traces"]
    assert trace["x"] == motion["section_dte_um"]
    assert trace["y"] == motion["section_dte_quarter_um"]
    lines = {t["name"]: t for t in plot(page, "motion-1-lines")["traces"]}["DTE lines"]
    assert lines["x"] == [line["order"] for line in motion["lines"]]
    assert lines["y"] == [line["amplitude_um"] for line in motion["lines"]]
    cells = page.locator(
        "#result-view table[data-table=motion-1-summary] tbody td"
    ).all_inner_texts()
    summary = dict(zip(cells[::2], cells[1::2], strict=True))
    assert summary["label"] == "quasi-periodic"
    assert summary["period [mesh cycles]"] == "— (no repeat)"
    # six significant digits (units.js formatNumber)
    residual = float(summary["repeat residual [–]"])
    assert math.isclose(residual, motion["repeat_residual"], rel_tol=1e-5)
    largest = float(summary["largest Lyapunov exponent [1/cycle]"])
    assert math.isclose(largest, motion["lyapunov_exponents_per_cycle"][0], rel_tol=1e-4)


def test_period_two_sweep_points_and_an_unfinished_run_are_told_apart(dashboard) -> None:
    """The stored result with its branch repeated as a period-2 branch, time-sweep points and
    converged false, through the view's own panels in the page: a legend entry per period and
    stability (period 2 in another colour), the speed-up/down points as markers, the reason in
    the title."""
    result = json.loads(gzip.decompress(STORED.read_bytes()))
    result["branches"].append({**result["branches"][0], "period_cycles": 2})
    result["converged"], result["reason"] = False, "branch 1: step below its minimum"
    sweep = [
        {"sweep": sweep, "mesh_frequency_Hz": 6000.0 + i, "rms_dte_um": 4.0 + i}
        for i, sweep in enumerate(("up", "down", "linear"))
    ]
    result["points"] = sweep
    panels = dashboard.page.evaluate(
        """async (result) => {
            const view = await import('/js/views/pair_continuation.js');
            return view.continuationPanels(result).map(p => ({
                id: p.id, title: p.title,
                traces: (p.data || []).map(t => ({
                    name: t.name, showlegend: t.showlegend, x: t.x, y: t.y,
                    color: t.line ? t.line.color : null})),
            }));
        }""",
        result,
    )
    dte = panels[0]
    assert dte["id"] == "orbit-dte"
    assert dte["title"].endswith("not converged: branch 1: step below its minimum")
    names = [t["name"] for t in dte["traces"]]
    assert names[:4] == [
        "period 1, stable",
        "period 1, unstable",
        "period 2, stable",
        "period 2, unstable",
    ]
    lines = dte["traces"][:4]
    assert lines[0]["color"] == lines[1]["color"] != lines[2]["color"] == lines[3]["color"]
    assert lines[2]["y"] == lines[0]["y"] and lines[3]["y"] == lines[1]["y"]
    markers = {t["name"]: t for t in dte["traces"][4:]}
    assert (markers["speed-up"]["x"], markers["speed-up"]["y"]) == ([6000.0], [4.0])
    assert (markers["speed-down"]["x"], markers["speed-down"]["y"]) == ([6001.0], [5.0])
    assert not any("linear" in name for name in markers)
    multiplier = panels[1]
    assert [t["name"] for t in multiplier["traces"]] == [
        "period 1 (branch 0)",
        "period 2 (branch 1)",
    ]
