"""``gearvib rexs import`` and ``gearvib rexs export``: the JSON contract on stdout, REXS out, and
exit 2 with one line naming the element on a malformed file."""

import json
from pathlib import Path

import pytest
from rexs.rexs_files import fva_file
from support import EXAMPLES

from gearvib.cli import main
from gearvib.rexs.reader import read_rexs


def test_import_prints_designs_and_warnings(capsys: pytest.CaptureFixture[str]) -> None:
    main(["rexs", "import", str(fva_file(".rexs"))])
    document = json.loads(capsys.readouterr().out)
    assert set(document) == {"designs", "warnings"}
    (design,) = document["designs"]
    assert design["kind"] == "planetary" and "Planetenstufe [9]" in design["name"]
    assert all(isinstance(warning, str) for warning in document["warnings"])


@pytest.mark.parametrize("form", ["xml", "json"])
def test_export_writes_rexs_16_that_imports_back(
    form: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    target = tmp_path / f"pair.{'rexs' if form == 'xml' else 'rexsj'}"
    example = EXAMPLES / "geometry--table2.1-modified-helical.json"
    main(["rexs", "export", str(example), "--format", form, "--output", str(target)])
    model, _ = read_rexs(target.read_bytes())
    assert model.version == "1.6"
    main(["rexs", "import", str(target)])
    (design,) = json.loads(capsys.readouterr().out)["designs"]
    assert design["kind"] == "gear-pair"
    assert (design["pinion"]["teeth"], design["gear"]["teeth"]) == (27, 35)


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"<model version='1.6'><components>", "XML line 1"),
        (b"<model version='9.9'/>", "model version: REXS version '9.9' is not supported"),
        (b'{"model": []}', "JSON model: must be a JSON object"),
    ],
)
def test_malformed_file_is_exit_2_with_one_line(
    content: bytes, message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "bad.rexs"
    path.write_bytes(content)
    with pytest.raises(SystemExit) as exit_info:
        main(["rexs", "import", str(path)])
    assert exit_info.value.code == 2
    captured = capsys.readouterr()
    assert captured.out == "" and message in captured.err and captured.err.count("\n") == 1


def test_export_of_an_invalid_design_is_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "design.json"
    path.write_text(json.dumps({"kind": "planetary", "sun_teeth": 3}))
    with pytest.raises(SystemExit) as exit_info:
        main(["rexs", "export", str(path)])
    assert exit_info.value.code == 2 and "sun_teeth" in capsys.readouterr().err
