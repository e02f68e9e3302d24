"""examples/pipeline/review_gate.py against the service: a worsened design fails the gate with a
JUnit report, the unchanged one passes, bad checks exit 2 naming the field."""

import json
import subprocess
import sys
from pathlib import Path
from xml.etree import ElementTree as ET

from review.xsd_subset import SchemaSubset
from support import EXAMPLES, REPO, Service, load_example

GATE = REPO / "examples" / "pipeline" / "review_gate.py"
SCHEMA = SchemaSubset(Path(__file__).with_name("junit.xsd"))


def gate(
    service: Service, tmp_path: Path, design: dict, *args: str
) -> subprocess.CompletedProcess[str]:
    (tmp_path / "design.json").write_text(json.dumps(design))
    return subprocess.run(
        [
            sys.executable,
            str(GATE),
            str(tmp_path / "design.json"),
            "--url",
            service.url,
            "--junit",
            str(tmp_path / "review.xml"),
            *args,
        ],
        check=False,
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_gate_fails_on_a_regression_and_passes_an_unchanged_design(
    service: Service, tmp_path: Path
) -> None:
    spec = load_example("review--compare-misaligned-helical")
    baseline = tmp_path / "baseline.json"
    baseline.write_text(json.dumps(spec["options"]["baseline_design"]))
    checks = str(EXAMPLES / "review--table2.1-modified-helical.json")
    worse = gate(service, tmp_path, spec["design"], "--checks", checks, "--baseline", str(baseline))
    assert worse.returncode == 1, worse.stderr
    assert "REGRESSION  transmission-error now fails" in worse.stdout
    suite = ET.parse(tmp_path / "review.xml").getroot()
    assert SCHEMA.errors(suite) == [] and suite.get("failures") == "1"
    same = gate(
        service,
        tmp_path,
        spec["options"]["baseline_design"],
        "--checks",
        checks,
        "--baseline",
        str(baseline),
    )
    assert same.returncode == 0, same.stdout + same.stderr
    assert same.stdout.strip().endswith(
        "pass, 0 regressions; JUnit in " + str(tmp_path / "review.xml")
    )


def test_gate_exits_2_on_invalid_checks(service: Service, tmp_path: Path) -> None:
    checks = tmp_path / "checks.json"
    checks.write_text(json.dumps([{"check": "resonance", "speed_range_rpm": [4000, 1000]}]))
    done = gate(
        service, tmp_path, load_example("review--table5.1-p4")["design"], "--checks", str(checks)
    )
    assert done.returncode == 2 and "options.checks.0.resonance.speed_range_rpm" in done.stderr
