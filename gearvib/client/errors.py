"""What the client raises, one class per answer a caller handles differently::

    GearvibError                    everything below
    ├── ServiceUnreachable          no answer at all (connection refused, network timeout)
    ├── ApiError                    a 4xx/5xx answer: .status, .detail [{loc, msg, type}]
    │   ├── InvalidInput            422: the spec, design or options broke a rule
    │   ├── Unauthorized            401: no API key, or one the service does not accept
    │   ├── NotFound                404: no such job or design
    │   ├── Conflict                409: e.g. the result of a job that has not succeeded
    │   ├── PayloadTooLarge         413: the body is over the service's size limit
    │   └── ServerError             5xx
    │       └── ServiceUnavailable  503: the runner cannot take jobs; .retry_after_s
    ├── JobFailed                   the job ended failed or cancelled: .job (its last status)
    └── JobTimeout                  wait() expired before the job ended: .job_id, .timeout_s

``detail`` is the service's error document (``app/errors.py``): a list of ``{"loc": [...],
"msg": str, "type": str}`` entries, ``loc`` naming the field (``["body", "design", "pinion",
"teeth"]``).
"""

from typing import Any

import httpx

from gearvib.jobs.status import JobStatus

ErrorEntry = dict[str, Any]


class GearvibError(Exception):
    """Base class of every error the client raises."""


class ServiceUnreachable(GearvibError):
    """The service did not answer (connection refused, DNS, network timeout)."""


class ApiError(GearvibError):
    """The service answered with a 4xx or 5xx status; ``detail`` is its error document."""

    def __init__(self, status: int, detail: list[ErrorEntry]) -> None:
        super().__init__(f"HTTP {status}: {describe(detail)}")
        self.status = status
        self.detail = detail


class InvalidInput(ApiError):
    """422: the input broke a schema or physical rule; ``detail`` names each field."""


class Unauthorized(ApiError):
    """401: an API key is needed, or the one sent is not accepted."""


class NotFound(ApiError):
    """404: no job or design with that id."""


class Conflict(ApiError):
    """409: the request does not fit the resource's state (e.g. a result read too early)."""


class PayloadTooLarge(ApiError):
    """413: the request body is over the service's limit (``GEARVIB_MAX_BODY_BYTES``)."""


class ServerError(ApiError):
    """5xx: the service failed to handle a valid request."""


class ServiceUnavailable(ServerError):
    """503: the service cannot take the job now; retry after ``retry_after_s`` seconds."""

    def __init__(self, status: int, detail: list[ErrorEntry], retry_after_s: float | None) -> None:
        super().__init__(status, detail)
        self.retry_after_s = retry_after_s


class JobFailed(GearvibError):
    """The job ended ``failed`` or ``cancelled``; ``job`` is its final status."""

    def __init__(self, job: JobStatus) -> None:
        super().__init__(f"job {job.id} {job.status}: {job.error or job.message}")
        self.job = job


class JobTimeout(GearvibError):
    """The job ``job_id`` had not ended after ``timeout_s`` seconds; ``job`` is its last status."""

    def __init__(self, job_id: str, timeout_s: float, job: JobStatus) -> None:
        super().__init__(f"job {job_id} still {job.status} after {timeout_s:g} s")
        self.job_id = job_id
        self.timeout_s = timeout_s
        self.job = job


STATUS_ERRORS: dict[int, type[ApiError]] = {
    401: Unauthorized,
    404: NotFound,
    409: Conflict,
    413: PayloadTooLarge,
    422: InvalidInput,
}


def describe(detail: list[ErrorEntry]) -> str:
    """All entries on one line: ``body.design.teeth: message (type); ...``."""
    return "; ".join(
        f"{'.'.join(str(part) for part in entry.get('loc', [])) or 'request'}: "
        f"{entry.get('msg', '')} ({entry.get('type', 'error')})"
        for entry in detail
    )


def error_detail(response: httpx.Response) -> list[ErrorEntry]:
    """The error document's ``detail`` list; a body of another shape becomes one entry."""
    try:
        body = response.json()
    except ValueError:
        body = None
    detail = body.get("detail") if isinstance(body, dict) else None
    if isinstance(detail, list) and all(isinstance(entry, dict) for entry in detail):
        return detail
    message = detail if isinstance(detail, str) else response.text[:200] or response.reason_phrase
    return [{"loc": [], "msg": message, "type": f"http_{response.status_code}"}]


def retry_after_s(response: httpx.Response) -> float | None:
    """The ``Retry-After`` header in seconds (``None`` when absent or an HTTP date)."""
    try:
        return float(response.headers["Retry-After"])
    except (KeyError, ValueError):
        return None


def raise_for_status(response: httpx.Response) -> httpx.Response:
    """``response`` when it is a success; the typed :class:`ApiError` of its status otherwise."""
    if response.is_success:
        return response
    status, detail = response.status_code, error_detail(response)
    if status == 503:
        raise ServiceUnavailable(status, detail, retry_after_s(response))
    if status >= 500:
        raise ServerError(status, detail)
    raise STATUS_ERRORS.get(status, ApiError)(status, detail)
