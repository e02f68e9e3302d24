"""``gearvib review``: report on stdout, JUnit file, exit codes, reuse of the local job store."""

import json
import sqlite3
import subprocess
from pathlib import Path
from xml.etree import ElementTree as ET

from review.xsd_subset import SchemaSubset
from support import EXAMPLES, Service, gearvib, service_env

SCHEMA = SchemaSubset(Path(__file__).with_name("junit.xsd"))


def gearvib_review(
    data: Path, *args: str, stdin: str | None = None
) -> subprocess.CompletedProcess[str]:
    return gearvib("review", *args, stdin=stdin, env=service_env(data), timeout=300)


def sub_job_count(data: Path) -> int:
    with sqlite3.connect(data / "gearvib.sqlite3") as connection:
        return int(
            connection.execute("select count(*) from jobs where analysis != 'review'").fetchone()[0]
        )


def test_passing_review_writes_junit_and_reuses_the_local_store(tmp_path: Path) -> None:
    spec, junit = str(EXAMPLES / "review--table5.1-p4.json"), tmp_path / "review.xml"
    first = gearvib_review(tmp_path, spec, "--junit", str(junit))
    assert first.returncode == 0, first.stderr
    report = json.loads(first.stdout)
    assert report["verdict"] == "pass" and not any(e["reused"] for e in report["checks"])
    suite = ET.parse(junit).getroot()
    assert SCHEMA.errors(suite) == [] and suite.get("tests") == "3" and suite.get("failures") == "0"
    stored = sub_job_count(tmp_path)
    second = json.loads(gearvib_review(tmp_path, spec).stdout)
    # planetary-modes, phasing, geometry: stored once, read back by the second review
    assert stored == 3 and sub_job_count(tmp_path) == stored
    assert all(e["reused"] for e in second["checks"])
    assert [e["job_id"] for e in second["checks"]] == [e["job_id"] for e in report["checks"]]


def test_failing_check_or_regression_exits_1(tmp_path: Path) -> None:
    done = gearvib_review(tmp_path, str(EXAMPLES / "review--compare-misaligned-helical.json"))
    assert done.returncode == 1
    report = json.loads(done.stdout)
    assert report["verdict"] == "fail" and report["comparison"]["regressed"]
    assert "regression: transmission-error" in done.stderr and done.stderr.strip().endswith(
        "regressions"
    )


def test_invalid_review_exits_2_naming_the_field(tmp_path: Path) -> None:
    spec = json.loads((EXAMPLES / "review--table5.1-p4.json").read_text())
    spec["options"]["checks"][0]["speed_range_rpm"] = [5000, 3000]
    done = gearvib_review(tmp_path, "-", stdin=json.dumps(spec))
    assert done.returncode == 2 and "options.checks.0.resonance.speed_range_rpm" in done.stderr
    spec["analysis"] = "mesh"
    other = gearvib_review(tmp_path, "-", stdin=json.dumps(spec))
    assert other.returncode == 2 and "review job specs" in other.stderr


def test_review_through_a_service(service: Service, tmp_path: Path) -> None:
    junit = tmp_path / "remote.xml"
    done = gearvib_review(
        tmp_path,
        str(EXAMPLES / "review--table5.1-p4.json"),
        "--url",
        service.url,
        "--junit",
        str(junit),
    )
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["verdict"] == "pass" and "review job " in done.stderr
    assert SCHEMA.errors(ET.parse(junit).getroot()) == []
    assert not (tmp_path / "gearvib.sqlite3").exists()
