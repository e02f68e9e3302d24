"""Views of the analyses that landed after the first views: mesh-surrogate, twist-response and
planetary-response. Each test opens the example, runs it through the UI with short options, waits
until the plots report they rendered and checks the plotted data against the API's result (and,
for the surrogate, against a Python evaluation of its Legendre × Fourier basis)."""

import math
from itertools import pairwise
from math import radians
from typing import Any

import httpx
import numpy as np
import pytest
from frontend.browser_support import missing_panels, plot, run_view_with_plots

from gearvib.solver.mesh.surrogate import SurrogateBasis, SurrogateFit


def run_view(dashboard: Any, example: str, options: dict[str, str]) -> dict:
    """Run ``example`` through the UI; every plot drawn with data and axis titles; the result."""
    page = dashboard.page
    job_id, plots = run_view_with_plots(page, example, options, timeout_ms=120_000)
    assert page.get_attribute("#result-view", "data-analysis") == example.split("--")[0]
    for drawn in plots:
        assert all(t["x"] for t in drawn["traces"]), drawn["id"]
        assert drawn["xtitle"] and drawn["ytitle"], drawn["id"]
    assert page.locator("#result-view .panel[data-panel=no-dedicated-view]").count() == 0
    return httpx.get(f"{dashboard.url}/api/v1/jobs/{job_id}/result").json()


def drawn(values: list) -> list[float]:
    return [v for v in values if not (isinstance(v, float) and math.isnan(v))]


def shape_count(page: Any, plot_id: str) -> int:
    return page.eval_on_selector(
        f"#result-view .plot[data-plot-id='{plot_id}']", "gd => (gd.layout.shapes || []).length"
    )


def surrogate_fit(result: dict) -> SurrogateFit:
    """The fit of the result in the solver's own form (SI), for an independent evaluation."""
    b = result["basis"]
    basis = SurrogateBasis(
        b["deflection_degree"],
        b["twist_degree"],
        b["harmonics"],
        tuple(v * 1e-6 for v in b["deflection_range_um"]),
        tuple(radians(v) for v in b["twist_range_deg"]),
    )
    coefficients = {q["name"]: np.array(q["coefficients"]) for q in result["quantities"]}
    return SurrogateFit(basis, coefficients, {}, {}, {}, samples=result["samples"])


def test_mesh_surrogate_view(dashboard) -> None:
    options = {
        "deflection_degree": "3",
        "deflection_points": "4",
        "twist_degree": "3",
        "twist_points": "5",
        "harmonics": "4",
        "positions": "16",
        "validation_states": "20",
        "segments_per_line": "20",
    }
    result = run_view(dashboard, "mesh-surrogate--table2.1-modified-helical", options)
    page = dashboard.page
    quantities = result["quantities"]
    assert result["basis"]["harmonics"] == 4 and len(quantities[0]["coefficients"]) == 4
    errors = plot(page, "errors")
    assert [t["name"] for t in errors["traces"]] == [
        "fit, RMS",
        "fit, max",
        "validation, RMS",
        "validation, max",
    ]
    for trace, key in zip(
        errors["traces"],
        [
            "fit_rms_relative_error",
            "fit_max_relative_error",
            "validation_rms_relative_error",
            "validation_max_relative_error",
        ],
    ):
        assert trace["y"] == [q[key] for q in quantities] and len(trace["x"]) == 6
    fit = surrogate_fit(result)
    (d_lo, d_hi), (g_lo, g_hi) = (
        result["basis"]["deflection_range_um"],
        result["basis"]["twist_range_deg"],
    )
    mid_um, mid_deg = (d_lo + d_hi) / 2, (g_lo + g_hi) / 2
    scale = {"k_m_N_per_m": 1e-6, "k_t_Nm_per_rad": 1.0}
    for name, unit in scale.items():
        versus = plot(page, f"surrogate-{name}")
        assert len(versus["traces"]) == 3 and versus["xtitle"] == "relative twist γ = θp − θg [deg]"
        mid = versus["traces"][1]
        assert mid["name"].endswith("(mid fitted)") and len(mid["x"]) == 41
        # Mesh average from 64 phases in Python (the view uses 4H + 4): both exact for H = 4.
        twists = np.repeat(np.radians(mid["x"]), 64)
        phases = np.tile(np.arange(64) / 64, len(mid["x"]))
        values = (
            fit.evaluate_many(np.full(twists.size, mid_um * 1e-6), twists, phases)[name]
            .reshape(-1, 64)
            .mean(axis=1)
        )
        np.testing.assert_allclose(mid["y"], unit * values, rtol=1e-9)
        cycle = plot(page, f"cycle-{name}")["traces"][0]
        assert len(cycle["x"]) == 65
        exact = fit.evaluate_many(
            np.full(65, mid_um * 1e-6), np.full(65, radians(mid_deg)), np.array(cycle["x"])
        )[name]
        np.testing.assert_allclose(cycle["y"], unit * exact, rtol=1e-9)
        assert np.ptp(exact) > 1e-3 * np.abs(exact).mean()  # the Fourier terms are exercised
    # Every quantity, at off-grid points outside and inside the ranges (clipped outside).
    points = [(2.7, -0.031, 0.173), (5.1, 0.088, 0.91), (7.5, 0.2, 0.5)]
    js = page.evaluate(
        """async ([result, points]) => {
            const { evaluateSurrogate } = await import('/js/views/mesh_surrogate.js');
            return result.quantities.map(q => points.map(
                ([d, g, t]) => evaluateSurrogate(result.basis, q.coefficients, d, g, t)));
        }""",
        [result, points],
    )
    d, g, t = (np.array(column, float) for column in zip(*points))
    python = fit.evaluate_many(d * 1e-6, np.radians(g), t)
    for quantity, values in zip(quantities, js):
        np.testing.assert_allclose(values, python[quantity["name"]], rtol=1e-9)
    assert page.locator("#result-view table[data-table=quantities] tbody tr").count() == 6
    assert not missing_panels(page), missing_panels(page)
    dashboard.screenshot("view-mesh-surrogate")


def test_twist_response_view(dashboard) -> None:
    # From 150 Hz the softening resonance leaves a range with three branches (one unstable).
    options = {
        "mesh_frequency_start_Hz": "150",
        "mesh_frequency_stop_Hz": "600",
        "points": "60",
        "twist_points": "5",
        "positions_per_mesh_cycle": "8",
        "excitation_positions": "16",
        "segments_per_line": "20",
    }
    result = run_view(dashboard, "twist-response--table2.1-modified-helical", options)
    page = dashboard.page
    # The warnings come first, in a box that is visible without scrolling.
    first = page.locator("#result-view .panel").first
    assert first.get_attribute("data-panel") == "warnings"
    box = first.locator(".form-errors")
    assert box.is_visible() and box.bounding_box()["y"] < 800
    assert box.locator("li").count() == len(result["warnings"])
    assert any("exploratory" in w for w in result["warnings"]) and "exploratory" in box.inner_text()
    curve = result["curve"]
    unstable = [p for p in curve if not p["stable"]]
    assert unstable and result["multivalued_range_Hz"]
    amplitude = plot(page, "twist-amplitude")
    traces = {t["name"]: t for t in amplitude["traces"]}
    assert list(traces)[:4] == ["stable", "unstable", "linear 2-DOF", "backbone"]
    assert (traces["stable"]["color"], traces["stable"]["dash"]) == ("#1f77b4", None)
    assert (traces["unstable"]["color"], traces["unstable"]["dash"]) == ("#d62728", "dot")
    assert (traces["linear 2-DOF"]["color"], traces["linear 2-DOF"]["dash"]) == ("#555555", "dash")
    assert sorted(drawn(traces["stable"]["y"])) == sorted(
        p["twist_amplitude_deg"] for p in curve if p["stable"]
    )
    assert sorted(drawn(traces["unstable"]["x"])) == sorted(
        p["mesh_frequency_Hz"] for p in unstable
    )
    # Continuous curves: the stable lower and upper branches are not joined across the fold.
    y = traces["stable"]["y"]
    steps = [abs(b - a) for a, b in pairwise(y) if not (math.isnan(a) or math.isnan(b))]
    assert max(steps) < 0.1 * result["peak_twist_amplitude_deg"]
    branch0 = sorted((p for p in curve if p["branch"] == 0), key=lambda p: p["mesh_frequency_Hz"])
    assert (
        traces["linear 2-DOF"]["y"] == [p["linear_twist_amplitude_deg"] for p in branch0]
        and len(branch0) == 60
    )
    backbone = [p for p in result["backbone"] if p["frequency_Hz"] is not None]
    assert traces["backbone"]["x"] == [p["frequency_Hz"] for p in backbone] and backbone
    assert shape_count(page, "twist-amplitude") == 1
    stiffness = plot(page, "stiffness")
    assert (
        stiffness["xtitle"] == "relative twist γ = θp − θg [deg]"
        and stiffness["ytitle"] == "twist stiffness [N·m/rad]"
    )
    by_name = {t["name"]: t for t in stiffness["traces"]}
    for fit in result["fits"]:
        samples = by_name[f"{fit['name']} samples"]
        assert samples["x"] == [s["twist_deg"] for s in result["samples"]]
        assert samples["y"] == [s[f"{fit['name']}_Nm_per_rad"] for s in result["samples"]]
        line = by_name[f"{fit['name']} fit"]
        expected = np.polynomial.polynomial.polyval(
            np.radians(line["x"]), fit["coefficients_Nm_per_rad"]
        )
        np.testing.assert_allclose(line["y"], expected, rtol=1e-12)
    assert not missing_panels(page), missing_panels(page)
    dashboard.screenshot("view-twist-response")


def test_planetary_response_view(dashboard) -> None:
    options = {"mesh_frequency_points": "60", "points_per_chunk": "20"}
    result = run_view(dashboard, "planetary-response--table5.1-p4", options)
    page = dashboard.page
    harmonics = result["harmonics"]
    frequencies = result["mesh_frequencies_Hz"]
    assert len(frequencies) == 60 and len(harmonics) == 4
    assert page.locator("#result-view table[data-table=harmonics] tbody tr").count() == 4
    for harmonic in harmonics:
        p = harmonic["harmonic"]
        motion = plot(page, f"motion-p{p}")
        assert len(motion["traces"]) == 12 and motion["ytitle"] == "amplitude [µm or µrad]"
        sun_rotation = next(t for t in motion["traces"] if t["name"] == "sun: rotation β [µrad]")
        np.testing.assert_allclose(
            sun_rotation["y"],
            np.array(harmonic["members"]["sun"]["motion"]["rotation_rad"]) * 1e6,
            rtol=1e-12,
        )
        marks = [
            m
            for m in result["modes"]
            if m["type"] in harmonic["excitable_mode_types"]
            and frequencies[0] <= m["frequency_Hz"] / p <= frequencies[-1]
        ]
        assert shape_count(page, f"motion-p{p}") == len(marks)
    assert shape_count(page, "motion-p2") > 0
    titles = page.eval_on_selector_all(
        "#result-view .panel h4",
        "hs => Object.fromEntries(hs.map(h => [h.closest('.panel').dataset.panel, h.textContent]))",
    )
    assert "do not move" in titles["motion-p1"] and "do not move" not in titles["motion-p2"]
    assert shape_count(page, "loads-sun") == 1
    # Counter-phase p = 1 (k = 2 of N = 4): every net load on the sun cancels; in-phase p = 2
    # transmits torque and thrust. The bars show both, the cancelled ones at round-off.
    assert harmonics[0]["category"] == "counter-phase" and harmonics[1]["category"] == "in-phase"
    loads = {t["name"]: t["y"] for t in plot(page, "loads-sun")["traces"]}
    assert len(loads) == 8
    torque = loads["torque [N·m], from the planets"]
    assert torque == pytest.approx(
        [max(h["members"]["sun"]["planet_loads"]["torque_Nm"]) for h in harmonics], rel=1e-12
    )
    assert torque[0] < 1e-9 * torque[1]
    radial = loads["radial force [N], from the planets"]
    assert max(radial) < 1e-9 * max(torque)
    share = plot(page, "participation")
    assert [t["name"] for t in share["traces"]] == list(harmonics[0]["participation_share"])
    planet = next(t for t in share["traces"] if t["name"] == "planet")
    assert planet["y"][0] == pytest.approx(max(harmonics[0]["participation_share"]["planet"]))
    assert planet["y"][1] < 1e-9
    assert not missing_panels(page), missing_panels(page)
    dashboard.screenshot("view-planetary-response")
