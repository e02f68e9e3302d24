"""Input rules of gear-pair designs: the pair meshes (Section 2.2.1), the faces overlap, the
modifications leave tooth, the stiffness data give a positive mesh stiffness, and the bearings
and the mesh hold every rigid-body motion (Chapter 3). Each raises InputRuleError naming the field.
"""

import numpy as np

from gearvib.errors import InputRuleError
from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.contact_lines import face_overlap_m
from gearvib.solver.mesh.involute import meshing_violations, pair_geometry
from gearvib.solver.mesh.stiffness_estimate import mesh_stiffness_constants
from gearvib.solver.mesh.surface_modifications import (
    flank_ranges,
    max_removal_m,
    tip_normal_thickness_m,
)
from gearvib.solver.pair.modes import unconstrained_modes
from gearvib.solver.pair.system import DOF_NAMES, PairSystem

UM = 1e6

_DOF_FIELD = {
    0: "kappa_tilt_Nm_per_rad",
    1: "kappa_tilt_Nm_per_rad",
    2: "kappa_rotation_Nm_per_rad",
    3: "k_radial_N_per_m",
    4: "k_radial_N_per_m",
    5: "k_axial_N_per_m",
}


def check_pair(design: GearPairDesign, options: object = None) -> None:
    """Reject a pair whose geometry is inconsistent or that does not mesh."""
    try:
        geometry = pair_geometry(design)
    except ValueError as error:
        raise InputRuleError(("design", "center_distance_mm"), str(error)) from error
    problems = meshing_violations(geometry)
    if problems:
        loc, message = problems[0]
        raise InputRuleError(("design", *loc), message)


def check_mesh_design(
    design: GearPairDesign, location: tuple[str | int, ...] = ("design",)
) -> None:
    """Reject pairs that do not mesh, faces that do not overlap, modifications deeper than the
    tooth and stiffness data that give non-positive stiffness (InputRuleError naming the field)."""
    check_pair(design)
    c_lo, c_hi = face_overlap_m(design)
    if c_hi <= c_lo:
        raise InputRuleError(
            (*location, "gear", "face_offset_mm"), "the pinion and gear faces do not overlap"
        )
    geometry = pair_geometry(design)
    for name, body, flank, base_radius in zip(
        ("pinion", "gear"),
        (design.pinion, design.gear),
        flank_ranges(design, geometry),
        (geometry.base_radius_pinion_m, geometry.base_radius_gear_m),
    ):
        if not body.modifications:
            continue
        half_tip = 0.5 * tip_normal_thickness_m(
            body, base_radius, geometry.module_m, geometry.base_helix_angle_rad
        )
        removal = max_removal_m(body, flank, base_radius)
        if removal >= half_tip:
            deepest = int(np.argmax([abs(mod.amount_um) for mod in body.modifications]))
            raise InputRuleError(
                (*location, name, "modifications", deepest, "amount_um"),
                f"modifications remove {removal * UM:.1f} µm, deeper than half the tip tooth "
                f"thickness ({half_tip * UM:.1f} µm)",
            )
    try:
        constants = mesh_stiffness_constants(design, geometry)
    except ValueError as error:
        raise InputRuleError((*location, "mesh_stiffness", "ste_um"), str(error)) from error
    if not (constants.k_c_N_per_m2 > 0 and constants.k_b_N_per_m > 0):
        raise InputRuleError((*location, "mesh_stiffness"), "the mesh stiffness must be positive")


def check_constrained(system: PairSystem, remove_rigid_body_rotation: bool) -> None:
    """No rigid-body mode of the pair's equations of motion except the driveline rotation when it
    is removed (``options.remove_rigid_body_rotation``)."""
    free = unconstrained_modes(system, remove_rigid_body_rotation)
    if free.shape[1] == 0:
        return
    dof = int(np.argmax(np.abs(free[:, 0])))
    body = "pinion" if dof < 6 else "gear"
    if dof % 6 == 2 and not remove_rigid_body_rotation:
        raise InputRuleError(
            ("options", "remove_rigid_body_rotation"),
            "the driveline rotation is unconstrained (no rotational bearing stiffness): set "
            "remove_rigid_body_rotation or give kappa_rotation_Nm_per_rad",
        )
    raise InputRuleError(
        ("design", body, "bearings", 0, _DOF_FIELD[dof % 6]),
        f"the {body} has an unconstrained rigid-body mode in {DOF_NAMES[dof]}: the bearings and "
        "the mesh do not hold it",
    )
