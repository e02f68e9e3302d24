"""Coded REXS arrays: base64 of little-endian float32, float64 or int32 values (REXS ≥ 1.2)."""

import base64
from typing import Any

import numpy as np

from gearvib.rexs.errors import RexsError

CODES = {"float32": "<f4", "float64": "<f8", "int32": "<i4"}


def decode_array(code: object, text: str, element: str) -> list[Any]:
    """The values of a coded array; RexsError naming ``element`` when it cannot be decoded."""
    if code not in CODES:
        raise RexsError(element, f"array code {code!r} is not one of {', '.join(CODES)}")
    try:
        raw = base64.b64decode(text, validate=True)
        return list(np.frombuffer(raw, dtype=CODES[str(code)]).tolist())
    except ValueError as error:
        raise RexsError(element, f"coded array is not valid base64 {code}: {error}") from None
