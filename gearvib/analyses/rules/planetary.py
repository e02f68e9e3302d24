"""Input rules of planetary designs (Chapters 5 and 6): the ring side meets the sun side at the
carrier radius, planets can be assembled (Z_s + Z_r)(ψ_i − ψ_1)/360° ∈ ℤ, neighbouring planets do
not collide, and the bearings and meshes hold every body. ``at`` locates a design of a sweep
(``options.sweep.values[k]``); each rule raises InputRuleError naming the field.
"""

import numpy as np

from gearvib.analyses.planetary_geometry import planetary_geometry_result
from gearvib.errors import InputRuleError
from gearvib.schemas.planetary import PlanetaryDesign
from gearvib.solver.planetary.mass import body_mass_diagonal
from gearvib.solver.planetary.model import DOF_NAMES, PlanetaryModel, planetary_model
from gearvib.solver.planetary.modes import rigid_mask
from gearvib.solver.planetary.stiffness import stiffness_matrix

Loc = tuple[str | int, ...]


def fail(sweep_loc: Loc, field: Loc, message: str) -> None:
    """InputRuleError at ``field``, or at the sweep value ``sweep_loc`` naming the field."""
    if sweep_loc:
        raise InputRuleError(sweep_loc, f"{'.'.join(map(str, field))}: {message}")
    raise InputRuleError(field, message)


_ASSEMBLY_FIELD: dict[str, Loc] = {
    "equal": ("design", "planet_count"),
    "diametrically-opposed": ("design", "planet_spacing"),
}


def check_planetary_geometry(design: PlanetaryDesign, at: Loc = ()) -> None:
    """The ring side meets the sun side at the carrier radius, every planet can be assembled and
    neighbouring planets' tips clear each other."""
    geometry = planetary_geometry_result(design)
    if abs(geometry.ring_side_center_distance_mm / geometry.carrier_radius_mm - 1) > 1e-3:
        fail(
            at,
            ("design", "ring", "base_radius_mm"),
            "rule: (r_r - r_p)/cos(Φ_rp) must equal the sun-side centre "
            "distance (r_s + r_p)/cos(Φ_sp)",
        )
    for planet in geometry.assembly.planets:
        if not planet.assemblable:
            field = _ASSEMBLY_FIELD.get(
                design.planet_spacing, ("design", "planet_angles_deg", planet.planet - 1)
            )
            fail(
                at,
                field,
                f"rule: (Z_s + Z_r)·(ψ_i − ψ_1)/360° must be an integer; planet {planet.planet} at "
                f"{planet.angle_deg:.3f}° cannot be assembled (nearest "
                f"{planet.nearest_angle_deg:.3f}°)",
            )
    if geometry.min_planet_tip_clearance_mm <= 0:
        field = (
            ("design", "planet_tip_diameter_mm")
            if design.planet_tip_diameter_mm
            else ("design", "planet_count")
        )
        fail(
            at,
            field,
            "rule: adjacent planets collide (tip circles of "
            f"{geometry.planet_tip_diameter_mm:.2f} mm overlap)",
        )


def check_constrained(model: PlanetaryModel, at: Loc = ()) -> None:
    """No unconstrained rigid-body mode: the bearings and meshes hold every body."""
    scale = 1 / np.sqrt(body_mass_diagonal(model))
    lam, vec = np.linalg.eigh(stiffness_matrix(model) * scale[:, None] * scale[None, :])
    rigid = rigid_mask(lam)
    if rigid.any():
        energy = (vec[:, rigid] ** 2).sum(axis=1).reshape(-1, 6)
        b, dof = np.unravel_index(int(np.argmax(energy)), energy.shape)
        share = energy.sum(axis=1) / energy.sum()
        moving = ", ".join(body.name for body, e in zip(model.bodies, share) if e > 0.01)
        body = model.bodies[int(b)]
        name = "planet" if body.name.startswith("planet") else body.name
        fail(
            at,
            ("design", name, "bearings"),
            f"rule: the set has {int(rigid.sum())} unconstrained rigid-body mode(s), mostly "
            f"{body.name} {DOF_NAMES[int(dof)]} (moving: {moving}); add bearing stiffness or set "
            "options.allow_rigid_body_modes",
        )


def check_planetary_set(design: PlanetaryDesign) -> None:
    """Every rule of a planetary set: geometry, assembly, collisions, constraints."""
    check_planetary_geometry(design)
    check_constrained(planetary_model(design))
