"""Hand-built test files: bytes from the spec's structs (filebytes) and the
OB3D-JSON data each must decode to, written out here, not computed by a codec.

VALID maps a name to (file, expected plain OB3D-JSON, what it exercises).
INVALID maps a name to (file, expected error category, why).
Used by every codec's tests and by the conformance corpus builder.
"""

from __future__ import annotations

import struct
from typing import TYPE_CHECKING, Any

from .filebytes import chunk, counted, f32, f64, form, i16, pref, record, tag, text, u8, u16, u32

if TYPE_CHECKING:
    from ob3dgen.schema.model import Schema

# Tag values, typed from the spec's table (see spec_tables.py).
from .spec_tables import TAGS as T


def b32(x: float) -> str:
    """IEEESINGLE JSON token of x: its 8 hex digits."""
    return f"{struct.unpack('>I', struct.pack('>f', x))[0]:08x}"


def b64(x: float) -> str:
    return f"{struct.unpack('>Q', struct.pack('>d', x))[0]:016x}"


def raw32(bits: int) -> bytes:
    return u32(bits)


def doc(*chunks: dict[str, Any]) -> dict[str, Any]:
    return {"format": "OB3D-JSON/1", "chunks": list(chunks)}


def recs(cid: str, *records: dict[str, Any]) -> dict[str, Any]:
    return {"id": cid, "records": list(records)}


def tags(*t: dict[str, Any]) -> dict[str, Any]:
    return {"tags": list(t)}


def tg(tag_name: str, /, **fields: Any) -> dict[str, Any]:
    return {"tag": tag_name, **fields}


def P(text_: str) -> dict[str, Any]:
    return {"id": "PREF", "Prefs": text_}


VALID: dict[str, tuple[bytes, dict[str, Any], str]] = {}
INVALID: dict[str, tuple[bytes, str, str]] = {}


def valid(name: str, data: bytes, expected: dict[str, Any], what: str) -> None:
    assert name not in VALID
    VALID[name] = (data, expected, what)


def invalid(name: str, data: bytes, category: str, why: str) -> None:
    assert name not in INVALID
    INVALID[name] = (data, category, why)


# ------------------------------------------------------------------ container
valid("empty-form", form(), doc(), "a FORM OB3D with no chunks")
valid(
    "unknown-chunks",
    form(chunk(b"ZZZZ", b"abc"), chunk(b"FORM", b"ILBMxy"), chunk(b"\x01\x02\x03\x04", b"")),
    doc(
        {"id": "ZZZZ", "raw": "616263"},
        {"id": "FORM", "raw": "494c424d7879"},
        {"id": "\u0001\u0002\u0003\u0004", "raw": ""},
    ),
    "unknown chunks kept verbatim (R3): odd length with pad, a nested FORM, non-printable ID",
)

# ------------------------------------------------------------------ PREF and MACR
valid(
    "pref-doubles",
    form(
        pref("COORFLOAT=IEEEDOUBLE", "TIMEUNITS=SECONDS"),
        counted(b"VERT", record(tag(T["VERT_Position"], f64(1.0, -0.0, 2.5)))),
    ),
    doc(
        P("COORFLOAT=IEEEDOUBLE\nTIMEUNITS=SECONDS\n"),
        recs("VERT", tags(tg("VERT_Position", position=[b64(1.0), b64(-0.0), b64(2.5)]))),
    ),
    "PREF selects IEEEDOUBLE for COORFLOAT (R6)",
)
valid(
    "pref-case-and-blanks",
    form(
        pref(
            "coorfloat \t= ieeedouble ",
            "COORFLOAT=IEEESINGLE",
            "coorfloat=ieeedouble",
            "a line without equals",
            "MYPROG=1 2 3",
        ),
        counted(b"VERT", record(tag(T["VERT_Position"], f64(1, 2, 3)))),
    ),
    doc(
        P(
            "coorfloat \t= ieeedouble \nCOORFLOAT=IEEESINGLE\ncoorfloat=ieeedouble\na line without equals\n"
            "MYPROG=1 2 3\n"
        ),
        recs("VERT", tags(tg("VERT_Position", position=[b64(1), b64(2), b64(3)]))),
    ),
    "PREF names and values case-insensitive, blanks trimmed, last repeat wins, program lines kept (R12, R31)",
)
valid(
    "pref-after-vert",
    form(counted(b"VERT", record(tag(T["VERT_Position"], f64(4, 5, 6)))), pref("COORFLOAT=IEEEDOUBLE")),
    doc(recs("VERT", tags(tg("VERT_Position", position=[b64(4), b64(5), b64(6)]))), P("COORFLOAT=IEEEDOUBLE\n")),
    "PREF governs chunks before it too (R4)",
)
valid("pref-empty", form(chunk(b"PREF", u16(0) + u32(0))), doc(P("")), "an empty PREF: zero lines")
valid(
    "macr",
    form(counted(b"MACR", text("hello") + u32(13) + u16(2) + b"say hi\nwave\xe9\n", text("") + u32(0) + u16(0))),
    doc(recs("MACR", {"name": "hello", "Macro": "say hi\nwave\u00e9\n"}, {"name": "", "Macro": ""})),
    "MACR records with Latin-1 text (R9, R12)",
)

# ------------------------------------------------------------------ simple chunks
basis = [1.0 * i for i in range(16)]
valid(
    "sbas",
    form(counted(b"SBAS", u16(0, 3) + f32(*basis), u16(77, 1) + f32(*([0.5] * 16)))),
    doc(
        recs(
            "SBAS",
            {"basisnum": 0, "step": 3, "Basis": [b32(x) for x in basis]},
            {"basisnum": 77, "step": 1, "Basis": [b32(0.5)] * 16},
        )
    ),
    "SBAS basis matrices, COORFLOAT[4][4]",
)
valid(
    "trgb",
    form(counted(b"TRGB", u16(2) + f32(1, 0, 0, 0, 1, 0), u16(0))),
    doc(recs("TRGB", {"ToRGB": [b32(x) for x in (1, 0, 0, 0, 1, 0)]}, {"ToRGB": []})),
    "TRGB: NumColours is written from ToRGB's length / 3 (R13, R14)",
)
valid(
    "edge",
    form(counted(b"EDGE", u32(0, 1) + record(), u32(1, 2) + record())),
    doc(recs("EDGE", {"points": [0, 1], "tags": []}, {"points": [1, 2], "tags": []})),
    "EDGE records of two point indices and no tags",
)
valid(
    "back",
    form(
        chunk(
            b"BACK",
            record(
                tag(T["BACK_GroundTexture"], u32(0)),
                tag(T["BACK_SkyTexture"], u32(1)),
                tag(T["BACK_EnviroTexture"], u32(2)),
            ),
        )
    ),
    doc(
        {
            "id": "BACK",
            "tags": [
                tg("BACK_GroundTexture", texindex=0),
                tg("BACK_SkyTexture", texindex=1),
                tg("BACK_EnviroTexture", texindex=2),
            ],
        }
    ),
    "BACK is one record with no count (R11)",
)
valid(
    "zero-records-and-tags",
    form(counted(b"VERT"), counted(b"HIER", record()), chunk(b"BACK", record())),
    doc(recs("VERT"), recs("HIER", tags()), {"id": "BACK", "tags": []}),
    "zero records, zero tags",
)

# ------------------------------------------------------------------ VERT, SPLN, PRIM
valid(
    "vert",
    form(
        counted(
            b"VERT",
            record(tag(T["VERT_Position"], f32(1, 2, 3)), tag(T["VERT_Velocity"], f32(0, 0, -1))),
            record(
                tag(T["OB3D_Parent"], u32(0)),
                tag(T["OB3D_Clone"], u32(0)),
                tag(T["OB3D_RelSurf"], u32(5)),
                tag(T["OB3D_TimeStamp"], f32(0.5)),
                tag(T["OB3D_Cycle"], f32(0, 10)),
                tag(T["OB3D_Interpolation"], u32(0x0A)),
                tag(T["OB3D_Script"], text("run.rexx")),
                tag(T["VERT_Position"], f32(4, 5, 6)),
            ),
        )
    ),
    doc(
        recs(
            "VERT",
            tags(
                tg("VERT_Position", position=[b32(1), b32(2), b32(3)]),
                tg("VERT_Velocity", velocity=[b32(0), b32(0), b32(-1)]),
            ),
            tags(
                tg("OB3D_Parent", parent=0),
                tg("OB3D_Clone", clone=0),
                tg("OB3D_RelSurf", relsurf=5),
                tg("OB3D_TimeStamp", timestamp=b32(0.5)),
                tg("OB3D_Cycle", start=b32(0), length=b32(10)),
                tg("OB3D_Interpolation", status=10),
                tg("OB3D_Script", name="run.rexx"),
                tg("VERT_Position", position=[b32(4), b32(5), b32(6)]),
            ),
        )
    ),
    "VERT with every tag its list allows, keyframed (R21)",
)
valid(
    "spln",
    form(
        counted(
            b"SPLN",
            u32(4, 0, 1, 2, 3)
            + record(
                tag(T["SPLN_Basis"], u16(1)),
                tag(T["SPLN_NURB_Order"], u16(4)),
                tag(T["SPLN_TrimSurf"], u32(0)),
                tag(T["SPLN_NURBKnots"], u16(3) + f32(0, 0.5, 1)),
                tag(T["SPLN_NURBWeights"], f32(1, 1, 0.5, 1)),
            ),
            u32(0) + record(tag(T["SPLN_NURBWeights"])),
        )
    ),
    doc(
        recs(
            "SPLN",
            {
                "points": [0, 1, 2, 3],
                "tags": [
                    tg("SPLN_Basis", basisnum=1),
                    tg("SPLN_NURB_Order", order=4),
                    tg("SPLN_TrimSurf", trimsurf=0),
                    tg("SPLN_NURBKnots", knots=[b32(0), b32(0.5), b32(1)]),
                    tg("SPLN_NURBWeights", weights=[b32(1), b32(1), b32(0.5), b32(1)]),
                ],
            },
            {"points": [], "tags": [tg("SPLN_NURBWeights", weights=[])]},
        )
    ),
    "SPLN: numpts from points, SPLN_NURBWeights sized by the record's numpts (R18)",
)
valid(
    "prim-surfaces",
    form(
        counted(
            b"PRIM",
            record(
                tag(T["PRIM_Points"], u32(3, 7, 8, 9)),
                tag(T["PRIM_PolySmoothing"], u16(1)),
                tag(T["PRIM_SurfBasis"], u16(0, 2)),
                tag(T["PRIM_NURBOrder"], u16(3, 4)),
                tag(T["PRIM_Contours"], u16(5, 6)),
                tag(T["PRIM_NURBKnots"], u16(2, 1) + f32(0, 1) + f32(0.25)),
                tag(T["PRIM_NURBWeights"], f32(1, 2, 3)),
                tag(T["PRIM_Points"], u32(1, 4)),
                tag(T["PRIM_NURBWeights"], f32(9)),
                tag(T["PRIM_TextureSpace"], f32(0, 0, 1, 1)),
                tag(T["OB3D_Parent"], u32(2)),
            ),
        )
    ),
    doc(
        recs(
            "PRIM",
            tags(
                tg("PRIM_Points", points=[7, 8, 9]),
                tg("PRIM_PolySmoothing", smoothing=1),
                tg("PRIM_SurfBasis", ubasis=0, vbasis=2),
                tg("PRIM_NURBOrder", uorder=3, vorder=4),
                tg("PRIM_Contours", ucon=5, vcon=6),
                tg("PRIM_NURBKnots", uknots=[b32(0), b32(1)], vknots=[b32(0.25)]),
                tg("PRIM_NURBWeights", weights=[b32(1), b32(2), b32(3)]),
                tg("PRIM_Points", points=[4]),
                tg("PRIM_NURBWeights", weights=[b32(9)]),
                tg("PRIM_TextureSpace", umin=b32(0), vmin=b32(0), umax=b32(1), vmax=b32(1)),
                tg("OB3D_Parent", parent=2),
            ),
        )
    ),
    "PRIM polygon and surface tags; PRIM_NURBWeights sized by the last PRIM_Points (R10, R16, R18)",
)
valid(
    "prim-solids",
    form(
        counted(
            b"PRIM",
            record(
                tag(T["PRIM_RectangularSolid"]),
                tag(T["PRIM_Ellipsoid"]),
                tag(T["PRIM_Prism"], u32(3)),
                tag(T["PRIM_SurfaceRevolution"], u16(2) + f32(360)),
                tag(T["PRIM_SemiInfiniteSpace"], f32(1, 0, 0, 0, 1, 0)),
                tag(T["PRIM_RiSphere"], f32(1, -1, 1, 360)),
                tag(T["PRIM_RiCone"], f32(1, 2, 360)),
                tag(T["PRIM_RiDisk"], f32(0, 1, 180)),
                tag(T["PRIM_RiCylinder"], f32(1, 0, 2, 90)),
                tag(T["PRIM_Hyperboloid"], f32(1, 0, 0, 0, 1, 1, 360)),
                tag(T["PRIM_RiParaboloid"], f32(1, 0, 1, 360)),
                tag(T["PRIM_RiTorus"], f32(2, 0.5, 0, 360, 360)),
            ),
        )
    ),
    doc(
        recs(
            "PRIM",
            tags(
                tg("PRIM_RectangularSolid"),
                tg("PRIM_Ellipsoid"),
                tg("PRIM_Prism", hierindex=3),
                tg("PRIM_SurfaceRevolution", axis=2, anglerev=b32(360)),
                tg("PRIM_SemiInfiniteSpace", vec1=[b32(1), b32(0), b32(0)], vec2=[b32(0), b32(1), b32(0)]),
                tg("PRIM_RiSphere", radius=b32(1), zmin=b32(-1), zmax=b32(1), thetamax=b32(360)),
                tg("PRIM_RiCone", radius=b32(1), height=b32(2), thetamax=b32(360)),
                tg("PRIM_RiDisk", radius=b32(0), height=b32(1), thetamax=b32(180)),
                tg("PRIM_RiCylinder", radius=b32(1), zmin=b32(0), zmax=b32(2), thetamax=b32(90)),
                tg(
                    "PRIM_Hyperboloid",
                    point1=[b32(1), b32(0), b32(0)],
                    point2=[b32(0), b32(1), b32(1)],
                    thetamax=b32(360),
                ),
                tg("PRIM_RiParaboloid", radiusmax=b32(1), zmin=b32(0), zmax=b32(1), thetamax=b32(360)),
                tg(
                    "PRIM_RiTorus",
                    majorrad=b32(2),
                    minorrad=b32(0.5),
                    phimin=b32(0),
                    phimax=b32(360),
                    thetamax=b32(360),
                ),
            ),
        )
    ),
    "every PRIM solid primitive, including the two with no data",
)

# ------------------------------------------------------------------ HIER
valid(
    "hier",
    form(
        counted(
            b"HIER",
            record(
                tag(T["OB3D_Name"], text("cube")),
                tag(T["HIER_Type"], u32(6)),
                tag(T["HIER_CustomTypeName"], text("odd")),
                tag(T["HIER_HierStatus"], u32(0x8041)),
                tag(T["HIER_BoundingBox"], f32(-1, -1, -1, 1, 1, 1)),
                tag(T["HIER_LampType"], u16(2)),
                tag(T["HIER_Size"], f32(1, 2, 3)),
                tag(T["HIER_Shear"], f32(0, 0, 0, 0, 0, 0.5)),
                tag(T["HIER_LocalOrigin"], f32(0, 0, 0)),
                tag(T["HIER_Velocity"], f32(1, 0, 0)),
                tag(T["HIER_Axes"], f32(1, 0, 0, 0, 1, 0, 0, 0, 1)),
                tag(T["HIER_YPRAngles"], f32(10, 20, 30)),
                tag(T["HIER_XYZAngles"], f32(1, 2, 3)),
                tag(T["HIER_Translate"], f32(0, 1, 0)),
                tag(T["HIER_RelYPRAngles"], f32(0, 0, 5)),
                tag(T["HIER_RelXYZAngles"], f32(5, 0, 0)),
                tag(T["OB3D_Texture"], u32(0)),
                tag(T["OB3D_Parent"], u32(0)),
            ),
        )
    ),
    doc(
        recs(
            "HIER",
            tags(
                tg("OB3D_Name", name="cube"),
                tg("HIER_Type", type=6),
                tg("HIER_CustomTypeName", name="odd"),
                tg("HIER_HierStatus", status=0x8041),
                tg("HIER_BoundingBox", low=[b32(-1)] * 3, high=[b32(1)] * 3),
                tg("HIER_LampType", lamptype=2),
                tg("HIER_Size", size=[b32(1), b32(2), b32(3)]),
                tg("HIER_Shear", shear=[b32(0)] * 5 + [b32(0.5)]),
                tg("HIER_LocalOrigin", locorig=[b32(0)] * 3),
                tg("HIER_Velocity", velocity=[b32(1), b32(0), b32(0)]),
                tg("HIER_Axes", axes=[b32(x) for x in (1, 0, 0, 0, 1, 0, 0, 0, 1)]),
                tg("HIER_YPRAngles", yprang=[b32(10), b32(20), b32(30)]),
                tg("HIER_XYZAngles", xyzang=[b32(1), b32(2), b32(3)]),
                tg("HIER_Translate", trans=[b32(0), b32(1), b32(0)]),
                tg("HIER_RelYPRAngles", yprang=[b32(0), b32(0), b32(5)]),
                tg("HIER_RelXYZAngles", xyzang=[b32(5), b32(0), b32(0)]),
                tg("OB3D_Texture", texture=0),
                tg("OB3D_Parent", parent=0),
            ),
        )
    ),
    "HIER with every HIER tag and OB3D name, texture and parent",
)

# ------------------------------------------------------------------ ATTR
valid(
    "attr",
    form(
        counted(
            b"ATTR",
            record(
                tag(T["OB3D_Name"], text("red")),
                tag(T["ATTR_Diffuse"], f32(1, 0, 0)),
                tag(T["ATTR_ColourSize"], u16(4)),
                tag(T["ATTR_Reflect"], f32(0.1, 0.2, 0.3, 0.4)),
                tag(T["ATTR_Transmit"], f32(0, 0, 0, 0)),
                tag(T["ATTR_Ambient"], f32(1, 1, 1, 1)),
                tag(T["ATTR_Illumin"], f32(0, 0, 0, 1)),
                tag(T["ATTR_Opacity"], f32(0.75)),
                tag(T["ATTR_IndexRefract"], f32(1.5, 1.5, 1.5, 1.5)),
                tag(T["ATTR_SpecHighLight"], f32(0.5, 0.1)),
                tag(T["ATTR_PhongHighLight"], f32(0.5, 8)),
                tag(T["ATTR_HighlightColour"], f32(1, 1, 1, 0)),
                tag(T["ATTR_ColourSize"], u16(1)),
                tag(T["ATTR_Fog"], f32(0.5) + f32(10)),
                tag(T["ATTR_DepthCue"], f32(0.25) + f32(1) + f32(100)),
                tag(T["ATTR_EnvironIllumin"], f32(0.2)),
                tag(T["ATTR_EnvIndexRefract"], f32(1.0)),
                tag(T["ATTR_LightIntensity"], f32(2)),
                tag(T["ATTR_LightDirection"], f32(0, -1, 0)),
                tag(T["ATTR_ConeLight"], f32(30, 5, 1)),
                tag(T["ATTR_AreaLight"], u16(4, 3)),
            ),
            record(tag(T["ATTR_Diffuse"], f32(0, 1, 0))),
        )
    ),
    doc(
        recs(
            "ATTR",
            tags(
                tg("OB3D_Name", name="red"),
                tg("ATTR_Diffuse", diffuse=[b32(1), b32(0), b32(0)]),
                tg("ATTR_ColourSize", cols=4),
                tg("ATTR_Reflect", reflect=[b32(x) for x in (0.1, 0.2, 0.3, 0.4)]),
                tg("ATTR_Transmit", transmit=[b32(0)] * 4),
                tg("ATTR_Ambient", ambient=[b32(1)] * 4),
                tg("ATTR_Illumin", illumin=[b32(0)] * 3 + [b32(1)]),
                tg("ATTR_Opacity", opacity=b32(0.75)),
                tg("ATTR_IndexRefract", indexref=[b32(1.5)] * 4),
                tg("ATTR_SpecHighLight", specularpercent=b32(0.5), roughness=b32(0.1)),
                tg("ATTR_PhongHighLight", phongpercent=b32(0.5), phongsize=b32(8)),
                tg("ATTR_HighlightColour", highlight=[b32(1)] * 3 + [b32(0)]),
                tg("ATTR_ColourSize", cols=1),
                tg("ATTR_Fog", col=[b32(0.5)], mindist=b32(10)),
                tg("ATTR_DepthCue", col=[b32(0.25)], mindist=b32(1), maxdist=b32(100)),
                tg("ATTR_EnvironIllumin", illum=[b32(0.2)]),
                tg("ATTR_EnvIndexRefract", index=b32(1)),
                tg("ATTR_LightIntensity", intensity=b32(2)),
                tg("ATTR_LightDirection", dir=[b32(0), b32(-1), b32(0)]),
                tg("ATTR_ConeLight", coneangle=b32(30), conedeltaangle=b32(5), beamdistrib=b32(1)),
                tg("ATTR_AreaLight", width=4, height=3),
            ),
            tags(tg("ATTR_Diffuse", diffuse=[b32(0), b32(1), b32(0)])),
        )
    ),
    "ATTR: cols defaults to 3, follows the last ATTR_ColourSize, and starts afresh per record (R18, R26)",
)
valid(
    "context-tags-in-other-chunks",
    form(
        counted(
            b"VERT",
            record(
                tag(T["ATTR_ColourSize"], u16(2)),
                tag(T["ATTR_Diffuse"], f32(1, 2)),
                tag(T["TXTR_Space"], u16(1)),
                tag(T["TXTR_Center"], f32(7)),
                tag(T["PRIM_Points"], u32(2, 0, 1)),
                tag(T["PRIM_NURBWeights"], f32(1, 1)),
            ),
        )
    ),
    doc(
        recs(
            "VERT",
            tags(
                tg("ATTR_ColourSize", cols=2),
                tg("ATTR_Diffuse", diffuse=[b32(1), b32(2)]),
                tg("TXTR_Space", size=1),
                tg("TXTR_Center", cen=[b32(7)]),
                tg("PRIM_Points", points=[0, 1]),
                tg("PRIM_NURBWeights", weights=[b32(1), b32(1)]),
            ),
        )
    ),
    "known tags outside their lists decode (R19), and context tags set state there too (R26)",
)

# ------------------------------------------------------------------ TXTR
valid(
    "txtr",
    form(
        counted(
            b"TXTR",
            text("wood")
            + record(
                tag(T["TXTR_Default"], u32(0)),
                tag(T["TXTR_RenderType"], u32(0x11)),
                tag(T["TXTR_Space"], u16(2)),
                tag(T["TXTR_BoundingBox"], f32(0, 0, 1, 1)),
                tag(T["TXTR_Center"], f32(0.5, 0.5)),
                tag(T["TXTR_BitMap"], text("grain.iff") + u16(3)),
                tag(T["TXTR_Checker"], f32(2, 2) + u32(0, 1)),
                tag(T["TXTR_Gradient"], u32(0, 1, 2, 3)),
                tag(T["TXTR_Brick"], f32(0.1) + f32(3, 1) + u32(1, 0)),
                tag(T["TXTR_Wood"], f32(0.2) + u32(1, 2)),
                tag(T["TXTR_Wave"], i16(-2) + f32(0, 1, 2, 0.5)),
                tag(T["TXTR_BumpMap"], f32(0, 1)),
                tag(T["OB3D_Texture"], u32(1)),
                tag(T["OB3D_Script"], text("s")),
                tag(T["OB3D_Name"], text("oak")),
            ),
            text("e") + record(tag(T["TXTR_Center"], f32(1, 2, 3)), tag(T["TXTR_Gradient"], u32(0, 0, 1, 1, 2, 2))),
        )
    ),
    doc(
        recs(
            "TXTR",
            {
                "name": "wood",
                "tags": [
                    tg("TXTR_Default", attindex=0),
                    tg("TXTR_RenderType", rendertype=0x11),
                    tg("TXTR_Space", size=2),
                    tg("TXTR_BoundingBox", low=[b32(0), b32(0)], high=[b32(1), b32(1)]),
                    tg("TXTR_Center", cen=[b32(0.5), b32(0.5)]),
                    tg("TXTR_BitMap", name="grain.iff", channel=3),
                    tg("TXTR_Checker", scale=[b32(2), b32(2)], att=[0, 1]),
                    tg("TXTR_Gradient", att=[0, 1, 2, 3]),
                    tg("TXTR_Brick", mortscale=b32(0.1), scale=[b32(3), b32(1)], attindex=[1, 0]),
                    tg("TXTR_Wood", ringscale=b32(0.2), lightcolour=1, darkcolour=2),
                    tg(
                        "TXTR_Wave",
                        displacement=-2,
                        phase=b32(0),
                        amplitude=b32(1),
                        wavelength=b32(2),
                        damping=b32(0.5),
                    ),
                    tg("TXTR_BumpMap", minheight=b32(0), maxheight=b32(1)),
                    tg("OB3D_Texture", texture=1),
                    tg("OB3D_Script", name="s"),
                    tg("OB3D_Name", name="oak"),
                ],
            },
            {
                "name": "e",
                "tags": [tg("TXTR_Center", cen=[b32(1), b32(2), b32(3)]), tg("TXTR_Gradient", att=[0, 0, 1, 1, 2, 2])],
            },
        )
    ),
    "TXTR: size defaults to 3 and follows TXTR_Space, Gradient holds size*2, BOOL kept as written (R5, R18)",
)

# ------------------------------------------------------------------ OBSV, DISP
obsv_tags = [
    ("OBSV_Observer", "Observer", 3),
    ("OBSV_Target", "Target", 3),
    ("OBSV_Distance", "Distance", 3),
    ("OBSV_Orientation", "yprang", 3),
    ("OBSV_Tilt", "tilt", 1),
    ("OBSV_FieldofView", "fieldofview", 1),
    ("OBSV_FocalLength", "FocalLength", 1),
    ("OBSV_Aperture", "aperture", 1),
    ("OBSV_StopNumber", "stopnum", 1),
    ("OBSV_ShutterSpeed", "shutspeed", 1),
    ("OBSV_Separation", "separation", 1),
]


def _obsv_bytes() -> list[bytes]:
    out = [tag(T["OB3D_TimeStamp"], f32(0))]
    for i, (name, _, n) in enumerate(obsv_tags):
        out.append(tag(T[name], f32(*[float(i + k) for k in range(n)])))
    out.append(tag(T["OBSV_RecordingMedium"], f32(36, 24)))
    return out


def _obsv_json() -> list[dict[str, Any]]:
    out = [tg("OB3D_TimeStamp", timestamp=b32(0))]
    for i, (name, key, n) in enumerate(obsv_tags):
        values = [b32(float(i + k)) for k in range(n)]
        out.append(tg(name, **{key: values if n > 1 else values[0]}))
    out.append(tg("OBSV_RecordingMedium", recwidth=b32(36), recheight=b32(24)))
    return out


valid(
    "obsv",
    form(
        counted(
            b"OBSV",
            record(tag(T["OBSV_ObserverHierarchy"], u32(1)), tag(T["OBSV_TargetHierarchy"], u32(2)), *_obsv_bytes()),
        )
    ),
    doc(recs("OBSV", tags(tg("OBSV_ObserverHierarchy", index=1), tg("OBSV_TargetHierarchy", index=2), *_obsv_json()))),
    "OBSV with every OBSV tag (OBSV_FieldofView one FLOAT, R20)",
)
valid(
    "disp",
    form(
        counted(
            b"DISP",
            record(
                *_obsv_bytes()[1:],
                tag(T["DISP_WindowParms"], i16(-10, 0, 640, 256)),
                tag(T["DISP_ViewStatus"], u32(0x0901)),
                tag(T["DISP_FrameRate"], f32(50)),
            ),
        )
    ),
    doc(
        recs(
            "DISP",
            tags(
                *_obsv_json()[1:],
                tg("DISP_WindowParms", left=-10, top=0, width=640, height=256),
                tg("DISP_ViewStatus", viewstatus=0x0901),
                tg("DISP_FrameRate", framerate=b32(50)),
            ),
        )
    ),
    "DISP with the OBSV view tags and every DISP tag, WORD fields signed",
)

# ------------------------------------------------------------------ float variants (R6, R7, R8)
SINGLE_EDGES = [0x7FC00001, 0x7F800001, 0x80000000, 0x00000001, 0x807FFFFF, 0x7F800000, 0xFF800000, 0x3F800000]
DOUBLE_EDGES = [
    0x7FF0000000000001,
    0xFFF8000000000000,
    0x8000000000000000,
    0x0000000000000001,
    0x7FF0000000000000,
    0xBFF0000000000000,
]
EXTENDED_EDGES = [
    0x3FFF_0000_8000000000000000,  # 1.0
    0x3FFF_1234_8000000000000000,  # spare bits set (R7)
    0x3FFF_0000_4000000000000000,  # unnormal: integer bit clear
    0x0000_0000_0000000000000001,  # denormal
    0x7FFF_0000_0000000000000000,  # infinity, integer bit clear
    0xFFFF_0000_8000000000000000,  # -infinity
    0x7FFF_0000_C000000000000001,  # quiet NaN with payload
    0x8000_0000_0000000000000000,
]  # -0.0
CHARSTRINGS = ["1.5", "-1.5e3", "", "abc", "\u00e9\u00ff", "0x10", " 2"]


def _positions(raw: list[bytes], tokens: list[Any]) -> tuple[bytes, dict[str, Any]]:
    """Vertices of three coordinates each from a flat list, padded by repeating."""
    while len(raw) % 3:
        raw.append(raw[0])
        tokens.append(tokens[0])
    records = [record(tag(T["VERT_Position"], b"".join(raw[i : i + 3]))) for i in range(0, len(raw), 3)]
    expected = [tags(tg("VERT_Position", position=tokens[i : i + 3])) for i in range(0, len(tokens), 3)]
    return counted(b"VERT", *records), recs("VERT", *expected)


_c, _j = _positions([u32(b) for b in SINGLE_EDGES], [f"{b:08x}" for b in SINGLE_EDGES])
valid("coorfloat-ieeesingle", form(_c), doc(_j), "IEEESINGLE bits kept: NaN payloads, -0.0, denormals, infinities")
_c, _j = _positions([struct.pack(">Q", b) for b in DOUBLE_EDGES], [f"{b:016x}" for b in DOUBLE_EDGES])
valid(
    "coorfloat-ieeedouble",
    form(pref("COORFLOAT=IEEEDOUBLE"), _c),
    doc(P("COORFLOAT=IEEEDOUBLE\n"), _j),
    "IEEEDOUBLE bits kept: signalling and quiet NaNs, -0.0, denormal, infinity",
)
_c, _j = _positions([b.to_bytes(12, "big") for b in EXTENDED_EDGES], [f"{b:024x}" for b in EXTENDED_EDGES])
valid(
    "coorfloat-ieeeextended",
    form(pref("COORFLOAT=IEEEEXTENDED"), _c),
    doc(P("COORFLOAT=IEEEEXTENDED\n"), _j),
    "IEEEEXTENDED: all 96 bits kept, spare bits, unnormals, denormals, infinities, NaN (R7)",
)
_c, _j = _positions([text(s) for s in CHARSTRINGS], list(CHARSTRINGS))
valid(
    "coorfloat-charstring",
    form(pref("COORFLOAT=CHARSTRING"), _c),
    doc(P("COORFLOAT=CHARSTRING\n"), _j),
    "CHARSTRING text kept exactly: empty, odd lengths, Latin-1, not-a-number text (R8, R9)",
)


def _times(variant: str, raw: list[bytes], tokens: list[Any]) -> None:
    body = counted(b"HIER", record(*[tag(T["OB3D_TimeStamp"], r) for r in raw], tag(T["OB3D_Cycle"], raw[0] + raw[-1])))
    expected = recs(
        "HIER",
        tags(
            *[tg("OB3D_TimeStamp", timestamp=t) for t in tokens], tg("OB3D_Cycle", start=tokens[0], length=tokens[-1])
        ),
    )
    lines = [f"TIMEFLOAT={variant}", "TIMEBASE=25"]
    valid(
        f"timefloat-{variant.lower()}",
        form(pref(*lines), body),
        doc(P("\n".join(lines) + "\n"), expected),
        f"TIMEFLOAT as {variant}",
    )


_times("IEEESINGLE", [u32(b) for b in SINGLE_EDGES], [f"{b:08x}" for b in SINGLE_EDGES])
_times("CHARSTRING", [text(s) for s in CHARSTRINGS], list(CHARSTRINGS))
_times("ULONGINT", [u32(v) for v in (0, 1, 25, 0xFFFFFFFF)], [0, 1, 25, 0xFFFFFFFF])


def _atts(variant: str, raw: list[bytes], tokens: list[Any]) -> None:
    body = counted(
        b"ATTR",
        record(
            tag(T["ATTR_ColourSize"], u16(len(raw))),
            tag(T["ATTR_Diffuse"], b"".join(raw)),
            tag(T["ATTR_Opacity"], raw[-1]),
        ),
    )
    expected = recs(
        "ATTR",
        tags(
            tg("ATTR_ColourSize", cols=len(raw)),
            tg("ATTR_Diffuse", diffuse=tokens),
            tg("ATTR_Opacity", opacity=tokens[-1]),
        ),
    )
    lines = [f"ATTFLOAT={variant}", "ATTBASE=255"]
    valid(
        f"attfloat-{variant.lower()}",
        form(pref(*lines), body),
        doc(P("\n".join(lines) + "\n"), expected),
        f"ATTFLOAT as {variant}, ATTR_Diffuse sized by ATTR_ColourSize",
    )


_atts("IEEESINGLE", [u32(b) for b in SINGLE_EDGES], [f"{b:08x}" for b in SINGLE_EDGES])
_atts("CHARSTRING", [text(s) for s in CHARSTRINGS], list(CHARSTRINGS))
_atts("UBYTE", [u8(v) for v in (0, 1, 128, 255)], [0, 1, 128, 255])
_atts("UWORDINT", [u16(v) for v in (0, 1, 0x8000, 0xFFFF)], [0, 1, 0x8000, 0xFFFF])
_atts("ULONGINT", [u32(v) for v in (0, 7, 0x80000000, 0xFFFFFFFF)], [0, 7, 0x80000000, 0xFFFFFFFF])


def _floats(variant: str, raw: list[bytes], tokens: list[Any]) -> None:
    body = counted(b"SPLN", u32(0) + record(tag(T["SPLN_NURBKnots"], u16(len(raw)) + b"".join(raw))))
    expected = recs("SPLN", {"points": [], "tags": [tg("SPLN_NURBKnots", knots=tokens)]})
    valid(
        f"float-{variant.lower()}",
        form(pref(f"FLOAT={variant}"), body),
        doc(P(f"FLOAT={variant}\n"), expected),
        f"FLOAT as {variant}",
    )


_floats("IEEESINGLE", [u32(b) for b in SINGLE_EDGES], [f"{b:08x}" for b in SINGLE_EDGES])
_floats("CHARSTRING", [text(s) for s in CHARSTRINGS], list(CHARSTRINGS))

valid(
    "odd-offsets",
    form(
        pref("COORFLOAT=CHARSTRING"),
        counted(
            b"TXTR",
            text("abc")
            + record(
                tag(T["TXTR_Space"], u16(1)),
                tag(T["TXTR_Brick"], text("1") + text("22") + u32(5, 6)),
                tag(T["TXTR_BitMap"], text("x") + u16(9)),
            ),
        ),
    ),
    doc(
        P("COORFLOAT=CHARSTRING\n"),
        recs(
            "TXTR",
            {
                "name": "abc",
                "tags": [
                    tg("TXTR_Space", size=1),
                    tg("TXTR_Brick", mortscale="1", scale=["22"], attindex=[5, 6]),
                    tg("TXTR_BitMap", name="x", channel=9),
                ],
            },
        ),
    ),
    "names and CHARSTRINGs leave later fields at odd offsets; no alignment (R2); odd chunk padded (R1)",
)
valid(
    "repeated-chunks",
    form(counted(b"VERT", record()), counted(b"VERT", record(), record())),
    doc(recs("VERT", tags()), recs("VERT", tags(), tags())),
    "two VERT chunks kept apart in file order (R4a)",
)

# ------------------------------------------------------------------ invalid: container (R25, R27)
good = form(counted(b"VERT", record(tag(T["VERT_Position"], f32(1, 2, 3)))))
invalid("short-input", b"FORM\0\0\0\4OB3", "truncated", "fewer than 12 bytes")
invalid("not-form", b"LIST" + good[4:], "bad-form", "the file starts with LIST")
invalid("not-ob3d", good[:8] + b"LWO2" + good[12:], "bad-form", "a FORM of another type")
invalid("form-size-below-4", b"FORM" + u32(2) + b"OB3D", "bad-size", "a FORM ckSize below 4")
invalid("form-claims-more", good[:-2], "truncated", "fewer bytes than the FORM ckSize claims")
invalid("bytes-after-form", good + b"\0\0", "bad-size", "bytes after the FORM")
invalid("stray-bytes", form(counted(b"VERT"), b"\0\0\0\0\0\0"), "bad-size", "6 bytes that cannot hold a chunk header")
invalid("chunk-past-form", form(b"VERT" + u32(100) + u32(0)), "bad-size", "a chunk ckSize past the FORM's end")
invalid(
    "missing-pad",
    b"FORM" + u32(4 + 8 + 3) + b"OB3D" + b"ZZZZ" + u32(3) + b"abc",
    "bad-size",
    "an odd chunk's pad byte missing at the FORM's end",
)
# ------------------------------------------------------------------ invalid: PREF
invalid(
    "second-pref", form(pref("COORFLOAT=IEEESINGLE"), pref("COORFLOAT=IEEEDOUBLE")), "bad-pref", "two PREF chunks (R4)"
)
invalid("pref-bad-variant", form(pref("COORFLOAT=IEEEQUAD")), "bad-pref", "a COORFLOAT value outside R6's list")
invalid("pref-ubyteint", form(pref("ATTFLOAT=UBYTEINT")), "bad-pref", "R12: the 8-bit keyword is UBYTE")
invalid(
    "pref-variant-of-other-kind",
    form(pref("FLOAT=IEEEDOUBLE")),
    "bad-pref",
    "FLOAT allows only IEEESINGLE and CHARSTRING",
)
invalid(
    "preflines-mismatch",
    form(chunk(b"PREF", u16(3) + u32(4) + b"A=1\n")),
    "count-mismatch",
    "preflines says 3, the text has 1 line",
)
invalid(
    "pref-no-final-newline",
    form(chunk(b"PREF", u16(1) + u32(3) + b"A=1")),
    "count-mismatch",
    "the PREF text does not end in a newline",
)
invalid(
    "maclines-mismatch",
    form(counted(b"MACR", text("m") + u32(2) + u16(2) + b"x\n")),
    "count-mismatch",
    "maclines says 2, the macro has 1 line",
)
invalid("prefsize-past-chunk", form(chunk(b"PREF", u16(0) + u32(1000))), "too-large", "prefsize past the chunk's end")
# ------------------------------------------------------------------ invalid: content
invalid(
    "unknown-tag",
    form(counted(b"VERT", record(tag(0x000B0003, u32(0))))),
    "unknown-tag",
    "tag 0x000B0003 is defined nowhere (R17)",
)
invalid(
    "surfx-tag-without-extension",
    form(counted(b"HIER", record(tag(0x000A0000)))),
    "unknown-tag",
    "a program-specific tag without its extension schema (R17)",
)
invalid(
    "leftover-bytes",
    form(chunk(b"VERT", u32(1) + record() + b"\0\0")),
    "leftover-bytes",
    "two bytes after the last record (R13)",
)
invalid(
    "count-bomb",
    form(chunk(b"VERT", u32(0xFFFFFFFF))),
    "too-large",
    "a 24-byte file claiming 4 billion vertices, rejected before allocating",
)
invalid("numtags-bomb", form(chunk(b"HIER", u32(1) + u32(0x40000000))), "too-large", "numtags past the chunk")
invalid(
    "name-past-chunk",
    form(counted(b"HIER", record(tag(T["OB3D_Name"], u16(500) + b"ab")))),
    "too-large",
    "a name length past the chunk's end",
)
invalid(
    "charstring-past-chunk",
    form(pref("COORFLOAT=CHARSTRING"), counted(b"VERT", record(tag(T["VERT_Position"], u16(9000))))),
    "too-large",
    "a CHARSTRING length past the chunk's end",
)
invalid(
    "cols-bomb",
    form(counted(b"ATTR", record(tag(T["ATTR_ColourSize"], u16(65535)), tag(T["ATTR_Diffuse"])))),
    "too-large",
    "an ATTR_ColourSize that sizes ATTR_Diffuse past the chunk",
)
invalid(
    "numpts-bomb",
    form(counted(b"PRIM", record(tag(T["PRIM_Points"], u32(0x10000000))))),
    "too-large",
    "PRIM_Points numpts past the chunk",
)
invalid(
    "records-past-chunk",
    form(chunk(b"EDGE", u32(3) + u32(0, 1) + record())),
    "too-large",
    "three EDGE records of at least 12 bytes in 12 bytes (R28)",
)
invalid(
    "fixed-field-truncated",
    form(counted(b"VERT", record(tag(T["VERT_Position"], f32(1, 2))))),
    "truncated",
    "VERT_Position's third coordinate runs past the chunk's end",
)
invalid(
    "tag-value-truncated",
    form(chunk(b"VERT", u32(1) + u32(2) + tag(T["OB3D_RelSurf"], u32(0)) + b"\0\1")),
    "truncated",
    "a second tag value cut short by the chunk's end",
)
invalid(
    "one-tag-in-two-bytes",
    form(chunk(b"VERT", u32(1) + u32(1) + b"\0\1")),
    "too-large",
    "numtags 1 needs at least 4 bytes, 2 remain (R28)",
)
invalid(
    "nurbweights-without-points",
    form(counted(b"PRIM", record(tag(T["PRIM_NURBWeights"])))),
    "count-mismatch",
    "PRIM_NURBWeights with no PRIM_Points before it (R18)",
)
invalid(
    "spln-weights-outside-spln",
    form(counted(b"VERT", record(tag(T["SPLN_NURBWeights"])))),
    "count-mismatch",
    "SPLN_NURBWeights outside SPLN (R18)",
)

# ------------------------------------------------------------------ a realistic scene
# A cube object with a lamp and a camera: vertices, polygons, an attribute with
# RGB colours, a wood texture, a background, keyframes in seconds, and the view.
_cube = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
_faces = [(0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (0, 3, 7, 4)]
valid(
    "scene",
    form(
        pref(
            "COORFLOAT=IEEEDOUBLE",
            "TIMEUNITS=SECONDS",
            "TIMEFLOAT=IEEESINGLE",
            "FRAMERATE=25",
            "ANGLEUNITS=DEGREES",
            "DISTANCEUNITS=METRES",
        ),
        counted(
            b"HIER",
            record(
                tag(T["OB3D_Name"], text("cube")),
                tag(T["HIER_Type"], u32(2)),
                tag(T["OB3D_Texture"], u32(0)),
                tag(T["OB3D_TimeStamp"], f32(0)),
                tag(T["HIER_LocalOrigin"], f64(0, 0, 0)),
                tag(T["OB3D_Interpolation"], u32(0x2)),
                tag(T["OB3D_TimeStamp"], f32(2)),
                tag(T["HIER_LocalOrigin"], f64(0, 2, 0)),
                tag(T["HIER_YPRAngles"], f32(90, 0, 0)),
            ),
            record(
                tag(T["OB3D_Name"], text("key light")),
                tag(T["HIER_Type"], u32(5)),
                tag(T["HIER_LampType"], u16(1)),
                tag(T["HIER_LocalOrigin"], f64(4, 4, -4)),
            ),
            record(
                tag(T["OB3D_Name"], text("camera")),
                tag(T["HIER_Type"], u32(0)),
                tag(T["HIER_LocalOrigin"], f64(0, 1, -8)),
            ),
        ),
        counted(b"VERT", *[record(tag(T["OB3D_Parent"], u32(0)), tag(T["VERT_Position"], f64(*v))) for v in _cube]),
        counted(
            b"PRIM",
            *[
                record(
                    tag(T["OB3D_Parent"], u32(0)),
                    tag(T["PRIM_Points"], u32(4, *f)),
                    tag(T["PRIM_PolySmoothing"], u16(0)),
                )
                for f in _faces
            ],
        ),
        counted(
            b"ATTR",
            record(
                tag(T["OB3D_Name"], text("oak")),
                tag(T["ATTR_Diffuse"], f32(0.6, 0.4, 0.2)),
                tag(T["ATTR_SpecHighLight"], f32(0.2, 0.5)),
            ),
            record(tag(T["OB3D_Name"], text("lamp")), tag(T["ATTR_LightIntensity"], f32(1.5))),
        ),
        counted(
            b"TXTR",
            text("oak grain") + record(tag(T["TXTR_Default"], u32(0)), tag(T["TXTR_Wood"], f32(0.1) + u32(0, 0))),
        ),
        chunk(b"BACK", record(tag(T["BACK_SkyTexture"], u32(0)))),
        counted(
            b"OBSV",
            record(
                tag(T["OBSV_ObserverHierarchy"], u32(2)),
                tag(T["OBSV_TargetHierarchy"], u32(0)),
                tag(T["OBSV_FocalLength"], f32(50)),
                tag(T["OBSV_FieldofView"], f32(40)),
            ),
        ),
    ),
    doc(
        P(
            "COORFLOAT=IEEEDOUBLE\nTIMEUNITS=SECONDS\nTIMEFLOAT=IEEESINGLE\nFRAMERATE=25\nANGLEUNITS=DEGREES\n"
            "DISTANCEUNITS=METRES\n"
        ),
        recs(
            "HIER",
            tags(
                tg("OB3D_Name", name="cube"),
                tg("HIER_Type", type=2),
                tg("OB3D_Texture", texture=0),
                tg("OB3D_TimeStamp", timestamp=b32(0)),
                tg("HIER_LocalOrigin", locorig=[b64(0)] * 3),
                tg("OB3D_Interpolation", status=2),
                tg("OB3D_TimeStamp", timestamp=b32(2)),
                tg("HIER_LocalOrigin", locorig=[b64(0), b64(2), b64(0)]),
                tg("HIER_YPRAngles", yprang=[b32(90), b32(0), b32(0)]),
            ),
            tags(
                tg("OB3D_Name", name="key light"),
                tg("HIER_Type", type=5),
                tg("HIER_LampType", lamptype=1),
                tg("HIER_LocalOrigin", locorig=[b64(4), b64(4), b64(-4)]),
            ),
            tags(
                tg("OB3D_Name", name="camera"),
                tg("HIER_Type", type=0),
                tg("HIER_LocalOrigin", locorig=[b64(0), b64(1), b64(-8)]),
            ),
        ),
        recs(
            "VERT",
            *[tags(tg("OB3D_Parent", parent=0), tg("VERT_Position", position=[b64(c) for c in v])) for v in _cube],
        ),
        recs(
            "PRIM",
            *[
                tags(
                    tg("OB3D_Parent", parent=0),
                    tg("PRIM_Points", points=list(f)),
                    tg("PRIM_PolySmoothing", smoothing=0),
                )
                for f in _faces
            ],
        ),
        recs(
            "ATTR",
            tags(
                tg("OB3D_Name", name="oak"),
                tg("ATTR_Diffuse", diffuse=[b32(0.6), b32(0.4), b32(0.2)]),
                tg("ATTR_SpecHighLight", specularpercent=b32(0.2), roughness=b32(0.5)),
            ),
            tags(tg("OB3D_Name", name="lamp"), tg("ATTR_LightIntensity", intensity=b32(1.5))),
        ),
        recs(
            "TXTR",
            {
                "name": "oak grain",
                "tags": [
                    tg("TXTR_Default", attindex=0),
                    tg("TXTR_Wood", ringscale=b32(0.1), lightcolour=0, darkcolour=0),
                ],
            },
        ),
        {"id": "BACK", "tags": [tg("BACK_SkyTexture", texindex=0)]},
        recs(
            "OBSV",
            tags(
                tg("OBSV_ObserverHierarchy", index=2),
                tg("OBSV_TargetHierarchy", index=0),
                tg("OBSV_FocalLength", FocalLength=b32(50)),
                tg("OBSV_FieldofView", fieldofview=b32(40)),
            ),
        ),
    ),
    "a realistic scene: an object hierarchy with a lamp and a camera, vertices, polygons, attributes, a texture, "
    "a background, keyframes in seconds and a view",
)

# ------------------------------------------------------------------ invalid OB3D-JSON for writers (bad-model)
_vert = '{"format":"OB3D-JSON/1","chunks":[\n{"id":"VERT","records":[\n{"tags":[%s]}\n]}\n]}\n'
INVALID_JSON: dict[str, tuple[str, str]] = {
    "json-context-mismatch": (
        '{"format":"OB3D-JSON/1","chunks":[\n{"id":"ATTR","records":[\n'
        '{"tags":[{"tag":"ATTR_ColourSize","cols":2},{"tag":"ATTR_Diffuse","diffuse":["00000000"]}]}'
        "\n]}\n]}\n",
        "ATTR_Diffuse holds 1 value where ATTR_ColourSize says 2 (R18)",
    ),
    "json-wrong-float-token": (
        _vert % '{"tag":"VERT_Position","position":["3ff0000000000000","0","0"]}',
        "a double's token where PREF leaves COORFLOAT at IEEESINGLE (R6)",
    ),
    "json-unknown-tag": (_vert % '{"tag":"VERT_Colour","rgb":[]}', "a tag the schema does not define"),
    "json-second-pref": (
        '{"format":"OB3D-JSON/1","chunks":[\n{"id":"PREF","Prefs":""},\n{"id":"PREF","Prefs":""}\n]}\n',
        "two PREF chunks (R4)",
    ),
    "json-pref-without-newline": (
        '{"format":"OB3D-JSON/1","chunks":[\n{"id":"PREF","Prefs":"A=1"}\n]}\n',
        "PREF text must end in a newline (R12)",
    ),
}


# the cases the HTML reference shows decoded (ob3d docs): PREF's variants, ATTR with
# ATTR_ColourSize, CHARSTRING floats, the single BACK chunk and a HIER with keyframes
REFERENCE_EXAMPLES = ("pref-doubles", "attfloat-charstring", "attr", "back", "hier")


# ------------------------------------------------------------------ after a revision
# The cases above are typed from the structs of the source text's revision
# (REVISION).  A later revision that changes some of those bytes (a breaking
# change, which `ob3d schema diff` names) makes them files of the old
# revision, not of the schema in hand: the construct oracle, which reads the
# schema, says which, and they are left out of every codec's tests and the
# corpus, each named in LEFT_OUT with why.  For the source's own revision
# every case must read as written, and a test says so.
REVISION = 1
LEFT_OUT: dict[str, str] = {}
WRITTEN = dict(VALID)  # every valid case as written, whatever the schema in hand reads


def left_out(schema: Schema) -> dict[str, str]:
    """The cases ``schema`` reads otherwise than written (none for REVISION
    itself), each with why."""
    from .oracle import Oracle, OracleError

    if schema.info.revision == REVISION:
        return {}
    oracle = Oracle(schema)
    out: dict[str, str] = {}
    for name, (data, expected, _) in VALID.items():
        try:
            same, why = oracle.decode(data) == expected, "it decodes to other values"
        except OracleError as exc:
            same, why = False, str(exc).splitlines()[0]
        if not same:
            out[name] = f"revision {schema.info.revision} reads this revision {REVISION} file otherwise: {why}"
    for name, (data, _, _) in INVALID.items():
        try:
            oracle.decode(data)
        except OracleError:
            continue
        out[name] = f"revision {schema.info.revision} reads this file revision {REVISION} refuses"
    return out


def _leave_out() -> None:
    from ob3dgen.paths import DEFAULT_SCHEMA
    from ob3dgen.schema.loader import load_schema

    LEFT_OUT.update(left_out(load_schema(DEFAULT_SCHEMA, "schema/ob3d.yaml")))
    for name in LEFT_OUT:
        VALID.pop(name, None)
        INVALID.pop(name, None)


_leave_out()
