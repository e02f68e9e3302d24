"""The Chapter 6 rules applied to the nonlinear planetary model (Section 7.2.4).

``set_mesh_phases``: the phases φ_j at which the 2p contact-line meshes run (sun-planet meshes
Z_s(α_i − α_1)/2π, then ring-planet −Z_r(α_i − α_1)/2π cycles, ``phasing_rules``).
``harmonic_checks``: per harmonic p, the net loads on sun, ring and carrier (Σ over planets of
their planet loads, N and N·m, of a steady window:
:func:`gearvib.solver.planetary.nonlinear_loads.steady_member_loads`), which of them the rules
cancel and the largest cancelled over the largest surviving one, measured as the linear
analysis measures it (``response.cancellation_ratio``); and the
response's share of each linear mode type (:func:`nonlinear_loads.harmonic_type_shares`) with the
share that leaks into the types the rules say harmonic p does not excite (Section 6.3:
in-phase → rotational-axial, sequential → translational-tilting, counter-phase → planet modes;
for unequal spacing the types are indicative, ``excitable_mode_types``), both as an energy
share and as the amplitude ratio √(leaked / excited).
"""

from typing import Any

import numpy as np

from gearvib.solver.phasing.rules import MEMBERS, phasing_rules, vanishing_mask
from gearvib.solver.planetary.assembly import design_planet_angles
from gearvib.solver.planetary.gear_design import GearSet
from gearvib.solver.planetary.nonlinear import NonlinearSetup
from gearvib.solver.planetary.nonlinear_loads import (
    ModeBasis,
    harmonic_type_shares,
    steady_member_loads,
)
from gearvib.solver.planetary.response import cancellation_ratio, load_groups, member_levels

LOAD_GROUPS = ("radial_force_N", "tilting_moment_Nm", "axial_thrust_N", "torque_Nm")


def set_mesh_phases(gears: GearSet) -> np.ndarray:
    """φ_j (cycles), sun-planet meshes then ring-planet meshes, planet order."""
    design = gears.design
    rules = phasing_rules(design.sun_teeth, design.ring_teeth, design_planet_angles(design), 1)
    sun = [p.sun_planet_phase_cycles for p in rules.planets]
    ring = [p.ring_planet_phase_cycles for p in rules.planets]
    return np.array(sun + ring, dtype=float)


def _ratios(
    setup: NonlinearSetup, q: np.ndarray, steps: int, cycles: int, harmonics: int
) -> tuple[list[float], Any, list[Any]]:
    """Per harmonic the cancellation ratio; the rules and the member loads."""
    angles = setup.model.planet_angles_rad
    rules = phasing_rules(setup.sun_teeth, setup.ring_teeth, angles, harmonics)
    loads = steady_member_loads(setup, q, steps, cycles, harmonics)
    ratios = [
        float(cancellation_ratio(member_levels(loads, row), vanishing_mask(h))[0])
        for row, h in enumerate(rules.harmonics)
    ]
    return ratios, rules, loads


def _leak(shares: dict[str, float], excited: tuple[str, ...]) -> tuple[float, float | None]:
    """(share of the types not in ``excited``, √(that share / the excited types' share), None
    when no excited type responds)."""
    leaked = sum(v for t, v in shares.items() if t not in excited)
    kept = sum(v for t, v in shares.items() if t in excited)
    return leaked, float(np.sqrt(leaked / kept)) if kept > 0 else None


def harmonic_checks(
    setup: NonlinearSetup,
    q: np.ndarray,
    steps: int,
    cycles: int,
    harmonics: int,
    basis: ModeBasis,
) -> list[dict[str, Any]]:
    """Per harmonic 1 … ``harmonics`` of the window ``q``: net loads, what the rules cancel and the
    mode-type shares on ``basis`` with their leak (module docstring)."""
    ratios, rules, loads = _ratios(setup, q, steps, cycles, harmonics)
    shares = harmonic_type_shares(basis, q, cycles, harmonics)
    out = []
    for row, rule in enumerate(rules.harmonics):
        mask = vanishing_mask(rule)
        leak, amplitude = _leak(shares[row], rule.mode_types)
        net = [load_groups(m.planet[0, row]) for m in loads]
        out.append(
            {
                "harmonic": rule.harmonic,
                "category": rule.category,
                "excitable_mode_types": list(rule.mode_types),
                "mode_type_share": shares[row],
                "leak_share": leak,
                "leak_amplitude_ratio": amplitude,
                "net_loads": {
                    member: dict(zip(LOAD_GROUPS, map(float, net[m])))
                    for m, member in enumerate(MEMBERS)
                },
                "cancelled": {
                    member: [g for g, gone in zip(LOAD_GROUPS, mask[m]) if gone]
                    for m, member in enumerate(MEMBERS)
                },
                "cancellation_ratio": ratios[row],
            }
        )
    return out
