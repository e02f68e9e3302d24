"""Every result view: open an example, run it through the UI (short options), wait until the
plots report they rendered, and check the plotted data against the API's result."""

import math

import httpx
import pytest
from frontend.browser_support import (
    canvas_not_blank,
    missing_panels,
    plot,
    run_view_with_plots,
)
from support import wait_for


def result_of(url: str, job_id: str) -> dict:
    return httpx.get(f"{url}/api/v1/jobs/{job_id}/result").json()


def check_geometry(page, result) -> None:
    ratios = plot(page, "contact-ratios")
    assert ratios["traces"][0]["y"][:2] == [
        result["contact_ratio_transverse"],
        result["contact_ratio_overlap"],
    ]
    path = plot(page, "path-of-contact")
    assert len(path["traces"]) >= 6
    names = [t["name"] for t in path["traces"]]
    assert any(name.startswith("path of contact") for name in names)


def check_planetary_geometry(page, result) -> None:
    layout = plot(page, "planet-layout")
    centres = next(t for t in layout["traces"] if t["name"] == "planet centres")
    assert len(centres["x"]) == len(result["planets"]) == 4


def check_mesh(page, result) -> None:
    ste = plot(page, "ste")
    assert ste["traces"][0]["y"] == result["mesh_cycle"]["ste_um"]
    assert len(ste["traces"][0]["x"]) == 16
    moments = plot(page, "moments")
    assert moments["traces"][0]["y"] == result["mesh_cycle"]["pinion_twist_moment_Nm"]
    pattern = result["contact_pattern"]
    mean = plot(page, "pattern-mean")
    assert mean["traces"][0]["type"] == "heatmap" and len(mean["traces"][0]["z"]) == len(
        pattern["face_position_mm"]
    )
    frames = pattern["frames"]
    assert len(frames) == 16
    for index in (0, 5, 11):
        if index:
            page.eval_on_selector(
                "#result-view .panel[data-panel=pattern-instantaneous] input.position-slider",
                "(slider, index) => { slider.value = String(index); "
                "slider.dispatchEvent(new Event('input')); }",
                index,
            )
        page.wait_for_selector(
            f"#result-view .plot[data-plot-id=pattern-instantaneous][data-frame='{index}']"
        )
        drawn = plot(page, "pattern-instantaneous")
        frame = frames[index]
        segments = next(t for t in drawn["traces"] if t["name"] == "segment line load")
        assert segments["x"] == frame["roll_angle_pinion_deg"]
        assert segments["y"] == frame["face_position_mm"]
        colours = page.eval_on_selector(
            "#result-view .plot[data-plot-id=pattern-instantaneous]",
            "gd => Array.from(gd.data.find(t => t.name === 'segment line load').marker.color)",
        )
        assert colours == frame["load_N_per_mm"]
        lines = [t for t in drawn["traces"] if t["name"] == "contact lines"]
        assert [t["x"] for t in lines] == [
            line["roll_angle_pinion_deg"] for line in frame["contact_lines"]
        ]
    assert frames[5]["roll_angle_pinion_deg"] != frames[11]["roll_angle_pinion_deg"]
    assert "position 12 of 16" in page.inner_text(
        "#result-view .panel[data-panel=pattern-instantaneous] .position-label"
    )
    tables = page.eval_on_selector("#csv-table", "s => [...s.options].map(o => o.text)")
    rows = sum(len(frame["load_N_per_mm"]) for frame in frames)
    assert f"contact_pattern.frames (one row per entry) ({rows} rows)" in tables
    assert len(tables) < 12, tables


def check_mesh_sweep(page, result) -> None:
    k_m = plot(page, "sweep-mean_k_m_N_per_m")
    assert k_m["traces"][0]["y"] == [p["mean_k_m_N_per_m"] for p in result["points"]]


def _shape_traces(page) -> list[dict]:
    return page.eval_on_selector(
        "#result-view .plot[data-plot-id='mode-shape']",
        "gd => gd.data.map(t => ({name: t.name, x: Array.from(t.x), y: "
        "Array.from(t.y), z: Array.from(t.z)}))",
    )


def _at_rest(pinion: dict) -> bool:
    """True once the pinion's axis start (after two rims of 50 points) sits at the origin: the
    shape is drawn at amplitude 0."""
    return bool(abs(pinion["x"][2 * 50]) < 1e-9 and abs(pinion["y"][2 * 50]) < 1e-9)


def check_pair_modes(page, result) -> None:
    energy = plot(page, "energy")
    assert len(energy["traces"]) == 3 and len(energy["traces"][0]["y"]) == len(result["modes"])
    shape = plot(page, "mode-shape")
    assert [t["name"] for t in shape["traces"]] == ["pinion", "gear", "line of action (E1)"]
    assert shape["scene"]["z"] == "z (axial) [mm]"
    assert canvas_not_blank(page, "mode-shape") > 3
    # The animation moves the bodies between frames and leaves the line of action at rest.
    first = _shape_traces(page)
    wait_for(lambda: _shape_traces(page)[0]["x"] != first[0]["x"], 15)
    second = _shape_traces(page)
    assert first[0]["x"] != second[0]["x"] and first[1]["y"] != second[1]["y"]
    assert first[2] == second[2]
    # At rest (amplitude 0) the bodies sit in the frame of Fig. 2.1: the line of action at E2 = r_p
    # from the pinion centre, the gear centre at (B, r_p + r_g), B = (r_p + r_g) tan Φ.
    page.eval_on_selector(
        "#result-view input.amplitude",
        "a => { a.value = '0'; a.dispatchEvent(new Event('input')); }",
    )
    page.click("#result-view .play-pause")
    wait_for(lambda: _at_rest(_shape_traces(page)[0]), 15)
    rest = _shape_traces(page)
    bodies = result["bodies"]
    r_p, r_g = bodies["base_radius_pinion_mm"], bodies["base_radius_gear_mm"]
    big_b = (r_p + r_g) * math.tan(math.radians(bodies["operating_pressure_angle_deg"]))
    spoke = 2 * 50  # two rims of 49 points, each closed by a gap, then the axis from -w/2 to +w/2
    pinion, gear, line = rest
    assert (pinion["x"][spoke], pinion["y"][spoke]) == pytest.approx((0.0, 0.0), abs=1e-9)
    assert (gear["x"][spoke], gear["y"][spoke]) == pytest.approx((big_b, r_p + r_g), rel=1e-12)
    assert math.hypot(big_b, r_p + r_g) == pytest.approx(bodies["center_distance_mm"], rel=1e-9)
    assert (line["x"], line["y"]) == (pytest.approx([0.0, big_b]), pytest.approx([r_p, r_p]))
    assert [gear["z"][spoke], gear["z"][spoke + 1]] == pytest.approx(
        [-bodies["face_width_mm"] / 2, bodies["face_width_mm"] / 2]
    )
    # The rim of the gear touches the line of action (tangent at its base circle).
    assert min(y for y in gear["y"] if not math.isnan(y)) == pytest.approx(r_p, rel=1e-3)


def check_pair_response(page, result) -> None:
    dte = plot(page, "rms-dte")
    sweeps = {p["sweep"] for p in result["points"]}
    assert len(dte["traces"]) == len(sweeps)
    linear = next(t for t in dte["traces"] if t["name"].startswith("linear"))
    assert len(linear["x"]) == sum(p["sweep"] == "linear" for p in result["points"]) == 12
    assert linear["dash"] == "dash"
    detail = result["details"][0]
    force = plot(page, f"detail-{detail['sweep']}-{round(detail['mesh_frequency_Hz'])}-F_N")
    assert force["traces"][1]["y"] == detail["dynamic"]["F_N"]
    # The spectrum: DTE and twist on separate, non-overlapping subplots (not two y-axes over one).
    point = min(
        (p for p in result["points"] if p["sweep"] == detail["sweep"]),
        key=lambda p: abs(p["mesh_frequency_Hz"] - detail["mesh_frequency_Hz"]),
    )
    plot_id = f"detail-{detail['sweep']}-{round(detail['mesh_frequency_Hz'])}-spectrum"
    selector = f"#result-view .plot[data-plot-id='{plot_id}'][data-rendered=true]"
    spectrum = page.eval_on_selector(
        selector,
        """gd => ({traces: gd.data.map(t => ({
                      y: Array.from(t.y), xaxis: t.xaxis || 'x', yaxis: t.yaxis || 'y'})),
                  top: gd._fullLayout.yaxis.domain, bottom: gd._fullLayout.yaxis2.domain,
                  titles: [gd._fullLayout.yaxis.title.text, gd._fullLayout.yaxis2.title.text]})""",
    )
    assert [(t["xaxis"], t["yaxis"]) for t in spectrum["traces"]] == [("x", "y"), ("x2", "y2")]
    assert (
        spectrum["traces"][0]["y"] == point["spectrum"]["dte_um"]
        and spectrum["traces"][1]["y"] == point["spectrum"]["twist_deg"]
    )
    assert spectrum["bottom"][1] < spectrum["top"][0]
    assert spectrum["titles"] == ["DTE amplitude [µm]", "twist amplitude [deg]"]


def check_multiple_scales(page, result) -> None:
    curve = plot(page, "frequency-amplitude")
    names = [t["name"] for t in curve["traces"]]
    assert names[:2] == ["stable", "unstable"]
    up = next(t for t in curve["traces"] if t["name"] == "numerical, speed-up")
    assert len(up["x"]) == sum(p["sweep"] == "up" for p in result["numerical"])
    assert "onset of total contact loss" in names
    # Points unstable only by the Jacobian artefact (docs/readings.md#r4-6) are drawn apart from
    # unstable ones.
    artefact = [p for p in result["curve"] if p["stability_artefact"]]
    unstable = [p for p in result["curve"] if not p["stable"] and not p["stability_artefact"]]
    assert artefact and any(w["kind"] == "stability-artefact" for w in result["warnings"])
    drawn = {t["name"]: [x for x in t["x"] if not math.isnan(x)] for t in curve["traces"]}
    assert drawn["Jacobian artefact"] == [p["Omega"] for p in artefact]
    assert drawn["unstable"] == [p["Omega"] for p in unstable]
    colours = {t["name"]: t["color"] for t in curve["traces"]}
    assert len({colours["stable"], colours["unstable"], colours["Jacobian artefact"]}) == 3


def check_planetary_modes(page, result) -> None:
    energy = plot(page, "energy")
    assert len(energy["traces"][0]["y"]) == len(result["modes"])
    shape = plot(page, "mode-shape")
    assert len(shape["traces"]) == len(result["geometry"]["bodies"])
    assert canvas_not_blank(page, "mode-shape") > 3
    page.click("#result-view .play-pause")
    assert (
        page.get_attribute("#result-view .plot[data-plot-id='mode-shape']", "data-playing")
        == "false"
    )


def check_phasing(page, result) -> None:
    rows = page.locator("#result-view table[data-table=harmonics] tbody tr").count()
    assert rows == len(result["harmonics"])
    sun = plot(page, "net-sun")
    assert len(sun["traces"]) == 4 and len(sun["traces"][0]["x"]) == len(
        result["verification"]["harmonics"]
    )
    layout = plot(page, "planet-layout")
    assert len(next(t for t in layout["traces"] if t["name"] == "planet centres")["x"]) == 4


def check_phasing_search(page, result) -> None:
    matches = result["matches"]
    table = "#result-view table[data-table=matches] tbody tr"
    assert page.locator(table).count() == len(matches) > 1
    first = page.locator(table).first.locator("td").all_inner_texts()
    best = matches[0]
    assert first[:6] == [
        "1",
        str(best["sun_teeth"]),
        str(best["planet_teeth"]),
        str(best["ring_teeth"]),
        str(best["planet_count"]),
        best["planet_spacing"],
    ]
    assert first[9] == "radial force at p = 1"
    assert len(first[10]) == result["score_harmonics"]
    teeth = plot(page, "teeth")
    counts = sorted({m["planet_count"] for m in matches})
    assert [t["name"] for t in teeth["traces"]] == [f"N = {n}" for n in counts]
    for trace, count in zip(teeth["traces"], counts):
        chosen = [m for m in matches if m["planet_count"] == count]
        assert trace["x"] == [m["sun_teeth"] for m in chosen] and trace["y"] == [
            m["ring_teeth"] for m in chosen
        ]
    ratio = plot(page, "ratio-rank")
    assert ratio["traces"][0]["y"] == [m["gear_ratio"] for m in matches]
    assert ratio["traces"][1]["y"] == [6.0, 6.0]


CASES = [
    ("geometry-pair", "geometry--table2.1-modified-helical", {}, check_geometry),
    ("geometry-planetary", "geometry--table5.1-p4", {}, check_planetary_geometry),
    ("mesh", "mesh--table2.1-modified-helical", {"positions": "16"}, check_mesh),
    (
        "mesh-sweep",
        "mesh-sweep--table2.1-unmodified-helical-twist",
        {"positions": "8"},
        check_mesh_sweep,
    ),
    (
        "pair-modes",
        "pair-modes--table2.1-modified-helical",
        {"positions_per_mesh_cycle": "12"},
        check_pair_modes,
    ),
    (
        "pair-response",
        "pair-response--table2.1-unmodified-spur",
        {"points": "12", "points_per_band": "6"},
        check_pair_response,
    ),
    (
        "multiple-scales",
        "multiple-scales--fig4.4",
        {"numerical_Omega_step": "0.02", "points": "300"},
        check_multiple_scales,
    ),
    ("planetary-modes", "planetary-modes--table5.1-p4", {}, check_planetary_modes),
    ("phasing", "phasing--table5.1-p4", {}, check_phasing),
    ("phasing-search", "phasing-search--ratio6-no-radial-h1", {}, check_phasing_search),
]


@pytest.mark.parametrize(
    ("view", "example", "options", "check"), CASES, ids=[case[0] for case in CASES]
)
def test_view(dashboard, view, example, options, check) -> None:
    page = dashboard.page
    job_id, _ = run_view_with_plots(page, example, options, timeout_ms=180_000)
    check(page, result_of(dashboard.url, job_id))
    assert not [m for m in missing_panels(page) if "option" not in m], missing_panels(page)
    dashboard.screenshot(f"view-{view}")
