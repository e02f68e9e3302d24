"""Analysis ``planetary-response``: steady-state response of the Chapter 5 planetary model to
phased periodic mesh excitation (Sections 7.2.3–7.2.4), harmonic by harmonic.

The mesh-frequency grid is split into bands of ``points_per_chunk`` frequencies, one chunk each;
``assemble`` joins the bands, finds the response peaks and checks the Chapter 6 rules.
"""

import numpy as np

from gearvib.analyses.base import Analysis, InputRuleError, JSONDict, Progress
from gearvib.analyses.planetary_gears import (
    PlanetaryInput,
    check_mesh_positions,
    derived_set,
    parameter_design,
)
from gearvib.analyses.planetary_nonlinear import (
    check_nonlinear,
    nonlinear_chunks,
    nonlinear_details,
    nonlinear_points,
    run_nonlinear_chunk,
)
from gearvib.analyses.rules.planetary import check_planetary_set
from gearvib.analysis_catalogue import SUMMARIES
from gearvib.schemas.phasing_analysis import MemberVanishing
from gearvib.schemas.planetary import PlanetaryDesign
from gearvib.schemas.planetary_gears import PlanetaryGearsDesign
from gearvib.schemas.planetary_response_analysis import (
    HarmonicResponse,
    LoadSpectrum,
    MemberResponse,
    MeshExcitationInfo,
    MotionSpectrum,
    PlanetaryResponseOptions,
    PlanetaryResponseResult,
    ResponseMode,
    ResponsePeak,
    RuleCheck,
)
from gearvib.solver.phasing.rules import (
    MEMBERS,
    HarmonicPhasing,
    Member,
    PhasingRules,
    phasing_rules,
    vanishing_mask,
)
from gearvib.solver.planetary.assembly import design_planet_angles
from gearvib.solver.planetary.gear_meshes import MeshName
from gearvib.solver.planetary.mesh_waveform import ring_planet_geometry, sun_planet_geometry
from gearvib.solver.planetary.model import planetary_model
from gearvib.solver.planetary.pair_waveform import transmission_error_samples
from gearvib.solver.planetary.response import (
    CANCELLED_LEVEL,
    LOAD_GROUPS,
    MOTION_GROUPS,
    ResponseSystem,
    cancellation_ratio,
    contact_transmission_error,
    excitation_harmonics,
    force_harmonics,
    harmonic_response,
    load_groups,
    member_levels,
    member_loads,
    modal_participation,
    motion_groups,
    response_peaks,
    response_system,
    spring_excitation,
)
from gearvib.solver.planetary.response_summary import (
    participation_shares,
    response_norm,
    rms_over_harmonics,
    rule_levels,
)

UM = 1e-6
SHARE_LEVEL = 1e-12
_MESHES = {"sun_planet": sun_planet_geometry, "ring_planet": ring_planet_geometry}


def mesh_frequencies(options: PlanetaryResponseOptions) -> np.ndarray:
    """The sweep grid, Hz."""
    a, b, n = (
        options.mesh_frequency_start_Hz,
        options.mesh_frequency_stop_Hz,
        options.mesh_frequency_points,
    )
    return np.geomspace(a, b, n) if options.spacing == "log" else np.linspace(a, b, n)


def _mesh_model_error(
    design: PlanetaryGearsDesign, mesh: str, samples: int
) -> tuple[np.ndarray, MeshExcitationInfo]:
    """Planet 1's static transmission error from the Chapter 2 model (every planet's, tuned)."""
    name: MeshName = "sun-planet" if mesh == "sun_planet" else "ring-planet"
    derived = derived_set(design)
    table = derived.tables[name]
    cycle = derived.mesh(name, 1).springs
    error = transmission_error_samples(cycle, samples)
    return error, MeshExcitationInfo(
        source="mesh model",
        samples=samples,
        peak_to_peak_um=float(np.ptp(error)) / UM,
        harmonic_amplitudes_um=[],
        profile_contact_ratio=table.contact_ratio_transverse,
        overlap_ratio=table.contact_ratio_overlap,
        mean_normal_force_N=float(np.mean(cycle.force_N)),
    )


def _transmission_error(
    given: PlanetaryDesign | PlanetaryGearsDesign, options: PlanetaryResponseOptions, mesh: str
) -> tuple[np.ndarray, MeshExcitationInfo | None]:
    """e(τ) samples (m) of one mesh type, and what the model that gave them says about it."""
    user = getattr(options, f"{mesh}_transmission_error_um")
    if user is not None:
        return np.asarray(user) * UM, None
    if isinstance(given, PlanetaryGearsDesign):
        return _mesh_model_error(given, mesh, options.samples_per_mesh_cycle)
    design = given
    geometry = _MESHES[mesh](design, options.sun_torque_Nm)
    k = getattr(design, f"{mesh}_mesh").k_N_per_m
    samples = contact_transmission_error(geometry, k, options.samples_per_mesh_cycle)
    return samples, MeshExcitationInfo(
        source="contact-line model",
        samples=options.samples_per_mesh_cycle,
        peak_to_peak_um=float(np.ptp(samples)) / UM,
        harmonic_amplitudes_um=[],
        profile_contact_ratio=geometry.profile_contact_ratio,
        overlap_ratio=geometry.overlap_ratio,
        mean_normal_force_N=geometry.mean_normal_force_N,
    )


def check(given: PlanetaryDesign | PlanetaryGearsDesign, options: PlanetaryResponseOptions) -> None:
    """The planetary-modes rules (geometry, assembly, collisions, constraints), then excitation;
    for a set by gears its rules and enough mesh positions for the harmonics."""
    check_mesh_positions(given, options.harmonics)
    check_nonlinear(given, options)
    check_planetary_set(parameter_design(given))
    needed = 2 * options.harmonics + 1
    for mesh in _MESHES:
        field = f"{mesh}_transmission_error_um"
        user = getattr(options, field)
        if user is not None and len(user) < needed:
            raise InputRuleError(
                ("options", field),
                f"{len(user)} samples cannot resolve {options.harmonics} harmonics "
                f"(need at least 2P + 1 = {needed})",
            )
        if user is None:
            try:
                _transmission_error(given, options, mesh)
            except ValueError as error:
                raise InputRuleError(
                    ("design", "planet_tip_diameter_mm"),
                    f"rule: the {mesh.replace('_', '-')} mesh needs a contact ratio of at least 1 "
                    f"for the default excitation ({error}); give options.{field} instead",
                ) from error


def plan(
    design: PlanetaryDesign | PlanetaryGearsDesign, options: PlanetaryResponseOptions
) -> list[JSONDict]:
    """Bands of ``points_per_chunk`` consecutive mesh frequencies; the nonlinear sweeps."""
    n, size = options.mesh_frequency_points, options.points_per_chunk
    bands = [
        {"index": k, "start": a, "stop": min(a + size, n)} for k, a in enumerate(range(0, n, size))
    ]
    return bands + nonlinear_chunks(options, len(bands))


def _rules(design: PlanetaryDesign, options: PlanetaryResponseOptions) -> PhasingRules:
    return phasing_rules(
        design.sun_teeth, design.ring_teeth, design_planet_angles(design), options.harmonics
    )


def _excitation(
    given: PlanetaryDesign | PlanetaryGearsDesign,
    options: PlanetaryResponseOptions,
    system: ResponseSystem,
    rules: PhasingRules,
) -> np.ndarray:
    """e_s per harmonic and spring: fixed-load error scaled by k̄/k_i on mistuned meshes."""
    model = system.model
    design = parameter_design(given)
    sun, _ = _transmission_error(given, options, "sun_planet")
    ring, _ = _transmission_error(given, options, "ring_planet")
    phases = np.array(
        [[p.sun_planet_phase_cycles, p.ring_planet_phase_cycles] for p in rules.planets]
    )
    return spring_excitation(
        system,
        excitation_harmonics(sun, options.harmonics),
        excitation_harmonics(ring, options.harmonics),
        phases[:, 0],
        phases[:, 1],
        np.array([design.sun_planet_mesh.k_N_per_m / m.k for m in model.sun_meshes]),
        np.array([design.ring_planet_mesh.k_N_per_m / m.k for m in model.ring_meshes]),
    )


def _lists(values: np.ndarray) -> list[list[float]]:
    """(frequencies, …) → per trailing index, the list over frequencies."""
    flat = values.reshape(values.shape[0], -1)
    return [flat[:, j].tolist() for j in range(flat.shape[1])]


def run_chunk(
    given: PlanetaryDesign | PlanetaryGearsDesign,
    options: PlanetaryResponseOptions,
    chunk: JSONDict,
    progress: Progress,
) -> JSONDict:
    """Response of one band of mesh frequencies, every harmonic (or one nonlinear sweep)."""
    if "sweep" in chunk:
        assert isinstance(given, PlanetaryGearsDesign)
        return run_nonlinear_chunk(given, options, chunk, progress)
    design = parameter_design(given)
    frequencies = mesh_frequencies(options)[chunk["start"] : chunk["stop"]]
    system = response_system(planetary_model(design), options.damping_ratio)
    rules = _rules(design, options)
    excitation = _excitation(given, options, system, rules)
    progress(0.2, "model and excitation")
    response = harmonic_response(system, force_harmonics(system, excitation), frequencies)
    progress(0.7, f"{frequencies.size} frequencies × {options.harmonics} harmonics solved")
    loads = [member_loads(system, response, excitation, h) for h in range(3)]
    participation = modal_participation(system, response)
    norm = response_norm(system, response)
    harmonics = []
    for row, harmonic in enumerate(rules.harmonics):
        relative = member_levels(loads, row)
        vanishing = vanishing_mask(harmonic)
        harmonics.append(
            {
                "motion": [_lists(motion_groups(response[:, row], h)) for h in range(3)],
                "bearing": [_lists(load_groups(m.bearing[:, row])) for m in loads],
                "planet": [_lists(load_groups(m.planet[:, row])) for m in loads],
                "participation": {t: a[:, row].tolist() for t, a in participation.items()},
                "norm": norm[:, row].tolist(),
                "relative_max": relative.max(axis=0).tolist(),
                "relative_min": relative.min(axis=0).tolist(),
                "ratio_max": float(cancellation_ratio(relative, vanishing).max()),
            }
        )
    progress(1.0, "done")
    return {"index": chunk["index"], "start": chunk["start"], "harmonics": harmonics}


def _join(results: list[JSONDict], row: int, key: str) -> np.ndarray:
    """Concatenate one per-frequency field over the bands: (frequencies, …)."""
    parts = [np.moveaxis(np.array(r["harmonics"][row][key]), -1, 0) for r in results]
    return np.concatenate(parts, axis=0)


def _motion(values: np.ndarray) -> MotionSpectrum:
    return MotionSpectrum(
        **{
            f"{g}_{u}": values[:, j].tolist()
            for j, (g, u) in enumerate(zip(MOTION_GROUPS, ("rad", "rad", "m", "m")))
        }
    )


def _loads(values: np.ndarray) -> LoadSpectrum:
    units = ("N", "Nm", "N", "Nm")
    return LoadSpectrum(
        **{f"{g}_{u}": values[:, j].tolist() for j, (g, u) in enumerate(zip(LOAD_GROUPS, units))}
    )


def _members(
    motion: np.ndarray, bearing: np.ndarray, planet: np.ndarray
) -> dict[Member, MemberResponse]:
    """(frequencies, members, 4) arrays → member responses."""
    return {
        name: MemberResponse(
            motion=_motion(motion[:, h]),
            bearing_loads=_loads(bearing[:, h]),
            planet_loads=_loads(planet[:, h]),
        )
        for h, name in enumerate(MEMBERS)
    }


def _rule_check(results: list[JSONDict], row: int, rule: HarmonicPhasing) -> RuleCheck:
    rel_max = np.max([r["harmonics"][row]["relative_max"] for r in results], axis=0)
    rel_min = np.min([r["harmonics"][row]["relative_min"] for r in results], axis=0)
    ratio = max(r["harmonics"][row]["ratio_max"] for r in results)
    cancelled, surviving = rule_levels(rel_max, rel_min, vanishing_mask(rule))
    return RuleCheck(
        vanishing={h: MemberVanishing(**vars(rule.vanishing[h])) for h in MEMBERS},
        max_cancelled_relative=cancelled,
        min_surviving_relative=surviving,
        max_cancellation_ratio=ratio,
        agrees=ratio < CANCELLED_LEVEL,
    )


def _harmonic(
    results: list[JSONDict],
    row: int,
    rules: PhasingRules,
    system: ResponseSystem,
    frequencies: np.ndarray,
) -> tuple[HarmonicResponse, np.ndarray]:
    rule = rules.harmonics[row]
    motion, bearing, planet = (_join(results, row, key) for key in ("motion", "bearing", "planet"))
    participation = {
        t: np.concatenate([r["harmonics"][row]["participation"][t] for r in results])
        for t in results[0]["harmonics"][row]["participation"]
    }
    share = participation_shares(participation)
    norm = np.concatenate([r["harmonics"][row]["norm"] for r in results])
    freqs, types = system.modes.frequencies_Hz, system.classified.types
    peaks = [
        ResponsePeak(
            **vars(p),
            mesh_frequency_offset_Hz=None
            if p.mode_frequency_Hz is None
            else p.mesh_frequency_Hz - p.mode_frequency_Hz / rule.harmonic,
        )
        for p in response_peaks(frequencies, norm, rule.harmonic, freqs, types, rule.mode_types)
    ]
    response = HarmonicResponse(
        harmonic=rule.harmonic,
        k=rule.k,
        category=rule.category,
        excitable_mode_types=list(rule.mode_types),
        responding_mode_types=[t for t, s in share.items() if s.max() > SHARE_LEVEL],  # type: ignore[misc]
        members=_members(motion, bearing, planet),
        modal_participation={t: a.tolist() for t, a in participation.items()},
        participation_share={t: s.tolist() for t, s in share.items()},
        peaks=peaks,
        rule_check=_rule_check(results, row, rule),
    )
    return response, np.stack([motion, bearing, planet])


def _excitation_info(
    given: PlanetaryDesign | PlanetaryGearsDesign, options: PlanetaryResponseOptions, mesh: str
) -> MeshExcitationInfo:
    samples, info = _transmission_error(given, options, mesh)
    amplitudes = (np.abs(excitation_harmonics(samples, options.harmonics)) / UM).tolist()
    if info is None:
        return MeshExcitationInfo(
            source="user",
            samples=samples.size,
            peak_to_peak_um=float(np.ptp(samples)) / UM,
            harmonic_amplitudes_um=amplitudes,
        )
    return info.model_copy(update={"harmonic_amplitudes_um": amplitudes})


def _warnings(design: PlanetaryDesign, system: ResponseSystem, rules: PhasingRules) -> list[str]:
    notes = []
    if not system.model.tuned:
        notes.append(
            "planet_overrides break the symmetry Chapter 6 assumes: the rules need not hold"
        )
    if rules.spacing != "equal":
        notes.append(
            "mode types are indicative: the Chapter 5 classes assume equally spaced planets"
        )
    if any(h.category != h.ring_category for h in rules.harmonics):
        notes.append("sun-planet and ring-planet phase categories differ (planets not assemblable)")
    return notes


def assemble(
    given: PlanetaryDesign | PlanetaryGearsDesign,
    options: PlanetaryResponseOptions,
    chunk_results: list[JSONDict],
) -> PlanetaryResponseResult:
    """Join the bands; peaks, rule checks, RMS over harmonics."""
    design = parameter_design(given)
    results = sorted((r for r in chunk_results if "start" in r), key=lambda r: r["start"])
    frequencies = mesh_frequencies(options)
    system = response_system(planetary_model(design), options.damping_ratio)
    rules = _rules(design, options)
    harmonics, stacks = zip(
        *(_harmonic(results, row, rules, system, frequencies) for row in range(options.harmonics))
    )
    rms = rms_over_harmonics(np.array(stacks))
    return PlanetaryResponseResult(
        mesh_frequencies_Hz=frequencies.tolist(),
        damping_ratio=options.damping_ratio,
        harmonics=list(harmonics),
        rms=_members(*rms),
        modes=[
            ResponseMode(index=k, frequency_Hz=float(f), type=t)
            for k, (f, t) in enumerate(zip(system.modes.frequencies_Hz, system.classified.types))
        ],
        sun_planet_excitation=_excitation_info(given, options, "sun_planet"),
        ring_planet_excitation=_excitation_info(given, options, "ring_planet"),
        rules_hold=all(h.rule_check.agrees for h in harmonics),
        warnings=_warnings(design, system, rules),
        nonlinear_points=nonlinear_points(chunk_results),
        nonlinear_details=nonlinear_details(chunk_results),
    )


ANALYSES = [
    Analysis(
        name="planetary-response",
        summary=(SUMMARIES["planetary-response"]),
        design_type=PlanetaryInput,
        options_model=PlanetaryResponseOptions,
        result_model=PlanetaryResponseResult,
        run_chunk=run_chunk,
        assemble=assemble,
        plan=plan,
        check=check,
    )
]
