"""ISO 21771 input: ``POST /designs/iso/convert`` turns an ISO pair into the solver's design."""

from fastapi import APIRouter, Response

from app.deps import StoreDep
from gearvib.analyses.base import InputRuleError
from gearvib.analyses.iso_conversion import convert
from gearvib.jobs.input_errors import rule_errors
from gearvib.jobs.submission import InputErrors
from gearvib.schemas.iso21771 import IsoConversion, IsoInput

router = APIRouter(prefix="/designs", tags=["designs"])


class ConvertedDesign(IsoConversion):
    """The conversion, with the id of the stored gear-pair design when ``save=true``."""

    design_id: str | None = None


@router.post("/iso/convert", response_model=ConvertedDesign)
def convert_iso_design(
    body: IsoInput, store: StoreDep, response: Response, save: bool = False
) -> ConvertedDesign:
    """Convert an ISO 21771 gear pair (``kind: "gear-pair-iso"``) into a ``gear-pair`` design
    with its derived-geometry table, or derive the table of a geometry-only pair (external or
    internal). A broken geometry rule is a 422 naming the field; ``save=true`` stores the design.
    """
    try:
        conversion = convert(body, ())
    except InputRuleError as error:
        raise InputErrors(rule_errors(error)) from error
    result = ConvertedDesign(**dict(conversion))
    if save and conversion.design is not None:
        record = store.create_design(conversion.design.model_dump(mode="json"))
        response.headers["Location"] = f"/api/v1/designs/{record.id}"
        result.design_id = record.id
    return result
