"""Bad REXS content: missing required attributes, inconsistent units or geometry — a RexsError
naming the element and the rule (no design)."""

import re

import pytest
from rexs.rexs_files import fva_file

from gearvib.rexs.designs_from_rexs import import_designs
from gearvib.rexs.errors import RexsError


def _edited(component_ids: tuple[int, ...], old: str, new: str) -> bytes:
    """The FVA file with ``old`` replaced by ``new`` inside the components ``component_ids``."""
    text = fva_file(".rexs").read_text(encoding="utf-8")
    for component_id in component_ids:
        block = re.search(rf'<component id="{component_id}" .*?</component>', text, re.DOTALL)
        assert block is not None and old in block.group(0)
        edited = block.group(0).replace(old, new)
        text = text[: block.start()] + edited + text[block.end() :]
    return text.encode("utf-8")


@pytest.mark.parametrize(
    ("component_ids", "old", "new", "element", "rule"),
    [
        (
            (53,),
            '<attribute id="normal_module" unit="mm">4.0</attribute>',
            "",
            "component 53 (cylindrical_gear)",
            "required attribute normal_module is missing",
        ),
        (
            (211, 212, 213),
            '<attribute id="center_distance" unit="mm">78.0</attribute>',
            '<attribute id="center_distance" unit="mm">80.0</attribute>',
            "component 211 (cylindrical_stage)",
            "inconsistent with the profile shifts",
        ),
        (
            (212,),
            '<attribute id="center_distance" unit="mm">78.0</attribute>',
            '<attribute id="center_distance" unit="mm">78.01</attribute>',
            "component 9 (planetary_stage)",
            "the planetary design needs identical planets",
        ),
        (
            (211,),
            '<attribute id="center_distance" unit="mm">78.0</attribute>',
            '<attribute id="center_distance" unit="N">78.0</attribute>',
            "component 211 (cylindrical_stage) attribute center_distance",
            "does not fit the schema's unit 'mm'",
        ),
        (
            (58,),
            '<attribute id="normal_module" unit="mm">4.0</attribute>',
            '<attribute id="normal_module" unit="mm">5.0</attribute>',
            "component 220 (cylindrical_stage)",
            "differ in normal_module",
        ),
        (
            (53,),
            '<attribute id="number_of_teeth" unit="none">17</attribute>',
            '<attribute id="number_of_teeth" unit="none">seventeen</attribute>',
            "component 53 (cylindrical_gear) attribute number_of_teeth",
            "not of value type integer",
        ),
    ],
)
def test_bad_content_names_the_element_and_the_rule(
    component_ids: tuple[int, ...], old: str, new: str, element: str, rule: str
) -> None:
    with pytest.raises(RexsError) as caught:
        import_designs(_edited(component_ids, old, new))
    assert caught.value.element == element and rule in caught.value.rule


def test_a_file_without_stages_is_refused() -> None:
    document = b"""<model version="1.6"><relations/><components>
      <component id="1" name="shaft" type="shaft"/></components></model>"""
    with pytest.raises(RexsError, match="model: has no cylindrical or planetary stage"):
        import_designs(document)


def test_gear_data_outside_the_iso_input_rules_names_the_stage() -> None:
    document = _edited(
        (53,),
        '<attribute id="number_of_teeth" unit="none">17</attribute>',
        '<attribute id="number_of_teeth" unit="none">2</attribute>',
    )
    with pytest.raises(RexsError) as caught:
        import_designs(document)
    assert caught.value.element == "component 9 (planetary_stage)"
    assert "teeth" in caught.value.rule


def test_deeply_nested_json_is_refused() -> None:
    with pytest.raises(RexsError, match="JSON: nested too deeply"):
        import_designs(b'{"model": ' + b"[" * 100_000)


def test_a_shaft_section_with_one_diameter_end_still_estimates_the_carrier() -> None:
    document = _edited((268,), '<attribute id="inner_diameter_end" unit="mm">60.0</attribute>', "")
    (design,) = import_designs(document).designs
    assert design["carrier"]["mass_kg"] > 0
