"""Static solution of the 12-DOF pair on bearings, Eqs. (2.7)–(2.14) and Section 2.3.1.

Equilibrium: g(q, pos) + B q = f_T (+ an E2 moment λ on the pinion when the relative twist
γ = θ_p − θ_g is specified, as in Section 2.3.3). For a fixed contact set the mesh is linear,
g = Wᵀ S (W q − h cos ψ) (Eq. 2.9/2.10), so the Section 2.3.1 iteration solves one linear system
per contact set, starting from full contact (q* = 0, H = 1), and re-evaluates the exact contact
state at the new q. It stops at a fixed point (the residual is then round-off).

With Eq. (2.30) the segment forces jump when a segment leaves contact, and the iteration can
cycle (docs/readings.md#r2-8). A detected cycle is resolved as a complementarity problem: the
segments that toggle get a contact weight η ∈ [0, 1] (the set-valued Heaviside at ε = 0) meeting the
complementarity conditions, solved by projected Gauss–Seidel with an exact 1-D solve per
segment (ε_i falls as η_i grows); the others keep their exact state.
Such a solution is reported with ``fractional_segments > 0``. ``converged`` is true only when the
contact state is consistent and the relative equilibrium residual is below ``tolerance``.

Free DOFs default to all but the gear rotation β_g (index 8), which fixes the rigid-body rotation
that bearings without rotational stiffness leave free; constrained DOFs keep their q0 values.
"""

from dataclasses import dataclass

import numpy as np

from gearvib.solver.mesh.equivalent_stiffness import THETA_G, THETA_P
from gearvib.solver.mesh.force import MeshState, PairMesh, PositionSystem
from gearvib.solver.mesh.spring_network import weighted_stiffness

DEFAULT_FREE_DOFS = (0, 1, 2, 3, 4, 5, 6, 7, 9, 10, 11)
_ROTATIONS = (0, 1, 2, 6, 7, 8)


@dataclass(frozen=True)
class StaticSolution:
    """Result of :func:`solve_static`, SI. ``residual`` is relative (rotation rows / r_p)."""

    q: np.ndarray
    converged: bool
    iterations: int
    residual: float
    state: MeshState
    weights: np.ndarray
    applied_twist_moment_Nm: float
    fractional_segments: int
    message: str


def _solve(matrix: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Gauss elimination; minimum-norm least squares when the matrix is singular (e.g. both
    rotations free on bearings without rotational stiffness: a rigid-body rotation)."""
    try:
        x = np.linalg.solve(matrix, rhs)
        if np.all(np.isfinite(x)) and np.abs(matrix @ x - rhs).max() <= 1e-10 * max(
            np.abs(rhs).max(), 1e-300
        ):
            return x
    except np.linalg.LinAlgError:
        pass
    return np.linalg.lstsq(matrix, rhs, rcond=1e-13)[0]


class _Problem:
    """The linear system of one contact state, with fixed DOFs and the optional twist constraint."""

    def __init__(
        self,
        mesh: PairMesh,
        system: PositionSystem,
        bearings: np.ndarray,
        f_t: np.ndarray,
        q_fixed: np.ndarray,
        free: np.ndarray,
        twist_rad: float | None,
    ) -> None:
        self.mesh, self.system, self.bearings, self.f_t = mesh, system, bearings, f_t
        self.q_fixed, self.free, self.twist_rad = q_fixed, free, twist_rad
        self.scale = np.ones(12)
        self.scale[list(_ROTATIONS)] = 1.0 / mesh.frame.base_radius_pinion_m

    def solve(self, weights: np.ndarray) -> tuple[np.ndarray, float]:
        """(q, λ) for fixed contact weights."""
        rows = self.system.rows
        if self.mesh.network == "series":
            s = self.mesh.segment_matrix(self.system, weights)
            matrix = rows.T @ s @ rows + self.bearings
            modification = rows.T @ (s @ self.system.offset_m)
        else:
            k = weighted_stiffness(self.system.length_m, weights, self.mesh.k_c, self.mesh.k_b)
            weighted_rows = rows * k[:, None]
            matrix = weighted_rows.T @ rows + self.bearings
            modification = weighted_rows.T @ self.system.offset_m
        rhs = self.f_t - modification - matrix @ self.q_fixed
        free = self.free
        d = self.scale[free]
        a = matrix[np.ix_(free, free)] * d[:, None] * d[None, :]
        r = rhs[free] * d
        if self.twist_rad is not None:
            i_p, i_g = list(free).index(THETA_P), list(free).index(THETA_G)
            n = free.shape[0]
            # The multiplier column and constraint row are scaled to the matrix so that lstsq
            # does not truncate the bordered system's smallest singular value.
            kappa = float(np.abs(a).max()) / d[i_p]
            bordered = np.zeros((n + 1, n + 1))
            bordered[:n, :n] = a
            bordered[i_p, n] = -d[i_p] * kappa
            bordered[n, i_p], bordered[n, i_g] = d[i_p] * kappa, -d[i_g] * kappa
            target = self.twist_rad - (self.q_fixed[THETA_P] - self.q_fixed[THETA_G])
            solution = _solve(bordered, np.append(r, target * kappa))
            x, moment = solution[:n], float(solution[n]) * kappa
        else:
            x, moment = _solve(a, r), 0.0
        q = self.q_fixed.copy()
        q[free] += x * d
        return q, moment

    def residual(self, q: np.ndarray, moment: float, weights: np.ndarray) -> float:
        """Relative equilibrium residual on the free DOFs (rotation rows divided by r_p)."""
        s = self.mesh.segment_matrix(self.system, weights)
        g = self.system.rows.T @ (s @ (self.system.rows @ q + self.system.offset_m))
        applied = self.f_t.copy()
        applied[THETA_P] += moment
        bq = self.bearings @ q
        r = ((g + bq - applied) * self.scale)[self.free]
        reference = max(
            np.abs(applied * self.scale).max(),
            np.abs(bq * self.scale).max(),
            np.abs(g * self.scale).max(),
            1e-300,
        )
        return float(np.abs(r).max() / reference)

    def gaps(self, q: np.ndarray, weights: np.ndarray) -> np.ndarray:
        """Local deflections ε_i = δ_i − δ_b (m) for the given weights (Eq. 2.27).

        δ_b = F / k_b, and F = Σ k_i δ_i for both laws (the series matrix has row sums k_i).
        """
        k = weighted_stiffness(self.system.length_m, weights, self.mesh.k_c, self.mesh.k_b)
        delta = self.system.rows @ q + self.system.offset_m
        return delta - float(k @ delta) / self.mesh.k_b


def _root_in_unit_interval(func, f0: float, f1: float, tolerance: float) -> float:  # type: ignore[no-untyped-def]
    """Root of a function with f(0) > 0 > f(1) by the Illinois variant of regula falsi."""
    lo, hi, f_lo, f_hi = 0.0, 1.0, f0, f1
    x = 0.5
    for _ in range(60):
        x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        fx = func(x)
        if abs(fx) < tolerance or hi - lo < 1e-15:
            break
        if fx > 0:
            lo, f_lo = x, fx
            f_hi *= 0.5
        else:
            hi, f_hi = x, fx
            f_lo *= 0.5
    return x


def _resolve_cycle(
    problem: _Problem, base: np.ndarray, toggling: np.ndarray, max_sweeps: int = 60
) -> tuple[np.ndarray, np.ndarray, float, float]:
    """Contact weights η of the toggling segments from the complementarity conditions
    (η = 0, ε ≤ 0) or (η = 1, ε ≥ 0) or (0 < η < 1, ε = 0), by projected Gauss–Seidel with an
    exact 1-D solve per segment; returns (weights, q, λ, max violation / ε_ref)."""
    weights = base.copy()
    weights[toggling] = 0.5
    q_ref, _ = problem.solve(weights)
    reference = max(float(np.abs(problem.system.rows @ q_ref).max()), 1e-12)
    tolerance = 1e-13 * reference

    def gap(t: int, eta: float) -> float:
        weights[t] = eta
        q, _ = problem.solve(weights)
        return float(problem.gaps(q, weights)[t])

    for _ in range(max_sweeps):
        change = 0.0
        for t in toggling:
            old = weights[t]
            f0, f1 = gap(t, 0.0), gap(t, 1.0)
            if f0 <= 0.0:
                new = 0.0
            elif f1 >= 0.0:
                new = 1.0
            else:
                new = _root_in_unit_interval(lambda eta, t=t: gap(t, eta), f0, f1, tolerance)
            weights[t] = new
            change = max(change, abs(new - old))
        if change < 1e-12:
            break
    q, moment = problem.solve(weights)
    eps = problem.gaps(q, weights)[toggling]
    eta = weights[toggling]
    violation = np.where(
        eta <= 0.0, np.maximum(eps, 0.0), np.where(eta >= 1.0, np.maximum(-eps, 0.0), np.abs(eps))
    )
    return weights, q, moment, float(violation.max() / reference)


def solve_static(
    mesh: PairMesh,
    bearings: np.ndarray,
    torque_Nm: float,
    position: float,
    q0: np.ndarray | None = None,
    free_dofs: tuple[int, ...] | list[int] | np.ndarray | None = None,
    twist_rad: float | None = None,
    max_iterations: int = 30,
    tolerance: float = 1e-9,
    initial_weights: np.ndarray | None = None,
) -> StaticSolution:
    """Solve g(q, position) + B q = f_T(torque_Nm) for the free DOFs.

    ``q0`` gives the constrained DOFs' values (default 0); ``twist_rad`` imposes θ_p − θ_g by an
    E2 moment on the pinion (needs both twists free); ``initial_weights`` starts the contact
    iteration from a known state (default: full contact, as Section 2.3.1).
    """
    free = np.array(sorted(DEFAULT_FREE_DOFS if free_dofs is None else free_dofs), dtype=int)
    if twist_rad is not None and not {THETA_P, THETA_G} <= set(free.tolist()):
        raise ValueError("a specified twist needs both θ_p (1) and θ_g (7) free")
    system = mesh.position_system(position)
    q_fixed = np.zeros(12) if q0 is None else np.asarray(q0, float).copy()
    q_fixed[free] = 0.0
    problem = _Problem(
        mesh, system, bearings, mesh.torque_vector(torque_Nm), q_fixed, free, twist_rad
    )
    slots = system.length_m > 0
    weights = (
        slots.astype(float)
        if initial_weights is None
        else np.asarray(initial_weights, float) * slots
    )
    history: list[bytes] = []
    fractional = np.zeros(0, dtype=int)
    complementarity = 0.0
    message = "iteration cap reached"
    consistent = False
    iterations = 0
    q, moment = q_fixed, 0.0
    for iterations in range(1, max_iterations + 1):
        q, moment = problem.solve(weights)
        exact = mesh.contact_weights(system, q)
        if fractional.size:
            exact[fractional] = weights[fractional]
        if np.array_equal(exact, weights):
            consistent = True
            message = (
                "contact state consistent" if not fractional.size else "toggling segments resolved"
            )
            break
        key = exact.astype(np.uint8).tobytes()
        if key in history:
            cycle = [np.frombuffer(k, dtype=np.uint8) for k in history[history.index(key) :]]
            toggling = np.flatnonzero(np.any(np.array(cycle) != cycle[0], axis=0))
            fractional = np.union1d(fractional, toggling)
            base = exact.copy()
            weights, q, moment, complementarity = _resolve_cycle(problem, base, fractional)
            history.clear()
            continue
        history.append(key)
        weights = exact
    residual = problem.residual(q, moment, weights)
    state = mesh.state_from_system(system, q, weights)
    n_fractional = int(np.sum((weights > 0) & (weights < 1)))
    return StaticSolution(
        q=q,
        converged=consistent and residual < tolerance and complementarity < 1e-9,
        iterations=iterations,
        residual=residual,
        state=state,
        weights=weights,
        applied_twist_moment_Nm=moment,
        fractional_segments=n_fractional,
        message=message,
    )
