"""The OpenAPI document, with every analysis's result schema published in its components and
every answer the API can give documented (errors in the shared ``ErrorDocument`` shape)."""

from typing import Any, Literal

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi
from pydantic import BaseModel
from pydantic.json_schema import models_json_schema

from app.errors import ErrorDocument
from gearvib.analyses import REGISTRY

REF = "#/components/schemas/{model}"
ERROR_REF = {"$ref": REF.format(model="ErrorDocument")}
FASTAPI_ERROR_SCHEMAS = ("HTTPValidationError", "ValidationError")
ERROR_DESCRIPTIONS = {
    "400": "The body is not decodable (not UTF-8 JSON).",
    "401": "No API key, or a key that is not accepted (only when GEARVIB_API_KEYS is set).",
    "404": "No such resource (for a job: no stored design with its design_id).",
    "409": "The job has not succeeded: it has no result.",
    "413": "The request body is larger than GEARVIB_MAX_BODY_BYTES.",
    "422": "Invalid input; each entry names the field (loc) and the rule (msg).",
    "503": "The job store or the broker is unavailable.",
}


def install_openapi(app: FastAPI) -> None:
    """Replace ``app.openapi`` with a generator that adds the result schemas and error answers."""

    def openapi() -> dict[str, Any]:
        if app.openapi_schema:
            return app.openapi_schema
        document = get_openapi(
            title=app.title, version=app.version, description=app.description, routes=app.routes
        )
        mode: Literal["serialization"] = "serialization"
        models: list[tuple[type[BaseModel], Literal["serialization"]]] = [
            (analysis.result_model, mode) for analysis in REGISTRY.values()
        ]
        models.append((ErrorDocument, mode))
        refs, definitions = models_json_schema(models, ref_template=REF)
        schemas = document.setdefault("components", {}).setdefault("schemas", {})
        for name, schema in definitions.get("$defs", {}).items():
            schemas.setdefault(name, schema)
        for name in FASTAPI_ERROR_SCHEMAS:
            schemas.pop(name, None)
        result_path = document["paths"].get("/api/v1/jobs/{job_id}/result", {}).get("get")
        if result_path is not None:
            content = result_path["responses"]["200"].setdefault("content", {})
            content["application/json"] = {
                "schema": {
                    "oneOf": [ref for model, ref in refs.items() if model[0] is not ErrorDocument]
                }
            }
        for path, item in document["paths"].items():
            for method, operation in item.items():
                _document_answers(path, method, operation)
        app.openapi_schema = document
        return document

    app.openapi = openapi  # type: ignore[method-assign]


def _error(code: str) -> dict[str, Any]:
    return {
        "description": ERROR_DESCRIPTIONS[code],
        "content": {"application/json": {"schema": ERROR_REF}},
    }


def _document_answers(path: str, method: str, operation: dict[str, Any]) -> None:
    """Add the answers the routes give without declaring them."""
    responses: dict[str, Any] = operation["responses"]
    codes = set()
    if "{" in path:
        codes.add("404")
    if "requestBody" in operation:
        codes |= {"400", "413"}
    if operation.get("security"):
        codes.add("401")
    if path.endswith("/result"):
        codes.add("409")
    if path == "/api/v1/jobs" and method == "post":
        codes |= {"404", "503"}
    if "422" in responses:
        responses["422"] = _error("422")
    for code in sorted(codes):
        responses.setdefault(code, _error(code))
    if path.endswith("/health"):
        responses.setdefault(
            "503",
            {"description": "Degraded: the job store or the broker is unreachable (same body)."},
        )
    if path == "/api/v1/jobs" and method == "post":
        accepted = responses["202"]
        responses.setdefault(
            "200", {**accepted, "description": "An identical earlier job (no new job queued)."}
        )
