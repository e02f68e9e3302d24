"""Base model for every gearvib schema: strict keys, finite numbers, units in field names.

The caps on input sizes live here, one constant per kind; every list field of an input schema
has one of them as its ``max_length`` (published as ``maxItems`` in the OpenAPI document).
"""

from pydantic import BaseModel, ConfigDict

MAX_SAMPLES = 65_536
"""Samples of one measured or sampled signal: waveforms, transmission errors, calibration data."""
MAX_TABLE_AXIS = 512
"""Grid points along one axis of an uploaded table (force table: deflections, phases)."""
MAX_SWEEP_POINTS = 400
"""Values of one parameter sweep (each value is a separate solution, usually a chunk)."""
MAX_LIST_ITEMS = 64
"""Entries of a structured list: modifications of a
gear, planets, planet overrides, requirements."""
MAX_NAME_LENGTH = 200
"""Characters of a name or a dotted parameter path."""
MAX_STIFFNESS = 1e15
"""Largest stiffness, N/m or N·m/rad: 10⁴ × the stiffest support in the examples (9·10¹⁰);
beyond it a value is a unit slip or a stand-in for "rigid" that ruins the eigenproblem's scaling."""


class Schema(BaseModel):
    """Every input schema: unknown keys and NaN/infinity are rejected."""

    model_config = ConfigDict(
        extra="forbid", allow_inf_nan=False, populate_by_name=True, strict=True
    )


class ResultSchema(BaseModel):
    """Result schemas: finite numbers are not enforced (a diverged residual may be inf)."""

    model_config = ConfigDict(extra="forbid")
