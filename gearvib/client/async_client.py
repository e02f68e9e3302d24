"""The async client: every call of :class:`~gearvib.client.endpoints.Endpoints` over
``httpx.AsyncClient``, awaited."""

import asyncio
import inspect
from types import TracebackType
from typing import Any, Self, TypeVar

import httpx

from gearvib.client import steps
from gearvib.client.endpoints import AsyncDriver, Endpoints
from gearvib.client.sync_client import DEFAULT_URL

T = TypeVar("T")


class AsyncClient(Endpoints, AsyncDriver):
    """A gearvib service at ``base_url``, for asyncio code (``await client.submit(...)``).

    Takes the arguments of :class:`~gearvib.client.Client`; a progress callback may be a
    coroutine function. Use it as an async context manager, or await :meth:`aclose`.
    """

    def __init__(
        self,
        base_url: str = DEFAULT_URL,
        *,
        api_key: str | None = None,
        timeout_s: float = 30.0,
        transport: httpx.AsyncBaseTransport | None = None,
    ) -> None:
        self.http = httpx.AsyncClient(
            transport=transport, **steps.http_options(base_url, api_key, timeout_s)
        )

    async def run(self, operation: steps.Operation[T]) -> T:
        """Carry every step of ``operation`` with async I/O; its return value."""
        reply: Any = None
        while not isinstance(step := steps.advance(operation, reply), steps.Finished):
            reply = await self._carry(step)
        return step.value

    async def _carry(self, step: steps.Step) -> Any:
        if isinstance(step, steps.Request):
            with steps.reaching(self.http.base_url):
                return await self.http.request(**steps.request_arguments(step))
        if isinstance(step, steps.Sleep):
            await asyncio.sleep(step.seconds)
        elif isinstance(step, steps.Notify):
            outcome = step.callback(step.job)
            if inspect.isawaitable(outcome):
                await outcome
        return None

    async def aclose(self) -> None:
        """Close the connection pool."""
        await self.http.aclose()

    async def __aenter__(self) -> Self:
        return self

    async def __aexit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        trace: TracebackType | None,
    ) -> None:
        await self.aclose()
