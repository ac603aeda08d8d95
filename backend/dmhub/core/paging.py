"""The one paging vocabulary of every list route: ``limit`` and ``offset``, both bounded, and one answer
shape, :class:`Page` (``items``, ``total``, ``limit``, ``offset``, ``next``).

An unbounded ``offset`` reached the database as a 64-bit integer and failed there (SQLite: "Python int
too large to convert to SQLite INTEGER"; PostgreSQL: bigint out of range) — a 500 instead of a 422.
``MAX_OFFSET`` is far beyond any real listing and far inside every database's integer range.

Use ``PageOffset`` / ``PageLimit`` as the type of a query parameter (``Annotated[PageOffset, Query()]``)
or of a pydantic field; the bounds travel with the type into validation and the OpenAPI document.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Annotated, Any, Generic, Self, TypeVar

from annotated_types import Ge, Le
from fastapi import Depends, Query
from pydantic import BaseModel, ConfigDict, Field
from sqlalchemy import Select, func, select
from sqlalchemy.orm import Session

T = TypeVar("T")

MAX_OFFSET = 10**9
MAX_LIMIT = 500

PageOffset = Annotated[int, Ge(0), Le(MAX_OFFSET)]
"""Rows to skip, 0 … 10⁹."""

PageLimit = Annotated[int, Ge(1), Le(MAX_LIMIT)]
"""Rows to return, 1 … 500."""

DEFAULT_LIMIT = 100


class PageQuery(BaseModel):
    """``limit`` and ``offset`` of a list route: ``page: PageDep`` (or fields of a filter model)."""

    model_config = ConfigDict(extra="forbid")

    limit: PageLimit = Field(default=DEFAULT_LIMIT, description="rows to return, 1 … 500")
    offset: PageOffset = Field(default=0, description="rows to skip (the `next` of the previous page)")


def _page_query(
    limit: Annotated[PageLimit, Query(description="rows to return, 1 … 500")] = DEFAULT_LIMIT,
    offset: Annotated[PageOffset, Query(description="rows to skip (the `next` of the previous page)")] = 0,
) -> PageQuery:
    return PageQuery(limit=limit, offset=offset)


PageDep = Annotated[PageQuery, Depends(_page_query)]
"""The paging query parameters of a list route without a filter model."""


class Page(BaseModel, Generic[T]):
    """One page of a list: every list route answers this shape (``class EquipmentPage(Page[EquipmentRead])``).

    Follow ``next`` (the ``offset`` of the following page) until it is ``null``."""

    items: list[T]
    total: int = Field(ge=0, description="matching rows in all pages")
    limit: int = Field(description="the page size asked for")
    offset: int = Field(description="rows skipped before this page")
    next: int | None = Field(description="the `offset` of the next page; null on the last page")

    @classmethod
    def of(cls, items: Sequence[Any], *, total: int, limit: int, offset: int) -> Self:
        """The page of ``items`` (already cut to ``limit``; validated against the item model)."""
        following = offset + len(items)
        return cls(
            items=list(items),
            total=total,
            limit=limit,
            offset=offset,
            next=following if following < total and items else None,
        )

    @classmethod
    def from_list(cls, rows: Sequence[Any], page: PageQuery) -> Self:
        """A page cut from a list held in memory (small, bounded lists: a model's versions, its comments)."""
        return cls.of(
            rows[page.offset : page.offset + page.limit],
            total=len(rows),
            limit=page.limit,
            offset=page.offset,
        )


def paginate(session: Session, statement: Select[Any], page: PageQuery) -> tuple[list[Any], int]:
    """The rows of ``statement`` (ordered, for a stable page) in the page, and the count of all of them."""
    total = session.scalar(select(func.count()).select_from(statement.order_by(None).subquery())) or 0
    rows = session.scalars(statement.limit(page.limit).offset(page.offset)).all()
    return list(rows), total
