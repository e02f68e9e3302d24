"""Analyses ``pair-modes`` and ``pair-response``: gear-pair dynamics of Chapter 3.

``pair-response`` fans out into independent chunks: the linear solution and one chunk per
nonlinear sweep direction. A direction is never cut into bands: inside a hysteresis (e.g. the
mesh-deflection resonance of the Table 2.1/2.2 pair, 5800–6350 Hz) a band started from the
static solution falls onto the other branch, so each point starts from the state the previous
point of its sweep ended in, whatever ``points_per_band`` and ``overlap_points`` say.
"""

from functools import lru_cache
from math import degrees
from typing import Any

import numpy as np

from gearvib.analyses.base import Analysis, InputRuleError, JSONDict, Progress, whole_analysis
from gearvib.analyses.mesh_surrogate import surrogate_ranges
from gearvib.analyses.pair_continuation import continuation_chunk
from gearvib.analyses.rules.gear_pair import check_constrained, check_pair
from gearvib.analysis_catalogue import SUMMARIES
from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.schemas.mesh_surrogate_analysis import SurrogateSettings
from gearvib.schemas.pair_dynamics_analysis import (
    MeanMeshStiffness,
    ModeResult,
    PairBodies,
    PairModesOptions,
    PairModesResult,
    PairResponseOptions,
    PairResponseResult,
    TwistModelResult,
)
from gearvib.solver.mesh.involute import pair_geometry
from gearvib.solver.mesh.surrogate_force import (
    SurrogateMesh,
    surrogate_force_kernel,
    surrogate_mesh,
)
from gearvib.solver.pair.integration import DEFAULT_STEPS_PER_PERIOD, MIN_STEPS_PER_MESH_CYCLE
from gearvib.solver.pair.model import build_pair_system
from gearvib.solver.pair.modes import (
    PairMode,
    display_scale,
    mesh_stiffness_of,
    pair_modes,
    role_frequency,
    twist_spring,
)
from gearvib.solver.pair.response import linear_point, prepare_response, sweep_band
from gearvib.solver.pair.system import DOF_NAMES, PairSystem
from gearvib.solver.pair.twist_model import twist_model_of


@lru_cache(maxsize=4)
def _system(design_json: str, segments: int, positions: int) -> PairSystem:
    return build_pair_system(GearPairDesign.model_validate_json(design_json), segments, positions)


def pair_system(
    design: GearPairDesign, options: PairModesOptions | PairResponseOptions
) -> PairSystem:
    """The (per-process cached) equations of motion of ``design``."""
    return _system(
        design.model_dump_json(), options.segments_per_line, options.positions_per_mesh_cycle
    )


def check_dynamics(design: GearPairDesign, options: PairModesOptions | PairResponseOptions) -> None:
    """Geometry rules, then no rigid-body mode except a removed driveline rotation."""
    check_pair(design)
    check_constrained(pair_system(design, options), options.remove_rigid_body_rotation)


def _mode_json(index: int, mode: PairMode, system: PairSystem) -> JSONDict:
    scale = display_scale(mode.shape, system)
    return {
        "index": index,
        "frequency_Hz": mode.frequency_Hz,
        "role": mode.role,
        "k_m_energy_share": mode.k_m_share,
        "k_t_energy_share": mode.k_t_share,
        "bearing_energy": [
            {
                "body": b.body,
                "index": b.index,
                "position_mm": b.position_mm,
                **dict(zip(("x", "y", "z", "tilt", "twist", "rotation"), b.shares.tolist())),
            }
            for b in mode.bearing_energy
        ],
        "shape": (mode.shape * scale).tolist(),
    }


def run_modes(
    design: GearPairDesign, options: PairModesOptions, progress: Progress
) -> PairModesResult:
    """Modes, energies, roles and the twist model at the operating torque."""
    system = pair_system(design, options)
    progress(0.5, "static mesh cycle solved")
    remove = options.remove_rigid_body_rotation
    modes = pair_modes(system, options.stiffness, remove)
    by_kind = {
        kind: [m.frequency_Hz for m in pair_modes(system, kind, remove)]
        for kind in ("secant", "tangent")
    }
    mesh_matrix = system.cycle.mean_stiffness(options.stiffness)
    twist = twist_model_of(system.mass, mesh_matrix, system.bearings)
    g = pair_geometry(design)
    return PairModesResult(
        stiffness=options.stiffness,
        dof_names=list(DOF_NAMES),
        modes=[
            ModeResult.model_validate(_mode_json(i + 1, m, system)) for i, m in enumerate(modes)
        ],
        frequencies_secant_Hz=by_kind["secant"],
        frequencies_tangent_Hz=by_kind["tangent"],
        twist_model=TwistModelResult(
            frequencies_Hz=twist.frequencies_Hz.tolist(),
            twist_frequency_Hz=twist.twist_frequency_Hz,
            full_model_twist_frequency_Hz=role_frequency(modes, "mesh-twist"),
        ),
        mean_stiffness=MeanMeshStiffness(
            k_m_N_per_m=mesh_stiffness_of(mesh_matrix, system),
            k_t_Nm_per_rad=twist_spring(mesh_matrix),
            k_pt_Nm_per_rad=float(mesh_matrix[1, 1]),
            k_gt_Nm_per_rad=float(mesh_matrix[7, 7]),
            k_ct_Nm_per_rad=float(mesh_matrix[1, 7]),
        ),
        removed_rigid_body_modes=12 - len(modes),
        static_converged=bool(system.cycle.converged.all()),
        bodies=PairBodies.model_validate(
            {
                "center_distance_mm": g.center_distance_m * 1e3,
                "base_radius_pinion_mm": g.base_radius_pinion_m * 1e3,
                "base_radius_gear_mm": g.base_radius_gear_m * 1e3,
                "tip_radius_pinion_mm": g.tip_radius_pinion_m * 1e3,
                "tip_radius_gear_mm": g.tip_radius_gear_m * 1e3,
                "face_width_mm": g.face_width_m * 1e3,
                "operating_pressure_angle_deg": degrees(g.operating_pressure_angle_rad),
                "base_helix_angle_deg": degrees(g.base_helix_angle_rad),
            }
        ),
    )


def sweep_frequencies(options: PairResponseOptions) -> np.ndarray:
    """The ascending mesh-frequency grid, Hz."""
    start, stop, n = options.mesh_frequency_start_Hz, options.mesh_frequency_stop_Hz, options.points
    if n == 1:
        return np.array([start])
    return np.geomspace(start, stop, n) if options.spacing == "log" else np.linspace(start, stop, n)


def check_response(design: GearPairDesign, options: PairResponseOptions) -> None:
    """Dynamics rules plus detail frequencies inside the sweep."""
    check_dynamics(design, options)
    if options.method == "continuation":
        for field, value, allowed in (
            ("include_speed_terms", options.include_speed_terms, False),
            ("mesh_model", options.mesh_model, "contact"),
        ):
            if value != allowed:
                raise InputRuleError(
                    ("options", field), f"method continuation needs {field} = {allowed}"
                )
    low, high = options.mesh_frequency_start_Hz, options.mesh_frequency_stop_Hz
    for index, f in enumerate(options.detail_frequencies_Hz):
        if not low <= f <= max(low, high):
            raise InputRuleError(
                ("options", "detail_frequencies_Hz", index), f"{f} Hz is outside the sweep"
            )
    surveyed = ("options", "continuation", "motion_survey", "mesh_frequencies_Hz")
    for index, f in enumerate(options.continuation.motion_survey.mesh_frequencies_Hz):
        if options.method != "continuation":
            raise InputRuleError(surveyed, "a motion survey needs method continuation")
        if not low <= f <= max(low, high):
            raise InputRuleError((*surveyed, index), f"{f} Hz is outside the continuation range")


def plan_response(design: GearPairDesign, options: PairResponseOptions) -> list[JSONDict]:
    """One chunk per sweep: linear, speed-up, speed-down (each nonlinear sweep whole); one
    chunk for the continuation method."""
    if options.method == "continuation":
        return [{"sweep": "continuation"}]
    return [{"sweep": s} for s in ("linear", "up", "down") if s in options.sweeps]


def _detail_indices(frequencies: np.ndarray, options: PairResponseOptions) -> set[int]:
    return {int(np.argmin(np.abs(frequencies - f))) for f in options.detail_frequencies_Hz}


def run_response_chunk(
    design: GearPairDesign, options: PairResponseOptions, chunk: JSONDict, progress: Progress
) -> JSONDict:
    """The linear chunk or one whole nonlinear sweep."""
    frequencies = sweep_frequencies(options)
    fast = response_surrogate(design, options) if chunk["sweep"] in ("up", "down") else None
    setup = prepare_response(
        pair_system(design, options),
        options.stiffness,
        options.damping_ratio,
        options.include_speed_terms,
        None if fast is None else (surrogate_force_kernel, fast.kernel_args),
        steps_per_period=options.steps_per_period,
        tolerance=options.steady_state_tolerance,
        max_cycles=options.max_cycles,
    )
    fit = None if fast is None else fast.fit.rms_error
    if chunk["sweep"] == "continuation":
        return {**continuation_chunk(setup, options, progress), "modes": _summary(setup)}
    if chunk["sweep"] == "linear":
        points: list[JSONDict] = []
        for index, f in enumerate(frequencies):
            points.append(linear_point(setup, float(f)).__dict__)
            progress((index + 1) / frequencies.size, f"linear {f:.1f} Hz")
        return {"points": points, "details": [], "modes": _summary(setup)}
    sweep = chunk["sweep"]
    order = list(range(frequencies.size))[:: 1 if sweep == "up" else -1]
    details = _detail_indices(frequencies, options)
    band, detail = sweep_band(
        setup,
        [float(frequencies[i]) for i in order],
        sweep,
        {order.index(i) for i in details},
        options.start,
        progress,
    )
    return {
        "points": [p.__dict__ for p in band],
        "details": detail,
        "modes": _summary(setup),
        "surrogate_fit": fit,
    }


def _summary(setup: Any) -> JSONDict:
    return {
        "frequencies_Hz": [m.frequency_Hz for m in setup.modes],
        "mesh_twist_Hz": role_frequency(setup.modes, "mesh-twist"),
        "mesh_deflection_Hz": role_frequency(setup.modes, "mesh-deflection"),
        "highest_Hz": setup.settings.highest_frequency_Hz,
    }


def assemble_response(
    design: GearPairDesign, options: PairResponseOptions, results: list[JSONDict]
) -> PairResponseResult:
    """All points, linear first, then speed-up ascending and speed-down descending (or the
    continued branches)."""
    if options.method == "continuation":
        return _assemble_continuation(options, results[0])
    rank = {"linear": 0, "up": 1, "down": 2}
    points = [p for r in results for p in r["points"]]
    points.sort(
        key=lambda p: (
            rank[p["sweep"]],
            p["mesh_frequency_Hz"] * (-1 if p["sweep"] == "down" else 1),
        )
    )
    details = [d for r in results for d in r["details"]]
    return PairResponseResult(
        points=points,
        details=details,
        modes=results[0]["modes"],
        damping_ratio=options.damping_ratio,
        stiffness=options.stiffness,
        integration=(
            f"fixed-step RK4, ≥ {options.steps_per_period} steps per period of the highest natural "
            f"frequency ({results[0]['modes']['highest_Hz']:.0f} Hz incl. 10 % margin) and ≥ "
            f"{MIN_STEPS_PER_MESH_CYCLE} per mesh cycle; steady state when the state repeats over "
            f"two mesh cycles within {options.steady_state_tolerance:g} of the response amplitude "
            f"(default {DEFAULT_STEPS_PER_PERIOD} steps: per-period frequency error ≈ 1e-5)"
        ),
        unsteady_points=sum(not p["steady_state"] for p in points),
        mesh_model=options.mesh_model,
        surrogate_fit_rms_relative_error=next(
            (r["surrogate_fit"] for r in results if r.get("surrogate_fit")), None
        ),
    )


def _assemble_continuation(options: PairResponseOptions, traced: JSONDict) -> PairResponseResult:
    return PairResponseResult(
        points=[],
        details=[],
        modes=traced["modes"],
        damping_ratio=options.damping_ratio,
        stiffness=options.stiffness,
        integration=(
            "periodic orbits by shooting (RK4 with the time sweeps' steps, monodromy from the "
            "variational equations) and pseudo-arc-length continuation in mesh frequency "
            f"(largest step {options.continuation.step_max:g}: 10 Hz or 1 µm per unit); Floquet "
            "multipliers at every point"
        ),
        unsteady_points=0,
        mesh_model=options.mesh_model,
        branches=traced["branches"],
        bifurcations=traced["bifurcations"],
        converged=traced["converged"],
        reason=traced["reason"],
        motions=traced["motions"],
    )


@lru_cache(maxsize=4)
def _surrogate(design_json: str, settings_json: str, segments: int) -> SurrogateMesh:
    design = GearPairDesign.model_validate_json(design_json)
    settings = SurrogateSettings.model_validate_json(settings_json)
    return surrogate_mesh(design, surrogate_ranges(settings), segments)


def response_surrogate(
    design: GearPairDesign, options: PairResponseOptions
) -> SurrogateMesh | None:
    """The (per-process cached) fast mesh when ``mesh_model`` is 'surrogate', else None."""
    if options.mesh_model != "surrogate":
        return None
    return _surrogate(
        design.model_dump_json(),
        (options.surrogate or SurrogateSettings()).model_dump_json(),
        options.segments_per_line,
    )


ANALYSES = [
    whole_analysis(
        "pair-modes",
        SUMMARIES["pair-modes"],
        GearPairDesign,
        PairModesOptions,
        PairModesResult,
        run_modes,
        check_dynamics,
    ),
    Analysis(
        name="pair-response",
        summary=SUMMARIES["pair-response"],
        design_type=GearPairDesign,
        options_model=PairResponseOptions,
        result_model=PairResponseResult,
        run_chunk=run_response_chunk,
        assemble=assemble_response,
        plan=plan_response,
        check=check_response,
    ),
]
