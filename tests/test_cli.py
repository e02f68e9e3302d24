"""The ``gearvib`` command: exit codes, one-line errors, result on stdout."""

import json
from pathlib import Path

import pytest
from example_regression import first_difference
from support import EXAMPLES, gearvib, load_example, service_env

from gearvib.jobs.inline import run_job_inline


@pytest.mark.parametrize("name", ["geometry--table5.1-p4", "planetary-response--table5.1-p5"])
def test_run_prints_the_inline_result(name: str) -> None:
    """``gearvib run`` plumbing on a one-chunk and a four-chunk example: stdout is the result of
    the same spec run in-process (each example's claim: tests/examples/test_examples.py)."""
    done = gearvib("run", str(EXAMPLES / f"{name}.json"), "--compact")
    assert done.returncode == 0, done.stderr
    expected = json.loads(json.dumps(run_job_inline(load_example(name))))
    assert first_difference(expected, json.loads(done.stdout), 1e-12) is None
    assert done.stdout.count("\n") == 1 and done.stderr == ""


def test_invalid_input_is_one_line_and_exit_2(tmp_path: Path) -> None:
    cases = [
        "{oops",
        '{"analysis": "geometry", "design": {"kind": "gear-pair"}}',
        '{"analysis": "nope", "design": {}}',
    ]
    for text in cases:
        done = gearvib("run", "-", stdin=text)
        assert done.returncode == 2, text
        assert (
            done.stdout == ""
            and done.stderr.count("\n") == 1
            and done.stderr.startswith("gearvib: ")
        )
    missing = gearvib("run", str(tmp_path / "absent.json"))
    assert missing.returncode == 2 and "cannot read" in missing.stderr


def test_geometry_rule_names_field() -> None:
    spec = json.loads((EXAMPLES / "geometry--table2.1-unmodified-spur.json").read_text())
    spec["design"]["gear"]["tip_diameter_mm"] = 130.0
    done = gearvib("run", "-", stdin=json.dumps(spec))
    assert done.returncode == 2 and "design.gear.tip_diameter_mm" in done.stderr


def test_analyses_lists_geometry() -> None:
    done = gearvib("analyses")
    assert done.returncode == 0 and any(
        line.startswith("geometry ") for line in done.stdout.splitlines()
    )


def test_worker_needs_a_broker(tmp_path: Path) -> None:
    done = gearvib("worker", env=service_env(tmp_path))
    assert done.returncode == 2 and "GEARVIB_BROKER_URL" in done.stderr


def test_submit_follows_a_job_to_its_result(service) -> None:
    done = gearvib(
        "submit", str(EXAMPLES / "geometry--table2.1-unmodified-spur.json"), "--url", service.url
    )
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["contact_ratio_overlap"] == 0
    bad = gearvib(
        "submit",
        "-",
        "--url",
        service.url,
        stdin='{"analysis": "geometry", "design": {"kind": "gear-pair"}}',
    )
    assert bad.returncode == 2 and "design.transverse_module_mm" in bad.stderr
