"""The seam between what a client call does and how it is carried (sans-I/O).

Every call of the API is written once, in :mod:`gearvib.client.operations`, as a generator of
*steps*: it yields a :class:`Request` and is sent back the checked ``httpx.Response``; it yields a
:class:`Sleep` or a :class:`Notify` and is sent back ``None``; its return value is the call's
result. A driver carries the steps: :class:`~gearvib.client.sync_client.Client` with blocking
httpx and ``time.sleep``, :class:`~gearvib.client.async_client.AsyncClient` with httpx's async
client and ``asyncio.sleep``.
"""

import os
from collections.abc import Callable, Generator, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

import httpx

from gearvib import __version__
from gearvib.client.errors import ServiceUnreachable, raise_for_status
from gearvib.jobs.status import JobStatus

T = TypeVar("T")
API_PREFIX = "/api/v1"


@dataclass(frozen=True)
class Request:
    """One HTTP request, ``path`` relative to the service's base URL."""

    method: str
    path: str
    json: Any = None
    params: Mapping[str, str | int] | None = None


@dataclass(frozen=True)
class Sleep:
    """Wait ``seconds`` before the next step."""

    seconds: float


@dataclass(frozen=True)
class Notify:
    """Call ``callback(job)`` (awaited on the async client when it returns an awaitable)."""

    callback: Callable[[JobStatus], Any]
    job: JobStatus


Step = Request | Sleep | Notify
Operation = Generator[Step, Any, T]


@dataclass(frozen=True)
class Finished(Generic[T]):
    """An operation's return value."""

    value: T


def advance(operation: Operation[T], reply: Any) -> Step | Finished[T]:
    """Send ``reply`` into ``operation``: its next step, or :class:`Finished` with its value."""
    try:
        return operation.send(reply)
    except StopIteration as done:
        return Finished(done.value)


def send(request: Request) -> Generator[Step, Any, httpx.Response]:
    """Yield ``request``; the response the driver sends back (raised as its typed error)."""
    response: httpx.Response = yield request
    return raise_for_status(response)


def http_options(base_url: str, api_key: str | None, timeout_s: float) -> dict[str, Any]:
    """Keyword arguments of ``httpx.Client`` / ``httpx.AsyncClient`` for a gearvib service;
    ``api_key`` ``None`` reads ``$GEARVIB_API_KEY``."""
    if api_key is None:
        api_key = os.environ.get("GEARVIB_API_KEY")
    headers = {"User-Agent": f"gearvib-client/{__version__}", "Accept": "application/json"}
    if api_key:
        headers["Authorization"] = f"Bearer {api_key}"
    return {"base_url": base_url.rstrip("/"), "headers": headers, "timeout": timeout_s}


def request_arguments(request: Request) -> dict[str, Any]:
    """``httpx.Client.request`` arguments of ``request``."""
    return {
        "method": request.method,
        "url": API_PREFIX + request.path,
        "json": request.json,
        "params": request.params,
    }


@contextmanager
def reaching(base_url: httpx.URL) -> Iterator[None]:
    """Turn httpx's transport errors into :class:`ServiceUnreachable` naming the service."""
    try:
        yield
    except httpx.TransportError as error:
        raise ServiceUnreachable(f"cannot reach {base_url}: {error}") from error
