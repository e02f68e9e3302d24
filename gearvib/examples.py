"""The example job specs shipped in ``examples/`` (named ``ANALYSIS--CASE.json``).

Installed as the data package ``gearvib.example_files`` and read through
:mod:`importlib.resources`, so a wheel lists the same examples as the source tree.
"""

import json
from importlib import resources
from importlib.resources.abc import Traversable
from typing import Any

EXAMPLES_PACKAGE = "gearvib.example_files"


def example_files() -> list[Traversable]:
    """The ``ANALYSIS--CASE.json`` files of the examples, sorted by name."""
    found = resources.files(EXAMPLES_PACKAGE).iterdir()
    return sorted(
        (entry for entry in found if entry.name.endswith(".json") and "--" in entry.name),
        key=lambda entry: entry.name,
    )


def list_examples() -> list[dict[str, Any]]:
    """Every example as ``{"name", "analysis", "case", "spec"}``, sorted by name."""
    found = []
    for entry in example_files():
        name = entry.name.removesuffix(".json")
        analysis, case = name.split("--", 1)
        found.append(
            {
                "name": name,
                "analysis": analysis,
                "case": case,
                "spec": json.loads(entry.read_text()),
            }
        )
    return found
