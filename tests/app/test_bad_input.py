"""Physically invalid designs and oversized inputs: each refused with 422 naming the field (the
``loc`` of an entry of the shared error shape), nothing stored; a few through ``gearvib run``
(exit 2, one line naming the field); request bodies over the cap refused with 413."""

import copy
import json
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import httpx
import pytest
from internal_cases import ring_planet
from support import REPO, Service, load_example, service_env

from gearvib.schemas.common import MAX_LIST_ITEMS, MAX_SWEEP_POINTS, MAX_TABLE_AXIS
from gearvib.schemas.pair_dynamics_analysis import MAX_CONTINUATION_STEP, MAX_POINTS
from gearvib.schemas.phasing_analysis import MAX_HARMONICS
from gearvib.schemas.planetary_response_analysis import MAX_NONLINEAR_DETAILS

BAD = "__BAD__"
"""Placeholder replaced in the request text by a
token JSON libraries accept but the API must not."""

Spec = dict[str, Any]
Mutation = Callable[[Spec], Any]


def spec_from(
    example: str, mutate: Mutation, analysis: str | None = None, options: Spec | None = None
) -> Spec:
    spec = copy.deepcopy(load_example(example))
    if analysis is not None:
        spec["analysis"] = analysis
    if options is not None:
        spec["options"] = options
    mutate(spec)
    return spec


def setter(path: str, value: Any) -> Mutation:
    """Set the dotted ``path`` (list items by index) of a spec to ``value``."""

    def mutate(spec: Spec) -> None:
        *parents, last = path.split(".")
        node: Any = spec
        for part in parents:
            node = node[int(part)] if isinstance(node, list) else node[part]
        node[int(last) if isinstance(node, list) else last] = value

    return mutate


def both(*mutations: Mutation) -> Mutation:
    def mutate(spec: Spec) -> None:
        for mutation in mutations:
            mutation(spec)

    return mutate


PAIR = "geometry--table2.1-modified-helical"
PLANETARY = "planetary-modes--table5.1-p4"
NONLINEAR = "planetary-response--nonlinear-p4"
GEARS = "planetary-modes--geometry-p4"
SWEEP = "mesh-sweep--table2.1-modified-helical-deflection"
NONDIMENSIONAL = "multiple-scales--table4.2-fig4.7"
RESPONSE = "pair-response--table2.1-modified-helical"
SEARCH = "phasing-search--ratio6-no-radial-h1"
SUN_SWEEP = "sun.bearings.0.k_radial_N_per_m"


def ring_pair(**ring: Any) -> Spec:
    """A ring–planet (internal) gear-pair design with ``ring`` changes on its gear."""
    document = ring_planet(90).model_dump(mode="json")
    document["gear"].update(ring)
    return document


def force_table(**changes: Any) -> Mutation:
    """Replace the design by a valid 6 × 8 force table, then apply ``changes``."""
    deflection = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
    table = {
        "kind": "force-table",
        "deflection_um": deflection,
        "phase": [j / 8 for j in range(8)],
        "force_N": [[100.0 * x] * 8 for x in deflection],
        "applied_force_N": 250.0,
        "mass_kg": 1.0,
        "damping_N_s_per_m": 50.0,
    }
    return setter("design", {**table, **changes})


# (case id, job spec, the loc that must name the field, the raw token replacing BAD in the text)
CASES: list[tuple[str, Spec, list[str | int], str | None]] = [
    (
        "negative teeth",
        spec_from(PAIR, setter("design.pinion.teeth", -20)),
        ["body", "design", "pinion", "teeth"],
        None,
    ),
    (
        "zero teeth",
        spec_from(PAIR, setter("design.gear.teeth", 0)),
        ["body", "design", "gear", "teeth"],
        None,
    ),
    (
        "fractional teeth",
        spec_from(PAIR, setter("design.pinion.teeth", 27.5)),
        ["body", "design", "pinion", "teeth"],
        None,
    ),
    (
        "teeth as a string",
        spec_from(PAIR, setter("design.pinion.teeth", "27")),
        ["body", "design", "pinion", "teeth"],
        None,
    ),
    (
        "NaN torque",
        spec_from(PAIR, setter("design.torque_Nm", BAD)),
        ["body", "design", "torque_Nm"],
        "NaN",
    ),
    (
        "Infinity face width",
        spec_from(PAIR, setter("design.pinion.face_width_mm", BAD)),
        ["body", "design", "pinion", "face_width_mm"],
        "Infinity",
    ),
    (
        "-Infinity bearing position",
        spec_from(PAIR, setter("design.gear.bearings.1.position_mm", BAD)),
        ["body", "design", "gear", "bearings", 1, "position_mm"],
        "-Infinity",
    ),
    (
        "1e400 bearing stiffness",
        spec_from(PAIR, setter("design.pinion.bearings.0.k_radial_N_per_m", BAD)),
        ["body", "design", "pinion", "bearings", 0, "k_radial_N_per_m"],
        "1e400",
    ),
    (
        "absurd bearing stiffness",
        spec_from(PAIR, setter("design.pinion.bearings.0.k_axial_N_per_m", 1e20)),
        ["body", "design", "pinion", "bearings", 0, "k_axial_N_per_m"],
        None,
    ),
    (
        "negative bearing stiffness",
        spec_from(PAIR, setter("design.gear.bearings.0.k_axial_N_per_m", -1e8)),
        ["body", "design", "gear", "bearings", 0, "k_axial_N_per_m"],
        None,
    ),
    (
        "infinite mesh stiffness",
        spec_from(PLANETARY, setter("design.sun_planet_mesh.k_N_per_m", BAD)),
        ["body", "design", "sun_planet_mesh", "k_N_per_m"],
        "1e400",
    ),
    (
        "absurd mesh stiffness",
        spec_from(PLANETARY, setter("design.ring_planet_mesh.k_N_per_m", 1e30)),
        ["body", "design", "ring_planet_mesh", "k_N_per_m"],
        None,
    ),
    (
        "zero mass",
        spec_from(PAIR, setter("design.gear.mass_kg", 0)),
        ["body", "design", "gear", "mass_kg"],
        None,
    ),
    (
        "root above tip",
        spec_from(PAIR, setter("design.pinion.root_diameter_mm", 90.0)),
        ["body", "design", "pinion"],
        None,
    ),
    (
        "centre distance the module cannot reach",
        spec_from(PAIR, setter("design.center_distance_mm", 300.0)),
        ["body", "design", "center_distance_mm"],
        None,
    ),
    (
        "centre distance too small: interference",
        spec_from(PAIR, setter("design.center_distance_mm", 40.0)),
        ["body", "design", "gear", "tip_diameter_mm"],
        None,
    ),
    (
        "internal pair: ring tip reaching behind the planet's base tangency point",
        spec_from(PAIR, setter("design", ring_pair(tip_diameter_mm=171.0))),
        ["body", "design", "gear", "tip_diameter_mm"],
        None,
    ),
    (
        "internal pair: ring root inside its tip",
        spec_from(PAIR, setter("design", ring_pair(root_diameter_mm=170.0))),
        ["body", "design", "gear"],
        None,
    ),
    (
        "pressure angle out of range",
        spec_from(PAIR, setter("design.transverse_operating_pressure_angle_deg", 50.0)),
        ["body", "design", "transverse_operating_pressure_angle_deg"],
        None,
    ),
    (
        "two pressure angles",
        spec_from(PAIR, setter("design.transverse_pressure_angle_deg", 20.0)),
        ["body", "design"],
        None,
    ),
    (
        "three bearings on a shaft",
        spec_from(
            PAIR,
            lambda s: s["design"]["pinion"]["bearings"].append(
                s["design"]["pinion"]["bearings"][0]
            ),
        ),
        ["body", "design", "pinion", "bearings"],
        None,
    ),
    (
        "unknown field",
        spec_from(PAIR, setter("design.pinion.colour", "red")),
        ["body", "design", "pinion", "colour"],
        None,
    ),
    (
        "too many modifications",
        spec_from(
            PAIR,
            lambda s: s["design"]["pinion"].update(
                modifications=[{"type": "helix-slope", "amount_um": 1.0}] * (MAX_LIST_ITEMS + 1)
            ),
        ),
        ["body", "design", "pinion", "modifications"],
        None,
    ),
    (
        "name too long",
        spec_from(PAIR, setter("design.name", "x" * 201)),
        ["body", "design", "name"],
        None,
    ),
    (
        "unassemblable equal planets",
        spec_from(PLANETARY, setter("design.planet_count", 3)),
        ["body", "design", "planet_count"],
        None,
    ),
    (
        "unassemblable custom planet",
        spec_from(PLANETARY, setter("design.planet_spacing", [0, 90, 180, 271])),
        ["body", "design", "planet_angles_deg", 3],
        None,
    ),
    (
        "colliding planets",
        spec_from(PLANETARY, setter("design.planet_count", 10)),
        ["body", "design", "planet_count"],
        None,
    ),
    (
        "ring teeth do not close the set",
        spec_from(PLANETARY, setter("design.ring_teeth", 71)),
        ["body", "design"],
        None,
    ),
    (
        "gears: ring teeth do not close the set",
        spec_from(GEARS, setter("design.ring.teeth", 71)),
        ["body", "design", "ring", "teeth"],
        None,
    ),
    (
        "gears: a module differs between the meshes",
        spec_from(GEARS, setter("design.ring.normal_module_mm", 2.0)),
        ["body", "design", "ring", "normal_module_mm"],
        None,
    ),
    (
        "gears: planet tip cuts into the ring root",
        spec_from(GEARS, setter("design.ring.root_diameter_mm", 121.0)),
        ["body", "design", "planet", "tip_diameter_mm"],
        None,
    ),
    (
        "gears: sun and planet faces do not overlap",
        spec_from(GEARS, setter("design.planet.face_offset_mm", 25.0)),
        ["body", "design", "planet", "face_offset_mm"],
        None,
    ),
    (
        "custom angles for too few planets",
        spec_from(PLANETARY, setter("design.planet_spacing", [0, 90, 180])),
        ["body", "design"],
        None,
    ),
    (
        "override of a missing planet",
        spec_from(PLANETARY, setter("design.planet_overrides", [{"planet": 5, "mass_kg": 1.0}])),
        ["body", "design"],
        None,
    ),
    (
        "more planet angles than the cap",
        spec_from(
            PLANETARY,
            setter("design.planet_spacing", [i * 360 / 65 for i in range(MAX_LIST_ITEMS + 1)]),
        ),
        ["body", "design", "planet_angles_deg"],
        None,
    ),
    (
        "sweep over the point cap",
        spec_from(SWEEP, setter("options.values", [1.0] * (MAX_SWEEP_POINTS + 1))),
        ["body", "options", "values"],
        None,
    ),
    (
        "empty mesh sweep",
        spec_from(SWEEP, setter("options.values", [])),
        ["body", "options", "values"],
        None,
    ),
    (
        "empty planetary sweep",
        spec_from(PLANETARY, setter("options", {"sweep": {"parameter": SUN_SWEEP, "values": []}})),
        ["body", "options", "sweep", "values"],
        None,
    ),
    (
        "sweep of a missing parameter",
        spec_from(
            PLANETARY, setter("options", {"sweep": {"parameter": "sun.colour", "values": [1.0]}})
        ),
        ["body", "options", "sweep", "parameter"],
        None,
    ),
    (
        "sweep into an unassemblable set",
        spec_from(
            PLANETARY, setter("options", {"sweep": {"parameter": "planet_count", "values": [4, 3]}})
        ),
        ["body", "options", "sweep", "values", 1],
        None,
    ),
    (
        "pair-response points over the cap",
        spec_from(RESPONSE, setter("options.points", MAX_POINTS + 1)),
        ["body", "options", "points"],
        None,
    ),
    (
        "phasing harmonics over the cap",
        spec_from(
            SEARCH,
            setter(
                "options.target",
                [{"quantities": ["torque"], "harmonics": list(range(1, MAX_HARMONICS + 2))}],
            ),
        ),
        ["body", "options", "target", 0, "harmonics"],
        None,
    ),
    (
        "damping ratio above 1",
        spec_from(NONDIMENSIONAL, setter("design.mu", 1.5)),
        ["body", "design", "mu"],
        None,
    ),
    (
        "continuation point budget over its cap",
        spec_from(NONDIMENSIONAL, setter("options.continuation_max_points", 20001)),
        ["body", "options", "continuation_max_points"],
        None,
    ),
    (
        "continuation step over its cap",
        spec_from(NONDIMENSIONAL, setter("options.continuation_step_max", 0.5)),
        ["body", "options", "continuation_step_max"],
        None,
    ),
    (
        "force table over the axis cap",
        spec_from(
            NONDIMENSIONAL, force_table(deflection_um=[float(i) for i in range(MAX_TABLE_AXIS + 1)])
        ),
        ["body", "design", "deflection_um"],
        None,
    ),
    (
        "force table deflections not ascending",
        spec_from(NONDIMENSIONAL, force_table(deflection_um=[0.0, 1.0, 3.0, 2.0, 4.0, 5.0])),
        ["body", "design"],
        None,
    ),
    (
        "force table with an infinite force",
        spec_from(NONDIMENSIONAL, both(force_table(), setter("design.force_N.2.5", BAD))),
        ["body", "design", "force_N", 2, 5],
        "1e400",
    ),
    (
        "planetary design for a gear-pair analysis",
        spec_from(PLANETARY, lambda s: None, analysis="mesh", options={}),
        ["body", "design", "kind"],
        None,
    ),
    (
        "gear pair for a planetary analysis",
        spec_from(PAIR, lambda s: None, analysis="planetary-modes", options={}),
        ["body", "design", "kind"],
        None,
    ),
    (
        "nonlinear planetary sweep over the cap",
        spec_from(NONLINEAR, setter("options.nonlinear.mesh_frequency_points", 101)),
        ["body", "options", "nonlinear", "mesh_frequency_points"],
        None,
    ),
    (
        "nonlinear planetary sweep with damping 1",
        spec_from(NONLINEAR, setter("options.damping_ratio", 1.0)),
        ["body", "options", "damping_ratio"],
        None,
    ),
    (
        "nonlinear planetary sweep of a parameter-level set",
        spec_from(
            "planetary-response--table5.1-p4",
            setter(
                "options.nonlinear", {"mesh_frequency_start_Hz": 800, "mesh_frequency_stop_Hz": 900}
            ),
        ),
        ["body", "options", "nonlinear"],
        None,
    ),
    (
        "nonlinear planetary details over the cap",
        spec_from(
            NONLINEAR,
            setter(
                "options.nonlinear.detail_frequencies_Hz", [900.0] * (MAX_NONLINEAR_DETAILS + 1)
            ),
        ),
        ["body", "options", "nonlinear", "detail_frequencies_Hz"],
        None,
    ),
    (
        "nonlinear planetary detail at 0 Hz",
        spec_from(NONLINEAR, setter("options.nonlinear.detail_frequencies_Hz", [0.0])),
        ["body", "options", "nonlinear", "detail_frequencies_Hz", 0],
        None,
    ),
    (
        "nonlinear planetary detail outside the sweep",
        spec_from(NONLINEAR, setter("options.nonlinear.detail_frequencies_Hz", [5000.0])),
        ["body", "options", "nonlinear", "detail_frequencies_Hz"],
        None,
    ),
    (
        "nonlinear planetary input on the ring",
        spec_from(NONLINEAR, setter("options.nonlinear.input_member", "ring")),
        ["body", "options", "nonlinear", "input_member"],
        None,
    ),
    (
        "pair continuation step over its cap",
        spec_from(
            RESPONSE,
            both(
                setter("options.method", "continuation"),
                setter("options.continuation", {"step_max": MAX_CONTINUATION_STEP * 2}),
            ),
        ),
        ["body", "options", "continuation", "step_max"],
        None,
    ),
    (
        "pair continuation with speed terms",
        spec_from(
            RESPONSE,
            both(
                setter("options.method", "continuation"),
                setter("options.include_speed_terms", True),
            ),
        ),
        ["body", "options", "include_speed_terms"],
        None,
    ),
    ("unknown analysis", spec_from(PAIR, setter("analysis", "stress")), ["body"], None),
    ("design and design_id", spec_from(PAIR, setter("design_id", "abc")), ["body"], None),
    ("0 for false", spec_from(PAIR, setter("force", 0)), ["body", "force"], None),
    (
        "a tip diameter whose square overflows",
        spec_from(PAIR, setter("design.pinion.tip_diameter_mm", 1e300)),
        ["body", "design"],
        None,
    ),
]


def params(cases: list[tuple[Any, ...]]) -> list[Any]:
    """The cases as pytest params named by their first item."""
    return [pytest.param(*case[1:], id=case[0]) for case in cases]


def request_text(spec: Spec, token: str | None) -> str:
    text = json.dumps(spec)
    return text.replace(f'"{BAD}"', token) if token is not None else text


def stored(client: httpx.Client) -> tuple[int, int]:
    """Jobs and designs in the store."""
    return len(client.get("/api/v1/jobs", params={"limit": 1000}).json()), len(
        client.get("/api/v1/designs").json()
    )


def assert_names(response: httpx.Response, loc: list[str | int]) -> None:
    assert response.status_code == 422, response.text
    entries = response.json()["detail"]
    assert all(set(entry) == {"loc", "msg", "type"} for entry in entries), entries
    assert loc in [entry["loc"] for entry in entries], (loc, entries)


def test_the_table_is_large() -> None:
    assert len(CASES) >= 40


@pytest.mark.parametrize(("spec", "loc", "token"), params(CASES))
def test_refused_with_the_field_named_and_nothing_stored(
    client: httpx.Client, spec: Spec, loc: list[str | int], token: str | None
) -> None:
    before = stored(client)
    response = client.post(
        "/api/v1/jobs",
        content=request_text(spec, token),
        headers={"content-type": "application/json"},
    )
    assert_names(response, loc)
    assert stored(client) == before


def test_a_pinion_tip_that_cuts_the_gear_root_is_refused(client: httpx.Client) -> None:
    spec = spec_from(PAIR, setter("design.pinion.tip_diameter_mm", 95.0))
    assert_names(
        client.post("/api/v1/jobs", json=spec), ["body", "design", "pinion", "tip_diameter_mm"]
    )


DESIGN_CASES = [
    ("negative teeth", PAIR, setter("design.pinion.teeth", -20), ["body", "pinion", "teeth"], None),
    (
        "NaN inertia",
        PAIR,
        setter("design.gear.rotational_inertia_kg_m2", BAD),
        ["body", "gear", "rotational_inertia_kg_m2"],
        "NaN",
    ),
    (
        "1e400 mesh stiffness",
        PLANETARY,
        setter("design.sun_planet_mesh.kappa_Nm_per_rad", BAD),
        ["body", "sun_planet_mesh", "kappa_Nm_per_rad"],
        "1e400",
    ),
    (
        "stored ring teeth do not close the set",
        PLANETARY,
        setter("design.ring_teeth", 71),
        ["body"],
        None,
    ),
]


@pytest.mark.parametrize(("example", "mutate", "loc", "token"), params(DESIGN_CASES))
def test_stored_designs_are_validated_too(
    client: httpx.Client, example: str, mutate: Mutation, loc: list[str | int], token: str | None
) -> None:
    design = spec_from(example, mutate)["design"]
    before = stored(client)
    assert_names(
        client.post(
            "/api/v1/designs",
            content=request_text(design, token),
            headers={"content-type": "application/json"},
        ),
        loc,
    )
    assert stored(client) == before


CLI_CASES = [
    "negative teeth",
    "1e400 bearing stiffness",
    "unassemblable equal planets",
    "empty planetary sweep",
    "planetary design for a gear-pair analysis",
    "nonlinear planetary details over the cap",
]


@pytest.mark.parametrize("name", CLI_CASES)
def test_gearvib_run_exits_2_with_one_line_naming_the_field(tmp_path: Path, name: str) -> None:
    _, spec, loc, token = next(case for case in CASES if case[0] == name)
    path = tmp_path / "spec.json"
    path.write_text(request_text(spec, token))
    finished = subprocess.run(
        [sys.executable, "-m", "gearvib", "run", str(path)],
        capture_output=True,
        text=True,
        cwd=REPO,
        env=service_env(tmp_path),
        timeout=120,
        check=False,
    )
    assert finished.returncode == 2, finished.stderr
    assert finished.stdout == ""
    [line] = finished.stderr.splitlines()
    assert ".".join(str(part) for part in loc[1:]) in line, line


def test_a_body_over_the_cap_is_refused_with_413(tmp_path: Path) -> None:
    service = Service(
        service_env(tmp_path, GEARVIB_MAX_BODY_BYTES="100000"), tmp_path / "serve.log"
    ).start()
    try:
        with httpx.Client(base_url=service.url, timeout=30) as http:
            before = stored(http)
            spec = spec_from(SWEEP, setter("options.values", [1.0] * 30_000))
            declared = http.post("/api/v1/jobs", json=spec)
            streamed = http.post(
                "/api/v1/designs",
                content=(b" " * 10_000 for _ in range(20)),
                headers={"content-type": "application/json"},
            )
            for response in (declared, streamed):
                assert response.status_code == 413, response.text
                assert response.json() == {
                    "detail": [
                        {
                            "loc": ["body"],
                            "msg": "request body exceeds 100000 bytes",
                            "type": "too_large",
                        }
                    ]
                }
            assert stored(http) == before
            assert http.post("/api/v1/jobs", json=load_example(PAIR)).status_code in (200, 202)
    finally:
        service.stop()


def test_caps_are_published_in_the_openapi_document(client: httpx.Client) -> None:
    """Every array reachable from a request body or parameter has maxItems."""
    document = client.get("/openapi.json").json()
    schemas = document["components"]["schemas"]
    seen: set[str] = set()
    uncapped: list[str] = []

    def walk(node: Any, where: str) -> None:
        if isinstance(node, dict):
            if "$ref" in node:
                name = node["$ref"].rsplit("/", 1)[-1]
                if name not in seen:
                    seen.add(name)
                    walk(schemas[name], name)
                return
            if node.get("type") == "array" and "maxItems" not in node:
                uncapped.append(where)
            for key, value in node.items():
                walk(value, f"{where}.{key}")
        elif isinstance(node, list):
            for value in node:
                walk(value, where)

    for path, item in document["paths"].items():
        for method, operation in item.items():
            walk(
                [operation.get("requestBody", {}), operation.get("parameters", [])],
                f"{method} {path}",
            )
    assert {"GearPairDesign", "PlanetaryDesign", "ForceTableInput", "MeshSweepOptions"} <= seen
    assert not uncapped, uncapped
    assert schemas["MeshSweepOptions"]["properties"]["values"]["maxItems"] == MAX_SWEEP_POINTS
