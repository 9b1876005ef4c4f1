/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit. */
/* The error categories of the schema (R25), shared by every output. */
#ifndef OB3D_ERRORS_H
#define OB3D_ERRORS_H

#ifdef __cplusplus
extern "C" {
#endif

typedef enum ob3d_error_category {
    OB3D_ERR_NONE = 0,
    /* The input ends inside a header or a fixed-size field: fewer than 12 bytes, fewer bytes
    than the FORM ckSize claims, or a fixed-size field running past its chunk's end. */
    OB3D_ERR_TRUNCATED = 1,
    /* A FORM ckSize below 4, bytes after the FORM, a chunk ckSize running past the FORM's end,
    an odd chunk's pad byte missing at the FORM's end, or 1 to 7 stray bytes that cannot hold
    a chunk header. */
    OB3D_ERR_BAD_SIZE = 2,
    /* The input does not start with FORM, or its form type is not OB3D. */
    OB3D_ERR_BAD_FORM = 3,
    /* A second PREF chunk, or a float-kind value outside that kind's list (R4, R6). */
    OB3D_ERR_BAD_PREF = 4,
    /* A tag value the schema does not define (R17). */
    OB3D_ERR_UNKNOWN_TAG = 5,
    /* preflines or maclines differ from the text's lines, or the text does not end in a newline
    (R12); or a context size that cannot be known (PRIM_NURBWeights with no PRIM_Points before
    it, SPLN_NURBWeights outside SPLN). */
    OB3D_ERR_COUNT_MISMATCH = 6,
    /* Bytes remain after a chunk's last record (R13). */
    OB3D_ERR_LEFTOVER_BYTES = 7,
    /* A count or length read from the file needs more bytes than remain in its chunk; checked
    before anything is allocated. */
    OB3D_ERR_TOO_LARGE = 8,
    /* A model the encoder cannot write faithfully: an array whose length disagrees with its
    context size, a value out of its type's range, a float value of a variant other than the
    PREF's, a second PREF. */
    OB3D_ERR_BAD_MODEL = 9,
    /* The operating system could not read the input or write the output (a missing file, a
    directory, a failing disk); the message ends with the system's own words. Says nothing
    about the file's format. */
    OB3D_ERR_IO_ERROR = 10
} ob3d_error_category;

/* The category's schema name ("truncated", ...), or "none". */
const char *ob3d_error_category_name(ob3d_error_category category);

#ifdef __cplusplus
}
#endif
#endif
