"""Checks on natural frequencies and dynamic response: resonance margin, twist mode, dynamic peak.

Input speed is the pinion's for a gear pair and the sun's for a planetary set (ring fixed, carrier
output); the mesh frequency is f_mesh = Z_p n / 60 or Z_s Z_r n / (60 (Z_s + Z_r)), Hz.
"""

from dataclasses import dataclass
from math import isfinite

from gearvib.review.reading import JSON, Reader, Verdict, job_spec
from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.schemas.planetary import PlanetaryDesign
from gearvib.schemas.review_analysis import (
    DynamicResponseCheck,
    ResonanceCheck,
    ResultOrigin,
    TwistModeCheck,
)

ReviewedDesign = GearPairDesign | PlanetaryDesign


def mesh_hz_per_rpm(design: ReviewedDesign) -> float:
    """Mesh frequency per input rpm, Hz/rpm."""
    if isinstance(design, PlanetaryDesign):
        zs, zr = design.sun_teeth, design.ring_teeth
        return zs * zr / (60.0 * (zs + zr))
    return design.pinion.teeth / 60.0


@dataclass(frozen=True)
class Approach:
    """Closest approach of a natural frequency to a mesh harmonic over the speed range."""

    margin_percent: float
    frequency_Hz: float
    mode: str
    harmonic: int
    speed_rpm: float
    excitation_Hz: float


def closest_approach(
    modes: list[tuple[str, float]], hz_per_rpm: float, speed_range_rpm: list[float], harmonics: int
) -> Approach | None:
    """Smallest |f_n − h·f_mesh(n)| / (h·f_mesh(n)) over modes, harmonics 1…H and speeds (Campbell).

    The relative distance falls monotonically towards the crossing speed f_n / (h·hz_per_rpm),
    so the closest speed in the range is that speed clamped to the range.
    """
    low, high = speed_range_rpm
    best: Approach | None = None
    for mode, frequency in modes:
        for harmonic in range(1, harmonics + 1):
            rate = harmonic * hz_per_rpm
            speed = min(max(frequency / rate, low), high)
            margin = 100.0 * abs(frequency - rate * speed) / (rate * speed)
            if best is None or margin < best.margin_percent:
                best = Approach(margin, frequency, mode, harmonic, speed, rate * speed)
    return best


def modes_spec(design: ReviewedDesign) -> JSON:
    """pair-modes or planetary-modes with their default options."""
    return job_spec(
        "planetary-modes" if isinstance(design, PlanetaryDesign) else "pair-modes", design, {}
    )


def _natural_modes(result: JSON, max_frequency_Hz: float | None) -> list[tuple[str, float]]:
    found = []
    for mode in result["modes"]:
        frequency = mode["frequency_Hz"]
        label = mode.get("role") or mode.get("type") or ""
        if label == "rigid-body" or not (isfinite(frequency) and frequency > 0):
            continue
        if max_frequency_Hz is None or frequency <= max_frequency_Hz:
            found.append(
                (f"mode {mode['index']} ({label})" if label else f"mode {mode['index']}", frequency)
            )
    return found


def _margin_verdict(
    approach: Approach | None,
    margin_percent: float,
    origin: ResultOrigin,
    subject: str,
    frequencies: list[float],
) -> Verdict:
    if approach is None:
        return Verdict(
            True, None, origin, f"no {subject} to check", natural_frequencies_Hz=frequencies
        )
    passed = approach.margin_percent >= margin_percent
    relation = "≥" if passed else "<"
    explanation = (
        f"{approach.mode} at {approach.frequency_Hz:.1f} Hz comes within "
        f"{approach.margin_percent:.2f} % of mesh harmonic {approach.harmonic} at "
        f"{approach.speed_rpm:.0f} rpm ({relation} {margin_percent:g} %)"
    )
    return Verdict(
        passed,
        approach.margin_percent,
        origin,
        explanation,
        {
            "mode": approach.mode,
            "frequency_Hz": approach.frequency_Hz,
            "harmonic": approach.harmonic,
            "speed_rpm": approach.speed_rpm,
            "excitation_Hz": approach.excitation_Hz,
        },
        frequencies,
    )


def resonance(design: ReviewedDesign, check: ResonanceCheck, reader: Reader) -> Verdict:
    """Campbell check of every natural frequency
    (pair-modes or planetary-modes, default options)."""
    result, origin = reader.read(modes_spec(design))
    modes = _natural_modes(result, check.max_frequency_Hz)
    approach = closest_approach(
        modes, mesh_hz_per_rpm(design), check.speed_range_rpm, check.harmonics
    )
    return _margin_verdict(
        approach, check.margin_percent, origin, "natural frequency", [f for _, f in modes]
    )


def twist_mode(design: GearPairDesign, check: TwistModeCheck, reader: Reader) -> Verdict:
    """Campbell check of the mesh-twist mode (pair-modes:
    modes of role mesh-twist, else Eq. 3.20)."""
    result, origin = reader.read(modes_spec(design))
    twist = [
        (f"mode {m['index']} (mesh-twist)", m["frequency_Hz"])
        for m in result["modes"]
        if m["role"] == "mesh-twist"
    ]
    if not twist:
        twist = [("Eq. (3.20) twist mode", result["twist_model"]["twist_frequency_Hz"])]
    approach = closest_approach(
        twist, mesh_hz_per_rpm(design), check.speed_range_rpm, check.harmonics
    )
    return _margin_verdict(
        approach, check.margin_percent, origin, "twist mode", [f for _, f in twist]
    )


def multiple_scales_base_spec(design: GearPairDesign, check: DynamicResponseCheck) -> JSON:
    """multiple-scales with its default frequency range: gives ω_n of the expansion."""
    options = {} if check.damping_ratio is None else {"damping_ratio": check.damping_ratio}
    return job_spec("multiple-scales", design, options)


def pair_response_spec(design: GearPairDesign, check: DynamicResponseCheck) -> JSON:
    """A small pair-response sweep (speed-up and speed-down, one band each) over the speed range."""
    low, high = (speed * mesh_hz_per_rpm(design) for speed in check.speed_range_rpm)
    options: JSON = {
        "mesh_frequency_start_Hz": low,
        "mesh_frequency_stop_Hz": high,
        "points": check.points,
        "sweeps": ["up", "down"],
        "points_per_band": check.points,
        "overlap_points": 1,
    }
    if check.damping_ratio is not None:
        options["damping_ratio"] = check.damping_ratio
    return job_spec("pair-response", design, options)


def dynamic_response(
    design: GearPairDesign, check: DynamicResponseCheck, reader: Reader
) -> Verdict:
    """Peak dynamic mesh deflection over the mesh frequencies of the speed range.

    multiple-scales: the largest first-harmonic amplitude a·d on any branch, Ω = f_mesh/f_n over
    the range (f_n from a run with the default range); total contact loss = regions 3–4.
    pair-response: the largest RMS dynamic transmission error of the up and down sweeps.
    """
    hz_per_rpm = mesh_hz_per_rpm(design)
    if check.method == "pair-response":
        result, origin = reader.read(pair_response_spec(design, check))
        peak = max(result["points"], key=lambda p: p["rms_dte_um"])
        measured, frequency = float(peak["rms_dte_um"]), float(peak["mesh_frequency_Hz"])
        loss = any(p["total_contact_loss"] for p in result["points"])
        quantity = "RMS dynamic transmission error"
    else:
        base, _ = reader.read(multiple_scales_base_spec(design, check))
        natural = float(base["natural_frequency_Hz"])
        spec = multiple_scales_base_spec(design, check)
        spec["options"] |= {
            "Omega_min": check.speed_range_rpm[0] * hz_per_rpm / natural,
            "Omega_max": check.speed_range_rpm[1] * hz_per_rpm / natural,
        }
        result, origin = reader.read(spec)
        peak = max(result["curve"], key=lambda p: p["amplitude_um"])
        measured, frequency = float(peak["amplitude_um"]), float(peak["frequency_Hz"])
        loss = any(p["region"] >= 3 for p in result["curve"])
        quantity = "first-harmonic dynamic mesh deflection amplitude"
    too_high = measured > check.limit_um
    failed_loss = loss and not check.allow_total_contact_loss
    reasons = [
        (
            f"{quantity} peaks at {measured:.3g} µm at {frequency:.0f} Hz mesh "
            f"({frequency / hz_per_rpm:.0f} rpm), "
            f"{'above' if too_high else 'within'} {check.limit_um:g} µm"
        )
    ]
    if loss:
        reasons.append("total contact loss in the range" + ("" if failed_loss else " (allowed)"))
    return Verdict(
        not (too_high or failed_loss),
        measured,
        origin,
        "; ".join(reasons),
        {
            "mesh_frequency_Hz": frequency,
            "speed_rpm": frequency / hz_per_rpm,
            "total_contact_loss": loss,
        },
    )
