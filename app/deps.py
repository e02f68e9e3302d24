"""Dependencies injected into the routes."""

from typing import Annotated

from fastapi import Depends, Request

from gearvib.jobs.store import JobStore
from gearvib.jobs.submission import Runner


def _store(request: Request) -> JobStore:
    return request.app.state.store  # type: ignore[no-any-return]


def _runner(request: Request) -> Runner:
    return request.app.state.runner  # type: ignore[no-any-return]


StoreDep = Annotated[JobStore, Depends(_store)]
RunnerDep = Annotated[Runner, Depends(_runner)]
