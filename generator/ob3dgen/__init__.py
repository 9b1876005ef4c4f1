"""ob3dgen: the schema compiler of the ob3d toolkit: schema, IR, catalog, codegen, targets, exports, reference."""

__version__ = "0.2.0"

# The generated packages (the Python distribution ``ob3d``, the Rust crate,
# the C library) carry the schema's version and this release number:
# 1.32.0 is schema 1.32 (revision 1, errata level 32), first release.  Bump
# it when generated code changes while the schema does not; it goes back to
# 0 with every new schema version.
CODEC_RELEASE = 0


def codec_version(schema_version: str) -> str:
    """The version of every generated package for a schema version.

    >>> codec_version("1.32")
    '1.32.0'
    """
    return f"{schema_version}.{CODEC_RELEASE}"
