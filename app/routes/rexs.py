"""REXS import: ``POST /designs/import`` turns a REXS file into designs (and stores them)."""

from typing import Annotated, Any, Literal

from fastapi import APIRouter, Query, Request
from pydantic import BaseModel, Field

from app.deps import StoreDep
from app.errors import ErrorDocument, error_response
from gearvib.rexs.containers import RexsFormat
from gearvib.rexs.designs_from_rexs import import_designs
from gearvib.rexs.errors import RexsError

router = APIRouter(prefix="/designs", tags=["designs"])

_CONTENT_TYPES: dict[str, RexsFormat] = {
    "application/xml": "xml",
    "text/xml": "xml",
    "application/json": "json",
    "application/zip": "zip",
}


class ImportedDesigns(BaseModel):
    """The designs of a REXS file, one per stage, and what was estimated."""

    designs: list[dict[str, Any]]
    warnings: list[str]
    design_ids: list[str] = Field(
        default_factory=list, description="Ids of the stored designs (with ?save=true)."
    )


def _container(request: Request, given: RexsFormat | None) -> RexsFormat | None:
    if given is not None:
        return given
    media = request.headers.get("content-type", "").split(";")[0].strip().lower()
    return _CONTENT_TYPES.get(media)


@router.post(
    "/import",
    response_model=ImportedDesigns,
    responses={422: {"model": ErrorDocument, "description": "Malformed or inconsistent REXS."}},
    openapi_extra={
        "requestBody": {
            "required": True,
            "content": {
                media: {"schema": {"type": "string", "format": "binary"}}
                for media in (*_CONTENT_TYPES, "application/octet-stream")
            },
        }
    },
)
async def import_rexs(
    request: Request,
    store: StoreDep,
    format: Annotated[
        Literal["xml", "json", "zip"] | None,
        Query(description="REXS container (default: from the content type, else sniffed)."),
    ] = None,
    save: Annotated[bool, Query(description="Store the designs in the design store.")] = False,
) -> Any:
    """Designs of a REXS 1.0–1.6 file (XML ``.rexs``, JSON ``.rexsj`` or zipped ``.rexsz``)."""
    body = await request.body()
    try:
        imported = import_designs(body, _container(request, format))
    except RexsError as error:
        return error_response(422, ["body", error.element], error.rule, "rexs")
    ids = [store.create_design(design).id for design in imported.designs] if save else []
    return ImportedDesigns(designs=imported.designs, warnings=imported.warnings, design_ids=ids)
