"""REXS units: conversion of a value from the unit a file declares to the schema's unit.

Only units of one dimension convert into each other; the factors are to SI.
"""

from math import pi

from gearvib.rexs.errors import RexsError

_UNITS: dict[str, tuple[str, float]] = {
    "mm": ("length", 1e-3),
    "mum": ("length", 1e-6),
    "m": ("length", 1.0),
    "deg": ("angle", pi / 180),
    "°": ("angle", pi / 180),
    "rad": ("angle", 1.0),
    "N / m": ("translational stiffness", 1.0),
    "N / mm": ("translational stiffness", 1e3),
    "N / mum": ("translational stiffness", 1e6),
    "N mm / rad": ("rotational stiffness", 1e-3),
    "N m / rad": ("rotational stiffness", 1.0),
    "N": ("force", 1.0),
    "kN": ("force", 1e3),
    "N m": ("torque", 1.0),
    "N mm": ("torque", 1e-3),
    "N / mm^2": ("stress", 1e6),
    "MPa": ("stress", 1e6),
    "Pa": ("stress", 1.0),
    "kg": ("mass", 1.0),
    "mg": ("mass", 1e-6),
    "kg m^2": ("inertia", 1.0),
    "kg / dm^3": ("density", 1e3),
    "1 / min": ("speed", 2 * pi / 60),
    "rad / s": ("speed", 1.0),
    "W": ("power", 1.0),
    "kW": ("power", 1e3),
}


def convert(value: float, declared: str, schema_unit: str, element: str) -> float:
    """``value`` in ``declared`` units, in ``schema_unit``; RexsError naming ``element`` when the
    declared unit is of another dimension."""
    if declared == schema_unit:
        return value
    source, target = _UNITS.get(declared), _UNITS.get(schema_unit)
    if source is None or target is None or source[0] != target[0]:
        raise RexsError(
            element, f"unit {declared!r} does not fit the schema's unit {schema_unit!r}"
        )
    return value * source[1] / target[1]
