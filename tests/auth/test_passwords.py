"""argon2id hashing: real cost by default, low cost only in tests, rehash when the cost changes."""

from __future__ import annotations

import inspect
from pathlib import Path

from pwdlib.hashers.argon2 import Argon2Hasher

from dmhub.auth.passwords import hash_password, spend_verification_time, verify_password
from dmhub.core.config import Settings


def test_real_cost_is_the_default() -> None:
    fields = Settings.model_fields
    reference = inspect.signature(Argon2Hasher).parameters  # pwdlib's recommended parameters
    assert fields["argon2_time_cost"].default == reference["time_cost"].default == 3
    assert fields["argon2_memory_kib"].default == reference["memory_cost"].default == 65536
    assert fields["argon2_parallelism"].default == reference["parallelism"].default == 4


def test_tests_run_with_a_low_cost(settings: Settings) -> None:
    assert (settings.argon2_time_cost, settings.argon2_memory_kib, settings.argon2_parallelism) == (1, 8, 1)


def test_hash_and_verify(settings: Settings) -> None:
    h = hash_password("correct horse battery", settings)
    assert h.startswith("$argon2id$v=19$m=8,t=1,p=1$")
    assert "correct horse battery" not in h
    assert verify_password("correct horse battery", h, settings) == (True, None)
    assert verify_password("correct horse batterY", h, settings)[0] is False
    assert hash_password("correct horse battery", settings) != h  # salted


def test_a_hash_made_with_another_cost_still_verifies_and_is_upgraded(
    settings: Settings, tmp_path: Path
) -> None:
    stronger = settings.model_copy(update={"argon2_time_cost": 2, "argon2_memory_kib": 64})
    old = hash_password("an old password", settings)
    ok, new_hash = verify_password("an old password", old, stronger)
    assert ok and new_hash is not None and "m=64,t=2,p=1" in new_hash


def test_dummy_verification_runs_for_unknown_accounts(settings: Settings) -> None:
    spend_verification_time("whatever", settings)  # no exception, nothing returned
