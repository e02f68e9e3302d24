"""Nonlinear mesh-frequency sweeps of a planetary set and their per-point metrics (7.2.3).

A sweep runs its frequencies in order and starts every point from the state the previous one
ended in (speed-up ascending, speed-down descending), so it stays on its branch where the
response is multi-valued; its first point starts from the linear solution. The ``linear`` points
are the frequency-domain solution for the blocked mesh forces
(:func:`gearvib.solver.planetary.nonlinear.linear_solution`) at the same frequencies; their
contact-loss fraction is that of the contact meshes evaluated along the linear motion.

Per point: the member speeds the mesh frequency stands for (ring fixed,
:func:`gearvib.solver.planetary.drive.member_speeds_rpm`); RMS DTE (approach at each mesh's centre
of stiffness, mean removed) and total contact-loss fraction per mesh, sun-planet meshes first;
body motions, bearing and mesh loads and mesh spectra
(:func:`gearvib.solver.planetary.nonlinear_motions.point_dynamics`); steady-state flag, residual
and cycles;
the mode-type shares of the response (:func:`nonlinear_loads.mode_type_shares`) and the fields
of the caller's rule check (the largest cancelled net load relative to the surviving ones, the
per-harmonic net loads and mode-type shares), given the steady window (one cycle of the linear
solution for the linear points).
"""

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from gearvib.solver.planetary.drive import member_speeds_rpm
from gearvib.solver.planetary.nonlinear import (
    NonlinearSetup,
    NonlinearSteadyState,
    blocked_force_harmonics,
    linear_solution,
    rms_dte_m,
    run_to_steady_state,
    static_state,
)
from gearvib.solver.planetary.nonlinear_loads import mesh_load_histories, mode_type_shares
from gearvib.solver.planetary.nonlinear_motions import point_dynamics

LINEAR_HARMONICS = 31
RuleCheck = Callable[[NonlinearSetup, np.ndarray, int, int, bool], dict[str, Any]]
"""(setup, steady q window, steps per cycle, cycles in the window, linear point) → the point's
rule-check fields."""
UNCHECKED = {"max_cancellation_ratio": None}
SteadyHook = Callable[[int, float, NonlinearSteadyState], None]
"""(index in the sweep, mesh frequency, steady state): called at every nonlinear point."""


def _common(
    setup: NonlinearSetup, f: float, sweep: str, q: np.ndarray, steps: int, cycles: int
) -> dict[str, Any]:
    """The fields every point has from its window ``q`` of ``cycles`` mesh cycles."""
    return {
        "mesh_frequency_Hz": float(f),
        "sweep": sweep,
        **member_speeds_rpm(f, setup.sun_teeth, setup.ring_teeth),
        "rms_dte_um": (rms_dte_m(setup, q) * 1e6).tolist(),
        **point_dynamics(setup, q, steps, cycles),
        "mode_type_participation": mode_type_shares(setup, q),
    }


def _linear(
    setup: NonlinearSetup, f: float, blocked: dict[int, tuple[np.ndarray, np.ndarray]]
) -> Any:
    """The linear solution at ``f``; ``blocked`` keeps the static state and blocked-force
    harmonics of each step count already met (they do not depend on the frequency)."""
    steps = setup.steps_per_cycle(f)
    if steps not in blocked:
        q_static = static_state(setup, steps)
        blocked[steps] = q_static, blocked_force_harmonics(setup, q_static, steps, LINEAR_HARMONICS)
    return linear_solution(setup, *blocked[steps], f)


def linear_points(
    setup: NonlinearSetup, frequencies_Hz: Sequence[float], rule_check: RuleCheck | None = None
) -> list[dict[str, Any]]:
    """The linear frequency-domain points (sweep ``linear``)."""
    samples = setup.settings.samples_per_cycle
    positions = np.arange(samples) / samples
    points = []
    blocked: dict[int, tuple[np.ndarray, np.ndarray]] = {}
    for f in frequencies_Hz:
        q = _linear(setup, f, blocked).history(positions)
        steps = setup.steps_per_cycle(f)
        force = mesh_load_histories(setup, q, steps)[:, 0, :]
        points.append(
            {
                **_common(setup, f, "linear", q, steps, 1),
                "contact_loss_fraction": (force <= 0.0).mean(axis=0).tolist(),
                "steady_state": True,
                "periodicity_residual": 0.0,
                "cycles": 0,
                **(UNCHECKED if rule_check is None else rule_check(setup, q, steps, 1, True)),
            }
        )
    return points


def sweep(
    setup: NonlinearSetup,
    frequencies_Hz: Sequence[float],
    direction: str,
    rule_check: RuleCheck | None = None,
    progress: Callable[[float, str], None] | None = None,
    on_steady: SteadyHook | None = None,
) -> list[dict[str, Any]]:
    """Nonlinear points over ``frequencies_Hz`` in the given order, carrying the state;
    ``rule_check`` gives each point's rule-check fields (None: ``max_cancellation_ratio`` null);
    ``on_steady`` sees every point's steady state (detail frequencies)."""
    start = np.zeros(1)
    first = _linear(setup, frequencies_Hz[0], {})
    q, v = first.history(start)[0], first.velocity(start, frequencies_Hz[0])[0]
    points = []
    for index, f in enumerate(frequencies_Hz):
        steady = run_to_steady_state(setup, q, v, f)
        q, v = steady.q_end, steady.v_end
        steps = setup.steps_per_cycle(f)
        cycles = steady.q.shape[0] // setup.settings.samples_per_cycle
        points.append(
            {
                **_common(setup, f, direction, steady.q, steps, cycles),
                "contact_loss_fraction": steady.contact_loss_fraction.tolist(),
                "steady_state": steady.converged,
                "periodicity_residual": steady.residual,
                "cycles": steady.cycles,
                **(
                    UNCHECKED
                    if rule_check is None
                    else rule_check(setup, steady.q, steps, cycles, False)
                ),
            }
        )
        if on_steady is not None:
            on_steady(index, f, steady)
        if progress is not None:
            progress((index + 1) / len(frequencies_Hz), f"{direction} {f:.1f} Hz")
    return points
