from enum import StrEnum


class OrganisationKind(StrEnum):
    INTEGRATOR = "integrator"
    SUPPLIER = "supplier"

    def __str__(self) -> str:
        return str(self.value)
