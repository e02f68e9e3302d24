"""The job spec: ``{"analysis": NAME, "design": {...} | "design_id": ID, "options": {...}}``.

One pydantic model, :data:`JobSpec`, discriminated by ``analysis``, is used unchanged by the CLI,
the API, the runners and the Celery tasks. Each registered analysis contributes one member with
its own design type and options model.
"""

import hashlib
import json
import re
from typing import Annotated, Any, Literal, Self, Union

from pydantic import BaseModel, Field, RootModel, create_model, model_validator

from gearvib import SOLVER_VERSION
from gearvib.analyses import REGISTRY
from gearvib.analyses.base import Analysis
from gearvib.analyses.registry import design_adapter
from gearvib.schemas.common import Schema

__all__ = [
    "SPEC_MODELS",
    "JobSpec",
    "JobSpecBase",
    "canonical_document",
    "design_adapter",
    "parse_spec",
    "spec_hash",
    "with_design",
]


class JobSpecBase(Schema):
    """Fields every job spec has; each analysis narrows ``analysis``, ``design``, ``options``."""

    analysis: str
    design: Any = None
    options: Any = None
    design_id: str | None = Field(default=None, max_length=64, description="Id of a stored design.")
    force: bool = Field(default=False, description="Run again even if an identical job exists.")

    @model_validator(mode="after")
    def _one_design(self) -> Self:
        if (self.design is None) == (self.design_id is None):
            raise ValueError("give exactly one of design and design_id")
        return self


def _model_name(analysis_name: str) -> str:
    return "".join(part.capitalize() for part in re.split(r"[^a-zA-Z0-9]", analysis_name)) + "Job"


def _spec_model(analysis: Analysis) -> type[JobSpecBase]:
    return create_model(
        _model_name(analysis.name),
        __base__=JobSpecBase,
        __doc__=f"Job spec of analysis '{analysis.name}': {analysis.summary}",
        analysis=(Literal[analysis.name], ...),  # type: ignore[valid-type,arg-type]
        design=(analysis.design_type | None, None),
        options=(analysis.options_model, Field(default_factory=analysis.options_model)),
    )


SPEC_MODELS: dict[str, type[JobSpecBase]] = {
    name: _spec_model(analysis) for name, analysis in REGISTRY.items()
}

if len(SPEC_MODELS) > 1:
    _SpecUnion: Any = Annotated[Union[tuple(SPEC_MODELS.values())], Field(discriminator="analysis")]  # noqa: UP007
else:
    _SpecUnion = next(iter(SPEC_MODELS.values()))


class JobSpec(RootModel[_SpecUnion]):  # type: ignore[valid-type]
    """A job spec of any registered analysis (discriminated by ``analysis``)."""

    @property
    def spec(self) -> JobSpecBase:
        """The analysis-specific spec model."""
        return self.root  # type: ignore[no-any-return]


def parse_spec(document: Any) -> JobSpecBase:
    """Validate a JSON document (dict) into the spec model of its analysis."""
    return JobSpec.model_validate(document).spec


def with_design(spec: JobSpecBase, design: Any) -> JobSpecBase:
    """A copy of ``spec`` with ``design_id`` resolved into ``design``."""
    document = spec.model_dump(mode="json", exclude={"design_id"})
    document["design"] = design.model_dump(mode="json") if isinstance(design, BaseModel) else design
    return parse_spec(document)


def canonical_document(spec: JobSpecBase) -> dict[str, Any]:
    """What identifies a job's computation: analysis, design, options (defaults filled)."""
    return {
        "analysis": spec.analysis,
        "design": spec.design.model_dump(mode="json"),
        "options": spec.options.model_dump(mode="json"),
    }


def spec_hash(spec: JobSpecBase) -> str:
    """Canonical SHA-256 of analysis, design, options and the solver version."""
    document = {**canonical_document(spec), "solver_version": SOLVER_VERSION}
    text = json.dumps(document, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode()).hexdigest()
