"""REXS JSON (``.rexsj``): ``{"model": {..., "relations": [...], "components": [...]}}``.

Each attribute carries its value under the key of its value type (``"floating_point": 4.0``,
``"floating_point_array": [...]``, or ``..._coded`` with ``code`` and base64 ``value``).
"""

import json
from typing import Any

from gearvib.rexs.coded_arrays import decode_array
from gearvib.rexs.errors import RexsError
from gearvib.rexs.model import Attribute, Component, Ref, Relation, RexsModel

_NOT_VALUES = {"id", "unit"}


def _object(value: Any, element: str) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise RexsError(element, f"must be a JSON object, not {type(value).__name__}")
    return value


def _list(value: Any, element: str) -> list[Any]:
    if not isinstance(value, list):
        raise RexsError(element, f"must be a JSON array, not {type(value).__name__}")
    return value


def _int(value: Any, element: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int | float) or value != int(value):
        raise RexsError(element, f"id {value!r} is not an integer")
    return int(value)


def _decoded(kind: str, value: Any, element: str) -> tuple[str, Any]:
    coded = _object(value, element)
    values = decode_array(coded.get("code"), str(coded.get("value", "")), element)
    return kind.removesuffix("_coded"), values


def _attribute(raw: Any, element: str) -> Attribute:
    data = _object(raw, element)
    attribute_id = data.get("id")
    if not isinstance(attribute_id, str) or not attribute_id:
        raise RexsError(element, "an attribute has no id")
    where = f"{element} attribute {attribute_id}"
    kinds = [key for key in data if key not in _NOT_VALUES]
    if len(kinds) != 1:
        raise RexsError(where, f"needs exactly one value key, found {kinds or 'none'}")
    kind, value = kinds[0], data[kinds[0]]
    if kind.endswith("_coded"):
        kind, value = _decoded(kind, value, where)
    return Attribute(attribute_id, str(data.get("unit", "")), kind, value)


def _component(raw: Any, index: int) -> Component:
    data = _object(raw, f"components[{index}]")
    component_id = _int(data.get("id"), f"components[{index}]")
    element = f"component {component_id}"
    if not isinstance(data.get("type"), str):
        raise RexsError(element, "type is missing")
    component = Component(component_id, data["type"], str(data.get("name", "")))
    for raw_attribute in _list(data.get("attributes", []), f"{element} attributes"):
        attribute = _attribute(raw_attribute, element)
        component.attributes[attribute.id] = attribute
    return component


def _relation(raw: Any, index: int) -> Relation:
    data = _object(raw, f"relations[{index}]")
    element = f"relation {data.get('id', index)}"
    refs = []
    for raw_ref in _list(data.get("refs", []), f"{element} refs"):
        ref = _object(raw_ref, f"{element} ref")
        refs.append(
            Ref(_int(ref.get("id"), element), str(ref.get("role", "")), str(ref.get("hint", "")))
        )
    order = data.get("order")
    relation_id = data.get("id")
    return Relation(
        None if relation_id is None else _int(relation_id, element),
        str(data.get("type", "")),
        refs,
        None if order is None else _int(order, element),
    )


def _reject_constant(name: str) -> Any:
    raise RexsError("JSON", f"{name} is not allowed")


def parse_json(data: bytes) -> RexsModel:
    """The model in the JSON document ``data``; RexsError when it is malformed."""
    try:
        document = json.loads(data.decode("utf-8"), parse_constant=_reject_constant)
    except UnicodeDecodeError as error:
        raise RexsError("JSON", f"not UTF-8: {error.reason} at byte {error.start}") from None
    except json.JSONDecodeError as error:
        raise RexsError(
            f"JSON line {error.lineno} column {error.colno}", f"malformed: {error.msg}"
        ) from None
    except RecursionError:
        raise RexsError("JSON", "nested too deeply") from None
    model_data = _object(_object(document, "JSON document").get("model"), "JSON model")
    if "version" not in model_data:
        raise RexsError("model version", "the model has no version")
    model = RexsModel(
        version=str(model_data["version"]),
        application_id=str(model_data.get("applicationId", "")),
        application_version=str(model_data.get("applicationVersion", "")),
        date=str(model_data.get("date", "")),
    )
    for index, raw in enumerate(_list(model_data.get("components", []), "model components")):
        component = _component(raw, index)
        if component.id in model.components:
            raise RexsError(component.label, "component id is used twice")
        model.components[component.id] = component
    relations = _list(model_data.get("relations", []), "model relations")
    model.relations = [_relation(raw, index) for index, raw in enumerate(relations)]
    return model


def write_json(model: RexsModel) -> bytes:
    """``model`` as a REXS JSON document."""
    document = {
        "model": {
            "version": model.version,
            "applicationId": model.application_id,
            "applicationVersion": model.application_version,
            "date": model.date,
            "relations": [
                {
                    "id": relation.id,
                    "type": relation.type,
                    **({} if relation.order is None else {"order": relation.order}),
                    "refs": [
                        {"id": ref.id, "role": ref.role, "hint": ref.hint} for ref in relation.refs
                    ],
                }
                for relation in model.relations
            ],
            "components": [
                {
                    "id": component.id,
                    "type": component.type,
                    "name": component.name,
                    "attributes": [
                        {"id": a.id, "unit": a.unit, a.value_type: a.value}
                        for a in component.attributes.values()
                    ],
                }
                for component in model.components.values()
            ],
        }
    }
    return json.dumps(document, indent=2, ensure_ascii=False).encode("utf-8") + b"\n"
