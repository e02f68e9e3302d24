"""Periodic orbits of the Table 2.1/2.2 pair (200 N·m, ζ = 0.02): three methods on one orbit, and
the continuation's folds and bifurcations against the time sweeps.

Harmonic balance (AFT, 16 harmonics), shooting (Newton on the period map) and a long time
integration from the linear steady state (the time sweeps' integrator over 2000–3000 mesh
cycles: the tabulated force's jumps leave a non-periodic floor, 7 % of the small vibration at
3000 Hz, which the RMS does not see) are independent ways to the same stable orbit: RMS DTE
within 1 % (measured: within 0.05 %)."""

import numpy as np
import pytest
from pair_orbit_cases import table_2_1_orbits

from gearvib.solver.pair.orbit_system import FREQUENCY_SCALE_HZ
from gearvib.solver.pair.orbits import (
    balance,
    balanced_samples,
    balanced_state,
    continuation_settings,
    orbit_measures,
    trace_pair_orbits,
)
from gearvib.solver.pair.period_map import PairPeriodMap
from gearvib.solver.pair.response import prepare_response, steady_state_from, sweep_band
from gearvib.solver.periodic.shooting import shoot

HARMONICS = 16


@pytest.mark.parametrize("frequency_Hz", [800.0, 3000.0, 6000.0])
def test_harmonic_balance_shooting_and_time_integration_agree(frequency_Hz: float) -> None:
    orbit = table_2_1_orbits()
    balanced = balance(orbit, frequency_Hz, harmonics=HARMONICS)
    assert balanced.converged
    r, force = balanced_samples(orbit, balanced)
    hb = orbit_measures(orbit, r, force, frequency_Hz)["rms_dte_um"]
    period_map = PairPeriodMap(orbit)
    shot = shoot(
        period_map,
        balanced_state(orbit, balanced),
        frequency_Hz / FREQUENCY_SCALE_HZ,
        tolerance=1e-2,
    )
    assert shot.stable
    record = period_map.record
    shooting = orbit_measures(orbit, record.r, record.force_N, frequency_Hz)["rms_dte_um"]
    setup = prepare_response(
        orbit.setup.system, damping_ratio=0.02, min_cycles=2000, max_cycles=3000
    )
    (point,), _ = sweep_band(setup, [frequency_Hz], "up", set(), start="linear")
    assert point.cycles >= 2000
    for value in (hb, shooting):
        assert value == pytest.approx(point.rms_dte_um, rel=0.01)


def test_twist_subharmonic_period_doubling_and_its_period_2_branch() -> None:
    """Section 3.3.4: near twice the twist resonance (≈ 490 Hz nonlinear) the period-1 orbit
    loses stability through −1 and the twist responds at half the mesh frequency (Fig. 3.11).
    The continuation finds both period doublings bounding the unstable interval (measured
    986.9 and 1069.9 Hz), a real multiplier below −1 between them, and traces the period-2
    branch between them (from 986.9 Hz back to the period-1 branch past 1069.9 Hz), whose orbits
    carry a half-order twist amplitude."""
    settings = continuation_settings(900.0, 1150.0, step_max=1.0)
    traced = trace_pair_orbits(table_2_1_orbits(), settings)
    primary, *doubled = traced.branches
    doublings = sorted(
        f.parameter * FREQUENCY_SCALE_HZ
        for f in primary.bifurcations
        if f.type == "period-doubling"
    )
    assert len(doublings) == 2 and 980 < doublings[0] < 1000 and 1055 < doublings[1] < 1075
    frequency = np.array(primary.parameter) * FREQUENCY_SCALE_HZ
    inside = (frequency > doublings[0] + 1) & (frequency < doublings[1] - 1)
    assert inside.any()
    for k in np.flatnonzero(inside):
        assert not primary.stable[k] and np.min(primary.multipliers[k].real) < -1.0
    assert all(b.period_multiple == 2 for b in doubled)
    spans = [
        min(b.parameter) * FREQUENCY_SCALE_HZ <= doublings[0]
        and max(b.parameter) * FREQUENCY_SCALE_HZ >= doublings[1]
        for b in doubled
    ]
    # one branch from each doubling, or one that joins both (the other is then not traced again)
    assert len(doubled) == 2 or (len(doubled) == 1 and spans[0])
    longest = max(doubled, key=lambda b: len(b.parameter))
    assert len(longest.parameter) >= 10
    assert (
        longest.measure("subharmonic_twist_deg").max()
        > 10 * primary.measure("subharmonic_twist_deg").max()
    )


def test_neimark_sacker_pairs_where_the_time_sweeps_do_not_settle() -> None:
    """At 6400–6650 Hz (resonant branch, total contact loss 17–25 % of the period) the time
    sweeps do not settle in 200–4000 mesh cycles. The period-1 orbit there loses stability
    through complex pairs (Neimark–Sacker): at 6600 Hz |μ| > 1 with a complex μ, and a time
    integration started on the orbit leaves it; at 6500 Hz the orbit is stable and an
    integration started on it stays (periodic within 1 %)."""
    orbit = table_2_1_orbits()
    settings = continuation_settings(6400.0, 6650.0, step_max=1.0)
    (branch,) = trace_pair_orbits(orbit, settings, switch_branches=False).branches
    assert any(f.type == "neimark-sacker" for f in branch.bifurcations)
    frequency = np.array(branch.parameter) * FREQUENCY_SCALE_HZ
    setup = prepare_response(
        orbit.setup.system, damping_ratio=0.02, min_cycles=2000, max_cycles=2000
    )
    n = orbit.size
    for target, stable in ((6600.0, False), (6500.0, True)):
        k = int(np.argmin(np.abs(frequency - target)))
        assert branch.stable[k] is stable
        leading = branch.multipliers[k][0]
        if not stable:
            assert abs(leading) > 1.0 and abs(leading.imag) > 0.1
        y = branch.y[k]
        q, v = orbit.physical(y[:n]), orbit.physical(y[n:]) * 2 * np.pi * frequency[k]
        steady = steady_state_from(setup, float(frequency[k]), q, v)
        assert (steady.residual < 0.01) is stable
