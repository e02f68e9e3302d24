"""Every call of the gearvib API, written once as a generator of steps (see
:mod:`gearvib.client.steps`); :class:`~gearvib.client.Client` and
:class:`~gearvib.client.AsyncClient` carry them."""

import time
from collections.abc import Callable, Mapping
from typing import Any
from urllib.parse import quote

from pydantic import BaseModel, TypeAdapter

from gearvib.client.errors import JobFailed, JobTimeout
from gearvib.client.steps import Notify, Operation, Request, Sleep, send
from gearvib.jobs.status import TERMINAL, JobStatus

Document = Mapping[str, Any] | BaseModel
JobCallback = Callable[[JobStatus], Any]

FIRST_POLL_S = 0.1
MAX_POLL_S = 2.0
POLL_GROWTH = 1.5
_JOB_LIST = TypeAdapter(list[JobStatus])


def as_json(document: Document) -> Any:
    """A dict or a pydantic model (a job spec, design or options model) as JSON-able data."""
    if isinstance(document, BaseModel):
        return document.model_dump(mode="json")
    return dict(document)


def _segment(ident: str) -> str:
    return quote(ident, safe="")


def _status(request: Request) -> Operation[JobStatus]:
    response = yield from send(request)
    return JobStatus.model_validate(response.json())


def _json(request: Request) -> Operation[Any]:
    response = yield from send(request)
    return response.json()


def health() -> Operation[dict[str, Any]]:
    """The service's health document (``status`` ``ok`` or ``degraded``); never raises for 503."""
    response = yield Request("GET", "/health")
    body: dict[str, Any] = response.json()
    return body


def analyses() -> Operation[list[dict[str, Any]]]:
    """Every registered analysis with the JSON Schemas of its design, options and result."""
    return (yield from _json(Request("GET", "/analyses")))


def examples() -> Operation[list[dict[str, Any]]]:
    """The shipped example job specs: ``{"name", "analysis", "case", "spec"}`` each."""
    return (yield from _json(Request("GET", "/examples")))


def submit(spec: Document, *, force: bool | None = None) -> Operation[JobStatus]:
    """Submit a job spec (a dict or a ``gearvib.jobs.spec`` model); its status.

    An identical earlier job is returned unless ``force`` (or the spec's own ``force``).
    Raises :class:`InvalidInput` (422) naming the field, :class:`ServiceUnavailable` (503).
    """
    document = as_json(spec)
    if force is not None:
        document["force"] = force
    return (yield from _status(Request("POST", "/jobs", json=document)))


def submit_design(
    analysis: str,
    design: Document | str,
    options: Document | None = None,
    *,
    force: bool = False,
) -> Operation[JobStatus]:
    """Run ``analysis`` on ``design`` (a design dict or model, or the id of a stored design)."""
    spec: dict[str, Any] = {"analysis": analysis, "force": force}
    if isinstance(design, str):
        spec["design_id"] = design
    else:
        spec["design"] = as_json(design)
    if options is not None:
        spec["options"] = as_json(options)
    return (yield from _status(Request("POST", "/jobs", json=spec)))


def job(job_id: str) -> Operation[JobStatus]:
    """Status, progress 0..1, message and timestamps of a job."""
    return (yield from _status(Request("GET", f"/jobs/{_segment(job_id)}")))


def jobs(limit: int = 200) -> Operation[list[JobStatus]]:
    """The newest ``limit`` jobs, newest first."""
    response = yield from send(Request("GET", "/jobs", params={"limit": limit}))
    return _JOB_LIST.validate_python(response.json())


def job_spec(job_id: str) -> Operation[dict[str, Any]]:
    """The spec the job ran, its design resolved."""
    return (yield from _json(Request("GET", f"/jobs/{_segment(job_id)}/spec")))


def cancel(job_id: str) -> Operation[JobStatus]:
    """Cancel a job; running chunks stop at their next progress report."""
    return (yield from _status(Request("POST", f"/jobs/{_segment(job_id)}/cancel")))


def follow(
    job_id: str,
    callback: JobCallback | None = None,
    *,
    timeout_s: float | None = None,
    first_poll_s: float = FIRST_POLL_S,
    max_poll_s: float = MAX_POLL_S,
) -> Operation[JobStatus]:
    """Poll the job until it ends (succeeded, failed or cancelled); its final status.

    ``callback(status)`` is called with the first status and on every change. The poll
    interval starts at ``first_poll_s`` after each change and grows by 1.5× up to ``max_poll_s``
    while nothing changes. Raises :class:`JobTimeout` naming the job past ``timeout_s``.
    """
    deadline = None if timeout_s is None else time.monotonic() + timeout_s
    seen: JobStatus | None = None
    interval = first_poll_s
    while True:
        current = yield from job(job_id)
        if current != seen:
            seen, interval = current, first_poll_s
            if callback is not None:
                yield Notify(callback, current)
        else:
            interval = min(interval * POLL_GROWTH, max_poll_s)
        if current.status in TERMINAL:
            return current
        pause = interval
        if deadline is not None and timeout_s is not None:
            left = deadline - time.monotonic()
            if left <= 0:
                raise JobTimeout(job_id, timeout_s, current)
            pause = min(pause, left)
        yield Sleep(pause)


def wait(
    job_id: str, timeout_s: float = 3600.0, callback: JobCallback | None = None
) -> Operation[JobStatus]:
    """Follow the job until it succeeds; its final status.

    Raises :class:`JobFailed` (with the job's error) when it fails or is cancelled,
    :class:`JobTimeout` naming the job when it has not ended after ``timeout_s`` seconds.
    """
    final = yield from follow(job_id, callback, timeout_s=timeout_s)
    if final.status != "succeeded":
        raise JobFailed(final)
    return final


def result_json(job_id: str) -> Operation[dict[str, Any]]:
    """The result of a succeeded job as the service sends it (non-finite numbers as null).

    Raises :class:`Conflict` (409) until the job has succeeded.
    """
    return (yield from _json(Request("GET", f"/jobs/{_segment(job_id)}/result")))


def result(job_id: str, model: type[BaseModel] | None = None) -> Operation[BaseModel]:
    """The result of a succeeded job as a pydantic model: ``model``, or else the result model its
    analysis declares (from ``gearvib.analyses.REGISTRY``, imported on first use: it loads the
    solver; pass ``model`` to avoid that). Raises :class:`Conflict` (409) until it has
    succeeded.
    """
    if model is None:
        model = result_model((yield from job(job_id)).analysis)
    return model.model_validate((yield from result_json(job_id)))


def result_model(analysis: str) -> type[BaseModel]:
    """The result model the analysis ``analysis`` declares."""
    from gearvib.analyses import REGISTRY

    return REGISTRY[analysis].result_model


def junit(job_id: str) -> Operation[str]:
    """The JUnit XML of a succeeded review job (409 for other analyses and before success)."""
    response = yield from send(Request("GET", f"/jobs/{_segment(job_id)}/junit"))
    return response.text


def designs() -> Operation[list[dict[str, Any]]]:
    """Every stored design (``{"id", "name", "kind", "design", ...}``), newest first."""
    return (yield from _json(Request("GET", "/designs")))


def design(design_id: str) -> Operation[dict[str, Any]]:
    """One stored design."""
    return (yield from _json(Request("GET", f"/designs/{_segment(design_id)}")))


def create_design(design: Document) -> Operation[dict[str, Any]]:
    """Validate and store a design (a dict or a ``gearvib.schemas.designs`` model)."""
    return (yield from _json(Request("POST", "/designs", json=as_json(design))))


def replace_design(design_id: str, design: Document) -> Operation[dict[str, Any]]:
    """Replace a stored design with a validated one."""
    path = f"/designs/{_segment(design_id)}"
    return (yield from _json(Request("PUT", path, json=as_json(design))))


def delete_design(design_id: str) -> Operation[None]:
    """Delete a stored design (jobs that used it keep their copy)."""
    yield from send(Request("DELETE", f"/designs/{_segment(design_id)}"))
