"""Continuation of the gear pair's periodic orbits by the condensed harmonic balance
(:mod:`.mesh_balance`), with Floquet stability at the points kept.

The corrector is a chord Newton: every iteration evaluates the residual alone (the mesh force
at the AFT samples, no tangent) against the Jacobians of the last point kept; each kept point
(:meth:`ChordBalance.accept`) gets a full evaluation, whose mesh tangent at the AFT samples gives
its Floquet multipliers through :func:`~gearvib.solver.periodic.split_monodromy.split_monodromy`
and whose Jacobians serve the next tangent and corrector. The per-point quantities are those of
the time sweeps over the orbit at their sample phases. A period-2 branch leaves a period
doubling along the null vector of the half-order block of the period-2 harmonic balance (which
decouples from the integer orders on a period-1 orbit, and is singular where a multiplier is
−1).
"""

from collections.abc import Callable

import numpy as np

from gearvib.solver.pair.mesh_balance import MeshBalance
from gearvib.solver.pair.mesh_coordinates import sampled_force
from gearvib.solver.pair.orbit_system import FREQUENCY_SCALE_HZ
from gearvib.solver.periodic.branch import Bifurcation, Evaluation
from gearvib.solver.periodic.floquet import multipliers
from gearvib.solver.periodic.split_monodromy import split_monodromy

OrbitMeasure = Callable[[np.ndarray, np.ndarray, float], dict[str, float]]
"""(r samples, mesh force F (N) samples, f_mesh (Hz)) → per-point quantities."""
MeasureFunction = Callable[[MeshBalance, np.ndarray, float], dict[str, float]]
CONTRACTION = 0.8
"""A chord iteration that leaves more than this share of the previous residual refreshes the
Jacobians."""


def balance_multipliers(balance: MeshBalance, x: np.ndarray, lam: float) -> np.ndarray:
    """Floquet multipliers of the orbit x at λ from the mesh tangent at its AFT samples (those
    of the last full evaluation when it was at (x, λ))."""
    last = balance.last
    if last is None or last[1] != lam or not np.array_equal(last[0], x):
        balance(x, lam)
        last = balance.last
    assert last is not None and last[2].tangent is not None
    m = balance.modes
    forcing = (last[2].tangent - m.mesh_stiffness) / lam**2
    monodromy = split_monodromy(
        m.omega_squared / lam**2,
        m.damping / lam,
        m.rows,
        forcing,
        2 * np.pi * balance.base_periods,
    )
    return multipliers(monodromy)


def _period_one_difference(r: np.ndarray) -> float:
    """max |r(θ + 2π) − r(θ)| / max |r − mean| over a two-cycle record (0 for one cycle)."""
    half = r.shape[0] // 2
    if r.shape[0] < 2 or r.shape[0] % 2:
        return 0.0
    spread = max(float(np.abs(r - r.mean(axis=0)).max()), 1e-300)
    return float(np.abs(r[half:] - r[:half]).max()) / spread


def orbit_samples(balance: MeshBalance, x: np.ndarray, lam: float) -> tuple[np.ndarray, np.ndarray]:
    """r and the mesh force F (N) at the time sweeps' sample phases over the orbit's cycles."""
    orbit = balance.orbit
    count = orbit.setup.settings.samples_per_cycle * balance.base_periods
    theta = 2 * np.pi * np.arange(count) / orbit.setup.settings.samples_per_cycle
    r = balance.coordinates(x, lam, theta)
    z = np.ascontiguousarray(r @ orbit.projection.T)
    force = sampled_force(balance.grid, z, np.mod(theta / (2 * np.pi), 1.0))
    return r, force[:, 0]


class ChordBalance:
    """The residual of :class:`MeshBalance` for the continuation: residual alone against the
    Jacobians of the last point kept, full evaluations with multipliers and measures by
    :meth:`accept`. Where an iteration contracts the residual by less than
    :data:`CONTRACTION` (far from the last point kept, or next to a pitchfork, where the kept
    Jacobian is singular on the new branch), the Jacobians are refreshed there. The first
    point's Jacobians are not kept (a switched branch starts on the bifurcation, where they are
    singular along it): the first step is corrected by full Newton."""

    def __init__(self, balance: MeshBalance, measures: MeasureFunction, tolerance: float) -> None:
        self.balance = balance
        self.measures = measures
        self.tolerance = tolerance
        self.frozen: Evaluation | None = None
        self.previous = np.inf
        self.started = False

    def __call__(self, x: np.ndarray, lam: float) -> Evaluation:
        """R(x, λ) with the kept Jacobians, or refreshed ones (see the class docstring)."""
        if self.frozen is None:
            return self.balance(x, lam)
        residual = self.balance.residual(x, lam)
        size = float(np.linalg.norm(residual))
        slow = size > CONTRACTION * self.previous
        self.previous = np.inf if size <= self.tolerance else size
        if slow and size > self.tolerance:
            self.frozen = self.balance(x, lam)
            return self.frozen
        return Evaluation(
            residual=residual,
            jacobian_y=self.frozen.jacobian_y,
            jacobian_parameter=self.frozen.jacobian_parameter,
        )

    def accept(self, z: np.ndarray, evaluation: Evaluation, measured: bool) -> Evaluation:
        """The full evaluation of a point z = (x, λ): Jacobians, multipliers and (``measured``)
        the per-point quantities (an evaluation with multipliers is completed, not redone)."""
        x, lam = z[:-1], float(z[-1])
        if evaluation.multipliers is None:
            evaluation = self.balance(x, lam)
            if self.started:
                self.frozen, self.previous = evaluation, np.inf
            self.started = True
            values = balance_multipliers(self.balance, x, lam)
        else:
            values = evaluation.multipliers
        return Evaluation(
            residual=evaluation.residual,
            jacobian_y=evaluation.jacobian_y,
            jacobian_parameter=evaluation.jacobian_parameter,
            multipliers=values,
            measures=self.measures(self.balance, x, lam) if measured else {},
        )


def point_measures(measure: OrbitMeasure) -> MeasureFunction:
    """Per-point quantities from ``measure(r, F, f_mesh)`` plus the contact loss and the
    period-one difference."""

    def read(balance: MeshBalance, x: np.ndarray, lam: float) -> dict[str, float]:
        r, force = orbit_samples(balance, x, lam)
        values = measure(r, force, lam * FREQUENCY_SCALE_HZ)
        values["contact_loss_fraction"] = float(np.mean(force <= 0.0))
        values["period_one_difference"] = _period_one_difference(r)
        return values

    return read


def doubled_start(
    single: MeshBalance, doubled: MeshBalance, bifurcation: Bifurcation
) -> tuple[np.ndarray, np.ndarray]:
    """The period-1 orbit of a period doubling in the period-2 basis and the unit tangent
    (half-order null vector, 0 in λ) along which the period-2 branch leaves it."""
    c = bifurcation.y.reshape(-1, 3)
    coefficients = np.zeros((2 * doubled.harmonics + 1, 3))
    coefficients[0] = c[0]
    rows = min(single.harmonics, doubled.harmonics // 2)
    coefficients[3 : 4 * rows : 4] = c[1 : 2 * rows : 2]
    coefficients[4 : 4 * rows + 1 : 4] = c[2 : 2 * rows + 1 : 2]
    x = coefficients.reshape(-1)
    jacobian = doubled(x, bifurcation.parameter).jacobian_y
    odd = np.zeros((2 * doubled.harmonics + 1, 3), dtype=bool)
    odd[1::4] = odd[2::4] = True
    index = np.flatnonzero(odd.reshape(-1))
    _, _, vt = np.linalg.svd(jacobian[np.ix_(index, index)])
    direction = np.zeros(x.size + 1)
    direction[index] = vt[-1]
    return x, direction
