"""The p = 4 helical set of the nonlinear planetary tests, a steady state started from the
linear solution and the deviation of the contact meshes' mean Jacobian from the linear springs,
shared by the nonlinear planetary, phasing and analysis tests."""

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from gearvib.solver.mesh.grid_force import grid_force_kernel
from gearvib.solver.planetary.nonlinear import (
    LinearSolution,
    NonlinearSetup,
    NonlinearSteadyState,
    blocked_force_harmonics,
    linear_solution,
    mesh_force_vector,
    run_to_steady_state,
    static_state,
)

HARMONICS = 31
DESIGN = Path(__file__).resolve().parent / "data" / "planetary_nonlinear_p4.json"


def nonlinear_design(nearly_constant: bool) -> dict[str, Any]:
    """tests/data/planetary_nonlinear_p4.json: the geometry-p4 example with the linear model on
    tangent means, a ring and carrier held by finite rotation springs and a ring of realistic
    inertia (highest mode about 75 kHz).

    ``nearly_constant``: face width 1.01 axial pitches (ε_β = 1.01: the contact length varies by
    about 1 %, so the parametric term k_m(τ) (q − q̄) the linear model leaves out is small) and a
    0.5 µm tip relief the only modification (every segment stays in contact).
    """
    design: dict[str, Any] = json.loads(DESIGN.read_text())
    if nearly_constant:
        width = 1.01 * math.pi * design["normal_module_mm"] / math.sin(math.radians(30.0))
        for gear in ("sun", "planet"):
            design[gear]["face_width_mm"] = width
            design[gear]["micro_geometry"] = {"tip_relief": {"amount_um": 0.5, "length_mm": 1.0}}
    return design


def steady_from_linear(
    setup: NonlinearSetup, f: float
) -> tuple[NonlinearSteadyState, LinearSolution, int]:
    """The steady state at mesh frequency ``f`` started from the linear solution (31 harmonics),
    the linear solution and the steps per mesh cycle."""
    steps = setup.steps_per_cycle(f)
    q_static = static_state(setup, steps)
    forces = blocked_force_harmonics(setup, q_static, steps, HARMONICS)
    linear = linear_solution(setup, q_static, forces, f)
    start = np.zeros(1)
    steady = run_to_steady_state(setup, linear.history(start)[0], linear.velocity(start, f)[0], f)
    return steady, linear, steps


def mean_jacobian_deviation(setup: NonlinearSetup, f: float = 1000.0) -> float:
    """Largest entry of (cycle-mean Jacobian of the 2p contact meshes at the static state, central
    differences of 1 nm / 1 nm-equivalent rotations over 32 positions) − Σ k δᵀδ + κ γᵀγ of the
    linear model, over the largest entry of the latter, both weighted by the length scales."""
    steps = setup.steps_per_cycle(f)
    args = setup.grid_args(steps)
    q_static = static_state(setup, steps)
    positions = np.arange(32) / 32
    n = setup.dof_count
    scale = setup.length_scale
    jacobian = np.zeros((n, n))
    for k in range(n):
        step = np.zeros(n)
        step[k] = 1e-9 / scale[k]
        for t in positions:
            plus = mesh_force_vector(setup, q_static + step, float(t), grid_force_kernel, args)[0]
            minus = mesh_force_vector(setup, q_static - step, float(t), grid_force_kernel, args)[0]
            jacobian[:, k] += (plus - minus) / (2 * step[k]) / positions.size
    frozen = setup.couplings.frozen_matrix(n)
    weighted = (jacobian - frozen) * scale[:, None] * scale[None, :]
    reference = np.abs(frozen * scale[:, None] * scale[None, :]).max()
    return float(np.abs(weighted).max() / reference)
