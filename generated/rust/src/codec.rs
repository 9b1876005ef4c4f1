// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
//! Decode and encode FORM OB3D files.
//!
//! The decoder follows R27: the FORM header, then a walk over every chunk
//! header, then the PREF chunk (whose settings size every float, R4), then
//! each chunk's content in file order.  Every count is checked against the
//! bytes left in its chunk before anything is allocated (R28).

use crate::container::{Container, Decoder, FileDecoders};
use crate::errors::Category;
use crate::messages;
use crate::model::*;
use crate::runtime::{
    fail, line_count, pref_lookup, put_count, show_value, write_floats, Encoding, Error, Latin1, Problem, Reader,
    SmallList,
};

/// Decoding options.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Options {
    /// Keep chunks whose content cannot be read as raw chunks, with a warning (R17).
    pub lenient: bool,
}

/// The encoding of every float kind, from the PREF chunk (R4, R6).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Settings {
    /// COORFLOAT: Coordinates: positions, sizes, vectors and weights.
    pub coorfloat: Encoding,
    /// TIMEFLOAT: Times, in TIMEUNITS; integer variants are divided by TIMEBASE.
    pub timefloat: Encoding,
    /// ATTFLOAT: Attribute values such as colour components; integer variants are divided
    /// by ATTBASE.
    pub attfloat: Encoding,
    /// FLOAT: Every other real number: angles, distances, knots, factors.
    pub float: Encoding,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            coorfloat: Encoding::IeeeSingle,
            timefloat: Encoding::IeeeSingle,
            attfloat: Encoding::IeeeSingle,
            float: Encoding::IeeeSingle,
        }
    }
}

fn pick_variant(
    text: &Latin1,
    var: &str,
    table: &[(&str, Encoding)],
    allowed: &str,
    out: &mut Encoding,
) -> Result<(), (String, usize)> {
    if let Some((value, line)) = pref_lookup(text, var) {
        match table.iter().find(|(name, _)| name.as_bytes() == value.as_slice()) {
            Some((_, enc)) => *out = *enc,
            None => return Err((messages::pref_variant_text(var, &show_value(&value), allowed), line)),
        }
    }
    Ok(())
}

impl Settings {
    /// The settings of a PREF text; Err with a message and the offending line's offset.
    pub fn from_text(text: &Latin1) -> Result<Settings, (String, usize)> {
        let mut s = Settings::default();
        pick_variant(
            text,
            "COORFLOAT",
            &[
                ("IEEESINGLE", Encoding::IeeeSingle),
                ("IEEEDOUBLE", Encoding::IeeeDouble),
                ("IEEEEXTENDED", Encoding::M68kExtended),
                ("CHARSTRING", Encoding::CharString),
            ],
            "IEEESINGLE, IEEEDOUBLE, IEEEEXTENDED, CHARSTRING",
            &mut s.coorfloat,
        )?;
        pick_variant(
            text,
            "TIMEFLOAT",
            &[
                ("IEEESINGLE", Encoding::IeeeSingle),
                ("CHARSTRING", Encoding::CharString),
                ("ULONGINT", Encoding::UInt32),
            ],
            "IEEESINGLE, CHARSTRING, ULONGINT",
            &mut s.timefloat,
        )?;
        pick_variant(
            text,
            "ATTFLOAT",
            &[
                ("IEEESINGLE", Encoding::IeeeSingle),
                ("CHARSTRING", Encoding::CharString),
                ("UBYTE", Encoding::UInt8),
                ("UWORDINT", Encoding::UInt16),
                ("ULONGINT", Encoding::UInt32),
            ],
            "IEEESINGLE, CHARSTRING, UBYTE, UWORDINT, ULONGINT",
            &mut s.attfloat,
        )?;
        pick_variant(
            text,
            "FLOAT",
            &[("IEEESINGLE", Encoding::IeeeSingle), ("CHARSTRING", Encoding::CharString)],
            "IEEESINGLE, CHARSTRING",
            &mut s.float,
        )?;
        Ok(s)
    }
}

/// The settings of a document's PREF chunk (defaults without one).
pub fn settings_of(doc: &Document) -> Result<Settings, Error> {
    let mut seen = false;
    let mut settings = Settings::default();
    for (k, chunk) in doc.chunks.iter().enumerate() {
        if let Chunk::Pref(c) = chunk {
            if seen {
                return Err(Problem::new("", messages::pref_second_text())
                    .within(&format!("/chunks/{k}"))
                    .into_error());
            }
            seen = true;
            settings = Settings::from_text(&c.prefs)
                .map_err(|(msg, _)| Problem::new("Prefs", msg).within(&format!("/chunks/{k}")).into_error())?;
        }
    }
    Ok(settings)
}

/// For the PREF chunk, its settings (or the problem with them, at its field); None for any other chunk.
pub(crate) fn pref_settings(chunk: &Chunk) -> Option<Result<Settings, Problem>> {
    match chunk {
        Chunk::Pref(c) => Some(Settings::from_text(&c.prefs).map_err(|(msg, _)| Problem::new("Prefs", msg))),
        _ => None,
    }
}

/// The FORM's ID and form type.
pub(crate) const CONTAINER: Container =
    Container { form_id: *b"FORM", form_type: *b"OB3D", pref_id: *b"PREF", pref_path: "/chunks/PREF" };

/// Record state (R18, R26): set by context tags, read by size rules.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct State {
    pub(crate) cols: u32,
    pub(crate) size: u32,
    pub(crate) prim_numpts: Option<u32>,
    pub(crate) spln_numpts: Option<u32>,
}

impl State {
    pub(crate) fn new() -> Self {
        State { cols: 3, size: 3, prim_numpts: None, spln_numpts: None }
    }
}

// ------------------------------------------------------------------ tag decoders

fn d_ob3d_name(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_namelen = r.u16("/tags/OB3D_Name/fields/0")?;
    let f_name = r.text(u64::from(f_namelen), "/tags/OB3D_Name/fields/1")?;
    Ok(Tag::Ob3dName(Ob3dName { name: f_name }))
}

fn d_ob3d_parent(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_parent = r.u32("/tags/OB3D_Parent/fields/0")?;
    Ok(Tag::Ob3dParent(Ob3dParent { parent: f_parent }))
}

fn d_ob3d_clone(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_clone = r.u32("/tags/OB3D_Clone/fields/0")?;
    Ok(Tag::Ob3dClone(Ob3dClone { clone: f_clone }))
}

fn d_ob3d_rel_surf(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_relsurf = r.u32("/tags/OB3D_RelSurf/fields/0")?;
    Ok(Tag::Ob3dRelSurf(Ob3dRelSurf { relsurf: f_relsurf }))
}

fn d_ob3d_time_stamp(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_timestamp = r.float(s.timefloat, "/tags/OB3D_TimeStamp/fields/0")?;
    Ok(Tag::Ob3dTimeStamp(Ob3dTimeStamp { timestamp: f_timestamp }))
}

fn d_ob3d_cycle(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_start = r.float(s.timefloat, "/tags/OB3D_Cycle/fields/0")?;
    let f_length = r.float(s.timefloat, "/tags/OB3D_Cycle/fields/1")?;
    Ok(Tag::Ob3dCycle(Ob3dCycle { start: f_start, length: f_length }))
}

fn d_ob3d_interpolation(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_status = Ob3dInterpolationFlags(r.u32("/tags/OB3D_Interpolation/fields/0")?);
    Ok(Tag::Ob3dInterpolation(Ob3dInterpolation { status: f_status }))
}

fn d_ob3d_texture(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_texture = r.u32("/tags/OB3D_Texture/fields/0")?;
    Ok(Tag::Ob3dTexture(Ob3dTexture { texture: f_texture }))
}

fn d_ob3d_script(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_namelen = r.u16("/tags/OB3D_Script/fields/0")?;
    let f_name = r.text(u64::from(f_namelen), "/tags/OB3D_Script/fields/1")?;
    Ok(Tag::Ob3dScript(Ob3dScript { name: f_name }))
}

fn d_vert_position(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_position = r.float_array::<3>(s.coorfloat, "/tags/VERT_Position/fields/0")?;
    Ok(Tag::VertPosition(VertPosition { position: f_position }))
}

fn d_vert_velocity(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_velocity = r.float_array::<3>(s.coorfloat, "/tags/VERT_Velocity/fields/0")?;
    Ok(Tag::VertVelocity(VertVelocity { velocity: f_velocity }))
}

fn d_spln_basis(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_basisnum = SbasBasisNumberEnum(r.u16("/tags/SPLN_Basis/fields/0")?);
    Ok(Tag::SplnBasis(SplnBasis { basisnum: f_basisnum }))
}

fn d_spln_nurb_order(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_order = r.u16("/tags/SPLN_NURB_Order/fields/0")?;
    Ok(Tag::SplnNurbOrder(SplnNurbOrder { order: f_order }))
}

fn d_spln_trim_surf(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_trimsurf = r.u32("/tags/SPLN_TrimSurf/fields/0")?;
    Ok(Tag::SplnTrimSurf(SplnTrimSurf { trimsurf: f_trimsurf }))
}

fn d_spln_nurb_knots(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_num = r.u16("/tags/SPLN_NURBKnots/fields/0")?;
    let n_f_knots = u64::from(f_num);
    r.check_count(n_f_knots, 2, "/tags/SPLN_NURBKnots/fields/1", "knots")?;
    let f_knots = r.floats(s.float, n_f_knots as u32, "/tags/SPLN_NURBKnots/fields/1")?;
    Ok(Tag::SplnNurbKnots(SplnNurbKnots { knots: f_knots }))
}

fn d_spln_nurb_weights(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_spln_numpts = match st.spln_numpts {
        Some(v) => u64::from(v),
        None => {
            return messages::state_unknown(
                Category::CountMismatch,
                r.pos,
                "/tags/SPLN_NURBWeights/fields/0",
                "SPLN_NURBWeights",
                "spln_numpts",
            )
        }
    };
    let n_f_weights = c_spln_numpts;
    r.check_count(n_f_weights, 2, "/tags/SPLN_NURBWeights/fields/0", "weights")?;
    let f_weights = r.floats(s.coorfloat, n_f_weights as u32, "/tags/SPLN_NURBWeights/fields/0")?;
    Ok(Tag::SplnNurbWeights(SplnNurbWeights { weights: f_weights }))
}

fn d_prim_points(r: &mut Reader<'_>, _s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let f_numpts = r.u32("/tags/PRIM_Points/fields/0")?;
    st.prim_numpts = Some(f_numpts);
    let n_f_points = u64::from(f_numpts);
    r.check_count(n_f_points, 4, "/tags/PRIM_Points/fields/1", "points")?;
    let f_points = r.int_list::<u32, 11>(n_f_points as u32, "/tags/PRIM_Points/fields/1")?;
    Ok(Tag::PrimPoints(PrimPoints { points: f_points }))
}

fn d_prim_poly_smoothing(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_smoothing = PrimPolySmoothingEnum(r.u16("/tags/PRIM_PolySmoothing/fields/0")?);
    Ok(Tag::PrimPolySmoothing(PrimPolySmoothing { smoothing: f_smoothing }))
}

fn d_prim_surf_basis(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_ubasis = SbasBasisNumberEnum(r.u16("/tags/PRIM_SurfBasis/fields/0")?);
    let f_vbasis = SbasBasisNumberEnum(r.u16("/tags/PRIM_SurfBasis/fields/1")?);
    Ok(Tag::PrimSurfBasis(PrimSurfBasis { ubasis: f_ubasis, vbasis: f_vbasis }))
}

fn d_prim_nurb_order(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_uorder = r.u16("/tags/PRIM_NURBOrder/fields/0")?;
    let f_vorder = r.u16("/tags/PRIM_NURBOrder/fields/1")?;
    Ok(Tag::PrimNurbOrder(PrimNurbOrder { uorder: f_uorder, vorder: f_vorder }))
}

fn d_prim_contours(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_ucon = r.u16("/tags/PRIM_Contours/fields/0")?;
    let f_vcon = r.u16("/tags/PRIM_Contours/fields/1")?;
    Ok(Tag::PrimContours(PrimContours { ucon: f_ucon, vcon: f_vcon }))
}

fn d_prim_nurb_knots(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_unum = r.u16("/tags/PRIM_NURBKnots/fields/0")?;
    let f_vnum = r.u16("/tags/PRIM_NURBKnots/fields/1")?;
    let n_f_uknots = u64::from(f_unum);
    r.check_count(n_f_uknots, 2, "/tags/PRIM_NURBKnots/fields/2", "uknots")?;
    let f_uknots = r.floats(s.float, n_f_uknots as u32, "/tags/PRIM_NURBKnots/fields/2")?;
    let n_f_vknots = u64::from(f_vnum);
    r.check_count(n_f_vknots, 2, "/tags/PRIM_NURBKnots/fields/3", "vknots")?;
    let f_vknots = r.floats(s.float, n_f_vknots as u32, "/tags/PRIM_NURBKnots/fields/3")?;
    Ok(Tag::PrimNurbKnots(PrimNurbKnots { uknots: f_uknots, vknots: f_vknots }))
}

fn d_prim_nurb_weights(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_prim_numpts = match st.prim_numpts {
        Some(v) => u64::from(v),
        None => {
            return messages::state_unknown(
                Category::CountMismatch,
                r.pos,
                "/tags/PRIM_NURBWeights/fields/0",
                "PRIM_NURBWeights",
                "prim_numpts",
            )
        }
    };
    let n_f_weights = c_prim_numpts;
    r.check_count(n_f_weights, 2, "/tags/PRIM_NURBWeights/fields/0", "weights")?;
    let f_weights = r.floats(s.coorfloat, n_f_weights as u32, "/tags/PRIM_NURBWeights/fields/0")?;
    Ok(Tag::PrimNurbWeights(PrimNurbWeights { weights: f_weights }))
}

fn d_prim_texture_space(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_umin = r.float(s.float, "/tags/PRIM_TextureSpace/fields/0")?;
    let f_vmin = r.float(s.float, "/tags/PRIM_TextureSpace/fields/1")?;
    let f_umax = r.float(s.float, "/tags/PRIM_TextureSpace/fields/2")?;
    let f_vmax = r.float(s.float, "/tags/PRIM_TextureSpace/fields/3")?;
    Ok(Tag::PrimTextureSpace(Box::new(PrimTextureSpace { umin: f_umin, vmin: f_vmin, umax: f_umax, vmax: f_vmax })))
}

fn d_prim_rectangular_solid(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let _ = r;
    Ok(Tag::PrimRectangularSolid)
}

fn d_prim_ellipsoid(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let _ = r;
    Ok(Tag::PrimEllipsoid)
}

fn d_prim_prism(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_hierindex = r.u32("/tags/PRIM_Prism/fields/0")?;
    Ok(Tag::PrimPrism(PrimPrism { hierindex: f_hierindex }))
}

fn d_prim_surface_revolution(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_axis = PrimRevolutionAxisEnum(r.u16("/tags/PRIM_SurfaceRevolution/fields/0")?);
    let f_anglerev = r.float(s.float, "/tags/PRIM_SurfaceRevolution/fields/1")?;
    Ok(Tag::PrimSurfaceRevolution(PrimSurfaceRevolution { axis: f_axis, anglerev: f_anglerev }))
}

fn d_prim_semi_infinite_space(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_vec_1 = r.float_array::<3>(s.coorfloat, "/tags/PRIM_SemiInfiniteSpace/fields/0")?;
    let f_vec_2 = r.float_array::<3>(s.coorfloat, "/tags/PRIM_SemiInfiniteSpace/fields/1")?;
    Ok(Tag::PrimSemiInfiniteSpace(Box::new(PrimSemiInfiniteSpace { vec_1: f_vec_1, vec_2: f_vec_2 })))
}

fn d_prim_ri_sphere(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_radius = r.float(s.coorfloat, "/tags/PRIM_RiSphere/fields/0")?;
    let f_zmin = r.float(s.coorfloat, "/tags/PRIM_RiSphere/fields/1")?;
    let f_zmax = r.float(s.coorfloat, "/tags/PRIM_RiSphere/fields/2")?;
    let f_thetamax = r.float(s.float, "/tags/PRIM_RiSphere/fields/3")?;
    Ok(Tag::PrimRiSphere(Box::new(PrimRiSphere { radius: f_radius, zmin: f_zmin, zmax: f_zmax, thetamax: f_thetamax })))
}

fn d_prim_ri_cone(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_radius = r.float(s.coorfloat, "/tags/PRIM_RiCone/fields/0")?;
    let f_height = r.float(s.coorfloat, "/tags/PRIM_RiCone/fields/1")?;
    let f_thetamax = r.float(s.float, "/tags/PRIM_RiCone/fields/2")?;
    Ok(Tag::PrimRiCone(PrimRiCone { radius: f_radius, height: f_height, thetamax: f_thetamax }))
}

fn d_prim_ri_disk(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_radius = r.float(s.coorfloat, "/tags/PRIM_RiDisk/fields/0")?;
    let f_height = r.float(s.coorfloat, "/tags/PRIM_RiDisk/fields/1")?;
    let f_thetamax = r.float(s.float, "/tags/PRIM_RiDisk/fields/2")?;
    Ok(Tag::PrimRiDisk(PrimRiDisk { radius: f_radius, height: f_height, thetamax: f_thetamax }))
}

fn d_prim_ri_cylinder(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_radius = r.float(s.coorfloat, "/tags/PRIM_RiCylinder/fields/0")?;
    let f_zmin = r.float(s.coorfloat, "/tags/PRIM_RiCylinder/fields/1")?;
    let f_zmax = r.float(s.coorfloat, "/tags/PRIM_RiCylinder/fields/2")?;
    let f_thetamax = r.float(s.float, "/tags/PRIM_RiCylinder/fields/3")?;
    Ok(Tag::PrimRiCylinder(Box::new(PrimRiCylinder {
        radius: f_radius,
        zmin: f_zmin,
        zmax: f_zmax,
        thetamax: f_thetamax,
    })))
}

fn d_prim_hyperboloid(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_point_1 = r.float_array::<3>(s.coorfloat, "/tags/PRIM_Hyperboloid/fields/0")?;
    let f_point_2 = r.float_array::<3>(s.coorfloat, "/tags/PRIM_Hyperboloid/fields/1")?;
    let f_thetamax = r.float(s.float, "/tags/PRIM_Hyperboloid/fields/2")?;
    Ok(Tag::PrimHyperboloid(Box::new(PrimHyperboloid { point_1: f_point_1, point_2: f_point_2, thetamax: f_thetamax })))
}

fn d_prim_ri_paraboloid(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_radiusmax = r.float(s.coorfloat, "/tags/PRIM_RiParaboloid/fields/0")?;
    let f_zmin = r.float(s.coorfloat, "/tags/PRIM_RiParaboloid/fields/1")?;
    let f_zmax = r.float(s.coorfloat, "/tags/PRIM_RiParaboloid/fields/2")?;
    let f_thetamax = r.float(s.float, "/tags/PRIM_RiParaboloid/fields/3")?;
    Ok(Tag::PrimRiParaboloid(Box::new(PrimRiParaboloid {
        radiusmax: f_radiusmax,
        zmin: f_zmin,
        zmax: f_zmax,
        thetamax: f_thetamax,
    })))
}

fn d_prim_ri_torus(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_majorrad = r.float(s.coorfloat, "/tags/PRIM_RiTorus/fields/0")?;
    let f_minorrad = r.float(s.coorfloat, "/tags/PRIM_RiTorus/fields/1")?;
    let f_phimin = r.float(s.coorfloat, "/tags/PRIM_RiTorus/fields/2")?;
    let f_phimax = r.float(s.coorfloat, "/tags/PRIM_RiTorus/fields/3")?;
    let f_thetamax = r.float(s.float, "/tags/PRIM_RiTorus/fields/4")?;
    Ok(Tag::PrimRiTorus(Box::new(PrimRiTorus {
        majorrad: f_majorrad,
        minorrad: f_minorrad,
        phimin: f_phimin,
        phimax: f_phimax,
        thetamax: f_thetamax,
    })))
}

fn d_hier_type(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_type_ = HierTypeEnum(r.u32("/tags/HIER_Type/fields/0")?);
    Ok(Tag::HierType(HierType { type_: f_type_ }))
}

fn d_hier_custom_type_name(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_namelen = r.u16("/tags/HIER_CustomTypeName/fields/0")?;
    let f_name = r.text(u64::from(f_namelen), "/tags/HIER_CustomTypeName/fields/1")?;
    Ok(Tag::HierCustomTypeName(HierCustomTypeName { name: f_name }))
}

fn d_hier_hier_status(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_status = HierStatusFlags(r.u32("/tags/HIER_HierStatus/fields/0")?);
    Ok(Tag::HierHierStatus(HierHierStatus { status: f_status }))
}

fn d_hier_bounding_box(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_low = r.float_array::<3>(s.float, "/tags/HIER_BoundingBox/fields/0")?;
    let f_high = r.float_array::<3>(s.float, "/tags/HIER_BoundingBox/fields/1")?;
    Ok(Tag::HierBoundingBox(Box::new(HierBoundingBox { low: f_low, high: f_high })))
}

fn d_hier_lamp_type(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_lamptype = HierLampTypeEnum(r.u16("/tags/HIER_LampType/fields/0")?);
    Ok(Tag::HierLampType(HierLampType { lamptype: f_lamptype }))
}

fn d_hier_size(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_size = r.float_array::<3>(s.coorfloat, "/tags/HIER_Size/fields/0")?;
    Ok(Tag::HierSize(HierSize { size: f_size }))
}

fn d_hier_shear(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_shear = r.float_array::<6>(s.coorfloat, "/tags/HIER_Shear/fields/0")?;
    Ok(Tag::HierShear(Box::new(HierShear { shear: f_shear })))
}

fn d_hier_local_origin(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_locorig = r.float_array::<3>(s.coorfloat, "/tags/HIER_LocalOrigin/fields/0")?;
    Ok(Tag::HierLocalOrigin(HierLocalOrigin { locorig: f_locorig }))
}

fn d_hier_velocity(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_velocity = r.float_array::<3>(s.coorfloat, "/tags/HIER_Velocity/fields/0")?;
    Ok(Tag::HierVelocity(HierVelocity { velocity: f_velocity }))
}

fn d_hier_axes(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_axes = r.float_array::<9>(s.coorfloat, "/tags/HIER_Axes/fields/0")?;
    Ok(Tag::HierAxes(Box::new(HierAxes { axes: f_axes })))
}

fn d_hier_ypr_angles(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_yprang = r.float_array::<3>(s.float, "/tags/HIER_YPRAngles/fields/0")?;
    Ok(Tag::HierYprAngles(HierYprAngles { yprang: f_yprang }))
}

fn d_hier_xyz_angles(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_xyzang = r.float_array::<3>(s.float, "/tags/HIER_XYZAngles/fields/0")?;
    Ok(Tag::HierXyzAngles(HierXyzAngles { xyzang: f_xyzang }))
}

fn d_hier_translate(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_trans = r.float_array::<3>(s.coorfloat, "/tags/HIER_Translate/fields/0")?;
    Ok(Tag::HierTranslate(HierTranslate { trans: f_trans }))
}

fn d_hier_rel_ypr_angles(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_yprang = r.float_array::<3>(s.float, "/tags/HIER_RelYPRAngles/fields/0")?;
    Ok(Tag::HierRelYprAngles(HierRelYprAngles { yprang: f_yprang }))
}

fn d_hier_rel_xyz_angles(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_xyzang = r.float_array::<3>(s.float, "/tags/HIER_RelXYZAngles/fields/0")?;
    Ok(Tag::HierRelXyzAngles(HierRelXyzAngles { xyzang: f_xyzang }))
}

fn d_obsv_observer_hierarchy(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_index = r.u32("/tags/OBSV_ObserverHierarchy/fields/0")?;
    Ok(Tag::ObsvObserverHierarchy(ObsvObserverHierarchy { index: f_index }))
}

fn d_obsv_target_hierarchy(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_index = r.u32("/tags/OBSV_TargetHierarchy/fields/0")?;
    Ok(Tag::ObsvTargetHierarchy(ObsvTargetHierarchy { index: f_index }))
}

fn d_obsv_observer(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_observer = r.float_array::<3>(s.coorfloat, "/tags/OBSV_Observer/fields/0")?;
    Ok(Tag::ObsvObserver(ObsvObserver { observer: f_observer }))
}

fn d_obsv_target(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_target = r.float_array::<3>(s.coorfloat, "/tags/OBSV_Target/fields/0")?;
    Ok(Tag::ObsvTarget(ObsvTarget { target: f_target }))
}

fn d_obsv_distance(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_distance = r.float_array::<3>(s.coorfloat, "/tags/OBSV_Distance/fields/0")?;
    Ok(Tag::ObsvDistance(ObsvDistance { distance: f_distance }))
}

fn d_obsv_orientation(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_yprang = r.float_array::<3>(s.float, "/tags/OBSV_Orientation/fields/0")?;
    Ok(Tag::ObsvOrientation(ObsvOrientation { yprang: f_yprang }))
}

fn d_obsv_tilt(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_tilt = r.float(s.float, "/tags/OBSV_Tilt/fields/0")?;
    Ok(Tag::ObsvTilt(ObsvTilt { tilt: f_tilt }))
}

fn d_obsv_field_of_view(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_fieldofview = r.float(s.float, "/tags/OBSV_FieldofView/fields/0")?;
    Ok(Tag::ObsvFieldOfView(ObsvFieldOfView { fieldofview: f_fieldofview }))
}

fn d_obsv_recording_medium(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_recwidth = r.float(s.float, "/tags/OBSV_RecordingMedium/fields/0")?;
    let f_recheight = r.float(s.float, "/tags/OBSV_RecordingMedium/fields/1")?;
    Ok(Tag::ObsvRecordingMedium(ObsvRecordingMedium { recwidth: f_recwidth, recheight: f_recheight }))
}

fn d_obsv_focal_length(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_focal_length = r.float(s.float, "/tags/OBSV_FocalLength/fields/0")?;
    Ok(Tag::ObsvFocalLength(ObsvFocalLength { focal_length: f_focal_length }))
}

fn d_obsv_aperture(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_aperture = r.float(s.float, "/tags/OBSV_Aperture/fields/0")?;
    Ok(Tag::ObsvAperture(ObsvAperture { aperture: f_aperture }))
}

fn d_obsv_stop_number(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_stopnum = r.float(s.float, "/tags/OBSV_StopNumber/fields/0")?;
    Ok(Tag::ObsvStopNumber(ObsvStopNumber { stopnum: f_stopnum }))
}

fn d_obsv_shutter_speed(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_shutspeed = r.float(s.float, "/tags/OBSV_ShutterSpeed/fields/0")?;
    Ok(Tag::ObsvShutterSpeed(ObsvShutterSpeed { shutspeed: f_shutspeed }))
}

fn d_obsv_separation(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_separation = r.float(s.float, "/tags/OBSV_Separation/fields/0")?;
    Ok(Tag::ObsvSeparation(ObsvSeparation { separation: f_separation }))
}

fn d_disp_window_parms(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_left = r.i16("/tags/DISP_WindowParms/fields/0")?;
    let f_top = r.i16("/tags/DISP_WindowParms/fields/1")?;
    let f_width = r.i16("/tags/DISP_WindowParms/fields/2")?;
    let f_height = r.i16("/tags/DISP_WindowParms/fields/3")?;
    Ok(Tag::DispWindowParms(DispWindowParms { left: f_left, top: f_top, width: f_width, height: f_height }))
}

fn d_disp_view_status(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_viewstatus = DispViewStatusFlags(r.u32("/tags/DISP_ViewStatus/fields/0")?);
    Ok(Tag::DispViewStatus(DispViewStatus { viewstatus: f_viewstatus }))
}

fn d_disp_frame_rate(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_framerate = r.float(s.float, "/tags/DISP_FrameRate/fields/0")?;
    Ok(Tag::DispFrameRate(DispFrameRate { framerate: f_framerate }))
}

fn d_back_ground_texture(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_texindex = r.u32("/tags/BACK_GroundTexture/fields/0")?;
    Ok(Tag::BackGroundTexture(BackGroundTexture { texindex: f_texindex }))
}

fn d_back_sky_texture(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_texindex = r.u32("/tags/BACK_SkyTexture/fields/0")?;
    Ok(Tag::BackSkyTexture(BackSkyTexture { texindex: f_texindex }))
}

fn d_back_enviro_texture(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_texindex = r.u32("/tags/BACK_EnviroTexture/fields/0")?;
    Ok(Tag::BackEnviroTexture(BackEnviroTexture { texindex: f_texindex }))
}

fn d_attr_colour_size(r: &mut Reader<'_>, _s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let f_cols = r.u16("/tags/ATTR_ColourSize/fields/0")?;
    st.cols = u32::from(f_cols);
    Ok(Tag::AttrColourSize(AttrColourSize { cols: f_cols }))
}

fn d_attr_diffuse(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_diffuse = c_cols;
    r.check_count(n_f_diffuse, 1, "/tags/ATTR_Diffuse/fields/0", "diffuse")?;
    let f_diffuse = r.floats(s.attfloat, n_f_diffuse as u32, "/tags/ATTR_Diffuse/fields/0")?;
    Ok(Tag::AttrDiffuse(AttrDiffuse { diffuse: f_diffuse }))
}

fn d_attr_reflect(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_reflect = c_cols;
    r.check_count(n_f_reflect, 1, "/tags/ATTR_Reflect/fields/0", "reflect")?;
    let f_reflect = r.floats(s.attfloat, n_f_reflect as u32, "/tags/ATTR_Reflect/fields/0")?;
    Ok(Tag::AttrReflect(AttrReflect { reflect: f_reflect }))
}

fn d_attr_transmit(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_transmit = c_cols;
    r.check_count(n_f_transmit, 1, "/tags/ATTR_Transmit/fields/0", "transmit")?;
    let f_transmit = r.floats(s.attfloat, n_f_transmit as u32, "/tags/ATTR_Transmit/fields/0")?;
    Ok(Tag::AttrTransmit(AttrTransmit { transmit: f_transmit }))
}

fn d_attr_ambient(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_ambient = c_cols;
    r.check_count(n_f_ambient, 1, "/tags/ATTR_Ambient/fields/0", "ambient")?;
    let f_ambient = r.floats(s.attfloat, n_f_ambient as u32, "/tags/ATTR_Ambient/fields/0")?;
    Ok(Tag::AttrAmbient(AttrAmbient { ambient: f_ambient }))
}

fn d_attr_illumin(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_illumin = c_cols;
    r.check_count(n_f_illumin, 1, "/tags/ATTR_Illumin/fields/0", "illumin")?;
    let f_illumin = r.floats(s.attfloat, n_f_illumin as u32, "/tags/ATTR_Illumin/fields/0")?;
    Ok(Tag::AttrIllumin(AttrIllumin { illumin: f_illumin }))
}

fn d_attr_opacity(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_opacity = r.float(s.attfloat, "/tags/ATTR_Opacity/fields/0")?;
    Ok(Tag::AttrOpacity(AttrOpacity { opacity: f_opacity }))
}

fn d_attr_index_refract(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_indexref = c_cols;
    r.check_count(n_f_indexref, 2, "/tags/ATTR_IndexRefract/fields/0", "indexref")?;
    let f_indexref = r.floats(s.float, n_f_indexref as u32, "/tags/ATTR_IndexRefract/fields/0")?;
    Ok(Tag::AttrIndexRefract(AttrIndexRefract { indexref: f_indexref }))
}

fn d_attr_spec_high_light(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_specularpercent = r.float(s.attfloat, "/tags/ATTR_SpecHighLight/fields/0")?;
    let f_roughness = r.float(s.attfloat, "/tags/ATTR_SpecHighLight/fields/1")?;
    Ok(Tag::AttrSpecHighLight(AttrSpecHighLight { specularpercent: f_specularpercent, roughness: f_roughness }))
}

fn d_attr_phong_high_light(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_phongpercent = r.float(s.attfloat, "/tags/ATTR_PhongHighLight/fields/0")?;
    let f_phongsize = r.float(s.attfloat, "/tags/ATTR_PhongHighLight/fields/1")?;
    Ok(Tag::AttrPhongHighLight(AttrPhongHighLight { phongpercent: f_phongpercent, phongsize: f_phongsize }))
}

fn d_attr_highlight_colour(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_highlight = c_cols;
    r.check_count(n_f_highlight, 1, "/tags/ATTR_HighlightColour/fields/0", "highlight")?;
    let f_highlight = r.floats(s.attfloat, n_f_highlight as u32, "/tags/ATTR_HighlightColour/fields/0")?;
    Ok(Tag::AttrHighlightColour(AttrHighlightColour { highlight: f_highlight }))
}

fn d_attr_light_intensity(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_intensity = r.float(s.attfloat, "/tags/ATTR_LightIntensity/fields/0")?;
    Ok(Tag::AttrLightIntensity(AttrLightIntensity { intensity: f_intensity }))
}

fn d_attr_light_direction(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_dir = r.float_array::<3>(s.coorfloat, "/tags/ATTR_LightDirection/fields/0")?;
    Ok(Tag::AttrLightDirection(AttrLightDirection { dir: f_dir }))
}

fn d_attr_cone_light(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_coneangle = r.float(s.float, "/tags/ATTR_ConeLight/fields/0")?;
    let f_conedeltaangle = r.float(s.float, "/tags/ATTR_ConeLight/fields/1")?;
    let f_beamdistrib = r.float(s.float, "/tags/ATTR_ConeLight/fields/2")?;
    Ok(Tag::AttrConeLight(AttrConeLight {
        coneangle: f_coneangle,
        conedeltaangle: f_conedeltaangle,
        beamdistrib: f_beamdistrib,
    }))
}

fn d_attr_area_light(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_width = r.u16("/tags/ATTR_AreaLight/fields/0")?;
    let f_height = r.u16("/tags/ATTR_AreaLight/fields/1")?;
    Ok(Tag::AttrAreaLight(AttrAreaLight { width: f_width, height: f_height }))
}

fn d_attr_fog(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_col = c_cols;
    r.check_count(n_f_col, 1, "/tags/ATTR_Fog/fields/0", "col")?;
    let f_col = r.floats(s.attfloat, n_f_col as u32, "/tags/ATTR_Fog/fields/0")?;
    let f_mindist = r.float(s.float, "/tags/ATTR_Fog/fields/1")?;
    Ok(Tag::AttrFog(AttrFog { col: f_col, mindist: f_mindist }))
}

fn d_attr_depth_cue(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_col = c_cols;
    r.check_count(n_f_col, 1, "/tags/ATTR_DepthCue/fields/0", "col")?;
    let f_col = r.floats(s.attfloat, n_f_col as u32, "/tags/ATTR_DepthCue/fields/0")?;
    let f_mindist = r.float(s.float, "/tags/ATTR_DepthCue/fields/1")?;
    let f_maxdist = r.float(s.float, "/tags/ATTR_DepthCue/fields/2")?;
    Ok(Tag::AttrDepthCue(Box::new(AttrDepthCue { col: f_col, mindist: f_mindist, maxdist: f_maxdist })))
}

fn d_attr_environ_illumin(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_illum = c_cols;
    r.check_count(n_f_illum, 1, "/tags/ATTR_EnvironIllumin/fields/0", "illum")?;
    let f_illum = r.floats(s.attfloat, n_f_illum as u32, "/tags/ATTR_EnvironIllumin/fields/0")?;
    Ok(Tag::AttrEnvironIllumin(AttrEnvironIllumin { illum: f_illum }))
}

fn d_attr_env_index_refract(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_index = r.float(s.float, "/tags/ATTR_EnvIndexRefract/fields/0")?;
    Ok(Tag::AttrEnvIndexRefract(AttrEnvIndexRefract { index: f_index }))
}

fn d_txtr_default(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_attindex = r.u32("/tags/TXTR_Default/fields/0")?;
    Ok(Tag::TxtrDefault(TxtrDefault { attindex: f_attindex }))
}

fn d_txtr_render_type(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_rendertype = TxtrRenderTypeFlags(r.u32("/tags/TXTR_RenderType/fields/0")?);
    Ok(Tag::TxtrRenderType(TxtrRenderType { rendertype: f_rendertype }))
}

fn d_txtr_space(r: &mut Reader<'_>, _s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let f_size = r.u16("/tags/TXTR_Space/fields/0")?;
    st.size = u32::from(f_size);
    Ok(Tag::TxtrSpace(TxtrSpace { size: f_size }))
}

fn d_txtr_bounding_box(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_size = u64::from(st.size);
    let n_f_low = c_size;
    r.check_count(n_f_low, 2, "/tags/TXTR_BoundingBox/fields/0", "low")?;
    let f_low = r.floats(s.coorfloat, n_f_low as u32, "/tags/TXTR_BoundingBox/fields/0")?;
    let c_size = u64::from(st.size);
    let n_f_high = c_size;
    r.check_count(n_f_high, 2, "/tags/TXTR_BoundingBox/fields/1", "high")?;
    let f_high = r.floats(s.coorfloat, n_f_high as u32, "/tags/TXTR_BoundingBox/fields/1")?;
    Ok(Tag::TxtrBoundingBox(TxtrBoundingBox { low: f_low, high: f_high }))
}

fn d_txtr_center(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_size = u64::from(st.size);
    let n_f_cen = c_size;
    r.check_count(n_f_cen, 2, "/tags/TXTR_Center/fields/0", "cen")?;
    let f_cen = r.floats(s.coorfloat, n_f_cen as u32, "/tags/TXTR_Center/fields/0")?;
    Ok(Tag::TxtrCenter(TxtrCenter { cen: f_cen }))
}

fn d_txtr_bit_map(r: &mut Reader<'_>, _s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_namelen = r.u16("/tags/TXTR_BitMap/fields/0")?;
    let f_name = r.text(u64::from(f_namelen), "/tags/TXTR_BitMap/fields/1")?;
    let f_channel = r.u16("/tags/TXTR_BitMap/fields/2")?;
    Ok(Tag::TxtrBitMap(TxtrBitMap { name: f_name, channel: f_channel }))
}

fn d_txtr_checker(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_size = u64::from(st.size);
    let n_f_scale = c_size;
    r.check_count(n_f_scale, 2, "/tags/TXTR_Checker/fields/0", "scale")?;
    let f_scale = r.floats(s.coorfloat, n_f_scale as u32, "/tags/TXTR_Checker/fields/0")?;
    let f_att: [u32; 2] = {
        let list = r.u32s(2, "/tags/TXTR_Checker/fields/1")?;
        r.int_array(list)
    };
    Ok(Tag::TxtrChecker(TxtrChecker { scale: f_scale, att: f_att }))
}

fn d_txtr_gradient(r: &mut Reader<'_>, _s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let c_size = u64::from(st.size);
    let n_f_att = c_size * 2;
    r.check_count(n_f_att, 4, "/tags/TXTR_Gradient/fields/0", "att")?;
    let f_att = r.int_list::<u32, 11>(n_f_att as u32, "/tags/TXTR_Gradient/fields/0")?;
    Ok(Tag::TxtrGradient(TxtrGradient { att: f_att }))
}

fn d_txtr_brick(r: &mut Reader<'_>, s: &Settings, st: &mut State) -> Result<Tag, Error> {
    let f_mortscale = r.float(s.coorfloat, "/tags/TXTR_Brick/fields/0")?;
    let c_size = u64::from(st.size);
    let n_f_scale = c_size;
    r.check_count(n_f_scale, 2, "/tags/TXTR_Brick/fields/1", "scale")?;
    let f_scale = r.floats(s.coorfloat, n_f_scale as u32, "/tags/TXTR_Brick/fields/1")?;
    let f_attindex: [u32; 2] = {
        let list = r.u32s(2, "/tags/TXTR_Brick/fields/2")?;
        r.int_array(list)
    };
    Ok(Tag::TxtrBrick(TxtrBrick { mortscale: f_mortscale, scale: f_scale, attindex: f_attindex }))
}

fn d_txtr_wood(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_ringscale = r.float(s.float, "/tags/TXTR_Wood/fields/0")?;
    let f_lightcolour = r.u32("/tags/TXTR_Wood/fields/1")?;
    let f_darkcolour = r.u32("/tags/TXTR_Wood/fields/2")?;
    Ok(Tag::TxtrWood(TxtrWood { ringscale: f_ringscale, lightcolour: f_lightcolour, darkcolour: f_darkcolour }))
}

fn d_txtr_wave(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_displacement = r.i16("/tags/TXTR_Wave/fields/0")?;
    let f_phase = r.float(s.float, "/tags/TXTR_Wave/fields/1")?;
    let f_amplitude = r.float(s.float, "/tags/TXTR_Wave/fields/2")?;
    let f_wavelength = r.float(s.float, "/tags/TXTR_Wave/fields/3")?;
    let f_damping = r.float(s.float, "/tags/TXTR_Wave/fields/4")?;
    Ok(Tag::TxtrWave(Box::new(TxtrWave {
        displacement: f_displacement,
        phase: f_phase,
        amplitude: f_amplitude,
        wavelength: f_wavelength,
        damping: f_damping,
    })))
}

fn d_txtr_bump_map(r: &mut Reader<'_>, s: &Settings, _st: &mut State) -> Result<Tag, Error> {
    let f_minheight = r.float(s.float, "/tags/TXTR_BumpMap/fields/0")?;
    let f_maxheight = r.float(s.float, "/tags/TXTR_BumpMap/fields/1")?;
    Ok(Tag::TxtrBumpMap(TxtrBumpMap { minheight: f_minheight, maxheight: f_maxheight }))
}

/// A tag list: its count, `count_size` bytes wide as the schema gives this field, then the tags.
fn d_tags(
    r: &mut Reader<'_>,
    s: &Settings,
    st: &mut State,
    i: u32,
    path: &str,
    count_size: usize,
) -> Result<SmallList<Tag>, Error> {
    let n = r.count(count_size, path)?;
    r.check_count(u64::from(n), 4, path, "numtags")?;
    let mut tags = SmallList::with_capacity(n as usize);
    for _ in 0..n {
        let pos = r.pos;
        let value = r.u32(path)?;
        let tag = match value {
            0x0000_0000 => d_ob3d_name(r, s, st)?,
            0x0000_0001 => d_ob3d_parent(r, s, st)?,
            0x0000_0002 => d_ob3d_clone(r, s, st)?,
            0x0000_0003 => d_ob3d_rel_surf(r, s, st)?,
            0x0000_0004 => d_ob3d_time_stamp(r, s, st)?,
            0x0000_0005 => d_ob3d_cycle(r, s, st)?,
            0x0000_0006 => d_ob3d_interpolation(r, s, st)?,
            0x0000_0007 => d_ob3d_texture(r, s, st)?,
            0x0000_0008 => d_ob3d_script(r, s, st)?,
            0x0001_0000 => d_vert_position(r, s, st)?,
            0x0001_0001 => d_vert_velocity(r, s, st)?,
            0x0002_0000 => d_spln_basis(r, s, st)?,
            0x0002_0001 => d_spln_nurb_order(r, s, st)?,
            0x0002_0002 => d_spln_trim_surf(r, s, st)?,
            0x0002_0003 => d_spln_nurb_knots(r, s, st)?,
            0x0002_0004 => d_spln_nurb_weights(r, s, st)?,
            0x0003_0000 => d_prim_points(r, s, st)?,
            0x0003_0001 => d_prim_poly_smoothing(r, s, st)?,
            0x0003_1000 => d_prim_surf_basis(r, s, st)?,
            0x0003_1001 => d_prim_nurb_order(r, s, st)?,
            0x0003_1002 => d_prim_contours(r, s, st)?,
            0x0003_1003 => d_prim_nurb_knots(r, s, st)?,
            0x0003_1004 => d_prim_nurb_weights(r, s, st)?,
            0x0003_1005 => d_prim_texture_space(r, s, st)?,
            0x0003_2000 => d_prim_rectangular_solid(r, s, st)?,
            0x0003_2001 => d_prim_ellipsoid(r, s, st)?,
            0x0003_2002 => d_prim_prism(r, s, st)?,
            0x0003_2003 => d_prim_surface_revolution(r, s, st)?,
            0x0003_2004 => d_prim_semi_infinite_space(r, s, st)?,
            0x0003_2005 => d_prim_ri_sphere(r, s, st)?,
            0x0003_2006 => d_prim_ri_cone(r, s, st)?,
            0x0003_2007 => d_prim_ri_disk(r, s, st)?,
            0x0003_2008 => d_prim_ri_cylinder(r, s, st)?,
            0x0003_2009 => d_prim_hyperboloid(r, s, st)?,
            0x0003_200A => d_prim_ri_paraboloid(r, s, st)?,
            0x0003_200B => d_prim_ri_torus(r, s, st)?,
            0x0004_0000 => d_hier_type(r, s, st)?,
            0x0004_0001 => d_hier_custom_type_name(r, s, st)?,
            0x0004_0002 => d_hier_hier_status(r, s, st)?,
            0x0004_0003 => d_hier_bounding_box(r, s, st)?,
            0x0004_0004 => d_hier_lamp_type(r, s, st)?,
            0x0004_0005 => d_hier_size(r, s, st)?,
            0x0004_0006 => d_hier_shear(r, s, st)?,
            0x0004_0007 => d_hier_local_origin(r, s, st)?,
            0x0004_0008 => d_hier_velocity(r, s, st)?,
            0x0004_0009 => d_hier_axes(r, s, st)?,
            0x0004_000A => d_hier_ypr_angles(r, s, st)?,
            0x0004_000B => d_hier_xyz_angles(r, s, st)?,
            0x0004_000C => d_hier_translate(r, s, st)?,
            0x0004_000D => d_hier_rel_ypr_angles(r, s, st)?,
            0x0004_000E => d_hier_rel_xyz_angles(r, s, st)?,
            0x0005_0000 => d_obsv_observer_hierarchy(r, s, st)?,
            0x0005_0001 => d_obsv_target_hierarchy(r, s, st)?,
            0x0005_0002 => d_obsv_observer(r, s, st)?,
            0x0005_0003 => d_obsv_target(r, s, st)?,
            0x0005_0004 => d_obsv_distance(r, s, st)?,
            0x0005_0005 => d_obsv_orientation(r, s, st)?,
            0x0005_0006 => d_obsv_tilt(r, s, st)?,
            0x0005_0007 => d_obsv_field_of_view(r, s, st)?,
            0x0005_0008 => d_obsv_recording_medium(r, s, st)?,
            0x0005_0009 => d_obsv_focal_length(r, s, st)?,
            0x0005_000A => d_obsv_aperture(r, s, st)?,
            0x0005_000B => d_obsv_stop_number(r, s, st)?,
            0x0005_000C => d_obsv_shutter_speed(r, s, st)?,
            0x0005_000D => d_obsv_separation(r, s, st)?,
            0x0006_0000 => d_disp_window_parms(r, s, st)?,
            0x0006_0001 => d_disp_view_status(r, s, st)?,
            0x0006_0002 => d_disp_frame_rate(r, s, st)?,
            0x0007_0000 => d_back_ground_texture(r, s, st)?,
            0x0007_0001 => d_back_sky_texture(r, s, st)?,
            0x0007_0002 => d_back_enviro_texture(r, s, st)?,
            0x0008_0000 => d_attr_colour_size(r, s, st)?,
            0x0008_0001 => d_attr_diffuse(r, s, st)?,
            0x0008_0002 => d_attr_reflect(r, s, st)?,
            0x0008_0003 => d_attr_transmit(r, s, st)?,
            0x0008_0004 => d_attr_ambient(r, s, st)?,
            0x0008_0005 => d_attr_illumin(r, s, st)?,
            0x0008_0006 => d_attr_opacity(r, s, st)?,
            0x0008_0007 => d_attr_index_refract(r, s, st)?,
            0x0008_1000 => d_attr_spec_high_light(r, s, st)?,
            0x0008_1001 => d_attr_phong_high_light(r, s, st)?,
            0x0008_1002 => d_attr_highlight_colour(r, s, st)?,
            0x0008_2000 => d_attr_light_intensity(r, s, st)?,
            0x0008_2001 => d_attr_light_direction(r, s, st)?,
            0x0008_2002 => d_attr_cone_light(r, s, st)?,
            0x0008_2003 => d_attr_area_light(r, s, st)?,
            0x0008_301F => d_attr_fog(r, s, st)?,
            0x0008_3020 => d_attr_depth_cue(r, s, st)?,
            0x0008_3021 => d_attr_environ_illumin(r, s, st)?,
            0x0008_3022 => d_attr_env_index_refract(r, s, st)?,
            0x0009_0000 => d_txtr_default(r, s, st)?,
            0x0009_0001 => d_txtr_render_type(r, s, st)?,
            0x0009_0002 => d_txtr_space(r, s, st)?,
            0x0009_0003 => d_txtr_bounding_box(r, s, st)?,
            0x0009_0004 => d_txtr_center(r, s, st)?,
            0x0009_0005 => d_txtr_bit_map(r, s, st)?,
            0x0009_1000 => d_txtr_checker(r, s, st)?,
            0x0009_1001 => d_txtr_gradient(r, s, st)?,
            0x0009_1002 => d_txtr_brick(r, s, st)?,
            0x0009_1003 => d_txtr_wood(r, s, st)?,
            0x0009_2000 => d_txtr_wave(r, s, st)?,
            0x0009_2001 => d_txtr_bump_map(r, s, st)?,
            _ => return messages::tag_unknown(pos, path, value, u64::from(i)),
        };
        tags.push(tag);
    }
    Ok(tags)
}

// ------------------------------------------------------------------ chunk decoders

pub(crate) fn end_check(r: &Reader<'_>, path: &str) -> Result<(), Error> {
    if r.pos != r.end {
        return messages::records_leftover(r.pos, path, (r.end - r.pos) as u64);
    }
    Ok(())
}

fn dc_pref(r: &mut Reader<'_>, _s: &Settings) -> Result<Chunk, Error> {
    let o_preflines = r.pos;
    let f_preflines = r.u16("/chunks/PREF/record/0")?;
    let f_prefsize = r.u32("/chunks/PREF/record/1")?;
    let f_prefs = r.text(u64::from(f_prefsize), "/chunks/PREF/record/2")?;
    r.check_lines(&f_prefs, u64::from(f_preflines), o_preflines, "/chunks/PREF/record/0")?;
    end_check(r, "/chunks/PREF")?;
    Ok(Chunk::Pref(PrefChunk { prefs: f_prefs }))
}

/// One MACR record, `i` of its chunk.
fn dr_macr(r: &mut Reader<'_>, _s: &Settings, _i: u32) -> Result<MacrRecord, Error> {
    let f_namelen = r.u16("/chunks/MACR/record/0")?;
    let f_name = r.text(u64::from(f_namelen), "/chunks/MACR/record/1")?;
    let f_macsize = r.u32("/chunks/MACR/record/2")?;
    let o_maclines = r.pos;
    let f_maclines = r.u16("/chunks/MACR/record/3")?;
    let f_macro_ = r.text(u64::from(f_macsize), "/chunks/MACR/record/4")?;
    r.check_lines(&f_macro_, u64::from(f_maclines), o_maclines, "/chunks/MACR/record/3")?;
    Ok(MacrRecord { name: f_name, macro_: f_macro_ })
}

fn dc_macr(r: &mut Reader<'_>, s: &Settings) -> Result<Chunk, Error> {
    let count = r.count(4, "/chunks/MACR/count")?;
    r.check_count(u64::from(count), 8, "/chunks/MACR", "NumMacros")?;
    let mut records = Vec::with_capacity(count as usize);
    for i in 0..count {
        records.push(dr_macr(r, s, i)?);
    }
    end_check(r, "/chunks/MACR")?;
    Ok(Chunk::Macr(MacrChunk { records }))
}

/// One SBAS record, `i` of its chunk.
fn dr_sbas(r: &mut Reader<'_>, s: &Settings, _i: u32) -> Result<SbasRecord, Error> {
    let f_basisnum = SbasBasisNumberEnum(r.u16("/chunks/SBAS/record/0")?);
    let f_step = r.u16("/chunks/SBAS/record/1")?;
    let f_basis = r.float_array::<16>(s.coorfloat, "/chunks/SBAS/record/2")?;
    Ok(SbasRecord { basisnum: f_basisnum, step: f_step, basis: f_basis })
}

fn dc_sbas(r: &mut Reader<'_>, s: &Settings) -> Result<Chunk, Error> {
    let count = r.count(4, "/chunks/SBAS/count")?;
    r.check_count(u64::from(count), 36, "/chunks/SBAS", "NumSBASes")?;
    let mut records = Vec::with_capacity(count as usize);
    for i in 0..count {
        records.push(dr_sbas(r, s, i)?);
    }
    end_check(r, "/chunks/SBAS")?;
    Ok(Chunk::Sbas(SbasChunk { records }))
}

/// One TRGB record, `i` of its chunk.
fn dr_trgb(r: &mut Reader<'_>, s: &Settings, _i: u32) -> Result<TrgbRecord, Error> {
    let f_num_colours = r.u16("/chunks/TRGB/record/0")?;
    let n_f_to_rgb = u64::from(f_num_colours) * 3;
    r.check_count(n_f_to_rgb, 2, "/chunks/TRGB/record/1", "ToRGB")?;
    let f_to_rgb = r.floats(s.float, n_f_to_rgb as u32, "/chunks/TRGB/record/1")?;
    Ok(TrgbRecord { to_rgb: f_to_rgb })
}

fn dc_trgb(r: &mut Reader<'_>, s: &Settings) -> Result<Chunk, Error> {
    let count = r.count(4, "/chunks/TRGB/count")?;
    r.check_count(u64::from(count), 2, "/chunks/TRGB", "NumTRGBs")?;
    let mut records = Vec::with_capacity(count as usize);
    for i in 0..count {
        records.push(dr_trgb(r, s, i)?);
    }
    end_check(r, "/chunks/TRGB")?;
    Ok(Chunk::Trgb(TrgbChunk { records }))
}

/// One VERT record, `i` of its chunk.
fn dr_vert(r: &mut Reader<'_>, s: &Settings, i: u32) -> Result<VertRecord, Error> {
    let st = &mut State::new();
    let f_tags = d_tags(r, s, st, i, "/chunks/VERT/record/0", 4)?;
    Ok(VertRecord { tags: f_tags })
}

fn dc_vert(r: &mut Reader<'_>, s: &Settings) -> Result<Chunk, Error> {
    let count = r.count(4, "/chunks/VERT/count")?;
    r.check_count(u64::from(count), 4, "/chunks/VERT", "NumVERTs")?;
    let mut records = Vec::with_capacity(count as usize);
    for i in 0..count {
        records.push(dr_vert(r, s, i)?);
    }
    end_check(r, "/chunks/VERT")?;
    Ok(Chunk::Vert(VertChunk { records }))
}

/// One EDGE record, `i` of its chunk.
fn dr_edge(r: &mut Reader<'_>, s: &Settings, i: u32) -> Result<EdgeRecord, Error> {
    let st = &mut State::new();
    let f_points: [u32; 2] = {
        let list = r.u32s(2, "/chunks/EDGE/record/0")?;
        r.int_array(list)
    };
    let f_tags = d_tags(r, s, st, i, "/chunks/EDGE/record/1", 4)?;
    Ok(EdgeRecord { points: f_points, tags: f_tags })
}

fn dc_edge(r: &mut Reader<'_>, s: &Settings) -> Result<Chunk, Error> {
    let count = r.count(4, "/chunks/EDGE/count")?;
    r.check_count(u64::from(count), 12, "/chunks/EDGE", "NumEDGEs")?;
    let mut records = Vec::with_capacity(count as usize);
    for i in 0..count {
        records.push(dr_edge(r, s, i)?);
    }
    end_check(r, "/chunks/EDGE")?;
    Ok(Chunk::Edge(EdgeChunk { records }))
}

/// One SPLN record, `i` of its chunk.
fn dr_spln(r: &mut Reader<'_>, s: &Settings, i: u32) -> Result<SplnRecord, Error> {
    let st = &mut State::new();
    let f_numpts = r.u32("/chunks/SPLN/record/0")?;
    st.spln_numpts = Some(f_numpts);
    let n_f_points = u64::from(f_numpts);
    r.check_count(n_f_points, 4, "/chunks/SPLN/record/1", "points")?;
    let f_points = r.int_list::<u32, 11>(n_f_points as u32, "/chunks/SPLN/record/1")?;
    let f_tags = d_tags(r, s, st, i, "/chunks/SPLN/record/2", 4)?;
    Ok(SplnRecord { points: f_points, tags: f_tags })
}

fn dc_spln(r: &mut Reader<'_>, s: &Settings) -> Result<Chunk, Error> {
    let count = r.count(4, "/chunks/SPLN/count")?;
    r.check_count(u64::from(count), 8, "/chunks/SPLN", "NumSPLNs")?;
    let mut records = Vec::with_capacity(count as usize);
    for i in 0..count {
        records.push(dr_spln(r, s, i)?);
    }
    end_check(r, "/chunks/SPLN")?;
    Ok(Chunk::Spln(SplnChunk { records }))
}

/// One PRIM record, `i` of its chunk.
fn dr_prim(r: &mut Reader<'_>, s: &Settings, i: u32) -> Result<PrimRecord, Error> {
    let st = &mut State::new();
    let f_tags = d_tags(r, s, st, i, "/chunks/PRIM/record/0", 4)?;
    Ok(PrimRecord { tags: f_tags })
}

fn dc_prim(r: &mut Reader<'_>, s: &Settings) -> Result<Chunk, Error> {
    let count = r.count(4, "/chunks/PRIM/count")?;
    r.check_count(u64::from(count), 4, "/chunks/PRIM", "NumPRIMs")?;
    let mut records = Vec::with_capacity(count as usize);
    for i in 0..count {
        records.push(dr_prim(r, s, i)?);
    }
    end_check(r, "/chunks/PRIM")?;
    Ok(Chunk::Prim(PrimChunk { records }))
}

/// One HIER record, `i` of its chunk.
fn dr_hier(r: &mut Reader<'_>, s: &Settings, i: u32) -> Result<HierRecord, Error> {
    let st = &mut State::new();
    let f_tags = d_tags(r, s, st, i, "/chunks/HIER/record/0", 4)?;
    Ok(HierRecord { tags: f_tags })
}

fn dc_hier(r: &mut Reader<'_>, s: &Settings) -> Result<Chunk, Error> {
    let count = r.count(4, "/chunks/HIER/count")?;
    r.check_count(u64::from(count), 4, "/chunks/HIER", "NumHiers")?;
    let mut records = Vec::with_capacity(count as usize);
    for i in 0..count {
        records.push(dr_hier(r, s, i)?);
    }
    end_check(r, "/chunks/HIER")?;
    Ok(Chunk::Hier(HierChunk { records }))
}

/// One ATTR record, `i` of its chunk.
fn dr_attr(r: &mut Reader<'_>, s: &Settings, i: u32) -> Result<AttrRecord, Error> {
    let st = &mut State::new();
    let f_tags = d_tags(r, s, st, i, "/chunks/ATTR/record/0", 4)?;
    Ok(AttrRecord { tags: f_tags })
}

fn dc_attr(r: &mut Reader<'_>, s: &Settings) -> Result<Chunk, Error> {
    let count = r.count(4, "/chunks/ATTR/count")?;
    r.check_count(u64::from(count), 4, "/chunks/ATTR", "NumATTRs")?;
    let mut records = Vec::with_capacity(count as usize);
    for i in 0..count {
        records.push(dr_attr(r, s, i)?);
    }
    end_check(r, "/chunks/ATTR")?;
    Ok(Chunk::Attr(AttrChunk { records }))
}

/// One TXTR record, `i` of its chunk.
fn dr_txtr(r: &mut Reader<'_>, s: &Settings, i: u32) -> Result<TxtrRecord, Error> {
    let st = &mut State::new();
    let f_namelen = r.u16("/chunks/TXTR/record/0")?;
    let f_name = r.text(u64::from(f_namelen), "/chunks/TXTR/record/1")?;
    let f_tags = d_tags(r, s, st, i, "/chunks/TXTR/record/2", 4)?;
    Ok(TxtrRecord { name: f_name, tags: f_tags })
}

fn dc_txtr(r: &mut Reader<'_>, s: &Settings) -> Result<Chunk, Error> {
    let count = r.count(4, "/chunks/TXTR/count")?;
    r.check_count(u64::from(count), 6, "/chunks/TXTR", "NumTXTRs")?;
    let mut records = Vec::with_capacity(count as usize);
    for i in 0..count {
        records.push(dr_txtr(r, s, i)?);
    }
    end_check(r, "/chunks/TXTR")?;
    Ok(Chunk::Txtr(TxtrChunk { records }))
}

fn dc_back(r: &mut Reader<'_>, s: &Settings) -> Result<Chunk, Error> {
    let st = &mut State::new();
    let i = 0;
    let f_tags = d_tags(r, s, st, i, "/chunks/BACK/record/0", 4)?;
    end_check(r, "/chunks/BACK")?;
    Ok(Chunk::Back(BackChunk { tags: f_tags }))
}

/// One OBSV record, `i` of its chunk.
fn dr_obsv(r: &mut Reader<'_>, s: &Settings, i: u32) -> Result<ObsvRecord, Error> {
    let st = &mut State::new();
    let f_tags = d_tags(r, s, st, i, "/chunks/OBSV/record/0", 4)?;
    Ok(ObsvRecord { tags: f_tags })
}

fn dc_obsv(r: &mut Reader<'_>, s: &Settings) -> Result<Chunk, Error> {
    let count = r.count(4, "/chunks/OBSV/count")?;
    r.check_count(u64::from(count), 4, "/chunks/OBSV", "NumOBSVs")?;
    let mut records = Vec::with_capacity(count as usize);
    for i in 0..count {
        records.push(dr_obsv(r, s, i)?);
    }
    end_check(r, "/chunks/OBSV")?;
    Ok(Chunk::Obsv(ObsvChunk { records }))
}

/// One DISP record, `i` of its chunk.
fn dr_disp(r: &mut Reader<'_>, s: &Settings, i: u32) -> Result<DispRecord, Error> {
    let st = &mut State::new();
    let f_tags = d_tags(r, s, st, i, "/chunks/DISP/record/0", 4)?;
    Ok(DispRecord { tags: f_tags })
}

fn dc_disp(r: &mut Reader<'_>, s: &Settings) -> Result<Chunk, Error> {
    let count = r.count(4, "/chunks/DISP/count")?;
    r.check_count(u64::from(count), 4, "/chunks/DISP", "NumDisps")?;
    let mut records = Vec::with_capacity(count as usize);
    for i in 0..count {
        records.push(dr_disp(r, s, i)?);
    }
    end_check(r, "/chunks/DISP")?;
    Ok(Chunk::Disp(DispChunk { records }))
}

pub(crate) fn chunk_decoder(id: &[u8]) -> Option<Decoder<Chunk, Settings>> {
    match id {
        b"PREF" => Some(dc_pref),
        b"MACR" => Some(dc_macr),
        b"SBAS" => Some(dc_sbas),
        b"TRGB" => Some(dc_trgb),
        b"VERT" => Some(dc_vert),
        b"EDGE" => Some(dc_edge),
        b"SPLN" => Some(dc_spln),
        b"PRIM" => Some(dc_prim),
        b"HIER" => Some(dc_hier),
        b"ATTR" => Some(dc_attr),
        b"TXTR" => Some(dc_txtr),
        b"BACK" => Some(dc_back),
        b"OBSV" => Some(dc_obsv),
        b"DISP" => Some(dc_disp),
        _ => None,
    }
}

/// A counted chunk as streaming needs it: minimum record size (R28), schema
/// paths, and its record decoder.
pub(crate) struct CountedInfo {
    pub count_size: usize,
    pub min_size: u64,
    pub path: &'static str,
    pub count_path: &'static str,
    pub count_name: &'static str,
    pub decode: fn(&mut Reader<'_>, &Settings, u32) -> Result<Record, Error>,
}

pub(crate) fn counted_info(id: &[u8]) -> Option<CountedInfo> {
    match id {
        b"MACR" => Some(CountedInfo {
            count_size: 4,
            min_size: 8,
            path: "/chunks/MACR",
            count_path: "/chunks/MACR/count",
            count_name: "NumMacros",
            decode: |r, s, i| dr_macr(r, s, i).map(Record::Macr),
        }),
        b"SBAS" => Some(CountedInfo {
            count_size: 4,
            min_size: 36,
            path: "/chunks/SBAS",
            count_path: "/chunks/SBAS/count",
            count_name: "NumSBASes",
            decode: |r, s, i| dr_sbas(r, s, i).map(Record::Sbas),
        }),
        b"TRGB" => Some(CountedInfo {
            count_size: 4,
            min_size: 2,
            path: "/chunks/TRGB",
            count_path: "/chunks/TRGB/count",
            count_name: "NumTRGBs",
            decode: |r, s, i| dr_trgb(r, s, i).map(Record::Trgb),
        }),
        b"VERT" => Some(CountedInfo {
            count_size: 4,
            min_size: 4,
            path: "/chunks/VERT",
            count_path: "/chunks/VERT/count",
            count_name: "NumVERTs",
            decode: |r, s, i| dr_vert(r, s, i).map(Record::Vert),
        }),
        b"EDGE" => Some(CountedInfo {
            count_size: 4,
            min_size: 12,
            path: "/chunks/EDGE",
            count_path: "/chunks/EDGE/count",
            count_name: "NumEDGEs",
            decode: |r, s, i| dr_edge(r, s, i).map(Record::Edge),
        }),
        b"SPLN" => Some(CountedInfo {
            count_size: 4,
            min_size: 8,
            path: "/chunks/SPLN",
            count_path: "/chunks/SPLN/count",
            count_name: "NumSPLNs",
            decode: |r, s, i| dr_spln(r, s, i).map(Record::Spln),
        }),
        b"PRIM" => Some(CountedInfo {
            count_size: 4,
            min_size: 4,
            path: "/chunks/PRIM",
            count_path: "/chunks/PRIM/count",
            count_name: "NumPRIMs",
            decode: |r, s, i| dr_prim(r, s, i).map(Record::Prim),
        }),
        b"HIER" => Some(CountedInfo {
            count_size: 4,
            min_size: 4,
            path: "/chunks/HIER",
            count_path: "/chunks/HIER/count",
            count_name: "NumHiers",
            decode: |r, s, i| dr_hier(r, s, i).map(Record::Hier),
        }),
        b"ATTR" => Some(CountedInfo {
            count_size: 4,
            min_size: 4,
            path: "/chunks/ATTR",
            count_path: "/chunks/ATTR/count",
            count_name: "NumATTRs",
            decode: |r, s, i| dr_attr(r, s, i).map(Record::Attr),
        }),
        b"TXTR" => Some(CountedInfo {
            count_size: 4,
            min_size: 6,
            path: "/chunks/TXTR",
            count_path: "/chunks/TXTR/count",
            count_name: "NumTXTRs",
            decode: |r, s, i| dr_txtr(r, s, i).map(Record::Txtr),
        }),
        b"OBSV" => Some(CountedInfo {
            count_size: 4,
            min_size: 4,
            path: "/chunks/OBSV",
            count_path: "/chunks/OBSV/count",
            count_name: "NumOBSVs",
            decode: |r, s, i| dr_obsv(r, s, i).map(Record::Obsv),
        }),
        b"DISP" => Some(CountedInfo {
            count_size: 4,
            min_size: 4,
            path: "/chunks/DISP",
            count_path: "/chunks/DISP/count",
            count_name: "NumDisps",
            decode: |r, s, i| dr_disp(r, s, i).map(Record::Disp),
        }),
        _ => None,
    }
}

// ------------------------------------------------------------------ files

/// Decode the PREF chunk at `r` (bounded to it), whose body starts at `body` as errors count, and its settings.
pub(crate) fn decode_pref(r: &mut Reader<'_>, body: usize) -> Result<(Chunk, Settings), Error> {
    let decoded = dc_pref(r, &Settings::default())?;
    let mut settings = Settings::default();
    if let Chunk::Pref(c) = &decoded {
        settings = pref_text_settings(&c.prefs, body)?;
    }
    Ok((decoded, settings))
}

/// The settings of a PREF text whose chunk body starts at `body`; bad-pref at the offending line.
pub(crate) fn pref_text_settings(text: &Latin1, body: usize) -> Result<Settings, Error> {
    Settings::from_text(text).or_else(|(msg, line)| fail(Category::BadPref, body + 6 + line, "/pref", msg))
}

/// Decode a FORM OB3D file.
///
/// Strict decoding returns the first problem met (R27).  With
/// `Options { lenient: true }` a chunk whose content cannot be read is kept
/// verbatim as a [`RawChunk`] and named in [`Document::warnings`]; framing and
/// PREF errors stay fatal.
///
/// ```
/// // a FORM holding one chunk the schema does not define: it is kept verbatim (R3)
/// let file = b"FORM\0\0\0\x10OB3DZZZZ\0\0\0\x03abc\0";
/// let doc = ob3d::decode(file, ob3d::Options::default())?;
/// assert!(matches!(doc.chunks.as_slice(), [ob3d::Chunk::Raw(raw)] if raw.data == b"abc"));
/// assert_eq!(ob3d::encode(&doc)?, file); // byte for byte
/// # Ok::<(), ob3d::Error>(())
/// ```
pub fn decode(buf: &[u8], options: Options) -> Result<Document, Error> {
    let (chunks, warnings) = CONTAINER.decode_chunks(buf, options.lenient, &FILE_DECODERS)?;
    Ok(Document { chunks, warnings })
}

/// The schema's decoders, for the container's whole-file walk.
const FILE_DECODERS: FileDecoders<Chunk, Settings> =
    FileDecoders { pref: decode_pref, chunk: chunk_decoder, raw: |id, data| Chunk::Raw(RawChunk { id, data }) };

// ------------------------------------------------------------------ tag encoders

fn e_ob3d_name(out: &mut Vec<u8>, t: &Ob3dName, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    let n_namelen = t.name.0.len();
    let v_namelen = u16::try_from(n_namelen).map_err(|_| messages::model_too_long("name", "UWORD"))?;
    out.extend_from_slice(&v_namelen.to_be_bytes());
    out.extend_from_slice(&t.name.0);
    Ok(())
}

fn e_ob3d_parent(out: &mut Vec<u8>, t: &Ob3dParent, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.parent.to_be_bytes());
    Ok(())
}

fn e_ob3d_clone(out: &mut Vec<u8>, t: &Ob3dClone, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.clone.to_be_bytes());
    Ok(())
}

fn e_ob3d_rel_surf(out: &mut Vec<u8>, t: &Ob3dRelSurf, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.relsurf.to_be_bytes());
    Ok(())
}

fn e_ob3d_time_stamp(out: &mut Vec<u8>, t: &Ob3dTimeStamp, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.timefloat, std::slice::from_ref(&t.timestamp), "timestamp")?;
    Ok(())
}

fn e_ob3d_cycle(out: &mut Vec<u8>, t: &Ob3dCycle, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.timefloat, std::slice::from_ref(&t.start), "start")?;
    write_floats(out, s.timefloat, std::slice::from_ref(&t.length), "length")?;
    Ok(())
}

fn e_ob3d_interpolation(
    out: &mut Vec<u8>,
    t: &Ob3dInterpolation,
    _s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    out.extend_from_slice(&t.status.0.to_be_bytes());
    Ok(())
}

fn e_ob3d_texture(out: &mut Vec<u8>, t: &Ob3dTexture, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.texture.to_be_bytes());
    Ok(())
}

fn e_ob3d_script(out: &mut Vec<u8>, t: &Ob3dScript, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    let n_namelen = t.name.0.len();
    let v_namelen = u16::try_from(n_namelen).map_err(|_| messages::model_too_long("name", "UWORD"))?;
    out.extend_from_slice(&v_namelen.to_be_bytes());
    out.extend_from_slice(&t.name.0);
    Ok(())
}

fn e_vert_position(out: &mut Vec<u8>, t: &VertPosition, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, &t.position, "position")?;
    Ok(())
}

fn e_vert_velocity(out: &mut Vec<u8>, t: &VertVelocity, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, &t.velocity, "velocity")?;
    Ok(())
}

fn e_spln_basis(out: &mut Vec<u8>, t: &SplnBasis, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.basisnum.0.to_be_bytes());
    Ok(())
}

fn e_spln_nurb_order(out: &mut Vec<u8>, t: &SplnNurbOrder, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.order.to_be_bytes());
    Ok(())
}

fn e_spln_trim_surf(out: &mut Vec<u8>, t: &SplnTrimSurf, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.trimsurf.to_be_bytes());
    Ok(())
}

fn e_spln_nurb_knots(out: &mut Vec<u8>, t: &SplnNurbKnots, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    let n_num = t.knots.len();
    let v_num = u16::try_from(n_num).map_err(|_| messages::model_too_long("knots", "UWORD"))?;
    out.extend_from_slice(&v_num.to_be_bytes());
    write_floats(out, s.float, &t.knots, "knots")?;
    Ok(())
}

fn e_spln_nurb_weights(out: &mut Vec<u8>, t: &SplnNurbWeights, s: &Settings, st: &mut State) -> Result<(), Problem> {
    let c_spln_numpts = match st.spln_numpts {
        Some(v) => u64::from(v),
        None => return Err(Problem::new("weights", messages::state_unknown_text("SPLN_NURBWeights", "spln_numpts"))),
    };
    if t.weights.len() as u64 != c_spln_numpts {
        return Err(messages::model_size_rule("weights", t.weights.len() as u64, c_spln_numpts));
    }
    write_floats(out, s.coorfloat, &t.weights, "weights")?;
    Ok(())
}

fn e_prim_points(out: &mut Vec<u8>, t: &PrimPoints, _s: &Settings, st: &mut State) -> Result<(), Problem> {
    let n_numpts = t.points.len();
    let v_numpts = u32::try_from(n_numpts).map_err(|_| messages::model_too_long("points", "ULONG"))?;
    out.extend_from_slice(&v_numpts.to_be_bytes());
    st.prim_numpts = Some(v_numpts);
    for v in &t.points {
        out.extend_from_slice(&v.to_be_bytes());
    }
    Ok(())
}

fn e_prim_poly_smoothing(
    out: &mut Vec<u8>,
    t: &PrimPolySmoothing,
    _s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    out.extend_from_slice(&t.smoothing.0.to_be_bytes());
    Ok(())
}

fn e_prim_surf_basis(out: &mut Vec<u8>, t: &PrimSurfBasis, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.ubasis.0.to_be_bytes());
    out.extend_from_slice(&t.vbasis.0.to_be_bytes());
    Ok(())
}

fn e_prim_nurb_order(out: &mut Vec<u8>, t: &PrimNurbOrder, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.uorder.to_be_bytes());
    out.extend_from_slice(&t.vorder.to_be_bytes());
    Ok(())
}

fn e_prim_contours(out: &mut Vec<u8>, t: &PrimContours, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.ucon.to_be_bytes());
    out.extend_from_slice(&t.vcon.to_be_bytes());
    Ok(())
}

fn e_prim_nurb_knots(out: &mut Vec<u8>, t: &PrimNurbKnots, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    let n_unum = t.uknots.len();
    let v_unum = u16::try_from(n_unum).map_err(|_| messages::model_too_long("uknots", "UWORD"))?;
    out.extend_from_slice(&v_unum.to_be_bytes());
    let n_vnum = t.vknots.len();
    let v_vnum = u16::try_from(n_vnum).map_err(|_| messages::model_too_long("vknots", "UWORD"))?;
    out.extend_from_slice(&v_vnum.to_be_bytes());
    write_floats(out, s.float, &t.uknots, "uknots")?;
    write_floats(out, s.float, &t.vknots, "vknots")?;
    Ok(())
}

fn e_prim_nurb_weights(out: &mut Vec<u8>, t: &PrimNurbWeights, s: &Settings, st: &mut State) -> Result<(), Problem> {
    let c_prim_numpts = match st.prim_numpts {
        Some(v) => u64::from(v),
        None => return Err(Problem::new("weights", messages::state_unknown_text("PRIM_NURBWeights", "prim_numpts"))),
    };
    if t.weights.len() as u64 != c_prim_numpts {
        return Err(messages::model_size_rule("weights", t.weights.len() as u64, c_prim_numpts));
    }
    write_floats(out, s.coorfloat, &t.weights, "weights")?;
    Ok(())
}

fn e_prim_texture_space(out: &mut Vec<u8>, t: &PrimTextureSpace, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, std::slice::from_ref(&t.umin), "umin")?;
    write_floats(out, s.float, std::slice::from_ref(&t.vmin), "vmin")?;
    write_floats(out, s.float, std::slice::from_ref(&t.umax), "umax")?;
    write_floats(out, s.float, std::slice::from_ref(&t.vmax), "vmax")?;
    Ok(())
}

fn e_prim_prism(out: &mut Vec<u8>, t: &PrimPrism, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.hierindex.to_be_bytes());
    Ok(())
}

fn e_prim_surface_revolution(
    out: &mut Vec<u8>,
    t: &PrimSurfaceRevolution,
    s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    out.extend_from_slice(&t.axis.0.to_be_bytes());
    write_floats(out, s.float, std::slice::from_ref(&t.anglerev), "anglerev")?;
    Ok(())
}

fn e_prim_semi_infinite_space(
    out: &mut Vec<u8>,
    t: &PrimSemiInfiniteSpace,
    s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, &t.vec_1, "vec1")?;
    write_floats(out, s.coorfloat, &t.vec_2, "vec2")?;
    Ok(())
}

fn e_prim_ri_sphere(out: &mut Vec<u8>, t: &PrimRiSphere, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.radius), "radius")?;
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.zmin), "zmin")?;
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.zmax), "zmax")?;
    write_floats(out, s.float, std::slice::from_ref(&t.thetamax), "thetamax")?;
    Ok(())
}

fn e_prim_ri_cone(out: &mut Vec<u8>, t: &PrimRiCone, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.radius), "radius")?;
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.height), "height")?;
    write_floats(out, s.float, std::slice::from_ref(&t.thetamax), "thetamax")?;
    Ok(())
}

fn e_prim_ri_disk(out: &mut Vec<u8>, t: &PrimRiDisk, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.radius), "radius")?;
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.height), "height")?;
    write_floats(out, s.float, std::slice::from_ref(&t.thetamax), "thetamax")?;
    Ok(())
}

fn e_prim_ri_cylinder(out: &mut Vec<u8>, t: &PrimRiCylinder, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.radius), "radius")?;
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.zmin), "zmin")?;
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.zmax), "zmax")?;
    write_floats(out, s.float, std::slice::from_ref(&t.thetamax), "thetamax")?;
    Ok(())
}

fn e_prim_hyperboloid(out: &mut Vec<u8>, t: &PrimHyperboloid, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, &t.point_1, "point1")?;
    write_floats(out, s.coorfloat, &t.point_2, "point2")?;
    write_floats(out, s.float, std::slice::from_ref(&t.thetamax), "thetamax")?;
    Ok(())
}

fn e_prim_ri_paraboloid(out: &mut Vec<u8>, t: &PrimRiParaboloid, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.radiusmax), "radiusmax")?;
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.zmin), "zmin")?;
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.zmax), "zmax")?;
    write_floats(out, s.float, std::slice::from_ref(&t.thetamax), "thetamax")?;
    Ok(())
}

fn e_prim_ri_torus(out: &mut Vec<u8>, t: &PrimRiTorus, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.majorrad), "majorrad")?;
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.minorrad), "minorrad")?;
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.phimin), "phimin")?;
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.phimax), "phimax")?;
    write_floats(out, s.float, std::slice::from_ref(&t.thetamax), "thetamax")?;
    Ok(())
}

fn e_hier_type(out: &mut Vec<u8>, t: &HierType, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.type_.0.to_be_bytes());
    Ok(())
}

fn e_hier_custom_type_name(
    out: &mut Vec<u8>,
    t: &HierCustomTypeName,
    _s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    let n_namelen = t.name.0.len();
    let v_namelen = u16::try_from(n_namelen).map_err(|_| messages::model_too_long("name", "UWORD"))?;
    out.extend_from_slice(&v_namelen.to_be_bytes());
    out.extend_from_slice(&t.name.0);
    Ok(())
}

fn e_hier_hier_status(out: &mut Vec<u8>, t: &HierHierStatus, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.status.0.to_be_bytes());
    Ok(())
}

fn e_hier_bounding_box(out: &mut Vec<u8>, t: &HierBoundingBox, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, &t.low, "low")?;
    write_floats(out, s.float, &t.high, "high")?;
    Ok(())
}

fn e_hier_lamp_type(out: &mut Vec<u8>, t: &HierLampType, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.lamptype.0.to_be_bytes());
    Ok(())
}

fn e_hier_size(out: &mut Vec<u8>, t: &HierSize, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, &t.size, "size")?;
    Ok(())
}

fn e_hier_shear(out: &mut Vec<u8>, t: &HierShear, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, &t.shear, "shear")?;
    Ok(())
}

fn e_hier_local_origin(out: &mut Vec<u8>, t: &HierLocalOrigin, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, &t.locorig, "locorig")?;
    Ok(())
}

fn e_hier_velocity(out: &mut Vec<u8>, t: &HierVelocity, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, &t.velocity, "velocity")?;
    Ok(())
}

fn e_hier_axes(out: &mut Vec<u8>, t: &HierAxes, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, &t.axes, "axes")?;
    Ok(())
}

fn e_hier_ypr_angles(out: &mut Vec<u8>, t: &HierYprAngles, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, &t.yprang, "yprang")?;
    Ok(())
}

fn e_hier_xyz_angles(out: &mut Vec<u8>, t: &HierXyzAngles, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, &t.xyzang, "xyzang")?;
    Ok(())
}

fn e_hier_translate(out: &mut Vec<u8>, t: &HierTranslate, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, &t.trans, "trans")?;
    Ok(())
}

fn e_hier_rel_ypr_angles(
    out: &mut Vec<u8>,
    t: &HierRelYprAngles,
    s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    write_floats(out, s.float, &t.yprang, "yprang")?;
    Ok(())
}

fn e_hier_rel_xyz_angles(
    out: &mut Vec<u8>,
    t: &HierRelXyzAngles,
    s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    write_floats(out, s.float, &t.xyzang, "xyzang")?;
    Ok(())
}

fn e_obsv_observer_hierarchy(
    out: &mut Vec<u8>,
    t: &ObsvObserverHierarchy,
    _s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    out.extend_from_slice(&t.index.to_be_bytes());
    Ok(())
}

fn e_obsv_target_hierarchy(
    out: &mut Vec<u8>,
    t: &ObsvTargetHierarchy,
    _s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    out.extend_from_slice(&t.index.to_be_bytes());
    Ok(())
}

fn e_obsv_observer(out: &mut Vec<u8>, t: &ObsvObserver, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, &t.observer, "Observer")?;
    Ok(())
}

fn e_obsv_target(out: &mut Vec<u8>, t: &ObsvTarget, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, &t.target, "Target")?;
    Ok(())
}

fn e_obsv_distance(out: &mut Vec<u8>, t: &ObsvDistance, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, &t.distance, "Distance")?;
    Ok(())
}

fn e_obsv_orientation(out: &mut Vec<u8>, t: &ObsvOrientation, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, &t.yprang, "yprang")?;
    Ok(())
}

fn e_obsv_tilt(out: &mut Vec<u8>, t: &ObsvTilt, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, std::slice::from_ref(&t.tilt), "tilt")?;
    Ok(())
}

fn e_obsv_field_of_view(out: &mut Vec<u8>, t: &ObsvFieldOfView, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, std::slice::from_ref(&t.fieldofview), "fieldofview")?;
    Ok(())
}

fn e_obsv_recording_medium(
    out: &mut Vec<u8>,
    t: &ObsvRecordingMedium,
    s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    write_floats(out, s.float, std::slice::from_ref(&t.recwidth), "recwidth")?;
    write_floats(out, s.float, std::slice::from_ref(&t.recheight), "recheight")?;
    Ok(())
}

fn e_obsv_focal_length(out: &mut Vec<u8>, t: &ObsvFocalLength, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, std::slice::from_ref(&t.focal_length), "FocalLength")?;
    Ok(())
}

fn e_obsv_aperture(out: &mut Vec<u8>, t: &ObsvAperture, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, std::slice::from_ref(&t.aperture), "aperture")?;
    Ok(())
}

fn e_obsv_stop_number(out: &mut Vec<u8>, t: &ObsvStopNumber, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, std::slice::from_ref(&t.stopnum), "stopnum")?;
    Ok(())
}

fn e_obsv_shutter_speed(out: &mut Vec<u8>, t: &ObsvShutterSpeed, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, std::slice::from_ref(&t.shutspeed), "shutspeed")?;
    Ok(())
}

fn e_obsv_separation(out: &mut Vec<u8>, t: &ObsvSeparation, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, std::slice::from_ref(&t.separation), "separation")?;
    Ok(())
}

fn e_disp_window_parms(out: &mut Vec<u8>, t: &DispWindowParms, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.left.to_be_bytes());
    out.extend_from_slice(&t.top.to_be_bytes());
    out.extend_from_slice(&t.width.to_be_bytes());
    out.extend_from_slice(&t.height.to_be_bytes());
    Ok(())
}

fn e_disp_view_status(out: &mut Vec<u8>, t: &DispViewStatus, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.viewstatus.0.to_be_bytes());
    Ok(())
}

fn e_disp_frame_rate(out: &mut Vec<u8>, t: &DispFrameRate, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, std::slice::from_ref(&t.framerate), "framerate")?;
    Ok(())
}

fn e_back_ground_texture(
    out: &mut Vec<u8>,
    t: &BackGroundTexture,
    _s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    out.extend_from_slice(&t.texindex.to_be_bytes());
    Ok(())
}

fn e_back_sky_texture(out: &mut Vec<u8>, t: &BackSkyTexture, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.texindex.to_be_bytes());
    Ok(())
}

fn e_back_enviro_texture(
    out: &mut Vec<u8>,
    t: &BackEnviroTexture,
    _s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    out.extend_from_slice(&t.texindex.to_be_bytes());
    Ok(())
}

fn e_attr_colour_size(out: &mut Vec<u8>, t: &AttrColourSize, _s: &Settings, st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.cols.to_be_bytes());
    st.cols = u32::from(t.cols);
    Ok(())
}

fn e_attr_diffuse(out: &mut Vec<u8>, t: &AttrDiffuse, s: &Settings, st: &mut State) -> Result<(), Problem> {
    let c_cols = u64::from(st.cols);
    if t.diffuse.len() as u64 != c_cols {
        return Err(messages::model_size_rule("diffuse", t.diffuse.len() as u64, c_cols));
    }
    write_floats(out, s.attfloat, &t.diffuse, "diffuse")?;
    Ok(())
}

fn e_attr_reflect(out: &mut Vec<u8>, t: &AttrReflect, s: &Settings, st: &mut State) -> Result<(), Problem> {
    let c_cols = u64::from(st.cols);
    if t.reflect.len() as u64 != c_cols {
        return Err(messages::model_size_rule("reflect", t.reflect.len() as u64, c_cols));
    }
    write_floats(out, s.attfloat, &t.reflect, "reflect")?;
    Ok(())
}

fn e_attr_transmit(out: &mut Vec<u8>, t: &AttrTransmit, s: &Settings, st: &mut State) -> Result<(), Problem> {
    let c_cols = u64::from(st.cols);
    if t.transmit.len() as u64 != c_cols {
        return Err(messages::model_size_rule("transmit", t.transmit.len() as u64, c_cols));
    }
    write_floats(out, s.attfloat, &t.transmit, "transmit")?;
    Ok(())
}

fn e_attr_ambient(out: &mut Vec<u8>, t: &AttrAmbient, s: &Settings, st: &mut State) -> Result<(), Problem> {
    let c_cols = u64::from(st.cols);
    if t.ambient.len() as u64 != c_cols {
        return Err(messages::model_size_rule("ambient", t.ambient.len() as u64, c_cols));
    }
    write_floats(out, s.attfloat, &t.ambient, "ambient")?;
    Ok(())
}

fn e_attr_illumin(out: &mut Vec<u8>, t: &AttrIllumin, s: &Settings, st: &mut State) -> Result<(), Problem> {
    let c_cols = u64::from(st.cols);
    if t.illumin.len() as u64 != c_cols {
        return Err(messages::model_size_rule("illumin", t.illumin.len() as u64, c_cols));
    }
    write_floats(out, s.attfloat, &t.illumin, "illumin")?;
    Ok(())
}

fn e_attr_opacity(out: &mut Vec<u8>, t: &AttrOpacity, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.attfloat, std::slice::from_ref(&t.opacity), "opacity")?;
    Ok(())
}

fn e_attr_index_refract(out: &mut Vec<u8>, t: &AttrIndexRefract, s: &Settings, st: &mut State) -> Result<(), Problem> {
    let c_cols = u64::from(st.cols);
    if t.indexref.len() as u64 != c_cols {
        return Err(messages::model_size_rule("indexref", t.indexref.len() as u64, c_cols));
    }
    write_floats(out, s.float, &t.indexref, "indexref")?;
    Ok(())
}

fn e_attr_spec_high_light(
    out: &mut Vec<u8>,
    t: &AttrSpecHighLight,
    s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    write_floats(out, s.attfloat, std::slice::from_ref(&t.specularpercent), "specularpercent")?;
    write_floats(out, s.attfloat, std::slice::from_ref(&t.roughness), "roughness")?;
    Ok(())
}

fn e_attr_phong_high_light(
    out: &mut Vec<u8>,
    t: &AttrPhongHighLight,
    s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    write_floats(out, s.attfloat, std::slice::from_ref(&t.phongpercent), "phongpercent")?;
    write_floats(out, s.attfloat, std::slice::from_ref(&t.phongsize), "phongsize")?;
    Ok(())
}

fn e_attr_highlight_colour(
    out: &mut Vec<u8>,
    t: &AttrHighlightColour,
    s: &Settings,
    st: &mut State,
) -> Result<(), Problem> {
    let c_cols = u64::from(st.cols);
    if t.highlight.len() as u64 != c_cols {
        return Err(messages::model_size_rule("highlight", t.highlight.len() as u64, c_cols));
    }
    write_floats(out, s.attfloat, &t.highlight, "highlight")?;
    Ok(())
}

fn e_attr_light_intensity(
    out: &mut Vec<u8>,
    t: &AttrLightIntensity,
    s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    write_floats(out, s.attfloat, std::slice::from_ref(&t.intensity), "intensity")?;
    Ok(())
}

fn e_attr_light_direction(
    out: &mut Vec<u8>,
    t: &AttrLightDirection,
    s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, &t.dir, "dir")?;
    Ok(())
}

fn e_attr_cone_light(out: &mut Vec<u8>, t: &AttrConeLight, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, std::slice::from_ref(&t.coneangle), "coneangle")?;
    write_floats(out, s.float, std::slice::from_ref(&t.conedeltaangle), "conedeltaangle")?;
    write_floats(out, s.float, std::slice::from_ref(&t.beamdistrib), "beamdistrib")?;
    Ok(())
}

fn e_attr_area_light(out: &mut Vec<u8>, t: &AttrAreaLight, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.width.to_be_bytes());
    out.extend_from_slice(&t.height.to_be_bytes());
    Ok(())
}

fn e_attr_fog(out: &mut Vec<u8>, t: &AttrFog, s: &Settings, st: &mut State) -> Result<(), Problem> {
    let c_cols = u64::from(st.cols);
    if t.col.len() as u64 != c_cols {
        return Err(messages::model_size_rule("col", t.col.len() as u64, c_cols));
    }
    write_floats(out, s.attfloat, &t.col, "col")?;
    write_floats(out, s.float, std::slice::from_ref(&t.mindist), "mindist")?;
    Ok(())
}

fn e_attr_depth_cue(out: &mut Vec<u8>, t: &AttrDepthCue, s: &Settings, st: &mut State) -> Result<(), Problem> {
    let c_cols = u64::from(st.cols);
    if t.col.len() as u64 != c_cols {
        return Err(messages::model_size_rule("col", t.col.len() as u64, c_cols));
    }
    write_floats(out, s.attfloat, &t.col, "col")?;
    write_floats(out, s.float, std::slice::from_ref(&t.mindist), "mindist")?;
    write_floats(out, s.float, std::slice::from_ref(&t.maxdist), "maxdist")?;
    Ok(())
}

fn e_attr_environ_illumin(
    out: &mut Vec<u8>,
    t: &AttrEnvironIllumin,
    s: &Settings,
    st: &mut State,
) -> Result<(), Problem> {
    let c_cols = u64::from(st.cols);
    if t.illum.len() as u64 != c_cols {
        return Err(messages::model_size_rule("illum", t.illum.len() as u64, c_cols));
    }
    write_floats(out, s.attfloat, &t.illum, "illum")?;
    Ok(())
}

fn e_attr_env_index_refract(
    out: &mut Vec<u8>,
    t: &AttrEnvIndexRefract,
    s: &Settings,
    _st: &mut State,
) -> Result<(), Problem> {
    write_floats(out, s.float, std::slice::from_ref(&t.index), "index")?;
    Ok(())
}

fn e_txtr_default(out: &mut Vec<u8>, t: &TxtrDefault, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.attindex.to_be_bytes());
    Ok(())
}

fn e_txtr_render_type(out: &mut Vec<u8>, t: &TxtrRenderType, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.rendertype.0.to_be_bytes());
    Ok(())
}

fn e_txtr_space(out: &mut Vec<u8>, t: &TxtrSpace, _s: &Settings, st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.size.to_be_bytes());
    st.size = u32::from(t.size);
    Ok(())
}

fn e_txtr_bounding_box(out: &mut Vec<u8>, t: &TxtrBoundingBox, s: &Settings, st: &mut State) -> Result<(), Problem> {
    let c_size = u64::from(st.size);
    if t.low.len() as u64 != c_size {
        return Err(messages::model_size_rule("low", t.low.len() as u64, c_size));
    }
    write_floats(out, s.coorfloat, &t.low, "low")?;
    let c_size = u64::from(st.size);
    if t.high.len() as u64 != c_size {
        return Err(messages::model_size_rule("high", t.high.len() as u64, c_size));
    }
    write_floats(out, s.coorfloat, &t.high, "high")?;
    Ok(())
}

fn e_txtr_center(out: &mut Vec<u8>, t: &TxtrCenter, s: &Settings, st: &mut State) -> Result<(), Problem> {
    let c_size = u64::from(st.size);
    if t.cen.len() as u64 != c_size {
        return Err(messages::model_size_rule("cen", t.cen.len() as u64, c_size));
    }
    write_floats(out, s.coorfloat, &t.cen, "cen")?;
    Ok(())
}

fn e_txtr_bit_map(out: &mut Vec<u8>, t: &TxtrBitMap, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    let n_namelen = t.name.0.len();
    let v_namelen = u16::try_from(n_namelen).map_err(|_| messages::model_too_long("name", "UWORD"))?;
    out.extend_from_slice(&v_namelen.to_be_bytes());
    out.extend_from_slice(&t.name.0);
    out.extend_from_slice(&t.channel.to_be_bytes());
    Ok(())
}

fn e_txtr_checker(out: &mut Vec<u8>, t: &TxtrChecker, s: &Settings, st: &mut State) -> Result<(), Problem> {
    let c_size = u64::from(st.size);
    if t.scale.len() as u64 != c_size {
        return Err(messages::model_size_rule("scale", t.scale.len() as u64, c_size));
    }
    write_floats(out, s.coorfloat, &t.scale, "scale")?;
    for v in &t.att {
        out.extend_from_slice(&v.to_be_bytes());
    }
    Ok(())
}

fn e_txtr_gradient(out: &mut Vec<u8>, t: &TxtrGradient, _s: &Settings, st: &mut State) -> Result<(), Problem> {
    let c_size = u64::from(st.size);
    if t.att.len() as u64 != c_size * 2 {
        return Err(messages::model_size_rule("att", t.att.len() as u64, c_size * 2));
    }
    for v in &t.att {
        out.extend_from_slice(&v.to_be_bytes());
    }
    Ok(())
}

fn e_txtr_brick(out: &mut Vec<u8>, t: &TxtrBrick, s: &Settings, st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.coorfloat, std::slice::from_ref(&t.mortscale), "mortscale")?;
    let c_size = u64::from(st.size);
    if t.scale.len() as u64 != c_size {
        return Err(messages::model_size_rule("scale", t.scale.len() as u64, c_size));
    }
    write_floats(out, s.coorfloat, &t.scale, "scale")?;
    for v in &t.attindex {
        out.extend_from_slice(&v.to_be_bytes());
    }
    Ok(())
}

fn e_txtr_wood(out: &mut Vec<u8>, t: &TxtrWood, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, std::slice::from_ref(&t.ringscale), "ringscale")?;
    out.extend_from_slice(&t.lightcolour.to_be_bytes());
    out.extend_from_slice(&t.darkcolour.to_be_bytes());
    Ok(())
}

fn e_txtr_wave(out: &mut Vec<u8>, t: &TxtrWave, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&t.displacement.to_be_bytes());
    write_floats(out, s.float, std::slice::from_ref(&t.phase), "phase")?;
    write_floats(out, s.float, std::slice::from_ref(&t.amplitude), "amplitude")?;
    write_floats(out, s.float, std::slice::from_ref(&t.wavelength), "wavelength")?;
    write_floats(out, s.float, std::slice::from_ref(&t.damping), "damping")?;
    Ok(())
}

fn e_txtr_bump_map(out: &mut Vec<u8>, t: &TxtrBumpMap, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    write_floats(out, s.float, std::slice::from_ref(&t.minheight), "minheight")?;
    write_floats(out, s.float, std::slice::from_ref(&t.maxheight), "maxheight")?;
    Ok(())
}

fn e_tags(out: &mut Vec<u8>, tags: &[Tag], s: &Settings, st: &mut State, count_size: usize) -> Result<(), Problem> {
    put_count(out, tags.len(), count_size, "tags")?;
    for (k, tag) in tags.iter().enumerate() {
        out.extend_from_slice(&tag.id().to_be_bytes());
        let done = match tag {
            Tag::Ob3dName(t) => e_ob3d_name(out, t, s, st),
            Tag::Ob3dParent(t) => e_ob3d_parent(out, t, s, st),
            Tag::Ob3dClone(t) => e_ob3d_clone(out, t, s, st),
            Tag::Ob3dRelSurf(t) => e_ob3d_rel_surf(out, t, s, st),
            Tag::Ob3dTimeStamp(t) => e_ob3d_time_stamp(out, t, s, st),
            Tag::Ob3dCycle(t) => e_ob3d_cycle(out, t, s, st),
            Tag::Ob3dInterpolation(t) => e_ob3d_interpolation(out, t, s, st),
            Tag::Ob3dTexture(t) => e_ob3d_texture(out, t, s, st),
            Tag::Ob3dScript(t) => e_ob3d_script(out, t, s, st),
            Tag::VertPosition(t) => e_vert_position(out, t, s, st),
            Tag::VertVelocity(t) => e_vert_velocity(out, t, s, st),
            Tag::SplnBasis(t) => e_spln_basis(out, t, s, st),
            Tag::SplnNurbOrder(t) => e_spln_nurb_order(out, t, s, st),
            Tag::SplnTrimSurf(t) => e_spln_trim_surf(out, t, s, st),
            Tag::SplnNurbKnots(t) => e_spln_nurb_knots(out, t, s, st),
            Tag::SplnNurbWeights(t) => e_spln_nurb_weights(out, t, s, st),
            Tag::PrimPoints(t) => e_prim_points(out, t, s, st),
            Tag::PrimPolySmoothing(t) => e_prim_poly_smoothing(out, t, s, st),
            Tag::PrimSurfBasis(t) => e_prim_surf_basis(out, t, s, st),
            Tag::PrimNurbOrder(t) => e_prim_nurb_order(out, t, s, st),
            Tag::PrimContours(t) => e_prim_contours(out, t, s, st),
            Tag::PrimNurbKnots(t) => e_prim_nurb_knots(out, t, s, st),
            Tag::PrimNurbWeights(t) => e_prim_nurb_weights(out, t, s, st),
            Tag::PrimTextureSpace(t) => e_prim_texture_space(out, t, s, st),
            Tag::PrimRectangularSolid => Ok(()),
            Tag::PrimEllipsoid => Ok(()),
            Tag::PrimPrism(t) => e_prim_prism(out, t, s, st),
            Tag::PrimSurfaceRevolution(t) => e_prim_surface_revolution(out, t, s, st),
            Tag::PrimSemiInfiniteSpace(t) => e_prim_semi_infinite_space(out, t, s, st),
            Tag::PrimRiSphere(t) => e_prim_ri_sphere(out, t, s, st),
            Tag::PrimRiCone(t) => e_prim_ri_cone(out, t, s, st),
            Tag::PrimRiDisk(t) => e_prim_ri_disk(out, t, s, st),
            Tag::PrimRiCylinder(t) => e_prim_ri_cylinder(out, t, s, st),
            Tag::PrimHyperboloid(t) => e_prim_hyperboloid(out, t, s, st),
            Tag::PrimRiParaboloid(t) => e_prim_ri_paraboloid(out, t, s, st),
            Tag::PrimRiTorus(t) => e_prim_ri_torus(out, t, s, st),
            Tag::HierType(t) => e_hier_type(out, t, s, st),
            Tag::HierCustomTypeName(t) => e_hier_custom_type_name(out, t, s, st),
            Tag::HierHierStatus(t) => e_hier_hier_status(out, t, s, st),
            Tag::HierBoundingBox(t) => e_hier_bounding_box(out, t, s, st),
            Tag::HierLampType(t) => e_hier_lamp_type(out, t, s, st),
            Tag::HierSize(t) => e_hier_size(out, t, s, st),
            Tag::HierShear(t) => e_hier_shear(out, t, s, st),
            Tag::HierLocalOrigin(t) => e_hier_local_origin(out, t, s, st),
            Tag::HierVelocity(t) => e_hier_velocity(out, t, s, st),
            Tag::HierAxes(t) => e_hier_axes(out, t, s, st),
            Tag::HierYprAngles(t) => e_hier_ypr_angles(out, t, s, st),
            Tag::HierXyzAngles(t) => e_hier_xyz_angles(out, t, s, st),
            Tag::HierTranslate(t) => e_hier_translate(out, t, s, st),
            Tag::HierRelYprAngles(t) => e_hier_rel_ypr_angles(out, t, s, st),
            Tag::HierRelXyzAngles(t) => e_hier_rel_xyz_angles(out, t, s, st),
            Tag::ObsvObserverHierarchy(t) => e_obsv_observer_hierarchy(out, t, s, st),
            Tag::ObsvTargetHierarchy(t) => e_obsv_target_hierarchy(out, t, s, st),
            Tag::ObsvObserver(t) => e_obsv_observer(out, t, s, st),
            Tag::ObsvTarget(t) => e_obsv_target(out, t, s, st),
            Tag::ObsvDistance(t) => e_obsv_distance(out, t, s, st),
            Tag::ObsvOrientation(t) => e_obsv_orientation(out, t, s, st),
            Tag::ObsvTilt(t) => e_obsv_tilt(out, t, s, st),
            Tag::ObsvFieldOfView(t) => e_obsv_field_of_view(out, t, s, st),
            Tag::ObsvRecordingMedium(t) => e_obsv_recording_medium(out, t, s, st),
            Tag::ObsvFocalLength(t) => e_obsv_focal_length(out, t, s, st),
            Tag::ObsvAperture(t) => e_obsv_aperture(out, t, s, st),
            Tag::ObsvStopNumber(t) => e_obsv_stop_number(out, t, s, st),
            Tag::ObsvShutterSpeed(t) => e_obsv_shutter_speed(out, t, s, st),
            Tag::ObsvSeparation(t) => e_obsv_separation(out, t, s, st),
            Tag::DispWindowParms(t) => e_disp_window_parms(out, t, s, st),
            Tag::DispViewStatus(t) => e_disp_view_status(out, t, s, st),
            Tag::DispFrameRate(t) => e_disp_frame_rate(out, t, s, st),
            Tag::BackGroundTexture(t) => e_back_ground_texture(out, t, s, st),
            Tag::BackSkyTexture(t) => e_back_sky_texture(out, t, s, st),
            Tag::BackEnviroTexture(t) => e_back_enviro_texture(out, t, s, st),
            Tag::AttrColourSize(t) => e_attr_colour_size(out, t, s, st),
            Tag::AttrDiffuse(t) => e_attr_diffuse(out, t, s, st),
            Tag::AttrReflect(t) => e_attr_reflect(out, t, s, st),
            Tag::AttrTransmit(t) => e_attr_transmit(out, t, s, st),
            Tag::AttrAmbient(t) => e_attr_ambient(out, t, s, st),
            Tag::AttrIllumin(t) => e_attr_illumin(out, t, s, st),
            Tag::AttrOpacity(t) => e_attr_opacity(out, t, s, st),
            Tag::AttrIndexRefract(t) => e_attr_index_refract(out, t, s, st),
            Tag::AttrSpecHighLight(t) => e_attr_spec_high_light(out, t, s, st),
            Tag::AttrPhongHighLight(t) => e_attr_phong_high_light(out, t, s, st),
            Tag::AttrHighlightColour(t) => e_attr_highlight_colour(out, t, s, st),
            Tag::AttrLightIntensity(t) => e_attr_light_intensity(out, t, s, st),
            Tag::AttrLightDirection(t) => e_attr_light_direction(out, t, s, st),
            Tag::AttrConeLight(t) => e_attr_cone_light(out, t, s, st),
            Tag::AttrAreaLight(t) => e_attr_area_light(out, t, s, st),
            Tag::AttrFog(t) => e_attr_fog(out, t, s, st),
            Tag::AttrDepthCue(t) => e_attr_depth_cue(out, t, s, st),
            Tag::AttrEnvironIllumin(t) => e_attr_environ_illumin(out, t, s, st),
            Tag::AttrEnvIndexRefract(t) => e_attr_env_index_refract(out, t, s, st),
            Tag::TxtrDefault(t) => e_txtr_default(out, t, s, st),
            Tag::TxtrRenderType(t) => e_txtr_render_type(out, t, s, st),
            Tag::TxtrSpace(t) => e_txtr_space(out, t, s, st),
            Tag::TxtrBoundingBox(t) => e_txtr_bounding_box(out, t, s, st),
            Tag::TxtrCenter(t) => e_txtr_center(out, t, s, st),
            Tag::TxtrBitMap(t) => e_txtr_bit_map(out, t, s, st),
            Tag::TxtrChecker(t) => e_txtr_checker(out, t, s, st),
            Tag::TxtrGradient(t) => e_txtr_gradient(out, t, s, st),
            Tag::TxtrBrick(t) => e_txtr_brick(out, t, s, st),
            Tag::TxtrWood(t) => e_txtr_wood(out, t, s, st),
            Tag::TxtrWave(t) => e_txtr_wave(out, t, s, st),
            Tag::TxtrBumpMap(t) => e_txtr_bump_map(out, t, s, st),
        };
        done.map_err(|p| p.within(&format!("/tags/{k}")))?;
    }
    Ok(())
}

// ------------------------------------------------------------------ chunk encoders

fn ec_pref(out: &mut Vec<u8>, c: &PrefChunk, _s: &Settings) -> Result<(), Problem> {
    let lines = u16::try_from(line_count(&c.prefs, "Prefs")?).map_err(|_| messages::model_too_many_lines("Prefs"))?;
    out.extend_from_slice(&lines.to_be_bytes());
    let n_prefsize = c.prefs.0.len();
    let v_prefsize = u32::try_from(n_prefsize).map_err(|_| messages::model_too_long("Prefs", "ULONG"))?;
    out.extend_from_slice(&v_prefsize.to_be_bytes());
    out.extend_from_slice(&c.prefs.0);
    Ok(())
}

fn er_macr(out: &mut Vec<u8>, rec: &MacrRecord, _s: &Settings, _st: &mut State) -> Result<(), Problem> {
    let n_namelen = rec.name.0.len();
    let v_namelen = u16::try_from(n_namelen).map_err(|_| messages::model_too_long("name", "UWORD"))?;
    out.extend_from_slice(&v_namelen.to_be_bytes());
    out.extend_from_slice(&rec.name.0);
    let n_macsize = rec.macro_.0.len();
    let v_macsize = u32::try_from(n_macsize).map_err(|_| messages::model_too_long("Macro", "ULONG"))?;
    out.extend_from_slice(&v_macsize.to_be_bytes());
    let lines =
        u16::try_from(line_count(&rec.macro_, "Macro")?).map_err(|_| messages::model_too_many_lines("Macro"))?;
    out.extend_from_slice(&lines.to_be_bytes());
    out.extend_from_slice(&rec.macro_.0);
    Ok(())
}

fn ec_macr(out: &mut Vec<u8>, c: &MacrChunk, s: &Settings) -> Result<(), Problem> {
    put_count(out, c.records.len(), 4, "records")?;
    for (k, rec) in c.records.iter().enumerate() {
        er_macr(out, rec, s, &mut State::new()).map_err(|p| p.within(&format!("/records/{k}")))?;
    }
    Ok(())
}

fn er_sbas(out: &mut Vec<u8>, rec: &SbasRecord, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    out.extend_from_slice(&rec.basisnum.0.to_be_bytes());
    out.extend_from_slice(&rec.step.to_be_bytes());
    write_floats(out, s.coorfloat, &rec.basis, "Basis")?;
    Ok(())
}

fn ec_sbas(out: &mut Vec<u8>, c: &SbasChunk, s: &Settings) -> Result<(), Problem> {
    put_count(out, c.records.len(), 4, "records")?;
    for (k, rec) in c.records.iter().enumerate() {
        er_sbas(out, rec, s, &mut State::new()).map_err(|p| p.within(&format!("/records/{k}")))?;
    }
    Ok(())
}

fn er_trgb(out: &mut Vec<u8>, rec: &TrgbRecord, s: &Settings, _st: &mut State) -> Result<(), Problem> {
    let n_num_colours = rec.to_rgb.len();
    if n_num_colours % 3 != 0 {
        return Err(messages::model_multiple("ToRGB", 3));
    }
    let n_num_colours = n_num_colours / 3;
    let v_num_colours = u16::try_from(n_num_colours).map_err(|_| messages::model_too_long("ToRGB", "UWORD"))?;
    out.extend_from_slice(&v_num_colours.to_be_bytes());
    write_floats(out, s.float, &rec.to_rgb, "ToRGB")?;
    Ok(())
}

fn ec_trgb(out: &mut Vec<u8>, c: &TrgbChunk, s: &Settings) -> Result<(), Problem> {
    put_count(out, c.records.len(), 4, "records")?;
    for (k, rec) in c.records.iter().enumerate() {
        er_trgb(out, rec, s, &mut State::new()).map_err(|p| p.within(&format!("/records/{k}")))?;
    }
    Ok(())
}

fn er_vert(out: &mut Vec<u8>, rec: &VertRecord, s: &Settings, st: &mut State) -> Result<(), Problem> {
    e_tags(out, &rec.tags, s, st, 4)?;
    Ok(())
}

fn ec_vert(out: &mut Vec<u8>, c: &VertChunk, s: &Settings) -> Result<(), Problem> {
    put_count(out, c.records.len(), 4, "records")?;
    for (k, rec) in c.records.iter().enumerate() {
        er_vert(out, rec, s, &mut State::new()).map_err(|p| p.within(&format!("/records/{k}")))?;
    }
    Ok(())
}

fn er_edge(out: &mut Vec<u8>, rec: &EdgeRecord, s: &Settings, st: &mut State) -> Result<(), Problem> {
    for v in &rec.points {
        out.extend_from_slice(&v.to_be_bytes());
    }
    e_tags(out, &rec.tags, s, st, 4)?;
    Ok(())
}

fn ec_edge(out: &mut Vec<u8>, c: &EdgeChunk, s: &Settings) -> Result<(), Problem> {
    put_count(out, c.records.len(), 4, "records")?;
    for (k, rec) in c.records.iter().enumerate() {
        er_edge(out, rec, s, &mut State::new()).map_err(|p| p.within(&format!("/records/{k}")))?;
    }
    Ok(())
}

fn er_spln(out: &mut Vec<u8>, rec: &SplnRecord, s: &Settings, st: &mut State) -> Result<(), Problem> {
    let n_numpts = rec.points.len();
    let v_numpts = u32::try_from(n_numpts).map_err(|_| messages::model_too_long("points", "ULONG"))?;
    out.extend_from_slice(&v_numpts.to_be_bytes());
    st.spln_numpts = Some(v_numpts);
    for v in &rec.points {
        out.extend_from_slice(&v.to_be_bytes());
    }
    e_tags(out, &rec.tags, s, st, 4)?;
    Ok(())
}

fn ec_spln(out: &mut Vec<u8>, c: &SplnChunk, s: &Settings) -> Result<(), Problem> {
    put_count(out, c.records.len(), 4, "records")?;
    for (k, rec) in c.records.iter().enumerate() {
        er_spln(out, rec, s, &mut State::new()).map_err(|p| p.within(&format!("/records/{k}")))?;
    }
    Ok(())
}

fn er_prim(out: &mut Vec<u8>, rec: &PrimRecord, s: &Settings, st: &mut State) -> Result<(), Problem> {
    e_tags(out, &rec.tags, s, st, 4)?;
    Ok(())
}

fn ec_prim(out: &mut Vec<u8>, c: &PrimChunk, s: &Settings) -> Result<(), Problem> {
    put_count(out, c.records.len(), 4, "records")?;
    for (k, rec) in c.records.iter().enumerate() {
        er_prim(out, rec, s, &mut State::new()).map_err(|p| p.within(&format!("/records/{k}")))?;
    }
    Ok(())
}

fn er_hier(out: &mut Vec<u8>, rec: &HierRecord, s: &Settings, st: &mut State) -> Result<(), Problem> {
    e_tags(out, &rec.tags, s, st, 4)?;
    Ok(())
}

fn ec_hier(out: &mut Vec<u8>, c: &HierChunk, s: &Settings) -> Result<(), Problem> {
    put_count(out, c.records.len(), 4, "records")?;
    for (k, rec) in c.records.iter().enumerate() {
        er_hier(out, rec, s, &mut State::new()).map_err(|p| p.within(&format!("/records/{k}")))?;
    }
    Ok(())
}

fn er_attr(out: &mut Vec<u8>, rec: &AttrRecord, s: &Settings, st: &mut State) -> Result<(), Problem> {
    e_tags(out, &rec.tags, s, st, 4)?;
    Ok(())
}

fn ec_attr(out: &mut Vec<u8>, c: &AttrChunk, s: &Settings) -> Result<(), Problem> {
    put_count(out, c.records.len(), 4, "records")?;
    for (k, rec) in c.records.iter().enumerate() {
        er_attr(out, rec, s, &mut State::new()).map_err(|p| p.within(&format!("/records/{k}")))?;
    }
    Ok(())
}

fn er_txtr(out: &mut Vec<u8>, rec: &TxtrRecord, s: &Settings, st: &mut State) -> Result<(), Problem> {
    let n_namelen = rec.name.0.len();
    let v_namelen = u16::try_from(n_namelen).map_err(|_| messages::model_too_long("name", "UWORD"))?;
    out.extend_from_slice(&v_namelen.to_be_bytes());
    out.extend_from_slice(&rec.name.0);
    e_tags(out, &rec.tags, s, st, 4)?;
    Ok(())
}

fn ec_txtr(out: &mut Vec<u8>, c: &TxtrChunk, s: &Settings) -> Result<(), Problem> {
    put_count(out, c.records.len(), 4, "records")?;
    for (k, rec) in c.records.iter().enumerate() {
        er_txtr(out, rec, s, &mut State::new()).map_err(|p| p.within(&format!("/records/{k}")))?;
    }
    Ok(())
}

fn ec_back(out: &mut Vec<u8>, c: &BackChunk, s: &Settings) -> Result<(), Problem> {
    let st = &mut State::new();
    e_tags(out, &c.tags, s, st, 4)?;
    Ok(())
}

fn er_obsv(out: &mut Vec<u8>, rec: &ObsvRecord, s: &Settings, st: &mut State) -> Result<(), Problem> {
    e_tags(out, &rec.tags, s, st, 4)?;
    Ok(())
}

fn ec_obsv(out: &mut Vec<u8>, c: &ObsvChunk, s: &Settings) -> Result<(), Problem> {
    put_count(out, c.records.len(), 4, "records")?;
    for (k, rec) in c.records.iter().enumerate() {
        er_obsv(out, rec, s, &mut State::new()).map_err(|p| p.within(&format!("/records/{k}")))?;
    }
    Ok(())
}

fn er_disp(out: &mut Vec<u8>, rec: &DispRecord, s: &Settings, st: &mut State) -> Result<(), Problem> {
    e_tags(out, &rec.tags, s, st, 4)?;
    Ok(())
}

fn ec_disp(out: &mut Vec<u8>, c: &DispChunk, s: &Settings) -> Result<(), Problem> {
    put_count(out, c.records.len(), 4, "records")?;
    for (k, rec) in c.records.iter().enumerate() {
        er_disp(out, rec, s, &mut State::new()).map_err(|p| p.within(&format!("/records/{k}")))?;
    }
    Ok(())
}

pub(crate) fn encode_chunk(out: &mut Vec<u8>, chunk: &Chunk, s: &Settings) -> Result<[u8; 4], Problem> {
    Ok(match chunk {
        Chunk::Pref(c) => {
            ec_pref(out, c, s)?;
            *b"PREF"
        }
        Chunk::Macr(c) => {
            ec_macr(out, c, s)?;
            *b"MACR"
        }
        Chunk::Sbas(c) => {
            ec_sbas(out, c, s)?;
            *b"SBAS"
        }
        Chunk::Trgb(c) => {
            ec_trgb(out, c, s)?;
            *b"TRGB"
        }
        Chunk::Vert(c) => {
            ec_vert(out, c, s)?;
            *b"VERT"
        }
        Chunk::Edge(c) => {
            ec_edge(out, c, s)?;
            *b"EDGE"
        }
        Chunk::Spln(c) => {
            ec_spln(out, c, s)?;
            *b"SPLN"
        }
        Chunk::Prim(c) => {
            ec_prim(out, c, s)?;
            *b"PRIM"
        }
        Chunk::Hier(c) => {
            ec_hier(out, c, s)?;
            *b"HIER"
        }
        Chunk::Attr(c) => {
            ec_attr(out, c, s)?;
            *b"ATTR"
        }
        Chunk::Txtr(c) => {
            ec_txtr(out, c, s)?;
            *b"TXTR"
        }
        Chunk::Back(c) => {
            ec_back(out, c, s)?;
            *b"BACK"
        }
        Chunk::Obsv(c) => {
            ec_obsv(out, c, s)?;
            *b"OBSV"
        }
        Chunk::Disp(c) => {
            ec_disp(out, c, s)?;
            *b"DISP"
        }
        Chunk::Raw(raw) => {
            out.extend_from_slice(&raw.data);
            raw.id
        }
    })
}

/// One record, encoded on its own (the streaming writer's step).
pub(crate) fn encode_record(out: &mut Vec<u8>, record: &Record, s: &Settings) -> Result<(), Problem> {
    match record {
        Record::Macr(rec) => er_macr(out, rec, s, &mut State::new()),
        Record::Sbas(rec) => er_sbas(out, rec, s, &mut State::new()),
        Record::Trgb(rec) => er_trgb(out, rec, s, &mut State::new()),
        Record::Vert(rec) => er_vert(out, rec, s, &mut State::new()),
        Record::Edge(rec) => er_edge(out, rec, s, &mut State::new()),
        Record::Spln(rec) => er_spln(out, rec, s, &mut State::new()),
        Record::Prim(rec) => er_prim(out, rec, s, &mut State::new()),
        Record::Hier(rec) => er_hier(out, rec, s, &mut State::new()),
        Record::Attr(rec) => er_attr(out, rec, s, &mut State::new()),
        Record::Txtr(rec) => er_txtr(out, rec, s, &mut State::new()),
        Record::Obsv(rec) => er_obsv(out, rec, s, &mut State::new()),
        Record::Disp(rec) => er_disp(out, rec, s, &mut State::new()),
    }
}

/// Encode a document; counts, sizes and pads come from the data (R13, R24).
///
/// A model that would not decode back to itself is a `bad-model` error naming
/// the path of the offending value (`/chunks/3/records/0/tags/1/diffuse`).
pub fn encode(doc: &Document) -> Result<Vec<u8>, Error> {
    let settings = settings_of(doc)?;
    let mut out = Vec::with_capacity(1024);
    out.extend_from_slice(b"FORM\0\0\0\0OB3D");
    for (k, chunk) in doc.chunks.iter().enumerate() {
        let start = out.len();
        out.extend_from_slice(&[0u8; 8]);
        let id =
            encode_chunk(&mut out, chunk, &settings).map_err(|p| p.within(&format!("/chunks/{k}")).into_error())?;
        let size = u32::try_from(out.len() - start - 8)
            .map_err(|_| messages::chunk_too_big("").within(&format!("/chunks/{k}")).into_error())?;
        if let Some(head) = out.get_mut(start..start + 8) {
            head[..4].copy_from_slice(&id);
            head[4..].copy_from_slice(&size.to_be_bytes());
        }
        if size & 1 == 1 {
            out.push(0);
        }
    }
    let total = u32::try_from(out.len() - 8).map_err(|_| messages::form_too_big("chunks").into_error())?;
    if let Some(head) = out.get_mut(4..8) {
        head.copy_from_slice(&total.to_be_bytes());
    }
    Ok(out)
}

/// Encode a document into any writer; model errors come back as `InvalidData`.
pub fn write_to<W: std::io::Write>(doc: &Document, w: &mut W) -> std::io::Result<()> {
    let bytes = encode(doc).map_err(|e| std::io::Error::new(std::io::ErrorKind::InvalidData, e))?;
    w.write_all(&bytes)
}
