"""Numerical check of the phasing rules (the future work of Section 7.2.4).

Take the periodic mesh loads of one planet (force and moment, 3-D, on the sun and on the ring,
over one mesh cycle, planet frame Bⁱ), give every planet its own copy delayed by its mesh phase
(Eq. 6.4), turn it by the planet position into B¹ (Eqs. 6.1, 6.5), add up the planets
(Eq. 6.6) in the time domain, and read the harmonics of the net loads on the sun, ring and
carrier from a discrete Fourier transform. Nothing of Tables 6.1/6.2 is used, so the result
shows which harmonics cancel.

The waveform is represented by its harmonics up to P (a trigonometric polynomial), so the time
shift is exact and the transform of the sum has no aliasing. The carrier takes, through each
planet bearing, the net mesh force on the planet and its mesh moment except the spin torque
about the planet axis (the planet turns freely; its inertia is neglected).
"""

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from gearvib.solver.phasing.rules import MEMBERS, PhasingRules
from gearvib.solver.planetary.mesh_waveform import waveform_harmonics

LOAD_GROUPS = ("radial_force", "tilting_moment", "axial_thrust", "torque")
CANCELLED_LEVEL = 1e-9
OFFERED_LEVEL = 1e-6


def synthesize(
    harmonics: NDArray[np.complex128], delay_cycles: float, samples: int
) -> NDArray[np.float64]:
    """Samples of x(τ + delay) on τ = 0, 1/M, … from its harmonics (exact time shift)."""
    p = np.arange(harmonics.shape[0])
    shifted = harmonics * np.exp(2j * np.pi * p * delay_cycles)[:, None]
    bins = np.zeros((samples // 2 + 1, harmonics.shape[1]), dtype=complex)
    bins[0] = shifted[0] * samples
    bins[1 : harmonics.shape[0]] = shifted[1:] * samples / 2
    return np.fft.irfft(bins, n=samples, axis=0)


def rotate_loads(loads: NDArray[np.float64], angle_rad: float) -> NDArray[np.float64]:
    """(M, 6) force and moment samples turned by ``angle_rad`` about E3 (Q_i of Eq. 6.1)."""
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    q = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return np.hstack([loads[:, :3] @ q.T, loads[:, 3:] @ q.T])


def carrier_loads(
    sun: NDArray[np.float64], ring: NDArray[np.float64], carrier_radius_m: float
) -> NDArray[np.float64]:
    """Load on the carrier from one planet (planet frame), moment about the central axis."""
    force_on_planet = -(sun[:, :3] + ring[:, :3])
    moment_on_planet = -(sun[:, 3:] + ring[:, 3:])
    centre = np.array([carrier_radius_m, 0.0, 0.0])
    spin = moment_on_planet[:, 2] - np.cross(centre, force_on_planet)[:, 2]
    moment = moment_on_planet.copy()
    moment[:, 2] -= spin
    return np.hstack([force_on_planet, moment])


@dataclass(frozen=True)
class MemberSpectrum:
    """Net load harmonics on one central member, B¹.

    ``amplitudes`` (P, 6): single-sided amplitudes of Fx, Fy, Fz (N) and Mx, My, Mz (N·m).
    ``relative`` (P, 4): radial force, tilting moment, thrust and torque of the net load divided
    by the sum over planets of each planet's force (or moment) amplitude — 1 when all planets
    add up in one direction, 0 when they cancel. ``content`` (P, 4): the same groups of a single
    planet's load over its own force (or moment) amplitude, i.e. what the waveform offers.
    """

    amplitudes: NDArray[np.float64]
    relative: NDArray[np.float64]
    content: NDArray[np.float64]


@dataclass(frozen=True)
class Verification:
    """Net load spectra of sun, ring and carrier for harmonics 1 … P."""

    harmonic_count: int
    samples: int
    members: dict[str, MemberSpectrum]


def _groups(h: NDArray[np.complex128]) -> NDArray[np.float64]:
    """(…, 6) complex harmonics → (…, 4) radial force, tilting moment, thrust, torque."""
    a = np.abs(h)
    return np.stack(
        [np.hypot(a[..., 0], a[..., 1]), np.hypot(a[..., 3], a[..., 4]), a[..., 2], a[..., 5]],
        axis=-1,
    )


def _scales(h: NDArray[np.complex128]) -> NDArray[np.float64]:
    """(…, 6) complex harmonics → (…, 4) force, moment, force, moment vector amplitudes."""
    force = np.sqrt((np.abs(h[..., :3]) ** 2).sum(axis=-1))
    moment = np.sqrt((np.abs(h[..., 3:]) ** 2).sum(axis=-1))
    return np.stack([force, moment, force, moment], axis=-1)


def _ratio(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    return np.divide(a, b, out=np.zeros_like(a), where=b > 0)


def _spectrum(per_planet: list[NDArray[np.float64]], harmonic_count: int) -> MemberSpectrum:
    net = waveform_harmonics(np.sum(per_planet, axis=0), harmonic_count)[1:]
    each = np.array([waveform_harmonics(x, harmonic_count)[1:] for x in per_planet])
    scale = _scales(each)
    return MemberSpectrum(
        amplitudes=np.abs(net),
        relative=_ratio(_groups(net), scale.sum(axis=0)),
        content=_ratio(_groups(each), scale).mean(axis=0),
    )


def verify_phasing(
    sun_samples: NDArray[np.float64],
    ring_samples: NDArray[np.float64],
    angles_rad: NDArray[np.float64],
    sun_phases_cycles: NDArray[np.float64],
    ring_phases_cycles: NDArray[np.float64],
    carrier_radius_m: float,
    harmonic_count: int,
) -> Verification:
    """Sum the phased, rotated mesh loads of all planets and return the net load harmonics.

    Parameters
    ----------
    sun_samples, ring_samples
        (M, 6) loads on the sun / ring from planet 1's mesh over one mesh cycle, planet frame.
    angles_rad
        Planet positions α_i; loads of planet i are turned by α_i − α_1.
    sun_phases_cycles, ring_phases_cycles
        Mesh phases φ_i (cycles): planet i's mesh is at τ + φ_i when planet 1's is at τ.
    carrier_radius_m
        Radius of the planet centres.
    harmonic_count
        P; the waveforms are truncated to harmonics 1 … P (the mean is not summed).
    """
    samples = max(64, 4 * (harmonic_count + 1))
    sun_h = waveform_harmonics(sun_samples, harmonic_count)
    ring_h = waveform_harmonics(ring_samples, harmonic_count)
    # The mean loads are not reported; leaving them out keeps their round-off out of the harmonics.
    sun_h[0] = ring_h[0] = 0.0
    loads: dict[str, list[NDArray[np.float64]]] = {member: [] for member in MEMBERS}
    for angle, phase_s, phase_r in zip(angles_rad, sun_phases_cycles, ring_phases_cycles):
        sun = synthesize(sun_h, float(phase_s), samples)
        ring = synthesize(ring_h, float(phase_r), samples)
        turn = float(angle - angles_rad[0])
        loads["sun"].append(rotate_loads(sun, turn))
        loads["ring"].append(rotate_loads(ring, turn))
        loads["carrier"].append(rotate_loads(carrier_loads(sun, ring, carrier_radius_m), turn))
    return Verification(
        harmonic_count=harmonic_count,
        samples=samples,
        members={member: _spectrum(loads[member], harmonic_count) for member in MEMBERS},
    )


@dataclass(frozen=True)
class CancellationSummary:
    """How the computed net loads compare with the rules.

    ``max_cancelled_relative``: largest relative level among the loads the rules cancel;
    ``min_uncancelled_relative``: smallest among those they leave, counting only loads the
    waveform offers at that harmonic (content above :data:`OFFERED_LEVEL`; e.g. spur gears
    have no thrust at all); ``agrees``: the first is below :data:`CANCELLED_LEVEL`, the second
    above it.
    """

    max_cancelled_relative: float
    min_uncancelled_relative: float
    agrees: bool


def cancellation_summary(rules: PhasingRules, verification: Verification) -> CancellationSummary:
    """Compare :func:`verify_phasing` with :func:`~gearvib.solver.phasing.rules.phasing_rules`."""
    cancelled, surviving = [0.0], [np.inf]
    for row, harmonic in enumerate(rules.harmonics[: verification.harmonic_count]):
        for member in MEMBERS:
            spectrum = verification.members[member]
            flags = harmonic.vanishing[member]
            for col, group in enumerate(LOAD_GROUPS):
                level = float(spectrum.relative[row, col])
                if getattr(flags, group):
                    cancelled.append(level)
                elif spectrum.content[row, col] > OFFERED_LEVEL:
                    surviving.append(level)
    return CancellationSummary(
        max_cancelled_relative=max(cancelled),
        min_uncancelled_relative=min(surviving),
        agrees=max(cancelled) < CANCELLED_LEVEL < min(surviving),
    )
