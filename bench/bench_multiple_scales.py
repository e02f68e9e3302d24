"""Benchmark: second-order multiple-scales curve vs numerical-integration sweep (issue 5).

Fig. 4.4 parameter set, Ω ∈ [0.75, 1.1]. Times a 2000-point second-order curve with stability on
all branches (after one warm-up call that compiles the numba kernels) and the speed-up plus
speed-down numerical sweeps of Eqs. (4.11)–(4.12) at ΔΩ = 0.005, in one run, on one core.
"""

import time

import numpy as np
from scipy.integrate import solve_ivp

from gearvib.solver.contact_oscillator_integration import rhs, sweep
from gearvib.solver.multiple_scales import frequency_response
from gearvib.solver.oscillator_parameters import OscillatorParameters

FIG_4_4 = OscillatorParameters(
    alpha_0_0=2 / 3, alpha_0_1=2 / 75, alpha_2_0=0.25, alpha_3_0=-1 / 24, alpha_2_1=0.0,
    phi_2_1=0.0, e_1=0.1, psi_1=0.0, mu=0.0082, q_1=0.0, rho_1=0.0,
)


def main() -> None:
    omegas = np.arange(0.75, 1.1 + 1e-9, 0.005)
    frequency_response(FIG_4_4, 0.75, 1.1, points=200)
    sweep(FIG_4_4, omegas[:2])
    runs = []
    for _ in range(5):
        start = time.perf_counter()
        curve = frequency_response(FIG_4_4, 0.75, 1.1, points=2000)
        runs.append(time.perf_counter() - start)
    closed = min(runs)
    start = time.perf_counter()
    up = sweep(FIG_4_4, omegas)
    down = sweep(FIG_4_4, omegas[::-1])
    numerical = time.perf_counter() - start
    print(f"second-order curve: {curve.omega.size} points, {int((~curve.stable).sum())} unstable, "
          f"{int(curve.branch.max()) + 1} branch(es), {curve.fold_indices.size} folds")
    print(f"closed form (best of 5): {closed * 1e3:.1f} ms   (target < 200 ms)")
    print(f"numerical sweeps up+down: {omegas.size} frequencies each, "
          f"{int(up.periods.sum() + down.periods.sum())} periods, {numerical:.2f} s")
    print(f"speed-up closed form vs numba sweep: {numerical / closed:.0f}x   (target >= 100x)")
    reference = _scipy_seconds_per_period(omegas[::14])
    estimate = reference * float(up.periods.sum() + down.periods.sum())
    print(f"plain scipy solve_ivp (DOP853, rtol 1e-8): {reference * 1e3:.2f} ms per period, so "
          f"about {estimate:.1f} s for the same sweeps: {estimate / closed:.0f}x the closed form")


def _scipy_seconds_per_period(omegas: np.ndarray, periods: int = 20) -> float:
    """Wall time per forcing period of solve_ivp on the same right-hand side."""
    vector = FIG_4_4.as_array()
    start = time.perf_counter()
    for omega in omegas:
        solve_ivp(lambda t, y, w=omega: [y[1], rhs(w * t, y[0], y[1], vector)],
                  (0.0, periods * 2 * np.pi / omega), [0.0, 0.0], method="DOP853", rtol=1e-8,
                  atol=1e-10, max_step=2 * np.pi / omega / 64)
    return (time.perf_counter() - start) / (periods * omegas.size)


if __name__ == "__main__":
    main()
