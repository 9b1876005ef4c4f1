/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit. */
/* ob3d._accel: the optional accelerator of ob3d.decode and ob3d.encode
 * (docs/performance.md).
 *
 * Decoding: the generated C codec reads and checks the file; this module
 * then makes the Python model from the C model, the same classes with the
 * same values as the pure-Python codec makes, each object allocated by its
 * type and its slots filled in place (a dataclass __init__ per object is what
 * it saves).  A file the C codec refuses gives None, and the pure-Python codec
 * decodes it again to raise its own error.
 *
 * Encoding: the Python model is read into a C model, refusing (None) any
 * value of a type, size or range it does not take, and the C encoder writes
 * it; a refusal or an encoder error leaves the document to the pure-Python
 * encoder, which writes it or raises its own error.
 *
 * bind() checks every class against the slots it was generated for, so a
 * package and an extension of different schemas never meet: bind() fails
 * and the pure-Python codec does it all.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <structmember.h>

#include <string.h>

#include "ob3d.h"

/* The model this module was generated for, digested (accel.py's fingerprint()):
 * codec.py passes its own to bind(). */
#define MODEL_FINGERPRINT "5997d268dc7b3698ca119bf3fa182c9c"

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
    if (PyObject_GetBuffer(data, &view, PyBUF_SIMPLE) != 0) {
        /* not one contiguous buffer (a strided memoryview, a str): what bytes() makes
         * of it, or its error, is the pure-Python decoder's to say */
        PyErr_Clear();
        Py_RETURN_NONE;
    }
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

/* ------------------------------------------------------------ encode
 *
 * The Python model read back into a C model for the C encoder.  Every
 * reader answers 0 (done), 1 (refused: a value of a type, size or range it
 * does not take) or -1 (a Python error, out of memory).  A refusal is not an
 * error: the pure-Python encoder then encodes the document and raises its own
 * error, so only documents both encoders write byte for byte come through
 * here, and every error is the reference's. */

/* Slot i of o, of class k (borrowed; NULL when unset). */
static PyObject *slot(PyObject *o, int k, int i) {
    return *(PyObject **)((char *)o + K[k].offset[i]);
}

static int s_int(PyObject *v, int64_t lo, int64_t hi, int64_t *out) {
    int overflow = 0;
    long long x;
    /* an enum or flags member is an int; a bool is not, as the pure encoder says */
    if (v == NULL || !PyLong_Check(v) || PyBool_Check(v)) return 1;
    x = PyLong_AsLongLongAndOverflow(v, &overflow);
    if (overflow || (x == -1 && PyErr_Occurred())) {
        PyErr_Clear();
        return 1;
    }
    if (x < lo || x > hi) return 1;
    *out = (int64_t)x;
    return 0;
}

static int s_bytes(const uint8_t *bytes, size_t len, ob3d_arena *a, const uint8_t **out) {
    uint8_t *copy = (uint8_t *)ob3d_arena_alloc(a, len ? len : 1u);
    if (copy == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    if (len) memcpy(copy, bytes, len);
    *out = copy;
    return 0;
}

/* A str of Latin-1 characters, as its bytes. */
static int s_latin1(PyObject *v, ob3d_arena *a, const uint8_t **bytes, uint32_t *len) {
    Py_ssize_t n;
    if (v == NULL || !PyUnicode_Check(v) || PyUnicode_READY(v) != 0) return 1;
    if (PyUnicode_KIND(v) != PyUnicode_1BYTE_KIND) return 1; /* a character above U+00FF */
    n = PyUnicode_GET_LENGTH(v);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    *len = (uint32_t)n;
    return s_bytes(PyUnicode_1BYTE_DATA(v), (size_t)n, a, bytes);
}

static int s_text(PyObject *v, ob3d_arena *a, ob3d_text *out) {
    return s_latin1(v, a, &out->bytes, &out->len);
}

static int s_float(PyObject *v, ob3d_arena *a, ob3d_float *out) {
    int64_t n;
    unsigned long long bits;
    PyObject *inner;
    PyTypeObject *t;
    if (v == NULL) return 1;
    t = Py_TYPE(v);
    if (t == K[K_IEEEDOUBLE].type) {
        inner = slot(v, K_IEEEDOUBLE, 0);
        if (inner == NULL || !PyLong_Check(inner)) return 1;
        bits = PyLong_AsUnsignedLongLong(inner);
        if (bits == (unsigned long long)-1 && PyErr_Occurred()) {
            PyErr_Clear();
            return 1;
        }
        *out = ob3d_float_double((uint64_t)bits);
        return 0;
    }
    if (t == K[K_CHARSTRING].type) {
        out->encoding = OB3D_ENC_CHARSTRING;
        return s_latin1(slot(v, K_CHARSTRING, 0), a, &out->v.text, &out->aux);
    }
    /* the extended's 96 bits are left to the pure-Python encoder: rare, and
     * not worth a second big-integer path here */
    if (t == K[K_IEEESINGLE].type) {
        if (s_int(slot(v, K_IEEESINGLE, 0), 0, INT64_C(0xFFFFFFFF), &n) != 0) return 1;
        *out = ob3d_float_single((uint32_t)n);
        return 0;
    }
    if (t == K[K_UINT8].type || t == K[K_UINT16].type || t == K[K_UINT32].type) {
        int k = t == K[K_UINT8].type ? K_UINT8 : t == K[K_UINT16].type ? K_UINT16 : K_UINT32;
        int64_t hi = k == K_UINT8 ? 0xFF : k == K_UINT16 ? 0xFFFF : INT64_C(0xFFFFFFFF);
        if (s_int(slot(v, k, 0), 0, hi, &n) != 0) return 1;
        out->v.bits = (uint64_t)n;
        out->aux = 0;
        out->encoding = (uint8_t)(k == K_UINT8 ? OB3D_ENC_UINT8 : k == K_UINT16 ? OB3D_ENC_UINT16 : OB3D_ENC_UINT32);
        return 0;
    }
    return 1;
}

static int s_floats_fixed(PyObject *v, ob3d_arena *a, ob3d_float *out, uint32_t n) {
    uint32_t i;
    int rc;
    if (v == NULL || !PyList_CheckExact(v) || PyList_GET_SIZE(v) != (Py_ssize_t)n) return 1;
    for (i = 0; i < n; i++) {
        if ((rc = s_float(PyList_GET_ITEM(v, (Py_ssize_t)i), a, &out[i])) != 0) return rc;
    }
    return 0;
}

static int s_floats(PyObject *v, ob3d_arena *a, ob3d_float **out, uint32_t *count) {
    Py_ssize_t n;
    if (v == NULL || !PyList_CheckExact(v)) return 1;
    n = PyList_GET_SIZE(v);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    *out = (ob3d_float *)ob3d_arena_array(a, n ? (size_t)n : 1u, sizeof(ob3d_float));
    if (*out == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    *count = (uint32_t)n;
    return s_floats_fixed(v, a, *out, (uint32_t)n);
}

static int s_u32s_fixed(PyObject *v, uint32_t *out, uint32_t n) {
    uint32_t i;
    int64_t x;
    if (v == NULL || !PyList_CheckExact(v) || PyList_GET_SIZE(v) != (Py_ssize_t)n) return 1;
    for (i = 0; i < n; i++) {
        if (s_int(PyList_GET_ITEM(v, (Py_ssize_t)i), INT64_C(0), INT64_C(4294967295), &x) != 0) return 1;
        out[i] = (uint32_t)x;
    }
    return 0;
}

static int s_u32s(PyObject *v, ob3d_arena *a, uint32_t **out, uint32_t *count) {
    Py_ssize_t n;
    if (v == NULL || !PyList_CheckExact(v)) return 1;
    n = PyList_GET_SIZE(v);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    *out = (uint32_t *)ob3d_arena_array(a, n ? (size_t)n : 1u, sizeof(uint32_t));
    if (*out == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    *count = (uint32_t)n;
    return s_u32s_fixed(v, *out, (uint32_t)n);
}

static int s_tags(PyObject *v, ob3d_arena *a, ob3d_tags *out);

static int s_ob3d_name(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_ob3d_name *v;
    int rc;
    v = (struct ob3d_ob3d_name *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.ob3d_name = v;
    if ((rc = s_text(slot(o, K_OB3DNAME, 0), a, &v->name)) != 0) return rc;
    tag->id = OB3D_TAG_OB3D_NAME;
    return 0;
}

static int s_ob3d_parent(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_ob3d_parent *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_ob3d_parent *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.ob3d_parent = v;
    if ((rc = s_int(slot(o, K_OB3DPARENT, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->parent = (uint32_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_OB3D_PARENT;
    return 0;
}

static int s_ob3d_clone(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_ob3d_clone *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_ob3d_clone *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.ob3d_clone = v;
    if ((rc = s_int(slot(o, K_OB3DCLONE, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->clone = (uint32_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_OB3D_CLONE;
    return 0;
}

static int s_ob3d_rel_surf(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_ob3d_rel_surf *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_ob3d_rel_surf *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.ob3d_rel_surf = v;
    if ((rc = s_int(slot(o, K_OB3DRELSURF, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->relsurf = (uint32_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_OB3D_REL_SURF;
    return 0;
}

static int s_ob3d_time_stamp(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_ob3d_time_stamp *v;
    int rc;
    v = (struct ob3d_ob3d_time_stamp *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.ob3d_time_stamp = v;
    if ((rc = s_float(slot(o, K_OB3DTIMESTAMP, 0), a, &v->timestamp)) != 0) return rc;
    tag->id = OB3D_TAG_OB3D_TIME_STAMP;
    return 0;
}

static int s_ob3d_cycle(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_ob3d_cycle *v;
    int rc;
    v = (struct ob3d_ob3d_cycle *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.ob3d_cycle = v;
    if ((rc = s_float(slot(o, K_OB3DCYCLE, 0), a, &v->start)) != 0) return rc;
    if ((rc = s_float(slot(o, K_OB3DCYCLE, 1), a, &v->length)) != 0) return rc;
    tag->id = OB3D_TAG_OB3D_CYCLE;
    return 0;
}

static int s_ob3d_interpolation(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_ob3d_interpolation *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_ob3d_interpolation *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.ob3d_interpolation = v;
    if ((rc = s_int(slot(o, K_OB3DINTERPOLATION, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->status = (ob3d_interpolation_flags)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_OB3D_INTERPOLATION;
    return 0;
}

static int s_ob3d_texture(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_ob3d_texture *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_ob3d_texture *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.ob3d_texture = v;
    if ((rc = s_int(slot(o, K_OB3DTEXTURE, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->texture = (uint32_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_OB3D_TEXTURE;
    return 0;
}

static int s_ob3d_script(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_ob3d_script *v;
    int rc;
    v = (struct ob3d_ob3d_script *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.ob3d_script = v;
    if ((rc = s_text(slot(o, K_OB3DSCRIPT, 0), a, &v->name)) != 0) return rc;
    tag->id = OB3D_TAG_OB3D_SCRIPT;
    return 0;
}

static int s_vert_position(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_vert_position *v;
    int rc;
    v = (struct ob3d_vert_position *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.vert_position = v;
    if ((rc = s_floats_fixed(slot(o, K_VERTPOSITION, 0), a, v->position, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_VERT_POSITION;
    return 0;
}

static int s_vert_velocity(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_vert_velocity *v;
    int rc;
    v = (struct ob3d_vert_velocity *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.vert_velocity = v;
    if ((rc = s_floats_fixed(slot(o, K_VERTVELOCITY, 0), a, v->velocity, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_VERT_VELOCITY;
    return 0;
}

static int s_spln_basis(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_spln_basis *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_spln_basis *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.spln_basis = v;
    if ((rc = s_int(slot(o, K_SPLNBASIS, 0), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->basisnum = (ob3d_sbas_basis_number_enum)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_SPLN_BASIS;
    return 0;
}

static int s_spln_nurb_order(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_spln_nurb_order *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_spln_nurb_order *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.spln_nurb_order = v;
    if ((rc = s_int(slot(o, K_SPLNNURBORDER, 0), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->order = (uint16_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_SPLN_NURB_ORDER;
    return 0;
}

static int s_spln_trim_surf(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_spln_trim_surf *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_spln_trim_surf *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.spln_trim_surf = v;
    if ((rc = s_int(slot(o, K_SPLNTRIMSURF, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->trimsurf = (uint32_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_SPLN_TRIM_SURF;
    return 0;
}

static int s_spln_nurb_knots(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_spln_nurb_knots *v;
    int rc;
    v = (struct ob3d_spln_nurb_knots *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.spln_nurb_knots = v;
    if ((rc = s_floats(slot(o, K_SPLNNURBKNOTS, 0), a, &v->knots, &v->knots_count)) != 0) return rc;
    tag->id = OB3D_TAG_SPLN_NURB_KNOTS;
    return 0;
}

static int s_spln_nurb_weights(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_spln_nurb_weights *v;
    int rc;
    v = (struct ob3d_spln_nurb_weights *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.spln_nurb_weights = v;
    if ((rc = s_floats(slot(o, K_SPLNNURBWEIGHTS, 0), a, &v->weights, &v->weights_count)) != 0) return rc;
    tag->id = OB3D_TAG_SPLN_NURB_WEIGHTS;
    return 0;
}

static int s_prim_points(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_points *v;
    int rc;
    v = (struct ob3d_prim_points *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_points = v;
    if ((rc = s_u32s(slot(o, K_PRIMPOINTS, 0), a, &v->points, &v->points_count)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_POINTS;
    return 0;
}

static int s_prim_poly_smoothing(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_poly_smoothing *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_prim_poly_smoothing *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_poly_smoothing = v;
    if ((rc = s_int(slot(o, K_PRIMPOLYSMOOTHING, 0), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->smoothing = (ob3d_prim_poly_smoothing_enum)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_POLY_SMOOTHING;
    return 0;
}

static int s_prim_surf_basis(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_surf_basis *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_prim_surf_basis *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_surf_basis = v;
    if ((rc = s_int(slot(o, K_PRIMSURFBASIS, 0), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->ubasis = (ob3d_sbas_basis_number_enum)iv, 0)) != 0) return rc;
    if ((rc = s_int(slot(o, K_PRIMSURFBASIS, 1), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->vbasis = (ob3d_sbas_basis_number_enum)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_SURF_BASIS;
    return 0;
}

static int s_prim_nurb_order(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_nurb_order *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_prim_nurb_order *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_nurb_order = v;
    if ((rc = s_int(slot(o, K_PRIMNURBORDER, 0), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->uorder = (uint16_t)iv, 0)) != 0) return rc;
    if ((rc = s_int(slot(o, K_PRIMNURBORDER, 1), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->vorder = (uint16_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_NURB_ORDER;
    return 0;
}

static int s_prim_contours(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_contours *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_prim_contours *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_contours = v;
    if ((rc = s_int(slot(o, K_PRIMCONTOURS, 0), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->ucon = (uint16_t)iv, 0)) != 0) return rc;
    if ((rc = s_int(slot(o, K_PRIMCONTOURS, 1), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->vcon = (uint16_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_CONTOURS;
    return 0;
}

static int s_prim_nurb_knots(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_nurb_knots *v;
    int rc;
    v = (struct ob3d_prim_nurb_knots *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_nurb_knots = v;
    if ((rc = s_floats(slot(o, K_PRIMNURBKNOTS, 0), a, &v->uknots, &v->uknots_count)) != 0) return rc;
    if ((rc = s_floats(slot(o, K_PRIMNURBKNOTS, 1), a, &v->vknots, &v->vknots_count)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_NURB_KNOTS;
    return 0;
}

static int s_prim_nurb_weights(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_nurb_weights *v;
    int rc;
    v = (struct ob3d_prim_nurb_weights *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_nurb_weights = v;
    if ((rc = s_floats(slot(o, K_PRIMNURBWEIGHTS, 0), a, &v->weights, &v->weights_count)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_NURB_WEIGHTS;
    return 0;
}

static int s_prim_texture_space(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_texture_space *v;
    int rc;
    v = (struct ob3d_prim_texture_space *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_texture_space = v;
    if ((rc = s_float(slot(o, K_PRIMTEXTURESPACE, 0), a, &v->umin)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMTEXTURESPACE, 1), a, &v->vmin)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMTEXTURESPACE, 2), a, &v->umax)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMTEXTURESPACE, 3), a, &v->vmax)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_TEXTURE_SPACE;
    return 0;
}

static int s_prim_rectangular_solid(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    (void)o;
    (void)a;
    tag->u.any = NULL;
    tag->id = OB3D_TAG_PRIM_RECTANGULAR_SOLID;
    return 0;
}

static int s_prim_ellipsoid(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    (void)o;
    (void)a;
    tag->u.any = NULL;
    tag->id = OB3D_TAG_PRIM_ELLIPSOID;
    return 0;
}

static int s_prim_prism(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_prism *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_prim_prism *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_prism = v;
    if ((rc = s_int(slot(o, K_PRIMPRISM, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->hierindex = (uint32_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_PRISM;
    return 0;
}

static int s_prim_surface_revolution(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_surface_revolution *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_prim_surface_revolution *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_surface_revolution = v;
    if ((rc = s_int(slot(o, K_PRIMSURFACEREVOLUTION, 0), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->axis = (ob3d_prim_revolution_axis_enum)iv, 0)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMSURFACEREVOLUTION, 1), a, &v->anglerev)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_SURFACE_REVOLUTION;
    return 0;
}

static int s_prim_semi_infinite_space(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_semi_infinite_space *v;
    int rc;
    v = (struct ob3d_prim_semi_infinite_space *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_semi_infinite_space = v;
    if ((rc = s_floats_fixed(slot(o, K_PRIMSEMIINFINITESPACE, 0), a, v->vec_1, 3u)) != 0) return rc;
    if ((rc = s_floats_fixed(slot(o, K_PRIMSEMIINFINITESPACE, 1), a, v->vec_2, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_SEMI_INFINITE_SPACE;
    return 0;
}

static int s_prim_ri_sphere(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_ri_sphere *v;
    int rc;
    v = (struct ob3d_prim_ri_sphere *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_ri_sphere = v;
    if ((rc = s_float(slot(o, K_PRIMRISPHERE, 0), a, &v->radius)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRISPHERE, 1), a, &v->zmin)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRISPHERE, 2), a, &v->zmax)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRISPHERE, 3), a, &v->thetamax)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_RI_SPHERE;
    return 0;
}

static int s_prim_ri_cone(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_ri_cone *v;
    int rc;
    v = (struct ob3d_prim_ri_cone *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_ri_cone = v;
    if ((rc = s_float(slot(o, K_PRIMRICONE, 0), a, &v->radius)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRICONE, 1), a, &v->height)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRICONE, 2), a, &v->thetamax)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_RI_CONE;
    return 0;
}

static int s_prim_ri_disk(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_ri_disk *v;
    int rc;
    v = (struct ob3d_prim_ri_disk *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_ri_disk = v;
    if ((rc = s_float(slot(o, K_PRIMRIDISK, 0), a, &v->radius)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRIDISK, 1), a, &v->height)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRIDISK, 2), a, &v->thetamax)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_RI_DISK;
    return 0;
}

static int s_prim_ri_cylinder(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_ri_cylinder *v;
    int rc;
    v = (struct ob3d_prim_ri_cylinder *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_ri_cylinder = v;
    if ((rc = s_float(slot(o, K_PRIMRICYLINDER, 0), a, &v->radius)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRICYLINDER, 1), a, &v->zmin)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRICYLINDER, 2), a, &v->zmax)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRICYLINDER, 3), a, &v->thetamax)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_RI_CYLINDER;
    return 0;
}

static int s_prim_hyperboloid(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_hyperboloid *v;
    int rc;
    v = (struct ob3d_prim_hyperboloid *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_hyperboloid = v;
    if ((rc = s_floats_fixed(slot(o, K_PRIMHYPERBOLOID, 0), a, v->point_1, 3u)) != 0) return rc;
    if ((rc = s_floats_fixed(slot(o, K_PRIMHYPERBOLOID, 1), a, v->point_2, 3u)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMHYPERBOLOID, 2), a, &v->thetamax)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_HYPERBOLOID;
    return 0;
}

static int s_prim_ri_paraboloid(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_ri_paraboloid *v;
    int rc;
    v = (struct ob3d_prim_ri_paraboloid *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_ri_paraboloid = v;
    if ((rc = s_float(slot(o, K_PRIMRIPARABOLOID, 0), a, &v->radiusmax)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRIPARABOLOID, 1), a, &v->zmin)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRIPARABOLOID, 2), a, &v->zmax)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRIPARABOLOID, 3), a, &v->thetamax)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_RI_PARABOLOID;
    return 0;
}

static int s_prim_ri_torus(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_prim_ri_torus *v;
    int rc;
    v = (struct ob3d_prim_ri_torus *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.prim_ri_torus = v;
    if ((rc = s_float(slot(o, K_PRIMRITORUS, 0), a, &v->majorrad)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRITORUS, 1), a, &v->minorrad)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRITORUS, 2), a, &v->phimin)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRITORUS, 3), a, &v->phimax)) != 0) return rc;
    if ((rc = s_float(slot(o, K_PRIMRITORUS, 4), a, &v->thetamax)) != 0) return rc;
    tag->id = OB3D_TAG_PRIM_RI_TORUS;
    return 0;
}

static int s_hier_type(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_hier_type *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_hier_type *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.hier_type = v;
    if ((rc = s_int(slot(o, K_HIERTYPE, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->type = (ob3d_hier_type_enum)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_HIER_TYPE;
    return 0;
}

static int s_hier_custom_type_name(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_hier_custom_type_name *v;
    int rc;
    v = (struct ob3d_hier_custom_type_name *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.hier_custom_type_name = v;
    if ((rc = s_text(slot(o, K_HIERCUSTOMTYPENAME, 0), a, &v->name)) != 0) return rc;
    tag->id = OB3D_TAG_HIER_CUSTOM_TYPE_NAME;
    return 0;
}

static int s_hier_hier_status(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_hier_hier_status *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_hier_hier_status *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.hier_hier_status = v;
    if ((rc = s_int(slot(o, K_HIERHIERSTATUS, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->status = (ob3d_hier_status_flags)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_HIER_HIER_STATUS;
    return 0;
}

static int s_hier_bounding_box(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_hier_bounding_box *v;
    int rc;
    v = (struct ob3d_hier_bounding_box *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.hier_bounding_box = v;
    if ((rc = s_floats_fixed(slot(o, K_HIERBOUNDINGBOX, 0), a, v->low, 3u)) != 0) return rc;
    if ((rc = s_floats_fixed(slot(o, K_HIERBOUNDINGBOX, 1), a, v->high, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_HIER_BOUNDING_BOX;
    return 0;
}

static int s_hier_lamp_type(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_hier_lamp_type *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_hier_lamp_type *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.hier_lamp_type = v;
    if ((rc = s_int(slot(o, K_HIERLAMPTYPE, 0), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->lamptype = (ob3d_hier_lamp_type_enum)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_HIER_LAMP_TYPE;
    return 0;
}

static int s_hier_size(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_hier_size *v;
    int rc;
    v = (struct ob3d_hier_size *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.hier_size = v;
    if ((rc = s_floats_fixed(slot(o, K_HIERSIZE, 0), a, v->size, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_HIER_SIZE;
    return 0;
}

static int s_hier_shear(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_hier_shear *v;
    int rc;
    v = (struct ob3d_hier_shear *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.hier_shear = v;
    if ((rc = s_floats_fixed(slot(o, K_HIERSHEAR, 0), a, v->shear, 6u)) != 0) return rc;
    tag->id = OB3D_TAG_HIER_SHEAR;
    return 0;
}

static int s_hier_local_origin(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_hier_local_origin *v;
    int rc;
    v = (struct ob3d_hier_local_origin *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.hier_local_origin = v;
    if ((rc = s_floats_fixed(slot(o, K_HIERLOCALORIGIN, 0), a, v->locorig, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_HIER_LOCAL_ORIGIN;
    return 0;
}

static int s_hier_velocity(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_hier_velocity *v;
    int rc;
    v = (struct ob3d_hier_velocity *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.hier_velocity = v;
    if ((rc = s_floats_fixed(slot(o, K_HIERVELOCITY, 0), a, v->velocity, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_HIER_VELOCITY;
    return 0;
}

static int s_hier_axes(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_hier_axes *v;
    int rc;
    v = (struct ob3d_hier_axes *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.hier_axes = v;
    if ((rc = s_floats_fixed(slot(o, K_HIERAXES, 0), a, v->axes, 9u)) != 0) return rc;
    tag->id = OB3D_TAG_HIER_AXES;
    return 0;
}

static int s_hier_ypr_angles(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_hier_ypr_angles *v;
    int rc;
    v = (struct ob3d_hier_ypr_angles *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.hier_ypr_angles = v;
    if ((rc = s_floats_fixed(slot(o, K_HIERYPRANGLES, 0), a, v->yprang, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_HIER_YPR_ANGLES;
    return 0;
}

static int s_hier_xyz_angles(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_hier_xyz_angles *v;
    int rc;
    v = (struct ob3d_hier_xyz_angles *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.hier_xyz_angles = v;
    if ((rc = s_floats_fixed(slot(o, K_HIERXYZANGLES, 0), a, v->xyzang, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_HIER_XYZ_ANGLES;
    return 0;
}

static int s_hier_translate(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_hier_translate *v;
    int rc;
    v = (struct ob3d_hier_translate *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.hier_translate = v;
    if ((rc = s_floats_fixed(slot(o, K_HIERTRANSLATE, 0), a, v->trans, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_HIER_TRANSLATE;
    return 0;
}

static int s_hier_rel_ypr_angles(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_hier_rel_ypr_angles *v;
    int rc;
    v = (struct ob3d_hier_rel_ypr_angles *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.hier_rel_ypr_angles = v;
    if ((rc = s_floats_fixed(slot(o, K_HIERRELYPRANGLES, 0), a, v->yprang, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_HIER_REL_YPR_ANGLES;
    return 0;
}

static int s_hier_rel_xyz_angles(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_hier_rel_xyz_angles *v;
    int rc;
    v = (struct ob3d_hier_rel_xyz_angles *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.hier_rel_xyz_angles = v;
    if ((rc = s_floats_fixed(slot(o, K_HIERRELXYZANGLES, 0), a, v->xyzang, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_HIER_REL_XYZ_ANGLES;
    return 0;
}

static int s_obsv_observer_hierarchy(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_obsv_observer_hierarchy *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_obsv_observer_hierarchy *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.obsv_observer_hierarchy = v;
    if ((rc = s_int(slot(o, K_OBSVOBSERVERHIERARCHY, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->index = (uint32_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_OBSV_OBSERVER_HIERARCHY;
    return 0;
}

static int s_obsv_target_hierarchy(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_obsv_target_hierarchy *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_obsv_target_hierarchy *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.obsv_target_hierarchy = v;
    if ((rc = s_int(slot(o, K_OBSVTARGETHIERARCHY, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->index = (uint32_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_OBSV_TARGET_HIERARCHY;
    return 0;
}

static int s_obsv_observer(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_obsv_observer *v;
    int rc;
    v = (struct ob3d_obsv_observer *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.obsv_observer = v;
    if ((rc = s_floats_fixed(slot(o, K_OBSVOBSERVER, 0), a, v->observer, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_OBSV_OBSERVER;
    return 0;
}

static int s_obsv_target(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_obsv_target *v;
    int rc;
    v = (struct ob3d_obsv_target *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.obsv_target = v;
    if ((rc = s_floats_fixed(slot(o, K_OBSVTARGET, 0), a, v->target, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_OBSV_TARGET;
    return 0;
}

static int s_obsv_distance(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_obsv_distance *v;
    int rc;
    v = (struct ob3d_obsv_distance *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.obsv_distance = v;
    if ((rc = s_floats_fixed(slot(o, K_OBSVDISTANCE, 0), a, v->distance, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_OBSV_DISTANCE;
    return 0;
}

static int s_obsv_orientation(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_obsv_orientation *v;
    int rc;
    v = (struct ob3d_obsv_orientation *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.obsv_orientation = v;
    if ((rc = s_floats_fixed(slot(o, K_OBSVORIENTATION, 0), a, v->yprang, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_OBSV_ORIENTATION;
    return 0;
}

static int s_obsv_tilt(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_obsv_tilt *v;
    int rc;
    v = (struct ob3d_obsv_tilt *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.obsv_tilt = v;
    if ((rc = s_float(slot(o, K_OBSVTILT, 0), a, &v->tilt)) != 0) return rc;
    tag->id = OB3D_TAG_OBSV_TILT;
    return 0;
}

static int s_obsv_field_of_view(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_obsv_field_of_view *v;
    int rc;
    v = (struct ob3d_obsv_field_of_view *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.obsv_field_of_view = v;
    if ((rc = s_float(slot(o, K_OBSVFIELDOFVIEW, 0), a, &v->fieldofview)) != 0) return rc;
    tag->id = OB3D_TAG_OBSV_FIELD_OF_VIEW;
    return 0;
}

static int s_obsv_recording_medium(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_obsv_recording_medium *v;
    int rc;
    v = (struct ob3d_obsv_recording_medium *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.obsv_recording_medium = v;
    if ((rc = s_float(slot(o, K_OBSVRECORDINGMEDIUM, 0), a, &v->recwidth)) != 0) return rc;
    if ((rc = s_float(slot(o, K_OBSVRECORDINGMEDIUM, 1), a, &v->recheight)) != 0) return rc;
    tag->id = OB3D_TAG_OBSV_RECORDING_MEDIUM;
    return 0;
}

static int s_obsv_focal_length(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_obsv_focal_length *v;
    int rc;
    v = (struct ob3d_obsv_focal_length *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.obsv_focal_length = v;
    if ((rc = s_float(slot(o, K_OBSVFOCALLENGTH, 0), a, &v->focal_length)) != 0) return rc;
    tag->id = OB3D_TAG_OBSV_FOCAL_LENGTH;
    return 0;
}

static int s_obsv_aperture(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_obsv_aperture *v;
    int rc;
    v = (struct ob3d_obsv_aperture *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.obsv_aperture = v;
    if ((rc = s_float(slot(o, K_OBSVAPERTURE, 0), a, &v->aperture)) != 0) return rc;
    tag->id = OB3D_TAG_OBSV_APERTURE;
    return 0;
}

static int s_obsv_stop_number(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_obsv_stop_number *v;
    int rc;
    v = (struct ob3d_obsv_stop_number *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.obsv_stop_number = v;
    if ((rc = s_float(slot(o, K_OBSVSTOPNUMBER, 0), a, &v->stopnum)) != 0) return rc;
    tag->id = OB3D_TAG_OBSV_STOP_NUMBER;
    return 0;
}

static int s_obsv_shutter_speed(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_obsv_shutter_speed *v;
    int rc;
    v = (struct ob3d_obsv_shutter_speed *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.obsv_shutter_speed = v;
    if ((rc = s_float(slot(o, K_OBSVSHUTTERSPEED, 0), a, &v->shutspeed)) != 0) return rc;
    tag->id = OB3D_TAG_OBSV_SHUTTER_SPEED;
    return 0;
}

static int s_obsv_separation(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_obsv_separation *v;
    int rc;
    v = (struct ob3d_obsv_separation *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.obsv_separation = v;
    if ((rc = s_float(slot(o, K_OBSVSEPARATION, 0), a, &v->separation)) != 0) return rc;
    tag->id = OB3D_TAG_OBSV_SEPARATION;
    return 0;
}

static int s_disp_window_parms(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_disp_window_parms *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_disp_window_parms *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.disp_window_parms = v;
    if ((rc = s_int(slot(o, K_DISPWINDOWPARMS, 0), INT64_C(-32768), INT64_C(32767), &iv) ? 1 : (v->left = (int16_t)iv, 0)) != 0) return rc;
    if ((rc = s_int(slot(o, K_DISPWINDOWPARMS, 1), INT64_C(-32768), INT64_C(32767), &iv) ? 1 : (v->top = (int16_t)iv, 0)) != 0) return rc;
    if ((rc = s_int(slot(o, K_DISPWINDOWPARMS, 2), INT64_C(-32768), INT64_C(32767), &iv) ? 1 : (v->width = (int16_t)iv, 0)) != 0) return rc;
    if ((rc = s_int(slot(o, K_DISPWINDOWPARMS, 3), INT64_C(-32768), INT64_C(32767), &iv) ? 1 : (v->height = (int16_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_DISP_WINDOW_PARMS;
    return 0;
}

static int s_disp_view_status(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_disp_view_status *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_disp_view_status *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.disp_view_status = v;
    if ((rc = s_int(slot(o, K_DISPVIEWSTATUS, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->viewstatus = (ob3d_disp_view_status_flags)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_DISP_VIEW_STATUS;
    return 0;
}

static int s_disp_frame_rate(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_disp_frame_rate *v;
    int rc;
    v = (struct ob3d_disp_frame_rate *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.disp_frame_rate = v;
    if ((rc = s_float(slot(o, K_DISPFRAMERATE, 0), a, &v->framerate)) != 0) return rc;
    tag->id = OB3D_TAG_DISP_FRAME_RATE;
    return 0;
}

static int s_back_ground_texture(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_back_ground_texture *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_back_ground_texture *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.back_ground_texture = v;
    if ((rc = s_int(slot(o, K_BACKGROUNDTEXTURE, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->texindex = (uint32_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_BACK_GROUND_TEXTURE;
    return 0;
}

static int s_back_sky_texture(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_back_sky_texture *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_back_sky_texture *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.back_sky_texture = v;
    if ((rc = s_int(slot(o, K_BACKSKYTEXTURE, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->texindex = (uint32_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_BACK_SKY_TEXTURE;
    return 0;
}

static int s_back_enviro_texture(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_back_enviro_texture *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_back_enviro_texture *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.back_enviro_texture = v;
    if ((rc = s_int(slot(o, K_BACKENVIROTEXTURE, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->texindex = (uint32_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_BACK_ENVIRO_TEXTURE;
    return 0;
}

static int s_attr_colour_size(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_colour_size *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_attr_colour_size *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_colour_size = v;
    if ((rc = s_int(slot(o, K_ATTRCOLOURSIZE, 0), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->cols = (uint16_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_COLOUR_SIZE;
    return 0;
}

static int s_attr_diffuse(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_diffuse *v;
    int rc;
    v = (struct ob3d_attr_diffuse *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_diffuse = v;
    if ((rc = s_floats(slot(o, K_ATTRDIFFUSE, 0), a, &v->diffuse, &v->diffuse_count)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_DIFFUSE;
    return 0;
}

static int s_attr_reflect(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_reflect *v;
    int rc;
    v = (struct ob3d_attr_reflect *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_reflect = v;
    if ((rc = s_floats(slot(o, K_ATTRREFLECT, 0), a, &v->reflect, &v->reflect_count)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_REFLECT;
    return 0;
}

static int s_attr_transmit(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_transmit *v;
    int rc;
    v = (struct ob3d_attr_transmit *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_transmit = v;
    if ((rc = s_floats(slot(o, K_ATTRTRANSMIT, 0), a, &v->transmit, &v->transmit_count)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_TRANSMIT;
    return 0;
}

static int s_attr_ambient(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_ambient *v;
    int rc;
    v = (struct ob3d_attr_ambient *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_ambient = v;
    if ((rc = s_floats(slot(o, K_ATTRAMBIENT, 0), a, &v->ambient, &v->ambient_count)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_AMBIENT;
    return 0;
}

static int s_attr_illumin(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_illumin *v;
    int rc;
    v = (struct ob3d_attr_illumin *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_illumin = v;
    if ((rc = s_floats(slot(o, K_ATTRILLUMIN, 0), a, &v->illumin, &v->illumin_count)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_ILLUMIN;
    return 0;
}

static int s_attr_opacity(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_opacity *v;
    int rc;
    v = (struct ob3d_attr_opacity *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_opacity = v;
    if ((rc = s_float(slot(o, K_ATTROPACITY, 0), a, &v->opacity)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_OPACITY;
    return 0;
}

static int s_attr_index_refract(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_index_refract *v;
    int rc;
    v = (struct ob3d_attr_index_refract *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_index_refract = v;
    if ((rc = s_floats(slot(o, K_ATTRINDEXREFRACT, 0), a, &v->indexref, &v->indexref_count)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_INDEX_REFRACT;
    return 0;
}

static int s_attr_spec_high_light(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_spec_high_light *v;
    int rc;
    v = (struct ob3d_attr_spec_high_light *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_spec_high_light = v;
    if ((rc = s_float(slot(o, K_ATTRSPECHIGHLIGHT, 0), a, &v->specularpercent)) != 0) return rc;
    if ((rc = s_float(slot(o, K_ATTRSPECHIGHLIGHT, 1), a, &v->roughness)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_SPEC_HIGH_LIGHT;
    return 0;
}

static int s_attr_phong_high_light(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_phong_high_light *v;
    int rc;
    v = (struct ob3d_attr_phong_high_light *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_phong_high_light = v;
    if ((rc = s_float(slot(o, K_ATTRPHONGHIGHLIGHT, 0), a, &v->phongpercent)) != 0) return rc;
    if ((rc = s_float(slot(o, K_ATTRPHONGHIGHLIGHT, 1), a, &v->phongsize)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_PHONG_HIGH_LIGHT;
    return 0;
}

static int s_attr_highlight_colour(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_highlight_colour *v;
    int rc;
    v = (struct ob3d_attr_highlight_colour *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_highlight_colour = v;
    if ((rc = s_floats(slot(o, K_ATTRHIGHLIGHTCOLOUR, 0), a, &v->highlight, &v->highlight_count)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_HIGHLIGHT_COLOUR;
    return 0;
}

static int s_attr_light_intensity(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_light_intensity *v;
    int rc;
    v = (struct ob3d_attr_light_intensity *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_light_intensity = v;
    if ((rc = s_float(slot(o, K_ATTRLIGHTINTENSITY, 0), a, &v->intensity)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_LIGHT_INTENSITY;
    return 0;
}

static int s_attr_light_direction(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_light_direction *v;
    int rc;
    v = (struct ob3d_attr_light_direction *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_light_direction = v;
    if ((rc = s_floats_fixed(slot(o, K_ATTRLIGHTDIRECTION, 0), a, v->dir, 3u)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_LIGHT_DIRECTION;
    return 0;
}

static int s_attr_cone_light(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_cone_light *v;
    int rc;
    v = (struct ob3d_attr_cone_light *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_cone_light = v;
    if ((rc = s_float(slot(o, K_ATTRCONELIGHT, 0), a, &v->coneangle)) != 0) return rc;
    if ((rc = s_float(slot(o, K_ATTRCONELIGHT, 1), a, &v->conedeltaangle)) != 0) return rc;
    if ((rc = s_float(slot(o, K_ATTRCONELIGHT, 2), a, &v->beamdistrib)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_CONE_LIGHT;
    return 0;
}

static int s_attr_area_light(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_area_light *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_attr_area_light *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_area_light = v;
    if ((rc = s_int(slot(o, K_ATTRAREALIGHT, 0), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->width = (uint16_t)iv, 0)) != 0) return rc;
    if ((rc = s_int(slot(o, K_ATTRAREALIGHT, 1), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->height = (uint16_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_AREA_LIGHT;
    return 0;
}

static int s_attr_fog(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_fog *v;
    int rc;
    v = (struct ob3d_attr_fog *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_fog = v;
    if ((rc = s_floats(slot(o, K_ATTRFOG, 0), a, &v->col, &v->col_count)) != 0) return rc;
    if ((rc = s_float(slot(o, K_ATTRFOG, 1), a, &v->mindist)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_FOG;
    return 0;
}

static int s_attr_depth_cue(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_depth_cue *v;
    int rc;
    v = (struct ob3d_attr_depth_cue *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_depth_cue = v;
    if ((rc = s_floats(slot(o, K_ATTRDEPTHCUE, 0), a, &v->col, &v->col_count)) != 0) return rc;
    if ((rc = s_float(slot(o, K_ATTRDEPTHCUE, 1), a, &v->mindist)) != 0) return rc;
    if ((rc = s_float(slot(o, K_ATTRDEPTHCUE, 2), a, &v->maxdist)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_DEPTH_CUE;
    return 0;
}

static int s_attr_environ_illumin(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_environ_illumin *v;
    int rc;
    v = (struct ob3d_attr_environ_illumin *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_environ_illumin = v;
    if ((rc = s_floats(slot(o, K_ATTRENVIRONILLUMIN, 0), a, &v->illum, &v->illum_count)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_ENVIRON_ILLUMIN;
    return 0;
}

static int s_attr_env_index_refract(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_attr_env_index_refract *v;
    int rc;
    v = (struct ob3d_attr_env_index_refract *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.attr_env_index_refract = v;
    if ((rc = s_float(slot(o, K_ATTRENVINDEXREFRACT, 0), a, &v->index)) != 0) return rc;
    tag->id = OB3D_TAG_ATTR_ENV_INDEX_REFRACT;
    return 0;
}

static int s_txtr_default(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_txtr_default *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_txtr_default *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.txtr_default = v;
    if ((rc = s_int(slot(o, K_TXTRDEFAULT, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->attindex = (uint32_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_TXTR_DEFAULT;
    return 0;
}

static int s_txtr_render_type(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_txtr_render_type *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_txtr_render_type *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.txtr_render_type = v;
    if ((rc = s_int(slot(o, K_TXTRRENDERTYPE, 0), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->rendertype = (ob3d_txtr_render_type_flags)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_TXTR_RENDER_TYPE;
    return 0;
}

static int s_txtr_space(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_txtr_space *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_txtr_space *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.txtr_space = v;
    if ((rc = s_int(slot(o, K_TXTRSPACE, 0), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->size = (uint16_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_TXTR_SPACE;
    return 0;
}

static int s_txtr_bounding_box(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_txtr_bounding_box *v;
    int rc;
    v = (struct ob3d_txtr_bounding_box *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.txtr_bounding_box = v;
    if ((rc = s_floats(slot(o, K_TXTRBOUNDINGBOX, 0), a, &v->low, &v->low_count)) != 0) return rc;
    if ((rc = s_floats(slot(o, K_TXTRBOUNDINGBOX, 1), a, &v->high, &v->high_count)) != 0) return rc;
    tag->id = OB3D_TAG_TXTR_BOUNDING_BOX;
    return 0;
}

static int s_txtr_center(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_txtr_center *v;
    int rc;
    v = (struct ob3d_txtr_center *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.txtr_center = v;
    if ((rc = s_floats(slot(o, K_TXTRCENTER, 0), a, &v->cen, &v->cen_count)) != 0) return rc;
    tag->id = OB3D_TAG_TXTR_CENTER;
    return 0;
}

static int s_txtr_bit_map(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_txtr_bit_map *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_txtr_bit_map *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.txtr_bit_map = v;
    if ((rc = s_text(slot(o, K_TXTRBITMAP, 0), a, &v->name)) != 0) return rc;
    if ((rc = s_int(slot(o, K_TXTRBITMAP, 1), INT64_C(0), INT64_C(65535), &iv) ? 1 : (v->channel = (uint16_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_TXTR_BIT_MAP;
    return 0;
}

static int s_txtr_checker(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_txtr_checker *v;
    int rc;
    v = (struct ob3d_txtr_checker *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.txtr_checker = v;
    if ((rc = s_floats(slot(o, K_TXTRCHECKER, 0), a, &v->scale, &v->scale_count)) != 0) return rc;
    if ((rc = s_u32s_fixed(slot(o, K_TXTRCHECKER, 1), v->att, 2u)) != 0) return rc;
    tag->id = OB3D_TAG_TXTR_CHECKER;
    return 0;
}

static int s_txtr_gradient(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_txtr_gradient *v;
    int rc;
    v = (struct ob3d_txtr_gradient *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.txtr_gradient = v;
    if ((rc = s_u32s(slot(o, K_TXTRGRADIENT, 0), a, &v->att, &v->att_count)) != 0) return rc;
    tag->id = OB3D_TAG_TXTR_GRADIENT;
    return 0;
}

static int s_txtr_brick(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_txtr_brick *v;
    int rc;
    v = (struct ob3d_txtr_brick *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.txtr_brick = v;
    if ((rc = s_float(slot(o, K_TXTRBRICK, 0), a, &v->mortscale)) != 0) return rc;
    if ((rc = s_floats(slot(o, K_TXTRBRICK, 1), a, &v->scale, &v->scale_count)) != 0) return rc;
    if ((rc = s_u32s_fixed(slot(o, K_TXTRBRICK, 2), v->attindex, 2u)) != 0) return rc;
    tag->id = OB3D_TAG_TXTR_BRICK;
    return 0;
}

static int s_txtr_wood(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_txtr_wood *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_txtr_wood *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.txtr_wood = v;
    if ((rc = s_float(slot(o, K_TXTRWOOD, 0), a, &v->ringscale)) != 0) return rc;
    if ((rc = s_int(slot(o, K_TXTRWOOD, 1), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->lightcolour = (uint32_t)iv, 0)) != 0) return rc;
    if ((rc = s_int(slot(o, K_TXTRWOOD, 2), INT64_C(0), INT64_C(4294967295), &iv) ? 1 : (v->darkcolour = (uint32_t)iv, 0)) != 0) return rc;
    tag->id = OB3D_TAG_TXTR_WOOD;
    return 0;
}

static int s_txtr_wave(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_txtr_wave *v;
    int rc;
    int64_t iv;
    v = (struct ob3d_txtr_wave *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.txtr_wave = v;
    if ((rc = s_int(slot(o, K_TXTRWAVE, 0), INT64_C(-32768), INT64_C(32767), &iv) ? 1 : (v->displacement = (int16_t)iv, 0)) != 0) return rc;
    if ((rc = s_float(slot(o, K_TXTRWAVE, 1), a, &v->phase)) != 0) return rc;
    if ((rc = s_float(slot(o, K_TXTRWAVE, 2), a, &v->amplitude)) != 0) return rc;
    if ((rc = s_float(slot(o, K_TXTRWAVE, 3), a, &v->wavelength)) != 0) return rc;
    if ((rc = s_float(slot(o, K_TXTRWAVE, 4), a, &v->damping)) != 0) return rc;
    tag->id = OB3D_TAG_TXTR_WAVE;
    return 0;
}

static int s_txtr_bump_map(PyObject *o, ob3d_arena *a, ob3d_tag *tag) {
    struct ob3d_txtr_bump_map *v;
    int rc;
    v = (struct ob3d_txtr_bump_map *)ob3d_arena_alloc(a, sizeof *v);
    if (v == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(v, 0, sizeof *v);
    tag->u.txtr_bump_map = v;
    if ((rc = s_float(slot(o, K_TXTRBUMPMAP, 0), a, &v->minheight)) != 0) return rc;
    if ((rc = s_float(slot(o, K_TXTRBUMPMAP, 1), a, &v->maxheight)) != 0) return rc;
    tag->id = OB3D_TAG_TXTR_BUMP_MAP;
    return 0;
}

static int s_tags(PyObject *v, ob3d_arena *a, ob3d_tags *out) {
    Py_ssize_t n, i;
    int rc;
    if (v == NULL || !PyList_CheckExact(v)) return 1;
    n = PyList_GET_SIZE(v);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    out->items = (ob3d_tag *)ob3d_arena_array(a, n ? (size_t)n : 1u, sizeof(ob3d_tag));
    if (out->items == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    out->count = (uint32_t)n;
    for (i = 0; i < n; i++) {
        PyObject *o = PyList_GET_ITEM(v, i);
        PyTypeObject *t = Py_TYPE(o);
        ob3d_tag *tag = &out->items[i];
        if (t == K[K_OB3DNAME].type) rc = s_ob3d_name(o, a, tag);
        else if (t == K[K_OB3DPARENT].type) rc = s_ob3d_parent(o, a, tag);
        else if (t == K[K_OB3DCLONE].type) rc = s_ob3d_clone(o, a, tag);
        else if (t == K[K_OB3DRELSURF].type) rc = s_ob3d_rel_surf(o, a, tag);
        else if (t == K[K_OB3DTIMESTAMP].type) rc = s_ob3d_time_stamp(o, a, tag);
        else if (t == K[K_OB3DCYCLE].type) rc = s_ob3d_cycle(o, a, tag);
        else if (t == K[K_OB3DINTERPOLATION].type) rc = s_ob3d_interpolation(o, a, tag);
        else if (t == K[K_OB3DTEXTURE].type) rc = s_ob3d_texture(o, a, tag);
        else if (t == K[K_OB3DSCRIPT].type) rc = s_ob3d_script(o, a, tag);
        else if (t == K[K_VERTPOSITION].type) rc = s_vert_position(o, a, tag);
        else if (t == K[K_VERTVELOCITY].type) rc = s_vert_velocity(o, a, tag);
        else if (t == K[K_SPLNBASIS].type) rc = s_spln_basis(o, a, tag);
        else if (t == K[K_SPLNNURBORDER].type) rc = s_spln_nurb_order(o, a, tag);
        else if (t == K[K_SPLNTRIMSURF].type) rc = s_spln_trim_surf(o, a, tag);
        else if (t == K[K_SPLNNURBKNOTS].type) rc = s_spln_nurb_knots(o, a, tag);
        else if (t == K[K_SPLNNURBWEIGHTS].type) rc = s_spln_nurb_weights(o, a, tag);
        else if (t == K[K_PRIMPOINTS].type) rc = s_prim_points(o, a, tag);
        else if (t == K[K_PRIMPOLYSMOOTHING].type) rc = s_prim_poly_smoothing(o, a, tag);
        else if (t == K[K_PRIMSURFBASIS].type) rc = s_prim_surf_basis(o, a, tag);
        else if (t == K[K_PRIMNURBORDER].type) rc = s_prim_nurb_order(o, a, tag);
        else if (t == K[K_PRIMCONTOURS].type) rc = s_prim_contours(o, a, tag);
        else if (t == K[K_PRIMNURBKNOTS].type) rc = s_prim_nurb_knots(o, a, tag);
        else if (t == K[K_PRIMNURBWEIGHTS].type) rc = s_prim_nurb_weights(o, a, tag);
        else if (t == K[K_PRIMTEXTURESPACE].type) rc = s_prim_texture_space(o, a, tag);
        else if (t == K[K_PRIMRECTANGULARSOLID].type) rc = s_prim_rectangular_solid(o, a, tag);
        else if (t == K[K_PRIMELLIPSOID].type) rc = s_prim_ellipsoid(o, a, tag);
        else if (t == K[K_PRIMPRISM].type) rc = s_prim_prism(o, a, tag);
        else if (t == K[K_PRIMSURFACEREVOLUTION].type) rc = s_prim_surface_revolution(o, a, tag);
        else if (t == K[K_PRIMSEMIINFINITESPACE].type) rc = s_prim_semi_infinite_space(o, a, tag);
        else if (t == K[K_PRIMRISPHERE].type) rc = s_prim_ri_sphere(o, a, tag);
        else if (t == K[K_PRIMRICONE].type) rc = s_prim_ri_cone(o, a, tag);
        else if (t == K[K_PRIMRIDISK].type) rc = s_prim_ri_disk(o, a, tag);
        else if (t == K[K_PRIMRICYLINDER].type) rc = s_prim_ri_cylinder(o, a, tag);
        else if (t == K[K_PRIMHYPERBOLOID].type) rc = s_prim_hyperboloid(o, a, tag);
        else if (t == K[K_PRIMRIPARABOLOID].type) rc = s_prim_ri_paraboloid(o, a, tag);
        else if (t == K[K_PRIMRITORUS].type) rc = s_prim_ri_torus(o, a, tag);
        else if (t == K[K_HIERTYPE].type) rc = s_hier_type(o, a, tag);
        else if (t == K[K_HIERCUSTOMTYPENAME].type) rc = s_hier_custom_type_name(o, a, tag);
        else if (t == K[K_HIERHIERSTATUS].type) rc = s_hier_hier_status(o, a, tag);
        else if (t == K[K_HIERBOUNDINGBOX].type) rc = s_hier_bounding_box(o, a, tag);
        else if (t == K[K_HIERLAMPTYPE].type) rc = s_hier_lamp_type(o, a, tag);
        else if (t == K[K_HIERSIZE].type) rc = s_hier_size(o, a, tag);
        else if (t == K[K_HIERSHEAR].type) rc = s_hier_shear(o, a, tag);
        else if (t == K[K_HIERLOCALORIGIN].type) rc = s_hier_local_origin(o, a, tag);
        else if (t == K[K_HIERVELOCITY].type) rc = s_hier_velocity(o, a, tag);
        else if (t == K[K_HIERAXES].type) rc = s_hier_axes(o, a, tag);
        else if (t == K[K_HIERYPRANGLES].type) rc = s_hier_ypr_angles(o, a, tag);
        else if (t == K[K_HIERXYZANGLES].type) rc = s_hier_xyz_angles(o, a, tag);
        else if (t == K[K_HIERTRANSLATE].type) rc = s_hier_translate(o, a, tag);
        else if (t == K[K_HIERRELYPRANGLES].type) rc = s_hier_rel_ypr_angles(o, a, tag);
        else if (t == K[K_HIERRELXYZANGLES].type) rc = s_hier_rel_xyz_angles(o, a, tag);
        else if (t == K[K_OBSVOBSERVERHIERARCHY].type) rc = s_obsv_observer_hierarchy(o, a, tag);
        else if (t == K[K_OBSVTARGETHIERARCHY].type) rc = s_obsv_target_hierarchy(o, a, tag);
        else if (t == K[K_OBSVOBSERVER].type) rc = s_obsv_observer(o, a, tag);
        else if (t == K[K_OBSVTARGET].type) rc = s_obsv_target(o, a, tag);
        else if (t == K[K_OBSVDISTANCE].type) rc = s_obsv_distance(o, a, tag);
        else if (t == K[K_OBSVORIENTATION].type) rc = s_obsv_orientation(o, a, tag);
        else if (t == K[K_OBSVTILT].type) rc = s_obsv_tilt(o, a, tag);
        else if (t == K[K_OBSVFIELDOFVIEW].type) rc = s_obsv_field_of_view(o, a, tag);
        else if (t == K[K_OBSVRECORDINGMEDIUM].type) rc = s_obsv_recording_medium(o, a, tag);
        else if (t == K[K_OBSVFOCALLENGTH].type) rc = s_obsv_focal_length(o, a, tag);
        else if (t == K[K_OBSVAPERTURE].type) rc = s_obsv_aperture(o, a, tag);
        else if (t == K[K_OBSVSTOPNUMBER].type) rc = s_obsv_stop_number(o, a, tag);
        else if (t == K[K_OBSVSHUTTERSPEED].type) rc = s_obsv_shutter_speed(o, a, tag);
        else if (t == K[K_OBSVSEPARATION].type) rc = s_obsv_separation(o, a, tag);
        else if (t == K[K_DISPWINDOWPARMS].type) rc = s_disp_window_parms(o, a, tag);
        else if (t == K[K_DISPVIEWSTATUS].type) rc = s_disp_view_status(o, a, tag);
        else if (t == K[K_DISPFRAMERATE].type) rc = s_disp_frame_rate(o, a, tag);
        else if (t == K[K_BACKGROUNDTEXTURE].type) rc = s_back_ground_texture(o, a, tag);
        else if (t == K[K_BACKSKYTEXTURE].type) rc = s_back_sky_texture(o, a, tag);
        else if (t == K[K_BACKENVIROTEXTURE].type) rc = s_back_enviro_texture(o, a, tag);
        else if (t == K[K_ATTRCOLOURSIZE].type) rc = s_attr_colour_size(o, a, tag);
        else if (t == K[K_ATTRDIFFUSE].type) rc = s_attr_diffuse(o, a, tag);
        else if (t == K[K_ATTRREFLECT].type) rc = s_attr_reflect(o, a, tag);
        else if (t == K[K_ATTRTRANSMIT].type) rc = s_attr_transmit(o, a, tag);
        else if (t == K[K_ATTRAMBIENT].type) rc = s_attr_ambient(o, a, tag);
        else if (t == K[K_ATTRILLUMIN].type) rc = s_attr_illumin(o, a, tag);
        else if (t == K[K_ATTROPACITY].type) rc = s_attr_opacity(o, a, tag);
        else if (t == K[K_ATTRINDEXREFRACT].type) rc = s_attr_index_refract(o, a, tag);
        else if (t == K[K_ATTRSPECHIGHLIGHT].type) rc = s_attr_spec_high_light(o, a, tag);
        else if (t == K[K_ATTRPHONGHIGHLIGHT].type) rc = s_attr_phong_high_light(o, a, tag);
        else if (t == K[K_ATTRHIGHLIGHTCOLOUR].type) rc = s_attr_highlight_colour(o, a, tag);
        else if (t == K[K_ATTRLIGHTINTENSITY].type) rc = s_attr_light_intensity(o, a, tag);
        else if (t == K[K_ATTRLIGHTDIRECTION].type) rc = s_attr_light_direction(o, a, tag);
        else if (t == K[K_ATTRCONELIGHT].type) rc = s_attr_cone_light(o, a, tag);
        else if (t == K[K_ATTRAREALIGHT].type) rc = s_attr_area_light(o, a, tag);
        else if (t == K[K_ATTRFOG].type) rc = s_attr_fog(o, a, tag);
        else if (t == K[K_ATTRDEPTHCUE].type) rc = s_attr_depth_cue(o, a, tag);
        else if (t == K[K_ATTRENVIRONILLUMIN].type) rc = s_attr_environ_illumin(o, a, tag);
        else if (t == K[K_ATTRENVINDEXREFRACT].type) rc = s_attr_env_index_refract(o, a, tag);
        else if (t == K[K_TXTRDEFAULT].type) rc = s_txtr_default(o, a, tag);
        else if (t == K[K_TXTRRENDERTYPE].type) rc = s_txtr_render_type(o, a, tag);
        else if (t == K[K_TXTRSPACE].type) rc = s_txtr_space(o, a, tag);
        else if (t == K[K_TXTRBOUNDINGBOX].type) rc = s_txtr_bounding_box(o, a, tag);
        else if (t == K[K_TXTRCENTER].type) rc = s_txtr_center(o, a, tag);
        else if (t == K[K_TXTRBITMAP].type) rc = s_txtr_bit_map(o, a, tag);
        else if (t == K[K_TXTRCHECKER].type) rc = s_txtr_checker(o, a, tag);
        else if (t == K[K_TXTRGRADIENT].type) rc = s_txtr_gradient(o, a, tag);
        else if (t == K[K_TXTRBRICK].type) rc = s_txtr_brick(o, a, tag);
        else if (t == K[K_TXTRWOOD].type) rc = s_txtr_wood(o, a, tag);
        else if (t == K[K_TXTRWAVE].type) rc = s_txtr_wave(o, a, tag);
        else if (t == K[K_TXTRBUMPMAP].type) rc = s_txtr_bump_map(o, a, tag);
        else rc = 1;
        if (rc != 0) return rc;
    }
    return 0;
}

static int sc_pref(PyObject *o, ob3d_arena *a, ob3d_pref_chunk *c) {
    int rc;
    if ((rc = s_text(slot(o, K_PREFCHUNK, 0), a, &c->prefs)) != 0) return rc;
    return 0;
}

static int sr_macr(PyObject *o, ob3d_arena *a, ob3d_macr_record *rec) {
    int rc;
    if (Py_TYPE(o) != K[K_MACRRECORD].type) return 1;
    if ((rc = s_text(slot(o, K_MACRRECORD, 0), a, &rec->name)) != 0) return rc;
    if ((rc = s_text(slot(o, K_MACRRECORD, 1), a, &rec->macro)) != 0) return rc;
    return 0;
}

static int sc_macr(PyObject *o, ob3d_arena *a, ob3d_macr_chunk *c) {
    PyObject *records = slot(o, K_MACRCHUNK, 0);
    Py_ssize_t i, n;
    int rc;
    if (records == NULL || !PyList_CheckExact(records)) return 1;
    n = PyList_GET_SIZE(records);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    c->records = (ob3d_macr_record *)ob3d_arena_array(a, n ? (size_t)n : 1u, sizeof *c->records);
    if (c->records == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(c->records, 0, (n ? (size_t)n : 1u) * sizeof *c->records);
    c->count = (uint32_t)n;
    for (i = 0; i < n; i++) {
        if ((rc = sr_macr(PyList_GET_ITEM(records, i), a, &c->records[i])) != 0) return rc;
    }
    return 0;
}

static int sr_sbas(PyObject *o, ob3d_arena *a, ob3d_sbas_record *rec) {
    int rc;
    int64_t iv;
    if (Py_TYPE(o) != K[K_SBASRECORD].type) return 1;
    if ((rc = s_int(slot(o, K_SBASRECORD, 0), INT64_C(0), INT64_C(65535), &iv) ? 1 : (rec->basisnum = (ob3d_sbas_basis_number_enum)iv, 0)) != 0) return rc;
    if ((rc = s_int(slot(o, K_SBASRECORD, 1), INT64_C(0), INT64_C(65535), &iv) ? 1 : (rec->step = (uint16_t)iv, 0)) != 0) return rc;
    if ((rc = s_floats_fixed(slot(o, K_SBASRECORD, 2), a, rec->basis, 16u)) != 0) return rc;
    return 0;
}

static int sc_sbas(PyObject *o, ob3d_arena *a, ob3d_sbas_chunk *c) {
    PyObject *records = slot(o, K_SBASCHUNK, 0);
    Py_ssize_t i, n;
    int rc;
    if (records == NULL || !PyList_CheckExact(records)) return 1;
    n = PyList_GET_SIZE(records);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    c->records = (ob3d_sbas_record *)ob3d_arena_array(a, n ? (size_t)n : 1u, sizeof *c->records);
    if (c->records == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(c->records, 0, (n ? (size_t)n : 1u) * sizeof *c->records);
    c->count = (uint32_t)n;
    for (i = 0; i < n; i++) {
        if ((rc = sr_sbas(PyList_GET_ITEM(records, i), a, &c->records[i])) != 0) return rc;
    }
    return 0;
}

static int sr_trgb(PyObject *o, ob3d_arena *a, ob3d_trgb_record *rec) {
    int rc;
    if (Py_TYPE(o) != K[K_TRGBRECORD].type) return 1;
    if ((rc = s_floats(slot(o, K_TRGBRECORD, 0), a, &rec->to_rgb, &rec->to_rgb_count)) != 0) return rc;
    return 0;
}

static int sc_trgb(PyObject *o, ob3d_arena *a, ob3d_trgb_chunk *c) {
    PyObject *records = slot(o, K_TRGBCHUNK, 0);
    Py_ssize_t i, n;
    int rc;
    if (records == NULL || !PyList_CheckExact(records)) return 1;
    n = PyList_GET_SIZE(records);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    c->records = (ob3d_trgb_record *)ob3d_arena_array(a, n ? (size_t)n : 1u, sizeof *c->records);
    if (c->records == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(c->records, 0, (n ? (size_t)n : 1u) * sizeof *c->records);
    c->count = (uint32_t)n;
    for (i = 0; i < n; i++) {
        if ((rc = sr_trgb(PyList_GET_ITEM(records, i), a, &c->records[i])) != 0) return rc;
    }
    return 0;
}

static int sr_vert(PyObject *o, ob3d_arena *a, ob3d_vert_record *rec) {
    int rc;
    if (Py_TYPE(o) != K[K_VERTRECORD].type) return 1;
    if ((rc = s_tags(slot(o, K_VERTRECORD, 0), a, &rec->tags)) != 0) return rc;
    return 0;
}

static int sc_vert(PyObject *o, ob3d_arena *a, ob3d_vert_chunk *c) {
    PyObject *records = slot(o, K_VERTCHUNK, 0);
    Py_ssize_t i, n;
    int rc;
    if (records == NULL || !PyList_CheckExact(records)) return 1;
    n = PyList_GET_SIZE(records);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    c->records = (ob3d_vert_record *)ob3d_arena_array(a, n ? (size_t)n : 1u, sizeof *c->records);
    if (c->records == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(c->records, 0, (n ? (size_t)n : 1u) * sizeof *c->records);
    c->count = (uint32_t)n;
    for (i = 0; i < n; i++) {
        if ((rc = sr_vert(PyList_GET_ITEM(records, i), a, &c->records[i])) != 0) return rc;
    }
    return 0;
}

static int sr_edge(PyObject *o, ob3d_arena *a, ob3d_edge_record *rec) {
    int rc;
    if (Py_TYPE(o) != K[K_EDGERECORD].type) return 1;
    if ((rc = s_u32s_fixed(slot(o, K_EDGERECORD, 0), rec->points, 2u)) != 0) return rc;
    if ((rc = s_tags(slot(o, K_EDGERECORD, 1), a, &rec->tags)) != 0) return rc;
    return 0;
}

static int sc_edge(PyObject *o, ob3d_arena *a, ob3d_edge_chunk *c) {
    PyObject *records = slot(o, K_EDGECHUNK, 0);
    Py_ssize_t i, n;
    int rc;
    if (records == NULL || !PyList_CheckExact(records)) return 1;
    n = PyList_GET_SIZE(records);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    c->records = (ob3d_edge_record *)ob3d_arena_array(a, n ? (size_t)n : 1u, sizeof *c->records);
    if (c->records == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(c->records, 0, (n ? (size_t)n : 1u) * sizeof *c->records);
    c->count = (uint32_t)n;
    for (i = 0; i < n; i++) {
        if ((rc = sr_edge(PyList_GET_ITEM(records, i), a, &c->records[i])) != 0) return rc;
    }
    return 0;
}

static int sr_spln(PyObject *o, ob3d_arena *a, ob3d_spln_record *rec) {
    int rc;
    if (Py_TYPE(o) != K[K_SPLNRECORD].type) return 1;
    if ((rc = s_u32s(slot(o, K_SPLNRECORD, 0), a, &rec->points, &rec->points_count)) != 0) return rc;
    if ((rc = s_tags(slot(o, K_SPLNRECORD, 1), a, &rec->tags)) != 0) return rc;
    return 0;
}

static int sc_spln(PyObject *o, ob3d_arena *a, ob3d_spln_chunk *c) {
    PyObject *records = slot(o, K_SPLNCHUNK, 0);
    Py_ssize_t i, n;
    int rc;
    if (records == NULL || !PyList_CheckExact(records)) return 1;
    n = PyList_GET_SIZE(records);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    c->records = (ob3d_spln_record *)ob3d_arena_array(a, n ? (size_t)n : 1u, sizeof *c->records);
    if (c->records == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(c->records, 0, (n ? (size_t)n : 1u) * sizeof *c->records);
    c->count = (uint32_t)n;
    for (i = 0; i < n; i++) {
        if ((rc = sr_spln(PyList_GET_ITEM(records, i), a, &c->records[i])) != 0) return rc;
    }
    return 0;
}

static int sr_prim(PyObject *o, ob3d_arena *a, ob3d_prim_record *rec) {
    int rc;
    if (Py_TYPE(o) != K[K_PRIMRECORD].type) return 1;
    if ((rc = s_tags(slot(o, K_PRIMRECORD, 0), a, &rec->tags)) != 0) return rc;
    return 0;
}

static int sc_prim(PyObject *o, ob3d_arena *a, ob3d_prim_chunk *c) {
    PyObject *records = slot(o, K_PRIMCHUNK, 0);
    Py_ssize_t i, n;
    int rc;
    if (records == NULL || !PyList_CheckExact(records)) return 1;
    n = PyList_GET_SIZE(records);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    c->records = (ob3d_prim_record *)ob3d_arena_array(a, n ? (size_t)n : 1u, sizeof *c->records);
    if (c->records == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(c->records, 0, (n ? (size_t)n : 1u) * sizeof *c->records);
    c->count = (uint32_t)n;
    for (i = 0; i < n; i++) {
        if ((rc = sr_prim(PyList_GET_ITEM(records, i), a, &c->records[i])) != 0) return rc;
    }
    return 0;
}

static int sr_hier(PyObject *o, ob3d_arena *a, ob3d_hier_record *rec) {
    int rc;
    if (Py_TYPE(o) != K[K_HIERRECORD].type) return 1;
    if ((rc = s_tags(slot(o, K_HIERRECORD, 0), a, &rec->tags)) != 0) return rc;
    return 0;
}

static int sc_hier(PyObject *o, ob3d_arena *a, ob3d_hier_chunk *c) {
    PyObject *records = slot(o, K_HIERCHUNK, 0);
    Py_ssize_t i, n;
    int rc;
    if (records == NULL || !PyList_CheckExact(records)) return 1;
    n = PyList_GET_SIZE(records);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    c->records = (ob3d_hier_record *)ob3d_arena_array(a, n ? (size_t)n : 1u, sizeof *c->records);
    if (c->records == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(c->records, 0, (n ? (size_t)n : 1u) * sizeof *c->records);
    c->count = (uint32_t)n;
    for (i = 0; i < n; i++) {
        if ((rc = sr_hier(PyList_GET_ITEM(records, i), a, &c->records[i])) != 0) return rc;
    }
    return 0;
}

static int sr_attr(PyObject *o, ob3d_arena *a, ob3d_attr_record *rec) {
    int rc;
    if (Py_TYPE(o) != K[K_ATTRRECORD].type) return 1;
    if ((rc = s_tags(slot(o, K_ATTRRECORD, 0), a, &rec->tags)) != 0) return rc;
    return 0;
}

static int sc_attr(PyObject *o, ob3d_arena *a, ob3d_attr_chunk *c) {
    PyObject *records = slot(o, K_ATTRCHUNK, 0);
    Py_ssize_t i, n;
    int rc;
    if (records == NULL || !PyList_CheckExact(records)) return 1;
    n = PyList_GET_SIZE(records);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    c->records = (ob3d_attr_record *)ob3d_arena_array(a, n ? (size_t)n : 1u, sizeof *c->records);
    if (c->records == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(c->records, 0, (n ? (size_t)n : 1u) * sizeof *c->records);
    c->count = (uint32_t)n;
    for (i = 0; i < n; i++) {
        if ((rc = sr_attr(PyList_GET_ITEM(records, i), a, &c->records[i])) != 0) return rc;
    }
    return 0;
}

static int sr_txtr(PyObject *o, ob3d_arena *a, ob3d_txtr_record *rec) {
    int rc;
    if (Py_TYPE(o) != K[K_TXTRRECORD].type) return 1;
    if ((rc = s_text(slot(o, K_TXTRRECORD, 0), a, &rec->name)) != 0) return rc;
    if ((rc = s_tags(slot(o, K_TXTRRECORD, 1), a, &rec->tags)) != 0) return rc;
    return 0;
}

static int sc_txtr(PyObject *o, ob3d_arena *a, ob3d_txtr_chunk *c) {
    PyObject *records = slot(o, K_TXTRCHUNK, 0);
    Py_ssize_t i, n;
    int rc;
    if (records == NULL || !PyList_CheckExact(records)) return 1;
    n = PyList_GET_SIZE(records);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    c->records = (ob3d_txtr_record *)ob3d_arena_array(a, n ? (size_t)n : 1u, sizeof *c->records);
    if (c->records == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(c->records, 0, (n ? (size_t)n : 1u) * sizeof *c->records);
    c->count = (uint32_t)n;
    for (i = 0; i < n; i++) {
        if ((rc = sr_txtr(PyList_GET_ITEM(records, i), a, &c->records[i])) != 0) return rc;
    }
    return 0;
}

static int sc_back(PyObject *o, ob3d_arena *a, ob3d_back_chunk *c) {
    int rc;
    if ((rc = s_tags(slot(o, K_BACKCHUNK, 0), a, &c->tags)) != 0) return rc;
    return 0;
}

static int sr_obsv(PyObject *o, ob3d_arena *a, ob3d_obsv_record *rec) {
    int rc;
    if (Py_TYPE(o) != K[K_OBSVRECORD].type) return 1;
    if ((rc = s_tags(slot(o, K_OBSVRECORD, 0), a, &rec->tags)) != 0) return rc;
    return 0;
}

static int sc_obsv(PyObject *o, ob3d_arena *a, ob3d_obsv_chunk *c) {
    PyObject *records = slot(o, K_OBSVCHUNK, 0);
    Py_ssize_t i, n;
    int rc;
    if (records == NULL || !PyList_CheckExact(records)) return 1;
    n = PyList_GET_SIZE(records);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    c->records = (ob3d_obsv_record *)ob3d_arena_array(a, n ? (size_t)n : 1u, sizeof *c->records);
    if (c->records == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(c->records, 0, (n ? (size_t)n : 1u) * sizeof *c->records);
    c->count = (uint32_t)n;
    for (i = 0; i < n; i++) {
        if ((rc = sr_obsv(PyList_GET_ITEM(records, i), a, &c->records[i])) != 0) return rc;
    }
    return 0;
}

static int sr_disp(PyObject *o, ob3d_arena *a, ob3d_disp_record *rec) {
    int rc;
    if (Py_TYPE(o) != K[K_DISPRECORD].type) return 1;
    if ((rc = s_tags(slot(o, K_DISPRECORD, 0), a, &rec->tags)) != 0) return rc;
    return 0;
}

static int sc_disp(PyObject *o, ob3d_arena *a, ob3d_disp_chunk *c) {
    PyObject *records = slot(o, K_DISPCHUNK, 0);
    Py_ssize_t i, n;
    int rc;
    if (records == NULL || !PyList_CheckExact(records)) return 1;
    n = PyList_GET_SIZE(records);
    if ((uint64_t)n > 0xFFFFFFFFu) return 1;
    c->records = (ob3d_disp_record *)ob3d_arena_array(a, n ? (size_t)n : 1u, sizeof *c->records);
    if (c->records == NULL) {
        PyErr_NoMemory();
        return -1;
    }
    memset(c->records, 0, (n ? (size_t)n : 1u) * sizeof *c->records);
    c->count = (uint32_t)n;
    for (i = 0; i < n; i++) {
        if ((rc = sr_disp(PyList_GET_ITEM(records, i), a, &c->records[i])) != 0) return rc;
    }
    return 0;
}

static int s_chunk(PyObject *o, ob3d_arena *a, ob3d_chunk *ch) {
    PyTypeObject *t = Py_TYPE(o);
    int rc;
    if (t == K[K_RAWCHUNK].type) {
        const uint8_t *id;
        uint32_t len;
        char *bytes;
        Py_ssize_t size;
        PyObject *data = slot(o, K_RAWCHUNK, 1);
        if ((rc = s_latin1(slot(o, K_RAWCHUNK, 0), a, &id, &len)) != 0) return rc;
        if (len != 4 || data == NULL || !PyBytes_CheckExact(data)) return 1;
        if (PyBytes_AsStringAndSize(data, &bytes, &size) != 0) return -1;
        if ((uint64_t)size > 0xFFFFFFFFu) return 1;
        ch->kind = OB3D_CHUNK_RAW;
        memcpy(ch->id, id, 4);
        ch->u.raw.len = (uint32_t)size;
        return s_bytes((const uint8_t *)bytes, (size_t)size, a, &ch->u.raw.data);
    }
    if (t == K[K_PREFCHUNK].type) {
        ob3d_pref_chunk *c = (ob3d_pref_chunk *)ob3d_arena_alloc(a, sizeof *c);
        if (c == NULL) {
            PyErr_NoMemory();
            return -1;
        }
        memset(c, 0, sizeof *c);
        ch->kind = OB3D_CHUNK_PREF;
        memcpy(ch->id, "PREF", 4);
        ch->u.pref = c;
        return sc_pref(o, a, c);
    }
    if (t == K[K_MACRCHUNK].type) {
        ob3d_macr_chunk *c = (ob3d_macr_chunk *)ob3d_arena_alloc(a, sizeof *c);
        if (c == NULL) {
            PyErr_NoMemory();
            return -1;
        }
        memset(c, 0, sizeof *c);
        ch->kind = OB3D_CHUNK_MACR;
        memcpy(ch->id, "MACR", 4);
        ch->u.macr = c;
        return sc_macr(o, a, c);
    }
    if (t == K[K_SBASCHUNK].type) {
        ob3d_sbas_chunk *c = (ob3d_sbas_chunk *)ob3d_arena_alloc(a, sizeof *c);
        if (c == NULL) {
            PyErr_NoMemory();
            return -1;
        }
        memset(c, 0, sizeof *c);
        ch->kind = OB3D_CHUNK_SBAS;
        memcpy(ch->id, "SBAS", 4);
        ch->u.sbas = c;
        return sc_sbas(o, a, c);
    }
    if (t == K[K_TRGBCHUNK].type) {
        ob3d_trgb_chunk *c = (ob3d_trgb_chunk *)ob3d_arena_alloc(a, sizeof *c);
        if (c == NULL) {
            PyErr_NoMemory();
            return -1;
        }
        memset(c, 0, sizeof *c);
        ch->kind = OB3D_CHUNK_TRGB;
        memcpy(ch->id, "TRGB", 4);
        ch->u.trgb = c;
        return sc_trgb(o, a, c);
    }
    if (t == K[K_VERTCHUNK].type) {
        ob3d_vert_chunk *c = (ob3d_vert_chunk *)ob3d_arena_alloc(a, sizeof *c);
        if (c == NULL) {
            PyErr_NoMemory();
            return -1;
        }
        memset(c, 0, sizeof *c);
        ch->kind = OB3D_CHUNK_VERT;
        memcpy(ch->id, "VERT", 4);
        ch->u.vert = c;
        return sc_vert(o, a, c);
    }
    if (t == K[K_EDGECHUNK].type) {
        ob3d_edge_chunk *c = (ob3d_edge_chunk *)ob3d_arena_alloc(a, sizeof *c);
        if (c == NULL) {
            PyErr_NoMemory();
            return -1;
        }
        memset(c, 0, sizeof *c);
        ch->kind = OB3D_CHUNK_EDGE;
        memcpy(ch->id, "EDGE", 4);
        ch->u.edge = c;
        return sc_edge(o, a, c);
    }
    if (t == K[K_SPLNCHUNK].type) {
        ob3d_spln_chunk *c = (ob3d_spln_chunk *)ob3d_arena_alloc(a, sizeof *c);
        if (c == NULL) {
            PyErr_NoMemory();
            return -1;
        }
        memset(c, 0, sizeof *c);
        ch->kind = OB3D_CHUNK_SPLN;
        memcpy(ch->id, "SPLN", 4);
        ch->u.spln = c;
        return sc_spln(o, a, c);
    }
    if (t == K[K_PRIMCHUNK].type) {
        ob3d_prim_chunk *c = (ob3d_prim_chunk *)ob3d_arena_alloc(a, sizeof *c);
        if (c == NULL) {
            PyErr_NoMemory();
            return -1;
        }
        memset(c, 0, sizeof *c);
        ch->kind = OB3D_CHUNK_PRIM;
        memcpy(ch->id, "PRIM", 4);
        ch->u.prim = c;
        return sc_prim(o, a, c);
    }
    if (t == K[K_HIERCHUNK].type) {
        ob3d_hier_chunk *c = (ob3d_hier_chunk *)ob3d_arena_alloc(a, sizeof *c);
        if (c == NULL) {
            PyErr_NoMemory();
            return -1;
        }
        memset(c, 0, sizeof *c);
        ch->kind = OB3D_CHUNK_HIER;
        memcpy(ch->id, "HIER", 4);
        ch->u.hier = c;
        return sc_hier(o, a, c);
    }
    if (t == K[K_ATTRCHUNK].type) {
        ob3d_attr_chunk *c = (ob3d_attr_chunk *)ob3d_arena_alloc(a, sizeof *c);
        if (c == NULL) {
            PyErr_NoMemory();
            return -1;
        }
        memset(c, 0, sizeof *c);
        ch->kind = OB3D_CHUNK_ATTR;
        memcpy(ch->id, "ATTR", 4);
        ch->u.attr = c;
        return sc_attr(o, a, c);
    }
    if (t == K[K_TXTRCHUNK].type) {
        ob3d_txtr_chunk *c = (ob3d_txtr_chunk *)ob3d_arena_alloc(a, sizeof *c);
        if (c == NULL) {
            PyErr_NoMemory();
            return -1;
        }
        memset(c, 0, sizeof *c);
        ch->kind = OB3D_CHUNK_TXTR;
        memcpy(ch->id, "TXTR", 4);
        ch->u.txtr = c;
        return sc_txtr(o, a, c);
    }
    if (t == K[K_BACKCHUNK].type) {
        ob3d_back_chunk *c = (ob3d_back_chunk *)ob3d_arena_alloc(a, sizeof *c);
        if (c == NULL) {
            PyErr_NoMemory();
            return -1;
        }
        memset(c, 0, sizeof *c);
        ch->kind = OB3D_CHUNK_BACK;
        memcpy(ch->id, "BACK", 4);
        ch->u.back = c;
        return sc_back(o, a, c);
    }
    if (t == K[K_OBSVCHUNK].type) {
        ob3d_obsv_chunk *c = (ob3d_obsv_chunk *)ob3d_arena_alloc(a, sizeof *c);
        if (c == NULL) {
            PyErr_NoMemory();
            return -1;
        }
        memset(c, 0, sizeof *c);
        ch->kind = OB3D_CHUNK_OBSV;
        memcpy(ch->id, "OBSV", 4);
        ch->u.obsv = c;
        return sc_obsv(o, a, c);
    }
    if (t == K[K_DISPCHUNK].type) {
        ob3d_disp_chunk *c = (ob3d_disp_chunk *)ob3d_arena_alloc(a, sizeof *c);
        if (c == NULL) {
            PyErr_NoMemory();
            return -1;
        }
        memset(c, 0, sizeof *c);
        ch->kind = OB3D_CHUNK_DISP;
        memcpy(ch->id, "DISP", 4);
        ch->u.disp = c;
        return sc_disp(o, a, c);
    }
    return 1;
}

static PyObject *accel_encode(PyObject *self, PyObject *document) {
    ob3d_doc *doc;
    ob3d_error err;
    ob3d_buf out = {NULL, 0, 0, 0};
    PyObject *chunks, *made = NULL;
    Py_ssize_t i, n;
    int rc = 0;
    (void)self;
    if (!bound) {
        PyErr_SetString(PyExc_RuntimeError, "ob3d._accel.bind() was not called");
        return NULL;
    }
    if (Py_TYPE(document) != K[K_DOCUMENT].type) Py_RETURN_NONE;
    chunks = slot(document, K_DOCUMENT, 0);
    if (chunks == NULL || !PyList_CheckExact(chunks)) Py_RETURN_NONE;
    n = PyList_GET_SIZE(chunks);
    if ((uint64_t)n > 0xFFFFFFFFu) Py_RETURN_NONE;
    doc = ob3d_doc_new();
    if (doc == NULL) return PyErr_NoMemory();
    doc->chunks = (ob3d_chunk *)ob3d_arena_array(doc->arena, n ? (size_t)n : 1u, sizeof(ob3d_chunk));
    if (doc->chunks == NULL) rc = -1;
    for (i = 0; rc == 0 && i < n; i++) {
        memset(&doc->chunks[i], 0, sizeof doc->chunks[i]);
        rc = s_chunk(PyList_GET_ITEM(chunks, i), doc->arena, &doc->chunks[i]);
        doc->count = (uint32_t)(i + 1);
    }
    if (rc == 0) {
        Py_BEGIN_ALLOW_THREADS
        rc = ob3d_encode(doc, &out, &err) == 0 && !out.failed ? 0 : 1;
        Py_END_ALLOW_THREADS
        if (rc == 0) made = PyBytes_FromStringAndSize((const char *)out.data, (Py_ssize_t)out.len);
    } else if (rc == -1 && !PyErr_Occurred()) {
        PyErr_NoMemory();
    }
    ob3d_buf_free(&out);
    ob3d_doc_free(doc);
    if (rc == 1) Py_RETURN_NONE; /* the pure-Python encoder writes it, or raises its own error */
    return made;
}

static PyMethodDef METHODS[] = {
    {"bind", accel_bind, METH_O, "bind(fingerprint): check the package's model is this module's; find its classes and their slots."},
    {"encode", accel_encode, METH_O,
     "encode(document) -> bytes | None: the C encoder; None where the pure-Python encoder must decide."},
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
