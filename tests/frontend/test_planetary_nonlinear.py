"""The nonlinear planetary sweep in the browser: the planetary-response view draws the RMS DTE and
the contact-loss fraction of every mesh, the mode-type participation and the cancellation ratio
against mesh frequency, and per harmonic the mode-type shares, the leaked amplitude and the net
loads on sun, ring and carrier; the RMS motions of every body, the bearing and mesh loads and the
mesh-harmonic spectra against mesh frequency; at each detail frequency the DTE, mesh-force and
central-member histories and the dynamic contact pattern of every mesh — each trace exactly the
API's numbers (linear points dashed, up solid, down dotted)."""

from typing import Any

import httpx
import numpy as np
import pytest
from frontend.browser_support import missing_panels, plot, run_view_with_plots

EXAMPLE = "planetary-response--nonlinear-p4"
DASHES = {"linear": "dash", "up": "solid", "down": "dot"}
SWEEPS = ("linear", "up", "down")
LOAD_LABELS = {
    "radial_force_N": "radial force",
    "tilting_moment_Nm": "tilting moment",
    "axial_thrust_N": "axial thrust",
    "torque_Nm": "torque",
}


def mesh_names(count: int) -> list[str]:
    planets = count // 2
    return [f"{'sun' if i < planets else 'ring'}-planet P{i % planets + 1}" for i in range(count)]


def expected_traces(
    points: list[dict[str, Any]], names: list[str], value: Any, sweeps: tuple[str, ...]
) -> list[tuple[str, str, list[float], list[float]]]:
    """(name, dash, x, y) per sweep and series, in the view's order."""
    out = []
    for sweep in sweeps:
        chosen = [p for p in points if p["sweep"] == sweep]
        for i, name in enumerate(names):
            out.append(
                (
                    f"{name}, {sweep}",
                    DASHES[sweep],
                    [p["mesh_frequency_Hz"] for p in chosen],
                    [value(p, i) for p in chosen],
                )
            )
    return out


def drawn_traces(page: Any, plot_id: str) -> list[tuple[str, str, list[float], list[float]]]:
    return [(t["name"], t["dash"], t["x"], t["y"]) for t in plot(page, plot_id)["traces"]]


def test_the_nonlinear_sweep_panels_plot_the_api_numbers(dashboard) -> None:
    page = dashboard.page
    job_id, _ = run_view_with_plots(page, EXAMPLE, {}, timeout_ms=300_000)
    result = httpx.get(f"{dashboard.url}/api/v1/jobs/{job_id}/result").json()
    points = result["nonlinear_points"]
    assert {p["sweep"] for p in points} == {"linear", "up", "down"}
    meshes = mesh_names(len(points[0]["rms_dte_um"]))
    assert len(meshes) == 8
    dte = expected_traces(points, meshes, lambda p, i: p["rms_dte_um"][i], SWEEPS)
    assert drawn_traces(page, "nonlinear-dte") == dte
    loss = expected_traces(points, meshes, lambda p, i: p["contact_loss_fraction"][i], SWEEPS)
    assert drawn_traces(page, "nonlinear-contact-loss") == loss
    types = list(points[0]["mode_type_participation"])
    share = expected_traces(
        points, types, lambda p, i: p["mode_type_participation"][types[i]], SWEEPS
    )
    assert drawn_traces(page, "nonlinear-participation") == share
    ratio = expected_traces(
        points,
        ["largest cancelled / surviving"],
        lambda p, _: p["max_cancellation_ratio"],
        ("up", "down"),
    )
    assert drawn_traces(page, "nonlinear-cancellation") == ratio
    log_axis = page.eval_on_selector(
        "#result-view .plot[data-plot-id='nonlinear-cancellation']", "gd => gd.layout.yaxis.type"
    )
    assert log_axis == "log"
    _assert_harmonic_panels(page, points)
    _assert_motion_and_load_panels(page, points)
    _assert_detail_panels(page, result["nonlinear_details"])
    assert page.locator("#result-view .plot[data-plot-id='motion-p1']").count() == 1
    assert not missing_panels(page), missing_panels(page)
    dashboard.screenshot("view-planetary-response-nonlinear")


def _share_traces(points: list[dict[str, Any]], row: int) -> list[Any]:
    types = list(points[0]["harmonics"][row]["mode_type_share"])
    return expected_traces(
        points, types, lambda q, i: q["harmonics"][row]["mode_type_share"][types[i]], SWEEPS
    )


def _load_traces(points: list[dict[str, Any]], row: int) -> list[Any]:
    cancelled = points[0]["harmonics"][row]["cancelled"]
    series = [(m, f) for m in ("sun", "ring", "carrier") for f in LOAD_LABELS]
    names = [
        f"{m} {LOAD_LABELS[f]}" + (" (cancelled)" if f in cancelled[m] else "") for m, f in series
    ]
    return expected_traces(
        points,
        names,
        lambda q, i: q["harmonics"][row]["net_loads"][series[i][0]][series[i][1]],
        SWEEPS,
    )


def _assert_harmonic_panels(page: Any, points: list[dict[str, Any]]) -> None:
    """Per harmonic: mode-type shares, leaked amplitude, net loads (cancelled ones named)."""
    harmonics = points[0]["harmonics"]
    assert [h["harmonic"] for h in harmonics] == [1, 2, 3, 4]
    for row, first in enumerate(harmonics):
        p = first["harmonic"]
        assert drawn_traces(page, f"nonlinear-harmonic-shares-p{p}") == _share_traces(points, row)
        assert drawn_traces(page, f"nonlinear-net-loads-p{p}") == _load_traces(points, row)
    leak = expected_traces(
        points,
        [f"p = {h['harmonic']}" for h in harmonics],
        lambda q, i: q["harmonics"][i]["leak_amplitude_ratio"],
        SWEEPS,
    )
    assert drawn_traces(page, "nonlinear-leak") == leak
    counter = [n for n, *_ in drawn_traces(page, "nonlinear-net-loads-p1") if "(cancelled)" in n]
    assert len(counter) == 3 * 4 * len(SWEEPS)


MOTIONS = {
    "translation": "rms_translation_um",
    "axial": "rms_axial_um",
    "tilt": "rms_tilt_urad",
    "rotation": "rms_rotation_urad",
}


def _assert_motion_and_load_panels(page: Any, points: list[dict[str, Any]]) -> None:
    """Motions per body, RMS radial force per bearing, mesh RMS and largest force per mesh, and
    harmonics 1 … 4 of DTE and force of planet 1's sun-planet and ring-planet meshes."""
    bodies = list(points[0]["motions"])
    assert len(bodies) == 7
    for suffix, field in MOTIONS.items():
        expected = expected_traces(
            points, bodies, lambda p, i, field=field: p["motions"][bodies[i]][field], SWEEPS
        )
        assert drawn_traces(page, f"nonlinear-motion-{suffix}") == expected
    bearings = [b["bearing"] for b in points[0]["bearing_loads"]]
    radial = expected_traces(
        points, bearings, lambda p, i: p["bearing_loads"][i]["rms_radial_force_N"], SWEEPS
    )
    assert drawn_traces(page, "nonlinear-bearing-loads") == radial
    meshes = mesh_names(8)
    for plot_id, field in (("rms-force", "rms_force_N"), ("max-force", "max_force_N")):
        expected = expected_traces(
            points, meshes, lambda p, i, field=field: p["mesh_loads"][field][i], SWEEPS
        )
        assert drawn_traces(page, f"nonlinear-mesh-{plot_id}") == expected
    pairs = [(m, k) for m in (0, 4) for k in range(4)]
    names = [f"{meshes[m]}, p = {k + 1}" for m, k in pairs]
    for plot_id, field in (("dte", "dte_um"), ("force", "mesh_force_N")):
        expected = expected_traces(
            points,
            names,
            lambda p, i, field=field: p["spectrum"][field][pairs[i][0]][pairs[i][1]],
            SWEEPS,
        )
        assert drawn_traces(page, f"nonlinear-spectrum-{plot_id}") == expected


def _assert_detail_panels(page: Any, details: list[dict[str, Any]]) -> None:
    """Per detail: DTE and force histories per mesh, the central members' x, y, z and φ, θ, β,
    and the 8 contact-pattern heatmaps ([face][roll] of the API's [roll][face] grid)."""
    assert [d["sweep"] for d in details] == ["up", "down"]
    meshes = mesh_names(8)
    for index, detail in enumerate(details):
        plot_id = f"nonlinear-detail-{index}"
        x = detail["phase_cycles"]
        for suffix, field in (("dte", "dte_um"), ("force", "mesh_force_N")):
            expected = [(name, x, detail[field][i]) for i, name in enumerate(meshes)]
            _assert_about_mean(drawn_traces(page, f"{plot_id}-{suffix}"), expected)
        for suffix, fields in (
            ("translations", ("x_um", "y_um", "z_um")),
            ("rotations", ("phi_urad", "theta_urad", "beta_urad")),
        ):
            expected = [
                (f"{member} {f.split('_')[0]}", x, detail["members"][member][f])
                for member in ("sun", "ring", "carrier")
                for f in fields
            ]
            _assert_about_mean(drawn_traces(page, f"{plot_id}-{suffix}"), expected)
        drawn = plot(page, f"{plot_id}-patterns")["traces"]
        assert [t["name"] for t in drawn] == meshes
        for trace, pattern in zip(drawn, detail["contact_patterns"], strict=True):
            assert trace["type"] == "heatmap"
            assert trace["x"] == pattern["roll_angle_pinion_deg"]
            assert trace["y"] == pattern["face_mm"]
            assert trace["z"] == [list(column) for column in zip(*pattern["load_N_per_mm"])]


def _assert_about_mean(
    drawn: list[Any], expected: list[tuple[str, list[float], list[float]]]
) -> None:
    """History traces (name, solid, x, y) = the API's y about its mean (1e-9 of its largest
    value: the mean is summed in the page)."""
    assert [(n, d, x) for n, d, x, _ in drawn] == [(n, "solid", x) for n, x, _ in expected]
    for (*_, y), (*_, values) in zip(drawn, expected, strict=True):
        about = np.array(values) - np.mean(values)
        assert y == pytest.approx(about.tolist(), abs=1e-9 * np.abs(values).max())
