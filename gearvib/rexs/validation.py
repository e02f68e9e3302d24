"""A parsed REXS model checked against the schema table and brought to REXS 1.6.

Every component type and attribute id must exist in the file's REXS version (``custom_``
attributes excepted); renamed ids become their 1.6 ids; every numeric value is converted from
the unit the file declares to the 1.6 schema unit; every value is given the schema's value type.
A value of the wrong type is an error for the attributes gearvib reads
(:data:`gearvib.rexs.vocabulary.READ_ATTRIBUTES`) and a warning, with the value dropped, for the
others. Relations must refer to components that exist.
"""

from math import isfinite
from typing import Any

from gearvib.rexs import schema_table
from gearvib.rexs.errors import RexsError
from gearvib.rexs.model import Attribute, Component, RexsModel
from gearvib.rexs.units import convert
from gearvib.rexs.vocabulary import CUSTOM_ATTRIBUTES, READ_ATTRIBUTES

_NUMERIC = {"floating_point", "floating_point_array", "floating_point_matrix"}
_TEXT = {"string", "enum", "file_reference", "date_time"}


class _WrongType(Exception):
    """A value that is not of the expected value type."""


def _float(value: Any) -> float:
    if isinstance(value, bool):
        raise _WrongType
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise _WrongType from None
    if not isfinite(number):
        raise _WrongType
    return number


def _integer(value: Any) -> int:
    number = _float(value)
    if number != int(number):
        raise _WrongType
    return int(number)


def _boolean(value: Any) -> bool:
    if isinstance(value, bool):
        return value
    if isinstance(value, str) and value.strip().lower() in ("true", "false"):
        return value.strip().lower() == "true"
    raise _WrongType


def _text(value: Any) -> str:
    if not isinstance(value, str):
        raise _WrongType
    return value


_SCALARS = {
    "floating_point": _float,
    "integer": _integer,
    "reference_component": _integer,
    "boolean": _boolean,
    **{name: _text for name in _TEXT},
}


def _typed(value: Any, value_type: str) -> Any:
    """``value`` as ``value_type``; _WrongType when it is not of that type."""
    if value_type in _SCALARS:
        if isinstance(value, list):
            raise _WrongType
        return _SCALARS[value_type](value)
    base = value_type.removesuffix("_array").removesuffix("_matrix")
    if value_type == "array_of_integer_arrays":
        return [[_integer(cell) for cell in _row(row)] for row in _row(value)]
    if value_type.endswith("_matrix"):
        return [[_SCALARS[base](cell) for cell in _row(row)] for row in _row(value)]
    if value_type.endswith("_array") and base in _SCALARS:
        return [_SCALARS[base](cell) for cell in _row(value)]
    raise _WrongType


def _row(value: Any) -> list[Any]:
    if not isinstance(value, list):
        raise _WrongType
    return value


def _converted(value: Any, declared: str, unit: str, element: str) -> Any:
    if isinstance(value, list):
        return [_converted(cell, declared, unit, element) for cell in value]
    return convert(value, declared, unit, element)


class _Checker:
    """Checks one model of one REXS version, collecting warnings."""

    def __init__(self, version: str) -> None:
        self.version = version
        self.units = schema_table.unit_names()
        self.dropped: list[str] = []

    def attribute(self, component: Component, attribute: Attribute) -> Attribute | None:
        """The attribute as REXS 1.6, or None when its value is dropped."""
        element = f"{component.label} attribute {attribute.id}"
        if attribute.id.startswith(schema_table.CUSTOM_PREFIX):
            return self._custom(attribute, element)
        if schema_table.definition(attribute.id, self.version) is None:
            raise RexsError(element, f"is not an attribute of REXS {self.version}")
        new_id = schema_table.latest_id(attribute.id, self.version)
        latest = schema_table.definition(new_id, schema_table.LATEST)
        unit = latest.unit if latest and latest.unit else attribute.unit
        value_type = latest.value_type if latest and latest.value_type else "string"
        if attribute.unit not in self.units:
            raise RexsError(element, f"unit {attribute.unit!r} is not a REXS unit")
        try:
            value = _typed(attribute.value, value_type)
        except _WrongType:
            if new_id in READ_ATTRIBUTES:
                raise RexsError(
                    element, f"value {attribute.value!r} is not of value type {value_type}"
                ) from None
            self.dropped.append(f"{element} ({value_type})")
            return None
        if value_type in _NUMERIC:
            value = _converted(value, attribute.unit, unit, element)
        elif attribute.unit != unit and unit != "none":
            raise RexsError(element, f"unit {attribute.unit!r} does not fit the schema's {unit!r}")
        return Attribute(new_id, unit, value_type, value)

    def _custom(self, attribute: Attribute, element: str) -> Attribute:
        unit, value_type = CUSTOM_ATTRIBUTES.get(attribute.id, (attribute.unit, ""))
        if not value_type:
            return attribute
        try:
            value = _typed(attribute.value, value_type)
        except _WrongType:
            raise RexsError(
                element, f"value {attribute.value!r} is not of value type {value_type}"
            ) from None
        if value_type in _NUMERIC:
            value = _converted(value, attribute.unit, unit, element)
        return Attribute(attribute.id, unit, value_type, value)

    def component(self, component: Component) -> Component:
        """The component as REXS 1.6."""
        if not schema_table.component_known(component.type, self.version):
            raise RexsError(component.label, f"is not a component type of REXS {self.version}")
        checked = Component(
            component.id, schema_table.latest_component(component.type), component.name
        )
        for attribute in component.attributes.values():
            new = self.attribute(checked, attribute)
            if new is not None:
                checked.attributes[new.id] = new
        return checked


def checked_model(model: RexsModel) -> tuple[RexsModel, list[str]]:
    """``model`` in REXS 1.6 terms, and the warnings; RexsError for a broken rule."""
    version = schema_table.normalized_version(model.version)
    checker = _Checker(version)
    result = RexsModel(
        version=version,
        application_id=model.application_id,
        application_version=model.application_version,
        date=model.date,
        components={key: checker.component(c) for key, c in model.components.items()},
        relations=model.relations,
    )
    for relation in model.relations:
        for ref in relation.refs:
            if ref.id not in result.components:
                raise RexsError(
                    f"relation {relation.id} ({relation.type})",
                    f"refers to component {ref.id}, which the model does not have",
                )
    warnings = []
    if checker.dropped:
        warnings.append(
            f"{len(checker.dropped)} attribute value(s) gearvib does not read have the wrong "
            f"value type and were ignored, e.g. {checker.dropped[0]}"
        )
    return result, warnings
