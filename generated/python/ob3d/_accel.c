/* Generated from schema/ob3d.yaml, schema version 1.37, by ob3d generate v0.2.0; do not edit. */
/* ob3d._accel: the optional accelerator of ob3d.decode (docs/performance.md).
 *
 * The generated C codec reads and checks the file; this module then makes
 * the Python model from the C model, the same classes with the same values
 * as the pure-Python codec makes, each object allocated by its type and its
 * slots filled in place (a dataclass __init__ per object is what it saves).
 * A file the C codec refuses gives None, and the pure-Python codec decodes
 * it again to raise its own error.  bind() checks every class against the
 * slots it was generated for, so a package and an extension of different
 * schemas never meet: bind() fails and the pure-Python codec does it all.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <structmember.h>

#include "ob3d.h"

/* The model this module was generated for, digested (accel.py's fingerprint()):
 * codec.py passes its own to bind(). */
#define MODEL_FINGERPRINT "d161ed073c2fcfa4a1f2755050d895f8"

/* ------------------------------------------------------------ the classes */

typedef struct {
    const char *module; /* under the ob3d package */
    const char *name;
    Py_ssize_t nslots;
    const char *const *slots;
} class_spec;

enum {
    K_IEEESINGLE,
    K_IEEEDOUBLE,
    K_IEEEEXTENDED,
    K_CHARSTRING,
    K_UINT8,
    K_UINT16,
    K_UINT32,
    K_RAWCHUNK,
    K_DOCUMENT,
    K_OB3DNAME,
    K_OB3DPARENT,
    K_OB3DCLONE,
    K_OB3DRELSURF,
    K_OB3DTIMESTAMP,
    K_OB3DCYCLE,
    K_OB3DINTERPOLATION,
    K_OB3DTEXTURE,
    K_OB3DSCRIPT,
    K_VERTPOSITION,
    K_VERTVELOCITY,
    K_SPLNBASIS,
    K_SPLNNURBORDER,
    K_SPLNTRIMSURF,
    K_SPLNNURBKNOTS,
    K_SPLNNURBWEIGHTS,
    K_PRIMPOINTS,
    K_PRIMPOLYSMOOTHING,
    K_PRIMSURFBASIS,
    K_PRIMNURBORDER,
    K_PRIMCONTOURS,
    K_PRIMNURBKNOTS,
    K_PRIMNURBWEIGHTS,
    K_PRIMTEXTURESPACE,
    K_PRIMRECTANGULARSOLID,
    K_PRIMELLIPSOID,
    K_PRIMPRISM,
    K_PRIMSURFACEREVOLUTION,
    K_PRIMSEMIINFINITESPACE,
    K_PRIMRISPHERE,
    K_PRIMRICONE,
    K_PRIMRIDISK,
    K_PRIMRICYLINDER,
    K_PRIMHYPERBOLOID,
    K_PRIMRIPARABOLOID,
    K_PRIMRITORUS,
    K_HIERTYPE,
    K_HIERCUSTOMTYPENAME,
    K_HIERHIERSTATUS,
    K_HIERBOUNDINGBOX,
    K_HIERLAMPTYPE,
    K_HIERSIZE,
    K_HIERSHEAR,
    K_HIERLOCALORIGIN,
    K_HIERVELOCITY,
    K_HIERAXES,
    K_HIERYPRANGLES,
    K_HIERXYZANGLES,
    K_HIERTRANSLATE,
    K_HIERRELYPRANGLES,
    K_HIERRELXYZANGLES,
    K_OBSVOBSERVERHIERARCHY,
    K_OBSVTARGETHIERARCHY,
    K_OBSVOBSERVER,
    K_OBSVTARGET,
    K_OBSVDISTANCE,
    K_OBSVORIENTATION,
    K_OBSVTILT,
    K_OBSVFIELDOFVIEW,
    K_OBSVRECORDINGMEDIUM,
    K_OBSVFOCALLENGTH,
    K_OBSVAPERTURE,
    K_OBSVSTOPNUMBER,
    K_OBSVSHUTTERSPEED,
    K_OBSVSEPARATION,
    K_DISPWINDOWPARMS,
    K_DISPVIEWSTATUS,
    K_DISPFRAMERATE,
    K_BACKGROUNDTEXTURE,
    K_BACKSKYTEXTURE,
    K_BACKENVIROTEXTURE,
    K_ATTRCOLOURSIZE,
    K_ATTRDIFFUSE,
    K_ATTRREFLECT,
    K_ATTRTRANSMIT,
    K_ATTRAMBIENT,
    K_ATTRILLUMIN,
    K_ATTROPACITY,
    K_ATTRINDEXREFRACT,
    K_ATTRSPECHIGHLIGHT,
    K_ATTRPHONGHIGHLIGHT,
    K_ATTRHIGHLIGHTCOLOUR,
    K_ATTRLIGHTINTENSITY,
    K_ATTRLIGHTDIRECTION,
    K_ATTRCONELIGHT,
    K_ATTRAREALIGHT,
    K_ATTRFOG,
    K_ATTRDEPTHCUE,
    K_ATTRENVIRONILLUMIN,
    K_ATTRENVINDEXREFRACT,
    K_TXTRDEFAULT,
    K_TXTRRENDERTYPE,
    K_TXTRSPACE,
    K_TXTRBOUNDINGBOX,
    K_TXTRCENTER,
    K_TXTRBITMAP,
    K_TXTRCHECKER,
    K_TXTRGRADIENT,
    K_TXTRBRICK,
    K_TXTRWOOD,
    K_TXTRWAVE,
    K_TXTRBUMPMAP,
    K_PREFCHUNK,
    K_MACRRECORD,
    K_MACRCHUNK,
    K_SBASRECORD,
    K_SBASCHUNK,
    K_TRGBRECORD,
    K_TRGBCHUNK,
    K_VERTRECORD,
    K_VERTCHUNK,
    K_EDGERECORD,
    K_EDGECHUNK,
    K_SPLNRECORD,
    K_SPLNCHUNK,
    K_PRIMRECORD,
    K_PRIMCHUNK,
    K_HIERRECORD,
    K_HIERCHUNK,
    K_ATTRRECORD,
    K_ATTRCHUNK,
    K_TXTRRECORD,
    K_TXTRCHUNK,
    K_BACKCHUNK,
    K_OBSVRECORD,
    K_OBSVCHUNK,
    K_DISPRECORD,
    K_DISPCHUNK,
    CLASS_COUNT
};

static const char *const slots_IeeeSingle[] = { "bits" };

static const char *const slots_IeeeDouble[] = { "bits" };

static const char *const slots_IeeeExtended[] = { "bits" };

static const char *const slots_CharString[] = { "text" };

static const char *const slots_UInt8[] = { "n" };

static const char *const slots_UInt16[] = { "n" };

static const char *const slots_UInt32[] = { "n" };

static const char *const slots_RawChunk[] = { "id", "data" };

static const char *const slots_Document[] = { "chunks", "warnings" };

static const char *const slots_Ob3dName[] = { "name" };

static const char *const slots_Ob3dParent[] = { "parent" };

static const char *const slots_Ob3dClone[] = { "clone" };

static const char *const slots_Ob3dRelSurf[] = { "relsurf" };

static const char *const slots_Ob3dTimeStamp[] = { "timestamp" };

static const char *const slots_Ob3dCycle[] = { "start", "length" };

static const char *const slots_Ob3dInterpolation[] = { "status" };

static const char *const slots_Ob3dTexture[] = { "texture" };

static const char *const slots_Ob3dScript[] = { "name" };

static const char *const slots_VertPosition[] = { "position" };

static const char *const slots_VertVelocity[] = { "velocity" };

static const char *const slots_SplnBasis[] = { "basisnum" };

static const char *const slots_SplnNurbOrder[] = { "order" };

static const char *const slots_SplnTrimSurf[] = { "trimsurf" };

static const char *const slots_SplnNurbKnots[] = { "knots" };

static const char *const slots_SplnNurbWeights[] = { "weights" };

static const char *const slots_PrimPoints[] = { "points" };

static const char *const slots_PrimPolySmoothing[] = { "smoothing" };

static const char *const slots_PrimSurfBasis[] = { "ubasis", "vbasis" };

static const char *const slots_PrimNurbOrder[] = { "uorder", "vorder" };

static const char *const slots_PrimContours[] = { "ucon", "vcon" };

static const char *const slots_PrimNurbKnots[] = { "uknots", "vknots" };

static const char *const slots_PrimNurbWeights[] = { "weights" };

static const char *const slots_PrimTextureSpace[] = { "umin", "vmin", "umax", "vmax" };

static const char *const slots_PrimPrism[] = { "hierindex" };

static const char *const slots_PrimSurfaceRevolution[] = { "axis", "anglerev" };

static const char *const slots_PrimSemiInfiniteSpace[] = { "vec_1", "vec_2" };

static const char *const slots_PrimRiSphere[] = { "radius", "zmin", "zmax", "thetamax" };

static const char *const slots_PrimRiCone[] = { "radius", "height", "thetamax" };

static const char *const slots_PrimRiDisk[] = { "radius", "height", "thetamax" };

static const char *const slots_PrimRiCylinder[] = { "radius", "zmin", "zmax", "thetamax" };

static const char *const slots_PrimHyperboloid[] = { "point_1", "point_2", "thetamax" };

static const char *const slots_PrimRiParaboloid[] = { "radiusmax", "zmin", "zmax", "thetamax" };

static const char *const slots_PrimRiTorus[] = { "majorrad", "minorrad", "phimin", "phimax", "thetamax" };

static const char *const slots_HierType[] = { "type" };

static const char *const slots_HierCustomTypeName[] = { "name" };

static const char *const slots_HierHierStatus[] = { "status" };

static const char *const slots_HierBoundingBox[] = { "low", "high" };

static const char *const slots_HierLampType[] = { "lamptype" };

static const char *const slots_HierSize[] = { "size" };

static const char *const slots_HierShear[] = { "shear" };

static const char *const slots_HierLocalOrigin[] = { "locorig" };

static const char *const slots_HierVelocity[] = { "velocity" };

static const char *const slots_HierAxes[] = { "axes" };

static const char *const slots_HierYprAngles[] = { "yprang" };

static const char *const slots_HierXyzAngles[] = { "xyzang" };

static const char *const slots_HierTranslate[] = { "trans" };

static const char *const slots_HierRelYprAngles[] = { "yprang" };

static const char *const slots_HierRelXyzAngles[] = { "xyzang" };

static const char *const slots_ObsvObserverHierarchy[] = { "index" };

static const char *const slots_ObsvTargetHierarchy[] = { "index" };

static const char *const slots_ObsvObserver[] = { "observer" };

static const char *const slots_ObsvTarget[] = { "target" };

static const char *const slots_ObsvDistance[] = { "distance" };

static const char *const slots_ObsvOrientation[] = { "yprang" };

static const char *const slots_ObsvTilt[] = { "tilt" };

static const char *const slots_ObsvFieldOfView[] = { "fieldofview" };

static const char *const slots_ObsvRecordingMedium[] = { "recwidth", "recheight" };

static const char *const slots_ObsvFocalLength[] = { "focal_length" };

static const char *const slots_ObsvAperture[] = { "aperture" };

static const char *const slots_ObsvStopNumber[] = { "stopnum" };

static const char *const slots_ObsvShutterSpeed[] = { "shutspeed" };

static const char *const slots_ObsvSeparation[] = { "separation" };

static const char *const slots_DispWindowParms[] = { "left", "top", "width", "height" };

static const char *const slots_DispViewStatus[] = { "viewstatus" };

static const char *const slots_DispFrameRate[] = { "framerate" };

static const char *const slots_BackGroundTexture[] = { "texindex" };

static const char *const slots_BackSkyTexture[] = { "texindex" };

static const char *const slots_BackEnviroTexture[] = { "texindex" };

static const char *const slots_AttrColourSize[] = { "cols" };

static const char *const slots_AttrDiffuse[] = { "diffuse" };

static const char *const slots_AttrReflect[] = { "reflect" };

static const char *const slots_AttrTransmit[] = { "transmit" };

static const char *const slots_AttrAmbient[] = { "ambient" };

static const char *const slots_AttrIllumin[] = { "illumin" };

static const char *const slots_AttrOpacity[] = { "opacity" };

static const char *const slots_AttrIndexRefract[] = { "indexref" };

static const char *const slots_AttrSpecHighLight[] = { "specularpercent", "roughness" };

static const char *const slots_AttrPhongHighLight[] = { "phongpercent", "phongsize" };

static const char *const slots_AttrHighlightColour[] = { "highlight" };

static const char *const slots_AttrLightIntensity[] = { "intensity" };

static const char *const slots_AttrLightDirection[] = { "dir" };

static const char *const slots_AttrConeLight[] = { "coneangle", "conedeltaangle", "beamdistrib" };

static const char *const slots_AttrAreaLight[] = { "width", "height" };

static const char *const slots_AttrFog[] = { "col", "mindist" };

static const char *const slots_AttrDepthCue[] = { "col", "mindist", "maxdist" };

static const char *const slots_AttrEnvironIllumin[] = { "illum" };

static const char *const slots_AttrEnvIndexRefract[] = { "index" };

static const char *const slots_TxtrDefault[] = { "attindex" };

static const char *const slots_TxtrRenderType[] = { "rendertype" };

static const char *const slots_TxtrSpace[] = { "size" };

static const char *const slots_TxtrBoundingBox[] = { "low", "high" };

static const char *const slots_TxtrCenter[] = { "cen" };

static const char *const slots_TxtrBitMap[] = { "name", "channel" };

static const char *const slots_TxtrChecker[] = { "scale", "att" };

static const char *const slots_TxtrGradient[] = { "att" };

static const char *const slots_TxtrBrick[] = { "mortscale", "scale", "attindex" };

static const char *const slots_TxtrWood[] = { "ringscale", "lightcolour", "darkcolour" };

static const char *const slots_TxtrWave[] = { "displacement", "phase", "amplitude", "wavelength", "damping" };

static const char *const slots_TxtrBumpMap[] = { "minheight", "maxheight" };

static const char *const slots_PrefChunk[] = { "prefs" };

static const char *const slots_MacrRecord[] = { "name", "macro" };

static const char *const slots_MacrChunk[] = { "records" };

static const char *const slots_SbasRecord[] = { "basisnum", "step", "basis" };

static const char *const slots_SbasChunk[] = { "records" };

static const char *const slots_TrgbRecord[] = { "to_rgb" };

static const char *const slots_TrgbChunk[] = { "records" };

static const char *const slots_VertRecord[] = { "tags" };

static const char *const slots_VertChunk[] = { "records" };

static const char *const slots_EdgeRecord[] = { "points", "tags" };

static const char *const slots_EdgeChunk[] = { "records" };

static const char *const slots_SplnRecord[] = { "points", "tags" };

static const char *const slots_SplnChunk[] = { "records" };

static const char *const slots_PrimRecord[] = { "tags" };

static const char *const slots_PrimChunk[] = { "records" };

static const char *const slots_HierRecord[] = { "tags" };

static const char *const slots_HierChunk[] = { "records" };

static const char *const slots_AttrRecord[] = { "tags" };

static const char *const slots_AttrChunk[] = { "records" };

static const char *const slots_TxtrRecord[] = { "name", "tags" };

static const char *const slots_TxtrChunk[] = { "records" };

static const char *const slots_BackChunk[] = { "tags" };

static const char *const slots_ObsvRecord[] = { "tags" };

static const char *const slots_ObsvChunk[] = { "records" };

static const char *const slots_DispRecord[] = { "tags" };

static const char *const slots_DispChunk[] = { "records" };

static const class_spec SPECS[CLASS_COUNT] = {
    {"_runtime", "IeeeSingle", 1, slots_IeeeSingle},
    {"_runtime", "IeeeDouble", 1, slots_IeeeDouble},
    {"_runtime", "IeeeExtended", 1, slots_IeeeExtended},
    {"_runtime", "CharString", 1, slots_CharString},
    {"_runtime", "UInt8", 1, slots_UInt8},
    {"_runtime", "UInt16", 1, slots_UInt16},
    {"_runtime", "UInt32", 1, slots_UInt32},
    {"model", "RawChunk", 2, slots_RawChunk},
    {"model", "Document", 2, slots_Document},
    {"model", "Ob3dName", 1, slots_Ob3dName},
    {"model", "Ob3dParent", 1, slots_Ob3dParent},
    {"model", "Ob3dClone", 1, slots_Ob3dClone},
    {"model", "Ob3dRelSurf", 1, slots_Ob3dRelSurf},
    {"model", "Ob3dTimeStamp", 1, slots_Ob3dTimeStamp},
    {"model", "Ob3dCycle", 2, slots_Ob3dCycle},
    {"model", "Ob3dInterpolation", 1, slots_Ob3dInterpolation},
    {"model", "Ob3dTexture", 1, slots_Ob3dTexture},
    {"model", "Ob3dScript", 1, slots_Ob3dScript},
    {"model", "VertPosition", 1, slots_VertPosition},
    {"model", "VertVelocity", 1, slots_VertVelocity},
    {"model", "SplnBasis", 1, slots_SplnBasis},
    {"model", "SplnNurbOrder", 1, slots_SplnNurbOrder},
    {"model", "SplnTrimSurf", 1, slots_SplnTrimSurf},
    {"model", "SplnNurbKnots", 1, slots_SplnNurbKnots},
    {"model", "SplnNurbWeights", 1, slots_SplnNurbWeights},
    {"model", "PrimPoints", 1, slots_PrimPoints},
    {"model", "PrimPolySmoothing", 1, slots_PrimPolySmoothing},
    {"model", "PrimSurfBasis", 2, slots_PrimSurfBasis},
    {"model", "PrimNurbOrder", 2, slots_PrimNurbOrder},
    {"model", "PrimContours", 2, slots_PrimContours},
    {"model", "PrimNurbKnots", 2, slots_PrimNurbKnots},
    {"model", "PrimNurbWeights", 1, slots_PrimNurbWeights},
    {"model", "PrimTextureSpace", 4, slots_PrimTextureSpace},
    {"model", "PrimRectangularSolid", 0, NULL},
    {"model", "PrimEllipsoid", 0, NULL},
    {"model", "PrimPrism", 1, slots_PrimPrism},
    {"model", "PrimSurfaceRevolution", 2, slots_PrimSurfaceRevolution},
    {"model", "PrimSemiInfiniteSpace", 2, slots_PrimSemiInfiniteSpace},
    {"model", "PrimRiSphere", 4, slots_PrimRiSphere},
    {"model", "PrimRiCone", 3, slots_PrimRiCone},
    {"model", "PrimRiDisk", 3, slots_PrimRiDisk},
    {"model", "PrimRiCylinder", 4, slots_PrimRiCylinder},
    {"model", "PrimHyperboloid", 3, slots_PrimHyperboloid},
    {"model", "PrimRiParaboloid", 4, slots_PrimRiParaboloid},
    {"model", "PrimRiTorus", 5, slots_PrimRiTorus},
    {"model", "HierType", 1, slots_HierType},
    {"model", "HierCustomTypeName", 1, slots_HierCustomTypeName},
    {"model", "HierHierStatus", 1, slots_HierHierStatus},
    {"model", "HierBoundingBox", 2, slots_HierBoundingBox},
    {"model", "HierLampType", 1, slots_HierLampType},
    {"model", "HierSize", 1, slots_HierSize},
    {"model", "HierShear", 1, slots_HierShear},
    {"model", "HierLocalOrigin", 1, slots_HierLocalOrigin},
    {"model", "HierVelocity", 1, slots_HierVelocity},
    {"model", "HierAxes", 1, slots_HierAxes},
    {"model", "HierYprAngles", 1, slots_HierYprAngles},
    {"model", "HierXyzAngles", 1, slots_HierXyzAngles},
    {"model", "HierTranslate", 1, slots_HierTranslate},
    {"model", "HierRelYprAngles", 1, slots_HierRelYprAngles},
    {"model", "HierRelXyzAngles", 1, slots_HierRelXyzAngles},
    {"model", "ObsvObserverHierarchy", 1, slots_ObsvObserverHierarchy},
    {"model", "ObsvTargetHierarchy", 1, slots_ObsvTargetHierarchy},
    {"model", "ObsvObserver", 1, slots_ObsvObserver},
    {"model", "ObsvTarget", 1, slots_ObsvTarget},
    {"model", "ObsvDistance", 1, slots_ObsvDistance},
    {"model", "ObsvOrientation", 1, slots_ObsvOrientation},
    {"model", "ObsvTilt", 1, slots_ObsvTilt},
    {"model", "ObsvFieldOfView", 1, slots_ObsvFieldOfView},
    {"model", "ObsvRecordingMedium", 2, slots_ObsvRecordingMedium},
    {"model", "ObsvFocalLength", 1, slots_ObsvFocalLength},
    {"model", "ObsvAperture", 1, slots_ObsvAperture},
    {"model", "ObsvStopNumber", 1, slots_ObsvStopNumber},
    {"model", "ObsvShutterSpeed", 1, slots_ObsvShutterSpeed},
    {"model", "ObsvSeparation", 1, slots_ObsvSeparation},
    {"model", "DispWindowParms", 4, slots_DispWindowParms},
    {"model", "DispViewStatus", 1, slots_DispViewStatus},
    {"model", "DispFrameRate", 1, slots_DispFrameRate},
    {"model", "BackGroundTexture", 1, slots_BackGroundTexture},
    {"model", "BackSkyTexture", 1, slots_BackSkyTexture},
    {"model", "BackEnviroTexture", 1, slots_BackEnviroTexture},
    {"model", "AttrColourSize", 1, slots_AttrColourSize},
    {"model", "AttrDiffuse", 1, slots_AttrDiffuse},
    {"model", "AttrReflect", 1, slots_AttrReflect},
    {"model", "AttrTransmit", 1, slots_AttrTransmit},
    {"model", "AttrAmbient", 1, slots_AttrAmbient},
    {"model", "AttrIllumin", 1, slots_AttrIllumin},
    {"model", "AttrOpacity", 1, slots_AttrOpacity},
    {"model", "AttrIndexRefract", 1, slots_AttrIndexRefract},
    {"model", "AttrSpecHighLight", 2, slots_AttrSpecHighLight},
    {"model", "AttrPhongHighLight", 2, slots_AttrPhongHighLight},
    {"model", "AttrHighlightColour", 1, slots_AttrHighlightColour},
    {"model", "AttrLightIntensity", 1, slots_AttrLightIntensity},
    {"model", "AttrLightDirection", 1, slots_AttrLightDirection},
    {"model", "AttrConeLight", 3, slots_AttrConeLight},
    {"model", "AttrAreaLight", 2, slots_AttrAreaLight},
    {"model", "AttrFog", 2, slots_AttrFog},
    {"model", "AttrDepthCue", 3, slots_AttrDepthCue},
    {"model", "AttrEnvironIllumin", 1, slots_AttrEnvironIllumin},
    {"model", "AttrEnvIndexRefract", 1, slots_AttrEnvIndexRefract},
    {"model", "TxtrDefault", 1, slots_TxtrDefault},
    {"model", "TxtrRenderType", 1, slots_TxtrRenderType},
    {"model", "TxtrSpace", 1, slots_TxtrSpace},
    {"model", "TxtrBoundingBox", 2, slots_TxtrBoundingBox},
    {"model", "TxtrCenter", 1, slots_TxtrCenter},
    {"model", "TxtrBitMap", 2, slots_TxtrBitMap},
    {"model", "TxtrChecker", 2, slots_TxtrChecker},
    {"model", "TxtrGradient", 1, slots_TxtrGradient},
    {"model", "TxtrBrick", 3, slots_TxtrBrick},
    {"model", "TxtrWood", 3, slots_TxtrWood},
    {"model", "TxtrWave", 5, slots_TxtrWave},
    {"model", "TxtrBumpMap", 2, slots_TxtrBumpMap},
    {"model", "PrefChunk", 1, slots_PrefChunk},
    {"model", "MacrRecord", 2, slots_MacrRecord},
    {"model", "MacrChunk", 1, slots_MacrChunk},
    {"model", "SbasRecord", 3, slots_SbasRecord},
    {"model", "SbasChunk", 1, slots_SbasChunk},
    {"model", "TrgbRecord", 1, slots_TrgbRecord},
    {"model", "TrgbChunk", 1, slots_TrgbChunk},
    {"model", "VertRecord", 1, slots_VertRecord},
    {"model", "VertChunk", 1, slots_VertChunk},
    {"model", "EdgeRecord", 2, slots_EdgeRecord},
    {"model", "EdgeChunk", 1, slots_EdgeChunk},
    {"model", "SplnRecord", 2, slots_SplnRecord},
    {"model", "SplnChunk", 1, slots_SplnChunk},
    {"model", "PrimRecord", 1, slots_PrimRecord},
    {"model", "PrimChunk", 1, slots_PrimChunk},
    {"model", "HierRecord", 1, slots_HierRecord},
    {"model", "HierChunk", 1, slots_HierChunk},
    {"model", "AttrRecord", 1, slots_AttrRecord},
    {"model", "AttrChunk", 1, slots_AttrChunk},
    {"model", "TxtrRecord", 2, slots_TxtrRecord},
    {"model", "TxtrChunk", 1, slots_TxtrChunk},
    {"model", "BackChunk", 1, slots_BackChunk},
    {"model", "ObsvRecord", 1, slots_ObsvRecord},
    {"model", "ObsvChunk", 1, slots_ObsvChunk},
    {"model", "DispRecord", 1, slots_DispRecord},
    {"model", "DispChunk", 1, slots_DispChunk},
};

typedef struct {
    PyTypeObject *type;
    Py_ssize_t offset[5];
} bound_class;

static bound_class K[CLASS_COUNT];

enum {
    E_OB3DINTERPOLATIONFLAGS,
    E_HIERTYPEENUM,
    E_HIERSTATUSFLAGS,
    E_HIERLAMPTYPEENUM,
    E_DISPVIEWSTATUSFLAGS,
    E_TXTRRENDERTYPEFLAGS,
    E_PRIMPOLYSMOOTHINGENUM,
    E_PRIMREVOLUTIONAXISENUM,
    E_SBASBASISNUMBERENUM,
    ENUM_COUNT
};

static const char *const ENUM_NAMES[ENUM_COUNT] = { "Ob3dInterpolationFlags", "HierTypeEnum", "HierStatusFlags", "HierLampTypeEnum", "DispViewStatusFlags", "TxtrRenderTypeFlags", "PrimPolySmoothingEnum", "PrimRevolutionAxisEnum", "SbasBasisNumberEnum" };
static PyObject *E[ENUM_COUNT];
static int bound;

/* The offset of slot `name` of `type` (its own or a base's), if it is an object slot. */
static int slot_offset(PyTypeObject *type, const char *name, Py_ssize_t *out) {
    PyObject *d = PyObject_GetAttrString((PyObject *)type, name);
    PyMemberDef *m;
    int ok;
    if (d == NULL) PyErr_Clear();
    ok = d != NULL && Py_IS_TYPE(d, &PyMemberDescr_Type);
    m = ok ? ((PyMemberDescrObject *)d)->d_member : NULL;
    Py_XDECREF(d); /* the class holds the descriptor, and the class is kept */
    if (!ok) {
        PyErr_Format(PyExc_ImportError, "ob3d._accel: %s has no slot %s", type->tp_name, name);
        return -1;
    }
    if (m->type != T_OBJECT_EX || m->offset <= 0 || m->offset + (Py_ssize_t)sizeof(PyObject *) > type->tp_basicsize) {
        PyErr_Format(PyExc_ImportError, "ob3d._accel: %s.%s is not an object slot", type->tp_name, name);
        return -1;
    }
    *out = m->offset;
    return 0;
}

/* How many slots `type` and its bases declare; -1 if one has a __dict__ or
 * declares them in a form this module does not read. */
static Py_ssize_t slot_count(PyTypeObject *type) {
    PyObject *mro = type->tp_mro;
    Py_ssize_t i, n = 0;
    if (type->tp_dictoffset != 0 || mro == NULL || !PyTuple_Check(mro)) return -1;
    for (i = 0; i < PyTuple_GET_SIZE(mro); i++) {
        PyTypeObject *base = (PyTypeObject *)PyTuple_GET_ITEM(mro, i);
        PyObject *slots;
        if (base == &PyBaseObject_Type) continue;
        /* a built-in base has no tp_dict from 3.12 on; the model has none but object */
        if (!(base->tp_flags & Py_TPFLAGS_HEAPTYPE) || base->tp_dict == NULL) return -1;
        slots = PyDict_GetItemString(base->tp_dict, "__slots__");
        if (slots == NULL || !PyTuple_Check(slots)) return -1;
        n += PyTuple_GET_SIZE(slots);
    }
    return n;
}

/* The class, checked: its slots are exactly those it was generated for (a
 * field added to the model but not here would be left unset). */
static int bind_class(int k) {
    const class_spec *spec = &SPECS[k];
    PyObject *module = NULL, *cls = NULL;
    Py_ssize_t i;
    int rc = -1;
    char qualified[64];
    PyOS_snprintf(qualified, sizeof qualified, "ob3d.%s", spec->module);
    module = PyImport_ImportModule(qualified);
    if (module == NULL) goto done;
    cls = PyObject_GetAttrString(module, spec->name);
    if (cls == NULL) goto done;
    if (!PyType_Check(cls) || ((PyTypeObject *)cls)->tp_alloc == NULL) {
        PyErr_Format(PyExc_ImportError, "ob3d._accel: %s is not a class", spec->name);
        goto done;
    }
    if (slot_count((PyTypeObject *)cls) != spec->nslots) {
        PyErr_Format(PyExc_ImportError, "ob3d._accel: %s's slots are not the %zd it was built for", spec->name,
                     spec->nslots);
        goto done;
    }
    for (i = 0; i < spec->nslots; i++) {
        if (slot_offset((PyTypeObject *)cls, spec->slots[i], &K[k].offset[i]) != 0) goto done;
    }
    K[k].type = (PyTypeObject *)cls;
    cls = NULL; /* kept for the life of the process */
    rc = 0;
done:
    Py_XDECREF(cls);
    Py_XDECREF(module);
    return rc;
}

static PyObject *accel_bind(PyObject *self, PyObject *fingerprint) {
    int k;
    (void)self;
    if (!PyUnicode_Check(fingerprint) || PyUnicode_CompareWithASCIIString(fingerprint, MODEL_FINGERPRINT) != 0) {
        PyErr_SetString(PyExc_ImportError, "ob3d._accel was built for another model (schema " OB3D_SCHEMA_VERSION
                                           ", fingerprint " MODEL_FINGERPRINT ")");
        return NULL;
    }
    if (!bound) {
        for (k = 0; k < CLASS_COUNT; k++) {
            if (bind_class(k) != 0) return NULL;
        }
        {
            PyObject *schema = PyImport_ImportModule("ob3d.schema");
            if (schema == NULL) return NULL;
            for (k = 0; k < ENUM_COUNT; k++) {
                E[k] = PyObject_GetAttrString(schema, ENUM_NAMES[k]);
                if (E[k] == NULL) {
                    Py_DECREF(schema);
                    return NULL;
                }
            }
            Py_DECREF(schema);
        }
        bound = 1;
    }
    Py_RETURN_NONE;
}

/* ------------------------------------------------------------ making objects */

/* An object of class k with its slots set to values[0..], whose references
 * it takes; any NULL among them (an error already raised) gives NULL. */
static PyObject *make(int k, PyObject **values) {
    const bound_class *c = &K[k];
    Py_ssize_t i, n = SPECS[k].nslots;
    PyObject *o = NULL;
    for (i = 0; i < n; i++) {
        if (values[i] == NULL) goto fail;
    }
    o = c->type->tp_alloc(c->type, 0);
    if (o == NULL) goto fail;
    for (i = 0; i < n; i++) *(PyObject **)((char *)o + c->offset[i]) = values[i];
    return o;
fail:
    for (i = 0; i < n; i++) Py_XDECREF(values[i]);
    return NULL;
}

/* Integers met again and again (a mesh's vertex indices, its coordinates'
 * bits) are made once per decode: ints are immutable, so sharing one is
 * invisible, and it saves an allocation for most of them.  The float objects
 * holding them are never shared (their slots can be set). */
#define INT_CACHE_BITS 12
static PyObject *int_cache[1u << INT_CACHE_BITS];
static uint32_t int_cache_key[1u << INT_CACHE_BITS];

static PyObject *p_u32(uint32_t v) {
    uint32_t slot = (uint32_t)(v * 2654435761u) >> (32 - INT_CACHE_BITS);
    PyObject *cached = int_cache[slot];
    if (cached != NULL && int_cache_key[slot] == v) {
        Py_INCREF(cached);
        return cached;
    }
    cached = PyLong_FromUnsignedLong((unsigned long)v);
    if (cached == NULL) return NULL;
    Py_XDECREF(int_cache[slot]);
    Py_INCREF(cached);
    int_cache[slot] = cached;
    int_cache_key[slot] = v;
    return cached;
}

static void int_cache_clear(void) {
    size_t i;
    for (i = 0; i < sizeof int_cache / sizeof int_cache[0]; i++) Py_CLEAR(int_cache[i]);
}

static PyObject *p_bytes(const uint8_t *bytes, uint32_t len) {
    return PyBytes_FromStringAndSize((const char *)bytes, (Py_ssize_t)len);
}

static PyObject *p_text(const ob3d_text *t) {
    return PyUnicode_DecodeLatin1((const char *)t->bytes, (Py_ssize_t)t->len, NULL);
}

static PyObject *p_enum(int e, PyObject *number) {
    PyObject *member;
    if (number == NULL) return NULL;
    member = PyObject_CallOneArg(E[e], number);
    Py_DECREF(number);
    return member;
}

static PyObject *p_extended_bits(uint32_t high, uint64_t mantissa) {
    /* the 96 bits as one integer, as IeeeExtended keeps them: high << 64 | mantissa */
    PyObject *h = PyLong_FromUnsignedLong((unsigned long)high), *shift = NULL, *m = NULL, *hs = NULL, *all = NULL;
    if (h == NULL) return NULL;
    shift = PyLong_FromLong(64);
    m = PyLong_FromUnsignedLongLong((unsigned long long)mantissa);
    if (shift != NULL && m != NULL) hs = PyNumber_Lshift(h, shift);
    if (hs != NULL) all = PyNumber_Or(hs, m);
    Py_XDECREF(hs);
    Py_XDECREF(m);
    Py_XDECREF(shift);
    Py_DECREF(h);
    return all;
}

static PyObject *p_float(const ob3d_float *f) {
    PyObject *v[1];
    switch ((ob3d_encoding)f->encoding) {
    case OB3D_ENC_IEEE_SINGLE:
        v[0] = p_u32((uint32_t)f->v.bits);
        return make(K_IEEESINGLE, v);
    case OB3D_ENC_IEEE_DOUBLE:
        v[0] = PyLong_FromUnsignedLongLong((unsigned long long)f->v.bits);
        return make(K_IEEEDOUBLE, v);
    case OB3D_ENC_M68K_EXTENDED:
        v[0] = p_extended_bits(f->aux, f->v.bits);
        return make(K_IEEEEXTENDED, v);
    case OB3D_ENC_CHARSTRING:
        v[0] = PyUnicode_DecodeLatin1((const char *)f->v.text, (Py_ssize_t)f->aux, NULL);
        return make(K_CHARSTRING, v);
    case OB3D_ENC_UINT8:
        v[0] = p_u32((uint32_t)f->v.bits);
        return make(K_UINT8, v);
    case OB3D_ENC_UINT16:
        v[0] = p_u32((uint32_t)f->v.bits);
        return make(K_UINT16, v);
    case OB3D_ENC_UINT32:
        v[0] = p_u32((uint32_t)f->v.bits);
        return make(K_UINT32, v);
    }
    PyErr_SetString(PyExc_SystemError, "ob3d._accel: a float of no known encoding");
    return NULL;
}

static PyObject *p_floats(const ob3d_float *f, uint32_t n) {
    PyObject *list = PyList_New((Py_ssize_t)n);
    uint32_t i;
    if (list == NULL) return NULL;
    for (i = 0; i < n; i++) {
        PyObject *item = p_float(&f[i]);
        if (item == NULL) {
            Py_DECREF(list);
            return NULL;
        }
        PyList_SET_ITEM(list, (Py_ssize_t)i, item);
    }
    return list;
}

static PyObject *p_u32s(const uint32_t *values, uint32_t n) {
    PyObject *list = PyList_New((Py_ssize_t)n);
    uint32_t i;
    if (list == NULL) return NULL;
    for (i = 0; i < n; i++) {
        PyObject *item = p_u32((uint32_t)values[i]);
        if (item == NULL) {
            Py_DECREF(list);
            return NULL;
        }
        PyList_SET_ITEM(list, (Py_ssize_t)i, item);
    }
    return list;
}

/* ------------------------------------------------------------ tags */

static PyObject *p_ob3d_name(const ob3d_tag *t) {
    const struct ob3d_ob3d_name *v = t->u.ob3d_name;
    PyObject *f[1];
    f[0] = p_text(&v->name);
    return make(K_OB3DNAME, f);
}

static PyObject *p_ob3d_parent(const ob3d_tag *t) {
    const struct ob3d_ob3d_parent *v = t->u.ob3d_parent;
    PyObject *f[1];
    f[0] = p_u32((uint32_t)v->parent);
    return make(K_OB3DPARENT, f);
}

static PyObject *p_ob3d_clone(const ob3d_tag *t) {
    const struct ob3d_ob3d_clone *v = t->u.ob3d_clone;
    PyObject *f[1];
    f[0] = p_u32((uint32_t)v->clone);
    return make(K_OB3DCLONE, f);
}

static PyObject *p_ob3d_rel_surf(const ob3d_tag *t) {
    const struct ob3d_ob3d_rel_surf *v = t->u.ob3d_rel_surf;
    PyObject *f[1];
    f[0] = p_u32((uint32_t)v->relsurf);
    return make(K_OB3DRELSURF, f);
}

static PyObject *p_ob3d_time_stamp(const ob3d_tag *t) {
    const struct ob3d_ob3d_time_stamp *v = t->u.ob3d_time_stamp;
    PyObject *f[1];
    f[0] = p_float(&v->timestamp);
    return make(K_OB3DTIMESTAMP, f);
}

static PyObject *p_ob3d_cycle(const ob3d_tag *t) {
    const struct ob3d_ob3d_cycle *v = t->u.ob3d_cycle;
    PyObject *f[2];
    f[0] = p_float(&v->start);
    f[1] = p_float(&v->length);
    return make(K_OB3DCYCLE, f);
}

static PyObject *p_ob3d_interpolation(const ob3d_tag *t) {
    const struct ob3d_ob3d_interpolation *v = t->u.ob3d_interpolation;
    PyObject *f[1];
    f[0] = p_enum(E_OB3DINTERPOLATIONFLAGS, p_u32((uint32_t)v->status));
    return make(K_OB3DINTERPOLATION, f);
}

static PyObject *p_ob3d_texture(const ob3d_tag *t) {
    const struct ob3d_ob3d_texture *v = t->u.ob3d_texture;
    PyObject *f[1];
    f[0] = p_u32((uint32_t)v->texture);
    return make(K_OB3DTEXTURE, f);
}

static PyObject *p_ob3d_script(const ob3d_tag *t) {
    const struct ob3d_ob3d_script *v = t->u.ob3d_script;
    PyObject *f[1];
    f[0] = p_text(&v->name);
    return make(K_OB3DSCRIPT, f);
}

static PyObject *p_vert_position(const ob3d_tag *t) {
    const struct ob3d_vert_position *v = t->u.vert_position;
    PyObject *f[1];
    f[0] = p_floats(v->position, 3u);
    return make(K_VERTPOSITION, f);
}

static PyObject *p_vert_velocity(const ob3d_tag *t) {
    const struct ob3d_vert_velocity *v = t->u.vert_velocity;
    PyObject *f[1];
    f[0] = p_floats(v->velocity, 3u);
    return make(K_VERTVELOCITY, f);
}

static PyObject *p_spln_basis(const ob3d_tag *t) {
    const struct ob3d_spln_basis *v = t->u.spln_basis;
    PyObject *f[1];
    f[0] = p_enum(E_SBASBASISNUMBERENUM, p_u32((uint32_t)v->basisnum));
    return make(K_SPLNBASIS, f);
}

static PyObject *p_spln_nurb_order(const ob3d_tag *t) {
    const struct ob3d_spln_nurb_order *v = t->u.spln_nurb_order;
    PyObject *f[1];
    f[0] = p_u32((uint32_t)v->order);
    return make(K_SPLNNURBORDER, f);
}

static PyObject *p_spln_trim_surf(const ob3d_tag *t) {
    const struct ob3d_spln_trim_surf *v = t->u.spln_trim_surf;
    PyObject *f[1];
    f[0] = p_u32((uint32_t)v->trimsurf);
    return make(K_SPLNTRIMSURF, f);
}

static PyObject *p_spln_nurb_knots(const ob3d_tag *t) {
    const struct ob3d_spln_nurb_knots *v = t->u.spln_nurb_knots;
    PyObject *f[1];
    f[0] = p_floats(v->knots, v->knots_count);
    return make(K_SPLNNURBKNOTS, f);
}

static PyObject *p_spln_nurb_weights(const ob3d_tag *t) {
    const struct ob3d_spln_nurb_weights *v = t->u.spln_nurb_weights;
    PyObject *f[1];
    f[0] = p_floats(v->weights, v->weights_count);
    return make(K_SPLNNURBWEIGHTS, f);
}

static PyObject *p_prim_points(const ob3d_tag *t) {
    const struct ob3d_prim_points *v = t->u.prim_points;
    PyObject *f[1];
    f[0] = p_u32s(v->points, v->points_count);
    return make(K_PRIMPOINTS, f);
}

static PyObject *p_prim_poly_smoothing(const ob3d_tag *t) {
    const struct ob3d_prim_poly_smoothing *v = t->u.prim_poly_smoothing;
    PyObject *f[1];
    f[0] = p_enum(E_PRIMPOLYSMOOTHINGENUM, p_u32((uint32_t)v->smoothing));
    return make(K_PRIMPOLYSMOOTHING, f);
}

static PyObject *p_prim_surf_basis(const ob3d_tag *t) {
    const struct ob3d_prim_surf_basis *v = t->u.prim_surf_basis;
    PyObject *f[2];
    f[0] = p_enum(E_SBASBASISNUMBERENUM, p_u32((uint32_t)v->ubasis));
    f[1] = p_enum(E_SBASBASISNUMBERENUM, p_u32((uint32_t)v->vbasis));
    return make(K_PRIMSURFBASIS, f);
}

static PyObject *p_prim_nurb_order(const ob3d_tag *t) {
    const struct ob3d_prim_nurb_order *v = t->u.prim_nurb_order;
    PyObject *f[2];
    f[0] = p_u32((uint32_t)v->uorder);
    f[1] = p_u32((uint32_t)v->vorder);
    return make(K_PRIMNURBORDER, f);
}

static PyObject *p_prim_contours(const ob3d_tag *t) {
    const struct ob3d_prim_contours *v = t->u.prim_contours;
    PyObject *f[2];
    f[0] = p_u32((uint32_t)v->ucon);
    f[1] = p_u32((uint32_t)v->vcon);
    return make(K_PRIMCONTOURS, f);
}

static PyObject *p_prim_nurb_knots(const ob3d_tag *t) {
    const struct ob3d_prim_nurb_knots *v = t->u.prim_nurb_knots;
    PyObject *f[2];
    f[0] = p_floats(v->uknots, v->uknots_count);
    f[1] = p_floats(v->vknots, v->vknots_count);
    return make(K_PRIMNURBKNOTS, f);
}

static PyObject *p_prim_nurb_weights(const ob3d_tag *t) {
    const struct ob3d_prim_nurb_weights *v = t->u.prim_nurb_weights;
    PyObject *f[1];
    f[0] = p_floats(v->weights, v->weights_count);
    return make(K_PRIMNURBWEIGHTS, f);
}

static PyObject *p_prim_texture_space(const ob3d_tag *t) {
    const struct ob3d_prim_texture_space *v = t->u.prim_texture_space;
    PyObject *f[4];
    f[0] = p_float(&v->umin);
    f[1] = p_float(&v->vmin);
    f[2] = p_float(&v->umax);
    f[3] = p_float(&v->vmax);
    return make(K_PRIMTEXTURESPACE, f);
}

static PyObject *p_prim_rectangular_solid(const ob3d_tag *t) {
    (void)t;
    return make(K_PRIMRECTANGULARSOLID, NULL);
}

static PyObject *p_prim_ellipsoid(const ob3d_tag *t) {
    (void)t;
    return make(K_PRIMELLIPSOID, NULL);
}

static PyObject *p_prim_prism(const ob3d_tag *t) {
    const struct ob3d_prim_prism *v = t->u.prim_prism;
    PyObject *f[1];
    f[0] = p_u32((uint32_t)v->hierindex);
    return make(K_PRIMPRISM, f);
}

static PyObject *p_prim_surface_revolution(const ob3d_tag *t) {
    const struct ob3d_prim_surface_revolution *v = t->u.prim_surface_revolution;
    PyObject *f[2];
    f[0] = p_enum(E_PRIMREVOLUTIONAXISENUM, p_u32((uint32_t)v->axis));
    f[1] = p_float(&v->anglerev);
    return make(K_PRIMSURFACEREVOLUTION, f);
}

static PyObject *p_prim_semi_infinite_space(const ob3d_tag *t) {
    const struct ob3d_prim_semi_infinite_space *v = t->u.prim_semi_infinite_space;
    PyObject *f[2];
    f[0] = p_floats(v->vec_1, 3u);
    f[1] = p_floats(v->vec_2, 3u);
    return make(K_PRIMSEMIINFINITESPACE, f);
}

static PyObject *p_prim_ri_sphere(const ob3d_tag *t) {
    const struct ob3d_prim_ri_sphere *v = t->u.prim_ri_sphere;
    PyObject *f[4];
    f[0] = p_float(&v->radius);
    f[1] = p_float(&v->zmin);
    f[2] = p_float(&v->zmax);
    f[3] = p_float(&v->thetamax);
    return make(K_PRIMRISPHERE, f);
}

static PyObject *p_prim_ri_cone(const ob3d_tag *t) {
    const struct ob3d_prim_ri_cone *v = t->u.prim_ri_cone;
    PyObject *f[3];
    f[0] = p_float(&v->radius);
    f[1] = p_float(&v->height);
    f[2] = p_float(&v->thetamax);
    return make(K_PRIMRICONE, f);
}

static PyObject *p_prim_ri_disk(const ob3d_tag *t) {
    const struct ob3d_prim_ri_disk *v = t->u.prim_ri_disk;
    PyObject *f[3];
    f[0] = p_float(&v->radius);
    f[1] = p_float(&v->height);
    f[2] = p_float(&v->thetamax);
    return make(K_PRIMRIDISK, f);
}

static PyObject *p_prim_ri_cylinder(const ob3d_tag *t) {
    const struct ob3d_prim_ri_cylinder *v = t->u.prim_ri_cylinder;
    PyObject *f[4];
    f[0] = p_float(&v->radius);
    f[1] = p_float(&v->zmin);
    f[2] = p_float(&v->zmax);
    f[3] = p_float(&v->thetamax);
    return make(K_PRIMRICYLINDER, f);
}

static PyObject *p_prim_hyperboloid(const ob3d_tag *t) {
    const struct ob3d_prim_hyperboloid *v = t->u.prim_hyperboloid;
    PyObject *f[3];
    f[0] = p_floats(v->point_1, 3u);
    f[1] = p_floats(v->point_2, 3u);
    f[2] = p_float(&v->thetamax);
    return make(K_PRIMHYPERBOLOID, f);
}

static PyObject *p_prim_ri_paraboloid(const ob3d_tag *t) {
    const struct ob3d_prim_ri_paraboloid *v = t->u.prim_ri_paraboloid;
    PyObject *f[4];
    f[0] = p_float(&v->radiusmax);
    f[1] = p_float(&v->zmin);
    f[2] = p_float(&v->zmax);
    f[3] = p_float(&v->thetamax);
    return make(K_PRIMRIPARABOLOID, f);
}

static PyObject *p_prim_ri_torus(const ob3d_tag *t) {
    const struct ob3d_prim_ri_torus *v = t->u.prim_ri_torus;
    PyObject *f[5];
    f[0] = p_float(&v->majorrad);
    f[1] = p_float(&v->minorrad);
    f[2] = p_float(&v->phimin);
    f[3] = p_float(&v->phimax);
    f[4] = p_float(&v->thetamax);
    return make(K_PRIMRITORUS, f);
}

static PyObject *p_hier_type(const ob3d_tag *t) {
    const struct ob3d_hier_type *v = t->u.hier_type;
    PyObject *f[1];
    f[0] = p_enum(E_HIERTYPEENUM, p_u32((uint32_t)v->type));
    return make(K_HIERTYPE, f);
}

static PyObject *p_hier_custom_type_name(const ob3d_tag *t) {
    const struct ob3d_hier_custom_type_name *v = t->u.hier_custom_type_name;
    PyObject *f[1];
    f[0] = p_text(&v->name);
    return make(K_HIERCUSTOMTYPENAME, f);
}

static PyObject *p_hier_hier_status(const ob3d_tag *t) {
    const struct ob3d_hier_hier_status *v = t->u.hier_hier_status;
    PyObject *f[1];
    f[0] = p_enum(E_HIERSTATUSFLAGS, p_u32((uint32_t)v->status));
    return make(K_HIERHIERSTATUS, f);
}

static PyObject *p_hier_bounding_box(const ob3d_tag *t) {
    const struct ob3d_hier_bounding_box *v = t->u.hier_bounding_box;
    PyObject *f[2];
    f[0] = p_floats(v->low, 3u);
    f[1] = p_floats(v->high, 3u);
    return make(K_HIERBOUNDINGBOX, f);
}

static PyObject *p_hier_lamp_type(const ob3d_tag *t) {
    const struct ob3d_hier_lamp_type *v = t->u.hier_lamp_type;
    PyObject *f[1];
    f[0] = p_enum(E_HIERLAMPTYPEENUM, p_u32((uint32_t)v->lamptype));
    return make(K_HIERLAMPTYPE, f);
}

static PyObject *p_hier_size(const ob3d_tag *t) {
    const struct ob3d_hier_size *v = t->u.hier_size;
    PyObject *f[1];
    f[0] = p_floats(v->size, 3u);
    return make(K_HIERSIZE, f);
}

static PyObject *p_hier_shear(const ob3d_tag *t) {
    const struct ob3d_hier_shear *v = t->u.hier_shear;
    PyObject *f[1];
    f[0] = p_floats(v->shear, 6u);
    return make(K_HIERSHEAR, f);
}

static PyObject *p_hier_local_origin(const ob3d_tag *t) {
    const struct ob3d_hier_local_origin *v = t->u.hier_local_origin;
    PyObject *f[1];
    f[0] = p_floats(v->locorig, 3u);
    return make(K_HIERLOCALORIGIN, f);
}

static PyObject *p_hier_velocity(const ob3d_tag *t) {
    const struct ob3d_hier_velocity *v = t->u.hier_velocity;
    PyObject *f[1];
    f[0] = p_floats(v->velocity, 3u);
    return make(K_HIERVELOCITY, f);
}

static PyObject *p_hier_axes(const ob3d_tag *t) {
    const struct ob3d_hier_axes *v = t->u.hier_axes;
    PyObject *f[1];
    f[0] = p_floats(v->axes, 9u);
    return make(K_HIERAXES, f);
}

static PyObject *p_hier_ypr_angles(const ob3d_tag *t) {
    const struct ob3d_hier_ypr_angles *v = t->u.hier_ypr_angles;
    PyObject *f[1];
    f[0] = p_floats(v->yprang, 3u);
    return make(K_HIERYPRANGLES, f);
}

static PyObject *p_hier_xyz_angles(const ob3d_tag *t) {
    const struct ob3d_hier_xyz_angles *v = t->u.hier_xyz_angles;
    PyObject *f[1];
    f[0] = p_floats(v->xyzang, 3u);
    return make(K_HIERXYZANGLES, f);
}

static PyObject *p_hier_translate(const ob3d_tag *t) {
    const struct ob3d_hier_translate *v = t->u.hier_translate;
    PyObject *f[1];
    f[0] = p_floats(v->trans, 3u);
    return make(K_HIERTRANSLATE, f);
}

static PyObject *p_hier_rel_ypr_angles(const ob3d_tag *t) {
    const struct ob3d_hier_rel_ypr_angles *v = t->u.hier_rel_ypr_angles;
    PyObject *f[1];
    f[0] = p_floats(v->yprang, 3u);
    return make(K_HIERRELYPRANGLES, f);
}

static PyObject *p_hier_rel_xyz_angles(const ob3d_tag *t) {
    const struct ob3d_hier_rel_xyz_angles *v = t->u.hier_rel_xyz_angles;
    PyObject *f[1];
    f[0] = p_floats(v->xyzang, 3u);
    return make(K_HIERRELXYZANGLES, f);
}

static PyObject *p_obsv_observer_hierarchy(const ob3d_tag *t) {
    const struct ob3d_obsv_observer_hierarchy *v = t->u.obsv_observer_hierarchy;
    PyObject *f[1];
    f[0] = p_u32((uint32_t)v->index);
    return make(K_OBSVOBSERVERHIERARCHY, f);
}

static PyObject *p_obsv_target_hierarchy(const ob3d_tag *t) {
    const struct ob3d_obsv_target_hierarchy *v = t->u.obsv_target_hierarchy;
    PyObject *f[1];
    f[0] = p_u32((uint32_t)v->index);
    return make(K_OBSVTARGETHIERARCHY, f);
}

static PyObject *p_obsv_observer(const ob3d_tag *t) {
    const struct ob3d_obsv_observer *v = t->u.obsv_observer;
    PyObject *f[1];
    f[0] = p_floats(v->observer, 3u);
    return make(K_OBSVOBSERVER, f);
}

static PyObject *p_obsv_target(const ob3d_tag *t) {
    const struct ob3d_obsv_target *v = t->u.obsv_target;
    PyObject *f[1];
    f[0] = p_floats(v->target, 3u);
    return make(K_OBSVTARGET, f);
}

static PyObject *p_obsv_distance(const ob3d_tag *t) {
    const struct ob3d_obsv_distance *v = t->u.obsv_distance;
    PyObject *f[1];
    f[0] = p_floats(v->distance, 3u);
    return make(K_OBSVDISTANCE, f);
}

static PyObject *p_obsv_orientation(const ob3d_tag *t) {
    const struct ob3d_obsv_orientation *v = t->u.obsv_orientation;
    PyObject *f[1];
    f[0] = p_floats(v->yprang, 3u);
    return make(K_OBSVORIENTATION, f);
}

static PyObject *p_obsv_tilt(const ob3d_tag *t) {
    const struct ob3d_obsv_tilt *v = t->u.obsv_tilt;
    PyObject *f[1];
    f[0] = p_float(&v->tilt);
    return make(K_OBSVTILT, f);
}

static PyObject *p_obsv_field_of_view(const ob3d_tag *t) {
    const struct ob3d_obsv_field_of_view *v = t->u.obsv_field_of_view;
    PyObject *f[1];
    f[0] = p_float(&v->fieldofview);
    return make(K_OBSVFIELDOFVIEW, f);
}

static PyObject *p_obsv_recording_medium(const ob3d_tag *t) {
    const struct ob3d_obsv_recording_medium *v = t->u.obsv_recording_medium;
    PyObject *f[2];
    f[0] = p_float(&v->recwidth);
    f[1] = p_float(&v->recheight);
    return make(K_OBSVRECORDINGMEDIUM, f);
}

static PyObject *p_obsv_focal_length(const ob3d_tag *t) {
    const struct ob3d_obsv_focal_length *v = t->u.obsv_focal_length;
    PyObject *f[1];
    f[0] = p_float(&v->focal_length);
    return make(K_OBSVFOCALLENGTH, f);
}

static PyObject *p_obsv_aperture(const ob3d_tag *t) {
    const struct ob3d_obsv_aperture *v = t->u.obsv_aperture;
    PyObject *f[1];
    f[0] = p_float(&v->aperture);
    return make(K_OBSVAPERTURE, f);
}

static PyObject *p_obsv_stop_number(const ob3d_tag *t) {
    const struct ob3d_obsv_stop_number *v = t->u.obsv_stop_number;
    PyObject *f[1];
    f[0] = p_float(&v->stopnum);
    return make(K_OBSVSTOPNUMBER, f);
}

static PyObject *p_obsv_shutter_speed(const ob3d_tag *t) {
    const struct ob3d_obsv_shutter_speed *v = t->u.obsv_shutter_speed;
    PyObject *f[1];
    f[0] = p_float(&v->shutspeed);
    return make(K_OBSVSHUTTERSPEED, f);
}

static PyObject *p_obsv_separation(const ob3d_tag *t) {
    const struct ob3d_obsv_separation *v = t->u.obsv_separation;
    PyObject *f[1];
    f[0] = p_float(&v->separation);
    return make(K_OBSVSEPARATION, f);
}

static PyObject *p_disp_window_parms(const ob3d_tag *t) {
    const struct ob3d_disp_window_parms *v = t->u.disp_window_parms;
    PyObject *f[4];
    f[0] = PyLong_FromLong((long)v->left);
    f[1] = PyLong_FromLong((long)v->top);
    f[2] = PyLong_FromLong((long)v->width);
    f[3] = PyLong_FromLong((long)v->height);
    return make(K_DISPWINDOWPARMS, f);
}

static PyObject *p_disp_view_status(const ob3d_tag *t) {
    const struct ob3d_disp_view_status *v = t->u.disp_view_status;
    PyObject *f[1];
    f[0] = p_enum(E_DISPVIEWSTATUSFLAGS, p_u32((uint32_t)v->viewstatus));
    return make(K_DISPVIEWSTATUS, f);
}

static PyObject *p_disp_frame_rate(const ob3d_tag *t) {
    const struct ob3d_disp_frame_rate *v = t->u.disp_frame_rate;
    PyObject *f[1];
    f[0] = p_float(&v->framerate);
    return make(K_DISPFRAMERATE, f);
}

static PyObject *p_back_ground_texture(const ob3d_tag *t) {
    const struct ob3d_back_ground_texture *v = t->u.back_ground_texture;
    PyObject *f[1];
    f[0] = p_u32((uint32_t)v->texindex);
    return make(K_BACKGROUNDTEXTURE, f);
}

static PyObject *p_back_sky_texture(const ob3d_tag *t) {
    const struct ob3d_back_sky_texture *v = t->u.back_sky_texture;
    PyObject *f[1];
    f[0] = p_u32((uint32_t)v->texindex);
    return make(K_BACKSKYTEXTURE, f);
}

static PyObject *p_back_enviro_texture(const ob3d_tag *t) {
    const struct ob3d_back_enviro_texture *v = t->u.back_enviro_texture;
    PyObject *f[1];
    f[0] = p_u32((uint32_t)v->texindex);
    return make(K_BACKENVIROTEXTURE, f);
}

static PyObject *p_attr_colour_size(const ob3d_tag *t) {
    const struct ob3d_attr_colour_size *v = t->u.attr_colour_size;
    PyObject *f[1];
    f[0] = p_u32((uint32_t)v->cols);
    return make(K_ATTRCOLOURSIZE, f);
}

static PyObject *p_attr_diffuse(const ob3d_tag *t) {
    const struct ob3d_attr_diffuse *v = t->u.attr_diffuse;
    PyObject *f[1];
    f[0] = p_floats(v->diffuse, v->diffuse_count);
    return make(K_ATTRDIFFUSE, f);
}

static PyObject *p_attr_reflect(const ob3d_tag *t) {
    const struct ob3d_attr_reflect *v = t->u.attr_reflect;
    PyObject *f[1];
    f[0] = p_floats(v->reflect, v->reflect_count);
    return make(K_ATTRREFLECT, f);
}

static PyObject *p_attr_transmit(const ob3d_tag *t) {
    const struct ob3d_attr_transmit *v = t->u.attr_transmit;
    PyObject *f[1];
    f[0] = p_floats(v->transmit, v->transmit_count);
    return make(K_ATTRTRANSMIT, f);
}

static PyObject *p_attr_ambient(const ob3d_tag *t) {
    const struct ob3d_attr_ambient *v = t->u.attr_ambient;
    PyObject *f[1];
    f[0] = p_floats(v->ambient, v->ambient_count);
    return make(K_ATTRAMBIENT, f);
}

static PyObject *p_attr_illumin(const ob3d_tag *t) {
    const struct ob3d_attr_illumin *v = t->u.attr_illumin;
    PyObject *f[1];
    f[0] = p_floats(v->illumin, v->illumin_count);
    return make(K_ATTRILLUMIN, f);
}

static PyObject *p_attr_opacity(const ob3d_tag *t) {
    const struct ob3d_attr_opacity *v = t->u.attr_opacity;
    PyObject *f[1];
    f[0] = p_float(&v->opacity);
    return make(K_ATTROPACITY, f);
}

static PyObject *p_attr_index_refract(const ob3d_tag *t) {
    const struct ob3d_attr_index_refract *v = t->u.attr_index_refract;
    PyObject *f[1];
    f[0] = p_floats(v->indexref, v->indexref_count);
    return make(K_ATTRINDEXREFRACT, f);
}

static PyObject *p_attr_spec_high_light(const ob3d_tag *t) {
    const struct ob3d_attr_spec_high_light *v = t->u.attr_spec_high_light;
    PyObject *f[2];
    f[0] = p_float(&v->specularpercent);
    f[1] = p_float(&v->roughness);
    return make(K_ATTRSPECHIGHLIGHT, f);
}

static PyObject *p_attr_phong_high_light(const ob3d_tag *t) {
    const struct ob3d_attr_phong_high_light *v = t->u.attr_phong_high_light;
    PyObject *f[2];
    f[0] = p_float(&v->phongpercent);
    f[1] = p_float(&v->phongsize);
    return make(K_ATTRPHONGHIGHLIGHT, f);
}

static PyObject *p_attr_highlight_colour(const ob3d_tag *t) {
    const struct ob3d_attr_highlight_colour *v = t->u.attr_highlight_colour;
    PyObject *f[1];
    f[0] = p_floats(v->highlight, v->highlight_count);
    return make(K_ATTRHIGHLIGHTCOLOUR, f);
}

static PyObject *p_attr_light_intensity(const ob3d_tag *t) {
    const struct ob3d_attr_light_intensity *v = t->u.attr_light_intensity;
    PyObject *f[1];
    f[0] = p_float(&v->intensity);
    return make(K_ATTRLIGHTINTENSITY, f);
}

static PyObject *p_attr_light_direction(const ob3d_tag *t) {
    const struct ob3d_attr_light_direction *v = t->u.attr_light_direction;
    PyObject *f[1];
    f[0] = p_floats(v->dir, 3u);
    return make(K_ATTRLIGHTDIRECTION, f);
}

static PyObject *p_attr_cone_light(const ob3d_tag *t) {
    const struct ob3d_attr_cone_light *v = t->u.attr_cone_light;
    PyObject *f[3];
    f[0] = p_float(&v->coneangle);
    f[1] = p_float(&v->conedeltaangle);
    f[2] = p_float(&v->beamdistrib);
    return make(K_ATTRCONELIGHT, f);
}

static PyObject *p_attr_area_light(const ob3d_tag *t) {
    const struct ob3d_attr_area_light *v = t->u.attr_area_light;
    PyObject *f[2];
    f[0] = p_u32((uint32_t)v->width);
    f[1] = p_u32((uint32_t)v->height);
    return make(K_ATTRAREALIGHT, f);
}

static PyObject *p_attr_fog(const ob3d_tag *t) {
    const struct ob3d_attr_fog *v = t->u.attr_fog;
    PyObject *f[2];
    f[0] = p_floats(v->col, v->col_count);
    f[1] = p_float(&v->mindist);
    return make(K_ATTRFOG, f);
}

static PyObject *p_attr_depth_cue(const ob3d_tag *t) {
    const struct ob3d_attr_depth_cue *v = t->u.attr_depth_cue;
    PyObject *f[3];
    f[0] = p_floats(v->col, v->col_count);
    f[1] = p_float(&v->mindist);
    f[2] = p_float(&v->maxdist);
    return make(K_ATTRDEPTHCUE, f);
}

static PyObject *p_attr_environ_illumin(const ob3d_tag *t) {
    const struct ob3d_attr_environ_illumin *v = t->u.attr_environ_illumin;
    PyObject *f[1];
    f[0] = p_floats(v->illum, v->illum_count);
    return make(K_ATTRENVIRONILLUMIN, f);
}

static PyObject *p_attr_env_index_refract(const ob3d_tag *t) {
    const struct ob3d_attr_env_index_refract *v = t->u.attr_env_index_refract;
    PyObject *f[1];
    f[0] = p_float(&v->index);
    return make(K_ATTRENVINDEXREFRACT, f);
}

static PyObject *p_txtr_default(const ob3d_tag *t) {
    const struct ob3d_txtr_default *v = t->u.txtr_default;
    PyObject *f[1];
    f[0] = p_u32((uint32_t)v->attindex);
    return make(K_TXTRDEFAULT, f);
}

static PyObject *p_txtr_render_type(const ob3d_tag *t) {
    const struct ob3d_txtr_render_type *v = t->u.txtr_render_type;
    PyObject *f[1];
    f[0] = p_enum(E_TXTRRENDERTYPEFLAGS, p_u32((uint32_t)v->rendertype));
    return make(K_TXTRRENDERTYPE, f);
}

static PyObject *p_txtr_space(const ob3d_tag *t) {
    const struct ob3d_txtr_space *v = t->u.txtr_space;
    PyObject *f[1];
    f[0] = p_u32((uint32_t)v->size);
    return make(K_TXTRSPACE, f);
}

static PyObject *p_txtr_bounding_box(const ob3d_tag *t) {
    const struct ob3d_txtr_bounding_box *v = t->u.txtr_bounding_box;
    PyObject *f[2];
    f[0] = p_floats(v->low, v->low_count);
    f[1] = p_floats(v->high, v->high_count);
    return make(K_TXTRBOUNDINGBOX, f);
}

static PyObject *p_txtr_center(const ob3d_tag *t) {
    const struct ob3d_txtr_center *v = t->u.txtr_center;
    PyObject *f[1];
    f[0] = p_floats(v->cen, v->cen_count);
    return make(K_TXTRCENTER, f);
}

static PyObject *p_txtr_bit_map(const ob3d_tag *t) {
    const struct ob3d_txtr_bit_map *v = t->u.txtr_bit_map;
    PyObject *f[2];
    f[0] = p_text(&v->name);
    f[1] = p_u32((uint32_t)v->channel);
    return make(K_TXTRBITMAP, f);
}

static PyObject *p_txtr_checker(const ob3d_tag *t) {
    const struct ob3d_txtr_checker *v = t->u.txtr_checker;
    PyObject *f[2];
    f[0] = p_floats(v->scale, v->scale_count);
    f[1] = p_u32s(v->att, 2u);
    return make(K_TXTRCHECKER, f);
}

static PyObject *p_txtr_gradient(const ob3d_tag *t) {
    const struct ob3d_txtr_gradient *v = t->u.txtr_gradient;
    PyObject *f[1];
    f[0] = p_u32s(v->att, v->att_count);
    return make(K_TXTRGRADIENT, f);
}

static PyObject *p_txtr_brick(const ob3d_tag *t) {
    const struct ob3d_txtr_brick *v = t->u.txtr_brick;
    PyObject *f[3];
    f[0] = p_float(&v->mortscale);
    f[1] = p_floats(v->scale, v->scale_count);
    f[2] = p_u32s(v->attindex, 2u);
    return make(K_TXTRBRICK, f);
}

static PyObject *p_txtr_wood(const ob3d_tag *t) {
    const struct ob3d_txtr_wood *v = t->u.txtr_wood;
    PyObject *f[3];
    f[0] = p_float(&v->ringscale);
    f[1] = p_u32((uint32_t)v->lightcolour);
    f[2] = p_u32((uint32_t)v->darkcolour);
    return make(K_TXTRWOOD, f);
}

static PyObject *p_txtr_wave(const ob3d_tag *t) {
    const struct ob3d_txtr_wave *v = t->u.txtr_wave;
    PyObject *f[5];
    f[0] = PyLong_FromLong((long)v->displacement);
    f[1] = p_float(&v->phase);
    f[2] = p_float(&v->amplitude);
    f[3] = p_float(&v->wavelength);
    f[4] = p_float(&v->damping);
    return make(K_TXTRWAVE, f);
}

static PyObject *p_txtr_bump_map(const ob3d_tag *t) {
    const struct ob3d_txtr_bump_map *v = t->u.txtr_bump_map;
    PyObject *f[2];
    f[0] = p_float(&v->minheight);
    f[1] = p_float(&v->maxheight);
    return make(K_TXTRBUMPMAP, f);
}

static PyObject *p_tags(const ob3d_tags *tags) {
    PyObject *list = PyList_New((Py_ssize_t)tags->count);
    uint32_t k;
    if (list == NULL) return NULL;
    for (k = 0; k < tags->count; k++) {
        const ob3d_tag *t = &tags->items[k];
        PyObject *item;
        switch (t->id) {
        case OB3D_TAG_OB3D_NAME:
            item = p_ob3d_name(t);
            break;
        case OB3D_TAG_OB3D_PARENT:
            item = p_ob3d_parent(t);
            break;
        case OB3D_TAG_OB3D_CLONE:
            item = p_ob3d_clone(t);
            break;
        case OB3D_TAG_OB3D_REL_SURF:
            item = p_ob3d_rel_surf(t);
            break;
        case OB3D_TAG_OB3D_TIME_STAMP:
            item = p_ob3d_time_stamp(t);
            break;
        case OB3D_TAG_OB3D_CYCLE:
            item = p_ob3d_cycle(t);
            break;
        case OB3D_TAG_OB3D_INTERPOLATION:
            item = p_ob3d_interpolation(t);
            break;
        case OB3D_TAG_OB3D_TEXTURE:
            item = p_ob3d_texture(t);
            break;
        case OB3D_TAG_OB3D_SCRIPT:
            item = p_ob3d_script(t);
            break;
        case OB3D_TAG_VERT_POSITION:
            item = p_vert_position(t);
            break;
        case OB3D_TAG_VERT_VELOCITY:
            item = p_vert_velocity(t);
            break;
        case OB3D_TAG_SPLN_BASIS:
            item = p_spln_basis(t);
            break;
        case OB3D_TAG_SPLN_NURB_ORDER:
            item = p_spln_nurb_order(t);
            break;
        case OB3D_TAG_SPLN_TRIM_SURF:
            item = p_spln_trim_surf(t);
            break;
        case OB3D_TAG_SPLN_NURB_KNOTS:
            item = p_spln_nurb_knots(t);
            break;
        case OB3D_TAG_SPLN_NURB_WEIGHTS:
            item = p_spln_nurb_weights(t);
            break;
        case OB3D_TAG_PRIM_POINTS:
            item = p_prim_points(t);
            break;
        case OB3D_TAG_PRIM_POLY_SMOOTHING:
            item = p_prim_poly_smoothing(t);
            break;
        case OB3D_TAG_PRIM_SURF_BASIS:
            item = p_prim_surf_basis(t);
            break;
        case OB3D_TAG_PRIM_NURB_ORDER:
            item = p_prim_nurb_order(t);
            break;
        case OB3D_TAG_PRIM_CONTOURS:
            item = p_prim_contours(t);
            break;
        case OB3D_TAG_PRIM_NURB_KNOTS:
            item = p_prim_nurb_knots(t);
            break;
        case OB3D_TAG_PRIM_NURB_WEIGHTS:
            item = p_prim_nurb_weights(t);
            break;
        case OB3D_TAG_PRIM_TEXTURE_SPACE:
            item = p_prim_texture_space(t);
            break;
        case OB3D_TAG_PRIM_RECTANGULAR_SOLID:
            item = p_prim_rectangular_solid(t);
            break;
        case OB3D_TAG_PRIM_ELLIPSOID:
            item = p_prim_ellipsoid(t);
            break;
        case OB3D_TAG_PRIM_PRISM:
            item = p_prim_prism(t);
            break;
        case OB3D_TAG_PRIM_SURFACE_REVOLUTION:
            item = p_prim_surface_revolution(t);
            break;
        case OB3D_TAG_PRIM_SEMI_INFINITE_SPACE:
            item = p_prim_semi_infinite_space(t);
            break;
        case OB3D_TAG_PRIM_RI_SPHERE:
            item = p_prim_ri_sphere(t);
            break;
        case OB3D_TAG_PRIM_RI_CONE:
            item = p_prim_ri_cone(t);
            break;
        case OB3D_TAG_PRIM_RI_DISK:
            item = p_prim_ri_disk(t);
            break;
        case OB3D_TAG_PRIM_RI_CYLINDER:
            item = p_prim_ri_cylinder(t);
            break;
        case OB3D_TAG_PRIM_HYPERBOLOID:
            item = p_prim_hyperboloid(t);
            break;
        case OB3D_TAG_PRIM_RI_PARABOLOID:
            item = p_prim_ri_paraboloid(t);
            break;
        case OB3D_TAG_PRIM_RI_TORUS:
            item = p_prim_ri_torus(t);
            break;
        case OB3D_TAG_HIER_TYPE:
            item = p_hier_type(t);
            break;
        case OB3D_TAG_HIER_CUSTOM_TYPE_NAME:
            item = p_hier_custom_type_name(t);
            break;
        case OB3D_TAG_HIER_HIER_STATUS:
            item = p_hier_hier_status(t);
            break;
        case OB3D_TAG_HIER_BOUNDING_BOX:
            item = p_hier_bounding_box(t);
            break;
        case OB3D_TAG_HIER_LAMP_TYPE:
            item = p_hier_lamp_type(t);
            break;
        case OB3D_TAG_HIER_SIZE:
            item = p_hier_size(t);
            break;
        case OB3D_TAG_HIER_SHEAR:
            item = p_hier_shear(t);
            break;
        case OB3D_TAG_HIER_LOCAL_ORIGIN:
            item = p_hier_local_origin(t);
            break;
        case OB3D_TAG_HIER_VELOCITY:
            item = p_hier_velocity(t);
            break;
        case OB3D_TAG_HIER_AXES:
            item = p_hier_axes(t);
            break;
        case OB3D_TAG_HIER_YPR_ANGLES:
            item = p_hier_ypr_angles(t);
            break;
        case OB3D_TAG_HIER_XYZ_ANGLES:
            item = p_hier_xyz_angles(t);
            break;
        case OB3D_TAG_HIER_TRANSLATE:
            item = p_hier_translate(t);
            break;
        case OB3D_TAG_HIER_REL_YPR_ANGLES:
            item = p_hier_rel_ypr_angles(t);
            break;
        case OB3D_TAG_HIER_REL_XYZ_ANGLES:
            item = p_hier_rel_xyz_angles(t);
            break;
        case OB3D_TAG_OBSV_OBSERVER_HIERARCHY:
            item = p_obsv_observer_hierarchy(t);
            break;
        case OB3D_TAG_OBSV_TARGET_HIERARCHY:
            item = p_obsv_target_hierarchy(t);
            break;
        case OB3D_TAG_OBSV_OBSERVER:
            item = p_obsv_observer(t);
            break;
        case OB3D_TAG_OBSV_TARGET:
            item = p_obsv_target(t);
            break;
        case OB3D_TAG_OBSV_DISTANCE:
            item = p_obsv_distance(t);
            break;
        case OB3D_TAG_OBSV_ORIENTATION:
            item = p_obsv_orientation(t);
            break;
        case OB3D_TAG_OBSV_TILT:
            item = p_obsv_tilt(t);
            break;
        case OB3D_TAG_OBSV_FIELD_OF_VIEW:
            item = p_obsv_field_of_view(t);
            break;
        case OB3D_TAG_OBSV_RECORDING_MEDIUM:
            item = p_obsv_recording_medium(t);
            break;
        case OB3D_TAG_OBSV_FOCAL_LENGTH:
            item = p_obsv_focal_length(t);
            break;
        case OB3D_TAG_OBSV_APERTURE:
            item = p_obsv_aperture(t);
            break;
        case OB3D_TAG_OBSV_STOP_NUMBER:
            item = p_obsv_stop_number(t);
            break;
        case OB3D_TAG_OBSV_SHUTTER_SPEED:
            item = p_obsv_shutter_speed(t);
            break;
        case OB3D_TAG_OBSV_SEPARATION:
            item = p_obsv_separation(t);
            break;
        case OB3D_TAG_DISP_WINDOW_PARMS:
            item = p_disp_window_parms(t);
            break;
        case OB3D_TAG_DISP_VIEW_STATUS:
            item = p_disp_view_status(t);
            break;
        case OB3D_TAG_DISP_FRAME_RATE:
            item = p_disp_frame_rate(t);
            break;
        case OB3D_TAG_BACK_GROUND_TEXTURE:
            item = p_back_ground_texture(t);
            break;
        case OB3D_TAG_BACK_SKY_TEXTURE:
            item = p_back_sky_texture(t);
            break;
        case OB3D_TAG_BACK_ENVIRO_TEXTURE:
            item = p_back_enviro_texture(t);
            break;
        case OB3D_TAG_ATTR_COLOUR_SIZE:
            item = p_attr_colour_size(t);
            break;
        case OB3D_TAG_ATTR_DIFFUSE:
            item = p_attr_diffuse(t);
            break;
        case OB3D_TAG_ATTR_REFLECT:
            item = p_attr_reflect(t);
            break;
        case OB3D_TAG_ATTR_TRANSMIT:
            item = p_attr_transmit(t);
            break;
        case OB3D_TAG_ATTR_AMBIENT:
            item = p_attr_ambient(t);
            break;
        case OB3D_TAG_ATTR_ILLUMIN:
            item = p_attr_illumin(t);
            break;
        case OB3D_TAG_ATTR_OPACITY:
            item = p_attr_opacity(t);
            break;
        case OB3D_TAG_ATTR_INDEX_REFRACT:
            item = p_attr_index_refract(t);
            break;
        case OB3D_TAG_ATTR_SPEC_HIGH_LIGHT:
            item = p_attr_spec_high_light(t);
            break;
        case OB3D_TAG_ATTR_PHONG_HIGH_LIGHT:
            item = p_attr_phong_high_light(t);
            break;
        case OB3D_TAG_ATTR_HIGHLIGHT_COLOUR:
            item = p_attr_highlight_colour(t);
            break;
        case OB3D_TAG_ATTR_LIGHT_INTENSITY:
            item = p_attr_light_intensity(t);
            break;
        case OB3D_TAG_ATTR_LIGHT_DIRECTION:
            item = p_attr_light_direction(t);
            break;
        case OB3D_TAG_ATTR_CONE_LIGHT:
            item = p_attr_cone_light(t);
            break;
        case OB3D_TAG_ATTR_AREA_LIGHT:
            item = p_attr_area_light(t);
            break;
        case OB3D_TAG_ATTR_FOG:
            item = p_attr_fog(t);
            break;
        case OB3D_TAG_ATTR_DEPTH_CUE:
            item = p_attr_depth_cue(t);
            break;
        case OB3D_TAG_ATTR_ENVIRON_ILLUMIN:
            item = p_attr_environ_illumin(t);
            break;
        case OB3D_TAG_ATTR_ENV_INDEX_REFRACT:
            item = p_attr_env_index_refract(t);
            break;
        case OB3D_TAG_TXTR_DEFAULT:
            item = p_txtr_default(t);
            break;
        case OB3D_TAG_TXTR_RENDER_TYPE:
            item = p_txtr_render_type(t);
            break;
        case OB3D_TAG_TXTR_SPACE:
            item = p_txtr_space(t);
            break;
        case OB3D_TAG_TXTR_BOUNDING_BOX:
            item = p_txtr_bounding_box(t);
            break;
        case OB3D_TAG_TXTR_CENTER:
            item = p_txtr_center(t);
            break;
        case OB3D_TAG_TXTR_BIT_MAP:
            item = p_txtr_bit_map(t);
            break;
        case OB3D_TAG_TXTR_CHECKER:
            item = p_txtr_checker(t);
            break;
        case OB3D_TAG_TXTR_GRADIENT:
            item = p_txtr_gradient(t);
            break;
        case OB3D_TAG_TXTR_BRICK:
            item = p_txtr_brick(t);
            break;
        case OB3D_TAG_TXTR_WOOD:
            item = p_txtr_wood(t);
            break;
        case OB3D_TAG_TXTR_WAVE:
            item = p_txtr_wave(t);
            break;
        case OB3D_TAG_TXTR_BUMP_MAP:
            item = p_txtr_bump_map(t);
            break;
        default: /* strict decoding refuses unknown tags (R17) */
            PyErr_Format(PyExc_SystemError, "ob3d._accel: tag 0x%08lX in a decoded document", (unsigned long)t->id);
            item = NULL;
        }
        if (item == NULL) {
            Py_DECREF(list);
            return NULL;
        }
        PyList_SET_ITEM(list, (Py_ssize_t)k, item);
    }
    return list;
}

/* ------------------------------------------------------------ chunks */

static PyObject *pc_pref(const ob3d_pref_chunk *c) {
    PyObject *f[1];
    f[0] = p_text(&c->prefs);
    return make(K_PREFCHUNK, f);
}

static PyObject *pr_macr(const ob3d_macr_record *rec) {
    PyObject *f[2];
    f[0] = p_text(&rec->name);
    f[1] = p_text(&rec->macro);
    return make(K_MACRRECORD, f);
}

static PyObject *pc_macr(const ob3d_macr_chunk *c) {
    PyObject *f[1];
    uint32_t i;
    f[0] = PyList_New((Py_ssize_t)c->count);
    if (f[0] == NULL) return NULL;
    for (i = 0; i < c->count; i++) {
        PyObject *item = pr_macr(&c->records[i]);
        if (item == NULL) {
            Py_DECREF(f[0]);
            return NULL;
        }
        PyList_SET_ITEM(f[0], (Py_ssize_t)i, item);
    }
    return make(K_MACRCHUNK, f);
}

static PyObject *pr_sbas(const ob3d_sbas_record *rec) {
    PyObject *f[3];
    f[0] = p_enum(E_SBASBASISNUMBERENUM, p_u32((uint32_t)rec->basisnum));
    f[1] = p_u32((uint32_t)rec->step);
    f[2] = p_floats(rec->basis, 16u);
    return make(K_SBASRECORD, f);
}

static PyObject *pc_sbas(const ob3d_sbas_chunk *c) {
    PyObject *f[1];
    uint32_t i;
    f[0] = PyList_New((Py_ssize_t)c->count);
    if (f[0] == NULL) return NULL;
    for (i = 0; i < c->count; i++) {
        PyObject *item = pr_sbas(&c->records[i]);
        if (item == NULL) {
            Py_DECREF(f[0]);
            return NULL;
        }
        PyList_SET_ITEM(f[0], (Py_ssize_t)i, item);
    }
    return make(K_SBASCHUNK, f);
}

static PyObject *pr_trgb(const ob3d_trgb_record *rec) {
    PyObject *f[1];
    f[0] = p_floats(rec->to_rgb, rec->to_rgb_count);
    return make(K_TRGBRECORD, f);
}

static PyObject *pc_trgb(const ob3d_trgb_chunk *c) {
    PyObject *f[1];
    uint32_t i;
    f[0] = PyList_New((Py_ssize_t)c->count);
    if (f[0] == NULL) return NULL;
    for (i = 0; i < c->count; i++) {
        PyObject *item = pr_trgb(&c->records[i]);
        if (item == NULL) {
            Py_DECREF(f[0]);
            return NULL;
        }
        PyList_SET_ITEM(f[0], (Py_ssize_t)i, item);
    }
    return make(K_TRGBCHUNK, f);
}

static PyObject *pr_vert(const ob3d_vert_record *rec) {
    PyObject *f[1];
    f[0] = p_tags(&rec->tags);
    return make(K_VERTRECORD, f);
}

static PyObject *pc_vert(const ob3d_vert_chunk *c) {
    PyObject *f[1];
    uint32_t i;
    f[0] = PyList_New((Py_ssize_t)c->count);
    if (f[0] == NULL) return NULL;
    for (i = 0; i < c->count; i++) {
        PyObject *item = pr_vert(&c->records[i]);
        if (item == NULL) {
            Py_DECREF(f[0]);
            return NULL;
        }
        PyList_SET_ITEM(f[0], (Py_ssize_t)i, item);
    }
    return make(K_VERTCHUNK, f);
}

static PyObject *pr_edge(const ob3d_edge_record *rec) {
    PyObject *f[2];
    f[0] = p_u32s(rec->points, 2u);
    f[1] = p_tags(&rec->tags);
    return make(K_EDGERECORD, f);
}

static PyObject *pc_edge(const ob3d_edge_chunk *c) {
    PyObject *f[1];
    uint32_t i;
    f[0] = PyList_New((Py_ssize_t)c->count);
    if (f[0] == NULL) return NULL;
    for (i = 0; i < c->count; i++) {
        PyObject *item = pr_edge(&c->records[i]);
        if (item == NULL) {
            Py_DECREF(f[0]);
            return NULL;
        }
        PyList_SET_ITEM(f[0], (Py_ssize_t)i, item);
    }
    return make(K_EDGECHUNK, f);
}

static PyObject *pr_spln(const ob3d_spln_record *rec) {
    PyObject *f[2];
    f[0] = p_u32s(rec->points, rec->points_count);
    f[1] = p_tags(&rec->tags);
    return make(K_SPLNRECORD, f);
}

static PyObject *pc_spln(const ob3d_spln_chunk *c) {
    PyObject *f[1];
    uint32_t i;
    f[0] = PyList_New((Py_ssize_t)c->count);
    if (f[0] == NULL) return NULL;
    for (i = 0; i < c->count; i++) {
        PyObject *item = pr_spln(&c->records[i]);
        if (item == NULL) {
            Py_DECREF(f[0]);
            return NULL;
        }
        PyList_SET_ITEM(f[0], (Py_ssize_t)i, item);
    }
    return make(K_SPLNCHUNK, f);
}

static PyObject *pr_prim(const ob3d_prim_record *rec) {
    PyObject *f[1];
    f[0] = p_tags(&rec->tags);
    return make(K_PRIMRECORD, f);
}

static PyObject *pc_prim(const ob3d_prim_chunk *c) {
    PyObject *f[1];
    uint32_t i;
    f[0] = PyList_New((Py_ssize_t)c->count);
    if (f[0] == NULL) return NULL;
    for (i = 0; i < c->count; i++) {
        PyObject *item = pr_prim(&c->records[i]);
        if (item == NULL) {
            Py_DECREF(f[0]);
            return NULL;
        }
        PyList_SET_ITEM(f[0], (Py_ssize_t)i, item);
    }
    return make(K_PRIMCHUNK, f);
}

static PyObject *pr_hier(const ob3d_hier_record *rec) {
    PyObject *f[1];
    f[0] = p_tags(&rec->tags);
    return make(K_HIERRECORD, f);
}

static PyObject *pc_hier(const ob3d_hier_chunk *c) {
    PyObject *f[1];
    uint32_t i;
    f[0] = PyList_New((Py_ssize_t)c->count);
    if (f[0] == NULL) return NULL;
    for (i = 0; i < c->count; i++) {
        PyObject *item = pr_hier(&c->records[i]);
        if (item == NULL) {
            Py_DECREF(f[0]);
            return NULL;
        }
        PyList_SET_ITEM(f[0], (Py_ssize_t)i, item);
    }
    return make(K_HIERCHUNK, f);
}

static PyObject *pr_attr(const ob3d_attr_record *rec) {
    PyObject *f[1];
    f[0] = p_tags(&rec->tags);
    return make(K_ATTRRECORD, f);
}

static PyObject *pc_attr(const ob3d_attr_chunk *c) {
    PyObject *f[1];
    uint32_t i;
    f[0] = PyList_New((Py_ssize_t)c->count);
    if (f[0] == NULL) return NULL;
    for (i = 0; i < c->count; i++) {
        PyObject *item = pr_attr(&c->records[i]);
        if (item == NULL) {
            Py_DECREF(f[0]);
            return NULL;
        }
        PyList_SET_ITEM(f[0], (Py_ssize_t)i, item);
    }
    return make(K_ATTRCHUNK, f);
}

static PyObject *pr_txtr(const ob3d_txtr_record *rec) {
    PyObject *f[2];
    f[0] = p_text(&rec->name);
    f[1] = p_tags(&rec->tags);
    return make(K_TXTRRECORD, f);
}

static PyObject *pc_txtr(const ob3d_txtr_chunk *c) {
    PyObject *f[1];
    uint32_t i;
    f[0] = PyList_New((Py_ssize_t)c->count);
    if (f[0] == NULL) return NULL;
    for (i = 0; i < c->count; i++) {
        PyObject *item = pr_txtr(&c->records[i]);
        if (item == NULL) {
            Py_DECREF(f[0]);
            return NULL;
        }
        PyList_SET_ITEM(f[0], (Py_ssize_t)i, item);
    }
    return make(K_TXTRCHUNK, f);
}

static PyObject *pc_back(const ob3d_back_chunk *c) {
    PyObject *f[1];
    f[0] = p_tags(&c->tags);
    return make(K_BACKCHUNK, f);
}

static PyObject *pr_obsv(const ob3d_obsv_record *rec) {
    PyObject *f[1];
    f[0] = p_tags(&rec->tags);
    return make(K_OBSVRECORD, f);
}

static PyObject *pc_obsv(const ob3d_obsv_chunk *c) {
    PyObject *f[1];
    uint32_t i;
    f[0] = PyList_New((Py_ssize_t)c->count);
    if (f[0] == NULL) return NULL;
    for (i = 0; i < c->count; i++) {
        PyObject *item = pr_obsv(&c->records[i]);
        if (item == NULL) {
            Py_DECREF(f[0]);
            return NULL;
        }
        PyList_SET_ITEM(f[0], (Py_ssize_t)i, item);
    }
    return make(K_OBSVCHUNK, f);
}

static PyObject *pr_disp(const ob3d_disp_record *rec) {
    PyObject *f[1];
    f[0] = p_tags(&rec->tags);
    return make(K_DISPRECORD, f);
}

static PyObject *pc_disp(const ob3d_disp_chunk *c) {
    PyObject *f[1];
    uint32_t i;
    f[0] = PyList_New((Py_ssize_t)c->count);
    if (f[0] == NULL) return NULL;
    for (i = 0; i < c->count; i++) {
        PyObject *item = pr_disp(&c->records[i]);
        if (item == NULL) {
            Py_DECREF(f[0]);
            return NULL;
        }
        PyList_SET_ITEM(f[0], (Py_ssize_t)i, item);
    }
    return make(K_DISPCHUNK, f);
}

static PyObject *p_chunk(const ob3d_chunk *ch) {
    PyObject *f[2];
    switch (ch->kind) {
    case OB3D_CHUNK_RAW:
        f[0] = PyUnicode_DecodeLatin1(ch->id, 4, NULL);
        f[1] = p_bytes(ch->u.raw.data, ch->u.raw.len);
        return make(K_RAWCHUNK, f);
    case OB3D_CHUNK_PREF:
        return pc_pref(ch->u.pref);
    case OB3D_CHUNK_MACR:
        return pc_macr(ch->u.macr);
    case OB3D_CHUNK_SBAS:
        return pc_sbas(ch->u.sbas);
    case OB3D_CHUNK_TRGB:
        return pc_trgb(ch->u.trgb);
    case OB3D_CHUNK_VERT:
        return pc_vert(ch->u.vert);
    case OB3D_CHUNK_EDGE:
        return pc_edge(ch->u.edge);
    case OB3D_CHUNK_SPLN:
        return pc_spln(ch->u.spln);
    case OB3D_CHUNK_PRIM:
        return pc_prim(ch->u.prim);
    case OB3D_CHUNK_HIER:
        return pc_hier(ch->u.hier);
    case OB3D_CHUNK_ATTR:
        return pc_attr(ch->u.attr);
    case OB3D_CHUNK_TXTR:
        return pc_txtr(ch->u.txtr);
    case OB3D_CHUNK_BACK:
        return pc_back(ch->u.back);
    case OB3D_CHUNK_OBSV:
        return pc_obsv(ch->u.obsv);
    case OB3D_CHUNK_DISP:
        return pc_disp(ch->u.disp);
    }
    PyErr_SetString(PyExc_SystemError, "ob3d._accel: a chunk of no known kind");
    return NULL;
}

static PyObject *p_doc(const ob3d_doc *doc) {
    PyObject *f[2];
    uint32_t k;
    f[0] = PyList_New((Py_ssize_t)doc->count);
    if (f[0] == NULL) return NULL;
    for (k = 0; k < doc->count; k++) {
        PyObject *item = p_chunk(&doc->chunks[k]);
        if (item == NULL) {
            Py_DECREF(f[0]);
            return NULL;
        }
        PyList_SET_ITEM(f[0], (Py_ssize_t)k, item);
    }
    f[1] = PyList_New(0);
    return make(K_DOCUMENT, f);
}

/* ------------------------------------------------------------ decode */

static PyObject *accel_decode(PyObject *self, PyObject *data) {
    Py_buffer view;
    ob3d_doc *doc = NULL;
    ob3d_error err;
    ob3d_options options = {0};
    PyObject *made;
    int rc, collecting;
    (void)self;
    if (!bound) {
        PyErr_SetString(PyExc_RuntimeError, "ob3d._accel.bind() was not called");
        return NULL;
    }
    if (PyObject_GetBuffer(data, &view, PyBUF_SIMPLE) != 0) return NULL;
    Py_BEGIN_ALLOW_THREADS
    rc = ob3d_decode((const uint8_t *)view.buf, (size_t)view.len, &options, &doc, &err);
    Py_END_ALLOW_THREADS
    PyBuffer_Release(&view);
    if (rc != 0) Py_RETURN_NONE; /* the pure-Python codec raises its own error */
    /* a model is millions of objects without a cycle among them: collections
     * while it is made would only walk them again and again */
    collecting = PyGC_Disable();
    made = p_doc(doc);
    int_cache_clear();
    if (collecting) PyGC_Enable();
    ob3d_doc_free(doc);
    return made;
}

static PyMethodDef METHODS[] = {
    {"bind", accel_bind, METH_O, "bind(fingerprint): check the package's model is this module's; find its classes and their slots."},
    {"decode", accel_decode, METH_O,
     "decode(data) -> Document | None: strict decoding by the C codec; None where it refuses the file."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef MODULE = {
    PyModuleDef_HEAD_INIT, "ob3d._accel", "The C codec under ob3d.decode (built optionally).", -1, METHODS,
    NULL, NULL, NULL, NULL,
};

PyMODINIT_FUNC PyInit__accel(void) {
    return PyModule_Create(&MODULE);
}
