"""The one paging vocabulary of every list route: ``limit`` and ``offset``, both bounded.

An unbounded ``offset`` reached the database as a 64-bit integer and failed there (SQLite: "Python int
too large to convert to SQLite INTEGER"; PostgreSQL: bigint out of range) — a 500 instead of a 422.
``MAX_OFFSET`` is far beyond any real listing and far inside every database's integer range.

Use ``PageOffset`` / ``PageLimit`` as the type of a query parameter (``Annotated[PageOffset, Query()]``)
or of a pydantic field; the bounds travel with the type into validation and the OpenAPI document.
"""

from __future__ import annotations

from typing import Annotated

from annotated_types import Ge, Le

MAX_OFFSET = 10**9
MAX_LIMIT = 500

PageOffset = Annotated[int, Ge(0), Le(MAX_OFFSET)]
"""Rows to skip, 0 … 10⁹."""

PageLimit = Annotated[int, Ge(1), Le(MAX_LIMIT)]
"""Rows to return, 1 … 500."""
