"""The registered analyses and the shipped examples."""

from typing import Any

from fastapi import APIRouter
from pydantic import BaseModel, TypeAdapter

from gearvib.analyses import REGISTRY
from gearvib.examples import list_examples

router = APIRouter(tags=["analyses"])


class AnalysisInfo(BaseModel):
    """One registered analysis with the JSON Schemas of its inputs and result."""

    name: str
    summary: str
    chunked: bool
    design_schema: dict[str, Any]
    options_schema: dict[str, Any]
    result_schema: dict[str, Any]


@router.get("/analyses", response_model=list[AnalysisInfo])
def list_analyses() -> list[AnalysisInfo]:
    """Every analysis a job spec may name."""
    return [
        AnalysisInfo(
            name=analysis.name,
            summary=analysis.summary,
            chunked=analysis.plan.__name__ != "single_chunk",
            design_schema=TypeAdapter(analysis.design_type).json_schema(),
            options_schema=analysis.options_model.model_json_schema(),
            result_schema=analysis.result_model.model_json_schema(),
        )
        for analysis in REGISTRY.values()
    ]


@router.get("/examples")
def examples() -> list[dict[str, Any]]:
    """The example job specs of ``examples/``."""
    return list_examples()
