"""Period map of the pair: the monodromy and ∂/∂λ of the variational equations against central
differences of the map itself.

The tabulated Eq. (2.30) force jumps by one segment's share when a segment enters or leaves
contact, so the map is step-wise below about 1e-3 µm: differences are taken with 0.3 µm steps,
which span many such events, and agree within 3 % (column norms; with 0.1 µm steps within 7 %,
with 1 µm within 2 %). A change of λ moves every contact event, so ∂/∂λ is checked against the
slope of a quadratic fit over ±40 Hz (9 maps): within 10 % (measured 6 %)."""

import numpy as np
from pair_orbit_cases import table_2_1_orbits

from gearvib.solver.pair.orbit_system import FREQUENCY_SCALE_HZ
from gearvib.solver.pair.orbits import balance, balanced_state
from gearvib.solver.pair.period_map import PairPeriodMap

FREQUENCY_HZ = 3000.0


def test_monodromy_and_parameter_derivative_match_differences_of_the_map() -> None:
    orbit = table_2_1_orbits()
    period_map = PairPeriodMap(orbit)
    lam = FREQUENCY_HZ / FREQUENCY_SCALE_HZ
    y = balanced_state(orbit, balance(orbit, FREQUENCY_HZ, harmonics=8))
    _, monodromy, d_lam = period_map(y, lam)
    for j in (0, 4, 11, 15):
        e = np.zeros_like(y)
        e[j] = 0.3
        column = (period_map(y + e, lam)[0] - period_map(y - e, lam)[0]) / 0.6
        error = np.linalg.norm(column - monodromy[:, j])
        assert error <= 0.03 * np.linalg.norm(monodromy[:, j])
    span = np.linspace(-4.0, 4.0, 9)
    ends = np.array([period_map(y, lam + d)[0] for d in span])
    slope = np.polyfit(span, ends, 2)[1]
    assert np.linalg.norm(slope - d_lam) <= 0.1 * np.linalg.norm(d_lam)
