"""Bearing stiffness matrix of the gear pair on rigid shafts, Eqs. (2.11)–(2.14).

Built from the bearing strain energy: a bearing at axial position L (mesh frame) of a body with
mass centre e deflects by d = [θ(L − e) + x] E1 + [φ(e − L) + y] E2 + z E3 and Γ = (φ, θ, β)
(Eqs. 2.11–2.12), with translational stiffness diag(k, k, k^z) and rotational diag(κ, κ, κ^z).
This gives Eq. (2.14) with the correction B₆,₆ = B₁₂,₁₂ = k^Az + k^Bz (docs/readings.md#r2-6). Any
number of bearings per body is summed. SI: N/m, N·m/rad, N/rad.
"""

import numpy as np

from gearvib.schemas.gear_pair import GearBody, GearPairDesign
from gearvib.solver.mesh.involute import MM


def body_bearing_matrix(body: GearBody) -> np.ndarray:
    """6 × 6 bearing matrix of one body in its DOFs (φ, θ, β, x, y, z)."""
    matrix = np.zeros((6, 6))
    for bearing in body.bearings:
        arm = (bearing.position_mm - body.center_of_mass_mm) * MM
        along_loa = np.array([0.0, arm, 0.0, 1.0, 0.0, 0.0])
        across = np.array([-arm, 0.0, 0.0, 0.0, 1.0, 0.0])
        axial = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 1.0])
        matrix += bearing.k_radial_N_per_m * (
            np.outer(along_loa, along_loa) + np.outer(across, across)
        )
        matrix += bearing.k_axial_N_per_m * np.outer(axial, axial)
        matrix[0, 0] += bearing.kappa_tilt_Nm_per_rad
        matrix[1, 1] += bearing.kappa_tilt_Nm_per_rad
        matrix[2, 2] += bearing.kappa_rotation_Nm_per_rad
    return matrix


def bearing_matrix(design: GearPairDesign) -> np.ndarray:
    """12 × 12 bearing matrix B of Eq. (2.13)/(2.14) in the DOF order of Eq. (2.8)."""
    matrix = np.zeros((12, 12))
    matrix[:6, :6] = body_bearing_matrix(design.pinion)
    matrix[6:, 6:] = body_bearing_matrix(design.gear)
    return matrix
