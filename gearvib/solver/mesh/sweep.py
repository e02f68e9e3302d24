"""Mesh-period averages versus a parameter (analysis ``mesh-sweep``, Section 2.3.3).

Each point is one mesh cycle (:mod:`mesh_cycle`) of a varied design, reduced to the mesh-period
means of k_m, k_t, b̄, c̄, k_pt, k_gt, k_po, k_go, k_ct, Ā_p, Ā_g (Figs. 2.7, 2.9, 2.11,
2.13–2.18). Parameters:

- ``torque`` (N·m) and ``mesh-deflection`` (µm; the torque is found by a secant iteration on the
  mean δ̄ = F/k_m, which grows nearly in proportion to the torque);
- ``twist``: the design's relative twist γ (deg);
- ``face-width`` (mm): both faces; explicitly placed lead spans scale with the face;
- ``modification-amplitude`` (µm): every modification's amount set to the value (0 removes them,
  the Fig. 2.18 family).
"""

from dataclasses import dataclass
from typing import Any

import numpy as np

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.cycle import MeshCycle, Support, TwistMode, run_mesh_cycle
from gearvib.solver.mesh.force import Network


@dataclass(frozen=True)
class SweepSettings:
    """Numerical settings of one sweep point."""

    positions: int = 16
    segments_per_line: int = 40
    network: Network = "eq-2.30"
    support: Support = "bearings"
    twist_mode: TwistMode = "specified"


def varied_design(design: GearPairDesign, parameter: str, value: float) -> GearPairDesign:
    """``design`` with the swept parameter set to ``value`` (torque and deflection untouched)."""
    document: dict[str, Any] = design.model_dump()
    if parameter == "twist":
        document["relative_twist_deg"] = value
    elif parameter == "face-width":
        for body in ("pinion", "gear"):
            ratio = value / document[body]["face_width_mm"]
            document[body]["face_width_mm"] = value
            for mod in document[body]["modifications"]:
                for key in ("start_mm", "end_mm"):
                    if mod.get(key) is not None:
                        mod[key] *= ratio
    elif parameter == "modification-amplitude":
        for body in ("pinion", "gear"):
            if value == 0:
                document[body]["modifications"] = []
            for mod in document[body]["modifications"]:
                mod["amount_um"] = value
    return GearPairDesign.model_validate(document)


def _cycle(design: GearPairDesign, torque: float, settings: SweepSettings) -> MeshCycle:
    return run_mesh_cycle(
        design,
        positions=settings.positions,
        segments_per_line=settings.segments_per_line,
        network=settings.network,
        support=settings.support,
        twist_mode=settings.twist_mode,
        torque_Nm=torque,
        pattern_cells=None,
    )


def torque_for_deflection(
    design: GearPairDesign, deflection_m: float, settings: SweepSettings, tolerance: float = 1e-3
) -> tuple[float, MeshCycle]:
    """Torque (N·m) whose mesh-period mean δ̄ equals ``deflection_m``, and its cycle."""
    torque = design.torque_Nm
    cycle = _cycle(design, torque, settings)
    for _ in range(30):
        achieved = cycle.mean("mesh_deflection_m")
        if abs(achieved - deflection_m) <= tolerance * deflection_m:
            break
        torque *= deflection_m / achieved
        cycle = _cycle(design, torque, settings)
    return torque, cycle


def sweep_point(
    design: GearPairDesign, parameter: str, value: float, settings: SweepSettings
) -> dict[str, float | bool]:
    """Mesh-period means at one sweep value, in the units of ``MeshSweepPoint``."""
    if parameter == "mesh-deflection":
        torque, cycle = torque_for_deflection(design, value * 1e-6, settings)
    else:
        torque = value if parameter == "torque" else design.torque_Nm
        cycle = _cycle(varied_design(design, parameter, value), torque, settings)
    mean = cycle.mean
    return {
        "value": value,
        "torque_Nm": torque,
        "converged": bool(cycle.converged.all()),
        "max_residual": float(cycle.residual.max()),
        "mean_mesh_deflection_um": mean("mesh_deflection_m") * 1e6,
        "mean_ste_um": mean("approach_m") * 1e6,
        "mean_k_m_N_per_m": mean("k_m_N_per_m"),
        "mean_k_t_Nm_per_rad": mean("k_t_Nm_per_rad"),
        "mean_b_bar_mm": mean("b_bar_m") * 1e3,
        "mean_c_bar_mm": mean("c_bar_m") * 1e3,
        "mean_k_pt_Nm_per_rad": mean("k_pt"),
        "mean_k_gt_Nm_per_rad": mean("k_gt"),
        "mean_k_po_Nm_per_rad": mean("k_po"),
        "mean_k_go_Nm_per_rad": mean("k_go"),
        "mean_k_ct_Nm_per_rad": mean("k_ct"),
        "mean_A_p_mm": mean("A_p_m") * 1e3,
        "mean_A_g_mm": mean("A_g_m") * 1e3,
        "mean_twist_deg": float(np.degrees(mean("twist_rad"))),
        "mean_contact_fraction": float(np.mean(cycle.contact_fraction)),
    }
