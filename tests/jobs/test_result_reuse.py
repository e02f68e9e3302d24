"""The store-backed result source: reuse by idempotency hash, record what it computes."""

from pathlib import Path

import pytest
from support import load_example

from gearvib.analyses.result_source import current_result_source, use_result_source
from gearvib.jobs.inline import InlineResultSource
from gearvib.jobs.result_reuse import StoreResultSource
from gearvib.jobs.store import JobStore


def test_second_request_reuses_the_stored_job(tmp_path: Path) -> None:
    store = JobStore(f"sqlite:///{tmp_path / 'jobs.sqlite3'}")
    source = StoreResultSource(store)
    spec = load_example("geometry--table2.1-modified-helical")
    first, second = source.result(spec), source.result(spec)
    assert (first.reused, second.reused) == (False, True)
    assert first.job_id == second.job_id
    job = store.get_job(first.job_id or "")
    assert job is not None and job.status == "succeeded" and job.progress == pytest.approx(1.0)
    assert second.result == first.result
    assert source.job_result(first.job_id or "").result == first.result


def test_changed_design_is_computed_again(tmp_path: Path) -> None:
    source = StoreResultSource(JobStore(f"sqlite:///{tmp_path / 'jobs.sqlite3'}"))
    spec = load_example("geometry--table2.1-modified-helical")
    first = source.result(spec)
    spec["design"]["torque_Nm"] = spec["design"]["torque_Nm"] * 2
    changed = source.result(spec)
    assert not changed.reused and changed.job_id != first.job_id


def test_unknown_job_and_default_source() -> None:
    with pytest.raises(LookupError, match="no job store"):
        current_result_source().job_result("nope")
    marker = InlineResultSource()
    with use_result_source(marker):
        assert current_result_source() is marker
    assert current_result_source() is not marker
