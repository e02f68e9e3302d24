"""gearvib's own data on a REXS component (the ``custom_gearvib_json`` attribute)."""

import json
from typing import Any

from gearvib.rexs.errors import RexsError
from gearvib.rexs.model import Attribute, Component
from gearvib.rexs.vocabulary import CUSTOM_JSON


def custom_data(component: Component) -> dict[str, Any]:
    """The component's gearvib data (empty when it has none)."""
    text = component.value(CUSTOM_JSON)
    if text is None:
        return {}
    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        raise RexsError(
            f"{component.label} attribute {CUSTOM_JSON}", f"not JSON: {error}"
        ) from None
    if not isinstance(data, dict):
        raise RexsError(f"{component.label} attribute {CUSTOM_JSON}", "must be a JSON object")
    return data


def set_custom_data(component: Component, data: dict[str, Any]) -> None:
    """Store ``data`` (when not empty) as the component's gearvib data."""
    if data:
        text = json.dumps(data, separators=(",", ":"), sort_keys=True)
        component.attributes[CUSTOM_JSON] = Attribute(CUSTOM_JSON, "none", "string", text)
