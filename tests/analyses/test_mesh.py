"""Analyses ``mesh`` and ``mesh-sweep`` end to end in-process: contract names, bad input."""

import json

import pytest
from support import load_example

from gearvib.analyses.base import InputRuleError
from gearvib.jobs.inline import run_job_inline

CONTRACT = (
    "ste_um",
    "k_m_N_per_m",
    "k_t_Nm_per_rad",
    "c_bar_mm",
    "pinion_twist_moment_Nm",
    "gear_twist_moment_Nm",
)


@pytest.mark.parametrize(
    "name", ["table2.1-modified-helical", "table2.1-unmodified-helical", "table2.1-unmodified-spur"]
)
def test_mesh_examples_carry_the_contract(name: str) -> None:
    result = run_job_inline(load_example(f"mesh--{name}"))
    cycle = result["mesh_cycle"]
    lengths = {
        len(cycle[key])
        for key in (
            *CONTRACT,
            "b_bar_mm",
            "k_pt_Nm_per_rad",
            "A_p_mm",
            "F_N",
            "converged",
            "residual",
        )
    }
    assert lengths == {64}
    assert result["torque_Nm"] == 200.0
    assert result["converged"] and result["max_residual"] < 1e-9
    assert result["k_c_N_per_mm_per_um"] == pytest.approx(256.0)
    pattern = result["contact_pattern"]
    assert len(pattern["mean_load_N_per_mm"]) == len(pattern["roll_angle_pinion_deg"])
    assert len(pattern["mean_load_N_per_mm"][0]) == len(pattern["face_position_mm"])
    assert pattern["contact_lines"] and all(
        len(line["face_position_mm"]) == 2 for line in pattern["contact_lines"]
    )
    frames = pattern["frames"]
    assert [frame["position"] for frame in frames] == cycle["position"]
    assert all(
        len(f["roll_angle_pinion_deg"]) == len(f["face_position_mm"]) == len(f["load_N_per_mm"]) > 0
        for f in frames
    )
    assert frames[0]["contact_lines"] == pattern["contact_lines"]
    # 64 positions × 40 segments: the slider frames keep the result small.
    assert len(json.dumps(result)) < 1_000_000


def test_mesh_sweep_examples_run_chunked() -> None:
    deflection = run_job_inline(load_example("mesh-sweep--table2.1-modified-helical-deflection"))
    values = [p["value"] for p in deflection["points"]]
    assert values == sorted(values) and len(values) == 8
    k_m = [p["mean_k_m_N_per_m"] for p in deflection["points"]]
    assert k_m == sorted(k_m)
    twist = run_job_inline(load_example("mesh-sweep--table2.1-unmodified-helical-twist"))
    assert all(p["converged"] for p in twist["points"])
    assert [p["mean_twist_deg"] for p in twist["points"]] == pytest.approx(
        [p["value"] for p in twist["points"]]
    )


def _reject(document: dict, loc: tuple) -> None:
    with pytest.raises(InputRuleError) as raised:
        run_job_inline(document)
    assert raised.value.loc == loc


def test_bad_input_is_rejected_naming_the_field() -> None:
    non_meshing = load_example("mesh--table2.1-unmodified-spur")
    non_meshing["design"]["gear"]["tip_diameter_mm"] = 130.0
    _reject(non_meshing, ("design", "gear", "tip_diameter_mm"))

    too_deep = load_example("mesh--table2.1-unmodified-helical")
    too_deep["design"]["pinion"]["modifications"] = [
        {"type": "tip-relief", "amount_um": 500.0, "start_roll_angle_deg": 25.0},
        {"type": "profile-crown", "amount_um": 500.0},
        {"type": "lead-crown", "amount_um": 500.0},
        {"type": "lead-end-relief", "amount_um": 500.0, "length_mm": 3.0},
    ]
    _reject(too_deep, ("design", "pinion", "modifications", 0, "amount_um"))

    bad_calibration = load_example("mesh--table2.1-unmodified-helical")
    bad_calibration["design"]["mesh_stiffness"] = {
        "method": "calibrated",
        "ste_um": [1, 2, 3, 4, 5, 6, 7, 8],
        "contact_length_mm": [20, 21, 22, 23, 24, 25, 26, 27],
    }
    _reject(bad_calibration, ("design", "mesh_stiffness", "ste_um"))

    bad_value = load_example("mesh-sweep--table2.1-modified-helical-deflection")
    bad_value["options"]["values"] = [1.0, -2.0]
    _reject(bad_value, ("options", "values", 1))

    with pytest.raises(ValueError, match="k_c_N_per_mm_per_um"):
        zero_stiffness = load_example("mesh--table2.1-unmodified-helical")
        zero_stiffness["design"]["mesh_stiffness"]["k_c_N_per_mm_per_um"] = 0.0
        run_job_inline(zero_stiffness)


def test_iso6336_default_stiffness_is_used_when_none_is_given() -> None:
    document = load_example("mesh--table2.1-unmodified-spur")
    del document["design"]["mesh_stiffness"]
    document["options"] = {"positions": 8}
    result = run_job_inline(document)
    assert result["stiffness_method"] == "iso6336"
    # ISO 6336-1's approximate single stiffness for solid standard gears, c′ = 14 N/(mm·µm), and
    # c_γα = c′ (0.75 ε_α + 0.25) = 18.45 N/(mm·µm) at ε_α = 1.424 (Table 2.1 geometry). The
    # estimate (Method B factors for this pair) gives 18.26 per mm of the 20 mm face: 1 % off;
    # 15 % allows for Method B's tooth-form factor q′ against the approximate c′.
    c_gamma = 14.0 * (0.75 * result_ratio(document) + 0.25)
    assert result["summary"]["mean_k_m_N_per_m"] / 1e6 / 20 == pytest.approx(c_gamma, rel=0.15)


def result_ratio(document: dict) -> float:
    """The transverse contact ratio of the document's design (geometry analysis)."""
    geometry = {"analysis": "geometry", "design": document["design"]}
    return float(run_job_inline(geometry)["contact_ratio_transverse"])
