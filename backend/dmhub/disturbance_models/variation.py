"""The variation calculator (§6.3.5, table 6.3.5-1) behind ``POST …/variation``: several units or runs of
one axis combined per bin or per line by :mod:`dmhub.science.variation`, nothing stored."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from dmhub.disturbance_models import schemas
from dmhub.disturbance_models.service import problem_at
from dmhub.science.representations import EvaluatedLines, EvaluatedSpectrum, SpectralQuantity
from dmhub.science.variation import combine_lines, combine_spectra


def _list(values: Any) -> list[float | None]:
    return [float(v) if math.isfinite(float(v)) else None for v in np.asarray(values, dtype=np.float64)]


def calculate(body: schemas.VariationRequest) -> schemas.VariationRead:
    lines = body.basis == "lines"
    if lines != body.quantity.startswith("line_"):
        raise problem_at(
            ["body", "quantity"],
            f"quantity={body.quantity!r} does not fit basis={body.basis!r}: lines are line_0p / line_rms, bins "
            "psd / narrowband_rms / amplitude_0p",
        )
    try:
        quantity = SpectralQuantity(body.quantity, body.unit, delta_f_hz=body.delta_f_hz)
    except ValueError as exc:
        raise problem_at(["body", "delta_f_hz"], str(exc)) from None
    kwargs: dict[str, Any] = {
        "method": body.variation.method,
        "k_sigma": body.variation.k_sigma,
        "factor": body.variation.factor,
        "percent": body.variation.percent,
        "nominal": body.variation.nominal,
    }
    items: list[EvaluatedLines | EvaluatedSpectrum] = []
    for i, item in enumerate(body.inputs):
        if len(item.freq_hz) != len(item.values):
            raise problem_at(
                ["body", "inputs", i, "values"],
                f"{len(item.values)} values for {len(item.freq_hz)} frequencies",
            )
        try:
            if lines:
                items.append(
                    EvaluatedLines(
                        axis=body.axis,
                        quantity=quantity,
                        freq_hz=np.array(item.freq_hz),
                        amplitude=np.array(item.values),
                    )
                )
            else:
                items.append(
                    EvaluatedSpectrum(
                        axis=body.axis,
                        quantity=quantity,
                        freq_hz=np.array(item.freq_hz),
                        value=np.array(item.values),
                    )
                )
        except ValueError as exc:
            raise problem_at(["body", "inputs", i], str(exc)) from None
    try:
        if lines:
            lv = combine_lines(
                [x for x in items if isinstance(x, EvaluatedLines)],
                tolerance_hz=body.tolerance_hz,
                tolerance_rel=body.tolerance_rel,
                missing=body.missing,
                **kwargs,
            )
        else:
            sv = combine_spectra([x for x in items if isinstance(x, EvaluatedSpectrum)], **kwargs)
    except ValueError as exc:
        raise problem_at(
            ["body", "variation"] if "method" in str(exc) or "k_sigma" in str(exc) else ["body", "inputs"],
            str(exc),
        ) from None
    if lines:
        return schemas.VariationRead(
            basis="lines",
            family=lv.family,
            record=lv.record.to_dict(),
            quantity=lv.quantity.to_dict(),
            freq_hz=[float(f) for f in lv.freq_hz],
            value=_list(lv.value),
            n_present=[int(n) for n in lv.n_present],
            unmatched=[{"freq_hz": u.freq_hz, "present_in": list(u.present_in)} for u in lv.unmatched],
        )
    return schemas.VariationRead(
        basis="bins",
        family=sv.family,
        record=sv.record.to_dict(),
        quantity=sv.quantity.to_dict(),
        freq_hz=[float(f) for f in sv.freq_hz],
        value=_list(sv.value),
        mean=_list(sv.mean),
        sigma=_list(sv.sigma),
    )
