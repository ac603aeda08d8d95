from enum import StrEnum


class VerdictReadVerdict(StrEnum):
    FAIL = "fail"
    NOT_ASSESSABLE = "not_assessable"
    PASS = "pass"

    def __str__(self) -> str:
        return str(self.value)
