"""Analysis ``twist-response``: closed-form primary
resonance of the gear-pair twist mode (Sec. 7.2.2).

Fan-out: one chunk per twist sample (a static mesh cycle with γ specified) and one reference
chunk (free static solution: γ_s, the twist-moment harmonics, Eq. 3.20 from the 12-DOF mean
mesh matrix). ``assemble`` fits the polynomials and evaluates the frequency–amplitude relation
of :mod:`gearvib.solver.pair.twist_vibration`.
"""

from math import degrees, radians
from typing import Literal

import numpy as np

from gearvib.analyses.base import Analysis, JSONDict, Progress
from gearvib.analyses.rules.gear_pair import check_pair
from gearvib.analysis_catalogue import SUMMARIES
from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.schemas.twist_response_analysis import (
    BackbonePoint,
    TwistCurvePoint,
    TwistExcitationHarmonic,
    TwistResponseOptions,
    TwistResponseResult,
    TwistStiffnessFitResult,
    TwistStiffnessSample,
)
from gearvib.solver.mesh.bearings import bearing_matrix
from gearvib.solver.mesh.force import PairMesh
from gearvib.solver.pair.model import build_pair_system
from gearvib.solver.pair.twist_model import twist_model_of
from gearvib.solver.pair.twist_sweep import (
    backbone_Hz,
    mean_static_twist_rad,
    twist_frequency_sweep,
)
from gearvib.solver.pair.twist_vibration import (
    fit_twist_stiffness,
    static_twist_harmonics,
    twist_mode,
    twist_moment_harmonics,
    twist_oscillator,
    twist_sample,
)

_NAMES: tuple[Literal["k_pt", "k_gt", "k_ct"], ...] = ("k_pt", "k_gt", "k_ct")


def twist_values_deg(options: TwistResponseOptions) -> np.ndarray:
    """The sampled relative twists, deg (symmetric, γ = 0 included)."""
    return np.linspace(-options.twist_range_deg, options.twist_range_deg, options.twist_points)


def plan(design: GearPairDesign, options: TwistResponseOptions) -> list[JSONDict]:
    """The reference chunk, then one chunk per twist sample."""
    return [{"kind": "reference"}] + [
        {"kind": "twist", "index": i, "twist_deg": float(v)}
        for i, v in enumerate(twist_values_deg(options))
    ]


def _complex_pairs(values: np.ndarray) -> list[list[float]]:
    return [[float(v.real), float(v.imag)] for v in values.ravel()]


def run_chunk(
    design: GearPairDesign, options: TwistResponseOptions, chunk: JSONDict, progress: Progress
) -> JSONDict:
    """A twist sample or the reference quantities."""
    mesh = PairMesh.from_design(design, options.segments_per_line)
    bearings = bearing_matrix(design)
    if chunk["kind"] == "twist":
        sample = twist_sample(
            mesh,
            bearings,
            design.torque_Nm,
            radians(chunk["twist_deg"]),
            options.positions_per_mesh_cycle,
        )
        progress(1.0, f"twist {chunk['twist_deg']:.4f} deg")
        return {
            "index": chunk["index"],
            "twist_deg": chunk["twist_deg"],
            "secant": sample.secant.tolist(),
            "tangent": sample.tangent.tolist(),
            "converged": sample.converged,
            "max_residual": sample.max_residual,
        }
    system = build_pair_system(design, options.segments_per_line, options.excitation_positions)
    progress(0.5, "free static solution")
    q_static = system.cycle.q_static
    moments = twist_moment_harmonics(mesh, bearings, design.torque_Nm, options.excitation_positions)
    matrix = system.cycle.mean_stiffness(options.stiffness)
    return {
        "kind": "reference",
        "static_twist_rad": mean_static_twist_rad(q_static),
        "inertias": [float(system.mass[1, 1]), float(system.mass[7, 7])],
        "bearings": [float(bearings[1, 1]), float(bearings[7, 7])],
        "eq_3_20_Hz": twist_model_of(system.mass, matrix, bearings).twist_frequency_Hz,
        "twist_moments": _complex_pairs(moments),
        "static_twist": _complex_pairs(static_twist_harmonics(q_static)),
    }


def _complex(pairs: list[list[float]]) -> np.ndarray:
    return np.array([complex(a, b) for a, b in pairs]).reshape(-1, 2)


def assemble(
    design: GearPairDesign, options: TwistResponseOptions, results: list[JSONDict]
) -> TwistResponseResult:
    """Fit, reduce, and evaluate the backbone and the forced response."""
    reference = next(r for r in results if r.get("kind") == "reference")
    samples = sorted((r for r in results if r.get("kind") != "reference"), key=lambda r: r["index"])
    twists = np.radians([s["twist_deg"] for s in samples])
    fit = fit_twist_stiffness(
        twists, np.array([s[options.stiffness] for s in samples]), options.polynomial_degree
    )
    gamma_s = reference["static_twist_rad"]
    oscillator = twist_oscillator(
        fit,
        tuple(reference["inertias"]),
        tuple(reference["bearings"]),
        gamma_s,
        options.stiffness,
        options.damping_ratio,
    )
    mode = twist_mode(oscillator, options.damping_ratio)
    harmonics = _complex(reference["twist_moments"])
    if options.excitation == "static-twist":
        harmonics = _complex(reference["static_twist"]) @ oscillator.linear_stiffness().T
    first = harmonics[0]

    sweep = twist_frequency_sweep(
        oscillator,
        mode,
        first,
        np.linspace(
            options.mesh_frequency_start_Hz, options.mesh_frequency_stop_Hz, options.points
        ),
    )
    multivalued = [s.mesh_frequency_Hz for s in sweep if len(s.branches) > 1]
    curve = [
        TwistCurvePoint(
            mesh_frequency_Hz=s.mesh_frequency_Hz,
            twist_amplitude_deg=degrees(p.twist_amplitude_rad),
            modal_amplitude_deg=degrees(p.modal_amplitude_rad),
            linear_twist_amplitude_deg=degrees(s.linear_twist_amplitude_rad),
            stable=p.stable,
            branch=b,
        )
        for s in sweep
        for b, p in enumerate(s.branches)
    ]
    peak = max(curve, key=lambda p: p.twist_amplitude_deg)
    amplitudes = np.radians(
        np.linspace(
            0.0,
            1.5 * max(peak.modal_amplitude_deg, options.twist_range_deg),
            options.backbone_points,
        )
    )
    backbone = [
        BackbonePoint(twist_amplitude_deg=degrees(a), frequency_Hz=f)
        for a, f in zip(amplitudes, backbone_Hz(mode, amplitudes), strict=True)
    ]
    warnings = [
        (
            "exploratory (Section 7.2.2): the quasi-static twist stiffnesses k(γ) let every other "
            "degree of freedom re-equilibrate; for the Table 2.1/2.2 pair this reduction does not "
            "reproduce the full 12-DOF resonance (pair-response: 487 Hz up / 472 Hz down at 2 % "
            "damping), so check a design with pair-response before relying on this curve"
        )
    ]
    outside = [
        p.mesh_frequency_Hz
        for p in curve
        if abs(degrees(gamma_s)) + p.modal_amplitude_deg > options.twist_range_deg
    ]
    if outside:
        warnings.append(
            f"twist amplitude leaves the fitted range ±{options.twist_range_deg:g} deg between "
            f"{min(outside):.1f} and {max(outside):.1f} Hz: the polynomial is extrapolated there"
        )
    if not all(s["converged"] for s in samples):
        warnings.append("some static solutions of the twist samples did not converge (see samples)")
    increment = mode.stiffness_increment()
    return TwistResponseResult(
        stiffness=options.stiffness,
        excitation=options.excitation,
        damping_ratio=options.damping_ratio,
        static_twist_deg=degrees(gamma_s),
        samples=[
            TwistStiffnessSample(
                twist_deg=s["twist_deg"],
                k_pt_Nm_per_rad=s[options.stiffness][0],
                k_gt_Nm_per_rad=s[options.stiffness][1],
                k_ct_Nm_per_rad=s[options.stiffness][2],
                converged=s["converged"],
                max_residual=s["max_residual"],
            )
            for s in samples
        ],
        fits=[
            TwistStiffnessFitResult(
                name=name,
                coefficients_Nm_per_rad=fit.coefficients[i].tolist(),
                rms_relative_error=float(fit.rms_error[i]),
                max_relative_error=float(fit.max_error[i]),
            )
            for i, name in enumerate(_NAMES)
        ],
        linear_twist_frequency_Hz=mode.frequency_Hz,
        eq_3_20_twist_frequency_Hz=reference["eq_3_20_Hz"],
        modal_mass_kg_m2=mode.modal_mass,
        nonlinear_coefficients=mode.alpha.tolist(),
        effective_cubic_coefficient=float(increment.coef[1]),
        excitation_harmonics=[
            TwistExcitationHarmonic(
                order=n + 1,
                pinion_real_Nm=float(h[0].real),
                pinion_imag_Nm=float(h[0].imag),
                gear_real_Nm=float(h[1].real),
                gear_imag_Nm=float(h[1].imag),
                modal_force_Nm=float(abs(mode.shape @ h)),
            )
            for n, h in enumerate(harmonics)
        ],
        backbone=backbone,
        curve=curve,
        peak_frequency_Hz=peak.mesh_frequency_Hz,
        peak_twist_amplitude_deg=peak.twist_amplitude_deg,
        multivalued_range_Hz=[min(multivalued), max(multivalued)] if multivalued else None,
        warnings=warnings,
    )


ANALYSES = [
    Analysis(
        name="twist-response",
        summary=SUMMARIES["twist-response"],
        design_type=GearPairDesign,
        options_model=TwistResponseOptions,
        result_model=TwistResponseResult,
        run_chunk=run_chunk,
        assemble=assemble,
        plan=plan,
        check=check_pair,
    ),
]
