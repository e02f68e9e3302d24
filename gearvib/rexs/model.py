"""The REXS data model: components with attributes, and relations between them (REXS 1.6 ids)."""

from dataclasses import dataclass, field
from typing import Any


@dataclass
class Attribute:
    """One attribute value in the unit of the REXS 1.6 schema (``value_type`` as in the schema)."""

    id: str
    unit: str
    value_type: str
    value: Any


@dataclass
class Component:
    """A component: its numeric id, type, name and attributes by id."""

    id: int
    type: str
    name: str = ""
    attributes: dict[str, Attribute] = field(default_factory=dict)

    @property
    def label(self) -> str:
        """How errors name this component."""
        return f"component {self.id} ({self.type})"

    def value(self, attribute_id: str) -> Any:
        """The attribute's value, or None when the component lacks it."""
        attribute = self.attributes.get(attribute_id)
        return None if attribute is None else attribute.value


@dataclass(frozen=True)
class Ref:
    """One end of a relation: the component, its role and a hint at its type."""

    id: int
    role: str
    hint: str = ""


@dataclass
class Relation:
    """A typed relation between components (``stage``, ``assembly``, ``flank`` ...)."""

    id: int | None
    type: str
    refs: list[Ref]
    order: int | None = None

    def role(self, role: str) -> int | None:
        """The id of the component in ``role``, or None."""
        return next((ref.id for ref in self.refs if ref.role == role), None)


@dataclass
class RexsModel:
    """A whole REXS model."""

    version: str
    application_id: str = ""
    application_version: str = ""
    date: str = ""
    components: dict[int, Component] = field(default_factory=dict)
    relations: list[Relation] = field(default_factory=list)

    def of_type(self, *types: str) -> list[Component]:
        """The components of the given types, in id order."""
        return sorted((c for c in self.components.values() if c.type in types), key=lambda c: c.id)

    def relations_of(self, relation_type: str, component_id: int, role: str) -> list[Relation]:
        """The relations of ``relation_type`` in which ``component_id`` takes ``role``."""
        return [
            relation
            for relation in self.relations
            if relation.type == relation_type
            and any(ref.id == component_id and ref.role == role for ref in relation.refs)
        ]

    def partners(self, relation_type: str, component_id: int, role: str, other: str) -> list[int]:
        """Ids in role ``other`` of the relations where ``component_id`` has ``role``."""
        found = (r.role(other) for r in self.relations_of(relation_type, component_id, role))
        return [partner for partner in found if partner is not None]
