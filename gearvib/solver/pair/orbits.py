"""Periodic orbits of the gear pair, Eq. (3.6): harmonic balance, shooting and continuation.

Both methods solve the scaled, reduced system of :mod:`.orbit_system` with the contact-line mesh
force (partial and total contact loss included) and reuse :mod:`gearvib.solver.periodic`:

* harmonic balance by AFT (:class:`~gearvib.solver.periodic.harmonic_balance.HarmonicBalance`),
  the Jacobian from the mesh tangent on z = (ρ, θp, θg) (:mod:`.mesh_coordinates`), with a
  given harmonic count or one grown until the residual and the next harmonics are below a
  tolerance (:func:`~gearvib.solver.periodic.harmonic_count.adapt_harmonics`);
* shooting on the period map of :mod:`.period_map` (monodromy from the variational equations),
  the independent method for the same orbits and their Floquet multipliers;
* the continuation (:func:`trace_pair_orbits`): pseudo-arc-length in λ = f_mesh / 10 Hz on the
  harmonic balance condensed onto z (:mod:`.mesh_balance`, 16 harmonics), the multipliers of
  each point from the mesh tangent at its AFT samples (:mod:`.balance_continuation`), folds and
  period-doubling, Neimark–Sacker and branch points located from them, and the period-2 branch
  traced from each period doubling.

The tabulated Eq. (2.30) force jumps by one segment's share when a segment enters or leaves
contact, so both residuals have a small non-smooth floor: Newton is stopped on its step size
(``step_tolerance``), as for the contact oscillator. Per-point quantities are those of the time
sweeps (:func:`.response.point_metrics`) over the orbit's samples.
"""

from dataclasses import dataclass, replace

import numpy as np

from gearvib.solver.pair.balance_continuation import ChordBalance, doubled_start, point_measures
from gearvib.solver.pair.mesh_balance import MeshBalance
from gearvib.solver.pair.orbit_system import FREQUENCY_SCALE_HZ, HB_POSITIONS, OrbitSystem
from gearvib.solver.pair.response import point_metrics
from gearvib.solver.periodic.arclength import ContinuationSettings, continue_branch
from gearvib.solver.periodic.branch import Bifurcation, Branch, ContinuationResult
from gearvib.solver.periodic.harmonic_balance import HarmonicBalance, derivative_matrix
from gearvib.solver.periodic.harmonic_count import adapt_harmonics
from gearvib.solver.periodic.newton import solve_fixed

SHOOTING_TOLERANCE = 1e-2
"""Residual (µm of base-circle arc, and µm per radian of mesh phase) accepted by shooting."""
PERIOD_ONE_DIFFERENCE = 1e-2
"""A period-2 orbit whose two cycles differ by less than this (relative) is a period-1 orbit."""
REASON_REJOINED = "rejoined the period-1 branch (at the other period doubling)"
CONTINUATION_HARMONICS = 16
"""Harmonics of the continuation's harmonic balance (twice as many half orders on period-2
branches: with as many, up to 8 × the mesh frequency, their corrector stalls within 20–60
points of the period doublings near 1000 Hz)."""
BALANCE_SAMPLES = 256
"""AFT samples per mesh cycle of the continuation's harmonic balance."""
BALANCE_TOLERANCE = 1e-2
"""Residual (µm of approach per coefficient) and Newton step at which the continuation's harmonic
balance has converged (the tabulated force's non-smooth floor is above 1e-3)."""
CORRECTION_FLOOR_UM = 0.5
"""Correction (µm) allowed to any continuation step besides its share of the step: next to the
folds of the mesh resonance a residual within ``BALANCE_TOLERANCE`` leaves the orbit up to about
0.2 µm off (measured at 5757 Hz), which a tenfold tolerance (0.1 µm) took for a jump."""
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


def _rejoin_cut(branch: Branch) -> int | None:
    """Points to keep of a period-2 branch whose orbits repeat every cycle again (see
    :func:`rejoined_period_one`), None while they do not."""
    difference = branch.measure("period_one_difference") if branch.measures else np.zeros(0)
    left = np.flatnonzero(difference > 10 * PERIOD_ONE_DIFFERENCE)
    if not left.size:
        return None
    back = np.flatnonzero(difference[left[0] :] < PERIOD_ONE_DIFFERENCE)
    return int(left[0] + back[0]) + 1 if back.size else None


def _rejoined(branch: Branch) -> str:
    return REASON_REJOINED if _rejoin_cut(branch) is not None else ""


def rejoined_period_one(branch: Branch) -> Branch:
    """A period-2 branch cut where its orbits repeat every cycle again: once their two cycles
    have differed by 10 × :data:`PERIOD_ONE_DIFFERENCE` (relative), the first point below it
    is the other period doubling, past which the doubled map's continuation would go on along
    period-1 orbits."""
    cut = _rejoin_cut(branch)
    if cut is None:
        return branch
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
        tolerance=BALANCE_TOLERANCE,
        step_tolerance=BALANCE_TOLERANCE,
        max_iterations=12,
        fast_iterations=3,
        bisections=8,
        min_tangent_cosine=0.5,
        divergence=10.0,
        max_correction=0.5,
        correction_floor=CORRECTION_FLOOR_UM,
    )


def trace_pair_orbits(
    orbit: OrbitSystem,
    settings: ContinuationSettings,
    *,
    start_harmonics: int = 16,
    switch_branches: bool = True,
    harmonics: int = CONTINUATION_HARMONICS,
) -> ContinuationResult:
    """The period-1 branch from the HB orbit at ``settings.parameter_min`` (``start_harmonics``,
    then ``harmonics``) and the period-2 branches of its period doublings (``switch_branches``;
    none from a doubling that a period-2 branch traced before has reached),
    by the condensed harmonic balance with split-monodromy stability
    (:mod:`.balance_continuation`). Each branch's ``y`` is the shooting state (r, r') at θ = 0."""
    single = MeshBalance(orbit, harmonics, samples_per_cycle=BALANCE_SAMPLES)
    measures = point_measures(lambda r, force, f: orbit_measures(orbit, r, force, f))
    start = settings.parameter_min
    seeding = MeshBalance(orbit, start_harmonics)
    seed, _, _ = solve_fixed(
        seeding, seeding.static, start, settings.tolerance, 40, settings.step_tolerance
    )
    x = np.zeros((2 * harmonics + 1, 3))
    rows = min(2 * start_harmonics + 1, x.shape[0])
    x[:rows] = seed.reshape(-1, 3)[:rows]
    residual = ChordBalance(single, measures, settings.tolerance)
    primary = continue_branch(residual, x.reshape(-1), start, settings, accept=residual.accept)
    branches = [(primary, single)]
    if switch_branches:
        doubled = MeshBalance(
            orbit, 2 * harmonics, base_periods=2, samples_per_cycle=BALANCE_SAMPLES
        )
        doublings = [f for f in primary.bifurcations if f.type == "period-doubling"]
        for bifurcation in doublings:
            if not _joined(branches, bifurcation, [f.parameter for f in doublings]):
                x2, direction = doubled_start(single, doubled, bifurcation)
                residual = ChordBalance(doubled, measures, settings.tolerance)
                branch = continue_branch(
                    residual,
                    x2,
                    bifurcation.parameter,
                    settings,
                    initial_tangent=direction,
                    period_multiple=2,
                    accept=residual.accept,
                    finished=_rejoined,
                )
                branches.append((rejoined_period_one(branch), doubled))
    return ContinuationResult(branches=[_with_states(b, hb) for b, hb in branches])


def _joined(
    branches: list[tuple[Branch, MeshBalance]], bifurcation: Bifurcation, doublings: list[float]
) -> bool:
    """A period-2 branch traced already rejoined the period-1 branch at this period doubling
    (``doublings``: the λ of all of them): it joins the two, and tracing from here would follow
    it back. A rejoined branch ends at the doubling it spans or, as its orbits repeat every
    cycle within :data:`PERIOD_ONE_DIFFERENCE` a few hertz before the doubling, at the one
    nearest its last point other than the one it left."""
    for b, _ in branches:
        if b.period_multiple != 2 or b.reason != REASON_REJOINED:
            continue
        if min(b.parameter) <= bifurcation.parameter <= max(b.parameter):
            return True
        others = [d for d in doublings if d != b.parameter[0]]
        if others and min(others, key=lambda d: abs(d - b.parameter[-1])) == bifurcation.parameter:
            return True
    return False


def _with_states(branch: Branch, solver: MeshBalance) -> Branch:
    """The branch with its HB coefficients replaced by the states (r, r') at θ = 0."""
    branch.y = [solver.state(x, lam) for x, lam in zip(branch.y, branch.parameter)]
    branch.bifurcations = [
        replace(f, y=solver.state(f.y, f.parameter)) for f in branch.bifurcations
    ]
    return branch
