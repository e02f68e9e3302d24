"""Options and results of the motion survey of `pair-response` `method: continuation`: long
integrations at chosen mesh frequencies, labelled periodic, quasi-periodic or irregular
(issue 18 item 4; :mod:`gearvib.solver.pair.motion_survey`)."""

from typing import Literal

from pydantic import Field

from gearvib.schemas.common import ResultSchema, Schema

MAX_SURVEYS = 8
"""Cap on the surveyed mesh frequencies of one job."""
MAX_SURVEY_CYCLES = 20_000
"""Cap on the transient and on the kept mesh cycles of one survey."""
MotionLabel = Literal["periodic", "quasi-periodic", "irregular"]


class MotionSurveyOptions(Schema):
    """Where and how long to integrate for a motion survey."""

    mesh_frequencies_Hz: list[float] = Field(
        default_factory=list,
        max_length=MAX_SURVEYS,
        description="Mesh frequencies (Hz, inside the continuation range) at which the motion "
        "is integrated from the traced orbit (nudged off it where it is unstable) and "
        f"labelled (≤ {MAX_SURVEYS}).",
    )
    transient_cycles: int = Field(
        default=2000,
        ge=0,
        le=MAX_SURVEY_CYCLES,
        description="Mesh cycles integrated and dropped first: leaving an unstable orbit takes "
        "about ln(amplitude / nudge) / ln |μ| cycles (≈ 700 at |μ| = 1.008), settling on the "
        f"attractor as long again (≤ {MAX_SURVEY_CYCLES}).",
    )
    cycles: int = Field(
        default=1000,
        ge=64,
        le=MAX_SURVEY_CYCLES,
        description="Mesh cycles kept for the label: a zero Lyapunov exponent is estimated to "
        f"about ±(a few)/cycles (64 ≤ cycles ≤ {MAX_SURVEY_CYCLES}).",
    )


class SpectralLineResult(ResultSchema):
    """One line of the DTE spectrum."""

    order: float = Field(description="Frequency as a multiple of the mesh frequency.")
    amplitude_um: float = Field(description="DTE amplitude, µm.")


class PairMotion(ResultSchema):
    """The characterised motion at one mesh frequency, with its evidence."""

    mesh_frequency_Hz: float
    label: MotionLabel = Field(
        description="periodic: repeats after period_cycles mesh cycles; quasi-periodic: no "
        "repeat, largest Lyapunov exponent zero within 0.01 per cycle (a torus); irregular: "
        "no repeat, largest exponent above 0.01 per cycle (sensitive dependence)."
    )
    period_cycles: int | None = Field(description="Mesh cycles of one repeat (periodic only).")
    repeat_residual: float = Field(
        description="max |DTE(t + νT) − DTE(t)| / peak-to-peak DTE at the best ν ≤ 16 "
        "(periodic when ≤ 0.005)."
    )
    lyapunov_exponents_per_cycle: list[float] = Field(
        description="The four largest Lyapunov exponents per mesh cycle."
    )
    orbit_stable: bool = Field(description="The period-1 orbit the survey started from is stable.")
    orbit_max_multiplier_abs: float = Field(
        description="Largest Floquet multiplier modulus of that orbit."
    )
    contact_loss_fraction: float = Field(
        description="Fraction of the kept cycles in total contact loss."
    )
    lines: list[SpectralLineResult] = Field(description="Strongest DTE lines, strongest first.")
    section_dte_um: list[float] = Field(
        description="Poincaré section: DTE at mesh phase 0 of each kept cycle, µm."
    )
    section_dte_quarter_um: list[float] = Field(
        description="Poincaré section: DTE a quarter mesh cycle later, µm."
    )
