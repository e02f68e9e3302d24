"""The motion survey of `pair-response` `method: continuation` (issue 18 item 4): at each
requested mesh frequency, a long integration from the primary branch's orbit there, labelled
periodic, quasi-periodic or irregular with its evidence
(:mod:`gearvib.solver.pair.motion_survey`)."""

from gearvib.analyses.base import JSONDict, Progress
from gearvib.schemas.pair_motion import MotionSurveyOptions, PairMotion, SpectralLineResult
from gearvib.solver.pair.motion_survey import start_from_branch, survey_motion
from gearvib.solver.pair.orbit_system import OrbitSystem
from gearvib.solver.periodic.branch import Branch

EXPONENTS_SHOWN = 4


def motion_payloads(
    orbit: OrbitSystem, primary: Branch, options: MotionSurveyOptions, progress: Progress
) -> list[JSONDict]:
    """One :class:`PairMotion` per requested mesh frequency, in the order given."""
    motions = []
    for k, frequency in enumerate(options.mesh_frequencies_Hz):
        progress(k / len(options.mesh_frequencies_Hz), f"motion survey at {frequency:g} Hz")
        motions.append(_motion(orbit, primary, frequency, options))
    return motions


def _motion(
    orbit: OrbitSystem, primary: Branch, frequency_Hz: float, options: MotionSurveyOptions
) -> JSONDict:
    start = start_from_branch(orbit, primary, frequency_Hz)
    survey = survey_motion(orbit, start.y, frequency_Hz, options.transient_cycles, options.cycles)
    character = survey.character
    return PairMotion(
        mesh_frequency_Hz=frequency_Hz,
        label=character.label,  # type: ignore[arg-type]
        period_cycles=character.period_cycles,
        repeat_residual=character.repeat_residual,
        lyapunov_exponents_per_cycle=character.lyapunov_exponents[:EXPONENTS_SHOWN].tolist(),
        orbit_stable=start.orbit_stable,
        orbit_max_multiplier_abs=start.orbit_max_multiplier_abs,
        contact_loss_fraction=survey.contact_loss_fraction,
        lines=[
            SpectralLineResult(order=line.order, amplitude_um=line.amplitude)
            for line in character.lines
        ],
        section_dte_um=survey.section_dte_um.tolist(),
        section_dte_quarter_um=survey.section_dte_quarter_um.tolist(),
    ).model_dump(mode="json")
