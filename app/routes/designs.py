"""Designs: create, list, get, replace, delete (validated before they are stored)."""

from datetime import datetime
from typing import Any

from fastapi import APIRouter, Response
from pydantic import BaseModel

from app.deps import StoreDep
from app.errors import not_found
from gearvib.jobs.store import DesignRecord
from gearvib.schemas.designs import Design

router = APIRouter(prefix="/designs", tags=["designs"])


class StoredDesign(BaseModel):
    """A design as stored."""

    id: str
    name: str
    kind: str
    design: dict[str, Any]
    created_at: datetime
    updated_at: datetime

    @classmethod
    def of(cls, record: DesignRecord) -> "StoredDesign":
        """The served form of a stored design."""
        return cls(
            id=record.id,
            name=record.name,
            kind=record.kind,
            design=record.body,
            created_at=record.created_at,
            updated_at=record.updated_at,
        )


@router.post("", status_code=201, response_model=StoredDesign)
def create_design(design: Design, store: StoreDep, response: Response) -> StoredDesign:
    """Validate and store a design; its id is in the body and the Location header."""
    record = store.create_design(design.model_dump(mode="json"))
    response.headers["Location"] = f"/api/v1/designs/{record.id}"
    return StoredDesign.of(record)


@router.get("", response_model=list[StoredDesign])
def list_designs(store: StoreDep) -> list[StoredDesign]:
    """Every stored design, newest first."""
    return [StoredDesign.of(record) for record in store.list_designs()]


@router.get("/{design_id}", response_model=StoredDesign)
def get_design(design_id: str, store: StoreDep) -> StoredDesign:
    """One stored design."""
    record = store.get_design(design_id)
    if record is None:
        raise not_found("design", design_id)
    return StoredDesign.of(record)


@router.put("/{design_id}", response_model=StoredDesign)
def replace_design(design_id: str, design: Design, store: StoreDep) -> StoredDesign:
    """Replace a stored design with a validated one."""
    record = store.replace_design(design_id, design.model_dump(mode="json"))
    if record is None:
        raise not_found("design", design_id)
    return StoredDesign.of(record)


@router.delete("/{design_id}", status_code=204)
def delete_design(design_id: str, store: StoreDep) -> Response:
    """Delete a stored design (jobs that used it keep their own copy)."""
    if not store.delete_design(design_id):
        raise not_found("design", design_id)
    return Response(status_code=204)
