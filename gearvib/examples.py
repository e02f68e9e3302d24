"""The example job specs shipped in ``examples/`` (named ``ANALYSIS--CASE.json``)."""

import json
from pathlib import Path
from typing import Any

EXAMPLES_DIR = Path(__file__).resolve().parent.parent / "examples"


def list_examples() -> list[dict[str, Any]]:
    """Every example as ``{"name", "analysis", "case", "spec"}``, sorted by name."""
    found = []
    for path in sorted(EXAMPLES_DIR.glob("*--*.json")):
        analysis, case = path.stem.split("--", 1)
        found.append(
            {
                "name": path.stem,
                "analysis": analysis,
                "case": case,
                "spec": json.loads(path.read_text()),
            }
        )
    return found
