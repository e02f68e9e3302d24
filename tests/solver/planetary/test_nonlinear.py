"""Nonlinear planetary dynamics with 2p contact-line meshes (Section 7.2.3): validation.

Independent references: the eigenvalues of the linear Chapter 5 model (Eq. 5.26), its
frequency-domain solution (``response.harmonic_response``) and the Chapter 6 cancellation rules
(``phasing_rules``).
"""

from typing import Any

import numpy as np
import pytest
from planetary_nonlinear_cases import mean_jacobian_deviation, nonlinear_design, steady_from_linear

from gearvib.schemas.planetary_gears import PlanetaryGearsDesign
from gearvib.solver.phasing.nonlinear_rules import set_mesh_phases
from gearvib.solver.planetary.gear_design import gear_set
from gearvib.solver.planetary.nonlinear import (
    NonlinearSetup,
    prepare_nonlinear,
    rms_dte_m,
)
from gearvib.solver.planetary.nonlinear_integration import (
    integrate_cycles,
    linear_kernel,
    work_buffers,
)


@pytest.fixture(scope="module")
def helical() -> NonlinearSetup:
    gears = gear_set(PlanetaryGearsDesign.model_validate(nonlinear_design(False)))
    return prepare_nonlinear(gears, set_mesh_phases(gears), 0.05)


@pytest.fixture(scope="module")
def constant() -> NonlinearSetup:
    gears = gear_set(PlanetaryGearsDesign.model_validate(nonlinear_design(True)))
    return prepare_nonlinear(gears, set_mesh_phases(gears), 0.05, tolerance=1e-10, max_cycles=200)


def _frozen_args(setup: NonlinearSetup) -> tuple[Any, ...]:
    c = setup.couplings
    return tuple(
        (np.array([k, kappa, arm, co]),)
        for (k, kappa), arm, co in zip(c.stiffness, c.arm_m, c.cos_psi)
    )


def _decay_frequency_Hz(setup: NonlinearSetup, mode: int) -> float:
    """Frequency of the free decay from mode ``mode``'s shape, undamped, frozen meshes.

    Prony's relation η_{k+1} + η_{k−1} = 2 cos(ωΔ) η_k of a sampled sinusoid, least squares over
    80 periods of the modal coordinate η = φᵀ M q.
    """
    system = setup.system
    shape = system.modes.shapes[:, mode]
    f_mode = float(system.modes.frequencies_Hz[mode])
    f_mesh = f_mode / 4
    steps = setup.steps_per_cycle(f_mesh)
    n = setup.dof_count
    matrices = (1 / system.mass_diagonal, np.zeros((n, n)), setup.bearings, np.zeros(n))
    q = integrate_cycles(
        linear_kernel,
        _frozen_args(setup),
        setup.couplings_tuple(),
        matrices,
        1e-6 * shape / np.abs(shape).max(),
        np.zeros(n),
        f_mesh,
        steps,
        20,
        setup.settings.samples_per_cycle,
        work_buffers(n, setup.couplings.count),
    )[0]
    eta = q @ (system.mass_diagonal * shape)
    ratio = np.linalg.lstsq(eta[1:-1, None], eta[2:] + eta[:-2], rcond=None)[0][0]
    sample = 1 / (f_mesh * setup.settings.samples_per_cycle)
    return float(np.arccos(ratio / 2) / (2 * np.pi * sample))


def test_frozen_free_decay_gives_the_linear_modal_frequencies(helical: NonlinearSetup) -> None:
    """Meshes replaced by their mean tangent matrices, mapped to and from the planetary
    coordinates: the free decay from the lowest mode of each type and from the highest mode
    oscillates at the Eq. (5.26) frequency within 0.1 % (RK4 at ≥ 20 steps per period)."""
    types = helical.system.classified.types
    chosen = {types.index(t) for t in ("rotational-axial", "translational-tilting", "planet")}
    chosen.add(len(types) - 1)
    for mode in sorted(chosen):
        expected = float(helical.system.modes.frequencies_Hz[mode])
        assert _decay_frequency_Hz(helical, mode) == pytest.approx(expected, rel=1e-3)


def test_frozen_matrix_is_the_cycle_mean_tangent_of_the_contact_meshes(
    constant: NonlinearSetup,
) -> None:
    """Every segment in contact: the finite-difference Jacobian of the 2p contact-line meshes at
    the static state, averaged over the 32 positions of the mesh cycle the springs were taken
    from, equals Σ k δᵀδ + κ γᵀγ of the linear model (Eq. 5.1) to 1e-4 of its largest entry."""
    assert mean_jacobian_deviation(constant) <= 1e-4


@pytest.mark.parametrize("f", [800.0, 2000.0])
def test_small_excitation_steady_state_is_the_linear_solution(
    constant: NonlinearSetup, f: float
) -> None:
    """Contact kept (no mesh loses contact), contact length within about 1 % of constant: the RMS
    DTE of every mesh equals that of the linear frequency-domain solution for the blocked mesh
    forces (31 harmonics) within 1 % (measured: 0.16–0.38 % at 300–2000 Hz)."""
    steady, linear, _ = steady_from_linear(constant, f)
    assert steady.converged
    assert steady.contact_loss_fraction.max() == 0.0
    samples = constant.settings.samples_per_cycle
    nonlinear = rms_dte_m(constant, steady.q)
    expected = rms_dte_m(constant, linear.history(np.arange(steady.q.shape[0]) / samples))
    assert nonlinear == pytest.approx(expected, rel=1e-2)
