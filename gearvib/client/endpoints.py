"""The client's public calls, listed once for the blocking and the async client.

Each attribute of :class:`Endpoints` is an :class:`Endpoint` wrapping one operation of
:mod:`gearvib.client.operations`. Read on a :class:`SyncDriver` it is a method returning the
operation's value; read on an :class:`AsyncDriver` it is a coroutine method. The drivers differ
only in how they carry a step (:mod:`gearvib.client.steps`).
"""

import functools
from abc import ABC, abstractmethod
from collections.abc import Callable, Coroutine
from typing import Any, Generic, ParamSpec, Self, TypeVar, overload

from gearvib.client import operations
from gearvib.client.steps import Operation

P = ParamSpec("P")
T = TypeVar("T")


class SyncDriver(ABC):
    """Runs an operation to its value, blocking."""

    @abstractmethod
    def run(self, operation: Operation[T]) -> T:
        """Carry every step of ``operation``; its return value."""


class AsyncDriver(ABC):
    """Runs an operation to its value in an event loop."""

    @abstractmethod
    async def run(self, operation: Operation[T]) -> T:
        """Carry every step of ``operation``; its return value."""


class Endpoint(Generic[P, T]):
    """One operation, bound as a method of whichever driver reads it."""

    def __init__(self, operation: Callable[P, Operation[T]]) -> None:
        self.operation = operation
        self.__doc__ = operation.__doc__

    @overload
    def __get__(self, driver: None, owner: type) -> Self: ...
    @overload
    def __get__(self, driver: SyncDriver, owner: type) -> Callable[P, T]: ...
    @overload
    def __get__(self, driver: AsyncDriver, owner: type) -> Callable[P, Coroutine[Any, Any, T]]: ...
    def __get__(self, driver: SyncDriver | AsyncDriver | None, owner: type) -> Any:
        if driver is None:
            return self
        operation = self.operation

        @functools.wraps(operation)
        def bound(*args: P.args, **kwargs: P.kwargs) -> Any:
            return driver.run(operation(*args, **kwargs))

        return bound


class Endpoints:
    """The gearvib API (``/api/v1``): jobs, results, designs, analyses and examples."""

    health = Endpoint(operations.health)
    analyses = Endpoint(operations.analyses)
    examples = Endpoint(operations.examples)
    submit = Endpoint(operations.submit)
    submit_design = Endpoint(operations.submit_design)
    job = Endpoint(operations.job)
    jobs = Endpoint(operations.jobs)
    job_spec = Endpoint(operations.job_spec)
    cancel = Endpoint(operations.cancel)
    follow = Endpoint(operations.follow)
    wait = Endpoint(operations.wait)
    result = Endpoint(operations.result)
    result_json = Endpoint(operations.result_json)
    junit = Endpoint(operations.junit)
    designs = Endpoint(operations.designs)
    design = Endpoint(operations.design)
    create_design = Endpoint(operations.create_design)
    replace_design = Endpoint(operations.replace_design)
    delete_design = Endpoint(operations.delete_design)
