"""The p = 4 helical set of the nonlinear planetary tests and a steady state started from the
linear solution, shared by the nonlinear planetary and phasing tests."""

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from gearvib.solver.planetary.nonlinear import (
    LinearSolution,
    NonlinearSetup,
    NonlinearSteadyState,
    blocked_force_harmonics,
    linear_solution,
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
