"""Chapter 4 input (c): the contact oscillator of a gear pair from its Chapter 2 mesh model.

Section 4.2.1: x = θ_p r_p + θ_g r_g (rotation-only transmission error along the transverse line
of action, base radii), m = I_p I_g/(I_p r_g² + I_g r_p²), constant load F = T_p/r_p, and
f(x, t) the line-of-action mesh force of :func:`force_deflection_table`. The table is then
expanded by :func:`expand_force_table` (Eqs. (4.3)–(4.14)) with the mesh's own unloaded
deflection g(t) (the x where the first point touches), and the damping is given as the ratio μ,
so c = 2μmω_n once ω_n = √(β₁,₀/m) is known.

Grid choice (documented, not tuned per case):

* phases: ``phase_samples`` equally spaced fractions of one mesh period, j/N;
* deflections: ``deflection_samples`` equally spaced points from min g(t) − 2 % of the span
  (so every phase has an unloaded sample, f = 0) up to the larger of the deflection where the
  period-mean force reaches ``load_multiple``·F and x_m + 1.2·d, which covers the widest
  expansion window (x_m ± d). x_m and d for that bound come from a 33-point preliminary table.
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.involute import pair_geometry
from gearvib.solver.oscillator.force_deflection import ForceDeflectionTable, force_deflection_table
from gearvib.solver.oscillator.force_expansion import ForceExpansion, expand_force_table

LOAD_MULTIPLE = 3.0
WINDOW_MARGIN = 1.2
LOWER_MARGIN = 0.02
PRELIMINARY_SAMPLES = 33


@dataclass(frozen=True)
class GearOscillator:
    """The expansion of a gear pair's force-deflection table and what it was built from (SI)."""

    expansion: ForceExpansion
    table: ForceDeflectionTable
    applied_force_N: float
    damping_N_s_per_m: float


def applied_mesh_force(design: GearPairDesign) -> float:
    """F = T_p / r_p with r_p the pinion base radius, N (Section 4.2.1)."""
    return design.torque_Nm / pair_geometry(design).base_radius_pinion_m


def _crossing(x: np.ndarray, mean_force: np.ndarray, level: float) -> float:
    """The deflection where the (ascending) period-mean force first reaches ``level``."""
    k = int(np.argmax(mean_force >= level))
    return float(
        x[k - 1]
        + (x[k] - x[k - 1]) * (level - mean_force[k - 1]) / (mean_force[k] - mean_force[k - 1])
    )


def deflection_grid(
    design: GearPairDesign, phases: np.ndarray, samples: int, segments_per_line: int = 40
) -> np.ndarray:
    """The deflection grid described in the module docstring, m."""
    load = applied_mesh_force(design)
    unloaded = force_deflection_table(
        design, np.zeros(1), phases, segments_per_line
    ).unloaded_deflection_m
    low, high = float(unloaded.min()), float(unloaded.max())
    span = max(high - low, 1e-6)
    while True:
        x = np.linspace(low, high + span, PRELIMINARY_SAMPLES)
        mean_force = force_deflection_table(design, x, phases, segments_per_line).force_N.mean(
            axis=1
        )
        if mean_force[-1] >= LOAD_MULTIPLE * load:
            break
        span *= 2.0
    x_m = _crossing(x, mean_force, load)
    d = x_m - float(unloaded.mean())
    top = max(_crossing(x, mean_force, LOAD_MULTIPLE * load), x_m + WINDOW_MARGIN * d)
    bottom = low - LOWER_MARGIN * (top - low)
    return np.linspace(bottom, top, samples)


def gear_oscillator(
    design: GearPairDesign,
    damping_ratio: float,
    *,
    phase_samples: int = 32,
    deflection_samples: int = 161,
    window_fraction: float = 0.5,
    fit_degree: int = 5,
    segments_per_line: int = 40,
) -> GearOscillator:
    """Tabulate f(x, t) of ``design`` and expand it; μ = ``damping_ratio``.

    Raises :class:`~gearvib.solver.oscillator.force_expansion.ExpansionError` if the table cannot be
    expanded (its ``field`` then names a table quantity, not a design field).
    """
    phases = np.arange(phase_samples) / phase_samples
    x = deflection_grid(design, phases, deflection_samples, segments_per_line)
    table = force_deflection_table(design, x, phases, segments_per_line)
    load = applied_mesh_force(design)
    expansion = expand_force_table(
        table.deflection_m,
        table.phases,
        table.force_N,
        np.array(load),
        table.equivalent_mass_kg,
        1.0,
        window_fraction=window_fraction,
        fit_degree=fit_degree,
        unloaded_deflection_m=table.unloaded_deflection_m,
    )
    damping = 2.0 * damping_ratio * table.equivalent_mass_kg * expansion.omega_n_rad_per_s
    parameters = dataclasses.replace(expansion.parameters, mu=damping_ratio)
    return GearOscillator(
        expansion=dataclasses.replace(expansion, parameters=parameters),
        table=table,
        applied_force_N=load,
        damping_N_s_per_m=damping,
    )
