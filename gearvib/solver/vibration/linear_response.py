"""Linear time-invariant response of Eq. (3.19) in the frequency domain.

M q̈ + D q̇ + (K_m + B) q = (K_m + B) q_s(t): the mesh excitation is the static solution q_s(t)
of Eq. (3.18) over a mesh period, kept to its first five harmonics. With the speed terms the
dynamic stiffness gains Ω_p G (damping-like) and −Ω_p² C. Harmonic n at n·ω_mesh:
X_n = [K_m + B − Ω_p² C − (nω)² M + i nω (D + Ω_p G)]⁻¹ (K_m + B) Q_n, X_0 = Q_0.
A real signal is x(t) = X_0 + Σ_n 2 Re(X_n e^{i n ω t}).
"""

import numpy as np

LINEAR_HARMONICS = 5


def static_harmonics(q_static: np.ndarray, harmonics: int = LINEAR_HARMONICS) -> np.ndarray:
    """Complex harmonics Q_0..Q_h of the static solution sampled over one mesh period, (h+1, 12)."""
    samples = q_static.shape[0]
    if samples < 2 * harmonics + 1:
        raise ValueError(f"{samples} static positions cannot resolve {harmonics} harmonics")
    return np.fft.rfft(q_static, axis=0)[: harmonics + 1] / samples


def harmonic_response(
    mass: np.ndarray,
    damping: np.ndarray,
    stiffness: np.ndarray,
    excitation: np.ndarray,
    mesh_frequency_Hz: float,
    speed_damping: np.ndarray | None = None,
    speed_stiffness: np.ndarray | None = None,
) -> np.ndarray:
    """Harmonics X_0..X_h of q for static harmonics ``excitation`` (Eq. 3.19), (h+1, 12).

    ``stiffness`` is K_m + B; ``speed_damping`` Ω_p G and ``speed_stiffness`` −Ω_p² C if used.
    """
    response = np.empty_like(excitation)
    response[0] = excitation[0]
    damping_total = damping if speed_damping is None else damping + speed_damping
    stiffness_total = stiffness if speed_stiffness is None else stiffness + speed_stiffness
    for n in range(1, excitation.shape[0]):
        omega = 2 * np.pi * n * mesh_frequency_Hz
        dynamic = stiffness_total - omega**2 * mass + 1j * omega * damping_total
        response[n] = np.linalg.solve(dynamic, stiffness @ excitation[n])
    return response


def harmonic_rms(harmonics: np.ndarray) -> np.ndarray:
    """RMS with the mean removed of real signals given by their harmonics (rows 0..h)."""
    return np.sqrt(2 * np.sum(np.abs(harmonics[1:]) ** 2, axis=0))


def harmonic_time_history(harmonics: np.ndarray, phases: np.ndarray) -> np.ndarray:
    """Real signal at mesh phases (mesh periods) from its harmonics, (len(phases), ...)."""
    orders = np.arange(harmonics.shape[0])
    rotation = np.exp(2j * np.pi * np.outer(phases, orders))
    weights = np.where(orders == 0, 1.0, 2.0)
    return np.real(np.tensordot(rotation * weights, harmonics, axes=(1, 0)))
