"""Long integration of the gear pair at one mesh frequency, characterised where no stable
periodic orbit exists (issue 18 item 4).

From a start state at mesh phase θ = 0 (the unstable period-1 orbit of the continuation, nudged
along its most unstable Floquet direction, or any state) the period map of :mod:`.period_map`
carries Eq. (3.6) cycle by cycle: after ``transient_cycles`` each cycle's monodromy and the
DTE at the map's sample phases are kept for ``cycles`` cycles and handed to
:func:`~gearvib.solver.periodic.motion_character.characterise`, which labels the motion
periodic, quasi-periodic or irregular from the DTE's repeats and the Lyapunov exponents (per
mesh cycle), with the DTE's spectral lines as evidence; the DTE at θ = 0 and a quarter cycle
later are the Poincaré-section points.
"""

from dataclasses import dataclass

import numpy as np

from gearvib.solver.pair.orbit_system import FREQUENCY_SCALE_HZ, OrbitSystem
from gearvib.solver.pair.orbits import SHOOTING_TOLERANCE
from gearvib.solver.pair.period_map import PairPeriodMap
from gearvib.solver.periodic.branch import Branch
from gearvib.solver.periodic.motion_character import MotionCharacter, characterise
from gearvib.solver.periodic.shooting import shoot

NUDGE = 1e-3
"""Size of the push off an unstable orbit along its most unstable direction (reduced units)."""


@dataclass(frozen=True)
class SurveyStart:
    """Where a survey starts: a state at θ = 0 and the orbit it was taken from."""

    y: np.ndarray
    orbit_stable: bool
    orbit_max_multiplier_abs: float


@dataclass(frozen=True)
class MotionSurvey:
    """A characterised long integration at one mesh frequency."""

    mesh_frequency_Hz: float
    character: MotionCharacter
    section_dte_um: np.ndarray
    """DTE at θ = 0 of each kept cycle (µm)."""
    section_dte_quarter_um: np.ndarray
    """DTE a quarter cycle later in the same cycle (µm): the section's second coordinate."""
    contact_loss_fraction: float


def unstable_start(period_map: PairPeriodMap, y: np.ndarray, lam: float) -> np.ndarray:
    """The orbit state ``y`` pushed by :data:`NUDGE` along the eigenvector of its largest
    Floquet multiplier (real part; a complex pair's plane is entered through it)."""
    _, monodromy, _ = period_map(y, lam, 1)
    values, vectors = np.linalg.eig(monodromy)
    direction = np.real(vectors[:, int(np.argmax(np.abs(values)))])
    return y + NUDGE * direction / max(float(np.max(np.abs(direction))), 1e-300)


def start_from_branch(orbit: OrbitSystem, branch: Branch, mesh_frequency_Hz: float) -> SurveyStart:
    """The orbit of ``branch`` at ``mesh_frequency_Hz``: shooting from the nearest traced point
    (that point itself if shooting does not converge), nudged off it if it is unstable."""
    period_map = PairPeriodMap(orbit)
    lam = mesh_frequency_Hz / FREQUENCY_SCALE_HZ
    nearest = int(np.argmin(np.abs(np.asarray(branch.parameter) - lam)))
    shot = shoot(period_map, branch.y[nearest], lam, tolerance=SHOOTING_TOLERANCE)
    if shot.converged:
        y, stable, largest = shot.y, shot.stable, float(np.max(np.abs(shot.multipliers)))
    else:
        y, stable = branch.y[nearest], branch.stable[nearest]
        largest = branch.max_multiplier_abs[nearest]
    start = y if stable else unstable_start(period_map, y, lam)
    return SurveyStart(start, stable, largest)


def survey_motion(
    orbit: OrbitSystem,
    start: np.ndarray,
    mesh_frequency_Hz: float,
    transient_cycles: int,
    cycles: int,
) -> MotionSurvey:
    """Integrate ``transient_cycles`` + ``cycles`` mesh cycles from ``start`` (reduced scaled
    state at θ = 0) and characterise the last ``cycles``."""
    period_map = PairPeriodMap(orbit)
    lam = mesh_frequency_Hz / FREQUENCY_SCALE_HZ
    y = np.asarray(start, dtype=float)
    for _ in range(transient_cycles):
        y, _, _ = period_map(y, lam, 1)
    jacobians = np.empty((cycles, y.size, y.size))
    dte: list[np.ndarray] = []
    lost = 0.0
    for k in range(cycles):
        y, jacobians[k], _ = period_map(y, lam, 1)
        dte.append(orbit.physical(period_map.record.r) @ orbit.setup.system.dte_row * 1e6)
        lost += period_map.record.contact_loss_fraction
    signal = np.concatenate(dte)
    samples = dte[0].size
    return MotionSurvey(
        mesh_frequency_Hz=mesh_frequency_Hz,
        character=characterise(signal, samples, jacobians),
        section_dte_um=np.array([cycle[0] for cycle in dte]),
        section_dte_quarter_um=np.array([cycle[samples // 4] for cycle in dte]),
        contact_loss_fraction=lost / cycles,
    )
