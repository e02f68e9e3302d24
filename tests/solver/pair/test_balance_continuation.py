"""The continuation's stability against shooting (the independent method: Newton on the period
map, multipliers from the RK4 variational equations) over the mesh resonance of the Table 2.1/2.2
pair, 5600–6800 Hz, where the stable, unstable middle and resonant branches meet at the folds.

At every fourth point, shooting is started from the point's state: where it stays on the same
orbit (within 0.1 µm) the largest |μ| agrees within 0.015 (measured: at most 0.0105, on the
unstable middle branch where |μ| ≈ 1.36; below 1e-5 on the stable branches), stability agrees,
and the RMS DTE within 1 % (measured 0.14 %)."""

import numpy as np
from pair_orbit_cases import table_2_1_orbits

from gearvib.solver.pair.orbit_system import FREQUENCY_SCALE_HZ
from gearvib.solver.pair.orbits import continuation_settings, orbit_measures, trace_pair_orbits
from gearvib.solver.pair.period_map import PairPeriodMap
from gearvib.solver.periodic.shooting import shoot


def test_multipliers_and_dte_agree_with_shooting_across_the_mesh_resonance() -> None:
    orbit = table_2_1_orbits()
    settings = continuation_settings(5600.0, 6800.0, step_max=3.0)
    (branch,) = trace_pair_orbits(orbit, settings, switch_branches=False).branches
    # the two folds of the hysteresis; besides them only the Neimark–Sacker pairs of the
    # resonant branch that a kept point happens to fall between (docs/validation.md)
    types = [f.type for f in branch.bifurcations]
    assert types.count("fold") == 2 and set(types) <= {"fold", "neimark-sacker"}
    period_map = PairPeriodMap(orbit)
    compared, unstable = 0, 0
    for k in range(0, len(branch.parameter), 4):
        lam = branch.parameter[k]
        shot = shoot(period_map, branch.y[k], lam, tolerance=1e-2, max_iterations=40)
        if not shot.converged or np.linalg.norm(shot.y - branch.y[k]) > 0.1:
            continue
        compared += 1
        unstable += not shot.stable
        largest = float(np.max(np.abs(shot.multipliers)))
        assert abs(branch.max_multiplier_abs[k] - largest) < 0.015
        assert branch.stable[k] is shot.stable
        record = period_map.record
        dte = orbit_measures(orbit, record.r, record.force_N, lam * FREQUENCY_SCALE_HZ)
        assert abs(branch.measures[k]["rms_dte_um"] / dte["rms_dte_um"] - 1) < 0.01
    assert compared >= 12 and unstable >= 4
