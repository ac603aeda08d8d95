"""Request and response bodies of the auth, me, tokens and users routes.

Passwords are ``SecretStr`` so that a model printed or logged by mistake shows ``**********``.
"""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import Annotated

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, SecretStr

from dmhub.auth import service
from dmhub.auth.passwords import MAX_PASSWORD_LENGTH, MIN_PASSWORD_LENGTH
from dmhub.auth.roles import Role
from dmhub.core.paging import Page
from dmhub.core.principal import TokenScope


def _check_email(value: str) -> str:
    return service.check_email(value)


def _check_new_password(value: SecretStr) -> SecretStr:
    if len(value.get_secret_value()) < MIN_PASSWORD_LENGTH:
        raise ValueError(f"a password needs at least {MIN_PASSWORD_LENGTH} characters")
    return value


Email = Annotated[str, Field(max_length=254, examples=["ada@example.org"]), AfterValidator(_check_email)]
NewPassword = Annotated[
    SecretStr,
    Field(max_length=MAX_PASSWORD_LENGTH, description=f"at least {MIN_PASSWORD_LENGTH} characters"),
    AfterValidator(_check_new_password),
]
AnyPassword = Annotated[SecretStr, Field(max_length=MAX_PASSWORD_LENGTH)]
DisplayName = Annotated[str, Field(min_length=1, max_length=200)]


class ORMModel(BaseModel):
    model_config = ConfigDict(from_attributes=True)


class SignInRequest(BaseModel):
    email: Annotated[str, Field(max_length=254)]
    password: AnyPassword


class UserRead(ORMModel):
    id: uuid.UUID
    email: str
    display_name: str
    is_site_admin: bool
    is_active: bool
    created_at: datetime


class SessionRead(BaseModel):
    """The current browser session. Send ``csrf_token`` as ``X-CSRF-Token`` on state-changing requests."""

    user: UserRead
    csrf_token: str
    created_at: datetime
    expires_at: datetime = Field(description="absolute end of the session")
    idle_expires_at: datetime = Field(description="end of the session unless it is used before then")


class PasswordChange(BaseModel):
    current_password: AnyPassword
    new_password: NewPassword


class MyMembership(BaseModel):
    project_id: uuid.UUID
    project_name: str
    role: Role
    organisation_id: uuid.UUID | None
    organisation_name: str | None


class MeRead(UserRead):
    memberships: list[MyMembership]


class MeUpdate(BaseModel):
    display_name: DisplayName


class TokenCreate(BaseModel):
    name: Annotated[str, Field(min_length=1, max_length=100, examples=["nightly compliance pipeline"])]
    scope: TokenScope = TokenScope.READ
    expires_days: Annotated[int, Field(ge=1, le=366)] = 90


class TokenRead(ORMModel):
    id: uuid.UUID
    name: str
    scope: TokenScope
    prefix: str = Field(description="the first characters of the secret, to recognise the token")
    created_at: datetime
    expires_at: datetime
    last_used_at: datetime | None
    revoked_at: datetime | None
    status: str = Field(description="active, expired or revoked")


class TokenCreated(TokenRead):
    secret: str = Field(description="the token itself; shown only in this response, never again")


class UserCreate(BaseModel):
    email: Email
    display_name: DisplayName
    password: NewPassword | None = Field(
        default=None, description="none: the account cannot sign in with a password (e.g. a pipeline's)"
    )
    is_site_admin: bool = False


class UserUpdate(BaseModel):
    display_name: DisplayName | None = None
    is_site_admin: bool | None = None
    is_active: bool | None = Field(default=None, description="false ends the account's sessions and tokens")
    password: NewPassword | None = Field(
        default=None, description="a new password; ends the account's sessions"
    )


class UserPage(Page[UserRead]):
    """A page of user accounts."""


class TokenPage(Page[TokenRead]):
    """A page of personal API tokens."""
