"""Bearings of a gear body from the REXS bearings on its shaft, or the stated defaults.

A bearing belongs to a body when a ``side`` relation has the body's shaft as its ``inner_part``
(a shaft bearing) or ``outer_part`` (a planet bearing on its pin). Its position along the axis
from the gear's mid face is the difference of their axial coordinates (``support_vector``
projected on the gear's ``u_axis_vector``), or of their ``u_coordinate_on_shaft`` values on the
same shaft; without either it is ±b/2. Stiffnesses come from ``radial_stiffness``,
``axial_stiffness`` (zero for a bearing taking no radial or no axial force),
``bending_stiffness`` and gearvib's ``custom_gearvib_rotational_stiffness``; absent or beyond
gearvib's limit they are the defaults of :mod:`gearvib.rexs.estimates`, reported as estimated.
"""

from typing import Any

import numpy as np

from gearvib.rexs.estimates import DEFAULT_BEARING_STIFFNESS_N_PER_M, usable_stiffness
from gearvib.rexs.model import Component, RexsModel
from gearvib.rexs.stages import BEARING_TYPES, shaft_of
from gearvib.rexs.vocabulary import CUSTOM_ROTATION

N_MM_PER_N_M = 1e3


def axial_coordinate(component: Component, axis: Any) -> float | None:
    """``support_vector`` · axis, mm, or None when the component has no position."""
    support = component.value("support_vector")
    if support is None or axis is None or len(support) != 3:
        return None
    return float(np.dot(np.asarray(support, dtype=float), axis))


def gear_axis(gear: Component) -> Any:
    """The gear's unit axis (``u_axis_vector``), or None."""
    axis = gear.value("u_axis_vector")
    if axis is None or len(axis) != 3 or not np.any(axis):
        return None
    vector = np.asarray(axis, dtype=float)
    return vector / np.linalg.norm(vector)


def _position(bearing: Component, gear: Component, same_shaft: bool) -> float | None:
    axis = gear_axis(gear)
    here, there = axial_coordinate(bearing, axis), axial_coordinate(gear, axis)
    if here is not None and there is not None:
        return here - there
    u_bearing = bearing.value("u_coordinate_on_shaft_inner_side")
    u_gear = gear.value("u_coordinate_on_shaft")
    if same_shaft and u_bearing is not None and u_gear is not None:
        return float(u_bearing - u_gear)
    return None


def _stiffness(bearing: Component, attribute: str, warnings: list[str]) -> float:
    value = usable_stiffness(bearing.value(attribute))
    if value is None:
        warnings.append(
            f"{bearing.label} {attribute} {bearing.value(attribute)!r} N/m is absent or beyond "
            f"gearvib's limit: estimated as {DEFAULT_BEARING_STIFFNESS_N_PER_M:g} N/m"
        )
        return DEFAULT_BEARING_STIFFNESS_N_PER_M
    return value


def _bearing(
    bearing: Component, position: float, rotation: float, warnings: list[str]
) -> dict[str, float]:
    axial = 0.0
    if bearing.value("axial_force_absorption") != "no_direction":
        axial = _stiffness(bearing, "axial_stiffness", warnings)
    tilt = usable_stiffness(bearing.value("bending_stiffness"))
    custom_rotation = bearing.value(CUSTOM_ROTATION)
    return {
        "position_mm": position,
        "k_radial_N_per_m": (
            0.0
            if bearing.value("radial_force_absorption") is False
            else _stiffness(bearing, "radial_stiffness", warnings)
        ),
        "k_axial_N_per_m": axial,
        "kappa_tilt_Nm_per_rad": 0.0 if tilt is None else tilt / N_MM_PER_N_M,
        "kappa_rotation_Nm_per_rad": (
            rotation if custom_rotation is None else custom_rotation / N_MM_PER_N_M
        ),
    }


def default_bearings(face_width_mm: float, rotation: float) -> list[dict[str, float]]:
    """Two bearings of the default stiffness at ±b/2."""
    return [
        {
            "position_mm": side * face_width_mm / 2,
            "k_radial_N_per_m": DEFAULT_BEARING_STIFFNESS_N_PER_M,
            "k_axial_N_per_m": DEFAULT_BEARING_STIFFNESS_N_PER_M,
            "kappa_tilt_Nm_per_rad": 0.0,
            "kappa_rotation_Nm_per_rad": rotation,
        }
        for side in (-1, 1)
    ]


def body_bearings(
    model: RexsModel,
    gear: Component,
    shafts: list[Component],
    face_width_mm: float,
    rotation: float,
    warnings: list[str],
) -> list[dict[str, float]]:
    """The (at most two) bearings of the body of ``gear`` on ``shafts`` (its own when empty).

    ``rotation`` is the rotational stiffness of a bearing that gives none, N·m/rad.
    """
    own = shaft_of(model, gear.id)
    shafts = shafts or ([] if own is None else [own])
    found = []
    for shaft in shafts:
        for side in ("inner_part", "outer_part"):
            for bearing_id in model.partners("side", shaft.id, side, "assembly"):
                bearing = model.components[bearing_id]
                if bearing.type in BEARING_TYPES:
                    found.append((bearing, own is not None and shaft.id == own.id))
    positioned = [(b, _position(b, gear, same)) for b, same in found]
    usable = sorted(
        ((b, p) for b, p in positioned if p is not None), key=lambda item: (item[1], item[0].id)
    )
    if not usable:
        warnings.append(
            f"{gear.label}: no positioned bearing in the file; estimated as two bearings of "
            f"{DEFAULT_BEARING_STIFFNESS_N_PER_M:g} N/m at ±b/2"
        )
        return default_bearings(face_width_mm, rotation)
    if len(usable) > 2:
        warnings.append(f"{gear.label}: {len(usable)} bearings; the outermost two are used")
        usable = [usable[0], usable[-1]]
    return [_bearing(b, p, rotation, warnings) for b, p in usable]
