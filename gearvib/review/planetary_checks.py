"""Checks of planetary sets: mesh-phasing cancellation (``phasing``) and assembly (``geometry``)."""

from gearvib.review.reading import JSON, Reader, Verdict, job_spec
from gearvib.schemas.planetary import PlanetaryDesign
from gearvib.schemas.review_analysis import AssemblyCheck, PhasingCheck


def phasing_spec(design: PlanetaryDesign, check: PhasingCheck) -> JSON:
    """``phasing`` up to the highest named harmonic, numerically verified (default waveform)."""
    return job_spec("phasing", design, {"harmonics": max(check.harmonics), "verify": True})


def phasing(design: PlanetaryDesign, check: PhasingCheck, reader: Reader) -> Verdict:
    """Largest numerically summed net load level (verification.harmonics[p].members[m].relative_*)
    over the named harmonics and loads, relative to all planets adding up; the Chapter 6 rules'
    verdict (harmonics[p].vanishing) is listed beside it."""
    result, origin = reader.read(phasing_spec(design, check))
    levels = {h["harmonic"]: h["members"] for h in result["verification"]["harmonics"]}
    rules = {h["harmonic"]: h["vanishing"] for h in result["harmonics"]}
    worst, worst_at = 0.0, ""
    left: list[str] = []
    for harmonic in sorted(set(check.harmonics)):
        for named in check.quantities:
            level = float(levels[harmonic][named.member][f"relative_{named.quantity}"])
            at = f"{named.member} {named.quantity.replace('_', ' ')} at harmonic {harmonic}"
            if level >= worst:
                worst, worst_at = level, at
            if level > check.max_relative_level:
                cancelled_by_rule = rules[harmonic][named.member][named.quantity]
                left.append(
                    f"{at}: {level:.3g} of full "
                    f"addition{' (rules say cancelled)' if cancelled_by_rule else ''}"
                )
    explanation = (
        ("not cancelled: " + "; ".join(left))
        if left
        else (f"every named load cancels (largest level {worst:.2g}, {worst_at})")
    )
    return Verdict(
        not left, worst, origin, explanation, {"worst": worst_at, "uncancelled": len(left)}
    )


def assembly_spec(design: PlanetaryDesign) -> JSON:
    """``geometry`` of the set (no options)."""
    return job_spec("geometry", design, {})


def assembly(design: PlanetaryDesign, check: AssemblyCheck, reader: Reader) -> Verdict:
    """Largest planet distance from an assemblable angle (assembly.planets[].deviation_deg) and the
    tip clearance of neighbouring planets (min_planet_tip_clearance_mm)."""
    result, origin = reader.read(assembly_spec(design))
    deviation = max((abs(p["deviation_deg"]) for p in result["assembly"]["planets"]), default=0.0)
    clearance = float(result["min_planet_tip_clearance_mm"])
    problems = []
    if deviation > check.max_deviation_deg:
        worst = max(result["assembly"]["planets"], key=lambda p: abs(p["deviation_deg"]))
        problems.append(
            f"planet {worst['planet']} at {worst['angle_deg']:.3f}° is {deviation:.3f}° from the "
            f"nearest assemblable angle {worst['nearest_angle_deg']:.3f}° (step "
            f"{result['assembly']['angle_step_deg']:.3f}°)"
        )
    if clearance < check.min_tip_clearance_mm:
        problems.append(
            f"neighbouring planets' tips {'overlap' if clearance < 0 else 'are'} "
            f"{abs(clearance):.2f} mm{' apart' if clearance >= 0 else ''}, "
            f"at least {check.min_tip_clearance_mm:g} mm clearance needed"
        )
    explanation = "; ".join(problems) or (
        f"every planet assemblable (Z_s + Z_r = {result['assembly']['tooth_sum']}), tip "
        f"clearance {clearance:.2f} mm"
    )
    return Verdict(
        not problems,
        deviation,
        origin,
        explanation,
        {"tip_clearance_mm": clearance, "assemblable": bool(result["assembly"]["assemblable"])},
    )
