"""The `continuation` method of `pair-response`: periodic orbits of Eq. (3.6) traced in mesh
frequency by harmonic balance and pseudo-arc-length continuation (gearvib.solver.pair.orbits),
with Floquet stability from the mesh tangent along each orbit, located folds and bifurcations
and the period-2 branches of period doublings.
One chunk; a branch that stalls or runs out of points is returned as far as it was traced, with
``converged`` false and the reason."""

from gearvib.analyses.base import JSONDict, Progress
from gearvib.analyses.pair_motions import motion_payloads
from gearvib.schemas.pair_dynamics_analysis import (
    OrbitBifurcation,
    OrbitBranch,
    OrbitPoint,
    PairResponseOptions,
)
from gearvib.solver.pair.orbit_system import FREQUENCY_SCALE_HZ, orbit_system
from gearvib.solver.pair.orbits import MEASURES, continuation_settings, trace_pair_orbits
from gearvib.solver.pair.response import ResponseSetup
from gearvib.solver.periodic.branch import Branch, ContinuationResult

POINT_MEASURES = (*MEASURES, "contact_loss_fraction")


def continuation_chunk(
    setup: ResponseSetup, options: PairResponseOptions, progress: Progress
) -> JSONDict:
    """Trace the orbits over [mesh_frequency_start_Hz, mesh_frequency_stop_Hz]."""
    progress(0.0, "continuation of periodic orbits")
    settings = continuation_settings(
        options.mesh_frequency_start_Hz,
        options.mesh_frequency_stop_Hz,
        step_max=options.continuation.step_max,
        max_points=options.continuation.max_points,
    )
    orbit = orbit_system(setup)
    traced = trace_pair_orbits(
        orbit,
        settings,
        start_harmonics=options.continuation.start_harmonics,
        switch_branches=options.continuation.period_doubled_branches,
    )
    survey, primary = options.continuation.motion_survey, traced.branches[0]
    motions = motion_payloads(orbit, primary, survey, progress) if primary.parameter else []
    progress(1.0, "continuation done")
    return {**_payload(traced), "motions": motions}


def _payload(traced: ContinuationResult) -> JSONDict:
    bifurcations = [
        OrbitBifurcation(
            mesh_frequency_Hz=f.parameter * FREQUENCY_SCALE_HZ,
            type=f.type,  # type: ignore[arg-type]
            branch=k,
            rms_dte_um=f.measures.get("rms_dte_um", 0.0),
        ).model_dump(mode="json")
        for k, b in enumerate(traced.branches)
        for f in b.bifurcations
    ]
    return {
        "branches": [_branch(b) for b in traced.branches],
        "bifurcations": bifurcations,
        "converged": traced.converged,
        "reason": traced.reason,
    }


def _branch(branch: Branch) -> JSONDict:
    points = [
        OrbitPoint(
            mesh_frequency_Hz=lam * FREQUENCY_SCALE_HZ,
            stable=stable,
            max_multiplier_abs=largest,
            **{name: measures[name] for name in POINT_MEASURES},
        )
        for lam, measures, stable, largest in zip(
            branch.parameter, branch.measures, branch.stable, branch.max_multiplier_abs
        )
    ]
    return OrbitBranch(
        period_cycles=branch.period_multiple,
        converged=branch.converged,
        reason=branch.reason,
        points=points,
    ).model_dump(mode="json")
