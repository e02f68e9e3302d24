"""``gearvib iso convert``: ISO designs, pair geometry and job specs; one-line errors, exit 2."""

import json
from pathlib import Path
from typing import Any

import pytest
from support import EXAMPLES

from gearvib.cli import main

ISO_SPEC = EXAMPLES / "iso21771" / "table2.1-modified-helical.json"


def _run(capsys: pytest.CaptureFixture[str], document: Any, tmp_path: Path) -> tuple[int, str, str]:
    path = tmp_path / "input.json"
    path.write_text(document if isinstance(document, str) else json.dumps(document))
    try:
        main(["iso", "convert", str(path)])
        code = 0
    except SystemExit as stop:
        code = int(stop.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


def test_the_shipped_example_is_the_conversion_of_its_iso_source(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    code, out, _ = _run(capsys, ISO_SPEC.read_text(), tmp_path)
    assert code == 0
    assert json.loads(out) == json.loads(
        (EXAMPLES / "geometry--iso21771-table2.1.json").read_text()
    )


def test_an_iso_design_prints_the_design_and_its_table(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    design = json.loads(ISO_SPEC.read_text())["design"]
    code, out, _ = _run(capsys, design, tmp_path)
    converted = json.loads(out)
    assert code == 0 and converted["design"]["kind"] == "gear-pair"
    assert [m["type"] for m in converted["design"]["gear"]["modifications"]] == [
        "tip-relief",
        "root-relief",
        "lead-crown",
    ]
    assert converted["geometry"]["contact_ratio_transverse"] == pytest.approx(1.424, abs=5e-4)


def test_an_internal_pair_prints_its_geometry(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    pair = {
        "normal_module_mm": 3.0,
        "pinion": {"teeth": 20, "face_width_mm": 20.0},
        "gear": {"teeth": 60, "internal": True, "profile_shift": -0.5, "face_width_mm": 20.0},
    }
    code, out, _ = _run(capsys, pair, tmp_path)
    assert code == 0
    assert set(json.loads(out)) == {"geometry"}
    assert json.loads(out)["geometry"]["internal"] is True


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"center_distance_mm": 80.0}, "design.center_distance_mm: centre distance 80.0000 mm"),
        ({"normal_module_mm": -1}, "design.normal_module_mm: Input should be greater than 0"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(
    capsys: pytest.CaptureFixture[str], tmp_path: Path, changes: dict[str, Any], message: str
) -> None:
    spec = json.loads(ISO_SPEC.read_text())
    spec["design"].update(changes)
    code, out, err = _run(capsys, spec, tmp_path)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and message in err
