"""A lumped structure built from its mass, damping and stiffness matrices, and its exact FRF from the
wrench at the spacecraft reference point to the outputs (the demo's analytic structure, issue #21):

    H(ω) = C·(K − ω²·M + jω·D)⁻¹·B        (solved at each frequency, never an explicit inverse)

``B`` (n, 6) maps the reference wrench (Fx, Fy, Fz, Mx, My, Mz) [N, N·m] to the generalised forces of the
n degrees of freedom, ``C`` (m, n) the displacements to the outputs (a line-of-sight angle [rad] per rad
or per m). The undamped modes are the eigenvalues ω² of M⁻¹·K (K·φ = ω²·M·φ).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


@dataclass(frozen=True)
class LumpedStructure:
    mass: FloatArray  # (n, n) [kg, kg·m²], symmetric positive definite
    damping: FloatArray  # (n, n) [N·s/m, N·m·s/rad]
    stiffness: FloatArray  # (n, n) [N/m, N·m/rad]
    input_matrix: FloatArray  # B (n, 6)
    output_matrix: FloatArray  # C (m, n)

    def __post_init__(self) -> None:
        n = self.mass.shape[0]
        for name, value, shape in (
            ("mass", self.mass, (n, n)),
            ("damping", self.damping, (n, n)),
            ("stiffness", self.stiffness, (n, n)),
            ("input_matrix", self.input_matrix, (n, 6)),
        ):
            if value.shape != shape:
                raise ValueError(f"{name} must have shape {shape}, got {value.shape}")
        if self.output_matrix.ndim != 2 or self.output_matrix.shape[1] != n:
            raise ValueError(f"output_matrix must have shape (m, {n}), got {self.output_matrix.shape}")

    def natural_frequencies_hz(self) -> FloatArray:
        """The undamped natural frequencies [Hz], ascending."""
        eig = np.sort(np.real(np.linalg.eigvals(np.linalg.solve(self.mass, self.stiffness))))
        return np.asarray(np.sqrt(np.clip(eig, 0.0, None)) / (2.0 * np.pi), dtype=np.float64)

    def frf(self, f_hz: ArrayLike) -> ComplexArray:
        """H(f) (nf, m, 6): outputs per reference-wrench component."""
        f = np.asarray(f_hz, dtype=np.float64).reshape(-1)
        out = np.empty((f.size, self.output_matrix.shape[0], 6), dtype=np.complex128)
        for k, fk in enumerate(f):
            w = 2.0 * np.pi * fk
            dyn = self.stiffness - w * w * self.mass + 1j * w * self.damping
            out[k] = self.output_matrix @ np.linalg.solve(dyn, self.input_matrix.astype(np.complex128))
        return out


__all__ = ["LumpedStructure"]
