"""Typed ``Annotated`` dependencies shared by every router."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Annotated

from fastapi import Depends, Request
from sqlalchemy.orm import Session

from dmhub.core.config import Settings
from dmhub.core.db import Database
from dmhub.core.storage import BlobStore


def get_settings_dep(request: Request) -> Settings:
    settings: Settings = request.app.state.settings
    return settings


def get_database(request: Request) -> Database:
    db: Database = request.app.state.db
    return db


def get_blob_store(request: Request) -> BlobStore:
    store: BlobStore = request.app.state.blobs
    return store


def get_session(request: Request) -> Iterator[Session]:
    """One transaction per request, committed after the handler returns and *before* the response is
    sent (``scope="function"``), rolled back on any error: nothing is half-saved."""
    db: Database = request.app.state.db
    with db.session() as session:
        yield session


SettingsDep = Annotated[Settings, Depends(get_settings_dep)]
DatabaseDep = Annotated[Database, Depends(get_database)]
BlobStoreDep = Annotated[BlobStore, Depends(get_blob_store)]
SessionDep = Annotated[Session, Depends(get_session, scope="function")]
