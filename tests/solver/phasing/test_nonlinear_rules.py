"""Net loads and mode-type shares per harmonic of nonlinear planetary steady states (7.2.4).

Independent references: Table 6.1 for Z_s = 30, Z_r = 70 and N = 4 equally spaced planets,
written out here (k = mod(pZ_s, N) = mod(−pZ_r, N): 2 for odd p, counter-phase, every net load
cancels and only planet modes respond; 0 for even p, in-phase, radial force and tilting moment
cancel and only rotational-axial modes respond, Section 6.3), and for a mistuned planet the
linearity of a small perturbation: the leaked amplitudes and the cancelled loads double when the
stiffness deviation doubles (a second-order term would show as a departure from 2).
"""

from typing import Any

import pytest
from planetary_nonlinear_cases import nonlinear_design, steady_from_linear

from gearvib.schemas.planetary_gears import PlanetaryGearsDesign
from gearvib.solver.phasing.nonlinear_rules import (
    LOAD_GROUPS,
    harmonic_checks,
    set_mesh_phases,
)
from gearvib.solver.planetary.gear_design import GearSet, gear_set
from gearvib.solver.planetary.mistuning import mistuned_set, reference_basis
from gearvib.solver.planetary.nonlinear import NonlinearSetup, prepare_nonlinear
from gearvib.solver.planetary.nonlinear_loads import ModeBasis, mode_basis

MESH_FREQUENCY_HZ = 1000.0
TABLE_6_1 = {
    0: ("in-phase", ["radial_force_N", "tilting_moment_Nm"], ["rotational-axial"]),
    2: ("counter-phase", list(LOAD_GROUPS), ["planet"]),
}
"""k → category, the net loads cancelled on sun, ring and carrier, the excited mode types."""
MEMBERS = ("sun", "ring", "carrier")


def _setup(gears: GearSet) -> NonlinearSetup:
    return prepare_nonlinear(gears, set_mesh_phases(gears), 0.05, tolerance=1e-10, max_cycles=200)


def _checks(setup: NonlinearSetup, harmonics: int, basis: ModeBasis) -> list[dict[str, Any]]:
    steady, _, steps = steady_from_linear(setup, MESH_FREQUENCY_HZ)
    assert steady.converged
    assert steady.contact_loss_fraction.max() == 0.0
    cycles = steady.q.shape[0] // setup.settings.samples_per_cycle
    checks = harmonic_checks(setup, steady.q, steps, cycles, harmonics, basis)
    return checks


@pytest.fixture(scope="module")
def design() -> PlanetaryGearsDesign:
    return PlanetaryGearsDesign.model_validate(nonlinear_design(True))


@pytest.fixture(scope="module")
def tuned(design: PlanetaryGearsDesign) -> NonlinearSetup:
    return _setup(gear_set(design))


def test_tuned_equally_spaced_set_keeps_table_6_1_per_harmonic(tuned: NonlinearSetup) -> None:
    """Linear regime (ε_β = 1.01, contact kept, steady to a 1e-10 residual), harmonics 1 … 8:
    category, cancelled net loads and excited mode types are those of Table 6.1; the cancelled
    net loads stay ≤ 1e-8 of the surviving ones (measured ≤ 5.7e-11) and the amplitude leaked
    into the types the rules exclude ≤ 1e-8 of the excited ones (measured ≤ 1.04e-9, p = 1)."""
    checks = _checks(tuned, 8, mode_basis(tuned.system))
    for check in checks:
        category, cancelled, excited = TABLE_6_1[check["harmonic"] * 30 % 4]
        assert check["category"] == category
        assert check["cancelled"] == {member: cancelled for member in MEMBERS}
        assert check["excitable_mode_types"] == excited
        assert check["mode_type_share"][excited[0]] == pytest.approx(1.0, abs=1e-15)
        assert check["leak_amplitude_ratio"] <= 1e-8
        assert check["cancellation_ratio"] <= 1e-8
        if category == "in-phase":
            assert check["net_loads"]["sun"]["torque_Nm"] > 1e-3


def test_one_mistuned_planet_leaks_in_proportion_to_its_stiffness_deviation(
    design: PlanetaryGearsDesign, tuned: NonlinearSetup
) -> None:
    """Planet 2's sun-planet contact-line mesh 1 % and 2 % stiffer (k_c, k_b), shares on the modes
    of the tuned set: at every harmonic 1 … 4 the leaked amplitude and the cancelled-over-surviving
    net load are finite (measured 1.2e-3–1.4e-2 and 7.6e-4–1.3e-3 at 1 %) and double with the
    deviation within 5 % (measured ratios 1.984–1.998); the leaked energy share quadruples."""
    one = _setup(mistuned_set(design, {("sun-planet", 2): 1.01}))
    basis = reference_basis(design, one.system)
    assert basis.source == "tuned equally spaced counterpart"
    assert basis.shapes == pytest.approx(tuned.system.classified.shapes, abs=1e-12)
    two = _setup(mistuned_set(design, {("sun-planet", 2): 1.02}))
    for small, large in zip(_checks(one, 4, basis), _checks(two, 4, basis)):
        assert small["leak_amplitude_ratio"] >= 1e-4
        assert small["cancellation_ratio"] >= 1e-4
        for field in ("leak_amplitude_ratio", "cancellation_ratio"):
            assert large[field] / small[field] == pytest.approx(2.0, rel=0.05)
        assert large["leak_share"] / small["leak_share"] == pytest.approx(4.0, rel=0.1)


@pytest.mark.parametrize(
    ("angles_deg", "pattern"),
    [([0.0, 93.6, 180.0, 270.0], "general"), ([0.0, 93.6, 180.0, 273.6], "opposed")],
)
def test_unequal_spacing_on_the_modes_of_the_equally_spaced_counterpart(
    design: PlanetaryGearsDesign, tuned: NonlinearSetup, angles_deg: list[float], pattern: str
) -> None:
    """Planet 2 one assembly step (3.6°) off its equal position: no harmonic cancels anything
    (Eq. 6.15, mesh phases 0, 0.8, 0, 0.5 cycles), and the response is measured on the tuned set's
    modes with a finite share in the types the rules exclude (planet modes; measured 0.65 %–52 %).
    Planets 2 and 4 both moved (diametrically opposed, Table 6.2, in-phase at every harmonic:
    phases 0, 0.8, 0, 0.8): radial force and tilting moment cancel to ≤ 1e-8 of the surviving
    loads (measured ≤ 1.3e-12), the 2-fold symmetry keeping them."""
    spaced = design.model_copy(update={"planet_spacing": "custom", "planet_angles_deg": angles_deg})
    setup = _setup(gear_set(spaced))
    basis = reference_basis(spaced, setup.system)
    assert basis.source == "tuned equally spaced counterpart"
    assert basis.shapes == pytest.approx(tuned.system.classified.shapes, abs=1e-12)
    for check in _checks(setup, 4, basis):
        if pattern == "general":
            assert check["cancelled"] == {member: [] for member in MEMBERS}
            assert check["mode_type_share"]["planet"] >= 1e-3
        else:
            assert check["category"] == "in-phase"
            assert check["cancelled"] == {member: TABLE_6_1[0][1] for member in MEMBERS}
            assert check["cancellation_ratio"] <= 1e-8
