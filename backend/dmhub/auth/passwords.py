"""Password hashing with argon2id (pwdlib). A clear password lives only in the request that carries it."""

from __future__ import annotations

from functools import lru_cache

from pwdlib import PasswordHash
from pwdlib.hashers.argon2 import Argon2Hasher

from dmhub.core.config import Settings

MIN_PASSWORD_LENGTH = 12
MAX_PASSWORD_LENGTH = 1024  # argon2 accepts anything; a bound keeps a request from costing seconds


@lru_cache(maxsize=8)
def _hasher(time_cost: int, memory_kib: int, parallelism: int) -> PasswordHash:
    return PasswordHash((Argon2Hasher(time_cost=time_cost, memory_cost=memory_kib, parallelism=parallelism),))


def password_hasher(settings: Settings) -> PasswordHash:
    return _hasher(settings.argon2_time_cost, settings.argon2_memory_kib, settings.argon2_parallelism)


def hash_password(password: str, settings: Settings) -> str:
    return password_hasher(settings).hash(password)


def verify_password(password: str, password_hash: str, settings: Settings) -> tuple[bool, str | None]:
    """``(matches, new_hash)``: ``new_hash`` is set when the stored hash used other cost parameters and
    should be replaced (argon2 keeps its parameters in the hash, so old hashes keep verifying)."""
    return password_hasher(settings).verify_and_update(password, password_hash)


@lru_cache(maxsize=8)
def _dummy_hash(time_cost: int, memory_kib: int, parallelism: int) -> str:
    return _hasher(time_cost, memory_kib, parallelism).hash("dmhub-dummy-password-for-timing")


def spend_verification_time(password: str, settings: Settings) -> None:
    """Verify against a dummy hash so that an unknown account takes as long to refuse as a wrong password
    (otherwise the response time tells which emails have accounts)."""
    dummy = _dummy_hash(settings.argon2_time_cost, settings.argon2_memory_kib, settings.argon2_parallelism)
    password_hasher(settings).verify(password, dummy)
