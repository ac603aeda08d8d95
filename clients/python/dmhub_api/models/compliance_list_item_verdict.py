from enum import StrEnum


class ComplianceListItemVerdict(StrEnum):
    FAIL = "fail"
    NOT_ASSESSABLE = "not_assessable"
    PASS = "pass"

    def __str__(self) -> str:
        return str(self.value)
