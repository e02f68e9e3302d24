"""What each design-review check should measure, derived in the tests from the analyses it reads.

Every figure here is computed from a fresh in-process run of the analysis the check names, with
its own definition written out again (not by calling gearvib.review):

- resonance / twist-mode: the Campbell margin, min over natural frequencies f_n, harmonics h and
  speeds n of |f_n − h·f_mesh(n)| / (h·f_mesh(n)) in %, found by brute force on a dense speed grid
  (gearvib.review finds it by clamping the crossing speed to the range);
- transmission-error: peak to peak of the sampled static transmission error and the amplitudes of
  its first harmonics (a direct Fourier sum) at each torque;
- twist-moment: peak to peak of each body's twist moment over the mesh cycle, % of the torque;
- contact-pattern: the load centroid's distance from mid face (mesh-cycle mean line load);
- dynamic-response (closed form): the largest a·d of the multiple-scales curve over the range;
- assembly: the planets' deviation from an assemblable angle, (Z_s + Z_r)·Δα/360° an integer.

f_mesh(n) = Z_p n / 60 for a pair (pinion speed n, rpm) and Z_s Z_r n / (60 (Z_s + Z_r)) for a
planetary set with the ring fixed (sun speed n; the carrier turns at n Z_s / (Z_s + Z_r)).
"""

import math
from typing import Any

import numpy as np

from gearvib.jobs.inline import run_job_inline

SPEED_SAMPLES = 400_001
"""Speed grid of the Campbell brute force: the margin it misses at a crossing inside the range is
below 100 × (range / samples) / speed, under 0.001 % for the ranges reviewed here."""


def mesh_hz_per_rpm(design: dict[str, Any]) -> float:
    """Mesh frequency per input rpm, Hz/rpm (see the module docstring)."""
    if design["kind"] == "planetary":
        zs, zr = design["sun_teeth"], design["ring_teeth"]
        return float(zs * zr / (60.0 * (zs + zr)))
    return float(design["pinion"]["teeth"] / 60.0)


def campbell_margin_percent(
    frequencies_Hz: list[float], hz_per_rpm: float, speed_range_rpm: list[float], harmonics: int
) -> float:
    """Smallest distance of any natural frequency from any mesh harmonic over the speed range, %
    of the harmonic's frequency, by brute force over ``SPEED_SAMPLES`` speeds."""
    speeds = np.linspace(speed_range_rpm[0], speed_range_rpm[1], SPEED_SAMPLES)
    best = math.inf
    for harmonic in range(1, harmonics + 1):
        excitation = harmonic * hz_per_rpm * speeds
        for frequency in frequencies_Hz:
            best = min(best, float(np.min(np.abs(frequency - excitation) / excitation)))
    return 100.0 * best


def natural_frequencies(design: dict[str, Any]) -> list[float]:
    """The elastic natural frequencies of the design (pair-modes or planetary-modes defaults)."""
    analysis = "planetary-modes" if design["kind"] == "planetary" else "pair-modes"
    modes = run_job_inline({"analysis": analysis, "design": design})["modes"]
    return [
        m["frequency_Hz"]
        for m in modes
        if (m.get("role") or m.get("type")) != "rigid-body"
        and math.isfinite(m["frequency_Hz"])
        and m["frequency_Hz"] > 0
    ]


def twist_frequencies(design: dict[str, Any]) -> list[float]:
    """The mesh-twist natural frequencies of a pair (pair-modes, modes of role mesh-twist)."""
    modes = run_job_inline({"analysis": "pair-modes", "design": design})["modes"]
    return [m["frequency_Hz"] for m in modes if m["role"] == "mesh-twist"]


def mesh_at(design: dict[str, Any], torque_Nm: float, twist_deg: float) -> dict[str, Any]:
    """The mesh analysis at one torque and relative twist, 32 positions per mesh cycle."""
    changed = design | {"torque_Nm": torque_Nm, "relative_twist_deg": twist_deg}
    return run_job_inline({"analysis": "mesh", "design": changed, "options": {"positions": 32}})


def harmonic_amplitudes(samples: list[float], count: int) -> list[float]:
    """Amplitudes of harmonics 1…count of one period sampled at equal steps (direct sums)."""
    n = len(samples)
    phase = 2.0 * math.pi * np.arange(n) / n
    values = np.asarray(samples)
    return [
        2.0 / n * float(abs(np.sum(values * np.exp(-1j * h * phase)))) for h in range(1, count + 1)
    ]


def ste_figures(design: dict[str, Any], check: dict[str, Any]) -> tuple[float, list[float]]:
    """Worst peak-to-peak STE over the check's torques, µm, and the worst harmonic amplitudes."""
    torques = check.get("torques_Nm") or [design["torque_Nm"]]
    ptp, worst = 0.0, [0.0] * len(check.get("harmonic_limits_um", []))
    for torque in torques:
        ste = mesh_at(design, torque, design.get("relative_twist_deg", 0.0))["mesh_cycle"]["ste_um"]
        ptp = max(ptp, max(ste) - min(ste))
        amplitudes = harmonic_amplitudes(ste, len(worst))
        worst = [max(a, b) for a, b in zip(worst, amplitudes, strict=True)]
    return ptp, worst


def twist_moment_percent(design: dict[str, Any], check: dict[str, Any]) -> float:
    """Largest peak-to-peak twist moment of either body over the check's torques, % of torque."""
    worst = 0.0
    for torque in check.get("torques_Nm") or [design["torque_Nm"]]:
        cycle = mesh_at(design, torque, design.get("relative_twist_deg", 0.0))["mesh_cycle"]
        for body in ("pinion", "gear"):
            moments = cycle[f"{body}_twist_moment_Nm"]
            worst = max(worst, 100.0 * (max(moments) - min(moments)) / torque)
    return worst


def centroid_offset_mm(design: dict[str, Any], check: dict[str, Any]) -> float:
    """Largest |load centroid − mid face| over the check's torques × misalignments, mm: the
    centroid of the mesh-cycle mean line load summed over roll angle along the face."""
    worst = 0.0
    for torque in check.get("torques_Nm") or [design["torque_Nm"]]:
        for twist in check.get("misalignments_deg", [design.get("relative_twist_deg", 0.0)]):
            pattern = mesh_at(design, torque, twist)["contact_pattern"]
            along_face = np.asarray(pattern["mean_load_N_per_mm"]).sum(axis=0)
            face = np.asarray(pattern["face_position_mm"])
            worst = max(worst, abs(float(np.dot(along_face, face) / along_face.sum())))
    return worst


def peak_deflection_um(design: dict[str, Any], check: dict[str, Any]) -> float:
    """Largest first-harmonic dynamic mesh deflection a·d of the multiple-scales solution over the
    check's speed range (Ω = f_mesh / ω_n, ω_n from a run with the default range), µm."""
    base: dict[str, Any] = {"analysis": "multiple-scales", "design": design}
    natural = run_job_inline(base)["natural_frequency_Hz"]
    low, high = (speed * mesh_hz_per_rpm(design) / natural for speed in check["speed_range_rpm"])
    curve = run_job_inline(base | {"options": {"Omega_min": low, "Omega_max": high}})["curve"]
    return max(point["amplitude_um"] for point in curve)


def assembly_deviation_deg(design: dict[str, Any]) -> float:
    """Largest distance of a planet from an angle with (Z_s + Z_r)·α/360° an integer, degrees."""
    step = 360.0 / (design["sun_teeth"] + design["ring_teeth"])
    angles = design.get("planet_angles_deg") or [
        360.0 * i / design["planet_count"] for i in range(design["planet_count"])
    ]
    return max(abs(a - angles[0] - step * round((a - angles[0]) / step)) for a in angles)


def expected_measure(design: dict[str, Any], check: dict[str, Any]) -> float | None:
    """The measured figure of ``check`` on ``design`` derived here, None for a check whose
    figure this module does not derive."""
    kind = check["check"]
    if kind in ("resonance", "twist-mode"):
        frequencies = (
            natural_frequencies(design) if kind == "resonance" else twist_frequencies(design)
        )
        if "max_frequency_Hz" in check:
            frequencies = [f for f in frequencies if f <= check["max_frequency_Hz"]]
        return campbell_margin_percent(
            frequencies, mesh_hz_per_rpm(design), check["speed_range_rpm"], check["harmonics"]
        )
    if kind == "transmission-error":
        return ste_figures(design, check)[0]
    if kind == "twist-moment":
        return twist_moment_percent(design, check)
    if kind == "contact-pattern":
        return centroid_offset_mm(design, check)
    if kind == "dynamic-response" and check.get("method", "multiple-scales") == "multiple-scales":
        return peak_deflection_um(design, check)
    if kind == "assembly":
        return assembly_deviation_deg(design)
    return None
