"""The OpenAPI document, with every analysis's result schema published in its components."""

from typing import Any, Literal

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi
from pydantic import BaseModel
from pydantic.json_schema import models_json_schema

from gearvib.analyses import REGISTRY

REF = "#/components/schemas/{model}"


def install_openapi(app: FastAPI) -> None:
    """Replace ``app.openapi`` with a generator that adds the result schemas."""

    def openapi() -> dict[str, Any]:
        if app.openapi_schema:
            return app.openapi_schema
        document = get_openapi(title=app.title, version=app.version, description=app.description, routes=app.routes)
        mode: Literal["serialization"] = "serialization"
        models: list[tuple[type[BaseModel], Literal["serialization"]]] = [
            (analysis.result_model, mode) for analysis in REGISTRY.values()
        ]
        refs, definitions = models_json_schema(models, ref_template=REF)
        schemas = document.setdefault("components", {}).setdefault("schemas", {})
        for name, schema in definitions.get("$defs", {}).items():
            schemas.setdefault(name, schema)
        result_path = document["paths"].get("/api/v1/jobs/{job_id}/result", {}).get("get")
        if result_path is not None:
            content = result_path["responses"]["200"].setdefault("content", {})
            content["application/json"] = {"schema": {"oneOf": [ref for ref in refs.values()]}}
        app.openapi_schema = document
        return document

    app.openapi = openapi  # type: ignore[method-assign]
