"""Pseudo-arc-length continuation of periodic orbits in one parameter λ.

From a converged point z = (y, λ) with unit tangent t (null vector of [∂R/∂y, ∂R/∂λ]), the
predictor z + Δs·t is corrected by Newton on R = 0 and t·(z' − z_pred) = 0 (Keller). The step
grows after quick corrections and halves after failed ones; below ``step_min`` the branch stops
with ``converged`` False. Between neighbouring points a sign change of the tangent's λ component
is a fold; a change of the Floquet multipliers outside the unit circle a bifurcation
(:func:`.floquet.crossing_types`). Each is located by bisection along the chord, correcting on
planes normal to it, on its test function (t_λ for folds, the critical multiplier otherwise).

A residual whose Newton steps do not give the multipliers (harmonic balance) passes ``accept``:
it completes the evaluation of every point the continuation keeps (the start, each corrected
point, each bisection point), e.g. with multipliers from the orbit's sampled stiffness, so the
corrector's own iterations stay cheap.
"""

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from gearvib.solver.periodic.branch import (
    REASON_BUDGET,
    REASON_RANGE,
    REASON_STALLED,
    REASON_START,
    Bifurcation,
    Branch,
    Evaluation,
)
from gearvib.solver.periodic.floquet import UNIT_TOLERANCE, critical_multiplier, crossing_types
from gearvib.solver.periodic.newton import Residual, solve_fixed, solve_on_plane, tangent

Accept = Callable[[np.ndarray, Evaluation, bool], Evaluation]
"""(z = (y, λ), the corrector's evaluation there, whether the point is kept with its measures
or only tested in a bisection) → the point's full evaluation."""


def _as_is(z: np.ndarray, evaluation: Evaluation, measured: bool) -> Evaluation:
    return evaluation


@dataclass(frozen=True)
class ContinuationSettings:
    """Step control and stopping of a continuation (arc length in the units of (y, λ))."""

    parameter_min: float
    parameter_max: float
    step: float = 0.01
    step_min: float = 1e-6
    step_max: float = 0.05
    max_points: int = 2000
    tolerance: float = 1e-9
    step_tolerance: float = 0.0
    max_iterations: int = 8
    fast_iterations: int = 3
    bisections: int = 20
    min_tangent_cosine: float = -1.0
    """A step whose new tangent makes a larger angle with the old one, or whose corrected point
    lies behind the old one along it, is retried at half the step (−1: never; sharply bending
    branches with a noisy corrector need e.g. 0.9, else the corrector can land on the part of
    the branch already traced)."""
    divergence: float = np.inf
    """A correction whose residual grows beyond this multiple of its first one is abandoned at
    once (the step halves), instead of iterated to ``max_iterations`` (for correctors whose
    iterations are costly; a contact oscillator's Newton passes through such growth and
    converges)."""
    max_correction: float = np.inf
    """A step whose corrector moved the predicted point by more than this times the step (plus
    ``correction_floor``) is retried at half the step (a large correction is the mark of a jump
    to another branch)."""
    correction_floor: float = 0.0
    """The corrector's own noise in the state, allowed to any correction besides
    ``max_correction`` (at least ten times ``tolerance``; more where the residual's floor is
    non-smooth and the Jacobian nearly singular, as next to a fold, where a residual within
    ``tolerance`` leaves the point further off)."""


def continue_branch(
    residual: Residual,
    y: np.ndarray,
    parameter: float,
    settings: ContinuationSettings,
    *,
    direction: float = 1.0,
    initial_tangent: np.ndarray | None = None,
    period_multiple: int = 1,
    accept: Accept = _as_is,
    finished: Callable[[Branch], str] = lambda branch: "",
) -> Branch:
    """Trace the branch through (y, λ); ``initial_tangent`` starts it in a chosen direction
    (branch switching), otherwise along +λ × ``direction``; ``accept`` completes the
    evaluation of each point kept (see the module docstring); the branch ends (converged) as soon
    as ``finished`` returns a reason for it."""
    branch = Branch(period_multiple=period_multiple)
    y, evaluation, ok = solve_fixed(
        residual, y, parameter, settings.tolerance, settings.max_iterations, settings.step_tolerance
    )
    if not ok:
        branch.reason = REASON_START
        return branch
    z = np.append(y, parameter)
    evaluation = accept(z, evaluation, True)
    if initial_tangent is None:
        guess = np.zeros(z.size)
        guess[-1] = direction
        t = tangent(evaluation, guess)
    else:
        # at a branch point [∂R/∂y, ∂R/∂λ] has two null vectors: take the chosen one as it is
        t = initial_tangent / np.linalg.norm(initial_tangent)
    _record(branch, z, evaluation)
    step = settings.step
    while True:
        if len(branch.parameter) >= settings.max_points:
            branch.reason = REASON_BUDGET
            return branch
        predicted = z + step * t
        corrected = _correct(residual, predicted, t, settings, accept)
        # a switched branch leaves the bifurcation along t only to first order: its first
        # correction (in λ, second order) may be large without being a jump to another branch
        switched_start = initial_tangent is not None and len(branch.parameter) == 1
        if (
            corrected is not None
            and not switched_start
            and _far(corrected[0], predicted, step, settings)
        ):
            corrected = None
        if corrected is None:
            step *= 0.5
            if step < settings.step_min:
                branch.reason = REASON_STALLED
                return branch
            continue
        z_new, new, iterations = corrected
        t_new = tangent(new, t)
        if _turned_back(z_new - z, t, t_new, settings.min_tangent_cosine) or _retraced(
            branch, z, z_new, settings.min_tangent_cosine
        ):
            step *= 0.5
            if step < settings.step_min:
                branch.reason = REASON_STALLED
                return branch
            continue
        # a switched branch starts on the bifurcation itself: nothing to detect on its first step
        if not switched_start:
            _detect(residual, branch, (z, evaluation, t), (z_new, new, t_new), settings, accept)
        _record(branch, z_new, new)
        z, evaluation, t = z_new, new, t_new
        reason = finished(branch)
        if reason:
            branch.converged, branch.reason = True, reason
            return branch
        if not settings.parameter_min <= z[-1] <= settings.parameter_max:
            branch.converged, branch.reason = True, REASON_RANGE
            return branch
        if iterations <= settings.fast_iterations:
            step = min(step * 1.5, settings.step_max)
        elif iterations >= settings.max_iterations - 1:
            step = max(step * 0.5, settings.step_min)


def _far(z: np.ndarray, predicted: np.ndarray, step: float, settings: ContinuationSettings) -> bool:
    floor = max(settings.correction_floor, 10.0 * settings.tolerance)
    limit = settings.max_correction * step + floor
    return bool(np.linalg.norm(z - predicted) > limit)


def _retraced(branch: Branch, z: np.ndarray, z_new: np.ndarray, cosine: float) -> bool:
    """The step went back along the previous one: its chord makes an obtuse angle with the
    chord that reached z (a corrector landing on the part of the branch already traced, which
    the tangents alone miss where the Jacobians are noisy, as at a sharp fold)."""
    if cosine <= -1.0 or len(branch.parameter) < 2:
        return False
    before = np.append(branch.y[-2], branch.parameter[-2])
    return bool((z_new - z) @ (z - before) <= 0.0)


def _turned_back(chord: np.ndarray, t: np.ndarray, t_new: np.ndarray, cosine: float) -> bool:
    """The step turned by more than ``cosine`` allows, or went backwards along t."""
    if cosine <= -1.0:
        return False
    return bool(t_new @ t < cosine or chord @ t <= 0.0)


def _correct(
    residual: Residual,
    z: np.ndarray,
    normal: np.ndarray,
    settings: ContinuationSettings,
    accept: Accept,
    measured: bool = True,
) -> tuple[np.ndarray, Evaluation, int] | None:
    corrected = solve_on_plane(
        residual,
        z,
        normal,
        settings.tolerance,
        settings.max_iterations,
        settings.step_tolerance,
        settings.divergence,
    )
    if corrected is None:
        return None
    z_new, evaluation, iterations = corrected
    return z_new, accept(z_new, evaluation, measured), iterations


def _record(branch: Branch, z: np.ndarray, evaluation: Evaluation) -> None:
    values = evaluation.multipliers
    largest = float(np.max(np.abs(values))) if values is not None and values.size else np.nan
    branch.parameter.append(float(z[-1]))
    branch.y.append(z[:-1].copy())
    branch.stable.append(bool(largest <= 1.0 + UNIT_TOLERANCE) if values is not None else True)
    branch.max_multiplier_abs.append(largest)
    branch.multipliers.append(values if values is not None else np.zeros(0))
    branch.measures.append(dict(evaluation.measures))


def _detect(
    residual: Residual,
    branch: Branch,
    before: tuple[np.ndarray, Evaluation, np.ndarray],
    after: tuple[np.ndarray, Evaluation, np.ndarray],
    settings: ContinuationSettings,
    accept: Accept,
) -> None:
    """Locate and append the bifurcations between two neighbouring points."""
    turned = np.sign(before[2][-1]) != np.sign(after[2][-1])
    m_before, m_after = before[1].multipliers, after[1].multipliers
    if m_before is None or m_after is None:
        kinds = ["fold"] if turned else []
    else:
        kinds = crossing_types(m_before, m_after, bool(turned))
    for kind in kinds:
        z, evaluation = _locate(residual, before, after, kind, settings, accept)
        branch.bifurcations.append(
            Bifurcation(
                parameter=float(z[-1]),
                y=z[:-1].copy(),
                type=kind,
                index=len(branch.parameter),
                measures=dict(evaluation.measures),
            )
        )


def _test(evaluation: Evaluation, kind: str, previous_tangent: np.ndarray) -> float:
    if kind == "fold" or evaluation.multipliers is None:
        return float(tangent(evaluation, previous_tangent)[-1])
    return critical_multiplier(evaluation.multipliers, kind)


def _locate(
    residual: Residual,
    before: tuple[np.ndarray, Evaluation, np.ndarray],
    after: tuple[np.ndarray, Evaluation, np.ndarray],
    kind: str,
    settings: ContinuationSettings,
    accept: Accept,
) -> tuple[np.ndarray, Evaluation]:
    """Root of the test function on the chord between the two points by false position with
    the Illinois halving (superlinear where the test function is smooth, a bisection's bracket
    where it is not), until the bracket or the last move is below 2^−``bisections`` of the
    chord, at most ``bisections`` corrections; the better end when a correction fails."""
    (z_a, e_a, t_a), (z_b, e_b, _) = before, after
    chord = z_b - z_a
    normal = chord / np.linalg.norm(chord)
    lo, hi = 0.0, 1.0
    f_lo, f_hi = _test(e_a, kind, t_a), _test(e_b, kind, t_a)
    width = 0.5**settings.bisections
    best, tested, side = (z_b, e_b), False, 0
    for _ in range(settings.bisections):
        middle = _false_position(lo, hi, f_lo, f_hi)
        corrected = _correct(residual, z_a + middle * chord, normal, settings, accept, False)
        if corrected is None:
            break
        z_m, e_m, _ = corrected
        f_m = _test(e_m, kind, t_a)
        best, tested = (z_m, e_m), True
        if np.sign(f_m) == np.sign(f_lo):
            moved, lo, f_lo = middle - lo, middle, f_m
            f_hi = 0.5 * f_hi if side == -1 else f_hi
            side = -1
        else:
            moved, hi, f_hi = hi - middle, middle, f_m
            f_lo = 0.5 * f_lo if side == 1 else f_lo
            side = 1
        if hi - lo < width or moved < width:
            break
    return (best[0], accept(best[0], best[1], True)) if tested else best


def _false_position(lo: float, hi: float, f_lo: float, f_hi: float) -> float:
    """Where the line through the bracket's ends crosses zero (its middle when they do not
    bracket a sign change or the crossing is at an end)."""
    if np.sign(f_lo) == np.sign(f_hi) or f_lo == f_hi:
        return 0.5 * (lo + hi)
    x = lo + (hi - lo) * f_lo / (f_lo - f_hi)
    return x if lo < x < hi else 0.5 * (lo + hi)
