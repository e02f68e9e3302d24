"""One error shape for every failure: ``{"detail": [{"loc", "msg", "type"}]}``."""

import re
from collections.abc import Mapping

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from pydantic import BaseModel
from starlette.exceptions import HTTPException

from gearvib.jobs.input_errors import error_entry
from gearvib.jobs.submission import InputErrors

HTTP_ERROR_KINDS = {
    401: "unauthorized",
    404: "not_found",
    405: "method_not_allowed",
    409: "conflict",
    413: "too_large",
    503: "unavailable",
}
HTTP_ERROR_LOCS: dict[int, list[str | int]] = {401: ["header", "authorization"], 404: ["path"]}


class ErrorEntry(BaseModel):
    """One problem: where (``loc``, e.g. ``["body",
    "design", "pinion", "teeth"]``), what, which kind."""

    loc: list[str | int]
    msg: str
    type: str


class ErrorDocument(BaseModel):
    """The body of every 4xx and 5xx answer of the API."""

    detail: list[ErrorEntry]


def error_response(
    status: int, loc: list[str | int], msg: str, kind: str, headers: Mapping[str, str] | None = None
) -> JSONResponse:
    """A single-entry error document."""
    return JSONResponse(
        {"detail": [{"loc": loc, "msg": msg, "type": kind}]}, status_code=status, headers=headers
    )


def not_found(what: str, ident: str) -> HTTPException:
    """A 404 naming the missing resource."""
    return HTTPException(404, detail=f"{what} {ident!r} not found")


def install_error_handlers(app: FastAPI) -> None:
    """Route validation, rule and HTTP errors into the shared shape."""

    @app.exception_handler(RequestValidationError)
    async def _validation(request: Request, error: RequestValidationError) -> JSONResponse:
        entries = [error_entry(entry) for entry in error.errors()]
        return JSONResponse({"detail": entries}, status_code=422)

    @app.exception_handler(InputErrors)
    async def _rules(request: Request, error: InputErrors) -> JSONResponse:
        entries = [{**entry, "loc": ["body", *entry["loc"]]} for entry in error.errors]
        return JSONResponse({"detail": entries}, status_code=422)

    @app.exception_handler(HTTPException)
    async def _http(request: Request, error: HTTPException) -> JSONResponse:
        headers = dict(error.headers or {})
        if error.status_code == 405:
            headers["Allow"] = documented_methods(request) or headers.get("Allow", "")
        return error_response(
            error.status_code,
            HTTP_ERROR_LOCS.get(error.status_code, ["request"]),
            str(error.detail),
            HTTP_ERROR_KINDS.get(error.status_code, "http_error"),
            headers,
        )


def documented_methods(request: Request) -> str:
    """Every method the OpenAPI document lists at the request's path (Starlette names only the
    first route's). A concrete path is matched before a templated one (OpenAPI 3, Paths
    Object): ``/designs/import`` is not ``/designs/{design_id}``, so only the most concrete
    matching templates count."""
    path = request.url.path
    matches = [
        (template.count("{"), item)
        for template, item in request.app.openapi()["paths"].items()
        if re.fullmatch(_template_regex(template), path)
    ]
    concrete = min((templated for templated, _ in matches), default=0)
    methods = {
        method.upper() for templated, item in matches if templated == concrete for method in item
    }
    return ", ".join(sorted(methods))


def _template_regex(template: str) -> str:
    return "/".join(
        "[^/]+" if part.startswith("{") else re.escape(part) for part in template.split("/")
    )
