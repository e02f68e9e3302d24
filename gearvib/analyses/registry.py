"""The registered analyses by name, and the validation of a spec's inputs against them.

:mod:`gearvib.analyses` fills :data:`REGISTRY` by discovering its modules when it is first
imported. An analysis that runs other analyses (``review``) imports this module, not the
package, and looks them up by name when it runs, so no analysis module imports the package that
discovers it.
"""

from collections.abc import Mapping
from functools import cache
from typing import Any

from pydantic import BaseModel, TypeAdapter

from gearvib.analyses.base import Analysis

REGISTRY: dict[str, Analysis] = {}
"""Every registered analysis by name (filled by :mod:`gearvib.analyses`)."""


def register(analysis: Analysis) -> None:
    """Add ``analysis`` to :data:`REGISTRY`; RuntimeError when its name is taken."""
    if analysis.name in REGISTRY:
        raise RuntimeError(f"analysis {analysis.name!r} registered twice")
    REGISTRY[analysis.name] = analysis


@cache
def design_adapter(analysis_name: str) -> TypeAdapter[Any]:
    """Validator of the design type ``analysis_name`` accepts."""
    return TypeAdapter(REGISTRY[analysis_name].design_type)


def analysis_inputs(spec: Mapping[str, Any]) -> tuple[Analysis, Any, BaseModel]:
    """The analysis of ``{"analysis", "design", "options"}`` with its validated design and options.

    Raises KeyError for an unknown analysis and pydantic's ValidationError (design first) for
    inputs its schemas reject.
    """
    analysis = REGISTRY[spec["analysis"]]
    design = design_adapter(analysis.name).validate_python(spec["design"])
    options = analysis.options_model.model_validate(spec.get("options", {}))
    return analysis, design, options
