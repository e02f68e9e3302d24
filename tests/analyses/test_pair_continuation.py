"""`pair-response` with `method: continuation`: caps and rules name the field, and a branch that
runs out of points is returned as traced with converged false and the reason."""

import pytest
from pydantic import ValidationError
from support import load_example

from gearvib.analyses.base import InputRuleError
from gearvib.analyses.pair_dynamics import check_response
from gearvib.jobs.inline import run_job_inline
from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.schemas.pair_dynamics_analysis import (
    MAX_CONTINUATION_POINTS,
    MAX_CONTINUATION_STEP,
    MAX_HARMONICS,
    PairResponseOptions,
)
from gearvib.schemas.pair_motion import MAX_SURVEY_CYCLES, MAX_SURVEYS

EXAMPLE = "pair-response--continuation-table2.1"


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("step_max", MAX_CONTINUATION_STEP * 1.01),
        ("max_points", MAX_CONTINUATION_POINTS + 1),
        ("start_harmonics", MAX_HARMONICS + 1),
    ],
)
def test_caps_name_the_field(field: str, value: float) -> None:
    options = load_example(EXAMPLE)["options"]
    options["continuation"][field] = value
    with pytest.raises(ValidationError) as error:
        PairResponseOptions.model_validate(options)
    assert ("continuation", field) in [e["loc"] for e in error.value.errors()]


@pytest.mark.parametrize(
    ("field", "value"), [("include_speed_terms", True), ("mesh_model", "surrogate")]
)
def test_options_the_continuation_does_not_model_are_refused(field: str, value: object) -> None:
    spec = load_example(EXAMPLE)
    options = PairResponseOptions.model_validate({**spec["options"], field: value})
    with pytest.raises(InputRuleError) as error:
        check_response(GearPairDesign.model_validate(spec["design"]), options)
    assert error.value.loc == ("options", field)


@pytest.mark.parametrize(
    ("field", "value"),
    [("mesh_frequencies_Hz", [6000.0] * (MAX_SURVEYS + 1)), ("cycles", MAX_SURVEY_CYCLES + 1)],
)
def test_motion_survey_caps_name_the_field(field: str, value: object) -> None:
    options = load_example(EXAMPLE)["options"]
    options["continuation"]["motion_survey"][field] = value
    with pytest.raises(ValidationError) as error:
        PairResponseOptions.model_validate(options)
    assert ("continuation", "motion_survey", field) in [e["loc"] for e in error.value.errors()]


@pytest.mark.parametrize(
    ("change", "loc"),
    [
        ({"continuation": {"motion_survey": {"mesh_frequencies_Hz": [6000.0, 7000.0]}}}, (1,)),
        ({"method": "time"}, ()),
    ],
)
def test_a_survey_outside_the_range_or_without_continuation_is_refused(
    change: dict, loc: tuple
) -> None:
    spec = load_example(EXAMPLE)
    options = PairResponseOptions.model_validate({**spec["options"], **change})
    with pytest.raises(InputRuleError) as error:
        check_response(GearPairDesign.model_validate(spec["design"]), options)
    surveyed = ("options", "continuation", "motion_survey", "mesh_frequencies_Hz")
    assert error.value.loc == (*surveyed, *loc)


def test_a_branch_out_of_points_is_returned_with_its_reason() -> None:
    spec = load_example(EXAMPLE)
    spec["options"]["continuation"]["max_points"] = 6
    spec["options"]["continuation"]["motion_survey"]["mesh_frequencies_Hz"] = []
    result = run_job_inline(spec)
    assert result["converged"] is False and result["reason"] == "point budget reached"
    (branch,) = result["branches"]
    assert len(branch["points"]) == 6 and branch["reason"] == "point budget reached"
    assert {"mesh_frequency_Hz", "rms_dte_um", "stable", "max_multiplier_abs"} <= set(
        branch["points"][0]
    )
