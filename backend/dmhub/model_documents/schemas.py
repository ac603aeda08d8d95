"""Requests and responses of the description-document API (§9.1 B; issue 9).

A document is a title, four Markdown sections and the field definitions of the electronic data
(``{name, definition, unit}``, one per field of the ``dmhub.disturbance-model/1`` document of the version,
see :func:`dmhub.model_documents.service.electronic_fields`). Saving never requires completeness — a draft
may be saved half-written; :mod:`dmhub.model_documents.completeness` says what is still missing, and the
submit transition refuses until nothing is.
"""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

from dmhub.core.paging import Page

SectionName = Literal["overview", "requirements", "representation", "usage"]
AttachmentKind = Literal["certificate", "report", "drawing", "other"]
DocumentSource = Literal["stored", "previous_version", "template"]

MAX_SECTION_CHARS = 200_000
MAX_FIELDS = 4000

SectionText = Annotated[str, Field(default="", max_length=MAX_SECTION_CHARS)]


class _Body(BaseModel):
    model_config = ConfigDict(extra="forbid")


class DocumentSections(_Body):
    """The four sections of §9.1 B, Markdown each. HTML comments (``<!-- … -->``) are guidance for the
    author: never shown and not counted as content."""

    overview: SectionText = Field(description="① device overview")
    requirements: SectionText = Field(description="② the requirement items the model answers")
    representation: SectionText = Field(
        description="③ the representation of each item (dynamics models: the mathematical model and the "
        "meaning of each parameter)"
    )
    usage: SectionText = Field(
        description="④ how to use the model: conditions of use, the fields of the electronic data and how "
        "to read them"
    )


class FieldDefinition(_Body):
    """What one field of the electronic data means and its unit (``—`` for text and dimensionless values)."""

    name: str = Field(min_length=1, max_length=300, description="e.g. conditions.speed_max_rpm")
    definition: str = Field(default="", max_length=4000)
    unit: str = Field(default="", max_length=200)


class DocumentWrite(_Body):
    title: str = Field(default="", max_length=300)
    sections: DocumentSections
    fields: list[FieldDefinition] = Field(default_factory=list, max_length=MAX_FIELDS)

    @field_validator("fields")
    @classmethod
    def _unique_names(cls, fields: list[FieldDefinition]) -> list[FieldDefinition]:
        seen: set[str] = set()
        for f in fields:
            if f.name in seen:
                raise ValueError(f"field {f.name!r} is defined twice: define each field once")
            seen.add(f.name)
        return fields


class MissingItem(BaseModel):
    loc: list[str | int]
    msg: str


class DocumentRead(BaseModel):
    version_id: uuid.UUID
    title: str
    sections: DocumentSections
    fields: list[FieldDefinition]
    complete: bool = Field(description="nothing is missing: the version may be submitted")
    missing: list[MissingItem] = Field(description="what is missing, as the submit refusal lists it")
    editable: bool = Field(description="the caller may change it now (a draft, and model:write)")
    stored: bool = Field(description="false: nothing saved yet, this is the proposal below")
    source: DocumentSource = Field(
        description="stored; or, before the first save, a copy of the previous version's document or the "
        "template"
    )
    based_on_version: int | None = Field(
        default=None, description="number of the version whose document was copied (source previous_version)"
    )
    updated_at: datetime | None = None


class RenderedDocument(BaseModel):
    html: str = Field(
        description='the document as an HTML fragment; a figure is <div class="dmhub-figure" '
        'data-figure="fig-1"></div>'
    )
    figures: dict[str, dict[str, Any]] = Field(description="plotly figure dicts by id (fig-1, fig-2 …)")


class AttachmentRead(BaseModel):
    model_config = ConfigDict(from_attributes=True)

    id: uuid.UUID
    version_id: uuid.UUID
    filename: str
    media_type: str = Field(description="from the content: application/pdf, image/png, image/jpeg, text/…")
    kind: str = Field(description="certificate, report, drawing or other")
    description: str
    size_bytes: int
    sha256: str
    uploaded_by_id: uuid.UUID | None
    created_at: datetime


class AttachmentPage(Page[AttachmentRead]):
    """A page of attachments."""
