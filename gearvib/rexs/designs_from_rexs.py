"""A REXS file as gearvib designs: one per stage, and the warnings of what was estimated.

Each planetary stage becomes a planetary design (:mod:`gearvib.rexs.planetary_import`), each
cylindrical stage outside the planetary stages a gear-pair design
(:mod:`gearvib.rexs.pair_import`); an internal pair outside a planetary stage has no gearvib
design and is skipped with a warning. The designs are validated; a rule they break is a
RexsError naming the stage.
"""

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial
from typing import Any

from pydantic import TypeAdapter, ValidationError

from gearvib.rexs.containers import RexsFormat
from gearvib.rexs.errors import RexsError
from gearvib.rexs.model import Component, RexsModel
from gearvib.rexs.pair_import import pair_design
from gearvib.rexs.planetary_import import planetary_design
from gearvib.rexs.reader import read_rexs
from gearvib.rexs.stages import meshes, pair_meshes, planetary_stages
from gearvib.schemas.designs import Design


@dataclass
class ImportedDesigns:
    """The designs of a REXS file (JSON documents) and the warnings."""

    designs: list[dict[str, Any]] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def as_json(self) -> dict[str, Any]:
        """``{"designs": [...], "warnings": [...]}``."""
        return {"designs": self.designs, "warnings": self.warnings}


_DESIGN = TypeAdapter(Design)


def _first_error(error: ValidationError) -> str:
    first = error.errors()[0]
    return f"{'.'.join(str(part) for part in first['loc'])}: {first['msg']}"


def _design(stage: Component, build: Callable[[], dict[str, Any]]) -> dict[str, Any]:
    """The validated design ``build`` makes of ``stage``; RexsError naming the stage when the
    stage's data break a rule of the ISO input, the conversion or the design."""
    try:
        design = _DESIGN.validate_python(build())
    except RexsError:
        raise
    except ValidationError as error:
        raise RexsError(stage.label, f"as a gearvib design: {_first_error(error)}") from None
    except (ValueError, ArithmeticError) as error:
        raise RexsError(stage.label, f"inconsistent gear data: {error}") from None
    dumped: dict[str, Any] = design.model_dump(mode="json")
    return dumped


def designs_of(model: RexsModel, warnings: list[str]) -> list[dict[str, Any]]:
    """One validated design per stage of ``model``."""
    all_meshes = meshes(model)
    planetary = planetary_stages(model, all_meshes)
    designs = [_design(p.stage, partial(planetary_design, model, p, warnings)) for p in planetary]
    for mesh in pair_meshes(all_meshes, planetary):
        if "ring_gear" in (mesh.gear_1.type, mesh.gear_2.type):
            warnings.append(
                f"{mesh.stage.label}: an internal pair outside a planetary stage "
                "has no gearvib design; skipped"
            )
            continue
        designs.append(_design(mesh.stage, partial(pair_design, model, mesh, warnings)))
    if not designs:
        raise RexsError("model", "has no cylindrical or planetary stage to import")
    return designs


def import_designs(data: bytes, container: RexsFormat | None = None) -> ImportedDesigns:
    """The designs in the REXS file ``data``; RexsError naming the element and the rule."""
    model, warnings = read_rexs(data, container)
    designs = designs_of(model, warnings)
    return ImportedDesigns(designs, list(dict.fromkeys(warnings)))
