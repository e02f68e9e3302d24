"""Newton's method for periodic orbits: at a fixed parameter, and along an arc-length hyperplane.

Both take a residual ``R(y, λ) -> Evaluation`` (:mod:`.branch`) and end on the evaluation at the
accepted point, so its Jacobians, multipliers and measures belong to the point returned.
"""

import math
import warnings
from collections.abc import Callable

import numpy as np
from scipy.linalg import LinAlgWarning, lu_factor, lu_solve

from gearvib.solver.periodic.branch import Evaluation

Residual = Callable[[np.ndarray, float], Evaluation]


def solve_fixed(
    residual: Residual,
    y: np.ndarray,
    parameter: float,
    tolerance: float,
    max_iterations: int,
    step_tolerance: float = 0.0,
) -> tuple[np.ndarray, Evaluation, bool]:
    """Newton on R(y, λ) = 0 at fixed λ: (y, its evaluation, converged). Converged when
    ‖R‖ ≤ ``tolerance`` or the next step is below ``step_tolerance`` (for residuals that are
    step-wise at a small scale, as sampled discontinuous forces)."""
    y = np.array(y, dtype=float)
    for _ in range(max_iterations + 1):
        evaluation = residual(y, parameter)
        if _norm(evaluation.residual) <= tolerance:
            return y, evaluation, True
        step = _solve(evaluation.jacobian_y, -evaluation.residual)
        if step is None:
            break
        if _norm(step) <= step_tolerance:
            return y, evaluation, True
        y = y + step
    return y, evaluation, False


def solve_on_plane(
    residual: Residual,
    z: np.ndarray,
    normal: np.ndarray,
    tolerance: float,
    max_iterations: int,
    step_tolerance: float = 0.0,
    divergence: float = math.inf,
) -> tuple[np.ndarray, Evaluation, int] | None:
    """Newton on R(y, λ) = 0 with (z' − z)·normal = 0, z = (y, λ): (z', evaluation, iterations),
    or None when it does not converge (criteria as :func:`solve_fixed`) or its residual grows
    beyond ``divergence`` times the first one."""
    anchor = np.array(z, dtype=float)
    z = anchor.copy()
    bordered = _BorderedSolver(normal)
    for iteration in range(max_iterations + 1):
        evaluation = residual(z[:-1], float(z[-1]))
        r = evaluation.residual
        size = _norm(r)
        if not math.isfinite(size):
            return None
        if size <= tolerance:
            return z, evaluation, iteration
        if iteration == 0:
            first = size
        elif size > divergence * first:
            return None
        if iteration == max_iterations:
            return None
        step = bordered.solve(evaluation, -np.append(r, normal @ (z - anchor)))
        if step is None:
            return None
        if _norm(step) <= step_tolerance:
            return z, evaluation, iteration
        z = z + step
    return None


def tangent(evaluation: Evaluation, previous: np.ndarray) -> np.ndarray:
    """Unit null vector of [∂R/∂y, ∂R/∂λ] oriented along ``previous``."""
    rhs = np.zeros(previous.size)
    rhs[-1] = 1.0
    t = _solve(_bordered(evaluation, previous), rhs)
    if t is None:
        return previous / _norm(previous)
    return t / _norm(t)


def _bordered(evaluation: Evaluation, row: np.ndarray) -> np.ndarray:
    """[[∂R/∂y, ∂R/∂λ], [row]]."""
    n = evaluation.jacobian_y.shape[0]
    matrix = np.empty((n + 1, n + 1))
    matrix[:n, :n] = evaluation.jacobian_y
    matrix[:n, n] = evaluation.jacobian_parameter
    matrix[n] = row
    return matrix


class _BorderedSolver:
    """Solves with [[∂R/∂y, ∂R/∂λ], [row]], factorised once for as long as the evaluations
    carry the same Jacobian arrays (a chord Newton's frozen ones)."""

    def __init__(self, row: np.ndarray) -> None:
        self.row = row
        self.jacobians: tuple[np.ndarray, np.ndarray] | None = None
        self.factors: tuple[np.ndarray, np.ndarray] | None = None

    def solve(self, evaluation: Evaluation, rhs: np.ndarray) -> np.ndarray | None:
        held = self.jacobians
        if (
            held is None
            or held[0] is not evaluation.jacobian_y
            or held[1] is not evaluation.jacobian_parameter
        ):
            self.jacobians = (evaluation.jacobian_y, evaluation.jacobian_parameter)
            matrix = _bordered(evaluation, self.row)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", LinAlgWarning)
                self.factors = lu_factor(matrix, check_finite=False)
        assert self.factors is not None
        step = lu_solve(self.factors, rhs, check_finite=False)
        return step if math.isfinite(float(step @ step)) else None


def _norm(v: np.ndarray) -> float:
    return math.sqrt(float(v @ v))


def _solve(matrix: np.ndarray, rhs: np.ndarray) -> np.ndarray | None:
    try:
        step = np.linalg.solve(matrix, rhs)
    except np.linalg.LinAlgError:
        return None
    return step if math.isfinite(float(step @ step)) else None
