"""The FastAPI application: API under /api/v1, dashboard at /."""

from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from importlib import resources

from fastapi import FastAPI
from fastapi.middleware.cors import CORSMiddleware
from fastapi.responses import FileResponse
from fastapi.staticfiles import StaticFiles
from starlette.routing import Match, Mount, get_route_path
from starlette.types import Scope

from app.auth import cors_origins, key_dependency, key_digests
from app.body_limit import BodySizeLimit
from app.errors import install_error_handlers
from app.metrics import install_metrics
from app.openapi import install_openapi
from app.routes import analyses, designs, health, iso, jobs, rexs
from gearvib import __version__
from gearvib.config import Settings, check_settings, get_settings
from gearvib.jobs.local_runner import LocalRunner
from gearvib.jobs.store import JobStore
from gearvib.jobs.submission import Runner
from gearvib.logs import configure_logging

FRONTEND_PACKAGE = "gearvib.frontend"
"""The dashboard's files: ``frontend/`` of the repository, a data package once installed."""
API_PREFIX = "/api/v1"


def _runner(settings: Settings, store: JobStore) -> Runner:
    if settings.distributed:
        from worker.runner import CeleryRunner

        return CeleryRunner(store)
    local = LocalRunner(store, settings.local_workers)
    local.resume()
    return local


def create_app(settings: Settings | None = None) -> FastAPI:
    """Build the service for ``settings`` (default: from the environment).

    Raises ValueError for a malformed ``GEARVIB_API_KEYS`` entry.
    """
    settings = settings or get_settings()
    check_settings(settings)
    configure_logging(settings)
    digests = key_digests(settings.api_keys)

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        app.state.store = JobStore(settings.job_store_url)
        app.state.runner = _runner(settings, app.state.store)
        yield
        shutdown = getattr(app.state.runner, "shutdown", None)
        if shutdown is not None:
            shutdown()

    app = FastAPI(
        title="gearvib",
        version=__version__,
        description="Three-dimensional nonlinear dynamics of gear pairs and planetary gears.",
        lifespan=lifespan,
    )
    install_error_handlers(app)
    protected = [key_dependency(digests)] if digests else []
    for router in (designs.router, iso.router, rexs.router, jobs.router):
        app.include_router(router, prefix=API_PREFIX, dependencies=protected)
    for router in (analyses.router, health.router):
        app.include_router(router, prefix=API_PREFIX)
    app.include_router(health.router)
    install_metrics(app, protected)
    _mount_frontend(app)
    install_openapi(app)
    app.add_middleware(BodySizeLimit, max_bytes=settings.max_body_bytes)
    origins = cors_origins(settings.cors_origins)
    if origins:
        app.add_middleware(
            CORSMiddleware,
            allow_origins=origins,
            allow_methods=["GET", "POST", "PUT", "DELETE"],
            allow_headers=["Authorization", "X-API-Key", "Content-Type"],
            expose_headers=["Location", "WWW-Authenticate"],
        )
    return app


class DashboardMount(Mount):
    """The dashboard's files: GET and HEAD outside the API only, so that a wrong method or an
    unknown path under the API is answered by the API's router (405 with Allow, 404)."""

    def matches(self, scope: Scope) -> tuple[Match, Scope]:
        if scope["type"] == "http" and (
            scope["method"] not in ("GET", "HEAD")
            or get_route_path(scope).startswith(API_PREFIX + "/")
        ):
            return Match.NONE, {}
        return super().matches(scope)


def _mount_frontend(app: FastAPI) -> None:
    import plotly

    plotly_js = str(resources.files(plotly) / "package_data" / "plotly.min.js")

    @app.get("/vendor/plotly.min.js", include_in_schema=False)
    def plotly_bundle() -> FileResponse:
        return FileResponse(plotly_js, media_type="text/javascript")

    app.router.routes.append(
        DashboardMount(
            "/",
            app=StaticFiles(directory=str(resources.files(FRONTEND_PACKAGE)), html=True),
            name="frontend",
        )
    )
