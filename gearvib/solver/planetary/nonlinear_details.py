"""Time histories and segment states of a nonlinear steady window at a detail frequency (7.2.3).

Over the recorded window (the last ``record_cycles`` mesh cycles, samples at mesh positions
k / samples_per_cycle): each mesh's approach δ_j q at its centre of stiffness (the DTE, static part
included) and normal force F_j, and the six coordinates of sun, ring and carrier (Eq. 5.16, {E},
static part included). :func:`mesh_segment_states` evaluates each mesh's Chapter 2 contact-line
model at its pair coordinates (q̂_θp = t, q̂_xg = (d + Ā_p t)/cos ψ,
:mod:`gearvib.solver.planetary.nonlinear_meshes`) and its own position τ + φ_j, for the dynamic
contact pattern (largest line load per cell over the window, as for a gear pair).
"""

from typing import Any

import numpy as np

from gearvib.solver.mesh.force import MeshState
from gearvib.solver.planetary.model import BODY_NAMES_CENTRAL, DOF_NAMES
from gearvib.solver.planetary.nonlinear import NonlinearSetup
from gearvib.solver.planetary.nonlinear_loads import mesh_load_histories

MICRO = 1e6
MAX_PATTERN_SAMPLES = 128
UNITS = {"phi": "urad", "theta": "urad", "beta": "urad", "x": "um", "y": "um", "z": "um"}


def window_phases(setup: NonlinearSetup, q: np.ndarray) -> np.ndarray:
    """Mesh position of every sample of the window, mesh cycles from its start."""
    return np.arange(q.shape[0]) / setup.settings.samples_per_cycle


def detail_histories(setup: NonlinearSetup, q: np.ndarray, steps: int) -> dict[str, Any]:
    """``phase_cycles``, per mesh ``dte_um`` and ``mesh_force_N`` [mesh][sample], and
    ``members`` (sun, ring, carrier → ``x_um`` … ``beta_urad`` per sample)."""
    loads = mesh_load_histories(setup, q, steps)
    return {
        "phase_cycles": window_phases(setup, q).tolist(),
        "dte_um": ((q @ setup.delta_rows.T).T * MICRO).tolist(),
        "mesh_force_N": loads[:, 0, :].T.tolist(),
        "members": {
            member: {
                f"{dof}_{UNITS[dof]}": (q[:, 6 * b + k] * MICRO).tolist()
                for k, dof in enumerate(DOF_NAMES)
            }
            for b, member in enumerate(BODY_NAMES_CENTRAL)
        },
    }


def mesh_segment_states(setup: NonlinearSetup, q: np.ndarray) -> list[list[MeshState]]:
    """Per mesh, the contact-line model's states along the window (at most MAX_PATTERN_SAMPLES
    samples, evenly strided)."""
    c = setup.couplings
    stride = max(1, q.shape[0] // MAX_PATTERN_SAMPLES)
    chosen = q[::stride]
    positions = window_phases(setup, q)[::stride]
    delta, tilt = c.dense_rows(setup.dof_count)
    out = []
    for j, pair in enumerate(c.pairs):
        d, t = chosen @ delta[j], chosen @ tilt[j]
        states = []
        for dj, tj, position in zip(d, t, positions):
            pair_q = np.zeros(12)
            pair_q[1] = tj
            pair_q[9] = (dj + c.arm_m[j] * tj) / c.cos_psi[j]
            states.append(pair.state(pair_q, float((position + c.phases_cycles[j]) % 1.0)))
        out.append(states)
    return out
