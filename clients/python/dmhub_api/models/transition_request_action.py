from enum import StrEnum


class TransitionRequestAction(StrEnum):
    APPROVE = "approve"
    REQUEST_CHANGES = "request_changes"
    START_REVIEW = "start_review"
    SUBMIT = "submit"
    WITHDRAW = "withdraw"

    def __str__(self) -> str:
        return str(self.value)
