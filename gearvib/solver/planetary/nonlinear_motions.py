"""Motions, dynamic bearing and mesh loads and mesh spectra of a nonlinear steady window (7.2.3).

From the recorded coordinates q (samples at mesh positions k / samples_per_cycle over whole mesh
cycles) and the mesh forces evaluated along them:

* motions: per body (sun, ring, carrier, planets) the RMS about the window mean of the radial
  translation √(σ_x² + σ_y²), the axial z, the tilt √(σ_φ² + σ_θ²) and the rotation β (µm, µrad;
  central members in {E}, planets in {E^i} about their mass centres, Eq. 5.16);
* bearing loads: each bearing's spring forces k (r q) of Eqs. (5.5)–(5.10) (the deflection rows r
  of ``stiffness.planetary_springs``, static part included): radial force |(F_1, F_2)| mean, RMS
  of its alternating part √(σ_F1² + σ_F2²) and largest; axial force mean and alternating RMS; the
  alternating RMS of the tilting moment |(M_1, M_2)| and of the rotation moment;
* mesh loads: each mesh's normal force F_j (mean, alternating RMS, largest) and the alternating
  RMS of its tilting moment M_j (:mod:`gearvib.solver.planetary.nonlinear_meshes`);
* spectra: single-sided amplitudes of harmonics 1 … H of the mesh frequency of each mesh's
  approach δ_j q (the DTE) and force F_j (FFT bins cycles · p of the window).

:func:`member_generalized_loads` gives the loads the members feel on their coordinates — every
bearing spring −k (r q) rᵀ, every mesh −(F_j δ_j + M_j s_j γ_j), the damping −C q̇ and the applied
torque — whose sum is M q̈ (the balance the tests check against the integrator's acceleration).
"""

from typing import Any

import numpy as np

from gearvib.solver.planetary.nonlinear import NonlinearSetup
from gearvib.solver.planetary.nonlinear_loads import mesh_harmonics, mesh_load_histories

SPECTRUM_HARMONICS = 4
MICRO = 1e6


def body_names(setup: NonlinearSetup) -> list[str]:
    """Body names in coordinate order: sun, ring, carrier, planet-1 … planet-p."""
    return [b.name for b in setup.model.bodies]


def body_motions(setup: NonlinearSetup, q: np.ndarray) -> dict[str, dict[str, float]]:
    """RMS motions of every body about the window mean (module docstring), µm and µrad."""
    sigma = np.std(q, axis=0).reshape(-1, 6)
    return {
        name: {
            "rms_translation_um": float(np.hypot(s[3], s[4]) * MICRO),
            "rms_axial_um": float(s[5] * MICRO),
            "rms_tilt_urad": float(np.hypot(s[0], s[1]) * MICRO),
            "rms_rotation_urad": float(s[2] * MICRO),
        }
        for name, s in zip(body_names(setup), sigma)
    }


def bearing_names(setup: NonlinearSetup) -> list[str]:
    """Bearing labels (``sun-bearing-A`` …) in ``planetary_springs`` order."""
    return [e for e in dict.fromkeys(setup.system.springs.element) if "-bearing-" in e]


def _alternating(values: np.ndarray) -> float:
    """√(Σ σ²) over the last axis' components, time along axis 0."""
    return float(np.sqrt(np.sum(np.var(values, axis=0))))


def bearing_force_histories(setup: NonlinearSetup, q: np.ndarray) -> dict[str, np.ndarray]:
    """Per bearing its six spring forces k (r q) (T, 6): N along x, y, z, N·m about φ, θ, β."""
    springs = setup.system.springs
    out = {}
    for name in bearing_names(setup):
        rows = [s for s, e in enumerate(springs.element) if e == name]
        out[name] = (q @ springs.rows[rows].T) * springs.stiffness[rows]
    return out


def bearing_loads(setup: NonlinearSetup, q: np.ndarray) -> list[dict[str, Any]]:
    """Dynamic bearing loads over the window (module docstring)."""
    out = []
    for name, force in bearing_force_histories(setup, q).items():
        radial = np.hypot(force[:, 0], force[:, 1])
        out.append(
            {
                "bearing": name,
                "mean_radial_force_N": float(radial.mean()),
                "rms_radial_force_N": _alternating(force[:, :2]),
                "max_radial_force_N": float(radial.max()),
                "mean_axial_force_N": float(force[:, 2].mean()),
                "rms_axial_force_N": _alternating(force[:, 2:3]),
                "rms_tilting_moment_Nm": _alternating(force[:, 3:5]),
                "rms_rotation_moment_Nm": _alternating(force[:, 5:6]),
            }
        )
    return out


def mesh_loads(loads: np.ndarray) -> dict[str, list[float]]:
    """Per mesh F_j mean, alternating RMS and largest (N), M_j alternating RMS (N·m); ``loads``
    (T, 2, 2p) from :func:`mesh_load_histories`."""
    force, moment = loads[:, 0, :], loads[:, 1, :]
    return {
        "mean_force_N": force.mean(axis=0).tolist(),
        "rms_force_N": force.std(axis=0).tolist(),
        "max_force_N": force.max(axis=0).tolist(),
        "rms_moment_Nm": moment.std(axis=0).tolist(),
    }


def mesh_spectra(
    setup: NonlinearSetup, q: np.ndarray, loads: np.ndarray, cycles: int
) -> dict[str, Any]:
    """Amplitudes of harmonics 1 … SPECTRUM_HARMONICS of each mesh's DTE (µm) and force (N),
    [mesh][harmonic]."""
    dte = q @ setup.delta_rows.T
    return {
        "harmonics": list(range(1, SPECTRUM_HARMONICS + 1)),
        "dte_um": (np.abs(mesh_harmonics(dte, cycles, SPECTRUM_HARMONICS)).T * MICRO).tolist(),
        "mesh_force_N": np.abs(
            mesh_harmonics(loads[:, 0, :], cycles, SPECTRUM_HARMONICS)
        ).T.tolist(),
    }


def point_dynamics(setup: NonlinearSetup, q: np.ndarray, steps: int, cycles: int) -> dict[str, Any]:
    """The per-point fields of a window ``q`` of ``cycles`` mesh cycles: ``motions``,
    ``bearing_loads``, ``mesh_loads`` and ``spectrum`` (module docstring)."""
    loads = mesh_load_histories(setup, q, steps)
    return {
        "motions": body_motions(setup, q),
        "bearing_loads": bearing_loads(setup, q),
        "mesh_loads": mesh_loads(loads),
        "spectrum": mesh_spectra(setup, q, loads, cycles),
    }


def member_generalized_loads(
    setup: NonlinearSetup, q: np.ndarray, v: np.ndarray, loads: np.ndarray
) -> dict[str, np.ndarray]:
    """Generalized loads (n,) on the coordinates at one state (q, v) with mesh loads ``loads``
    (2, 2p): ``bearings`` (Σ over bearing springs −k (r q) rᵀ), ``meshes``, ``damping``,
    ``applied`` (module docstring); their sum is M q̈."""
    springs = setup.system.springs
    chosen = [s for s, e in enumerate(springs.element) if "-bearing-" in e]
    rows = springs.rows[chosen]
    delta, tilt = setup.couplings.dense_rows(setup.dof_count)
    return {
        "bearings": -((rows @ q) * springs.stiffness[chosen]) @ rows,
        "meshes": -(loads[0] @ delta + loads[1] @ tilt),
        "damping": -(setup.system.damping @ v),
        "applied": setup.torque.copy(),
    }
