"""Build the equations of motion of a gear-pair design on the Chapter 2 mesh model.

The mesh is :class:`~gearvib.solver.mesh.force.PairMesh` with its numba force kernel; the static
solution over one mesh cycle (Eq. 3.18) is solved position by position with continuation, and
the cycle means of the secant (Eq. 2.9) and tangent (∂g/∂q) mesh matrices give K_m
(Section 3.3.2).
"""

import numpy as np

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.bearings import bearing_matrix
from gearvib.solver.mesh.force import PairMesh, generalized_force_kernel
from gearvib.solver.mesh.static_solution import solve_static
from gearvib.solver.pair.system import MeshCycle, PairSystem, assemble_pair_system

DEFAULT_POSITIONS = 24
DEFAULT_SEGMENTS = 40


def solve_mesh_cycle(
    mesh: PairMesh, bearings: np.ndarray, torque_Nm: float, positions: int = DEFAULT_POSITIONS
) -> MeshCycle:
    """Static solutions at ``positions`` equally spaced mesh phases and the mean mesh matrices."""
    phases = np.arange(positions) / positions
    q_static, secant, tangent, converged, residual = [], [], [], [], []
    weights = None
    for phase in phases:
        solution = solve_static(mesh, bearings, torque_Nm, float(phase), initial_weights=weights)
        weights = solution.weights
        q_static.append(solution.q)
        secant.append(mesh.secant_stiffness(solution.q, float(phase)))
        tangent.append(mesh.tangent_stiffness(solution.q, float(phase)))
        converged.append(solution.converged)
        residual.append(solution.residual)
    return MeshCycle(
        positions=phases,
        q_static=np.array(q_static),
        secant=np.mean(secant, axis=0),
        tangent=np.mean(tangent, axis=0),
        converged=np.array(converged),
        residual=np.array(residual),
    )


def build_pair_system(
    design: GearPairDesign,
    segments_per_line: int = DEFAULT_SEGMENTS,
    positions: int = DEFAULT_POSITIONS,
) -> PairSystem:
    """The :class:`PairSystem` of ``design`` at its operating torque."""
    mesh = PairMesh.from_design(design, segments_per_line=segments_per_line)
    bearings = bearing_matrix(design)
    cycle = solve_mesh_cycle(mesh, bearings, design.torque_Nm, positions)
    return assemble_pair_system(design, mesh, generalized_force_kernel, bearings, cycle)
