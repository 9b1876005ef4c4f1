# Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
"""FORM OB3D IFF 3-D Object Format (revision 1): the generated Python codec.

``decode(data)`` reads an OB3D file into a ``Document``; ``encode(doc)``
writes it back byte for byte; ``to_json`` / ``from_json`` convert to and
from the canonical OB3D-JSON text (docs/ob3d-json.md).
"""

from ._runtime import (
    CharString,
    FloatValue,
    IeeeDouble,
    IeeeExtended,
    IeeeSingle,
    Ob3dError,
    UInt8,
    UInt16,
    UInt32,
)
from ._validate import Finding
from .codec import (
    ACCELERATED,
    Settings,
    StreamChunk,
    StreamRecord,
    Writer,
    chunk_size,
    copy,
    decode,
    encode,
    record_size,
    settings_of,
    stream,
)
from .errors import (
    BadFormError,
    BadModelError,
    BadPrefError,
    BadSizeError,
    CountMismatchError,
    IoError,
    LeftoverBytesError,
    TooLargeError,
    TruncatedError,
    UnknownTagError,
)
from .jsonform import chunk_to_json, from_json, record_to_json, stream_to_json, to_json
from .model import Chunk, Document, RawChunk, Tag
from .schema import ERRATA_LEVEL, SCHEMA_NAME, SCHEMA_VERSION, SPEC_REVISION, TagId
from .validation import validate

__version__ = "1.41.0"

__all__ = [
    "ACCELERATED",
    "ERRATA_LEVEL",
    "SCHEMA_NAME",
    "SCHEMA_VERSION",
    "SPEC_REVISION",
    "BadFormError",
    "BadModelError",
    "BadPrefError",
    "BadSizeError",
    "CharString",
    "Chunk",
    "CountMismatchError",
    "Document",
    "Finding",
    "FloatValue",
    "IeeeDouble",
    "IeeeExtended",
    "IeeeSingle",
    "IoError",
    "LeftoverBytesError",
    "Ob3dError",
    "RawChunk",
    "Settings",
    "StreamChunk",
    "StreamRecord",
    "Tag",
    "TagId",
    "TooLargeError",
    "TruncatedError",
    "UInt8",
    "UInt16",
    "UInt32",
    "UnknownTagError",
    "Writer",
    "chunk_size",
    "chunk_to_json",
    "copy",
    "decode",
    "encode",
    "from_json",
    "record_size",
    "record_to_json",
    "settings_of",
    "stream",
    "stream_to_json",
    "to_json",
    "validate",
]
