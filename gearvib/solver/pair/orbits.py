"""Periodic orbits of the gear pair, Eq. (3.6): harmonic balance, shooting and continuation.

Both methods solve the scaled, reduced system of :mod:`.orbit_system` with the contact-line mesh
force (partial and total contact loss included) and reuse :mod:`gearvib.solver.periodic`:

* harmonic balance by AFT (:class:`~gearvib.solver.periodic.harmonic_balance.HarmonicBalance`),
  the Jacobian from the mesh tangent on z = (ρ, θp, θg) (:mod:`.mesh_coordinates`), with a
  given harmonic count or one grown until the residual and the next harmonics are below a
  tolerance (:func:`~gearvib.solver.periodic.harmonic_count.adapt_harmonics`);
* shooting on the period map of :mod:`.period_map` (monodromy from the variational equations,
  so every point carries its Floquet multipliers), which the continuation uses: pseudo-arc-length
  in λ = f_mesh / 10 Hz with step control, folds and period-doubling, Neimark–Sacker and branch
  points located from the multipliers, and the period-2 branch traced from each period doubling.

The tabulated Eq. (2.30) force jumps by one segment's share when a segment enters or leaves
contact, so both residuals have a small non-smooth floor: Newton is stopped on its step size
(``step_tolerance``), as for the contact oscillator. Per-point quantities are those of the time
sweeps (:func:`.response.point_metrics`) over the orbit's samples.
"""

from dataclasses import dataclass

import numpy as np

from gearvib.solver.pair.orbit_system import FREQUENCY_SCALE_HZ, HB_POSITIONS, OrbitSystem
from gearvib.solver.pair.period_map import PairPeriodMap
from gearvib.solver.pair.response import point_metrics
from gearvib.solver.periodic.arclength import ContinuationSettings, continue_branch
from gearvib.solver.periodic.branch import Branch, ContinuationResult
from gearvib.solver.periodic.harmonic_balance import HarmonicBalance, derivative_matrix
from gearvib.solver.periodic.harmonic_count import adapt_harmonics
from gearvib.solver.periodic.newton import solve_fixed
from gearvib.solver.periodic.period_doubling import trace_period_doubled
from gearvib.solver.periodic.shooting import Measures, shooting_residual

SHOOTING_TOLERANCE = 1e-2
"""Residual (µm of base-circle arc, and µm per radian of mesh phase) accepted by shooting."""
STEP_TOLERANCE = 5e-3
"""Newton step below which the non-smooth floor of the residual is reached."""
START_ITERATIONS = 40
"""Newton iterations of shooting from the harmonic-balance start (its orbit can be far from the
period map's where the contact is lost: more than a corrector gets)."""
PERIOD_ONE_DIFFERENCE = 1e-2
"""A period-2 orbit whose two cycles differ by less than this (relative) is a period-1 orbit."""
REASON_REJOINED = "rejoined the period-1 branch (at the other period doubling)"
HB_STEP_TOLERANCE = 1e-6
"""Newton step (µm) at which harmonic balance has reached its non-smooth floor."""
MEASURES = (
    "rms_dte_um",
    "rms_twist_deg",
    "rms_mesh_force_N",
    "mean_mesh_force_N",
    "min_mesh_force_N",
    "subharmonic_twist_deg",
)


@dataclass(frozen=True)
class BalancedOrbit:
    """A harmonic-balance orbit: coefficients, harmonic count and its truncation residual."""

    x: np.ndarray
    harmonics: int
    base_periods: int
    truncation_residual: float
    converged: bool


def orbit_measures(
    orbit: OrbitSystem, r: np.ndarray, force_N: np.ndarray, mesh_frequency_Hz: float
) -> dict[str, float]:
    """The time sweeps' scalar quantities over r samples (one or two whole cycles)."""
    q = orbit.physical(r)
    cycles = 2
    repeat = cycles * orbit.setup.settings.samples_per_cycle // q.shape[0]
    metrics = point_metrics(
        orbit.setup,
        mesh_frequency_Hz,
        "continuation",
        np.tile(q, (repeat, 1)),
        np.tile(force_N, repeat),
        cycles,
    )
    return {name: float(metrics[name]) for name in MEASURES}


def static_guess(orbit: OrbitSystem, harmonics: int, base_periods: int = 1) -> np.ndarray:
    """HB coefficients of the cycle-mean static solution (no vibration)."""
    x = np.zeros((2 * harmonics + 1, orbit.size))
    x[0] = orbit.reduced(orbit.setup.system.cycle.q_static.mean(axis=0))
    return x.reshape(-1)


def balance(
    orbit: OrbitSystem,
    mesh_frequency_Hz: float,
    *,
    harmonics: int | None = None,
    max_harmonics: int = 40,
    tolerance: float = 1e-3,
    base_periods: int = 1,
    guess: np.ndarray | None = None,
) -> BalancedOrbit:
    """HB orbit at one mesh frequency: ``harmonics`` given, or grown from 4 (by 2) until the
    residual and the harmonics above it are below ``tolerance`` relative (at most
    ``max_harmonics``)."""
    system = orbit.second_order_system()
    lam = mesh_frequency_Hz / FREQUENCY_SCALE_HZ
    start = harmonics or 4
    x = static_guess(orbit, start, base_periods) if guess is None else guess
    if harmonics is None:
        adapted = adapt_harmonics(
            system,
            x,
            lam,
            harmonics=start,
            max_harmonics=max_harmonics,
            tolerance=tolerance,
            base_periods=base_periods,
        )
        return BalancedOrbit(
            adapted.x,
            adapted.harmonics,
            base_periods,
            adapted.truncation_residual,
            adapted.converged,
        )
    solver = HarmonicBalance(
        system, harmonics, samples=_hb_samples(base_periods), base_periods=base_periods
    )
    x, evaluation, ok = solve_fixed(
        solver, solver.embed(x, harmonics), lam, 1e-9, 40, HB_STEP_TOLERANCE
    )
    scale = max(float(np.linalg.norm(x)), 1e-300)
    return BalancedOrbit(
        x, harmonics, base_periods, float(np.linalg.norm(evaluation.residual)) / scale, ok
    )


def _hb_samples(base_periods: int) -> int:
    return HB_POSITIONS * base_periods


def balanced_samples(orbit: OrbitSystem, balanced: BalancedOrbit) -> tuple[np.ndarray, np.ndarray]:
    """r (samples, n) and the mesh force F (N) of an HB orbit at the time sweeps' sample phases."""
    samples = orbit.setup.settings.samples_per_cycle * balanced.base_periods
    solver = HarmonicBalance(
        orbit.second_order_system(),
        balanced.harmonics,
        samples=samples,
        base_periods=balanced.base_periods,
    )
    r = solver.coordinates(balanced.x)
    force = orbit.second_order_system().force(solver.theta, r @ orbit.projection.T)
    return r, force[:, 0] * orbit.energy_scale


def balanced_state(orbit: OrbitSystem, balanced: BalancedOrbit) -> np.ndarray:
    """(r, dr/dθ) at θ = 0 of an HB orbit: the start of shooting."""
    c = balanced.x.reshape(-1, orbit.size)
    at_zero = np.zeros(c.shape[0])
    at_zero[0], at_zero[1::2] = 1.0, 1.0
    rate = at_zero @ derivative_matrix(balanced.harmonics) / balanced.base_periods
    return np.concatenate([at_zero @ c, rate @ c])


def _measures(orbit: OrbitSystem, period_map: PairPeriodMap) -> Measures:
    def read() -> dict[str, float]:
        record = period_map.record
        frequency = period_map.last_parameter * FREQUENCY_SCALE_HZ
        values = orbit_measures(orbit, record.r, record.force_N, frequency)
        values["contact_loss_fraction"] = record.contact_loss_fraction
        values["period_one_difference"] = _period_one_difference(record.r)
        return values

    return read


def _period_one_difference(r: np.ndarray) -> float:
    """max |r(θ + 2π) − r(θ)| / max |r − mean| over a two-cycle record (0 for one cycle)."""
    half = r.shape[0] // 2
    if r.shape[0] < 2 or r.shape[0] % 2:
        return 0.0
    spread = max(float(np.abs(r - r.mean(axis=0)).max()), 1e-300)
    return float(np.abs(r[half:] - r[:half]).max()) / spread


def rejoined_period_one(branch: Branch) -> Branch:
    """A period-2 branch cut where its orbits repeat every cycle again: once their two cycles
    have differed by 10 × :data:`PERIOD_ONE_DIFFERENCE` (relative), the first point below it
    is the other period doubling, past which the doubled map's continuation would go on along
    period-1 orbits."""
    difference = branch.measure("period_one_difference") if branch.measures else np.zeros(0)
    left = np.flatnonzero(difference > 10 * PERIOD_ONE_DIFFERENCE)
    if not left.size:
        return branch
    back = np.flatnonzero(difference[left[0] :] < PERIOD_ONE_DIFFERENCE)
    if not back.size:
        return branch
    cut = int(left[0] + back[0]) + 1
    return Branch(
        period_multiple=branch.period_multiple,
        parameter=branch.parameter[:cut],
        y=branch.y[:cut],
        stable=branch.stable[:cut],
        max_multiplier_abs=branch.max_multiplier_abs[:cut],
        multipliers=branch.multipliers[:cut],
        measures=branch.measures[:cut],
        bifurcations=[f for f in branch.bifurcations if f.index < cut],
        converged=True,
        reason=REASON_REJOINED,
    )


def continuation_settings(
    start_Hz: float, stop_Hz: float, *, step_max: float = 10.0, max_points: int = 600
) -> ContinuationSettings:
    """Arc-length settings for λ = f / 10 Hz and states in µm (an arc-length step of 1 is
    10 Hz or 1 µm); the step starts at 1 (or ``step_max`` if smaller)."""
    return ContinuationSettings(
        start_Hz / FREQUENCY_SCALE_HZ,
        stop_Hz / FREQUENCY_SCALE_HZ,
        step=min(1.0, step_max),
        step_min=1e-4,
        step_max=step_max,
        max_points=max_points,
        tolerance=SHOOTING_TOLERANCE,
        step_tolerance=STEP_TOLERANCE,
        max_iterations=12,
        fast_iterations=3,
        bisections=8,
        min_tangent_cosine=0.5,
        max_correction=0.5,
    )


def trace_pair_orbits(
    orbit: OrbitSystem,
    settings: ContinuationSettings,
    *,
    start_harmonics: int = 16,
    switch_branches: bool = True,
) -> ContinuationResult:
    """The period-1 branch from the HB orbit at ``settings.parameter_min`` (refined by shooting)
    and the period-2 branches of its period doublings (``switch_branches``)."""
    period_map = PairPeriodMap(orbit)
    measures = _measures(orbit, period_map)
    start = settings.parameter_min
    seed = balance(orbit, start * FREQUENCY_SCALE_HZ, harmonics=start_harmonics)
    residual = shooting_residual(period_map, 1, measures)
    y, _, _ = solve_fixed(
        residual,
        balanced_state(orbit, seed),
        start,
        settings.tolerance,
        START_ITERATIONS,
        settings.step_tolerance,
    )
    primary = continue_branch(residual, y, start, settings)
    branches = [primary]
    if switch_branches:
        for bifurcation in primary.bifurcations:
            if bifurcation.type == "period-doubling":
                doubled = trace_period_doubled(period_map, bifurcation, settings, measures=measures)
                branches.append(rejoined_period_one(doubled))
    return ContinuationResult(branches=branches)
