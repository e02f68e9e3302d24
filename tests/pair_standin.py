"""A stand-in equivalent-stiffness mesh (Eq. 2.18) for testing the pair dynamics alone.

k_m, k_t, b̄, c̄ and an unloaded separation e vary harmonically over the mesh period; the mesh
force is F = k_m ⟨w·q − e⟩₊ at the centre of stiffness and the twist moment k_t γ acts while in
contact, so total contact loss is the only nonlinearity. It offers the PairMesh interface the
dynamics uses (generalized_force, secant/tangent_stiffness, torque_vector, kernel_args) and a
numba kernel.
"""

from dataclasses import dataclass
from math import cos, pi, sin, tan

import numpy as np
from numba import njit

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.involute import pair_geometry
from gearvib.solver.pair.system import (
    MeshCycle,
    PairSystem,
    assemble_pair_system,
    bearing_rows,
    deflection_row,
)


@njit(cache=True)
def standin_kernel(params, q, position):  # type: ignore[no-untyped-def]
    """params = (r_p, r_g, B, ψ, e_p, e_g, k_m0, k_m1, k_t0, k_t1, b0, b1, c1, e1)."""
    r_p, r_g, big_b, psi, e_p, e_g = (
        params[0],
        params[1],
        params[2],
        params[3],
        params[4],
        params[5],
    )
    phase = 2.0 * np.pi * position
    k_m = params[6] * (1.0 + params[7] * np.cos(phase))
    k_t = params[8] * (1.0 + params[9] * np.cos(phase))
    b = params[10] + params[11] * np.sin(phase)
    c_bar = params[12] * np.sin(phase)
    separation = params[13] * np.cos(phase)
    c, s = np.cos(psi), np.sin(psi)
    w = np.zeros(12)
    w[0], w[6] = -s * r_p, -s * r_g
    w[1] = (e_p - c_bar) * c - b * s
    w[7] = (c_bar - e_g) * c - (big_b - b) * s
    w[2], w[8] = c * r_p, c * r_g
    w[3], w[9] = -c, c
    w[5], w[11] = -s, s
    delta = 0.0
    for i in range(12):
        delta += w[i] * q[i]
    delta -= separation
    out = np.zeros(12)
    if delta > 0.0:
        for i in range(12):
            out[i] = k_m * delta * w[i]
        twist = k_t * (q[1] - q[7])
        out[1] += twist
        out[7] -= twist
    return out


@dataclass
class StandinMesh:
    """Equivalent-stiffness stand-in of ``PairMesh``."""

    params: np.ndarray
    mesh_period_rad: float

    @property
    def kernel_args(self) -> tuple[np.ndarray]:
        return (self.params,)

    def generalized_force(self, q: np.ndarray, position: float) -> np.ndarray:
        return standin_kernel(self.params, np.asarray(q, dtype=float), position)

    def contact_matrix(self, position: float) -> np.ndarray:
        """k_m w wᵀ + k_t g gᵀ of Eq. (2.18) at ``position``, as if in contact."""
        p = self.params
        phase = 2 * pi * position
        k_m = p[6] * (1 + p[7] * cos(phase))
        k_t = p[8] * (1 + p[9] * cos(phase))
        w = deflection_row(
            p[0], p[1], p[2], p[3], p[10] + p[11] * sin(phase), p[12] * sin(phase), p[4], p[5]
        )
        twist = np.zeros(12)
        twist[1], twist[7] = 1.0, -1.0
        return k_m * np.outer(w, w) + k_t * np.outer(twist, twist)

    def secant_stiffness(self, q: np.ndarray, position: float) -> np.ndarray:
        in_contact = np.any(self.generalized_force(q, position) != 0)
        return self.contact_matrix(position) * in_contact

    tangent_stiffness = secant_stiffness

    def torque_vector(self, torque_Nm: float) -> np.ndarray:
        r_p, r_g = self.params[0], self.params[1]
        f = np.zeros(12)
        f[2], f[8] = torque_Nm, torque_Nm * r_g / r_p
        return f


def standin_mesh(
    design: GearPairDesign,
    k_m: float = 1.8e9,
    k_m_fluctuation: float = 0.05,
    k_t: float = 4.0e4,
    k_t_fluctuation: float = 0.1,
    c_shuttle_m: float = 1e-3,
    b_shuttle_pitches: float = 0.1,
    separation_m: float = 0.0,
) -> StandinMesh:
    g = pair_geometry(design)
    b0 = g.base_radius_pinion_m * tan(g.operating_pressure_angle_rad)
    params = np.array(
        [
            g.base_radius_pinion_m,
            g.base_radius_gear_m,
            g.line_of_action_length_m,
            g.base_helix_angle_rad,
            design.pinion.center_of_mass_mm * 1e-3,
            design.gear.center_of_mass_mm * 1e-3,
            k_m,
            k_m_fluctuation,
            k_t,
            k_t_fluctuation,
            b0,
            b_shuttle_pitches * g.base_pitch_m,
            c_shuttle_m,
            separation_m,
        ]
    )
    return StandinMesh(params, 2 * pi / design.pinion.teeth)


def bearing_matrix_from_rows(design: GearPairDesign) -> np.ndarray:
    total = np.zeros((12, 12))
    for rows in bearing_rows(design):
        total += rows.rows.T @ np.diag(rows.stiffness) @ rows.rows
    return total


def standin_system(
    design: GearPairDesign, positions: int = 24, **mesh_options: float
) -> PairSystem:
    """The stand-in mesh with its exact static cycle (the mesh is linear while in contact)."""
    mesh = standin_mesh(design, **mesh_options)
    bearings = bearing_matrix_from_rows(design)
    f_t = mesh.torque_vector(design.torque_Nm)
    phases = np.arange(positions) / positions
    q_static, matrices = [], []
    for phase in phases:
        stiffness = mesh.contact_matrix(phase)
        probe = np.zeros(12)
        offset = mesh.generalized_force(probe + 1.0, phase) - stiffness @ (probe + 1.0)
        q = np.linalg.lstsq(stiffness + bearings, f_t - offset, rcond=1e-13)[0]
        q_static.append(q)
        matrices.append(stiffness)
    mean = np.mean(matrices, axis=0)
    cycle = MeshCycle(
        positions=phases,
        q_static=np.array(q_static),
        secant=mean,
        tangent=mean,
        converged=np.ones(positions, dtype=bool),
        residual=np.zeros(positions),
    )
    return assemble_pair_system(design, mesh, standin_kernel, bearings, cycle)


def table_2_1_design(helix_deg: float = 28.08, **changes: object) -> GearPairDesign:
    """The Table 2.1/2.2 pair (given stiffness of docs/readings.md#r2-11), optionally changed."""
    bearings = [
        {"position_mm": -10.0, "k_radial_N_per_m": 1e8, "k_axial_N_per_m": 1e7},
        {"position_mm": 10.0, "k_radial_N_per_m": 1e8, "k_axial_N_per_m": 1e7},
    ]
    body = {
        "face_width_mm": 20.0,
        "bearings": bearings,
        "mass_kg": 3.0,
        "tilting_inertia_kg_m2": 0.008,
        "rotational_inertia_kg_m2": 0.016,
    }
    spec: dict[str, object] = {
        "transverse_module_mm": 3.0,
        "center_distance_mm": 88.9,
        "transverse_operating_pressure_angle_deg": 24.6,
        "base_helix_angle_deg": helix_deg,
        "torque_Nm": 200.0,
        "mesh_stiffness": {"method": "given", "k_c_N_per_mm_per_um": 256.0, "k_b_N_per_um": 4494.0},
        "pinion": {
            **body,
            "teeth": 27,
            "tip_diameter_mm": 84.0,
            "root_diameter_mm": 70.612,
            "transverse_tooth_thickness_mm": 5.2253,
        },
        "gear": {
            **body,
            "teeth": 35,
            "tip_diameter_mm": 104.8,
            "root_diameter_mm": 91.5416,
            "transverse_tooth_thickness_mm": 4.764,
        },
    }
    spec.update(changes)
    return GearPairDesign.model_validate(spec)
