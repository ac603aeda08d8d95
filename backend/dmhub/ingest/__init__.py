"""Ingest: uploaded files → validated recordings in SI units → the canonical HDF5 blob.

One reader per format (:mod:`.csv_reader`, :mod:`.hdf5`, :mod:`.uff`, :mod:`.mat`, :mod:`.tdms`,
:mod:`.npz`), each with ``probe(path, ...) -> RawLayout`` and ``open(path, *, mapping=None, ...) ->
RecordingData``; :func:`open_recording` detects the format and dispatches. The web layer's upload flow::

    name = safe_filename(upload.filename)             # unsafe_filename
    check_size(received_bytes, max_bytes=limit, file=name)  # too_large, while receiving
    try:
        rec = open_recording(tmp_path, filename=name, mapping=mapping, fs_hz=form_fs)  # header checks
        write_canonical(rec, blob_tmp)                 # streams + validates every block
    except NeedsMappingError as exc:                  # show exc.raw_channels in a mapping form
        ...
    except IngestError as exc:                        # 4xx problem: exc.code, exc.detail, exc.channel
        ...                                           # nothing stored: delete blob_tmp

No FastAPI/SQLAlchemy here.
"""

from .base import (
    AXES,
    DEFAULT_BLOCK_SAMPLES,
    ERROR_CODES,
    FS_RTOL,
    JITTER_RTOL,
    ChannelInfo,
    ChannelMapping,
    IngestError,
    NeedsMappingError,
    RawChannel,
    RawLayout,
    Recording,
    RecordingData,
)
from .canonical import (
    CanonicalSummary,
    MinMaxEnvelope,
    Preview,
    RecordingWindow,
    decimate_minmax,
    preview_canonical,
    read_canonical,
    read_window,
    write_canonical,
)
from .detect import EXTENSIONS, detect_format, open_recording, probe_recording
from .resolve import resolve_layout
from .safety import IngestLimits, check_size, safe_filename
from .units import CHANNEL_QUANTITIES, UnitInfo, lookup_unit

__all__ = [
    "AXES",
    "CHANNEL_QUANTITIES",
    "DEFAULT_BLOCK_SAMPLES",
    "ERROR_CODES",
    "EXTENSIONS",
    "FS_RTOL",
    "JITTER_RTOL",
    "CanonicalSummary",
    "ChannelInfo",
    "ChannelMapping",
    "IngestError",
    "IngestLimits",
    "MinMaxEnvelope",
    "NeedsMappingError",
    "Preview",
    "RawChannel",
    "RawLayout",
    "Recording",
    "RecordingData",
    "RecordingWindow",
    "UnitInfo",
    "check_size",
    "decimate_minmax",
    "detect_format",
    "lookup_unit",
    "open_recording",
    "preview_canonical",
    "probe_recording",
    "read_canonical",
    "read_window",
    "resolve_layout",
    "safe_filename",
    "write_canonical",
]
