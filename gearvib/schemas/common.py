"""Base model for every gearvib schema: strict keys, finite numbers, units in field names."""

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field


class Schema(BaseModel):
    """Every input and result schema: unknown keys and NaN/infinity are rejected."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, populate_by_name=True)


class ResultSchema(BaseModel):
    """Result schemas: finite numbers are not enforced (a diverged residual may be inf)."""

    model_config = ConfigDict(extra="forbid")


PositiveFloat = Annotated[float, Field(gt=0)]
NonNegativeFloat = Annotated[float, Field(ge=0)]
