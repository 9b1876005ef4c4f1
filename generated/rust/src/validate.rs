// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
//! `validate()`: the meaning-level findings of a decoded document
//! (docs/validate.md). The tables are OB3D's rules, written from the
//! schema (generator/ob3dgen/ir/checks.py); the walker below reports every
//! record, tag, index value and keyframe time to the runtime (check.rs), the
//! same algorithm as the Python and C codecs', so all three report the same
//! findings in the same order.

use crate::check::{Checker, Finding, Points, Shape, Site, Tables};
use crate::codec::{settings_of, Settings};
use crate::model::*;
use crate::stream::{chunk_size, record_size};

static TABLES: Tables = Tables {
    texts: &[
        ["error", "R23 presence", "{chunk} needs {article} {need} chunk in the file"],
        ["warning", "R4a repeated", "a second {chunk} chunk: its records continue the first's for indexing"],
        ["warning", "R19 tag list", "{tag} is not in {chunk}'s tag list"],
        ["error", "R23 order", "{tag} needs {before} before it in its record"],
        ["error", "R21 keyframes", "{tag} is not a number"],
        ["error", "R21 keyframes", "{tag} is earlier than the {tag} before it: time goes backwards"],
        [
            "error",
            "R23 spline points",
            "{what} has {count}, but a cubic spline on basis {basis} has {minimum} + n*{step}",
        ],
        ["error", "R22 index", "{what} is {value}, but the file has no {chunk} chunk"],
        ["error", "R22 index", "{what} is {value}, but {chunk} has 1 record"],
        ["error", "R22 index", "{what} is {value}, but {chunk} has {count} records"],
        ["error", "R22 index", "{what} is {value}, but no {chunk} record has {key} {value}"],
        ["error", "R22 cycle", "{what} makes a loop of {chunk} records: {chain}"],
        [
            "error",
            "R38 divisor",
            "{variable}={value} cannot divide {floatkind}'s integer variants: it must be a positive number",
        ],
    ],
    element: "{what}[{k}]",
    chain_step: " -> ",
    line: "{severity} {rule} at offset {offset}: {path}: {message}",
    sites: &[
        Site { what: "EDGE points", field: "points", target: Some(4), key: None, key_name: "", reserved: &[] },
        Site { what: "SPLN points", field: "points", target: Some(4), key: None, key_name: "", reserved: &[] },
        Site { what: "OB3D_Parent parent", field: "parent", target: Some(8), key: None, key_name: "", reserved: &[] },
        Site { what: "OB3D_Clone clone", field: "clone", target: None, key: None, key_name: "", reserved: &[] },
        Site {
            what: "OB3D_RelSurf relsurf",
            field: "relsurf",
            target: Some(7),
            key: None,
            key_name: "",
            reserved: &[],
        },
        Site {
            what: "OB3D_Texture texture",
            field: "texture",
            target: Some(10),
            key: None,
            key_name: "",
            reserved: &[],
        },
        Site {
            what: "SPLN_Basis basisnum",
            field: "basisnum",
            target: Some(2),
            key: Some(0),
            key_name: "basisnum",
            reserved: &[0, 1, 2],
        },
        Site {
            what: "SPLN_TrimSurf trimsurf",
            field: "trimsurf",
            target: Some(7),
            key: None,
            key_name: "",
            reserved: &[],
        },
        Site { what: "PRIM_Points points", field: "points", target: Some(4), key: None, key_name: "", reserved: &[] },
        Site {
            what: "PRIM_SurfBasis ubasis",
            field: "ubasis",
            target: Some(2),
            key: Some(0),
            key_name: "basisnum",
            reserved: &[0, 1, 2],
        },
        Site {
            what: "PRIM_SurfBasis vbasis",
            field: "vbasis",
            target: Some(2),
            key: Some(0),
            key_name: "basisnum",
            reserved: &[0, 1, 2],
        },
        Site {
            what: "PRIM_Prism hierindex",
            field: "hierindex",
            target: Some(8),
            key: None,
            key_name: "",
            reserved: &[],
        },
        Site {
            what: "OBSV_ObserverHierarchy index",
            field: "index",
            target: Some(8),
            key: None,
            key_name: "",
            reserved: &[],
        },
        Site {
            what: "OBSV_TargetHierarchy index",
            field: "index",
            target: Some(8),
            key: None,
            key_name: "",
            reserved: &[],
        },
        Site {
            what: "BACK_GroundTexture texindex",
            field: "texindex",
            target: Some(10),
            key: None,
            key_name: "",
            reserved: &[],
        },
        Site {
            what: "BACK_SkyTexture texindex",
            field: "texindex",
            target: Some(10),
            key: None,
            key_name: "",
            reserved: &[],
        },
        Site {
            what: "BACK_EnviroTexture texindex",
            field: "texindex",
            target: Some(10),
            key: None,
            key_name: "",
            reserved: &[],
        },
        Site {
            what: "TXTR_Default attindex",
            field: "attindex",
            target: Some(9),
            key: None,
            key_name: "",
            reserved: &[],
        },
        Site { what: "TXTR_Checker att", field: "att", target: Some(9), key: None, key_name: "", reserved: &[] },
        Site { what: "TXTR_Gradient att", field: "att", target: Some(9), key: None, key_name: "", reserved: &[] },
        Site {
            what: "TXTR_Brick attindex",
            field: "attindex",
            target: Some(9),
            key: None,
            key_name: "",
            reserved: &[],
        },
        Site {
            what: "TXTR_Wood lightcolour",
            field: "lightcolour",
            target: Some(9),
            key: None,
            key_name: "",
            reserved: &[],
        },
        Site {
            what: "TXTR_Wood darkcolour",
            field: "darkcolour",
            target: Some(9),
            key: None,
            key_name: "",
            reserved: &[],
        },
    ],
    chunk_names: &[
        "PREF", "MACR", "SBAS", "TRGB", "VERT", "EDGE", "SPLN", "PRIM", "HIER", "ATTR", "TXTR", "BACK", "OBSV", "DISP",
    ],
    counted: &[false, true, true, true, true, true, true, true, true, true, true, false, true, true],
    count_size: &[0, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 0, 4, 4],
    tags_last: &[false, false, false, false, true, true, true, true, true, true, true, true, true, true],
    tags_field: &["", "", "", "", "tags", "tags", "tags", "tags", "tags", "tags", "tags", "tags", "tags", "tags"],
    requires: &[&[], &[], &[], &[], &[], &[4], &[4], &[], &[], &[], &[9], &[], &[], &[]],
    tag_names: &[
        "OB3D_Name",
        "OB3D_Parent",
        "OB3D_Clone",
        "OB3D_RelSurf",
        "OB3D_TimeStamp",
        "OB3D_Cycle",
        "OB3D_Interpolation",
        "OB3D_Texture",
        "OB3D_Script",
        "VERT_Position",
        "VERT_Velocity",
        "SPLN_Basis",
        "SPLN_NURB_Order",
        "SPLN_TrimSurf",
        "SPLN_NURBKnots",
        "SPLN_NURBWeights",
        "PRIM_Points",
        "PRIM_PolySmoothing",
        "PRIM_SurfBasis",
        "PRIM_NURBOrder",
        "PRIM_Contours",
        "PRIM_NURBKnots",
        "PRIM_NURBWeights",
        "PRIM_TextureSpace",
        "PRIM_RectangularSolid",
        "PRIM_Ellipsoid",
        "PRIM_Prism",
        "PRIM_SurfaceRevolution",
        "PRIM_SemiInfiniteSpace",
        "PRIM_RiSphere",
        "PRIM_RiCone",
        "PRIM_RiDisk",
        "PRIM_RiCylinder",
        "PRIM_Hyperboloid",
        "PRIM_RiParaboloid",
        "PRIM_RiTorus",
        "HIER_Type",
        "HIER_CustomTypeName",
        "HIER_HierStatus",
        "HIER_BoundingBox",
        "HIER_LampType",
        "HIER_Size",
        "HIER_Shear",
        "HIER_LocalOrigin",
        "HIER_Velocity",
        "HIER_Axes",
        "HIER_YPRAngles",
        "HIER_XYZAngles",
        "HIER_Translate",
        "HIER_RelYPRAngles",
        "HIER_RelXYZAngles",
        "OBSV_ObserverHierarchy",
        "OBSV_TargetHierarchy",
        "OBSV_Observer",
        "OBSV_Target",
        "OBSV_Distance",
        "OBSV_Orientation",
        "OBSV_Tilt",
        "OBSV_FieldofView",
        "OBSV_RecordingMedium",
        "OBSV_FocalLength",
        "OBSV_Aperture",
        "OBSV_StopNumber",
        "OBSV_ShutterSpeed",
        "OBSV_Separation",
        "DISP_WindowParms",
        "DISP_ViewStatus",
        "DISP_FrameRate",
        "BACK_GroundTexture",
        "BACK_SkyTexture",
        "BACK_EnviroTexture",
        "ATTR_ColourSize",
        "ATTR_Diffuse",
        "ATTR_Reflect",
        "ATTR_Transmit",
        "ATTR_Ambient",
        "ATTR_Illumin",
        "ATTR_Opacity",
        "ATTR_IndexRefract",
        "ATTR_SpecHighLight",
        "ATTR_PhongHighLight",
        "ATTR_HighlightColour",
        "ATTR_LightIntensity",
        "ATTR_LightDirection",
        "ATTR_ConeLight",
        "ATTR_AreaLight",
        "ATTR_Fog",
        "ATTR_DepthCue",
        "ATTR_EnvironIllumin",
        "ATTR_EnvIndexRefract",
        "TXTR_Default",
        "TXTR_RenderType",
        "TXTR_Space",
        "TXTR_BoundingBox",
        "TXTR_Center",
        "TXTR_BitMap",
        "TXTR_Checker",
        "TXTR_Gradient",
        "TXTR_Brick",
        "TXTR_Wood",
        "TXTR_Wave",
        "TXTR_BumpMap",
    ],
    // a bit per chunk (its index above) whose tag list holds the tag (R19)
    allowed: &[
        0x700, 0x190, 0x110, 0x10, 0x1790, 0x1790, 0x1790, 0x500, 0x590, 0x10, 0x10, 0x40, 0x40, 0x40, 0x40, 0x40,
        0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80, 0x80,
        0x80, 0x80, 0x100, 0x100, 0x100, 0x100, 0x100, 0x100, 0x100, 0x100, 0x100, 0x100, 0x100, 0x100, 0x100, 0x100,
        0x100, 0x1000, 0x1000, 0x3000, 0x3000, 0x3000, 0x3000, 0x3000, 0x3000, 0x3000, 0x3000, 0x3000, 0x3000, 0x3000,
        0x3000, 0x2000, 0x2000, 0x2000, 0x800, 0x800, 0x800, 0x200, 0x200, 0x200, 0x200, 0x200, 0x200, 0x200, 0x200,
        0x200, 0x200, 0x200, 0x200, 0x200, 0x200, 0x200, 0x200, 0x200, 0x200, 0x200, 0x400, 0x400, 0x400, 0x400, 0x400,
        0x400, 0x400, 0x400, 0x400, 0x400, 0x400, 0x400,
    ],
    requires_before: &[
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        None,
        Some(95),
    ],
    key_count: 1,
    points: &[Points { what: "SPLN points", field: "points", minimum: 4, steps: &[(0, 3), (1, 1), (2, 1)] }],
    divisors: &[("TIMEBASE", "TIMEFLOAT"), ("ATTBASE", "ATTFLOAT")],
};

struct Doc<'a> {
    doc: &'a Document,
    settings: Settings,
}

fn chunk_index(chunk: &Chunk) -> Option<usize> {
    match chunk {
        Chunk::Pref(_) => Some(0),
        Chunk::Macr(_) => Some(1),
        Chunk::Sbas(_) => Some(2),
        Chunk::Trgb(_) => Some(3),
        Chunk::Vert(_) => Some(4),
        Chunk::Edge(_) => Some(5),
        Chunk::Spln(_) => Some(6),
        Chunk::Prim(_) => Some(7),
        Chunk::Hier(_) => Some(8),
        Chunk::Attr(_) => Some(9),
        Chunk::Txtr(_) => Some(10),
        Chunk::Back(_) => Some(11),
        Chunk::Obsv(_) => Some(12),
        Chunk::Disp(_) => Some(13),
        _ => None,
    }
}

impl Shape for Doc<'_> {
    fn record_count(&self, ci: usize) -> u64 {
        match &self.doc.chunks[ci] {
            Chunk::Macr(c) => c.records.len() as u64,
            Chunk::Sbas(c) => c.records.len() as u64,
            Chunk::Trgb(c) => c.records.len() as u64,
            Chunk::Vert(c) => c.records.len() as u64,
            Chunk::Edge(c) => c.records.len() as u64,
            Chunk::Spln(c) => c.records.len() as u64,
            Chunk::Prim(c) => c.records.len() as u64,
            Chunk::Hier(c) => c.records.len() as u64,
            Chunk::Attr(c) => c.records.len() as u64,
            Chunk::Txtr(c) => c.records.len() as u64,
            Chunk::Obsv(c) => c.records.len() as u64,
            Chunk::Disp(c) => c.records.len() as u64,
            _ => 0,
        }
    }

    fn size(&self, ci: usize, ri: Option<usize>, cut: Option<usize>) -> u64 {
        let chunk = &self.doc.chunks[ci];
        let sized = match (chunk, ri) {
            (Chunk::Macr(c), Some(ri)) => {
                let record = c.records[ri].clone();
                record_size(&Record::Macr(record), &self.settings)
            }
            (Chunk::Sbas(c), Some(ri)) => {
                let record = c.records[ri].clone();
                record_size(&Record::Sbas(record), &self.settings)
            }
            (Chunk::Trgb(c), Some(ri)) => {
                let record = c.records[ri].clone();
                record_size(&Record::Trgb(record), &self.settings)
            }
            (Chunk::Vert(c), Some(ri)) => {
                let mut record = c.records[ri].clone();
                if let Some(cut) = cut {
                    record.tags.truncate(cut);
                }
                record_size(&Record::Vert(record), &self.settings)
            }
            (Chunk::Edge(c), Some(ri)) => {
                let mut record = c.records[ri].clone();
                if let Some(cut) = cut {
                    record.tags.truncate(cut);
                }
                record_size(&Record::Edge(record), &self.settings)
            }
            (Chunk::Spln(c), Some(ri)) => {
                let mut record = c.records[ri].clone();
                if let Some(cut) = cut {
                    record.tags.truncate(cut);
                }
                record_size(&Record::Spln(record), &self.settings)
            }
            (Chunk::Prim(c), Some(ri)) => {
                let mut record = c.records[ri].clone();
                if let Some(cut) = cut {
                    record.tags.truncate(cut);
                }
                record_size(&Record::Prim(record), &self.settings)
            }
            (Chunk::Hier(c), Some(ri)) => {
                let mut record = c.records[ri].clone();
                if let Some(cut) = cut {
                    record.tags.truncate(cut);
                }
                record_size(&Record::Hier(record), &self.settings)
            }
            (Chunk::Attr(c), Some(ri)) => {
                let mut record = c.records[ri].clone();
                if let Some(cut) = cut {
                    record.tags.truncate(cut);
                }
                record_size(&Record::Attr(record), &self.settings)
            }
            (Chunk::Txtr(c), Some(ri)) => {
                let mut record = c.records[ri].clone();
                if let Some(cut) = cut {
                    record.tags.truncate(cut);
                }
                record_size(&Record::Txtr(record), &self.settings)
            }
            (Chunk::Back(c), None) if cut.is_some() => {
                let mut content = c.clone();
                content.tags.truncate(cut.unwrap_or(0));
                chunk_size(&Chunk::Back(content), &self.settings)
            }
            (Chunk::Obsv(c), Some(ri)) => {
                let mut record = c.records[ri].clone();
                if let Some(cut) = cut {
                    record.tags.truncate(cut);
                }
                record_size(&Record::Obsv(record), &self.settings)
            }
            (Chunk::Disp(c), Some(ri)) => {
                let mut record = c.records[ri].clone();
                if let Some(cut) = cut {
                    record.tags.truncate(cut);
                }
                record_size(&Record::Disp(record), &self.settings)
            }
            _ => chunk_size(chunk, &self.settings),
        };
        sized.unwrap_or(0) // a decoded document encodes: its sizes are known
    }
}

fn tag_index(tag: &Tag) -> usize {
    match tag {
        Tag::Ob3dName(_) => 0,
        Tag::Ob3dParent(_) => 1,
        Tag::Ob3dClone(_) => 2,
        Tag::Ob3dRelSurf(_) => 3,
        Tag::Ob3dTimeStamp(_) => 4,
        Tag::Ob3dCycle(_) => 5,
        Tag::Ob3dInterpolation(_) => 6,
        Tag::Ob3dTexture(_) => 7,
        Tag::Ob3dScript(_) => 8,
        Tag::VertPosition(_) => 9,
        Tag::VertVelocity(_) => 10,
        Tag::SplnBasis(_) => 11,
        Tag::SplnNurbOrder(_) => 12,
        Tag::SplnTrimSurf(_) => 13,
        Tag::SplnNurbKnots(_) => 14,
        Tag::SplnNurbWeights(_) => 15,
        Tag::PrimPoints(_) => 16,
        Tag::PrimPolySmoothing(_) => 17,
        Tag::PrimSurfBasis(_) => 18,
        Tag::PrimNurbOrder(_) => 19,
        Tag::PrimContours(_) => 20,
        Tag::PrimNurbKnots(_) => 21,
        Tag::PrimNurbWeights(_) => 22,
        Tag::PrimTextureSpace(_) => 23,
        Tag::PrimRectangularSolid => 24,
        Tag::PrimEllipsoid => 25,
        Tag::PrimPrism(_) => 26,
        Tag::PrimSurfaceRevolution(_) => 27,
        Tag::PrimSemiInfiniteSpace(_) => 28,
        Tag::PrimRiSphere(_) => 29,
        Tag::PrimRiCone(_) => 30,
        Tag::PrimRiDisk(_) => 31,
        Tag::PrimRiCylinder(_) => 32,
        Tag::PrimHyperboloid(_) => 33,
        Tag::PrimRiParaboloid(_) => 34,
        Tag::PrimRiTorus(_) => 35,
        Tag::HierType(_) => 36,
        Tag::HierCustomTypeName(_) => 37,
        Tag::HierHierStatus(_) => 38,
        Tag::HierBoundingBox(_) => 39,
        Tag::HierLampType(_) => 40,
        Tag::HierSize(_) => 41,
        Tag::HierShear(_) => 42,
        Tag::HierLocalOrigin(_) => 43,
        Tag::HierVelocity(_) => 44,
        Tag::HierAxes(_) => 45,
        Tag::HierYprAngles(_) => 46,
        Tag::HierXyzAngles(_) => 47,
        Tag::HierTranslate(_) => 48,
        Tag::HierRelYprAngles(_) => 49,
        Tag::HierRelXyzAngles(_) => 50,
        Tag::ObsvObserverHierarchy(_) => 51,
        Tag::ObsvTargetHierarchy(_) => 52,
        Tag::ObsvObserver(_) => 53,
        Tag::ObsvTarget(_) => 54,
        Tag::ObsvDistance(_) => 55,
        Tag::ObsvOrientation(_) => 56,
        Tag::ObsvTilt(_) => 57,
        Tag::ObsvFieldOfView(_) => 58,
        Tag::ObsvRecordingMedium(_) => 59,
        Tag::ObsvFocalLength(_) => 60,
        Tag::ObsvAperture(_) => 61,
        Tag::ObsvStopNumber(_) => 62,
        Tag::ObsvShutterSpeed(_) => 63,
        Tag::ObsvSeparation(_) => 64,
        Tag::DispWindowParms(_) => 65,
        Tag::DispViewStatus(_) => 66,
        Tag::DispFrameRate(_) => 67,
        Tag::BackGroundTexture(_) => 68,
        Tag::BackSkyTexture(_) => 69,
        Tag::BackEnviroTexture(_) => 70,
        Tag::AttrColourSize(_) => 71,
        Tag::AttrDiffuse(_) => 72,
        Tag::AttrReflect(_) => 73,
        Tag::AttrTransmit(_) => 74,
        Tag::AttrAmbient(_) => 75,
        Tag::AttrIllumin(_) => 76,
        Tag::AttrOpacity(_) => 77,
        Tag::AttrIndexRefract(_) => 78,
        Tag::AttrSpecHighLight(_) => 79,
        Tag::AttrPhongHighLight(_) => 80,
        Tag::AttrHighlightColour(_) => 81,
        Tag::AttrLightIntensity(_) => 82,
        Tag::AttrLightDirection(_) => 83,
        Tag::AttrConeLight(_) => 84,
        Tag::AttrAreaLight(_) => 85,
        Tag::AttrFog(_) => 86,
        Tag::AttrDepthCue(_) => 87,
        Tag::AttrEnvironIllumin(_) => 88,
        Tag::AttrEnvIndexRefract(_) => 89,
        Tag::TxtrDefault(_) => 90,
        Tag::TxtrRenderType(_) => 91,
        Tag::TxtrSpace(_) => 92,
        Tag::TxtrBoundingBox(_) => 93,
        Tag::TxtrCenter(_) => 94,
        Tag::TxtrBitMap(_) => 95,
        Tag::TxtrChecker(_) => 96,
        Tag::TxtrGradient(_) => 97,
        Tag::TxtrBrick(_) => 98,
        Tag::TxtrWood(_) => 99,
        Tag::TxtrWave(_) => 100,
        Tag::TxtrBumpMap(_) => 101,
    }
}

fn walk_tags(v: &mut Checker, tags: &[Tag]) {
    for (ti, tag) in tags.iter().enumerate() {
        let index = tag_index(tag);
        v.tag(ti, index);
        if let Tag::Ob3dParent(x) = tag {
            v.value(2, Some(ti), None, u64::from(x.parent));
        } else if let Tag::Ob3dClone(x) = tag {
            v.value(3, Some(ti), None, u64::from(x.clone));
        } else if let Tag::Ob3dRelSurf(x) = tag {
            v.value(4, Some(ti), None, u64::from(x.relsurf));
        } else if let Tag::Ob3dTimeStamp(x) = tag {
            v.time(ti, index, x.timestamp.value());
        } else if let Tag::Ob3dTexture(x) = tag {
            v.value(5, Some(ti), None, u64::from(x.texture));
        } else if let Tag::SplnBasis(x) = tag {
            v.value(6, Some(ti), None, u64::from(x.basisnum.0));
        } else if let Tag::SplnTrimSurf(x) = tag {
            v.value(7, Some(ti), None, u64::from(x.trimsurf));
        } else if let Tag::PrimPoints(x) = tag {
            for (k, x) in x.points.iter().enumerate() {
                v.value(8, Some(ti), Some(k), u64::from(*x));
            }
        } else if let Tag::PrimSurfBasis(x) = tag {
            v.value(9, Some(ti), None, u64::from(x.ubasis.0));
            v.value(10, Some(ti), None, u64::from(x.vbasis.0));
        } else if let Tag::PrimPrism(x) = tag {
            v.value(11, Some(ti), None, u64::from(x.hierindex));
        } else if let Tag::ObsvObserverHierarchy(x) = tag {
            v.value(12, Some(ti), None, u64::from(x.index));
        } else if let Tag::ObsvTargetHierarchy(x) = tag {
            v.value(13, Some(ti), None, u64::from(x.index));
        } else if let Tag::BackGroundTexture(x) = tag {
            v.value(14, Some(ti), None, u64::from(x.texindex));
        } else if let Tag::BackSkyTexture(x) = tag {
            v.value(15, Some(ti), None, u64::from(x.texindex));
        } else if let Tag::BackEnviroTexture(x) = tag {
            v.value(16, Some(ti), None, u64::from(x.texindex));
        } else if let Tag::TxtrDefault(x) = tag {
            v.value(17, Some(ti), None, u64::from(x.attindex));
        } else if let Tag::TxtrChecker(x) = tag {
            for (k, x) in x.att.iter().enumerate() {
                v.value(18, Some(ti), Some(k), u64::from(*x));
            }
        } else if let Tag::TxtrGradient(x) = tag {
            for (k, x) in x.att.iter().enumerate() {
                v.value(19, Some(ti), Some(k), u64::from(*x));
            }
        } else if let Tag::TxtrBrick(x) = tag {
            for (k, x) in x.attindex.iter().enumerate() {
                v.value(20, Some(ti), Some(k), u64::from(*x));
            }
        } else if let Tag::TxtrWood(x) = tag {
            v.value(21, Some(ti), None, u64::from(x.lightcolour));
            v.value(22, Some(ti), None, u64::from(x.darkcolour));
        }
    }
}

fn walk(v: &mut Checker, doc: &Document) {
    for (ci, chunk) in doc.chunks.iter().enumerate() {
        match chunk {
            Chunk::Pref(x) => {
                v.record(ci, None);
                let _ = x;
            }
            Chunk::Macr(c) => {
                for (ri, x) in c.records.iter().enumerate() {
                    v.record(ci, Some(ri));
                    let _ = x;
                }
            }
            Chunk::Sbas(c) => {
                for (ri, x) in c.records.iter().enumerate() {
                    v.record(ci, Some(ri));
                    let _ = x;
                }
            }
            Chunk::Trgb(c) => {
                for (ri, x) in c.records.iter().enumerate() {
                    v.record(ci, Some(ri));
                    let _ = x;
                }
            }
            Chunk::Vert(c) => {
                for (ri, x) in c.records.iter().enumerate() {
                    v.record(ci, Some(ri));
                    walk_tags(v, &x.tags);
                }
            }
            Chunk::Edge(c) => {
                for (ri, x) in c.records.iter().enumerate() {
                    v.record(ci, Some(ri));
                    for (k, x) in x.points.iter().enumerate() {
                        v.value(0, None, Some(k), u64::from(*x));
                    }
                    walk_tags(v, &x.tags);
                }
            }
            Chunk::Spln(c) => {
                for (ri, x) in c.records.iter().enumerate() {
                    v.record(ci, Some(ri));
                    for (k, x) in x.points.iter().enumerate() {
                        v.value(1, None, Some(k), u64::from(*x));
                    }
                    walk_tags(v, &x.tags);
                    v.points(
                        0,
                        x.points.len() as u64,
                        x.tags.iter().find_map(|t| match t {
                            Tag::SplnBasis(b) => Some(u64::from(b.basisnum.0)),
                            _ => None,
                        }),
                    );
                }
            }
            Chunk::Prim(c) => {
                for (ri, x) in c.records.iter().enumerate() {
                    v.record(ci, Some(ri));
                    walk_tags(v, &x.tags);
                }
            }
            Chunk::Hier(c) => {
                for (ri, x) in c.records.iter().enumerate() {
                    v.record(ci, Some(ri));
                    walk_tags(v, &x.tags);
                }
            }
            Chunk::Attr(c) => {
                for (ri, x) in c.records.iter().enumerate() {
                    v.record(ci, Some(ri));
                    walk_tags(v, &x.tags);
                }
            }
            Chunk::Txtr(c) => {
                for (ri, x) in c.records.iter().enumerate() {
                    v.record(ci, Some(ri));
                    walk_tags(v, &x.tags);
                }
            }
            Chunk::Back(x) => {
                v.record(ci, None);
                walk_tags(v, &x.tags);
            }
            Chunk::Obsv(c) => {
                for (ri, x) in c.records.iter().enumerate() {
                    v.record(ci, Some(ri));
                    walk_tags(v, &x.tags);
                }
            }
            Chunk::Disp(c) => {
                for (ri, x) in c.records.iter().enumerate() {
                    v.record(ci, Some(ri));
                    walk_tags(v, &x.tags);
                }
            }
            _ => {}
        }
    }
}

/// The values of the key fields some index names (SBAS basisnum and the like), gathered first.
fn gather_keys(v: &mut Checker, doc: &Document) {
    for chunk in &doc.chunks {
        if let Chunk::Sbas(c) = chunk {
            for record in &c.records {
                v.key(0, u64::from(record.basisnum.0));
                v.step(0, u64::from(record.basisnum.0), u64::from(record.step));
            }
        }
    }
}

/// The findings of a decoded document, sorted by offset: each has a severity
/// ("error" or "warning"), its rule, the byte offset and OB3D-JSON path of
/// the tag, record or chunk it concerns, and a message; `to_string()` is its
/// line, the same in every codec.
///
/// ```
/// let doc = ob3d::Document::default();
/// assert!(ob3d::validate(&doc).is_empty());
/// ```
pub fn validate(doc: &Document) -> Vec<Finding> {
    let settings = settings_of(doc).unwrap_or_default(); // a decoded document's PREF is good
    let shape = Doc { doc, settings };
    let kinds = doc.chunks.iter().map(chunk_index).collect();
    let mut v = Checker::new(&TABLES, &shape, kinds);
    gather_keys(&mut v, doc);
    v.chunk_rules();
    // a second PREF chunk does not decode: the first is the one
    if let Some((ci, prefs)) = doc.chunks.iter().enumerate().find_map(|(ci, c)| match c {
        Chunk::Pref(pref) => Some((ci, &pref.prefs)),
        _ => None,
    }) {
        v.divisors(ci, prefs);
    }
    walk(&mut v, doc);
    v.finish()
}
