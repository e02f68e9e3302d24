"""ISO 21771 input documents for the tests: the dissertation's Table 2.1 pair in ISO terms.

Table 2.1 gives the transverse module m_t = 3 mm, a = 88.9 mm, Φ = 24.6°, ψ_b = 28.08° and tip
and root circles, but no profile shifts; its tooth thicknesses would jam at 88.9 mm (their sum at
the operating pitch circle exceeds the operating pitch), so they cannot give the shifts. The ISO
entry therefore derives, by the ISO 21771 chain run backwards:

- r_b = a cos Φ z / (z₁ + z₂), cos α_t = r_b / (m_t z / 2), tan β = tan ψ_b / cos α_t,
  m_n = m_t cos β, tan α_n = tan α_t cos β;
- Σx from the centre distance, inv Φ = inv α_t + 2 tan α_n Σx / Σz (backlash-free), and
  x₁ − x₂ from Table 2.1's thickness difference, x = (s_t / m_t − π/2) / (2 tan α_t);
- each gear's basic-rack dedendum h_fP* = x − (d_f − d) / (2 m_n), so the rack cuts Table 2.1's
  root circle (ρ_fP* = 0.38); tips as given.
"""

from math import acos, atan, cos, degrees, pi, radians, tan
from typing import Any

from gearvib.solver.mesh.iso21771 import involute

TABLE_2_2_TIP_START_ROLL_DEG = 26.0
TABLE_2_2_ROOT_END_ROLL_DEG = 17.0


def table_2_1_iso(design: dict[str, Any]) -> dict[str, Any]:
    """The ISO 21771 design of the gear-pair design document ``design`` (no modifications)."""
    a = design["center_distance_mm"]
    phi = radians(design["transverse_operating_pressure_angle_deg"])
    m_t = design["transverse_module_mm"]
    z1, z2 = design["pinion"]["teeth"], design["gear"]["teeth"]
    alpha_t = acos(a * cos(phi) * z1 / (z1 + z2) / (m_t * z1 / 2))
    beta = atan(tan(radians(design["base_helix_angle_deg"])) / cos(alpha_t))
    m_n = m_t * cos(beta)
    alpha_n = atan(tan(alpha_t) * cos(beta))
    x_sum = (involute(phi) - involute(alpha_t)) * (z1 + z2) / (2 * tan(alpha_n))
    thickness_shift = [
        (design[name]["transverse_tooth_thickness_mm"] / m_t - pi / 2) / (2 * tan(alpha_t))
        for name in ("pinion", "gear")
    ]
    difference = thickness_shift[0] - thickness_shift[1]
    shifts = {"pinion": (x_sum + difference) / 2, "gear": (x_sum - difference) / 2}
    document: dict[str, Any] = {
        "kind": "gear-pair-iso",
        "name": design["name"] + " (ISO 21771 input)",
        "normal_module_mm": m_n,
        "normal_pressure_angle_deg": degrees(alpha_n),
        "helix_angle_deg": degrees(beta),
        "hand": "right",
        "center_distance_mm": a,
        "torque_Nm": design["torque_Nm"],
        "relative_twist_deg": design["relative_twist_deg"],
        "mesh_stiffness": design["mesh_stiffness"],
    }
    for name in ("pinion", "gear"):
        body = design[name]
        x = shifts[name]
        dedendum = x - (body["root_diameter_mm"] - body["teeth"] * m_t) / (2 * m_n)
        gear = {
            key: value
            for key, value in body.items()
            if key not in ("transverse_tooth_thickness_mm", "modifications", "form_diameter_mm")
        }
        gear.update(profile_shift=x, basic_rack={"dedendum_coefficient": dedendum})
        document[name] = gear
    return document
