"""The REXS schema table: attribute ids, units and value types of REXS 1.0 to 1.6.

Derived by ``scripts/rexs_schema_table.py`` from the FVA's REXS schema and changelog files
(REXS API, Apache License 2.0); shipped as ``data/rexs_schema_table.json``.
"""

import json
from dataclasses import dataclass
from functools import cache
from importlib import resources
from typing import Any

from gearvib.rexs.errors import RexsError

LATEST = "1.6"
CUSTOM_PREFIX = "custom_"
COMPONENT_RENAMES = {
    "flank_geometry": "cylindrical_gear_flank",
    "stage_gear_data": "cylindrical_stage_gear_data",
}
"""Components of REXS 1.0-1.2 replaced in 1.3 by one of another id with the same role."""


@dataclass(frozen=True)
class AttributeDefinition:
    """Unit and value type of an attribute in one REXS version."""

    unit: str | None
    value_type: str | None


@cache
def _table() -> dict[str, Any]:
    text = resources.files("gearvib.rexs").joinpath("data/rexs_schema_table.json").read_text()
    data: dict[str, Any] = json.loads(text)
    return data


def versions() -> list[str]:
    """The REXS versions the table covers, oldest first."""
    return list(_table()["versions"])


def normalized_version(version: object) -> str:
    """``version`` as ``1.x``; RexsError for a version the table does not cover."""
    text = str(version).strip()
    parts = text.split(".")
    if len(parts) >= 2 and ".".join(parts[:2]) in versions() and all(p == "0" for p in parts[2:]):
        return ".".join(parts[:2])
    raise RexsError(
        "model version",
        f"REXS version {text!r} is not supported (supported: {', '.join(versions())})",
    )


def _bit(version: str) -> int:
    return 1 << versions().index(version)


def definition(attribute_id: str, version: str) -> AttributeDefinition | None:
    """The definition of ``attribute_id`` in ``version``, or None when it has none there."""
    for unit, value_type, mask in _table()["attributes"].get(attribute_id, []):
        if mask & _bit(version):
            return AttributeDefinition(unit, value_type)
    return None


def latest_id(attribute_id: str, version: str) -> str:
    """The REXS 1.6 id of an attribute of ``version`` (renamed ids followed)."""
    renamed: str = _table()["renames"].get(version, {}).get(attribute_id, attribute_id)
    return renamed


def component_known(component_type: str, version: str) -> bool:
    """Whether ``component_type`` is a component of ``version``."""
    return bool(_table()["components"].get(component_type, 0) & _bit(version))


def latest_component(component_type: str) -> str:
    """The REXS 1.6 component type of a component type of an older version."""
    return COMPONENT_RENAMES.get(component_type, component_type)


@cache
def unit_names() -> frozenset[str]:
    """Every unit name the schemas use."""
    return frozenset(
        entry[0]
        for entries in _table()["attributes"].values()
        for entry in entries
        if entry[0] is not None
    )
