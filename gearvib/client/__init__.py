"""Python client of a gearvib service: blocking :class:`Client` and asyncio :class:`AsyncClient`.

    from gearvib.client import Client

    with Client("http://127.0.0.1:8000") as client:        # API key: $GEARVIB_API_KEY
        job = client.submit(spec)                          # a dict or a job-spec model
        client.wait(job.id, timeout_s=600, callback=lambda s: print(s.progress, s.message))
        result = client.result(job.id)                     # the analysis' pydantic result model

Importing this package loads httpx and pydantic, not the solver, FastAPI or Celery.
"""

from gearvib.client.async_client import AsyncClient
from gearvib.client.errors import (
    ApiError,
    Conflict,
    GearvibError,
    InvalidInput,
    JobFailed,
    JobTimeout,
    NotFound,
    PayloadTooLarge,
    ServerError,
    ServiceUnavailable,
    ServiceUnreachable,
    Unauthorized,
)
from gearvib.client.sync_client import Client
from gearvib.jobs.status import JobStatus

__all__ = [
    "ApiError",
    "AsyncClient",
    "Client",
    "Conflict",
    "GearvibError",
    "InvalidInput",
    "JobFailed",
    "JobStatus",
    "JobTimeout",
    "NotFound",
    "PayloadTooLarge",
    "ServerError",
    "ServiceUnavailable",
    "ServiceUnreachable",
    "Unauthorized",
]
