"""Derive gearvib/rexs/data/rexs_schema_table.json from the FVA's REXS schema and changelog files.

Usage: python scripts/rexs_schema_table.py REXS_REFERENCE_DIR

REXS_REFERENCE_DIR holds rexs_schema_1.0.xml, rexs_schema_1.1.xml, rexs_schema_1.6.xml and
changelog/rexs_changelog_<from>_to_<to>.xml (FVA REXS API, Apache License 2.0). Versions 1.0,
1.1 and 1.6 are read from their schemas; 1.2 to 1.5 by applying the changelogs to 1.1, with the
unit and value type of an added attribute taken from 1.6. Attributes are tracked by their
numericId, so that a renamed attribute id maps onto its 1.6 id.

The table: ``versions``; ``attributes``: id -> [[unit, value type, version bit mask], ...];
``components``: id -> version bit mask; ``renames``: version -> {old id: 1.6 id}.
"""

import json
import sys
from pathlib import Path
from xml.etree import ElementTree

VERSIONS = ["1.0", "1.1", "1.2", "1.3", "1.4", "1.5", "1.6"]
OUTPUT = Path(__file__).resolve().parent.parent / "gearvib" / "rexs" / "data"

Definition = tuple[str, str | None, str | None]


def read_schema(path: Path) -> tuple[dict[str, Definition], set[str]]:
    """numericId -> (attribute id, unit name, value type name), and the component ids."""
    root = ElementTree.parse(path).getroot()
    units = {unit.get("id"): unit.get("name") for unit in root.iter("unit")}
    types = {kind.get("id"): kind.get("name") for kind in root.iter("valueType")}
    attributes = {
        str(attribute.get("numericId")): (
            str(attribute.get("attributeId")),
            units.get(attribute.get("unit")),
            types.get(attribute.get("valueType")),
        )
        for attribute in root.find("attributes") or []
    }
    components = {str(c.get("componentId")) for c in root.find("components") or []}
    return attributes, components


def apply_changelog(
    path: Path,
    attributes: dict[str, Definition],
    components: set[str],
    latest: dict[str, Definition],
) -> tuple[dict[str, Definition], set[str]]:
    """The attribute and component sets one changelog step later."""
    root = ElementTree.parse(path).getroot()
    attributes, components = dict(attributes), set(components)
    for change in root.iter("componentChange"):
        if change.get("type") == "ADD":
            components.add(str(change.get("id")))
        elif change.get("type") == "DELETE":
            components.discard(str(change.get("id")))
    for change in root.iter("attributeChange"):
        number, kind = str(change.get("numericId")), change.get("type")
        if kind == "DELETE":
            attributes.pop(number, None)
        elif kind == "ADD":
            _, unit, value_type = latest.get(number, ("", None, None))
            attributes[number] = (str(change.get("id")), unit, value_type)
        elif kind == "EDIT" and number in attributes:
            name, unit, value_type = attributes[number]
            for value in change.iter("changedValue"):
                key, new = value.get("key"), value.get("newValue")
                if key == "attributeId":
                    name = str(new)
                elif key == "unit":
                    unit = new
                elif key == "valuetype":
                    value_type = new
            attributes[number] = (name, unit, value_type)
    return attributes, components


def version_sets(reference: Path) -> list[tuple[dict[str, Definition], set[str]]]:
    """(attributes, components) of every version in VERSIONS."""
    latest, latest_components = read_schema(reference / "rexs_schema_1.6.xml")
    sets = [read_schema(reference / f"rexs_schema_{version}.xml") for version in VERSIONS[:2]]
    for old, new in zip(VERSIONS[1:-2], VERSIONS[2:-1], strict=True):
        changelog = reference / "changelog" / f"rexs_changelog_{old}_to_{new}.xml"
        sets.append(apply_changelog(changelog, *sets[-1], latest))
    sets.append((latest, latest_components))
    return sets


def table(reference: Path) -> dict[str, object]:
    """The compact schema table of every version."""
    sets = version_sets(reference)
    attributes: dict[str, list[tuple[str | None, str | None, int]]] = {}
    components: dict[str, int] = {}
    renames: dict[str, dict[str, str]] = {}
    latest = sets[-1][0]
    for index, (version, (definitions, component_ids)) in enumerate(zip(VERSIONS, sets)):
        bit = 1 << index
        for number, (name, unit, value_type) in definitions.items():
            entries = attributes.setdefault(name, [])
            same = [i for i, e in enumerate(entries) if e[:2] == (unit, value_type)]
            if same:
                entries[same[0]] = (unit, value_type, entries[same[0]][2] | bit)
            else:
                entries.append((unit, value_type, bit))
            if number in latest and latest[number][0] != name:
                renames.setdefault(version, {})[name] = latest[number][0]
        for component in component_ids:
            components[component] = components.get(component, 0) | bit
    return {
        "source": "FVA REXS API schema and changelog files (Apache License 2.0)",
        "versions": VERSIONS,
        "attributes": dict(sorted(attributes.items())),
        "components": dict(sorted(components.items())),
        "renames": renames,
    }


def main() -> None:
    """Write the table for the reference folder given on the command line."""
    reference = Path(sys.argv[1])
    OUTPUT.mkdir(parents=True, exist_ok=True)
    text = json.dumps(table(reference), separators=(",", ":"), sort_keys=False)
    (OUTPUT / "rexs_schema_table.json").write_text(text + "\n")


if __name__ == "__main__":
    main()
