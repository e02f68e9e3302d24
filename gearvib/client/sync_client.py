"""The blocking client: every call of :class:`~gearvib.client.endpoints.Endpoints` over
``httpx.Client``."""

import time
from types import TracebackType
from typing import Any, Self, TypeVar

import httpx

from gearvib.client import steps
from gearvib.client.endpoints import Endpoints, SyncDriver

T = TypeVar("T")
DEFAULT_URL = "http://127.0.0.1:8000"


class Client(Endpoints, SyncDriver):
    """A gearvib service at ``base_url``.

    ``api_key`` (default ``$GEARVIB_API_KEY``) is sent as ``Authorization: Bearer``;
    ``timeout_s`` bounds each HTTP request (waiting for a job has its own ``timeout_s``).
    ``transport`` replaces httpx's network transport (e.g. ``httpx.MockTransport``). Use it as a
    context manager, or call :meth:`close`.
    """

    def __init__(
        self,
        base_url: str = DEFAULT_URL,
        *,
        api_key: str | None = None,
        timeout_s: float = 30.0,
        transport: httpx.BaseTransport | None = None,
    ) -> None:
        self.http = httpx.Client(
            transport=transport, **steps.http_options(base_url, api_key, timeout_s)
        )

    def run(self, operation: steps.Operation[T]) -> T:
        """Carry every step of ``operation`` with blocking I/O; its return value."""
        reply: Any = None
        while not isinstance(step := steps.advance(operation, reply), steps.Finished):
            reply = self._carry(step)
        return step.value

    def _carry(self, step: steps.Step) -> Any:
        if isinstance(step, steps.Request):
            with steps.reaching(self.http.base_url):
                return self.http.request(**steps.request_arguments(step))
        if isinstance(step, steps.Sleep):
            time.sleep(step.seconds)
        elif isinstance(step, steps.Notify):
            step.callback(step.job)
        return None

    def close(self) -> None:
        """Close the connection pool."""
        self.http.close()

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        trace: TracebackType | None,
    ) -> None:
        self.close()
