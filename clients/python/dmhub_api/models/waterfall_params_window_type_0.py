from enum import StrEnum


class WaterfallParamsWindowType0(StrEnum):
    BLACKMAN_HARRIS = "blackman-harris"
    FLATTOP = "flattop"
    HAMMING = "hamming"
    HANNING = "hanning"
    RECTANGULAR = "rectangular"

    def __str__(self) -> str:
        return str(self.value)
