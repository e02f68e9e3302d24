"""gearvib export / import: SQLite -> PostgreSQL -> SQLite keeps every result byte for byte,
a second import adds nothing, a malformed file or a failure midway leaves the store unchanged."""

import json
from pathlib import Path
from typing import Any

import pytest
from sqlalchemy import Engine, event, func, select
from support import load_example

from gearvib.cli import main
from gearvib.jobs.backup import FORMAT_VERSION, import_backup
from gearvib.jobs.inline import run_job_inline
from gearvib.jobs.store import JobStore, chunks, designs, jobs


def filled_store(url: str) -> JobStore:
    """Two designs; a real geometry result, a synthetic one with awkward numbers, a failed,
    a cancelled and a still-running job."""
    store = JobStore(url)
    spec = load_example("geometry--table2.1-unmodified-spur")
    store.create_design(spec["design"])
    store.create_design(
        {"kind": "gear-pair", "name": "Zahnrad µ-test ✓", "x": [1e-300, 0.1, 2**60]}
    )
    store.record_job("geometry", spec, "a" * 64, run_job_inline(spec))
    awkward = {
        "tiny": 5e-324,
        "third": 1 / 3,
        "big": 1.7976931348623157e308,
        "nan": float("nan"),
        "text": 'naïve "quoted" \u2028',
        "nested": [[1, 2.5], {"k": None}],
        "int": 10**20,
    }
    store.record_job("mesh", {"analysis": "mesh"}, "b" * 64, awkward)
    failed = store.create_job(
        "pair-response", {"analysis": "pair-response"}, "c" * 64, [{"i": 0}, {"i": 1}]
    )
    store.start_chunk(failed.id, 0)
    store.report_progress(failed.id, 0, 0.5, "half way")
    store.fail_job(failed.id, "ValueError: boom")
    cancelled = store.create_job("phasing", {"analysis": "phasing"}, "d" * 64, [{}])
    store.cancel_job(cancelled.id)
    store.create_job("geometry", {"analysis": "geometry"}, "e" * 64, [{}])
    return store


def snapshot(store: JobStore) -> dict[str, Any]:
    """Everything an export carries, read straight from the tables (results as stored text)."""
    with store.engine.connect() as connection:
        design_rows = {r.id: (r.name, r.kind, r.body) for r in connection.execute(select(designs))}
        job_rows = {
            r.id: (
                r.analysis,
                r.spec,
                r.spec_hash,
                r.status,
                r.message,
                r.error,
                r.chunk_count,
                r.cancel_requested,
                r.result,
            )
            for r in connection.execute(select(jobs).where(jobs.c.status != "queued"))
        }
        chunk_rows = sorted(
            (r.job_id, r.idx, r.descriptor, r.status, r.progress, r.message, r.attempts)
            for r in connection.execute(select(chunks).where(chunks.c.job_id.in_(list(job_rows))))
        )
    return {"designs": design_rows, "jobs": job_rows, "chunks": chunk_rows}


def counts(store: JobStore) -> tuple[int, int, int]:
    with store.engine.connect() as connection:
        return tuple(
            connection.execute(select(func.count()).select_from(t)).scalar_one()  # type: ignore[return-value]
            for t in (designs, jobs, chunks)
        )


def test_round_trip_sqlite_postgres_sqlite(
    tmp_path: Path, postgres_url: str, capsys: pytest.CaptureFixture[str]
) -> None:
    first_url, last_url = (
        f"sqlite:///{tmp_path / name}" for name in ("first.sqlite3", "last.sqlite3")
    )
    first = filled_store(first_url)
    files = [tmp_path / f"backup{i}.json" for i in range(3)]
    main(["export", str(files[0]), "--database-url", first_url])
    assert capsys.readouterr().out.strip() == "exported 2 designs and 4 jobs"
    for source, target, url in ((files[0], files[1], postgres_url), (files[1], files[2], last_url)):
        main(["import", str(source), "--database-url", url])
        assert capsys.readouterr().out.strip() == (
            "added 2 designs and 4 jobs; skipped 0 designs and 0 jobs already in the store"
        )
        main(["export", str(target), "--database-url", url])
        assert capsys.readouterr().out.strip() == "exported 2 designs and 4 jobs"
    pg, last = JobStore(postgres_url), JobStore(last_url)
    assert snapshot(first) == snapshot(pg) == snapshot(last)
    geometry_id = first.find_succeeded_job("a" * 64)
    assert geometry_id is not None and first.job_result_text(geometry_id) == last.job_result_text(
        geometry_id
    )
    documents = [json.loads(f.read_text()) for f in files]
    for document in documents:
        document.pop("exported_at")
    assert documents[0] == documents[1] == documents[2]
    assert [j["status"] for j in documents[0]["jobs"]] == [
        "succeeded",
        "succeeded",
        "failed",
        "cancelled",
    ]
    before = [first.get_job(j["id"]) for j in documents[0]["jobs"]]
    after = [last.get_job(j["id"]) for j in documents[0]["jobs"]]
    assert [b.to_status() for b in before] == [a.to_status() for a in after], (
        "timestamps and progress kept"
    )

    main(["import", str(files[0]), "--database-url", postgres_url])
    assert (
        capsys.readouterr().out.strip()
        == "added 0 designs and 0 jobs; skipped 2 designs and 4 jobs already in the store"
    )
    assert snapshot(pg) == snapshot(first)
    pg.engine.dispose()


def test_export_filters(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    url = f"sqlite:///{tmp_path / 'jobs.sqlite3'}"
    filled_store(url)
    main(
        [
            "export",
            "-",
            "--only",
            "jobs",
            "--analysis",
            "mesh",
            "--analysis",
            "phasing",
            "--database-url",
            url,
        ]
    )
    document = json.loads(capsys.readouterr().out)
    assert document["format_version"] == FORMAT_VERSION and document["designs"] == []
    assert [j["analysis"] for j in document["jobs"]] == ["mesh", "phasing"]
    main(["export", "-", "--only", "designs", "--database-url", url])
    document = json.loads(capsys.readouterr().out)
    assert len(document["designs"]) == 2 and document["jobs"] == []


def corruptions(valid: dict[str, Any]) -> list[tuple[str, str, str]]:
    """(name, file text, what the one-line message must name)."""

    def changed(**edits: Any) -> str:
        return json.dumps({**valid, **edits})

    assert '"attempts": 1' in json.dumps(valid)
    good_design = valid["designs"][0]
    broken_job = {**valid["jobs"][0], "result": None}
    return [
        ("truncated", json.dumps(valid)[:-40], "malformed JSON"),
        ("not a backup", json.dumps({"designs": []}), "not a gearvib backup"),
        ("newer format", changed(format_version=FORMAT_VERSION + 1), "format_version 2"),
        (
            "succeeded without result",
            changed(jobs=[valid["jobs"][1], broken_job]),
            "jobs.1: Value error, result",
        ),
        ("repeated id", changed(designs=[good_design, good_design]), "appears more than once"),
        (
            "bad timestamp",
            changed(designs=[{**good_design, "id": "z" * 32, "created_at": "yesterday"}]),
            "designs.0.created_at",
        ),
        (
            "NaN",
            json.dumps(valid).replace('"attempts": 1', '"attempts": NaN', 1),
            "NaN is not allowed",
        ),
    ]


def test_malformed_files_are_refused_and_change_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    source_url, target_url = (
        f"sqlite:///{tmp_path / 'source.sqlite3'}",
        f"sqlite:///{tmp_path / 'target.sqlite3'}",
    )
    filled_store(source_url)
    backup = tmp_path / "backup.json"
    main(["export", str(backup), "--database-url", source_url])
    valid = json.loads(backup.read_text())
    target = JobStore(target_url)
    target.create_design({"kind": "gear-pair", "name": "already here"})
    before = snapshot(target), counts(target)
    capsys.readouterr()
    for name, text, named in corruptions(valid):
        bad = tmp_path / f"{name}.json"
        bad.write_text(text)
        with pytest.raises(SystemExit) as exit_info:
            main(["import", str(bad), "--database-url", target_url])
            pytest.fail(f"{name} was imported")
        err = capsys.readouterr().err
        assert exit_info.value.code == 2, name
        assert err.count("\n") == 1 and err.startswith(f"gearvib: {bad}: ") and named in err, (
            name,
            err,
        )
        assert (snapshot(target), counts(target)) == before, name


def test_failure_midway_rolls_the_whole_import_back(tmp_path: Path) -> None:
    source = filled_store(f"sqlite:///{tmp_path / 'source.sqlite3'}")
    from gearvib.jobs.backup import export_backup

    document = export_backup(source)
    target = JobStore(f"sqlite:///{tmp_path / 'target.sqlite3'}")

    def crash_on_chunks(_conn: Any, _cursor: Any, statement: str, *_args: Any) -> None:
        if statement.startswith("INSERT INTO chunks"):
            raise RuntimeError("disk gone")

    event.listen(Engine, "before_cursor_execute", crash_on_chunks)
    try:
        with pytest.raises(RuntimeError, match="disk gone"):
            import_backup(target, document)
    finally:
        event.remove(Engine, "before_cursor_execute", crash_on_chunks)
    assert counts(target) == (0, 0, 0), (
        "designs and jobs inserted before the failure are rolled back"
    )
    assert import_backup(target, document).jobs_added == 4
