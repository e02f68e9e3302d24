"""Checks on the static mesh cycle (``mesh`` analysis):
transmission error, contact pattern, twist moments.

Every operating point is one ``mesh`` job on the design with ``torque_Nm`` (and for the contact
pattern ``relative_twist_deg``) replaced, options ``{"positions": 32}`` (one mesh period, the
analysis' other defaults), so the three checks share their results.
"""

from collections.abc import Iterator

import numpy as np

from gearvib.review.reading import JSON, Reader, Verdict, job_spec
from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.schemas.review_analysis import (
    ContactPatternCheck,
    ResultOrigin,
    TransmissionErrorCheck,
    TwistMomentCheck,
)

MESH_OPTIONS: JSON = {"positions": 32}


def operating_specs(
    design: GearPairDesign, torques_Nm: list[float] | None, twists_deg: list[float] | None = None
) -> list[JSON]:
    """One ``mesh`` job spec per torque × relative twist (defaults: the design's)."""
    return [
        job_spec("mesh", design, MESH_OPTIONS, torque_Nm=torque, relative_twist_deg=twist)
        for torque in torques_Nm or [design.torque_Nm]
        for twist in (twists_deg if twists_deg is not None else [design.relative_twist_deg])
    ]


def _points(reader: Reader, specs: list[JSON]) -> Iterator[tuple[JSON, JSON, ResultOrigin]]:
    reader.expected = len(specs)
    for spec in specs:
        result, origin = reader.read(spec)
        yield spec["design"], result, origin


def ste_harmonics_um(ste_um: list[float], count: int) -> list[float]:
    """Amplitudes of mesh harmonics 1…count of one mesh period sampled at equal steps, µm."""
    samples = np.asarray(ste_um)
    spectrum = 2.0 * np.abs(np.fft.rfft(samples)) / len(samples)
    return [float(spectrum[h]) if h < len(spectrum) else 0.0 for h in range(1, count + 1)]


def _where(point: JSON) -> str:
    return f"{point['torque_Nm']:g} N·m, γ = {point['relative_twist_deg']:g}°"


def transmission_error(
    design: GearPairDesign, check: TransmissionErrorCheck, reader: Reader
) -> Verdict:
    """Peak-to-peak static transmission error (summary.peak_to_peak_ste_um) and the amplitudes of
    its first harmonics (FFT of mesh_cycle.ste_um) at every torque; the worst torque decides."""
    worst: tuple[float, JSON, ResultOrigin] | None = None
    harmonic_failures: list[str] = []
    details: dict[str, float | int | str | bool | None] = {}
    for point, result, origin in _points(reader, operating_specs(design, check.torques_Nm)):
        ptp = float(result["summary"]["peak_to_peak_ste_um"])
        if worst is None or ptp > worst[0]:
            worst = (ptp, point, origin)
        amplitudes = ste_harmonics_um(result["mesh_cycle"]["ste_um"], len(check.harmonic_limits_um))
        for order, (amplitude, limit) in enumerate(
            zip(amplitudes, check.harmonic_limits_um, strict=True), 1
        ):
            key = f"harmonic_{order}_um"
            details[key] = max(float(details.get(key) or 0.0), amplitude)
            if amplitude > limit:
                harmonic_failures.append(
                    f"harmonic {order} is {amplitude:.3g} µm > {limit:g} µm at {_where(point)}"
                )
    assert worst is not None
    ptp, point, origin = worst
    reasons = [
        (
            f"peak-to-peak STE {ptp:.3g} µm at {_where(point)} "
            f"{'exceeds' if ptp > check.peak_to_peak_limit_um else 'within'} "
            f"{check.peak_to_peak_limit_um:g} µm"
        )
    ]
    return Verdict(
        ptp <= check.peak_to_peak_limit_um and not harmonic_failures,
        ptp,
        origin,
        "; ".join(reasons + harmonic_failures),
        {**details, "torque_Nm": point["torque_Nm"]},
    )


def pattern_figures(result: JSON) -> tuple[float, float, float]:
    """Load centroid offset from mid face (mm), edge
    load (% of peak) and least contact (% of nominal).

    From the mesh-cycle mean line load on the (roll angle × face) grid: the face profile sums it
    over roll angle, the edge load is the largest cell load in the outermost face cells.
    """
    pattern = result["contact_pattern"]
    load = np.asarray(pattern["mean_load_N_per_mm"])
    face = np.asarray(pattern["face_position_mm"])
    profile, peak = load.sum(axis=0), load.max(axis=0)
    centroid = float((profile * face).sum() / profile.sum()) if profile.sum() > 0 else float("nan")
    edge = 100.0 * float(max(peak[0], peak[-1]) / peak.max()) if peak.max() > 0 else 0.0
    contact = 100.0 * float(min(result["mesh_cycle"]["contact_fraction"]))
    return centroid, edge, contact


def contact_pattern(design: GearPairDesign, check: ContactPatternCheck, reader: Reader) -> Verdict:
    """Centroid, edge loading and contact loss at every torque × misalignment; the largest
    centroid offset is the measured value, every point must meet all three rules."""
    worst: tuple[float, JSON, ResultOrigin] | None = None
    failures: list[str] = []
    edge_max, contact_min = 0.0, 100.0
    specs = operating_specs(design, check.torques_Nm, check.misalignments_deg)
    for point, result, origin in _points(reader, specs):
        centroid, edge, contact = pattern_figures(result)
        offset = abs(centroid)
        if worst is None or not offset <= worst[0]:
            worst = (offset, point, origin)
        edge_max, contact_min = max(edge_max, edge), min(contact_min, contact)
        if not offset <= check.centre_tolerance_mm:
            failures.append(f"load centroid {centroid:+.2f} mm off mid face at {_where(point)}")
        if edge > check.edge_load_limit_percent:
            failures.append(f"edge loading {edge:.0f} % of peak at {_where(point)}")
        if contact <= check.min_contact_percent:
            failures.append(
                f"contact {'lost totally' if contact == 0 else f'down to {contact:.0f} %'} at "
                f"{_where(point)}"
            )
    assert worst is not None
    offset, point, origin = worst
    explanation = "; ".join(failures) or (
        f"centroid within {offset:.2f} mm of mid face, edge load ≤ {edge_max:.0f} % of peak, "
        f"contact ≥ {contact_min:.0f} % of the nominal line length"
    )
    return Verdict(
        not failures,
        offset,
        origin,
        explanation,
        {
            "edge_load_percent": edge_max,
            "min_contact_percent": contact_min,
            "torque_Nm": point["torque_Nm"],
            "relative_twist_deg": point["relative_twist_deg"],
        },
    )


def twist_moment(design: GearPairDesign, check: TwistMomentCheck, reader: Reader) -> Verdict:
    """Peak-to-peak of the pinion and gear twist moments (mesh_cycle.*_twist_moment_Nm) over the
    mesh cycle, % of the pinion torque; the worst torque decides."""
    worst: tuple[float, JSON, ResultOrigin, str] | None = None
    for point, result, origin in _points(reader, operating_specs(design, check.torques_Nm)):
        for body in ("pinion", "gear"):
            percent = (
                100.0
                * float(np.ptp(result["mesh_cycle"][f"{body}_twist_moment_Nm"]))
                / point["torque_Nm"]
            )
            if worst is None or percent > worst[0]:
                worst = (percent, point, origin, body)
    assert worst is not None
    percent, point, origin, body = worst
    passed = percent <= check.limit_percent_of_torque
    return Verdict(
        passed,
        percent,
        origin,
        f"{body} twist moment fluctuates by {percent:.2f} % of the torque (peak to peak) at "
        f"{_where(point)}, {'within' if passed else 'above'} {check.limit_percent_of_torque:g} %",
        {"body": body, "torque_Nm": point["torque_Nm"]},
    )
