"""Building a REXS 1.6 model: components with attributes typed by the schema table, relations."""

from datetime import UTC, datetime
from typing import Any

from gearvib import __version__
from gearvib.rexs import schema_table
from gearvib.rexs.custom_data import set_custom_data
from gearvib.rexs.model import Attribute, Component, Ref, Relation, RexsModel
from gearvib.rexs.vocabulary import CUSTOM_ATTRIBUTES

X_AXIS = [1.0, 0.0, 0.0]


def typed_attribute(attribute_id: str, value: Any) -> Attribute:
    """An attribute with the unit and value type of REXS 1.6 (or of gearvib's custom ones)."""
    if attribute_id in CUSTOM_ATTRIBUTES:
        unit, value_type = CUSTOM_ATTRIBUTES[attribute_id]
        return Attribute(attribute_id, unit, value_type, value)
    definition = schema_table.definition(attribute_id, schema_table.LATEST)
    if definition is None or definition.value_type is None:
        raise KeyError(f"{attribute_id} is not a REXS {schema_table.LATEST} attribute")
    return Attribute(attribute_id, definition.unit or "none", definition.value_type, value)


class ModelBuilder:
    """A REXS 1.6 model written by gearvib, built one component and relation at a time."""

    def __init__(self) -> None:
        self.model = RexsModel(
            version=schema_table.LATEST,
            application_id="gearvib",
            application_version=__version__,
            date=datetime.now(UTC).isoformat(timespec="seconds"),
        )

    def component(
        self,
        component_type: str,
        name: str,
        attributes: dict[str, Any] | None = None,
        custom: dict[str, Any] | None = None,
        component_id: int | None = None,
    ) -> Component:
        """Add a component; ``attributes`` by REXS 1.6 id (None values left out)."""
        new_id = component_id or max(self.model.components, default=0) + 1
        component = Component(new_id, component_type, name)
        for attribute_id, value in (attributes or {}).items():
            if value is not None:
                component.attributes[attribute_id] = typed_attribute(attribute_id, value)
        set_custom_data(component, custom or {})
        self.model.components[new_id] = component
        return component

    def relate(
        self, relation_type: str, *refs: tuple[Component, str], order: int | None = None
    ) -> None:
        """Add a relation of ``relation_type`` between (component, role) pairs."""
        self.model.relations.append(
            Relation(
                len(self.model.relations) + 1,
                relation_type,
                [Ref(component.id, role, component.type) for component, role in refs],
                order,
            )
        )


def positioned(support_mm: list[float]) -> dict[str, Any]:
    """Position attributes of a component on an axis parallel to x."""
    return {"u_axis_vector": X_AXIS, "support_vector": support_mm}
