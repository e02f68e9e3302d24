"""Jobs: submit, list, status, result, cancel."""

import logging
from typing import Annotated, Any

from fastapi import APIRouter, HTTPException, Query, Response
from starlette.concurrency import run_in_threadpool

from app.deps import JobDep, RunnerDep, StoreDep
from app.errors import not_found
from gearvib.jobs.spec import JobSpec
from gearvib.jobs.status import JobStatus
from gearvib.jobs.submission import UnknownDesign, submit_job
from gearvib.logs import log_event

router = APIRouter(prefix="/jobs", tags=["jobs"])
log = logging.getLogger(__name__)


@router.post("", status_code=202, response_model=JobStatus)
def create_job(spec: JobSpec, store: StoreDep, runner: RunnerDep, response: Response) -> JobStatus:
    """Queue a job (202). An identical earlier job (same analysis, design, options and solver
    version) is returned instead with 200, unless ``"force": true``. A job submitted while the
    broker is down is queued all the same, its message saying so, and runs once the broker is
    back."""
    try:
        job, created = submit_job(store, runner, spec.spec)
    except UnknownDesign as missing:
        raise not_found("design", str(missing)) from missing
    if created:
        log_event(
            log, "job.submitted", job_id=job.id, analysis=job.analysis, chunks=job.chunk_count
        )
    response.status_code = 202 if created else 200
    response.headers["Location"] = f"/api/v1/jobs/{job.id}"
    return job.to_status()


@router.get("", response_model=list[JobStatus])
def list_jobs(
    store: StoreDep, limit: Annotated[int, Query(ge=1, le=1000)] = 200
) -> list[JobStatus]:
    """The newest jobs first."""
    return [job.to_status() for job in store.list_jobs(limit)]


@router.get("/{job_id}", response_model=JobStatus)
async def get_job(job_id: str, store: StoreDep) -> Response:
    """Status, progress 0..1, message and timestamps of one job."""
    # The most frequent request: one thread hop for its one statement, serialised once.
    status = await run_in_threadpool(store.job_status, job_id)
    if status is None:
        raise not_found("job", job_id)
    return Response(status.model_dump_json(), media_type="application/json")


@router.get("/{job_id}/spec")
def get_job_spec(job: JobDep) -> dict[str, Any]:
    """The job spec as run, with its design resolved."""
    return job.spec


@router.get(
    "/{job_id}/result",
    responses={200: {"description": "The result of the job's analysis (see the *Result schemas)."}},
)
def get_job_result(job: JobDep, store: StoreDep) -> Response:
    """The result of a succeeded job (non-finite numbers as null); 409 until it has succeeded."""
    text = store.job_result_text(job.id) if job.status == "succeeded" else None
    if text is None:
        raise HTTPException(409, detail=f"job {job.id} is {job.public_status}, it has no result")
    return Response(content=text, media_type="application/json")


@router.post("/{job_id}/cancel", response_model=JobStatus)
def cancel_job(job: JobDep, store: StoreDep) -> JobStatus:
    """Cancel a job; running chunks stop at their next progress report."""
    cancelled = store.cancel_job(job.id)
    assert cancelled is not None
    return cancelled.to_status()


@router.get(
    "/{job_id}/junit",
    responses={
        200: {
            "content": {"application/xml": {}},
            "description": "JUnit XML of a review job: a testcase per check.",
        },
        409: {"description": "The job has not succeeded, or is not a review."},
    },
)
def get_job_junit(job: JobDep, store: StoreDep) -> Response:
    """The JUnit XML of a succeeded ``review`` job (one testsuite, one testcase per check, a
    failure per failed check); 409 until it has succeeded and for jobs of other analyses."""
    from gearvib.review.junit import render_junit

    if job.analysis != "review":
        raise HTTPException(
            409,
            detail=f"job {job.id} is a {job.analysis} job; only review jobs have a JUnit report",
        )
    result = store.job_result(job.id) if job.status == "succeeded" else None
    if result is None:
        raise HTTPException(409, detail=f"job {job.id} is {job.public_status}, it has no result")
    return Response(content=render_junit(result, job.finished_at), media_type="application/xml")
