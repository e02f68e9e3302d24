"""Compare an example's result with the result stored from main before the restructuring.

``tests/data/example_results/<name>.json.gz`` holds the standard output of ``gearvib run
examples/<name>.json`` as it was before the solver and analyses were restructured (issue 14);
an example added later is stored as its first run gave it.
:func:`assert_matches_stored` walks the stored and the new result together:

- every non-numeric leaf (string, boolean, ``null``) and every dict's key set must be equal
  exactly, and every list must have the stored length;
- every numeric leaf ``x`` must satisfy ``|x - stored| <= max(rel * max(|x|, |stored|),
  round_off * floor, abs)``, where ``floor`` is, for an entry of a numeric array (the outermost
  list whose leaves are all numbers), the largest magnitude in that array (stored side), so that
  a round-off residue next to large entries is compared to that scale;
- a number that is a field of an object is compared relatively, except that one numerically
  zero beside its sibling fields (stored ``|value| <= 1e-12 × max |numeric sibling|``, e.g.
  a cancelled load level of 3e-15 beside levels of 0.6) may move by ``round_off`` of the
  largest sibling;
- NaN equals NaN.

The first differing JSON path (``$.modes[3].frequency_hz``) is reported.
"""

import gzip
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

STORED_DIR = Path(__file__).parent / "data" / "example_results"


def stored_result(name: str) -> Any:
    """The stored result of example ``name`` (file stem of ``examples/<name>.json``)."""
    with gzip.open(STORED_DIR / f"{name}.json.gz", "rt", encoding="utf-8") as stream:
        return json.load(stream)


def stored_names() -> list[str]:
    """Names of every example that has a stored result."""
    return sorted(path.name.removesuffix(".json.gz") for path in STORED_DIR.glob("*.json.gz"))


REL = 1e-6
"""Relative agreement asked of a stored number. Results are stored on one machine and compared
on others, whose CPUs take other vectorised paths through numpy and LLVM (the OpenBLAS kernels
are pinned by ``tests/conftest.py``, :data:`conftest.BLAS_CORE`): measured between two machines
of this workplace, mode frequencies moved by up to 2.9e-7 (pair modes, whose mesh tangent is a
central difference of a force with contact jumps) and 2e-8 (planetary modes), the closed-form
growth rates by 2.5e-9, everything else by under 1e-11."""
ROUND_OFF = 1e-9
"""A number within this fraction of the largest entry of its array (or of its largest sibling
field) is round-off residue, compared to that scale rather than to itself."""
SIBLING_ZERO = 1e-12
"""A field this small beside its largest sibling is a round-off zero (fields of one object may
carry different units, so only a residue this deep is taken for one)."""
ABS = 1e-12
"""Absolute agreement below which a difference is round-off residue whatever the units (a
cancelled moment of 6e-15 N·m against 0, a solver residual of 1.1e-13 against 8.8e-14)."""


def assert_matches_stored(name: str, result: dict[str, Any]) -> None:
    """Fail with the first differing JSON path unless ``result`` equals the stored result.

    ``result`` is the parsed JSON of ``gearvib run examples/<name>.json``; numbers agree to
    :data:`REL` relative with the array-magnitude floor described in the module docstring, or
    to :data:`ABS` absolute.
    """
    difference = first_difference(stored_result(name), result, REL, ABS)
    if difference is not None:
        raise AssertionError(f"example {name}: {difference}")


def first_difference(stored: Any, actual: Any, rel: float, abs_: float = 0.0) -> str | None:
    """Describe the first leaf where ``actual`` departs from ``stored``, or None if none does."""
    return _compare(stored, actual, "$", Tolerance(rel, abs_, min(rel, ROUND_OFF)), None)


@dataclass(frozen=True)
class Tolerance:
    """How far a number may move: ``rel`` relative, ``round_off`` of the scale of its array or
    siblings, or ``abs_``."""

    rel: float
    abs_: float
    round_off: float


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _numeric_array_scale(value: Any) -> float | None:
    """Largest finite magnitude of a list nest whose leaves are all numbers; None otherwise."""
    if _is_number(value):
        return abs(value) if math.isfinite(value) else 0.0
    if not isinstance(value, list):
        return None
    scale = 0.0
    for item in value:
        item_scale = _numeric_array_scale(item)
        if item_scale is None:
            return None
        scale = max(scale, item_scale)
    return scale


def _compare(
    stored: Any, actual: Any, path: str, tol: Tolerance, floor: float | None
) -> str | None:
    if _is_number(stored) and _is_number(actual):
        return _compare_numbers(float(stored), float(actual), path, tol, floor or 0.0)
    if isinstance(stored, dict) and isinstance(actual, dict):
        return _compare_dicts(stored, actual, path, tol)
    if isinstance(stored, list) and isinstance(actual, list):
        return _compare_lists(stored, actual, path, tol, floor)
    if type(stored) is not type(actual) or stored != actual:
        return f"{path}: stored {stored!r}, got {actual!r}"
    return None


def _compare_numbers(
    stored: float, actual: float, path: str, tol: Tolerance, floor: float
) -> str | None:
    if stored == actual or (math.isnan(stored) and math.isnan(actual)):
        return None
    tolerance = max(tol.rel * max(abs(stored), abs(actual)), tol.round_off * floor, tol.abs_)
    if abs(actual - stored) <= tolerance:
        return None
    return f"{path}: stored {stored!r}, got {actual!r} (tolerance {tolerance:.3g})"


def _compare_dicts(
    stored: dict[str, Any], actual: dict[str, Any], path: str, tol: Tolerance
) -> str | None:
    if stored.keys() != actual.keys():
        missing = sorted(stored.keys() - actual.keys())
        extra = sorted(actual.keys() - stored.keys())
        return f"{path}: keys differ (missing {missing}, extra {extra})"
    siblings = [abs(v) for v in stored.values() if _is_number(v) and math.isfinite(v)]
    largest = max(siblings, default=0.0)
    for key, value in stored.items():
        zero = _is_number(value) and abs(value) <= SIBLING_ZERO * largest
        field_floor = largest if zero else None
        difference = _compare(value, actual[key], f"{path}.{key}", tol, field_floor)
        if difference is not None:
            return difference
    return None


def _compare_lists(
    stored: list[Any], actual: list[Any], path: str, tol: Tolerance, floor: float | None
) -> str | None:
    if len(stored) != len(actual):
        return f"{path}: stored length {len(stored)}, got {len(actual)}"
    if floor is None:
        floor = _numeric_array_scale(stored)
    for index, (stored_item, actual_item) in enumerate(zip(stored, actual, strict=True)):
        difference = _compare(stored_item, actual_item, f"{path}[{index}]", tol, floor)
        if difference is not None:
            return difference
    return None
