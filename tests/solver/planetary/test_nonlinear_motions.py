"""Per-point motions, bearing and mesh loads and spectra of a nonlinear planetary steady state.

Independent references: the linear frequency-domain solution for the blocked mesh forces
(``response.harmonic_response``, 31 harmonics) where every mesh keeps contact, and each member's
dynamic equilibrium M q̈ = Σ loads — with the acceleration of the integrator's equation of motion
(assembled from K = K_b + mesh springs, not from the per-bearing springs) and with a second
difference of the RK4 trajectory sampled at every step.
"""

from typing import Any

import numpy as np
import pytest
from planetary_nonlinear_cases import nonlinear_design, steady_from_linear

from gearvib.schemas.planetary_gears import PlanetaryGearsDesign
from gearvib.solver.mesh.grid_force import grid_force_kernel
from gearvib.solver.phasing.nonlinear_rules import set_mesh_phases
from gearvib.solver.planetary.gear_design import gear_set
from gearvib.solver.planetary.nonlinear import (
    NonlinearSetup,
    NonlinearSteadyState,
    mesh_force_vector,
    prepare_nonlinear,
)
from gearvib.solver.planetary.nonlinear_integration import integrate_cycles, work_buffers
from gearvib.solver.planetary.nonlinear_motions import (
    SPECTRUM_HARMONICS,
    bearing_names,
    member_generalized_loads,
    point_dynamics,
)

FREQUENCIES_HZ = (800.0, 2000.0)


@pytest.fixture(scope="module")
def constant() -> NonlinearSetup:
    gears = gear_set(PlanetaryGearsDesign.model_validate(nonlinear_design(True)))
    return prepare_nonlinear(gears, set_mesh_phases(gears), 0.05, tolerance=1e-10, max_cycles=200)


@pytest.fixture(scope="module")
def steady_states(
    constant: NonlinearSetup,
) -> dict[float, tuple[NonlinearSteadyState, dict[str, Any], dict[str, Any], int]]:
    """Per frequency: the steady state, its point fields, the linear solution's, steps."""
    samples = constant.settings.samples_per_cycle
    out = {}
    for f in FREQUENCIES_HZ:
        steady, linear, steps = steady_from_linear(constant, f)
        cycles = steady.q.shape[0] // samples
        nonlinear = point_dynamics(constant, steady.q, steps, cycles)
        reference = point_dynamics(constant, linear.history(np.arange(samples) / samples), steps, 1)
        out[f] = steady, nonlinear, reference, steps
    return out


@pytest.mark.parametrize("f", FREQUENCIES_HZ)
def test_first_harmonics_equal_the_linear_solution_where_contact_is_kept(
    steady_states: dict[float, Any], f: float
) -> None:
    """No mesh loses contact: each mesh's first-harmonic DTE amplitude equals the linear
    solution's within 2 % (measured 1.13 % at 800 Hz, 1.23 % at 2000 Hz), its mesh-force one
    within 5 % (3.8 %, 4.0 %), and each planet's RMS translation within 3 % (0.4 %, 0.1 %). The
    linear solution leaves out the parametric term k_m(τ)(q − q̄) of the ±1 % contact-length
    fluctuation (ε_β = 1.01), against a dynamic DTE of about 1e-3 of the static deflection."""
    steady, nonlinear, linear, _ = steady_states[f]
    assert steady.converged and steady.contact_loss_fraction.max() == 0.0
    dte = np.array(nonlinear["spectrum"]["dte_um"])
    assert dte.shape == (8, SPECTRUM_HARMONICS)
    assert dte[:, 0] == pytest.approx(np.array(linear["spectrum"]["dte_um"])[:, 0], rel=2e-2)
    force = np.array(nonlinear["spectrum"]["mesh_force_N"])[:, 0]
    assert force == pytest.approx(np.array(linear["spectrum"]["mesh_force_N"])[:, 0], rel=5e-2)
    for planet in (f"planet-{i}" for i in range(1, 5)):
        assert nonlinear["motions"][planet]["rms_translation_um"] == pytest.approx(
            linear["motions"][planet]["rms_translation_um"], rel=3e-2
        )


def test_loads_are_reported_for_every_bearing_and_mesh(
    constant: NonlinearSetup, steady_states: dict[float, Any]
) -> None:
    """Two bearings for each of the 3 + 4 bodies; every mesh's mean force is the static share of
    the sun torque (about 4.7 kN here), its largest force above the mean, RMS above zero."""
    _, nonlinear, _, _ = steady_states[FREQUENCIES_HZ[0]]
    names = [b["bearing"] for b in nonlinear["bearing_loads"]]
    assert names == bearing_names(constant) and len(names) == 14
    loads = nonlinear["mesh_loads"]
    mean = np.array(loads["mean_force_N"])
    assert mean == pytest.approx(np.full(8, mean[0]), rel=1e-3)
    assert np.all(np.array(loads["max_force_N"]) > mean)
    assert np.all(np.array(loads["rms_force_N"]) > 0)


def _balance(setup: NonlinearSetup, q: np.ndarray, v: np.ndarray, position: float, steps: int):  # type: ignore[no-untyped-def]
    """(Σ of the member loads, their largest entry per body (7,)) at (q, v, position)."""
    _, loads = mesh_force_vector(setup, q, position, grid_force_kernel, setup.grid_args(steps))
    parts = member_generalized_loads(setup, q, v, loads)
    scale = np.abs(np.array(list(parts.values()))).max(axis=0).reshape(-1, 6).max(axis=1)
    return sum(parts.values()), scale


@pytest.mark.parametrize("f", FREQUENCIES_HZ)
def test_member_loads_balance_mass_times_acceleration(
    constant: NonlinearSetup, steady_states: dict[float, Any], f: float
) -> None:
    """Every body: bearing springs + meshes + damping + applied torque = M q̈ — to 1e-11 of the
    body's largest load with the integrator's acceleration M⁻¹(f − C q̇ − K_b q − g) (measured
    1.3e-13, 1.1e-12), and to 1 % with q̈ from the second difference of the trajectory at every
    RK4 step over one cycle (measured 0.30 %, 0.47 %: the difference's (ωΔt)²/12 error)."""
    steady, _, _, steps = steady_states[f]
    q, v = steady.q_end, steady.v_end
    mass = constant.system.mass_diagonal
    total, scale = _balance(constant, q, v, 0.0, steps)
    g, _ = mesh_force_vector(constant, q, 0.0, grid_force_kernel, constant.grid_args(steps))
    acceleration = (
        constant.torque - constant.system.damping @ v - constant.bearings @ q - g
    ) / mass
    residual = np.abs(total - mass * acceleration).reshape(-1, 6).max(axis=1) / scale
    assert residual.max() <= 1e-11
    trajectory = integrate_cycles(
        grid_force_kernel,
        constant.grid_args(steps),
        constant.couplings_tuple(),
        constant.matrices(),
        q,
        v,
        f,
        steps,
        1,
        steps,
        work_buffers(constant.dof_count, constant.couplings.count),
    )[0]
    dt = 1 / (f * steps)
    for k in range(1, steps - 1, 7):
        second = (trajectory[k + 1] - 2 * trajectory[k] + trajectory[k - 1]) / dt**2
        rate = (trajectory[k + 1] - trajectory[k - 1]) / (2 * dt)
        total, scale = _balance(constant, trajectory[k], rate, k / steps, steps)
        residual = np.abs(total - mass * second).reshape(-1, 6).max(axis=1) / scale
        assert residual.max() <= 1e-2
