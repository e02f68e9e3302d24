"""Pseudo-arc-length continuation on problems with closed-form folds."""

from dataclasses import replace

import numpy as np

from gearvib.solver.periodic.arclength import ContinuationSettings, continue_branch
from gearvib.solver.periodic.branch import (
    REASON_BUDGET,
    REASON_STALLED,
    REASON_START,
    Evaluation,
)


def _circle(y: np.ndarray, parameter: float) -> Evaluation:
    """y² + λ² = 1: folds in λ at λ = ±1 (y = 0)."""
    return Evaluation(
        residual=np.array([y[0] ** 2 + parameter**2 - 1.0]),
        jacobian_y=np.array([[2.0 * y[0]]]),
        jacobian_parameter=np.array([2.0 * parameter]),
        measures={"y": float(y[0])},
    )


def test_fold_of_a_circle_is_located_and_the_branch_turns() -> None:
    settings = ContinuationSettings(-0.5, 2.0, step=0.05, step_max=0.2, max_points=400)
    branch = continue_branch(_circle, np.array([0.9]), -0.5, settings)
    folds = [b for b in branch.bifurcations if b.type == "fold"]
    # closed form: the fold is at λ = 1, y = 0; bisection to 2⁻²⁰ of a step
    assert abs(folds[0].parameter - 1.0) < 1e-6
    assert abs(folds[0].y[0]) < 1e-3
    assert np.all(np.abs(branch.measure("y") ** 2 + np.array(branch.parameter) ** 2 - 1) < 1e-8)
    assert min(branch.measure("y")) < 0  # came back on the lower half


def test_budget_and_bad_start_return_what_was_traced() -> None:
    settings = ContinuationSettings(-0.5, 2.0, step=0.01, step_max=0.01, max_points=10)
    branch = continue_branch(_circle, np.array([0.9]), -0.5, settings)
    assert (len(branch.parameter), branch.converged, branch.reason) == (10, False, REASON_BUDGET)
    none = continue_branch(_circle, np.array([0.9]), 1.5, settings)  # no solution for |λ| > 1
    assert (none.parameter, none.converged, none.reason) == ([], False, REASON_START)


def test_correction_floor_admits_the_correctors_own_offset() -> None:
    """With no share of the step allowed (max_correction 0), the circle's own correction (about
    step² / 2, 1.25e-3 at step 0.05, 5e-5 at the smallest step 0.01) counts as a jump unless
    within correction_floor: ten times the tolerance (1e-8) stalls the branch at its start; a
    floor of 0.01 traces it round the fold (closed form: λ = 1), also with the no-retrace
    checks on (tangents within 60°, chords not going back)."""
    strict = ContinuationSettings(
        -0.5, 2.0, step=0.05, step_min=0.01, step_max=0.05, max_points=400, max_correction=0.0
    )
    stalled = continue_branch(_circle, np.array([0.9]), -0.5, strict)
    assert (len(stalled.parameter), stalled.reason) == (1, REASON_STALLED)
    floored = replace(strict, correction_floor=0.01, min_tangent_cosine=0.5)
    branch = continue_branch(_circle, np.array([0.9]), -0.5, floored)
    folds = [b for b in branch.bifurcations if b.type == "fold"]
    assert abs(folds[0].parameter - 1.0) < 1e-6
    assert min(branch.measure("y")) < 0 and branch.converged
