"""The contract every analysis fulfils: schemas, an optional split into chunks, and a solver call.

An analysis is run in three steps, wherever it runs (in-process, local pool, Celery):

1. ``plan(design, options)`` returns JSON-able chunk descriptors (one ``{}`` by default);
2. ``run_chunk(design, options, chunk, progress)`` computes one chunk and returns a JSON-able dict;
3. ``assemble(design, options, chunk_results)`` builds the result model from all chunk outputs.

Chunks run independently, in any order, possibly on different machines. ``progress`` reports the
chunk's fraction done and raises :class:`JobCancelled` when the job has been cancelled.

The contract's errors and progress type live below every layer (:mod:`gearvib.errors`,
:mod:`gearvib.progress`); this module names them with the rest of the contract.
"""

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from pydantic import BaseModel

from gearvib.errors import InputRuleError
from gearvib.progress import JobCancelled, Progress, no_progress

__all__ = [
    "Analysis",
    "InputRuleError",
    "JSONDict",
    "JobCancelled",
    "Progress",
    "no_progress",
    "no_rules",
    "single_chunk",
    "whole_analysis",
]

JSONDict = dict[str, Any]


def single_chunk(design: Any, options: Any) -> list[JSONDict]:
    """The default plan: the whole analysis is one chunk."""
    return [{}]


def no_rules(design: Any, options: Any) -> None:
    """The default input check: the schemas say everything."""


@dataclass(frozen=True)
class Analysis:
    """A registered analysis.

    ``design_type`` is the annotation a job spec's design must satisfy (a model or a union).
    ``check`` raises :class:`InputRuleError` for inputs the schemas cannot reject on their own;
    it runs before a job is stored. ``run_chunk`` returns a JSON-able dict; ``assemble`` the
    result model.
    """

    name: str
    summary: str
    design_type: Any
    options_model: type[BaseModel]
    result_model: type[BaseModel]
    run_chunk: Callable[[Any, Any, JSONDict, Progress], JSONDict]
    assemble: Callable[[Any, Any, list[JSONDict]], BaseModel]
    plan: Callable[[Any, Any], list[JSONDict]] = single_chunk
    check: Callable[[Any, Any], None] = no_rules


def whole_analysis(
    name: str,
    summary: str,
    design_type: Any,
    options_model: type[BaseModel],
    result_model: type[BaseModel],
    run: Callable[[Any, Any, Progress], BaseModel],
    check: Callable[[Any, Any], None] = no_rules,
) -> Analysis:
    """An analysis that runs as one chunk: ``run(design, options, progress) -> result``."""

    def run_chunk(design: Any, options: Any, chunk: JSONDict, progress: Progress) -> JSONDict:
        return run(design, options, progress).model_dump(mode="json")

    def assemble(design: Any, options: Any, results: list[JSONDict]) -> BaseModel:
        return result_model.model_validate(results[0])

    return Analysis(
        name=name,
        summary=summary,
        design_type=design_type,
        options_model=options_model,
        result_model=result_model,
        run_chunk=run_chunk,
        assemble=assemble,
        check=check,
    )
