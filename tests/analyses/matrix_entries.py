"""Permission-matrix entries for the analysis results and the design calculator (see tests/auth/matrix.py).

The world holds a spectrum analysis of supplier A's matrix recording, computed by the real ``spectrum``
job kind (its ``run`` and ``commit``, in the world's transaction) so that every results route — get, data,
plot, figure — has a real result blob to answer with.
"""

from __future__ import annotations

import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from sqlalchemy.orm import Session

from dmhub.analyses.kinds import run_spectrum
from dmhub.core.storage import BlobStore
from dmhub.jobs.registry import InputRef
from dmhub.measurements.models import Recording
from tests.auth.matrix import PROJECT_MEMBERS, PathTarget, Persona, World
from tests.equipment.matrix_entries import _equipment_of_supplier_a
from tests.measurements.matrix_entries import _measurements_of_supplier_a


class _SameSession:
    """A Database stand-in whose sessions are the world's open one (its rows are not committed yet)."""

    def __init__(self, session: Session) -> None:
        self._session = session

    @contextmanager
    def session(self) -> Iterator[Session]:
        yield self._session


class _Context:
    def __init__(
        self, session: Session, settings: Any, params: dict[str, Any], inputs: tuple[InputRef, ...]
    ) -> None:
        self.job_id = uuid.uuid4()
        self.settings = settings
        self.blobs = BlobStore(settings.blob_path)
        self.database = _SameSession(session)
        self.params = params
        self.inputs = inputs

    def progress(self, fraction: float, message: str) -> None:
        return None

    def check_cancelled(self) -> None:
        return None


def _analysis_of_supplier_a(session: Session, world: World) -> None:
    recording = session.get(Recording, world.extra["recording_id"])
    assert recording is not None
    params = {"recording_id": str(recording.id), "channels": ["Fx1", "Fz1"], "segment_samples": 100}
    from dmhub.analyses.schemas import SpectrumParams

    params = SpectrumParams.model_validate(params).model_dump(mode="json")
    ctx = _Context(
        session,
        world.extra["settings"],
        params,
        (InputRef("recording", recording.id, recording.content_sha256),),
    )
    outcome = run_spectrum(ctx)  # type: ignore[arg-type]
    assert outcome.commit is not None
    world.extra["analysis_id"] = uuid.UUID(outcome.commit(session)["analysis_id"])


# The equipment and measurement set-ups are listed first so that they run before this one (the matrix
# de-duplicates them when their own modules are loaded).
WORLD_SETUP = [_equipment_of_supplier_a, _measurements_of_supplier_a, _analysis_of_supplier_a]

PATH_TARGETS = {
    # supplier A's analysis: the other supplier may not see another organisation's results.
    "analysis_id": PathTarget(lambda w, p: str(w.extra["analysis_id"]), PROJECT_MEMBERS - {"supplier_b"}),
}


def _design(w: World, p: Persona) -> dict[str, Any]:
    return {"json": {"f_high_hz": 500, "accuracy": 0.2, "effective_bandwidth_hz": 2.0}}


def _defaults(w: World, p: Persona) -> dict[str, Any]:
    return {"params": {"equipment_kind": "reaction_wheel", "method": "dynamometer_6axis"}}


SAMPLES = {"analyses_design": _design, "analyses_defaults": _defaults}
