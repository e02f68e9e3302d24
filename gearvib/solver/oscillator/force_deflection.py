"""Mesh force versus rigid-body transmission error, the Chapter 4 input (c) from the Chapter 2 mesh.

The gears only rotate: x = β_p r_p + β_g r_g is the transmission error along the transverse line
of action (m); every contact point then approaches by x cos ψ − h cos ψ (Eq. 2.1), and the mesh
force along the line of action is F cos ψ (Eq. 2.5). ``unloaded_deflection_m`` is the x at which
the first point touches (the smallest separation h on the contact lines at that phase).
"""

from dataclasses import dataclass

import numpy as np

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.force import PairMesh


@dataclass(frozen=True)
class ForceDeflectionTable:
    """force_N[i, j] at deflection_m[i] and phase phases[j] (mesh periods), SI."""

    deflection_m: np.ndarray
    phases: np.ndarray
    force_N: np.ndarray
    unloaded_deflection_m: np.ndarray
    equivalent_mass_kg: float


def force_deflection_table(
    design: GearPairDesign,
    deflection_m: np.ndarray,
    phases: np.ndarray,
    segments_per_line: int = 40,
) -> ForceDeflectionTable:
    """Tabulate the line-of-action mesh force of ``design`` for rotation-only deflections."""
    mesh = PairMesh.from_design(design, segments_per_line)
    deflection_m, phases = np.asarray(deflection_m, float), np.asarray(phases, float)
    r_p = mesh.frame.base_radius_pinion_m
    force = np.zeros((deflection_m.size, phases.size))
    unloaded = np.zeros(phases.size)
    for j, phase in enumerate(phases):
        system = mesh.position_system(float(phase))
        unloaded[j] = float(system.separation_m[system.length_m > 0].min())
        for i, x in enumerate(deflection_m):
            q = np.zeros(12)
            q[2] = x / r_p
            force[i, j] = -mesh.generalized_force(q, float(phase))[3]
    i_p = design.pinion.rotational_inertia_kg_m2
    i_g = design.gear.rotational_inertia_kg_m2
    r_g = mesh.frame.base_radius_gear_m
    return ForceDeflectionTable(
        deflection_m=deflection_m,
        phases=phases,
        force_N=force,
        unloaded_deflection_m=unloaded,
        equivalent_mass_kg=i_p * i_g / (i_p * r_g**2 + i_g * r_p**2),
    )
