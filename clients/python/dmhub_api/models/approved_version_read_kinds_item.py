from enum import StrEnum


class ApprovedVersionReadKindsItem(StrEnum):
    CONTINUOUS_SPECTRUM = "continuous_spectrum"
    CRYOCOOLER_OPPOSED_PAIR = "cryocooler_opposed_pair"
    FOURIER_SERIES = "fourier_series"
    HARMONIC_MODEL = "harmonic_model"
    IDEAL_WAVEFORM = "ideal_waveform"
    ISOLATED_GYRO_LINES = "isolated_gyro_lines"
    LINE_SPECTRUM = "line_spectrum"
    MEASURED_WAVEFORM = "measured_waveform"
    SINE_SERIES = "sine_series"
    SPEED_SPECTRUM = "speed_spectrum"
    STATISTICS = "statistics"
    STEPPER_DRIVE = "stepper_drive"
    WHEEL_ANALYTICAL_MODEL = "wheel_analytical_model"

    def __str__(self) -> str:
        return str(self.value)
