"""Design editor in the browser: grouped form and JSON view in sync, field-level validation
before and after submission, save / duplicate / delete against the real API."""

import json

import httpx
from support import wait_for

REJECTED = "status of 422"


def open_example(page, name: str) -> None:
    page.click(f"#examples-list button[data-example='{name}']")
    page.wait_for_selector("#design-form fieldset.group")


def json_view(page) -> dict:
    return json.loads(page.input_value("#design-json"))


def test_form_groups_and_json_view_stay_in_sync(dashboard) -> None:
    page = dashboard.page
    open_example(page, "geometry--table2.1-modified-helical")
    groups = page.eval_on_selector_all(
        "#design-form fieldset.group", "gs => gs.map(g => g.dataset.group)"
    )
    assert groups == ["gears", "modifications", "bearings", "loads", "stiffness"]
    assert (
        page.locator(
            "fieldset.group[data-group=modifications] [data-path='gear.modifications.0']"
        ).count()
        == 1
    )
    assert json_view(page)["gear"]["modifications"][0]["type"] == "tip-relief"

    page.fill(".field[data-path='pinion.teeth'] input", "29")
    assert json_view(page)["pinion"]["teeth"] == 29

    doc = json_view(page)
    doc["torque_Nm"] = 321.5
    page.fill("#design-json", json.dumps(doc, indent=2))
    assert page.input_value(".field[data-path='torque_Nm'] input") == "321.5"

    page.select_option(
        "fieldset.group[data-group=modifications] select[aria-label='new "
        "pinion modifications type']",
        "helix-slope",
    )
    page.click(
        "fieldset.group[data-group=modifications] "
        "[data-path='pinion.modifications'] > .controls button"
    )
    assert json_view(page)["pinion"]["modifications"] == [{"type": "helix-slope"}]
    page.fill(".field[data-path='pinion.modifications.0.amount_um'] input", "4")
    assert json_view(page)["pinion"]["modifications"] == [{"type": "helix-slope", "amount_um": 4}]
    dashboard.screenshot("design-editor")


def test_invalid_edits_are_shown_at_the_field_before_and_after_saving(dashboard) -> None:
    dashboard.allowed.append(REJECTED)
    page = dashboard.page
    open_example(page, "geometry--table2.1-modified-helical")
    teeth = page.locator(".field[data-path='pinion.teeth']")
    teeth.locator("input").fill("2")
    assert "≥ 6" in teeth.locator(".field-error").inner_text()
    assert "invalid" in teeth.get_attribute("class")

    page.fill(".field[data-path='torque_Nm'] input", "-5")
    page.click("#design-save")
    page.wait_for_selector("#design-errors:not([hidden])")
    assert "greater than or equal to 6" in teeth.locator(".field-error").inner_text()
    assert (
        "greater than 0" in page.locator(".field[data-path='torque_Nm'] .field-error").inner_text()
    )
    assert "pinion.teeth" in page.inner_text("#design-errors")
    assert httpx.get(f"{dashboard.url}/api/v1/designs").json() == [] or all(
        d["design"]["pinion"]["teeth"] != 2
        for d in httpx.get(f"{dashboard.url}/api/v1/designs").json()
        if d["kind"] == "gear-pair"
    )
    dashboard.screenshot("design-editor-errors")


def test_save_duplicate_delete(dashboard) -> None:
    page = dashboard.page
    api = f"{dashboard.url}/api/v1/designs"
    before = {d["id"] for d in httpx.get(api).json()}
    open_example(page, "geometry--table2.1-unmodified-spur")
    page.fill("#design-name", "editor test pair")
    page.click("#design-save")
    page.wait_for_selector("#designs-list button:text-is('editor test pair')")
    created = [d for d in httpx.get(api).json() if d["id"] not in before]
    assert [d["name"] for d in created] == ["editor test pair"]
    saved_id = created[0]["id"]

    page.fill(".field[data-path='gear.teeth'] input", "37")
    page.click("#design-save")
    page.wait_for_function(
        f"() => document.querySelector('#design-origin').textContent.includes('{saved_id[:8]}')"
    )
    wait_for(lambda: httpx.get(f"{api}/{saved_id}").json()["design"]["gear"]["teeth"] == 37, 15)

    page.click("#design-duplicate")
    page.wait_for_selector("#designs-list button:text-is('editor test pair (copy)')")
    copy = next(d for d in httpx.get(api).json() if d["name"] == "editor test pair (copy)")
    assert copy["design"]["gear"]["teeth"] == 37

    page.click("#design-delete")
    page.wait_for_selector(
        "#designs-list button:text-is('editor test pair (copy)')", state="detached"
    )
    assert httpx.get(f"{api}/{copy['id']}").status_code == 404
    assert httpx.get(f"{api}/{saved_id}").status_code == 200

    page.click(f"#designs-list button[data-design-id='{saved_id}']")
    page.wait_for_function(
        "() => document.querySelector('#design-name').value === 'editor test pair'"
    )
    assert json_view(page)["gear"]["teeth"] == 37
