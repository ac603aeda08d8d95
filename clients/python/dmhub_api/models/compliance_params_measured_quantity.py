from enum import StrEnum


class ComplianceParamsMeasuredQuantity(StrEnum):
    AMPLITUDE = "amplitude"
    AUTO = "auto"
    LINE_RMS = "line_rms"
    NARROWBAND_RMS = "narrowband_rms"
    PSD = "psd"

    def __str__(self) -> str:
        return str(self.value)
