"""REXS XML: parsed with defusedxml (no entities, no external references) and written back.

Attribute values come out as written: text for a scalar, a list for ``<array>`` (or a coded
array, base64 of little-endian float32/float64/int32), a list of lists for ``<matrix>``; the
value type is fixed later against the schema (:mod:`gearvib.rexs.validation`).
"""

from typing import Any
from xml.etree.ElementTree import Element, ParseError, SubElement, indent, tostring

from defusedxml import DefusedXmlException
from defusedxml.ElementTree import fromstring

from gearvib.rexs.coded_arrays import decode_array
from gearvib.rexs.errors import RexsError
from gearvib.rexs.model import Attribute, Component, Ref, Relation, RexsModel


def _int(text: str | None, element: str) -> int:
    try:
        return int(str(text))
    except ValueError:
        raise RexsError(element, f"id {text!r} is not an integer") from None


def _value(node: Element, element: str) -> Any:
    array, matrix = node.find("array"), node.find("matrix")
    if array is not None:
        if array.get("code"):
            return decode_array(array.get("code"), array.text or "", element)
        return [c.text or "" for c in array.findall("c")]
    if matrix is not None:
        return [[c.text or "" for c in row.findall("c")] for row in matrix.findall("r")]
    return (node.text or "").strip()


def _component(node: Element) -> Component:
    component_id = _int(node.get("id"), "component")
    element = f"component {component_id}"
    if not node.get("type"):
        raise RexsError(element, "type is missing")
    component = Component(component_id, str(node.get("type")), node.get("name") or "")
    for attribute in node.findall("attribute"):
        attribute_id = attribute.get("id")
        if not attribute_id:
            raise RexsError(element, "an attribute has no id")
        where = f"{element} attribute {attribute_id}"
        component.attributes[attribute_id] = Attribute(
            attribute_id, attribute.get("unit") or "", "", _value(attribute, where)
        )
    return component


def _relation(node: Element) -> Relation:
    element = f"relation {node.get('id')}"
    refs = [
        Ref(_int(ref.get("id"), element), ref.get("role") or "", ref.get("hint") or "")
        for ref in node.findall("ref")
    ]
    order = node.get("order")
    relation_id = node.get("id")
    return Relation(
        None if relation_id is None else _int(relation_id, element),
        node.get("type") or "",
        refs,
        None if order is None else _int(order, element),
    )


def parse_xml(data: bytes) -> RexsModel:
    """The model in the XML document ``data``; RexsError when it is malformed or unsafe."""
    try:
        root = fromstring(data)
    except DefusedXmlException as error:
        raise RexsError("XML", f"refused as unsafe ({type(error).__name__}: {error})") from None
    except ParseError as error:
        line, column = error.position
        raise RexsError(f"XML line {line} column {column}", f"not well-formed: {error}") from None
    if root.tag != "model":
        raise RexsError(f"XML element <{root.tag}>", "the root element must be <model>")
    if root.get("version") is None:
        raise RexsError("model version", "the <model> element has no version attribute")
    components = root.find("components")
    relations = root.find("relations")
    model = RexsModel(
        version=str(root.get("version")),
        application_id=root.get("applicationId") or "",
        application_version=root.get("applicationVersion") or "",
        date=root.get("date") or "",
    )
    for node in [] if components is None else list(components.findall("component")):
        component = _component(node)
        if component.id in model.components:
            raise RexsError(component.label, "component id is used twice")
        model.components[component.id] = component
    model.relations = [_relation(node) for node in ([] if relations is None else relations)]
    return model


def _text(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value) if isinstance(value, float) else str(value)


def _write_value(node: Element, value: Any) -> None:
    if isinstance(value, list) and value and isinstance(value[0], list):
        matrix = SubElement(node, "matrix")
        for row in value:
            row_node = SubElement(matrix, "r")
            for cell in row:
                SubElement(row_node, "c").text = _text(cell)
    elif isinstance(value, list):
        array = SubElement(node, "array")
        for cell in value:
            SubElement(array, "c").text = _text(cell)
    else:
        node.text = _text(value)


def write_xml(model: RexsModel) -> bytes:
    """``model`` as a REXS XML document."""
    root = Element(
        "model",
        applicationId=model.application_id,
        applicationVersion=model.application_version,
        date=model.date,
        version=model.version,
    )
    relations = SubElement(root, "relations")
    for relation in model.relations:
        node = SubElement(relations, "relation", id=str(relation.id), type=relation.type)
        if relation.order is not None:
            node.set("order", str(relation.order))
        for ref in relation.refs:
            SubElement(node, "ref", hint=ref.hint, id=str(ref.id), role=ref.role)
    components = SubElement(root, "components")
    for component in model.components.values():
        node = SubElement(
            components, "component", id=str(component.id), name=component.name, type=component.type
        )
        for attribute in component.attributes.values():
            child = SubElement(node, "attribute", id=attribute.id, unit=attribute.unit)
            _write_value(child, attribute.value)
    indent(root)
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + tostring(root, encoding="utf-8") + b"\n"
