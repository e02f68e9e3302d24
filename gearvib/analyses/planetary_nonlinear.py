"""The nonlinear sweep option of ``planetary-response`` (Section 7.2.3).

Two chunks, speed-up and speed-down, each sweeping its direction from the state the previous
point ended in (:mod:`gearvib.solver.planetary.nonlinear_sweep`); the speed-up chunk also returns
the linear points. Only a set given by its gears has contact-line meshes to integrate.

Every point carries, per harmonic 1 … 4, the net loads on sun, ring and carrier with what the
Chapter 6 rules cancel, and the mode-type shares with their leak
(:func:`gearvib.solver.phasing.nonlinear_rules.harmonic_checks`) on the set's own modes or, for a
mistuned or unequally spaced set, on those of its tuned, equally spaced counterpart. A planet
override's sun-planet or ring-planet mesh mistunes that mesh's contact-line model: its k_c and
k_b are scaled by the override's k over the derived k, and the override's κ and c are kept apart
from the scaling (:mod:`gearvib.analyses.planetary_mesh_overrides`).

The input member (sun or carrier, ring fixed) sets the applied torques
(:mod:`gearvib.solver.planetary.drive`). At each detail frequency (nearest sweep point) a sweep
also returns the histories of its steady window and every mesh's dynamic contact pattern, binned
as a gear pair's (:func:`gearvib.solver.pair.response.contact_pattern`).
"""

from functools import partial
from typing import Any

import numpy as np

from gearvib.analyses.base import InputRuleError, JSONDict, Progress
from gearvib.analyses.planetary_mesh_overrides import nonlinear_set, pattern_springs
from gearvib.schemas.planetary import PlanetaryDesign
from gearvib.schemas.planetary_gears import PlanetaryGearsDesign
from gearvib.schemas.planetary_response_analysis import (
    NonlinearDetail,
    NonlinearPoint,
    NonlinearSweepOptions,
    PlanetaryResponseOptions,
)
from gearvib.solver.pair.response import contact_pattern
from gearvib.solver.phasing.nonlinear_rules import harmonic_checks, set_mesh_phases
from gearvib.solver.planetary.mistuning import reference_basis
from gearvib.solver.planetary.nonlinear import (
    NonlinearSetup,
    NonlinearSteadyState,
    prepare_nonlinear,
)
from gearvib.solver.planetary.nonlinear_details import detail_histories, mesh_segment_states
from gearvib.solver.planetary.nonlinear_loads import ModeBasis
from gearvib.solver.planetary.nonlinear_sweep import linear_points, sweep

DIRECTIONS = ("up", "down")
RULE_HARMONICS = 4


def check_nonlinear(
    given: PlanetaryDesign | PlanetaryGearsDesign, options: PlanetaryResponseOptions
) -> None:
    """The nonlinear sweep needs the gears (kind ``planetary-gears``)."""
    if options.nonlinear is not None and not isinstance(given, PlanetaryGearsDesign):
        raise InputRuleError(
            ("options", "nonlinear"),
            "rule: the nonlinear sweep integrates the contact-line meshes of a set given by its "
            "gears (design kind 'planetary-gears')",
        )


def nonlinear_chunks(options: PlanetaryResponseOptions, first_index: int) -> list[JSONDict]:
    """One chunk per sweep direction, after the linear bands."""
    if options.nonlinear is None:
        return []
    return [{"index": first_index + k, "sweep": d} for k, d in enumerate(DIRECTIONS)]


def _frequencies(sweep_options: NonlinearSweepOptions, direction: str) -> list[float]:
    grid = np.linspace(
        sweep_options.mesh_frequency_start_Hz,
        sweep_options.mesh_frequency_stop_Hz,
        sweep_options.mesh_frequency_points,
    )
    return [float(f) for f in (grid if direction == "up" else grid[::-1])]


def run_nonlinear_chunk(
    given: PlanetaryGearsDesign,
    options: PlanetaryResponseOptions,
    chunk: JSONDict,
    progress: Progress,
) -> JSONDict:
    """The points of one sweep direction (and the linear ones with the speed-up sweep)."""
    assert options.nonlinear is not None
    gears = nonlinear_set(given)
    setup = prepare_nonlinear(
        gears,
        set_mesh_phases(gears),
        options.damping_ratio,
        segments_per_line=given.mesh_model.segments_per_line,
        input_member=options.nonlinear.input_member,
        pattern_springs=pattern_springs(given, gears),
        tolerance=options.nonlinear.tolerance,
        max_cycles=options.nonlinear.max_cycles,
    )
    direction = chunk["sweep"]
    frequencies = _frequencies(options.nonlinear, direction)
    progress(0.05, f"{direction} sweep prepared")
    check = partial(_rule_check, reference_basis(given, setup.system))
    wanted = _detail_indices(options.nonlinear.detail_frequencies_Hz, frequencies)
    details: list[JSONDict] = []

    def keep(index: int, f: float, steady: NonlinearSteadyState) -> None:
        for requested in wanted.get(index, []):
            details.append(_detail(setup, steady, requested, f, direction))

    points = linear_points(setup, frequencies, check) if direction == "up" else []
    points += sweep(setup, frequencies, direction, check, progress, keep)
    return {"index": chunk["index"], "sweep": direction, "points": points, "details": details}


def _detail_indices(requested: list[float], frequencies: list[float]) -> dict[int, list[float]]:
    """Sweep index of the point nearest each requested detail frequency → those frequencies."""
    out: dict[int, list[float]] = {}
    for f in requested:
        out.setdefault(int(np.argmin(np.abs(np.asarray(frequencies) - f))), []).append(f)
    return out


def _detail(
    setup: NonlinearSetup, steady: NonlinearSteadyState, requested: float, f: float, sweep: str
) -> JSONDict:
    steps = setup.steps_per_cycle(f)
    patterns = [
        contact_pattern(states, pair.geometry.base_radius_pinion_m, pair.geometry.face_width_m)
        for pair, states in zip(setup.couplings.pairs, mesh_segment_states(setup, steady.q))
    ]
    return {
        "requested_frequency_Hz": requested,
        "mesh_frequency_Hz": f,
        "sweep": sweep,
        "steady_state": steady.converged,
        **detail_histories(setup, steady.q, steps),
        "contact_patterns": patterns,
    }


def _rule_check(
    basis: ModeBasis, setup: NonlinearSetup, q: np.ndarray, steps: int, cycles: int, linear: bool
) -> dict[str, Any]:
    harmonics = harmonic_checks(setup, q, steps, cycles, RULE_HARMONICS, basis)
    return {
        "max_cancellation_ratio": None
        if linear
        else max(h["cancellation_ratio"] for h in harmonics),
        "harmonics": harmonics,
        "mode_basis": basis.source,
    }


def nonlinear_points(chunk_results: list[JSONDict]) -> list[NonlinearPoint] | None:
    """linear, up, down points from the nonlinear chunks (None without a nonlinear sweep)."""
    chunks = {r["sweep"]: r["points"] for r in chunk_results if "sweep" in r}
    if not chunks:
        return None
    return [NonlinearPoint(**p) for d in DIRECTIONS for p in chunks[d]]


def nonlinear_details(chunk_results: list[JSONDict]) -> list[NonlinearDetail] | None:
    """The detail histories of the nonlinear chunks, up then down (None without a sweep)."""
    chunks = {r["sweep"]: r.get("details", []) for r in chunk_results if "sweep" in r}
    if not chunks:
        return None
    return [NonlinearDetail(**d) for direction in DIRECTIONS for d in chunks[direction]]
