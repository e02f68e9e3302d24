"""Discriminated unions of design models by ``kind``, inferred from keys when it is absent."""

from typing import Annotated, Any, Union

from pydantic import BaseModel, Discriminator, Tag

_KEY_HINTS = (
    ("sun_teeth", "planetary"),
    ("pinion", "gear-pair"),
    ("alpha_0_0", "nondimensional"),
    ("force_N", "force-table"),
    ("excitation_amplitude", "hertz-contact"),
)


DESIGN_KINDS: set[str] = set()


def design_kind(value: Any) -> str | None:
    """The ``kind`` of a design document, inferred from its keys when it is not given."""
    if isinstance(value, dict):
        if "kind" in value:
            return str(value["kind"])
        return next((kind for key, kind in _KEY_HINTS if key in value), None)
    return getattr(value, "kind", None)


def design_union(*models: type[BaseModel]) -> Any:
    """``Annotated[Union[...], Discriminator]`` over models whose ``kind`` default is their tag."""
    kinds = [model.model_fields["kind"].default for model in models]
    DESIGN_KINDS.update(kinds)
    tagged = tuple(Annotated[model, Tag(kind)] for model, kind in zip(models, kinds, strict=True))
    return Annotated[Union[tagged], Discriminator(design_kind)]  # noqa: UP007 - built at runtime
