"""The job spec: one model for every analysis, canonical hashing."""

import pytest
from pydantic import ValidationError
from support import load_example

from gearvib.jobs.spec import JobSpec, parse_spec, spec_hash


def test_example_parses_and_fills_defaults() -> None:
    spec = parse_spec(load_example("geometry--table2.1-modified-helical"))
    assert spec.analysis == "geometry"
    assert spec.design.pinion.teeth == 27
    assert spec.design.pinion.bearings[0].kappa_tilt_Nm_per_rad == 0


def test_hash_ignores_key_order_and_spelled_out_defaults() -> None:
    document = load_example("geometry--table2.1-modified-helical")
    explicit = {**document, "design": {**document["design"], "relative_twist_deg": 0.0}}
    reordered = dict(reversed(list(document.items())))
    digest = spec_hash(parse_spec(document))
    assert spec_hash(parse_spec(explicit)) == digest == spec_hash(parse_spec(reordered))
    changed = {**document, "design": {**document["design"], "torque_Nm": 201.0}}
    assert spec_hash(parse_spec(changed)) != digest


@pytest.mark.parametrize(
    ("mutation", "location"),
    [
        ({"analysis": "no-such-analysis"}, ()),
        ({"design": None}, ()),
        ({"design_id": "abc"}, ()),
        ({"options": {"unknown": 1}}, ("options", "unknown")),
    ],
)
def test_bad_specs_name_the_field(mutation: dict, location: tuple) -> None:
    document = {**load_example("geometry--table2.1-modified-helical"), **mutation}
    with pytest.raises(ValidationError) as raised:
        JobSpec.model_validate(document)
    locations = [entry["loc"] for entry in raised.value.errors()]
    assert (
        any(tuple(loc[-len(location) :]) == location for loc in locations)
        if location
        else locations
    )
