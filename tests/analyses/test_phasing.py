"""The ``phasing`` and ``phasing-search`` analyses end to end in-process."""

import pytest
from pydantic import ValidationError
from support import load_example

from gearvib.analyses.base import InputRuleError
from gearvib.jobs.inline import run_job_inline


def test_phasing_contract_table_5_1() -> None:
    """Z_s = 30, N = 4: k = mod(30p, 4) = 2, 0, 2, 0,
    …: counter-phase at odd p, in-phase at even."""
    result = run_job_inline(load_example("phasing--table5.1-p4"))
    harmonics = result["harmonics"]
    assert [h["harmonic"] for h in harmonics] == list(range(1, 11))
    assert [h["k"] for h in harmonics] == [2, 0] * 5
    assert [h["category"] for h in harmonics] == ["counter-phase", "in-phase"] * 5
    first, second = harmonics[0], harmonics[1]
    assert all(all(first["vanishing"][m].values()) for m in ("sun", "ring", "carrier"))
    assert second["vanishing"]["carrier"] == {
        "radial_force": True,
        "tilting_moment": True,
        "axial_thrust": False,
        "torque": False,
    }
    assert first["mode_types"] == ["planet"] and second["mode_types"] == ["rotational-axial"]
    assert first["planet_relation"] == "multiples" and second["planet_relation"] == "identical"
    assert [p["sun_planet_phase_cycles"] for p in result["planets"]] == pytest.approx(
        [0, 0.5, 0, 0.5]
    )
    assert result["assembly"]["assemblable"] and result["assembly"]["tooth_sum"] == 100
    verification = result["verification"]
    assert verification["agrees"] and verification["max_cancelled_relative"] < 1e-9
    assert verification["sun_planet_waveform"]["source"] == "contact-line model"
    sun_p2 = verification["harmonics"][1]["members"]["sun"]
    assert sun_p2["relative_torque"] > 1e-3 and sun_p2["relative_radial_force"] < 1e-9


def test_diametrically_opposed_example() -> None:
    result = run_job_inline(load_example("phasing--diametrically-opposed-p4"))
    assert (
        result["spacing_pattern"] == "diametrically-opposed" and result["assembly"]["assemblable"]
    )
    assert [h["category"] for h in result["harmonics"][:2]] == ["out-of-phase", "in-phase"]
    assert result["verification"]["agrees"]


def test_user_waveform_and_unassemblable_angles() -> None:
    document = load_example("phasing--table5.1-p4")
    document["design"] |= {"planet_spacing": "custom", "planet_angles_deg": [0, 91, 180, 270]}
    ramp = [[i / 32, 0.5, 0.2 * (i % 4)] for i in range(32)]
    document["options"] = {
        "harmonics": 6,
        "sun_planet_waveform": {"force_N": ramp, "moment_Nm": ramp},
    }
    result = run_job_inline(document)
    assert not result["assembly"]["assemblable"]
    assert result["assembly"]["planets"][1]["nearest_angle_deg"] == pytest.approx(90.0)
    assert result["warnings"] and result["spacing_pattern"] == "general"
    assert result["verification"]["sun_planet_waveform"]["source"] == "user"
    assert result["verification"]["agrees"]


def test_single_planet_is_rejected_with_its_field() -> None:
    document = load_example("phasing--table5.1-p4")
    document["design"] |= {"planet_count": 1}
    with pytest.raises(InputRuleError) as raised:
        run_job_inline(document)
    assert raised.value.loc == ("design", "planet_count")


def test_too_few_waveform_samples() -> None:
    document = load_example("phasing--table5.1-p4")
    document["options"] = {"harmonics": 200, "samples_per_mesh_cycle": 256}
    with pytest.raises(InputRuleError) as raised:
        run_job_inline(document)
    assert raised.value.loc == ("options", "samples_per_mesh_cycle")
    short = [[1.0, 0.0, 0.0]] * 8
    document["options"] = {
        "harmonics": 10,
        "ring_planet_waveform": {"force_N": short, "moment_Nm": short},
    }
    with pytest.raises(InputRuleError) as raised:
        run_job_inline(document)
    assert raised.value.loc == ("options", "ring_planet_waveform", "force_N")


@pytest.mark.parametrize(
    "design_change,options,message",
    [
        ({}, {"harmonics": 201}, "harmonics"),
        ({"sun_teeth": 4, "ring_teeth": 44}, {}, "sun_teeth"),
        ({"ring_teeth": 71}, {}, "ring_teeth"),
        ({"planet_count": 5, "planet_spacing": "diametrically-opposed"}, {}, "even planet_count"),
    ],
)
def test_schema_rejections(design_change: dict, options: dict, message: str) -> None:
    document = load_example("phasing--table5.1-p4")
    document["design"] |= design_change
    document["options"] = options
    with pytest.raises(ValidationError, match=message):
        run_job_inline(document)


def test_search_example_meets_its_target() -> None:
    result = run_job_inline(load_example("phasing-search--ratio4.5-no-torque-thrust-h1-3"))
    assert result["matches_found"] > 0 and result["chunks"] >= 9
    for match in result["matches"]:
        assert all(c != "in-phase" for c in match["categories"][:3])
        assert (match["sun_teeth"] + match["ring_teeth"]) % match["planet_count"] == 0 or (
            match["planet_spacing"] == "diametrically-opposed"
        )
        assert abs(1 + match["ring_teeth"] / match["sun_teeth"] - 4.5) <= 0.03 * 4.5
    scores = [m["suppression_score"] for m in result["matches"]]
    assert scores == sorted(scores, reverse=True)


def test_search_radial_target_and_chunking_invariance() -> None:
    document = load_example("phasing-search--ratio6-no-radial-h1")
    whole = run_job_inline(document)
    document["options"]["max_candidates_per_chunk"] = 1000
    split = run_job_inline(document)
    assert split["chunks"] > whole["chunks"]
    assert split["matches"] == whole["matches"] and split["matches_found"] == whole["matches_found"]
    for match in whole["matches"]:
        assert match["categories"][0] in ("in-phase", "counter-phase")


@pytest.mark.parametrize(
    "change,message",
    [
        ({"sun_teeth_min": 70}, "sun_teeth_min must not exceed"),
        ({"ring_teeth_min": None, "ring_teeth_max": None}, "ring_teeth_min/max or planet_teeth"),
        ({"planet_count_min": 1}, "planet_count_min"),
        ({"sun_teeth_max": 1000, "ring_teeth_max": 3000, "planet_count_max": 64}, "candidates"),
    ],
)
def test_search_space_rejections(change: dict, message: str) -> None:
    document = load_example("phasing-search--ratio6-no-radial-h1")
    document["design"] |= change
    with pytest.raises(ValidationError, match=message):
        run_job_inline(document)
