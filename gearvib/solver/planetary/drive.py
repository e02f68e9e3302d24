"""The driving member of a planetary set with the ring fixed: applied torques and member speeds.

Kinematics (ring fixed, speeds in the ground frame). Every mesh passes one tooth per tooth of the
member relative to the carrier, so the mesh frequency is

    f_m = Z_r n_c = Z_s (n_s − n_c),   n_s = n_c (1 + Z_r/Z_s),

the same relation whichever member drives (n in rev/s; the Willis relation with n_r = 0, as in
``gyroscopic.speed_ratios``). Only which member's speed is the input changes.

Statics. A planet's two mesh forces balance its torque (equal planet base radius), so the mesh
normal force F of every planet gives the sun the torque p F r_s, the ring p F r_r and the carrier,
through the planet bearings, −p F (r_s + r_r) (base radii r; the tangential bearing force times
the centre distance a, with a cos Φ_sp = r_s + r_p and a cos Φ_rp = r_r − r_p). The sun torque T_s
therefore fixes F, and the carrier carries −(1 + r_r/r_s) T_s.

* ``sun`` input: T_s on the sun's rotation β_s; ring and carrier held by their bearings' rotation
  springs (the carrier's is the output shaft).
* ``carrier`` input: T_c = −(1 + r_r/r_s) T_s on the carrier's β_c and the output's load torque T_s
  on the sun's β_s (constant, so the meshes transmit T_s whatever the sun's own rotation springs);
  the ring held by its bearings. The kinematic motion (sun and carrier turning at the ratio above,
  ring still) takes no net work from the two torques, so the carrier's rotation springs carry no
  mean torque and the mean mesh loads equal those of the sun input with the same T_s.

Without speed-dependent terms the two inputs give the same vibration about their static states;
the input decides the member speeds a mesh frequency stands for and the torque path. Units SI.
"""

from typing import Literal

import numpy as np

from gearvib.solver.planetary.model import CARRIER, SUN, PlanetaryModel

InputMember = Literal["sun", "carrier"]
BETA = 2
"""Rotation β about E3 within a body's six coordinates (φ, θ, β, x, y, z)."""


def carrier_torque_ratio(model: PlanetaryModel) -> float:
    """T_c / T_s = −(1 + r_r/r_s) (module docstring), base radii of ``model``."""
    return -(1.0 + model.ring_base_radius_m / model.sun_base_radius_m)


def applied_torque(
    model: PlanetaryModel, sun_torque_Nm: float, input_member: InputMember
) -> np.ndarray:
    """The constant generalized force f (n,) of the input (module docstring), N·m."""
    torque = np.zeros(model.dof_count)
    torque[6 * SUN + BETA] = sun_torque_Nm
    if input_member == "carrier":
        torque[6 * CARRIER + BETA] = carrier_torque_ratio(model) * sun_torque_Nm
    return torque


def member_speeds_rpm(
    mesh_frequency_Hz: float, sun_teeth: int, ring_teeth: int
) -> dict[str, float]:
    """Sun and carrier speeds (rpm, ring fixed) at mesh frequency ``mesh_frequency_Hz`` (Hz)."""
    carrier = mesh_frequency_Hz / ring_teeth
    return {
        "sun_speed_rpm": 60.0 * carrier * (1.0 + ring_teeth / sun_teeth),
        "carrier_speed_rpm": 60.0 * carrier,
    }
