from enum import StrEnum


class ApprovalPreflightVerdictType0(StrEnum):
    FAIL = "fail"
    NOT_ASSESSABLE = "not_assessable"
    PASS = "pass"

    def __str__(self) -> str:
        return str(self.value)
