"""The planetary branch of the ``geometry`` analysis: radii, assembly and mesh phases."""

from math import cos, pi, radians, sin

import numpy as np

from gearvib.schemas.geometry_analysis import PlanetaryGeometryResult
from gearvib.schemas.planet_layout import AssemblyResult, PlacementResult, PlanetPhaseResult
from gearvib.schemas.planetary import PlanetaryDesign
from gearvib.solver.phasing.rules import PhasingRules, phasing_rules
from gearvib.solver.planetary.assembly import (
    Assembly,
    assembly_condition,
    design_planet_angles,
    spacing_pattern,
)
from gearvib.solver.planetary.mesh_waveform import carrier_radius_m


def assembly_result(assembly: Assembly) -> AssemblyResult:
    """The result form of an assembly check."""
    return AssemblyResult(
        assemblable=assembly.assemblable,
        tooth_sum=assembly.tooth_sum,
        angle_step_deg=assembly.angle_step_deg,
        condition="(Z_s + Z_r)(α_i − α_1)/360° is an integer for every planet",
        planets=[PlacementResult(**vars(p)) for p in assembly.planets],
    )


def planet_phase_results(rules: PhasingRules) -> list[PlanetPhaseResult]:
    """Planet positions and fundamental mesh phases, result form."""
    return [PlanetPhaseResult(**vars(p)) for p in rules.planets]


def planetary_geometry_result(design: PlanetaryDesign) -> PlanetaryGeometryResult:
    """Radii, assembly condition and fundamental mesh phases of ``design`` (mm, deg)."""
    phi_sp = radians(design.sun_planet_mesh.operating_pressure_angle_deg)
    phi_rp = radians(design.ring_planet_mesh.operating_pressure_angle_deg)
    module = 2 * design.sun.base_radius_mm / (design.sun_teeth * cos(phi_sp))
    carrier = carrier_radius_m(design) * 1e3
    tip = design.planet_tip_diameter_mm or module * (design.planet_teeth + 2)
    angles = design_planet_angles(design)
    rules = phasing_rules(design.sun_teeth, design.ring_teeth, angles, 1)
    return PlanetaryGeometryResult(
        ratio_ring_fixed=1 + design.ring_teeth / design.sun_teeth,
        module_mm=module,
        sun_pitch_radius_mm=module * design.sun_teeth / 2,
        planet_pitch_radius_mm=module * design.planet_teeth / 2,
        ring_pitch_radius_mm=module * design.ring_teeth / 2,
        carrier_radius_mm=carrier,
        ring_side_center_distance_mm=(design.ring.base_radius_mm - design.planet.base_radius_mm)
        / cos(phi_rp),
        planet_tip_diameter_mm=tip,
        min_planet_tip_clearance_mm=_tip_clearance(angles, carrier, tip),
        spacing_pattern=spacing_pattern(angles),
        assembly=assembly_result(assembly_condition(design.sun_teeth, design.ring_teeth, angles)),
        planets=planet_phase_results(rules),
    )


def _tip_clearance(angles_rad: np.ndarray, carrier_mm: float, tip_mm: float) -> float:
    if len(angles_rad) < 2:
        return float("inf")
    ordered = np.sort(np.mod(angles_rad, 2 * pi))
    gaps = np.diff(np.r_[ordered, ordered[0] + 2 * pi])
    return float(2 * carrier_mm * sin(gaps.min() / 2) - tip_mm)
