"""Base model for every gearvib schema: strict keys, finite numbers, units in field names."""

from pydantic import BaseModel, ConfigDict


class Schema(BaseModel):
    """Every input schema: unknown keys and NaN/infinity are rejected."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, populate_by_name=True)


class ResultSchema(BaseModel):
    """Result schemas: finite numbers are not enforced (a diverged residual may be inf)."""

    model_config = ConfigDict(extra="forbid")

