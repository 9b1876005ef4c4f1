/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit. */
/* FORM OB3D IFF 3-D Object Format (revision 1): the generated C codec.
 *
 * ob3d_decode() reads a file into an ob3d_doc whose memory all comes from one
 * arena; ob3d_encode() writes it back byte for byte; ob3d_doc_free() frees it
 * in one call.  (On Linux the arena's blocks of 2 MiB and more are mapped
 * with transparent huge pages asked for, which makes a large decode about
 * twice as fast; -DOB3D_NO_HUGE_PAGES keeps every block to malloc.)  Counts and lengths are not stored (R13): the encoder writes
 * them from the arrays.  Float fields are ob3d_float values of the variant
 * the document's PREF chunk selects for their kind (R4, R6).
 */
#ifndef OB3D_H
#define OB3D_H

#include <stddef.h>
#include <stdint.h>

#include "ob3d_errors.h"
#include "ob3d_types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define OB3D_SCHEMA_NAME "OB3D"
#define OB3D_SCHEMA_VERSION "1.41"
/* The digest of the schema text this code was generated from (ob3d-c --version). */
#define OB3D_SCHEMA_DIGEST "fc8bdc586ed4ce41"
#define OB3D_SPEC_REVISION 1
#define OB3D_ERRATA_LEVEL 41
/* The library's version: the schema's and a release number (1.41.0). */
#define OB3D_VERSION "1.41.0"
#define OB3D_VERSION_MAJOR 1
#define OB3D_VERSION_MINOR 41
#define OB3D_VERSION_PATCH 0
/* The "format" value of OB3D-JSON texts (docs/ob3d-json.md). */
#define OB3D_JSON_FORMAT "OB3D-JSON/1"

/* ------------------------------------------------------------ tag values (R15) */
/* OB3D_Name: name of entity (not null terminated) */
#define OB3D_TAG_OB3D_NAME 0x00000000u
/* OB3D_Parent: index to parent entity */
#define OB3D_TAG_OB3D_PARENT 0x00000001u
/* OB3D_Clone: index to clone entity */
#define OB3D_TAG_OB3D_CLONE 0x00000002u
/* OB3D_RelSurf: index to the related surface (the source prints 'index to clone entity') */
#define OB3D_TAG_OB3D_REL_SURF 0x00000003u
/* OB3D_TimeStamp: timestamp for tags that follow */
#define OB3D_TAG_OB3D_TIME_STAMP 0x00000004u
/* OB3D_Cycle: start and length of cycle */
#define OB3D_TAG_OB3D_CYCLE 0x00000005u
/* OB3D_Interpolation: interpolate parameters to next key-frame */
#define OB3D_TAG_OB3D_INTERPOLATION 0x00000006u
/* OB3D_Texture: index to entity's texture */
#define OB3D_TAG_OB3D_TEXTURE 0x00000007u
/* OB3D_Script: name of script */
#define OB3D_TAG_OB3D_SCRIPT 0x00000008u
/* VERT_Position: position of vertex at the indicated key-frame */
#define OB3D_TAG_VERT_POSITION 0x00010000u
/* VERT_Velocity: velocity of vertex at the indicated key-frame */
#define OB3D_TAG_VERT_VELOCITY 0x00010001u
/* SPLN_Basis: index to basis matrix for cubic spline */
#define OB3D_TAG_SPLN_BASIS 0x00020000u
/* SPLN_NURB_Order: order of NURB */
#define OB3D_TAG_SPLN_NURB_ORDER 0x00020001u
/* SPLN_TrimSurf: index to surface that this spline trims */
#define OB3D_TAG_SPLN_TRIM_SURF 0x00020002u
/* SPLN_NURBKnots: array of knot values for NURB */
#define OB3D_TAG_SPLN_NURB_KNOTS 0x00020003u
/* SPLN_NURBWeights: array of weights for control points */
#define OB3D_TAG_SPLN_NURB_WEIGHTS 0x00020004u
/* PRIM_Points: array of control point indices (for NURB and bicubic surfaces, numpts = upts*vpts where
   there are vpts rows of upts indices) */
#define OB3D_TAG_PRIM_POINTS 0x00030000u
/* PRIM_PolySmoothing: The smoothing variable describes the type of normal smoothing to use when rendering
   polygons. */
#define OB3D_TAG_PRIM_POLY_SMOOTHING 0x00030001u
/* PRIM_SurfBasis: basis index for u and v direction */
#define OB3D_TAG_PRIM_SURF_BASIS 0x00031000u
/* PRIM_NURBOrder: order of NURB for both u and v directions */
#define OB3D_TAG_PRIM_NURB_ORDER 0x00031001u
/* PRIM_Contours: contours for both u and v direction */
#define OB3D_TAG_PRIM_CONTOURS 0x00031002u
/* PRIM_NURBKnots: NURB knots for both u and v direction */
#define OB3D_TAG_PRIM_NURB_KNOTS 0x00031003u
/* PRIM_NURBWeights: array of weights for control points (the source sizes it numupts*numvpts) */
#define OB3D_TAG_PRIM_NURB_WEIGHTS 0x00031004u
/* PRIM_TextureSpace: Mapping limits in texture space */
#define OB3D_TAG_PRIM_TEXTURE_SPACE 0x00031005u
/* PRIM_RectangularSolid: rectangular solid; orientation/size/position determined by parent hierarchy */
#define OB3D_TAG_PRIM_RECTANGULAR_SOLID 0x00032000u
/* PRIM_Ellipsoid: ellipsoid; orientation/size/position determined by parent hierarchy */
#define OB3D_TAG_PRIM_ELLIPSOID 0x00032001u
/* PRIM_Prism: extrusion of any contour by a specified length: index to hierarchy containing the contour
   and parent hierarchy determines the size */
#define OB3D_TAG_PRIM_PRISM 0x00032002u
/* PRIM_SurfaceRevolution: a contour spun around a specific axis */
#define OB3D_TAG_PRIM_SURFACE_REVOLUTION 0x00032003u
/* PRIM_SemiInfiniteSpace: a plane whose normal (right hand rule) defines the direction in which the space extends */
#define OB3D_TAG_PRIM_SEMI_INFINITE_SPACE 0x00032004u
/* PRIM_RiSphere: sphere primitive ala RenderMan (for details the source refers to pp. 62-63 of the
   RenderMan Companion by Steve Upstill, Addison Wesley) */
#define OB3D_TAG_PRIM_RI_SPHERE 0x00032005u
/* PRIM_RiCone: cone primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan
   Companion by Steve Upstill, Addison Wesley) */
#define OB3D_TAG_PRIM_RI_CONE 0x00032006u
/* PRIM_RiDisk: disk primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan
   Companion by Steve Upstill, Addison Wesley) */
#define OB3D_TAG_PRIM_RI_DISK 0x00032007u
/* PRIM_RiCylinder: cylinder primitive ala RenderMan (for details the source refers to pp. 62-63 of the
   RenderMan Companion by Steve Upstill, Addison Wesley) */
#define OB3D_TAG_PRIM_RI_CYLINDER 0x00032008u
/* PRIM_Hyperboloid: hyperboloid primitive ala RenderMan (for details the source refers to pp. 62-63 of the
   RenderMan Companion by Steve Upstill, Addison Wesley) */
#define OB3D_TAG_PRIM_HYPERBOLOID 0x00032009u
/* PRIM_RiParaboloid: paraboloid primitive ala RenderMan (the source prints 'cylinder primitive') (for details
   the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison
   Wesley) */
#define OB3D_TAG_PRIM_RI_PARABOLOID 0x0003200Au
/* PRIM_RiTorus: torus primitive ala RenderMan (the source prints 'cylinder primitive') (for details the
   source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley) */
#define OB3D_TAG_PRIM_RI_TORUS 0x0003200Bu
/* HIER_Type: type of hierarchy */
#define OB3D_TAG_HIER_TYPE 0x00040000u
/* HIER_CustomTypeName: name of custom hierarchy type (not null terminated) */
#define OB3D_TAG_HIER_CUSTOM_TYPE_NAME 0x00040001u
/* HIER_HierStatus: status of hierarchy */
#define OB3D_TAG_HIER_HIER_STATUS 0x00040002u
/* HIER_BoundingBox: bounding box of hierarchy */
#define OB3D_TAG_HIER_BOUNDING_BOX 0x00040003u
/* HIER_LampType: lamp type/behaviour */
#define OB3D_TAG_HIER_LAMP_TYPE 0x00040004u
/* HIER_Size: size of axes */
#define OB3D_TAG_HIER_SIZE 0x00040005u
/* HIER_Shear: size of shear components: 0 - X-axis Y-component, 1 - X-axis Z-component, 2 - Y-axis
   X-component, 3 - Y-axis Z-component, 4 - Z-axis X-component, 5 - Z-axis Y-component */
#define OB3D_TAG_HIER_SHEAR 0x00040006u
/* HIER_LocalOrigin: position wrt. parent's space */
#define OB3D_TAG_HIER_LOCAL_ORIGIN 0x00040007u
/* HIER_Velocity: velocity wrt. parent's space */
#define OB3D_TAG_HIER_VELOCITY 0x00040008u
/* HIER_Axes: normalized axes: row 0 - X axis, row 1 - Y axis, row 2 - Z axis */
#define OB3D_TAG_HIER_AXES 0x00040009u
/* HIER_YPRAngles: angles for yaw, pitch and roll */
#define OB3D_TAG_HIER_YPR_ANGLES 0x0004000Au
/* HIER_XYZAngles: angles for X, Y and Z-axis rotations in this order */
#define OB3D_TAG_HIER_XYZ_ANGLES 0x0004000Bu
/* HIER_Translate: translate last local origin using this vector */
#define OB3D_TAG_HIER_TRANSLATE 0x0004000Cu
/* HIER_RelYPRAngles: relative angles for yaw, pitch and roll from last key-frame */
#define OB3D_TAG_HIER_REL_YPR_ANGLES 0x0004000Du
/* HIER_RelXYZAngles: relative angles for X, Y and Z-axis rotations in this order from last key-frame */
#define OB3D_TAG_HIER_REL_XYZ_ANGLES 0x0004000Eu
/* OBSV_ObserverHierarchy: index to observer hierarchy */
#define OB3D_TAG_OBSV_OBSERVER_HIERARCHY 0x00050000u
/* OBSV_TargetHierarchy: index to target hierarchy */
#define OB3D_TAG_OBSV_TARGET_HIERARCHY 0x00050001u
/* OBSV_Observer: location of observer/camera */
#define OB3D_TAG_OBSV_OBSERVER 0x00050002u
/* OBSV_Target: location of target */
#define OB3D_TAG_OBSV_TARGET 0x00050003u
/* OBSV_Distance: distance to focal plane */
#define OB3D_TAG_OBSV_DISTANCE 0x00050004u
/* OBSV_Orientation: angles for yaw, pitch and roll of camera */
#define OB3D_TAG_OBSV_ORIENTATION 0x00050005u
/* OBSV_Tilt: tilt angle of camera */
#define OB3D_TAG_OBSV_TILT 0x00050006u
/* OBSV_FieldofView: field of view, in ANGLEUNITS (the source repeats OBSV_Separation's 'FLOAT separation;
   separation (for stereo)') */
#define OB3D_TAG_OBSV_FIELD_OF_VIEW 0x00050007u
/* OBSV_RecordingMedium: width/height of recording medium ie. 35mm film, CCD, etc. */
#define OB3D_TAG_OBSV_RECORDING_MEDIUM 0x00050008u
/* OBSV_FocalLength: focal length of lens : mm */
#define OB3D_TAG_OBSV_FOCAL_LENGTH 0x00050009u
/* OBSV_Aperture: size of aperture in mm */
#define OB3D_TAG_OBSV_APERTURE 0x0005000Au
/* OBSV_StopNumber: stop number */
#define OB3D_TAG_OBSV_STOP_NUMBER 0x0005000Bu
/* OBSV_ShutterSpeed: shutter speed */
#define OB3D_TAG_OBSV_SHUTTER_SPEED 0x0005000Cu
/* OBSV_Separation: view separation (for stereoscopic views) */
#define OB3D_TAG_OBSV_SEPARATION 0x0005000Du
/* DISP_WindowParms: parameters of windows in virtual screen coordinates */
#define OB3D_TAG_DISP_WINDOW_PARMS 0x00060000u
/* DISP_ViewStatus: status of display */
#define OB3D_TAG_DISP_VIEW_STATUS 0x00060001u
/* DISP_FrameRate: framerate in display */
#define OB3D_TAG_DISP_FRAME_RATE 0x00060002u
/* BACK_GroundTexture: index to ground texture */
#define OB3D_TAG_BACK_GROUND_TEXTURE 0x00070000u
/* BACK_SkyTexture: index to sky texture */
#define OB3D_TAG_BACK_SKY_TEXTURE 0x00070001u
/* BACK_EnviroTexture: index to environment texture */
#define OB3D_TAG_BACK_ENVIRO_TEXTURE 0x00070002u
/* ATTR_ColourSize: number of colour components for attribute */
#define OB3D_TAG_ATTR_COLOUR_SIZE 0x00080000u
/* ATTR_Diffuse: diffuse colour components */
#define OB3D_TAG_ATTR_DIFFUSE 0x00080001u
/* ATTR_Reflect: reflected colour components */
#define OB3D_TAG_ATTR_REFLECT 0x00080002u
/* ATTR_Transmit: transmitted colour components */
#define OB3D_TAG_ATTR_TRANSMIT 0x00080003u
/* ATTR_Ambient: ambient colour components */
#define OB3D_TAG_ATTR_AMBIENT 0x00080004u
/* ATTR_Illumin: illuminated colour components */
#define OB3D_TAG_ATTR_ILLUMIN 0x00080005u
/* ATTR_Opacity: opacity (the source repeats 'illuminated colour components') */
#define OB3D_TAG_ATTR_OPACITY 0x00080006u
/* ATTR_IndexRefract: indices of refraction for each colour components */
#define OB3D_TAG_ATTR_INDEX_REFRACT 0x00080007u
/* ATTR_SpecHighLight: parameters for specular highlights */
#define OB3D_TAG_ATTR_SPEC_HIGH_LIGHT 0x00081000u
/* ATTR_PhongHighLight: parameters for Phong highlights */
#define OB3D_TAG_ATTR_PHONG_HIGH_LIGHT 0x00081001u
/* ATTR_HighlightColour: highlight colour components */
#define OB3D_TAG_ATTR_HIGHLIGHT_COLOUR 0x00081002u
/* ATTR_LightIntensity: intensity of light source */
#define OB3D_TAG_ATTR_LIGHT_INTENSITY 0x00082000u
/* ATTR_LightDirection: direction of light source */
#define OB3D_TAG_ATTR_LIGHT_DIRECTION 0x00082001u
/* ATTR_ConeLight: parameters for conic light source */
#define OB3D_TAG_ATTR_CONE_LIGHT 0x00082002u
/* ATTR_AreaLight: sample grid size for area light source */
#define OB3D_TAG_ATTR_AREA_LIGHT 0x00082003u
/* ATTR_Fog: fog parameters: fog colours and distance to start fog */
#define OB3D_TAG_ATTR_FOG 0x0008301Fu
/* ATTR_DepthCue: depth cue parameters: min. and max. distance over which depth cueing will occur */
#define OB3D_TAG_ATTR_DEPTH_CUE 0x00083020u
/* ATTR_EnvironIllumin: ambient illumination color components */
#define OB3D_TAG_ATTR_ENVIRON_ILLUMIN 0x00083021u
/* ATTR_EnvIndexRefract: index of refraction of the environment */
#define OB3D_TAG_ATTR_ENV_INDEX_REFRACT 0x00083022u
/* TXTR_Default: index to default attribute: serves as a base attribute to provide defaults to values not
   modified by additional texture tags */
#define OB3D_TAG_TXTR_DEFAULT 0x00090000u
/* TXTR_RenderType: tags following this one will define textures for the specified type of rendering */
#define OB3D_TAG_TXTR_RENDER_TYPE 0x00090001u
/* TXTR_Space: the size of texture space */
#define OB3D_TAG_TXTR_SPACE 0x00090002u
/* TXTR_BoundingBox: bounding box of n-dimensional texture space */
#define OB3D_TAG_TXTR_BOUNDING_BOX 0x00090003u
/* TXTR_Center: limits of n-dimensional texture space */
#define OB3D_TAG_TXTR_CENTER 0x00090004u
/* TXTR_BitMap: bitmap texture */
#define OB3D_TAG_TXTR_BIT_MAP 0x00090005u
/* TXTR_Checker: checker texture */
#define OB3D_TAG_TXTR_CHECKER 0x00091000u
/* TXTR_Gradient: gradient texture */
#define OB3D_TAG_TXTR_GRADIENT 0x00091001u
/* TXTR_Brick: brick texture */
#define OB3D_TAG_TXTR_BRICK 0x00091002u
/* TXTR_Wood: wood texture: indices to attributes for light-coloured wood, dark-coloured wood and base
   attributes */
#define OB3D_TAG_TXTR_WOOD 0x00091003u
/* TXTR_Wave: wave normal mapping */
#define OB3D_TAG_TXTR_WAVE 0x00092000u
/* TXTR_BumpMap: bump map texture (requires TXTR_BitMap tag to precede it) */
#define OB3D_TAG_TXTR_BUMP_MAP 0x00092001u

/* ------------------------------------------------------------ enums and flags */

/* OB3D_Interpolation (flags): Possible status flags of OB3D_Interpolation: interpolate parameters to next key-frame. */
typedef uint32_t ob3d_interpolation_flags;
#define OB3D_INTERPOLATION_PVSPLINE 0x00000008u /* spline parameters to next key-frame using positions and velocities */
#define OB3D_INTERPOLATION_PSPLINE 0x00000004u /* spline parameters to next key-frame using positions only */
#define OB3D_INTERPOLATION_LINEAR 0x00000002u /* linearly interpolate parameters to next key-frame */
#define OB3D_INTERPOLATION_OFF 0x00000001u /* turn off */
/* The schema's name for a value (one flag, or none); NULL for a value it does not name. */
OB3D_API const char *ob3d_interpolation_flags_name(uint32_t value);

/* HIER_Type (enum): Type of hierarchy. Currently, the following types are supported. */
typedef uint32_t ob3d_hier_type_enum;
#define OB3D_HIER_TYPE_HT_EMPTY 0u /* empty */
#define OB3D_HIER_TYPE_HT_PATH 1u /* path */
#define OB3D_HIER_TYPE_HT_OBJECT 2u /* object defined using vertices */
#define OB3D_HIER_TYPE_HT_CSGOBJECT 4u /* object defined using PRIMitives */
#define OB3D_HIER_TYPE_HT_LAMP 5u /* lamp and possibly objects (for compatibility with existing software) */
#define OB3D_HIER_TYPE_HT_CUSTOM 6u /* custom object (type name supplied with tag) */
#define OB3D_HIER_TYPE_HT_SYSOBJECTS 10u /* objects for internal use only */
/* The schema's name for a value; NULL for a value it does not name. */
OB3D_API const char *ob3d_hier_type_enum_name(uint32_t value);

/* HIER_HierStatus (flags): Status of hierarchy. */
typedef uint32_t ob3d_hier_status_flags;
#define OB3D_HIER_STATUS_HEEDGES 0x00008000u /* draw object during operation */
#define OB3D_HIER_STATUS_HEEXTENT 0x00004000u /* draw extent during operation */
#define OB3D_HIER_STATUS_HNEDGES 0x00002000u /* draw object when refreshing */
#define OB3D_HIER_STATUS_HNEXTENT 0x00001000u /* draw extent when refreshing */
#define OB3D_HIER_STATUS_HUNION 0x00000040u /* object Boolean OR */
#define OB3D_HIER_STATUS_HINTERSECT 0x00000020u /* object Boolean AND */
#define OB3D_HIER_STATUS_HSUB 0x00000010u /* object subtract */
#define OB3D_HIER_STATUS_HOFF 0x00000008u /* object/hierarchy is off in editor */
#define OB3D_HIER_STATUS_HTPEDIT 0x00000004u /* object surface trim curve points are editable */
#define OB3D_HIER_STATUS_HEDIT 0x00000002u /* object surface control points are editable */
#define OB3D_HIER_STATUS_HSELECT 0x00000001u /* object is selected */
/* The schema's name for a value (one flag, or none); NULL for a value it does not name. */
OB3D_API const char *ob3d_hier_status_flags_name(uint32_t value);

/* HIER_LampType (enum): Lamp type/behaviour. */
typedef uint16_t ob3d_hier_lamp_type_enum;
#define OB3D_HIER_LAMP_TYPE_DIRECTIONAL 0u /* directional light source */
#define OB3D_HIER_LAMP_TYPE_POINT 1u /* point source (inverse square law) */
#define OB3D_HIER_LAMP_TYPE_CONICAL 2u /* conical light source */
#define OB3D_HIER_LAMP_TYPE_CYLINDRICAL 3u /* cylindrical light source */
#define OB3D_HIER_LAMP_TYPE_AREA 4u /* area light source */
/* The schema's name for a value; NULL for a value it does not name. */
OB3D_API const char *ob3d_hier_lamp_type_enum_name(uint32_t value);

/* DISP_ViewStatus (flags): Status of display. */
typedef uint32_t ob3d_disp_view_status_flags;
#define OB3D_DISP_VIEW_STATUS_VOLUMERENDER 0x00000800u /* volume rendering */
#define OB3D_DISP_VIEW_STATUS_RADIOSITY 0x00000400u /* radiosity */
#define OB3D_DISP_VIEW_STATUS_RAYTRACE 0x00000200u /* raytracing */
#define OB3D_DISP_VIEW_STATUS_PHONGSHADE 0x00000100u /* Phong shading */
#define OB3D_DISP_VIEW_STATUS_GORAUDSHADE 0x00000080u /* Goraud shading */
#define OB3D_DISP_VIEW_STATUS_SOLIDMODEL 0x00000040u /* solid shading */
#define OB3D_DISP_VIEW_STATUS_HIDDENLINE 0x00000020u /* hidden line removal */
#define OB3D_DISP_VIEW_STATUS_WIREFRAME 0x00000010u /* wireframe */
#define OB3D_DISP_VIEW_STATUS_ZBUFFER 0x00000008u /* z-buffer */
#define OB3D_DISP_VIEW_STATUS_SCANLINE 0x00000004u /* scanline */
#define OB3D_DISP_VIEW_STATUS_XSPECS 0x00000002u /* stereo with XSPECS (interlaced) */
#define OB3D_DISP_VIEW_STATUS_PERSPECT 0x00000001u /* perspective on */
/* The schema's name for a value (one flag, or none); NULL for a value it does not name. */
OB3D_API const char *ob3d_disp_view_status_flags_name(uint32_t value);

/* TXTR_RenderType (flags): Tags following TXTR_RenderType define textures for the specified type of rendering. The
   following are valid rendertypes. */
typedef uint32_t ob3d_txtr_render_type_flags;
#define OB3D_TXTR_RENDER_TYPE_TXTR_SOLIDSHADING 0x00000001u /* solid shading */
#define OB3D_TXTR_RENDER_TYPE_TXTR_GORAUDSHADING 0x00000002u /* Goraud shading */
#define OB3D_TXTR_RENDER_TYPE_TXTR_PHONGSHADING 0x00000004u /* Phong shading */
#define OB3D_TXTR_RENDER_TYPE_TXTR_ZBUFFER 0x00000008u /* z-buffer */
#define OB3D_TXTR_RENDER_TYPE_TXTR_RAYTRACING 0x00000010u /* ray tracing */
#define OB3D_TXTR_RENDER_TYPE_TXTR_RADIOSITY 0x00000020u /* radiosity */
#define OB3D_TXTR_RENDER_TYPE_TXTR_VOLUMESHADING 0x00000040u /* volume shading */
/* The schema's name for a value (one flag, or none); NULL for a value it does not name. */
OB3D_API const char *ob3d_txtr_render_type_flags_name(uint32_t value);

/* PRIM_PolySmoothing (enum): The type of normal smoothing to use when rendering polygons. */
typedef uint16_t ob3d_prim_poly_smoothing_enum;
#define OB3D_PRIM_POLY_SMOOTHING_NONE 0u /* no smoothing */
#define OB3D_PRIM_POLY_SMOOTHING_PHONG 1u /* Phong normal smoothing */
/* The schema's name for a value; NULL for a value it does not name. */
OB3D_API const char *ob3d_prim_poly_smoothing_enum_name(uint32_t value);

/* PRIM_RevolutionAxis (enum): The axis a PRIM_SurfaceRevolution contour is spun around. */
typedef uint16_t ob3d_prim_revolution_axis_enum;
#define OB3D_PRIM_REVOLUTION_AXIS_X 0u /* X axis */
#define OB3D_PRIM_REVOLUTION_AXIS_Y 1u /* Y axis */
#define OB3D_PRIM_REVOLUTION_AXIS_Z 2u /* Z axis */
/* The schema's name for a value; NULL for a value it does not name. */
OB3D_API const char *ob3d_prim_revolution_axis_enum_name(uint32_t value);

/* SBAS_BasisNumber (enum): "I believe three basis numbers should be reserved for these common splines ... Any other
   type can be defined at will, allowing for custom splines." */
typedef uint16_t ob3d_sbas_basis_number_enum;
#define OB3D_SBAS_BASIS_NUMBER_BEZIER 0u /* Bezier spline */
#define OB3D_SBAS_BASIS_NUMBER_BSPLINE 1u /* Uniform non-rational B-spline */
#define OB3D_SBAS_BASIS_NUMBER_CATMULL_ROM 2u /* Catmull-Rom spline */
/* The schema's name for a value; NULL for a value it does not name. */
OB3D_API const char *ob3d_sbas_basis_number_enum_name(uint32_t value);

/* ------------------------------------------------------------ settings (R4, R6) */

/* The encoding of every float kind, from the PREF chunk. */
typedef struct ob3d_settings {
    ob3d_encoding coorfloat; /* COORFLOAT: Coordinates: positions, sizes, vectors and weights. */
    ob3d_encoding timefloat; /* TIMEFLOAT: Times, in TIMEUNITS; integer variants are divided by TIMEBASE. */
    ob3d_encoding attfloat; /* ATTFLOAT: Attribute values such as colour components; integer variants are divided by
ATTBASE. */
    ob3d_encoding float_; /* FLOAT: Every other real number: angles, distances, knots, factors. */
} ob3d_settings;

/* ------------------------------------------------------------ tags */

/* OB3D_Name (0x00000000): name of entity (not null terminated) Errata: R15. */
struct ob3d_ob3d_name {
    ob3d_text name; /* UBYTE[namelen]: the entity's name */
};

/* OB3D_Parent (0x00000001): index to parent entity */
struct ob3d_ob3d_parent {
    uint32_t parent; /* ULONG */
};

/* OB3D_Clone (0x00000002): index to clone entity */
struct ob3d_ob3d_clone {
    uint32_t clone; /* ULONG */
};

/* OB3D_RelSurf (0x00000003): index to the related surface (the source prints 'index to clone entity') Errata: R20. */
struct ob3d_ob3d_rel_surf {
    uint32_t relsurf; /* ULONG */
};

/* OB3D_TimeStamp (0x00000004): timestamp for tags that follow Errata: R21. */
struct ob3d_ob3d_time_stamp {
    ob3d_float timestamp; /* TIMEFLOAT */
};

/* OB3D_Cycle (0x00000005): start and length of cycle Errata: R21. */
struct ob3d_ob3d_cycle {
    ob3d_float start; /* TIMEFLOAT */
    ob3d_float length; /* TIMEFLOAT */
};

/* OB3D_Interpolation (0x00000006): interpolate parameters to next key-frame Errata: R21. */
struct ob3d_ob3d_interpolation {
    ob3d_interpolation_flags status; /* ULONG */
};

/* OB3D_Texture (0x00000007): index to entity's texture */
struct ob3d_ob3d_texture {
    uint32_t texture; /* ULONG */
};

/* OB3D_Script (0x00000008): name of script */
struct ob3d_ob3d_script {
    ob3d_text name; /* UBYTE[namelen]: the script's name */
};

/* VERT_Position (0x00010000): position of vertex at the indicated key-frame */
struct ob3d_vert_position {
    ob3d_float position[3]; /* COORFLOAT[3] */
};

/* VERT_Velocity (0x00010001): velocity of vertex at the indicated key-frame */
struct ob3d_vert_velocity {
    ob3d_float velocity[3]; /* COORFLOAT[3]: the vertex's velocity (x, y, z) at the indicated key-frame */
};

/* SPLN_Basis (0x00020000): index to basis matrix for cubic spline */
struct ob3d_spln_basis {
    ob3d_sbas_basis_number_enum basisnum; /* UWORD */
};

/* SPLN_NURB_Order (0x00020001): order of NURB */
struct ob3d_spln_nurb_order {
    uint16_t order; /* UWORD: order of the NURB */
};

/* SPLN_TrimSurf (0x00020002): index to surface that this spline trims */
struct ob3d_spln_trim_surf {
    uint32_t trimsurf; /* ULONG */
};

/* SPLN_NURBKnots (0x00020003): array of knot values for NURB */
struct ob3d_spln_nurb_knots {
    uint32_t knots_count;
    ob3d_float *knots; /* FLOAT[num]: the NURB's knot values */
};

/* SPLN_NURBWeights (0x00020004): array of weights for control points Errata: R18. */
struct ob3d_spln_nurb_weights {
    uint32_t weights_count;
    ob3d_float *weights; /* COORFLOAT[ctx.spln_numpts]: one weight per control point */
};

/* PRIM_Points (0x00030000): array of control point indices (for NURB and bicubic surfaces, numpts =
 * upts*vpts where there are vpts rows of upts indices) Errata: R26. */
struct ob3d_prim_points {
    uint32_t points_count;
    uint32_t *points; /* ULONG[numpts] */
};

/* PRIM_PolySmoothing (0x00030001): The smoothing variable describes the type of normal smoothing to use when
 * rendering polygons. */
struct ob3d_prim_poly_smoothing {
    ob3d_prim_poly_smoothing_enum smoothing; /* UWORD */
};

/* PRIM_SurfBasis (0x00031000): basis index for u and v direction Errata: R16. */
struct ob3d_prim_surf_basis {
    ob3d_sbas_basis_number_enum ubasis; /* UWORD */
    ob3d_sbas_basis_number_enum vbasis; /* UWORD */
};

/* PRIM_NURBOrder (0x00031001): order of NURB for both u and v directions */
struct ob3d_prim_nurb_order {
    uint16_t uorder; /* UWORD: order of the NURB in the u direction */
    uint16_t vorder; /* UWORD: order of the NURB in the v direction */
};

/* PRIM_Contours (0x00031002): contours for both u and v direction */
struct ob3d_prim_contours {
    uint16_t ucon; /* UWORD: contours in the u direction */
    uint16_t vcon; /* UWORD: contours in the v direction */
};

/* PRIM_NURBKnots (0x00031003): NURB knots for both u and v direction */
struct ob3d_prim_nurb_knots {
    uint32_t uknots_count;
    ob3d_float *uknots; /* FLOAT[unum]: the knots in the u direction */
    uint32_t vknots_count;
    ob3d_float *vknots; /* FLOAT[vnum]: the knots in the v direction */
};

/* PRIM_NURBWeights (0x00031004): array of weights for control points (the source sizes it numupts*numvpts) Errata: R18, R26. */
struct ob3d_prim_nurb_weights {
    uint32_t weights_count;
    ob3d_float *weights; /* COORFLOAT[ctx.prim_numpts]: one weight per control point, numupts*numvpts of them */
};

/* PRIM_TextureSpace (0x00031005): Mapping limits in texture space */
struct ob3d_prim_texture_space {
    ob3d_float umin; /* FLOAT: lowest u of the texture mapping */
    ob3d_float vmin; /* FLOAT: lowest v of the texture mapping */
    ob3d_float umax; /* FLOAT: highest u of the texture mapping */
    ob3d_float vmax; /* FLOAT: highest v of the texture mapping */
};

/* PRIM_Prism (0x00032002): extrusion of any contour by a specified length: index to hierarchy containing
 * the contour and parent hierarchy determines the size */
struct ob3d_prim_prism {
    uint32_t hierindex; /* ULONG */
};

/* PRIM_SurfaceRevolution (0x00032003): a contour spun around a specific axis */
struct ob3d_prim_surface_revolution {
    ob3d_prim_revolution_axis_enum axis; /* UWORD: 0 - X, 1 - Y, 2 - Z */
    ob3d_float anglerev; /* FLOAT */
};

/* PRIM_SemiInfiniteSpace (0x00032004): a plane whose normal (right hand rule) defines the direction in which the space
 * extends */
struct ob3d_prim_semi_infinite_space {
    ob3d_float vec_1[3]; /* COORFLOAT[3]: first vector spanning the plane (x, y, z); with vec2, its normal by the right-hand rule points where the space extends */
    ob3d_float vec_2[3]; /* COORFLOAT[3]: second vector spanning the plane (x, y, z) */
};

/* PRIM_RiSphere (0x00032005): sphere primitive ala RenderMan (for details the source refers to pp. 62-63 of
 * the RenderMan Companion by Steve Upstill, Addison Wesley) */
struct ob3d_prim_ri_sphere {
    ob3d_float radius; /* COORFLOAT */
    ob3d_float zmin; /* COORFLOAT */
    ob3d_float zmax; /* COORFLOAT */
    ob3d_float thetamax; /* FLOAT */
};

/* PRIM_RiCone (0x00032006): cone primitive ala RenderMan (for details the source refers to pp. 62-63 of the
 * RenderMan Companion by Steve Upstill, Addison Wesley) */
struct ob3d_prim_ri_cone {
    ob3d_float radius; /* COORFLOAT */
    ob3d_float height; /* COORFLOAT */
    ob3d_float thetamax; /* FLOAT */
};

/* PRIM_RiDisk (0x00032007): disk primitive ala RenderMan (for details the source refers to pp. 62-63 of the
 * RenderMan Companion by Steve Upstill, Addison Wesley) */
struct ob3d_prim_ri_disk {
    ob3d_float radius; /* COORFLOAT */
    ob3d_float height; /* COORFLOAT */
    ob3d_float thetamax; /* FLOAT */
};

/* PRIM_RiCylinder (0x00032008): cylinder primitive ala RenderMan (for details the source refers to pp. 62-63 of
 * the RenderMan Companion by Steve Upstill, Addison Wesley) */
struct ob3d_prim_ri_cylinder {
    ob3d_float radius; /* COORFLOAT */
    ob3d_float zmin; /* COORFLOAT */
    ob3d_float zmax; /* COORFLOAT */
    ob3d_float thetamax; /* FLOAT */
};

/* PRIM_Hyperboloid (0x00032009): hyperboloid primitive ala RenderMan (for details the source refers to pp. 62-63
 * of the RenderMan Companion by Steve Upstill, Addison Wesley) */
struct ob3d_prim_hyperboloid {
    ob3d_float point_1[3]; /* COORFLOAT[3]: one end of the line swept into the hyperboloid (x, y, z) */
    ob3d_float point_2[3]; /* COORFLOAT[3]: the other end of that line (x, y, z) */
    ob3d_float thetamax; /* FLOAT */
};

/* PRIM_RiParaboloid (0x0003200A): paraboloid primitive ala RenderMan (the source prints 'cylinder primitive') (for
 * details the source refers to pp. 62-63 of the RenderMan Companion by Steve
 * Upstill, Addison Wesley) Errata: R20. */
struct ob3d_prim_ri_paraboloid {
    ob3d_float radiusmax; /* COORFLOAT */
    ob3d_float zmin; /* COORFLOAT */
    ob3d_float zmax; /* COORFLOAT */
    ob3d_float thetamax; /* FLOAT */
};

/* PRIM_RiTorus (0x0003200B): torus primitive ala RenderMan (the source prints 'cylinder primitive') (for
 * details the source refers to pp. 62-63 of the RenderMan Companion by Steve
 * Upstill, Addison Wesley) Errata: R20. */
struct ob3d_prim_ri_torus {
    ob3d_float majorrad; /* COORFLOAT: radius of the torus's centre circle */
    ob3d_float minorrad; /* COORFLOAT: radius of its tube */
    ob3d_float phimin; /* COORFLOAT: where the tube's sweep starts */
    ob3d_float phimax; /* COORFLOAT: where the tube's sweep ends */
    ob3d_float thetamax; /* FLOAT: the sweep about the z axis */
};

/* HIER_Type (0x00040000): type of hierarchy */
struct ob3d_hier_type {
    ob3d_hier_type_enum type; /* ULONG */
};

/* HIER_CustomTypeName (0x00040001): name of custom hierarchy type (not null terminated) */
struct ob3d_hier_custom_type_name {
    ob3d_text name; /* UBYTE[namelen]: the custom hierarchy type's name */
};

/* HIER_HierStatus (0x00040002): status of hierarchy */
struct ob3d_hier_hier_status {
    ob3d_hier_status_flags status; /* ULONG */
};

/* HIER_BoundingBox (0x00040003): bounding box of hierarchy */
struct ob3d_hier_bounding_box {
    ob3d_float low[3]; /* FLOAT[3]: lowest corner of the hierarchy's bounding box (x, y, z) */
    ob3d_float high[3]; /* FLOAT[3]: highest corner (x, y, z) */
};

/* HIER_LampType (0x00040004): lamp type/behaviour */
struct ob3d_hier_lamp_type {
    ob3d_hier_lamp_type_enum lamptype; /* UWORD */
};

/* HIER_Size (0x00040005): size of axes */
struct ob3d_hier_size {
    ob3d_float size[3]; /* COORFLOAT[3]: the length of each of the node's axes (X, Y, Z; R33) */
};

/* HIER_Shear (0x00040006): size of shear components: 0 - X-axis Y-component, 1 - X-axis Z-component, 2 -
 * Y-axis X-component, 3 - Y-axis Z-component, 4 - Z-axis X-component, 5 - Z-axis
 * Y-component */
struct ob3d_hier_shear {
    ob3d_float shear[6]; /* COORFLOAT[6]: shear components: X-axis Y and Z, Y-axis X and Z, Z-axis X and Y */
};

/* HIER_LocalOrigin (0x00040007): position wrt. parent's space */
struct ob3d_hier_local_origin {
    ob3d_float locorig[3]; /* COORFLOAT[3] */
};

/* HIER_Velocity (0x00040008): velocity wrt. parent's space */
struct ob3d_hier_velocity {
    ob3d_float velocity[3]; /* COORFLOAT[3]: the node's velocity in its parent's space (x, y, z) */
};

/* HIER_Axes (0x00040009): normalized axes: row 0 - X axis, row 1 - Y axis, row 2 - Z axis */
struct ob3d_hier_axes {
    ob3d_float axes[9]; /* COORFLOAT[9]: the node's normalized axes in its parent's space: row 0 X, row 1 Y, row 2 Z (R33) */
};

/* HIER_YPRAngles (0x0004000A): angles for yaw, pitch and roll */
struct ob3d_hier_ypr_angles {
    ob3d_float yprang[3]; /* FLOAT[3] */
};

/* HIER_XYZAngles (0x0004000B): angles for X, Y and Z-axis rotations in this order */
struct ob3d_hier_xyz_angles {
    ob3d_float xyzang[3]; /* FLOAT[3] */
};

/* HIER_Translate (0x0004000C): translate last local origin using this vector */
struct ob3d_hier_translate {
    ob3d_float trans[3]; /* COORFLOAT[3] */
};

/* HIER_RelYPRAngles (0x0004000D): relative angles for yaw, pitch and roll from last key-frame */
struct ob3d_hier_rel_ypr_angles {
    ob3d_float yprang[3]; /* FLOAT[3] */
};

/* HIER_RelXYZAngles (0x0004000E): relative angles for X, Y and Z-axis rotations in this order from last key-frame */
struct ob3d_hier_rel_xyz_angles {
    ob3d_float xyzang[3]; /* FLOAT[3] */
};

/* OBSV_ObserverHierarchy (0x00050000): index to observer hierarchy */
struct ob3d_obsv_observer_hierarchy {
    uint32_t index; /* ULONG */
};

/* OBSV_TargetHierarchy (0x00050001): index to target hierarchy */
struct ob3d_obsv_target_hierarchy {
    uint32_t index; /* ULONG */
};

/* OBSV_Observer (0x00050002): location of observer/camera */
struct ob3d_obsv_observer {
    ob3d_float observer[3]; /* COORFLOAT[3]: where the observer (camera) is (x, y, z) */
};

/* OBSV_Target (0x00050003): location of target */
struct ob3d_obsv_target {
    ob3d_float target[3]; /* COORFLOAT[3]: where it looks (x, y, z) */
};

/* OBSV_Distance (0x00050004): distance to focal plane */
struct ob3d_obsv_distance {
    ob3d_float distance[3]; /* COORFLOAT[3] */
};

/* OBSV_Orientation (0x00050005): angles for yaw, pitch and roll of camera */
struct ob3d_obsv_orientation {
    ob3d_float yprang[3]; /* FLOAT[3] */
};

/* OBSV_Tilt (0x00050006): tilt angle of camera */
struct ob3d_obsv_tilt {
    ob3d_float tilt; /* FLOAT */
};

/* OBSV_FieldofView (0x00050007): field of view, in ANGLEUNITS (the source repeats OBSV_Separation's 'FLOAT
 * separation; separation (for stereo)') Errata: R20. */
struct ob3d_obsv_field_of_view {
    ob3d_float fieldofview; /* FLOAT */
};

/* OBSV_RecordingMedium (0x00050008): width/height of recording medium ie. 35mm film, CCD, etc. */
struct ob3d_obsv_recording_medium {
    ob3d_float recwidth; /* FLOAT: width of the recording medium (35 mm film, a CCD...) */
    ob3d_float recheight; /* FLOAT: height of the recording medium */
};

/* OBSV_FocalLength (0x00050009): focal length of lens : mm */
struct ob3d_obsv_focal_length {
    ob3d_float focal_length; /* FLOAT: focal length of the lens, in mm */
};

/* OBSV_Aperture (0x0005000A): size of aperture in mm */
struct ob3d_obsv_aperture {
    ob3d_float aperture; /* FLOAT: size of the aperture, in mm */
};

/* OBSV_StopNumber (0x0005000B): stop number */
struct ob3d_obsv_stop_number {
    ob3d_float stopnum; /* FLOAT: the stop number (f-number) */
};

/* OBSV_ShutterSpeed (0x0005000C): shutter speed */
struct ob3d_obsv_shutter_speed {
    ob3d_float shutspeed; /* FLOAT: the shutter speed */
};

/* OBSV_Separation (0x0005000D): view separation (for stereoscopic views) */
struct ob3d_obsv_separation {
    ob3d_float separation; /* FLOAT: view separation for stereoscopic views */
};

/* DISP_WindowParms (0x00060000): parameters of windows in virtual screen coordinates */
struct ob3d_disp_window_parms {
    int16_t left; /* WORD: the window's left edge, in virtual screen coordinates */
    int16_t top; /* WORD: its top edge */
    int16_t width; /* WORD: its width */
    int16_t height; /* WORD: its height */
};

/* DISP_ViewStatus (0x00060001): status of display */
struct ob3d_disp_view_status {
    ob3d_disp_view_status_flags viewstatus; /* ULONG */
};

/* DISP_FrameRate (0x00060002): framerate in display */
struct ob3d_disp_frame_rate {
    ob3d_float framerate; /* FLOAT: frame rate of the display */
};

/* BACK_GroundTexture (0x00070000): index to ground texture */
struct ob3d_back_ground_texture {
    uint32_t texindex; /* ULONG */
};

/* BACK_SkyTexture (0x00070001): index to sky texture */
struct ob3d_back_sky_texture {
    uint32_t texindex; /* ULONG */
};

/* BACK_EnviroTexture (0x00070002): index to environment texture */
struct ob3d_back_enviro_texture {
    uint32_t texindex; /* ULONG */
};

/* ATTR_ColourSize (0x00080000): number of colour components for attribute Errata: R18, R26. */
struct ob3d_attr_colour_size {
    uint16_t cols; /* UWORD: number of colour components of the colours after it in the record (ctx.cols, R18) */
};

/* ATTR_Diffuse (0x00080001): diffuse colour components */
struct ob3d_attr_diffuse {
    uint32_t diffuse_count;
    ob3d_float *diffuse; /* ATTFLOAT[ctx.cols]: diffuse colour, one value per colour component */
};

/* ATTR_Reflect (0x00080002): reflected colour components */
struct ob3d_attr_reflect {
    uint32_t reflect_count;
    ob3d_float *reflect; /* ATTFLOAT[ctx.cols]: reflected colour, one value per colour component */
};

/* ATTR_Transmit (0x00080003): transmitted colour components */
struct ob3d_attr_transmit {
    uint32_t transmit_count;
    ob3d_float *transmit; /* ATTFLOAT[ctx.cols]: transmitted colour, one value per colour component */
};

/* ATTR_Ambient (0x00080004): ambient colour components */
struct ob3d_attr_ambient {
    uint32_t ambient_count;
    ob3d_float *ambient; /* ATTFLOAT[ctx.cols]: ambient colour, one value per colour component */
};

/* ATTR_Illumin (0x00080005): illuminated colour components */
struct ob3d_attr_illumin {
    uint32_t illumin_count;
    ob3d_float *illumin; /* ATTFLOAT[ctx.cols]: illuminated (self-lit) colour, one value per colour component */
};

/* ATTR_Opacity (0x00080006): opacity (the source repeats 'illuminated colour components') */
struct ob3d_attr_opacity {
    ob3d_float opacity; /* ATTFLOAT: opacity (the source repeats 'illuminated colour components' here) */
};

/* ATTR_IndexRefract (0x00080007): indices of refraction for each colour components */
struct ob3d_attr_index_refract {
    uint32_t indexref_count;
    ob3d_float *indexref; /* FLOAT[ctx.cols]: index of refraction, one per colour component */
};

/* ATTR_SpecHighLight (0x00081000): parameters for specular highlights */
struct ob3d_attr_spec_high_light {
    ob3d_float specularpercent; /* ATTFLOAT: strength of the specular highlight */
    ob3d_float roughness; /* ATTFLOAT: roughness of the surface for the specular highlight */
};

/* ATTR_PhongHighLight (0x00081001): parameters for Phong highlights */
struct ob3d_attr_phong_high_light {
    ob3d_float phongpercent; /* ATTFLOAT: strength of the Phong highlight */
    ob3d_float phongsize; /* ATTFLOAT: size (exponent) of the Phong highlight */
};

/* ATTR_HighlightColour (0x00081002): highlight colour components */
struct ob3d_attr_highlight_colour {
    uint32_t highlight_count;
    ob3d_float *highlight; /* ATTFLOAT[ctx.cols]: highlight colour, one value per colour component */
};

/* ATTR_LightIntensity (0x00082000): intensity of light source */
struct ob3d_attr_light_intensity {
    ob3d_float intensity; /* ATTFLOAT: intensity of the light source */
};

/* ATTR_LightDirection (0x00082001): direction of light source */
struct ob3d_attr_light_direction {
    ob3d_float dir[3]; /* COORFLOAT[3]: direction of the light source (x, y, z) */
};

/* ATTR_ConeLight (0x00082002): parameters for conic light source */
struct ob3d_attr_cone_light {
    ob3d_float coneangle; /* FLOAT */
    ob3d_float conedeltaangle; /* FLOAT */
    ob3d_float beamdistrib; /* FLOAT: how the beam's intensity is distributed across the cone */
};

/* ATTR_AreaLight (0x00082003): sample grid size for area light source */
struct ob3d_attr_area_light {
    uint16_t width; /* UWORD: samples across the area light's grid */
    uint16_t height; /* UWORD: samples down the grid */
};

/* ATTR_Fog (0x0008301F): fog parameters: fog colours and distance to start fog Errata: R15. */
struct ob3d_attr_fog {
    uint32_t col_count;
    ob3d_float *col; /* ATTFLOAT[ctx.cols]: fog colour, one value per colour component */
    ob3d_float mindist; /* FLOAT */
};

/* ATTR_DepthCue (0x00083020): depth cue parameters: min. and max. distance over which depth cueing will occur Errata: R15. */
struct ob3d_attr_depth_cue {
    uint32_t col_count;
    ob3d_float *col; /* ATTFLOAT[ctx.cols]: depth-cue colour, one value per colour component */
    ob3d_float mindist; /* FLOAT */
    ob3d_float maxdist; /* FLOAT */
};

/* ATTR_EnvironIllumin (0x00083021): ambient illumination color components Errata: R15. */
struct ob3d_attr_environ_illumin {
    uint32_t illum_count;
    ob3d_float *illum; /* ATTFLOAT[ctx.cols]: ambient illumination of the environment, one value per colour component */
};

/* ATTR_EnvIndexRefract (0x00083022): index of refraction of the environment Errata: R15. */
struct ob3d_attr_env_index_refract {
    ob3d_float index; /* FLOAT: index of refraction of the environment */
};

/* TXTR_Default (0x00090000): index to default attribute: serves as a base attribute to provide defaults to
 * values not modified by additional texture tags Errata: R19. */
struct ob3d_txtr_default {
    uint32_t attindex; /* ULONG */
};

/* TXTR_RenderType (0x00090001): tags following this one will define textures for the specified type of rendering */
struct ob3d_txtr_render_type {
    ob3d_txtr_render_type_flags rendertype; /* ULONG */
};

/* TXTR_Space (0x00090002): the size of texture space Errata: R18, R26. */
struct ob3d_txtr_space {
    uint16_t size; /* UWORD: dimensions of the texture space for the tags after it in the record (ctx.size, R18) */
};

/* TXTR_BoundingBox (0x00090003): bounding box of n-dimensional texture space */
struct ob3d_txtr_bounding_box {
    uint32_t low_count;
    ob3d_float *low; /* COORFLOAT[ctx.size]: lowest corner of the n-dimensional texture space */
    uint32_t high_count;
    ob3d_float *high; /* COORFLOAT[ctx.size]: highest corner */
};

/* TXTR_Center (0x00090004): limits of n-dimensional texture space */
struct ob3d_txtr_center {
    uint32_t cen_count;
    ob3d_float *cen; /* COORFLOAT[ctx.size]: limits (centre) of the n-dimensional texture space */
};

/* TXTR_BitMap (0x00090005): bitmap texture */
struct ob3d_txtr_bit_map {
    ob3d_text name; /* UBYTE[namelen]: (not null terminated) */
    uint16_t channel; /* UWORD: the bitmap's channel (the source does not say more; converters write 0, R34) */
};

/* TXTR_Checker (0x00091000): checker texture */
struct ob3d_txtr_checker {
    uint32_t scale_count;
    ob3d_float *scale; /* COORFLOAT[ctx.size]: size of a square in each dimension of texture space */
    uint32_t att[2]; /* ULONG[2] */
};

/* TXTR_Gradient (0x00091001): gradient texture */
struct ob3d_txtr_gradient {
    uint32_t att_count;
    uint32_t *att; /* ULONG[ctx.size * 2] */
};

/* TXTR_Brick (0x00091002): brick texture */
struct ob3d_txtr_brick {
    ob3d_float mortscale; /* COORFLOAT: thickness of mortar */
    uint32_t scale_count;
    ob3d_float *scale; /* COORFLOAT[ctx.size]: size of brick */
    uint32_t attindex[2]; /* ULONG[2] */
};

/* TXTR_Wood (0x00091003): wood texture: indices to attributes for light-coloured wood, dark-coloured wood
 * and base attributes */
struct ob3d_txtr_wood {
    ob3d_float ringscale; /* FLOAT: the source types it lower-case `float` */
    uint32_t lightcolour; /* ULONG */
    uint32_t darkcolour; /* ULONG */
};

/* TXTR_Wave (0x00092000): wave normal mapping */
struct ob3d_txtr_wave {
    int16_t displacement; /* BOOL: whether the wave displaces the surface, or only its normals (BOOL) */
    ob3d_float phase; /* FLOAT: phase of the wave */
    ob3d_float amplitude; /* FLOAT: amplitude of the wave */
    ob3d_float wavelength; /* FLOAT: wavelength of the wave */
    ob3d_float damping; /* FLOAT: damping of the wave */
};

/* TXTR_BumpMap (0x00092001): bump map texture (requires TXTR_BitMap tag to precede it) Errata: R23. */
struct ob3d_txtr_bump_map {
    ob3d_float minheight; /* FLOAT: height the bitmap's lowest value gives */
    ob3d_float maxheight; /* FLOAT: height its highest value gives */
};

/* A tag: its value (OB3D_TAG_*) and its data, NULL for tags without data. */
typedef struct ob3d_tag {
    uint32_t id;
    union {
        void *any;
        struct ob3d_ob3d_name *ob3d_name;
        struct ob3d_ob3d_parent *ob3d_parent;
        struct ob3d_ob3d_clone *ob3d_clone;
        struct ob3d_ob3d_rel_surf *ob3d_rel_surf;
        struct ob3d_ob3d_time_stamp *ob3d_time_stamp;
        struct ob3d_ob3d_cycle *ob3d_cycle;
        struct ob3d_ob3d_interpolation *ob3d_interpolation;
        struct ob3d_ob3d_texture *ob3d_texture;
        struct ob3d_ob3d_script *ob3d_script;
        struct ob3d_vert_position *vert_position;
        struct ob3d_vert_velocity *vert_velocity;
        struct ob3d_spln_basis *spln_basis;
        struct ob3d_spln_nurb_order *spln_nurb_order;
        struct ob3d_spln_trim_surf *spln_trim_surf;
        struct ob3d_spln_nurb_knots *spln_nurb_knots;
        struct ob3d_spln_nurb_weights *spln_nurb_weights;
        struct ob3d_prim_points *prim_points;
        struct ob3d_prim_poly_smoothing *prim_poly_smoothing;
        struct ob3d_prim_surf_basis *prim_surf_basis;
        struct ob3d_prim_nurb_order *prim_nurb_order;
        struct ob3d_prim_contours *prim_contours;
        struct ob3d_prim_nurb_knots *prim_nurb_knots;
        struct ob3d_prim_nurb_weights *prim_nurb_weights;
        struct ob3d_prim_texture_space *prim_texture_space;
        struct ob3d_prim_prism *prim_prism;
        struct ob3d_prim_surface_revolution *prim_surface_revolution;
        struct ob3d_prim_semi_infinite_space *prim_semi_infinite_space;
        struct ob3d_prim_ri_sphere *prim_ri_sphere;
        struct ob3d_prim_ri_cone *prim_ri_cone;
        struct ob3d_prim_ri_disk *prim_ri_disk;
        struct ob3d_prim_ri_cylinder *prim_ri_cylinder;
        struct ob3d_prim_hyperboloid *prim_hyperboloid;
        struct ob3d_prim_ri_paraboloid *prim_ri_paraboloid;
        struct ob3d_prim_ri_torus *prim_ri_torus;
        struct ob3d_hier_type *hier_type;
        struct ob3d_hier_custom_type_name *hier_custom_type_name;
        struct ob3d_hier_hier_status *hier_hier_status;
        struct ob3d_hier_bounding_box *hier_bounding_box;
        struct ob3d_hier_lamp_type *hier_lamp_type;
        struct ob3d_hier_size *hier_size;
        struct ob3d_hier_shear *hier_shear;
        struct ob3d_hier_local_origin *hier_local_origin;
        struct ob3d_hier_velocity *hier_velocity;
        struct ob3d_hier_axes *hier_axes;
        struct ob3d_hier_ypr_angles *hier_ypr_angles;
        struct ob3d_hier_xyz_angles *hier_xyz_angles;
        struct ob3d_hier_translate *hier_translate;
        struct ob3d_hier_rel_ypr_angles *hier_rel_ypr_angles;
        struct ob3d_hier_rel_xyz_angles *hier_rel_xyz_angles;
        struct ob3d_obsv_observer_hierarchy *obsv_observer_hierarchy;
        struct ob3d_obsv_target_hierarchy *obsv_target_hierarchy;
        struct ob3d_obsv_observer *obsv_observer;
        struct ob3d_obsv_target *obsv_target;
        struct ob3d_obsv_distance *obsv_distance;
        struct ob3d_obsv_orientation *obsv_orientation;
        struct ob3d_obsv_tilt *obsv_tilt;
        struct ob3d_obsv_field_of_view *obsv_field_of_view;
        struct ob3d_obsv_recording_medium *obsv_recording_medium;
        struct ob3d_obsv_focal_length *obsv_focal_length;
        struct ob3d_obsv_aperture *obsv_aperture;
        struct ob3d_obsv_stop_number *obsv_stop_number;
        struct ob3d_obsv_shutter_speed *obsv_shutter_speed;
        struct ob3d_obsv_separation *obsv_separation;
        struct ob3d_disp_window_parms *disp_window_parms;
        struct ob3d_disp_view_status *disp_view_status;
        struct ob3d_disp_frame_rate *disp_frame_rate;
        struct ob3d_back_ground_texture *back_ground_texture;
        struct ob3d_back_sky_texture *back_sky_texture;
        struct ob3d_back_enviro_texture *back_enviro_texture;
        struct ob3d_attr_colour_size *attr_colour_size;
        struct ob3d_attr_diffuse *attr_diffuse;
        struct ob3d_attr_reflect *attr_reflect;
        struct ob3d_attr_transmit *attr_transmit;
        struct ob3d_attr_ambient *attr_ambient;
        struct ob3d_attr_illumin *attr_illumin;
        struct ob3d_attr_opacity *attr_opacity;
        struct ob3d_attr_index_refract *attr_index_refract;
        struct ob3d_attr_spec_high_light *attr_spec_high_light;
        struct ob3d_attr_phong_high_light *attr_phong_high_light;
        struct ob3d_attr_highlight_colour *attr_highlight_colour;
        struct ob3d_attr_light_intensity *attr_light_intensity;
        struct ob3d_attr_light_direction *attr_light_direction;
        struct ob3d_attr_cone_light *attr_cone_light;
        struct ob3d_attr_area_light *attr_area_light;
        struct ob3d_attr_fog *attr_fog;
        struct ob3d_attr_depth_cue *attr_depth_cue;
        struct ob3d_attr_environ_illumin *attr_environ_illumin;
        struct ob3d_attr_env_index_refract *attr_env_index_refract;
        struct ob3d_txtr_default *txtr_default;
        struct ob3d_txtr_render_type *txtr_render_type;
        struct ob3d_txtr_space *txtr_space;
        struct ob3d_txtr_bounding_box *txtr_bounding_box;
        struct ob3d_txtr_center *txtr_center;
        struct ob3d_txtr_bit_map *txtr_bit_map;
        struct ob3d_txtr_checker *txtr_checker;
        struct ob3d_txtr_gradient *txtr_gradient;
        struct ob3d_txtr_brick *txtr_brick;
        struct ob3d_txtr_wood *txtr_wood;
        struct ob3d_txtr_wave *txtr_wave;
        struct ob3d_txtr_bump_map *txtr_bump_map;
    } u;
} ob3d_tag;

typedef struct ob3d_tags {
    uint32_t count;
    ob3d_tag *items;
} ob3d_tags;

/* ------------------------------------------------------------ chunks */

typedef enum ob3d_chunk_kind {
    OB3D_CHUNK_RAW = 0, /* kept verbatim: unknown (R3) or undecodable in lenient mode (R17) */
    OB3D_CHUNK_PREF = 1,
    OB3D_CHUNK_MACR = 2,
    OB3D_CHUNK_SBAS = 3,
    OB3D_CHUNK_TRGB = 4,
    OB3D_CHUNK_VERT = 5,
    OB3D_CHUNK_EDGE = 6,
    OB3D_CHUNK_SPLN = 7,
    OB3D_CHUNK_PRIM = 8,
    OB3D_CHUNK_HIER = 9,
    OB3D_CHUNK_ATTR = 10,
    OB3D_CHUNK_TXTR = 11,
    OB3D_CHUNK_BACK = 12,
    OB3D_CHUNK_OBSV = 13,
    OB3D_CHUNK_DISP = 14
} ob3d_chunk_kind;

/* PREF: Preferences for the reader code as well as any program preferences. "The
 * character array Prefs consists of lines of ASCII text terminated by newlines
 * (\n). The NumLines field tells you how many lines in case you want to read it in
 * a line at a time." */
typedef struct ob3d_pref_chunk {
    ob3d_text prefs; /* UBYTE[prefsize]: lines of text, each `variable=value(s)` ending in a newline */
} ob3d_pref_chunk;

/* MACR: Stores ASCII macros such as AREXX macros or scripts. "The character array Macro
 * consists of lines of ASCII text terminated by newlines (\n). The field maclines
 * tells you how many lines of text are in the macro in case you want to read it
 * one line at a time." */
typedef struct ob3d_macr_record {
    ob3d_text name; /* UBYTE[namelen]: name of macro */
    ob3d_text macro; /* UBYTE[macsize]: lines of text ending in newlines */
} ob3d_macr_record;

typedef struct ob3d_macr_chunk {
    uint32_t count;
    ob3d_macr_record *records;
} ob3d_macr_chunk;

/* SBAS: Defines the basis matrix to convert the control points of the spline to
 * coefficients for the cubic equation that describes the spline. "This chunk is
 * only required if bicubic surfaces or splines are stored in the file. The step
 * parameter dictates how to apply the basis matrix to splines which use more than
 * 4 control points but are still cubic in nature." */
typedef struct ob3d_sbas_record {
    ob3d_sbas_basis_number_enum basisnum; /* UWORD: basis number */
    uint16_t step; /* UWORD: point step */
    ob3d_float basis[16]; /* COORFLOAT[16]: basis matrix */
} ob3d_sbas_record;

typedef struct ob3d_sbas_chunk {
    uint32_t count;
    ob3d_sbas_record *records;
} ob3d_sbas_chunk;

/* TRGB: "This chunk is optional if all colour data is specified using the RGB colour
 * model. For any other colour model, this chunk should be present in order to
 * specify the number of components used for colours as well as the transformation
 * matrix used to multiply the colours in the file to RGB." */
typedef struct ob3d_trgb_record {
    uint32_t to_rgb_count;
    ob3d_float *to_rgb; /* FLOAT[NumColours * 3]: transformation matrix: for each colour component, its factors for R, G and B */
} ob3d_trgb_record;

typedef struct ob3d_trgb_chunk {
    uint32_t count;
    ob3d_trgb_record *records;
} ob3d_trgb_chunk;

/* VERT: "The VERT chunk stores all vertex information. This structure is now tag-based
 * to allow for future expansion and flexibility." */
typedef struct ob3d_vert_record {
    ob3d_tags tags; /* tags */
} ob3d_vert_record;

typedef struct ob3d_vert_chunk {
    uint32_t count;
    ob3d_vert_record *records;
} ob3d_vert_chunk;

/* EDGE: "The EDGE chunk stores all edges for programs that use a wireframe
 * representation in their editors or renderers. Programs that do not require edges
 * do not need to store this chunk in their files." */
typedef struct ob3d_edge_record {
    uint32_t points[2]; /* ULONG[2]: index to two points of edge */
    ob3d_tags tags; /* tags: hook for future tags */
} ob3d_edge_record;

typedef struct ob3d_edge_chunk {
    uint32_t count;
    ob3d_edge_record *records;
} ob3d_edge_chunk;

/* SPLN: "The SPLN chunk is used to store any spline information. By using various tags,
 * any cubic spline or NURB (non-uniform rational B-spline) can be stored." */
typedef struct ob3d_spln_record {
    uint32_t points_count;
    uint32_t *points; /* ULONG[numpts]: control pts indices */
    ob3d_tags tags; /* tags */
} ob3d_spln_record;

typedef struct ob3d_spln_chunk {
    uint32_t count;
    ob3d_spln_record *records;
} ob3d_spln_chunk;

/* PRIM: "This chunk will be used to specify primitive objects. It is tag-based, allowing
 * for expansion as different primitives are supported in the future." It can store
 * any primitive including bicubic surfaces, NURB surfaces or polygons. */
typedef struct ob3d_prim_record {
    ob3d_tags tags; /* tags */
} ob3d_prim_record;

typedef struct ob3d_prim_chunk {
    uint32_t count;
    ob3d_prim_record *records;
} ob3d_prim_chunk;

/* HIER: The Hierarchy chunk is used to describe the relationships between objects, paths
 * and lamps. */
typedef struct ob3d_hier_record {
    ob3d_tags tags; /* tags */
} ob3d_hier_record;

typedef struct ob3d_hier_chunk {
    uint32_t count;
    ob3d_hier_record *records;
} ob3d_hier_chunk;

/* ATTR: The ATTR chunk stores all information about attributes. */
typedef struct ob3d_attr_record {
    ob3d_tags tags; /* tags */
} ob3d_attr_record;

typedef struct ob3d_attr_chunk {
    uint32_t count;
    ob3d_attr_record *records;
} ob3d_attr_chunk;

/* TXTR: The TXTR chunk stores all information about textures. */
typedef struct ob3d_txtr_record {
    ob3d_text name; /* UBYTE[namelen]: name of texture */
    ob3d_tags tags; /* tags: number of tags for texture */
} ob3d_txtr_record;

typedef struct ob3d_txtr_chunk {
    uint32_t count;
    ob3d_txtr_record *records;
} ob3d_txtr_chunk;

/* BACK: "The BACK chunk is used to store all information required to describe the
 * background of a rendered scene. As needs expand, tags can be added to accomodate
 * additional information." */
typedef struct ob3d_back_chunk {
    ob3d_tags tags; /* tags */
} ob3d_back_chunk;

/* OBSV: The OBSV chunk stores all parameters necessary to describe the view. */
typedef struct ob3d_obsv_record {
    ob3d_tags tags; /* tags */
} ob3d_obsv_record;

typedef struct ob3d_obsv_chunk {
    uint32_t count;
    ob3d_obsv_record *records;
} ob3d_obsv_chunk;

/* DISP: The DISP chunk is to be used to save the various displays programs use. */
typedef struct ob3d_disp_record {
    ob3d_tags tags; /* tags */
} ob3d_disp_record;

typedef struct ob3d_disp_chunk {
    uint32_t count;
    ob3d_disp_record *records;
} ob3d_disp_chunk;

typedef struct ob3d_raw_chunk {
    uint32_t len;
    const uint8_t *data;
} ob3d_raw_chunk;

typedef struct ob3d_chunk {
    ob3d_chunk_kind kind;
    char id[4]; /* the four-character chunk ID */
    union {
        ob3d_raw_chunk raw;
        ob3d_pref_chunk *pref;
        ob3d_macr_chunk *macr;
        ob3d_sbas_chunk *sbas;
        ob3d_trgb_chunk *trgb;
        ob3d_vert_chunk *vert;
        ob3d_edge_chunk *edge;
        ob3d_spln_chunk *spln;
        ob3d_prim_chunk *prim;
        ob3d_hier_chunk *hier;
        ob3d_attr_chunk *attr;
        ob3d_txtr_chunk *txtr;
        ob3d_back_chunk *back;
        ob3d_obsv_chunk *obsv;
        ob3d_disp_chunk *disp;
    } u;
} ob3d_chunk;

typedef struct ob3d_doc {
    uint32_t count;
    ob3d_chunk *chunks;     /* in file order */
    uint32_t warning_count; /* what lenient decoding kept verbatim, and why */
    const char **warnings;
    ob3d_arena *arena; /* owns everything above */
} ob3d_doc;

typedef struct ob3d_options {
    int lenient; /* keep chunks whose content cannot be read as raw chunks (R17) */
} ob3d_options;

/* OB3D_VERSION of the library actually linked, which may differ from the header's. */
OB3D_API const char *ob3d_version(void);

/* Decode a FORM OB3D file.  0 and *out on success; -1 and *err otherwise. */
OB3D_API int ob3d_decode(const uint8_t *data, size_t len, const ob3d_options *options, ob3d_doc **out, ob3d_error *err);
/* The same for the file at path (read whole; when it cannot be, an io-error
 * whose where is the path: "io-error at PATH: cannot read: SYSTEM WORDS"). */
OB3D_API int ob3d_decode_file(const char *path, const ob3d_options *options, ob3d_doc **out, ob3d_error *err);
/* Encode a document into out (appended); -1 and a bad-model *err when it cannot be written faithfully. */
OB3D_API int ob3d_encode(const ob3d_doc *doc, ob3d_buf *out, ob3d_error *err);
/* An empty document, for building one by hand with its arena. */
OB3D_API ob3d_doc *ob3d_doc_new(void);
OB3D_API void ob3d_doc_free(ob3d_doc *doc);
/* The settings of the document's PREF chunk (defaults without one). */
OB3D_API int ob3d_settings_of(const ob3d_doc *doc, ob3d_settings *out, ob3d_error *err);
/* The canonical OB3D-JSON text (docs/ob3d-json.md), appended to out. */
OB3D_API int ob3d_to_json(const ob3d_doc *doc, ob3d_buf *out);
/* Parse OB3D-JSON; bad-model errors name the JSON path. */
OB3D_API int ob3d_from_json(const uint8_t *text, size_t len, ob3d_doc **out, ob3d_error *err);
/* One chunk, or one record of a chunk of records, as its line of OB3D-JSON. */
OB3D_API int ob3d_chunk_to_json(const ob3d_chunk *chunk, ob3d_buf *out);
OB3D_API int ob3d_record_to_json(ob3d_chunk_kind kind, const void *record, ob3d_buf *out);

/* ------------------------------------------------------------ streaming decode */

/* What a stream gives, one at a time, in file order: each chunk, and after
 * a chunk of records each of its records.  Checks and errors are those of
 * strict ob3d_decode, met in the same order (R27); memory stays that of the
 * largest record or chunk without records, whatever the file's size. */
typedef enum ob3d_item_kind {
    OB3D_ITEM_CHUNK = 1,
    OB3D_ITEM_RECORD = 2
} ob3d_item_kind;

typedef struct ob3d_item {
    ob3d_item_kind kind;
    uint32_t chunk_index;       /* the chunk's place in the file */
    char id[4];                 /* the chunk's ID */
    ob3d_chunk_kind chunk_kind; /* OB3D_CHUNK_RAW for chunks the schema does not define */
    uint64_t offset;            /* chunk: its header's offset; record: its first byte's */
    uint32_t size;              /* chunk: its ckSize */
    uint32_t records;           /* chunk: the records that follow it (chunks of records) */
    const ob3d_chunk *chunk;    /* chunk: the whole chunk for chunks without records, else NULL */
    uint32_t index;             /* record: its index in its chunk */
    union {
        const void *any;
        const ob3d_macr_record *macr;
        const ob3d_sbas_record *sbas;
        const ob3d_trgb_record *trgb;
        const ob3d_vert_record *vert;
        const ob3d_edge_record *edge;
        const ob3d_spln_record *spln;
        const ob3d_prim_record *prim;
        const ob3d_hier_record *hier;
        const ob3d_attr_record *attr;
        const ob3d_txtr_record *txtr;
        const ob3d_obsv_record *obsv;
        const ob3d_disp_record *disp;
    } record; /* record: the record, by chunk kind */
} ob3d_item;

typedef struct ob3d_stream ob3d_stream;

/* Open a stream over src, which it owns from then on (closed with it, also
 * on failure).  Reads the FORM header, walks every chunk header and decodes
 * PREF before returning (R27). */
OB3D_API int ob3d_stream_open(ob3d_source *src, ob3d_stream **out, ob3d_error *err);
/* 1 and the next item, valid until the next call; 0 at the end; -1 and *err
 * (then again on every later call) for the file's first problem. */
OB3D_API int ob3d_stream_next(ob3d_stream *st, ob3d_item *item, ob3d_error *err);
/* The settings of the file's PREF chunk, defaults without one. */
OB3D_API const ob3d_settings *ob3d_stream_settings(const ob3d_stream *st);
/* The FORM's ckSize. */
OB3D_API uint64_t ob3d_stream_form_size(const ob3d_stream *st);
/* The whole stream as OB3D-JSON, the same text as ob3d_to_json of the
 * decoded document, written to sink in pieces as it is made. */
OB3D_API int ob3d_stream_to_json(ob3d_stream *st, const ob3d_sink *sink, ob3d_error *err);
OB3D_API void ob3d_stream_close(ob3d_stream *st);

/* ------------------------------------------------------------ streaming encode */

/* OB3D_UNKNOWN (ob3d_types.h): a size or count left for the writer to patch in. */
typedef struct ob3d_writer ob3d_writer;

/* Start a FORM on sink.  form_size is its ckSize, or OB3D_UNKNOWN to patch
 * it at the end; a sink that cannot seek needs every size declared.
 * settings size the floats (R4): NULL takes them from a PREF chunk written
 * first (defaults without one); a PREF written after other chunks must
 * agree with them. */
OB3D_API int ob3d_writer_open(const ob3d_sink *sink, uint64_t form_size, const ob3d_settings *settings, ob3d_writer **out,
                     ob3d_error *err);
/* A whole chunk of any kind. */
OB3D_API int ob3d_writer_chunk(ob3d_writer *w, const ob3d_chunk *chunk, ob3d_error *err);
/* Open a chunk of records of kind: count and size (its ckSize), or OB3D_UNKNOWN to patch them. */
OB3D_API int ob3d_writer_begin(ob3d_writer *w, ob3d_chunk_kind kind, uint64_t count, uint64_t size, ob3d_error *err);
/* One record of the open chunk: a pointer to that kind's record struct. */
OB3D_API int ob3d_writer_record(ob3d_writer *w, const void *record, ob3d_error *err);
/* Close the chunk of records: declared sizes and counts are checked, unknown ones patched. */
OB3D_API int ob3d_writer_end(ob3d_writer *w, ob3d_error *err);
/* Finish the FORM, give the last bytes to the sink and free the writer. */
OB3D_API int ob3d_writer_close(ob3d_writer *w, ob3d_error *err);

/* For sinks that cannot seek, the sizes beforehand: the settings of a PREF
 * chunk (NULL: defaults), a record's encoded size and a chunk's ckSize.  A
 * chunk of records' ckSize is 4 plus its records' sizes; the FORM's is 4
 * plus, for each chunk, 8 and its ckSize rounded up to even. */
OB3D_API int ob3d_settings_from_pref(const ob3d_pref_chunk *pref, ob3d_settings *out, ob3d_error *err);
OB3D_API int ob3d_record_size(ob3d_chunk_kind kind, const void *record, const ob3d_settings *s, uint64_t *size,
                     ob3d_error *err);
OB3D_API int ob3d_chunk_size(const ob3d_chunk *chunk, const ob3d_settings *s, uint64_t *size, ob3d_error *err);

/* ------------------------------------------------------------ zero-copy view */

/* A view reads a file where it lies, without copying or allocating:
 * ob3d_view_open checks every byte as ob3d_decode does (the same first
 * error: category, offset and message), and then chunks, records and tags
 * are visited in file order and their fields read straight from the bytes.
 * Arrays are ob3d_array_view / ob3d_floats_view (ob3d_types.h); texts and
 * CHARSTRING floats point into the file, which must outlive the view. */
typedef struct ob3d_view {
    const uint8_t *buf;
    size_t len;
    ob3d_settings settings; /* from the PREF chunk (R4, R6) */
    uint32_t chunk_count;
} ob3d_view;

/* The record state a tag's sizes depend on (R18), carried along a record's tags. */
typedef struct ob3d_view_state {
    uint32_t cols;
    uint32_t size;
    uint32_t prim_numpts;
    int has_prim_numpts;
    uint32_t spln_numpts;
    int has_spln_numpts;
} ob3d_view_state;

typedef struct ob3d_chunk_view {
    char id[4];
    ob3d_chunk_kind kind; /* OB3D_CHUNK_RAW: a chunk the schema does not define (R3) */
    const uint8_t *body;
    uint32_t size;
    uint32_t count; /* a chunk of records: how many */
    size_t offset;  /* of its header in the file */
} ob3d_chunk_view;

/* A record's tags not yet visited.  Visiting the last tag of a record tells
 * its cursor where the next record starts, so a cursor need not walk the
 * tags itself (it does when they were not all visited). */
typedef struct ob3d_tags_view {
    const uint8_t *at;
    uint32_t count;
    ob3d_view_state state;
    struct ob3d_record_cursor *cursor; /* the cursor that gave the record, or NULL */
    uint32_t record;                   /* that cursor's index after the record */
} ob3d_tags_view;

/* Where the next record of a chunk is: start it with ob3d_record_cursor_start()
 * (or zero all of it). */
typedef struct ob3d_record_cursor {
    const uint8_t *at; /* NULL: at the first record, or after `pending`'s tags */
    uint32_t index;
    ob3d_tags_view pending; /* the last record's tags, when they end it */
} ob3d_record_cursor;


struct ob3d_ob3d_name_view {
    ob3d_text name;
};

struct ob3d_ob3d_parent_view {
    uint32_t parent;
};

struct ob3d_ob3d_clone_view {
    uint32_t clone;
};

struct ob3d_ob3d_rel_surf_view {
    uint32_t relsurf;
};

struct ob3d_ob3d_time_stamp_view {
    ob3d_float timestamp;
};

struct ob3d_ob3d_cycle_view {
    ob3d_float start;
    ob3d_float length;
};

struct ob3d_ob3d_interpolation_view {
    ob3d_interpolation_flags status;
};

struct ob3d_ob3d_texture_view {
    uint32_t texture;
};

struct ob3d_ob3d_script_view {
    ob3d_text name;
};

struct ob3d_vert_position_view {
    ob3d_float position[3];
};

struct ob3d_vert_velocity_view {
    ob3d_float velocity[3];
};

struct ob3d_spln_basis_view {
    ob3d_sbas_basis_number_enum basisnum;
};

struct ob3d_spln_nurb_order_view {
    uint16_t order;
};

struct ob3d_spln_trim_surf_view {
    uint32_t trimsurf;
};

struct ob3d_spln_nurb_knots_view {
    ob3d_floats_view knots;
};

struct ob3d_spln_nurb_weights_view {
    ob3d_floats_view weights;
};

struct ob3d_prim_points_view {
    ob3d_array_view points;
};

struct ob3d_prim_poly_smoothing_view {
    ob3d_prim_poly_smoothing_enum smoothing;
};

struct ob3d_prim_surf_basis_view {
    ob3d_sbas_basis_number_enum ubasis;
    ob3d_sbas_basis_number_enum vbasis;
};

struct ob3d_prim_nurb_order_view {
    uint16_t uorder;
    uint16_t vorder;
};

struct ob3d_prim_contours_view {
    uint16_t ucon;
    uint16_t vcon;
};

struct ob3d_prim_nurb_knots_view {
    ob3d_floats_view uknots;
    ob3d_floats_view vknots;
};

struct ob3d_prim_nurb_weights_view {
    ob3d_floats_view weights;
};

struct ob3d_prim_texture_space_view {
    ob3d_float umin;
    ob3d_float vmin;
    ob3d_float umax;
    ob3d_float vmax;
};

struct ob3d_prim_prism_view {
    uint32_t hierindex;
};

struct ob3d_prim_surface_revolution_view {
    ob3d_prim_revolution_axis_enum axis;
    ob3d_float anglerev;
};

struct ob3d_prim_semi_infinite_space_view {
    ob3d_float vec_1[3];
    ob3d_float vec_2[3];
};

struct ob3d_prim_ri_sphere_view {
    ob3d_float radius;
    ob3d_float zmin;
    ob3d_float zmax;
    ob3d_float thetamax;
};

struct ob3d_prim_ri_cone_view {
    ob3d_float radius;
    ob3d_float height;
    ob3d_float thetamax;
};

struct ob3d_prim_ri_disk_view {
    ob3d_float radius;
    ob3d_float height;
    ob3d_float thetamax;
};

struct ob3d_prim_ri_cylinder_view {
    ob3d_float radius;
    ob3d_float zmin;
    ob3d_float zmax;
    ob3d_float thetamax;
};

struct ob3d_prim_hyperboloid_view {
    ob3d_float point_1[3];
    ob3d_float point_2[3];
    ob3d_float thetamax;
};

struct ob3d_prim_ri_paraboloid_view {
    ob3d_float radiusmax;
    ob3d_float zmin;
    ob3d_float zmax;
    ob3d_float thetamax;
};

struct ob3d_prim_ri_torus_view {
    ob3d_float majorrad;
    ob3d_float minorrad;
    ob3d_float phimin;
    ob3d_float phimax;
    ob3d_float thetamax;
};

struct ob3d_hier_type_view {
    ob3d_hier_type_enum type;
};

struct ob3d_hier_custom_type_name_view {
    ob3d_text name;
};

struct ob3d_hier_hier_status_view {
    ob3d_hier_status_flags status;
};

struct ob3d_hier_bounding_box_view {
    ob3d_float low[3];
    ob3d_float high[3];
};

struct ob3d_hier_lamp_type_view {
    ob3d_hier_lamp_type_enum lamptype;
};

struct ob3d_hier_size_view {
    ob3d_float size[3];
};

struct ob3d_hier_shear_view {
    ob3d_float shear[6];
};

struct ob3d_hier_local_origin_view {
    ob3d_float locorig[3];
};

struct ob3d_hier_velocity_view {
    ob3d_float velocity[3];
};

struct ob3d_hier_axes_view {
    ob3d_float axes[9];
};

struct ob3d_hier_ypr_angles_view {
    ob3d_float yprang[3];
};

struct ob3d_hier_xyz_angles_view {
    ob3d_float xyzang[3];
};

struct ob3d_hier_translate_view {
    ob3d_float trans[3];
};

struct ob3d_hier_rel_ypr_angles_view {
    ob3d_float yprang[3];
};

struct ob3d_hier_rel_xyz_angles_view {
    ob3d_float xyzang[3];
};

struct ob3d_obsv_observer_hierarchy_view {
    uint32_t index;
};

struct ob3d_obsv_target_hierarchy_view {
    uint32_t index;
};

struct ob3d_obsv_observer_view {
    ob3d_float observer[3];
};

struct ob3d_obsv_target_view {
    ob3d_float target[3];
};

struct ob3d_obsv_distance_view {
    ob3d_float distance[3];
};

struct ob3d_obsv_orientation_view {
    ob3d_float yprang[3];
};

struct ob3d_obsv_tilt_view {
    ob3d_float tilt;
};

struct ob3d_obsv_field_of_view_view {
    ob3d_float fieldofview;
};

struct ob3d_obsv_recording_medium_view {
    ob3d_float recwidth;
    ob3d_float recheight;
};

struct ob3d_obsv_focal_length_view {
    ob3d_float focal_length;
};

struct ob3d_obsv_aperture_view {
    ob3d_float aperture;
};

struct ob3d_obsv_stop_number_view {
    ob3d_float stopnum;
};

struct ob3d_obsv_shutter_speed_view {
    ob3d_float shutspeed;
};

struct ob3d_obsv_separation_view {
    ob3d_float separation;
};

struct ob3d_disp_window_parms_view {
    int16_t left;
    int16_t top;
    int16_t width;
    int16_t height;
};

struct ob3d_disp_view_status_view {
    ob3d_disp_view_status_flags viewstatus;
};

struct ob3d_disp_frame_rate_view {
    ob3d_float framerate;
};

struct ob3d_back_ground_texture_view {
    uint32_t texindex;
};

struct ob3d_back_sky_texture_view {
    uint32_t texindex;
};

struct ob3d_back_enviro_texture_view {
    uint32_t texindex;
};

struct ob3d_attr_colour_size_view {
    uint16_t cols;
};

struct ob3d_attr_diffuse_view {
    ob3d_floats_view diffuse;
};

struct ob3d_attr_reflect_view {
    ob3d_floats_view reflect;
};

struct ob3d_attr_transmit_view {
    ob3d_floats_view transmit;
};

struct ob3d_attr_ambient_view {
    ob3d_floats_view ambient;
};

struct ob3d_attr_illumin_view {
    ob3d_floats_view illumin;
};

struct ob3d_attr_opacity_view {
    ob3d_float opacity;
};

struct ob3d_attr_index_refract_view {
    ob3d_floats_view indexref;
};

struct ob3d_attr_spec_high_light_view {
    ob3d_float specularpercent;
    ob3d_float roughness;
};

struct ob3d_attr_phong_high_light_view {
    ob3d_float phongpercent;
    ob3d_float phongsize;
};

struct ob3d_attr_highlight_colour_view {
    ob3d_floats_view highlight;
};

struct ob3d_attr_light_intensity_view {
    ob3d_float intensity;
};

struct ob3d_attr_light_direction_view {
    ob3d_float dir[3];
};

struct ob3d_attr_cone_light_view {
    ob3d_float coneangle;
    ob3d_float conedeltaangle;
    ob3d_float beamdistrib;
};

struct ob3d_attr_area_light_view {
    uint16_t width;
    uint16_t height;
};

struct ob3d_attr_fog_view {
    ob3d_floats_view col;
    ob3d_float mindist;
};

struct ob3d_attr_depth_cue_view {
    ob3d_floats_view col;
    ob3d_float mindist;
    ob3d_float maxdist;
};

struct ob3d_attr_environ_illumin_view {
    ob3d_floats_view illum;
};

struct ob3d_attr_env_index_refract_view {
    ob3d_float index;
};

struct ob3d_txtr_default_view {
    uint32_t attindex;
};

struct ob3d_txtr_render_type_view {
    ob3d_txtr_render_type_flags rendertype;
};

struct ob3d_txtr_space_view {
    uint16_t size;
};

struct ob3d_txtr_bounding_box_view {
    ob3d_floats_view low;
    ob3d_floats_view high;
};

struct ob3d_txtr_center_view {
    ob3d_floats_view cen;
};

struct ob3d_txtr_bit_map_view {
    ob3d_text name;
    uint16_t channel;
};

struct ob3d_txtr_checker_view {
    ob3d_floats_view scale;
    uint32_t att[2];
};

struct ob3d_txtr_gradient_view {
    ob3d_array_view att;
};

struct ob3d_txtr_brick_view {
    ob3d_float mortscale;
    ob3d_floats_view scale;
    uint32_t attindex[2];
};

struct ob3d_txtr_wood_view {
    ob3d_float ringscale;
    uint32_t lightcolour;
    uint32_t darkcolour;
};

struct ob3d_txtr_wave_view {
    int16_t displacement;
    ob3d_float phase;
    ob3d_float amplitude;
    ob3d_float wavelength;
    ob3d_float damping;
};

struct ob3d_txtr_bump_map_view {
    ob3d_float minheight;
    ob3d_float maxheight;
};

/* A tag as ob3d_view_tag gives it: its value, and its fields in the union
 * member of its tag (none for a tag without fields). */
typedef struct ob3d_tag_view {
    uint32_t id;
    const uint8_t *body; /* its fields, after its value */
    ob3d_view_state state; /* the record state before it */
    union {
        int none;
        struct ob3d_ob3d_name_view ob3d_name;
        struct ob3d_ob3d_parent_view ob3d_parent;
        struct ob3d_ob3d_clone_view ob3d_clone;
        struct ob3d_ob3d_rel_surf_view ob3d_rel_surf;
        struct ob3d_ob3d_time_stamp_view ob3d_time_stamp;
        struct ob3d_ob3d_cycle_view ob3d_cycle;
        struct ob3d_ob3d_interpolation_view ob3d_interpolation;
        struct ob3d_ob3d_texture_view ob3d_texture;
        struct ob3d_ob3d_script_view ob3d_script;
        struct ob3d_vert_position_view vert_position;
        struct ob3d_vert_velocity_view vert_velocity;
        struct ob3d_spln_basis_view spln_basis;
        struct ob3d_spln_nurb_order_view spln_nurb_order;
        struct ob3d_spln_trim_surf_view spln_trim_surf;
        struct ob3d_spln_nurb_knots_view spln_nurb_knots;
        struct ob3d_spln_nurb_weights_view spln_nurb_weights;
        struct ob3d_prim_points_view prim_points;
        struct ob3d_prim_poly_smoothing_view prim_poly_smoothing;
        struct ob3d_prim_surf_basis_view prim_surf_basis;
        struct ob3d_prim_nurb_order_view prim_nurb_order;
        struct ob3d_prim_contours_view prim_contours;
        struct ob3d_prim_nurb_knots_view prim_nurb_knots;
        struct ob3d_prim_nurb_weights_view prim_nurb_weights;
        struct ob3d_prim_texture_space_view prim_texture_space;
        struct ob3d_prim_prism_view prim_prism;
        struct ob3d_prim_surface_revolution_view prim_surface_revolution;
        struct ob3d_prim_semi_infinite_space_view prim_semi_infinite_space;
        struct ob3d_prim_ri_sphere_view prim_ri_sphere;
        struct ob3d_prim_ri_cone_view prim_ri_cone;
        struct ob3d_prim_ri_disk_view prim_ri_disk;
        struct ob3d_prim_ri_cylinder_view prim_ri_cylinder;
        struct ob3d_prim_hyperboloid_view prim_hyperboloid;
        struct ob3d_prim_ri_paraboloid_view prim_ri_paraboloid;
        struct ob3d_prim_ri_torus_view prim_ri_torus;
        struct ob3d_hier_type_view hier_type;
        struct ob3d_hier_custom_type_name_view hier_custom_type_name;
        struct ob3d_hier_hier_status_view hier_hier_status;
        struct ob3d_hier_bounding_box_view hier_bounding_box;
        struct ob3d_hier_lamp_type_view hier_lamp_type;
        struct ob3d_hier_size_view hier_size;
        struct ob3d_hier_shear_view hier_shear;
        struct ob3d_hier_local_origin_view hier_local_origin;
        struct ob3d_hier_velocity_view hier_velocity;
        struct ob3d_hier_axes_view hier_axes;
        struct ob3d_hier_ypr_angles_view hier_ypr_angles;
        struct ob3d_hier_xyz_angles_view hier_xyz_angles;
        struct ob3d_hier_translate_view hier_translate;
        struct ob3d_hier_rel_ypr_angles_view hier_rel_ypr_angles;
        struct ob3d_hier_rel_xyz_angles_view hier_rel_xyz_angles;
        struct ob3d_obsv_observer_hierarchy_view obsv_observer_hierarchy;
        struct ob3d_obsv_target_hierarchy_view obsv_target_hierarchy;
        struct ob3d_obsv_observer_view obsv_observer;
        struct ob3d_obsv_target_view obsv_target;
        struct ob3d_obsv_distance_view obsv_distance;
        struct ob3d_obsv_orientation_view obsv_orientation;
        struct ob3d_obsv_tilt_view obsv_tilt;
        struct ob3d_obsv_field_of_view_view obsv_field_of_view;
        struct ob3d_obsv_recording_medium_view obsv_recording_medium;
        struct ob3d_obsv_focal_length_view obsv_focal_length;
        struct ob3d_obsv_aperture_view obsv_aperture;
        struct ob3d_obsv_stop_number_view obsv_stop_number;
        struct ob3d_obsv_shutter_speed_view obsv_shutter_speed;
        struct ob3d_obsv_separation_view obsv_separation;
        struct ob3d_disp_window_parms_view disp_window_parms;
        struct ob3d_disp_view_status_view disp_view_status;
        struct ob3d_disp_frame_rate_view disp_frame_rate;
        struct ob3d_back_ground_texture_view back_ground_texture;
        struct ob3d_back_sky_texture_view back_sky_texture;
        struct ob3d_back_enviro_texture_view back_enviro_texture;
        struct ob3d_attr_colour_size_view attr_colour_size;
        struct ob3d_attr_diffuse_view attr_diffuse;
        struct ob3d_attr_reflect_view attr_reflect;
        struct ob3d_attr_transmit_view attr_transmit;
        struct ob3d_attr_ambient_view attr_ambient;
        struct ob3d_attr_illumin_view attr_illumin;
        struct ob3d_attr_opacity_view attr_opacity;
        struct ob3d_attr_index_refract_view attr_index_refract;
        struct ob3d_attr_spec_high_light_view attr_spec_high_light;
        struct ob3d_attr_phong_high_light_view attr_phong_high_light;
        struct ob3d_attr_highlight_colour_view attr_highlight_colour;
        struct ob3d_attr_light_intensity_view attr_light_intensity;
        struct ob3d_attr_light_direction_view attr_light_direction;
        struct ob3d_attr_cone_light_view attr_cone_light;
        struct ob3d_attr_area_light_view attr_area_light;
        struct ob3d_attr_fog_view attr_fog;
        struct ob3d_attr_depth_cue_view attr_depth_cue;
        struct ob3d_attr_environ_illumin_view attr_environ_illumin;
        struct ob3d_attr_env_index_refract_view attr_env_index_refract;
        struct ob3d_txtr_default_view txtr_default;
        struct ob3d_txtr_render_type_view txtr_render_type;
        struct ob3d_txtr_space_view txtr_space;
        struct ob3d_txtr_bounding_box_view txtr_bounding_box;
        struct ob3d_txtr_center_view txtr_center;
        struct ob3d_txtr_bit_map_view txtr_bit_map;
        struct ob3d_txtr_checker_view txtr_checker;
        struct ob3d_txtr_gradient_view txtr_gradient;
        struct ob3d_txtr_brick_view txtr_brick;
        struct ob3d_txtr_wood_view txtr_wood;
        struct ob3d_txtr_wave_view txtr_wave;
        struct ob3d_txtr_bump_map_view txtr_bump_map;
    } u;
} ob3d_tag_view;

typedef struct ob3d_pref_chunk_view {
    ob3d_text prefs;
} ob3d_pref_chunk_view;

typedef struct ob3d_macr_record_view {
    ob3d_text name;
    ob3d_text macro;
} ob3d_macr_record_view;

typedef struct ob3d_sbas_record_view {
    ob3d_sbas_basis_number_enum basisnum;
    uint16_t step;
    ob3d_float basis[16];
} ob3d_sbas_record_view;

typedef struct ob3d_trgb_record_view {
    ob3d_floats_view to_rgb;
} ob3d_trgb_record_view;

typedef struct ob3d_vert_record_view {
    ob3d_tags_view tags;
} ob3d_vert_record_view;

typedef struct ob3d_edge_record_view {
    uint32_t points[2];
    ob3d_tags_view tags;
} ob3d_edge_record_view;

typedef struct ob3d_spln_record_view {
    ob3d_array_view points;
    ob3d_tags_view tags;
} ob3d_spln_record_view;

typedef struct ob3d_prim_record_view {
    ob3d_tags_view tags;
} ob3d_prim_record_view;

typedef struct ob3d_hier_record_view {
    ob3d_tags_view tags;
} ob3d_hier_record_view;

typedef struct ob3d_attr_record_view {
    ob3d_tags_view tags;
} ob3d_attr_record_view;

typedef struct ob3d_txtr_record_view {
    ob3d_text name;
    ob3d_tags_view tags;
} ob3d_txtr_record_view;

typedef struct ob3d_back_chunk_view {
    ob3d_tags_view tags;
} ob3d_back_chunk_view;

typedef struct ob3d_obsv_record_view {
    ob3d_tags_view tags;
} ob3d_obsv_record_view;

typedef struct ob3d_disp_record_view {
    ob3d_tags_view tags;
} ob3d_disp_record_view;

/* A cursor at a chunk's first record. */
OB3D_API ob3d_record_cursor ob3d_record_cursor_start(void);
/* Check the whole file; 0 and *out ready, or -1 and err as ob3d_decode's. */
OB3D_API int ob3d_view_open(const uint8_t *buf, size_t len, ob3d_view *out, ob3d_error *err);
/* The chunk at *cursor (start it at 0), moving the cursor on: 1, or 0 after the last. */
OB3D_API int ob3d_view_chunk(const ob3d_view *v, size_t *cursor, ob3d_chunk_view *out);
/* The fields of a PREF chunk: 0, or -1 when c is another chunk. */
OB3D_API int ob3d_view_pref_chunk(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_pref_chunk_view *out);
/* The next MACR record of c: 1, or 0 after the last (or when c is another chunk). */
OB3D_API int ob3d_view_macr_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_macr_record_view *out);
/* The next SBAS record of c: 1, or 0 after the last (or when c is another chunk). */
OB3D_API int ob3d_view_sbas_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_sbas_record_view *out);
/* The next TRGB record of c: 1, or 0 after the last (or when c is another chunk). */
OB3D_API int ob3d_view_trgb_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_trgb_record_view *out);
/* The next VERT record of c: 1, or 0 after the last (or when c is another chunk). */
OB3D_API int ob3d_view_vert_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_vert_record_view *out);
/* The next EDGE record of c: 1, or 0 after the last (or when c is another chunk). */
OB3D_API int ob3d_view_edge_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_edge_record_view *out);
/* The next SPLN record of c: 1, or 0 after the last (or when c is another chunk). */
OB3D_API int ob3d_view_spln_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_spln_record_view *out);
/* The next PRIM record of c: 1, or 0 after the last (or when c is another chunk). */
OB3D_API int ob3d_view_prim_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_prim_record_view *out);
/* The next HIER record of c: 1, or 0 after the last (or when c is another chunk). */
OB3D_API int ob3d_view_hier_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_hier_record_view *out);
/* The next ATTR record of c: 1, or 0 after the last (or when c is another chunk). */
OB3D_API int ob3d_view_attr_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_attr_record_view *out);
/* The next TXTR record of c: 1, or 0 after the last (or when c is another chunk). */
OB3D_API int ob3d_view_txtr_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_txtr_record_view *out);
/* The fields of a BACK chunk: 0, or -1 when c is another chunk. */
OB3D_API int ob3d_view_back_chunk(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_back_chunk_view *out);
/* The next OBSV record of c: 1, or 0 after the last (or when c is another chunk). */
OB3D_API int ob3d_view_obsv_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_obsv_record_view *out);
/* The next DISP record of c: 1, or 0 after the last (or when c is another chunk). */
OB3D_API int ob3d_view_disp_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_disp_record_view *out);
/* The next tag of a record: 1, or 0 after the last. */
OB3D_API int ob3d_view_tag(const ob3d_view *v, ob3d_tags_view *tags, ob3d_tag_view *out);
/* A tag's fields: 0, or -1 when t is another tag. */
OB3D_API int ob3d_view_ob3d_name(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_name_view *out);
OB3D_API int ob3d_view_ob3d_parent(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_parent_view *out);
OB3D_API int ob3d_view_ob3d_clone(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_clone_view *out);
OB3D_API int ob3d_view_ob3d_rel_surf(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_rel_surf_view *out);
OB3D_API int ob3d_view_ob3d_time_stamp(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_time_stamp_view *out);
OB3D_API int ob3d_view_ob3d_cycle(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_cycle_view *out);
OB3D_API int ob3d_view_ob3d_interpolation(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_interpolation_view *out);
OB3D_API int ob3d_view_ob3d_texture(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_texture_view *out);
OB3D_API int ob3d_view_ob3d_script(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_script_view *out);
OB3D_API int ob3d_view_vert_position(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_vert_position_view *out);
OB3D_API int ob3d_view_vert_velocity(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_vert_velocity_view *out);
OB3D_API int ob3d_view_spln_basis(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_spln_basis_view *out);
OB3D_API int ob3d_view_spln_nurb_order(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_spln_nurb_order_view *out);
OB3D_API int ob3d_view_spln_trim_surf(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_spln_trim_surf_view *out);
OB3D_API int ob3d_view_spln_nurb_knots(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_spln_nurb_knots_view *out);
OB3D_API int ob3d_view_spln_nurb_weights(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_spln_nurb_weights_view *out);
OB3D_API int ob3d_view_prim_points(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_points_view *out);
OB3D_API int ob3d_view_prim_poly_smoothing(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_poly_smoothing_view *out);
OB3D_API int ob3d_view_prim_surf_basis(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_surf_basis_view *out);
OB3D_API int ob3d_view_prim_nurb_order(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_nurb_order_view *out);
OB3D_API int ob3d_view_prim_contours(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_contours_view *out);
OB3D_API int ob3d_view_prim_nurb_knots(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_nurb_knots_view *out);
OB3D_API int ob3d_view_prim_nurb_weights(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_nurb_weights_view *out);
OB3D_API int ob3d_view_prim_texture_space(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_texture_space_view *out);
OB3D_API int ob3d_view_prim_prism(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_prism_view *out);
OB3D_API int ob3d_view_prim_surface_revolution(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_surface_revolution_view *out);
OB3D_API int ob3d_view_prim_semi_infinite_space(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_semi_infinite_space_view *out);
OB3D_API int ob3d_view_prim_ri_sphere(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_ri_sphere_view *out);
OB3D_API int ob3d_view_prim_ri_cone(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_ri_cone_view *out);
OB3D_API int ob3d_view_prim_ri_disk(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_ri_disk_view *out);
OB3D_API int ob3d_view_prim_ri_cylinder(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_ri_cylinder_view *out);
OB3D_API int ob3d_view_prim_hyperboloid(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_hyperboloid_view *out);
OB3D_API int ob3d_view_prim_ri_paraboloid(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_ri_paraboloid_view *out);
OB3D_API int ob3d_view_prim_ri_torus(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_ri_torus_view *out);
OB3D_API int ob3d_view_hier_type(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_type_view *out);
OB3D_API int ob3d_view_hier_custom_type_name(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_custom_type_name_view *out);
OB3D_API int ob3d_view_hier_hier_status(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_hier_status_view *out);
OB3D_API int ob3d_view_hier_bounding_box(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_bounding_box_view *out);
OB3D_API int ob3d_view_hier_lamp_type(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_lamp_type_view *out);
OB3D_API int ob3d_view_hier_size(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_size_view *out);
OB3D_API int ob3d_view_hier_shear(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_shear_view *out);
OB3D_API int ob3d_view_hier_local_origin(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_local_origin_view *out);
OB3D_API int ob3d_view_hier_velocity(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_velocity_view *out);
OB3D_API int ob3d_view_hier_axes(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_axes_view *out);
OB3D_API int ob3d_view_hier_ypr_angles(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_ypr_angles_view *out);
OB3D_API int ob3d_view_hier_xyz_angles(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_xyz_angles_view *out);
OB3D_API int ob3d_view_hier_translate(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_translate_view *out);
OB3D_API int ob3d_view_hier_rel_ypr_angles(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_rel_ypr_angles_view *out);
OB3D_API int ob3d_view_hier_rel_xyz_angles(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_rel_xyz_angles_view *out);
OB3D_API int ob3d_view_obsv_observer_hierarchy(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_observer_hierarchy_view *out);
OB3D_API int ob3d_view_obsv_target_hierarchy(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_target_hierarchy_view *out);
OB3D_API int ob3d_view_obsv_observer(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_observer_view *out);
OB3D_API int ob3d_view_obsv_target(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_target_view *out);
OB3D_API int ob3d_view_obsv_distance(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_distance_view *out);
OB3D_API int ob3d_view_obsv_orientation(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_orientation_view *out);
OB3D_API int ob3d_view_obsv_tilt(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_tilt_view *out);
OB3D_API int ob3d_view_obsv_field_of_view(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_field_of_view_view *out);
OB3D_API int ob3d_view_obsv_recording_medium(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_recording_medium_view *out);
OB3D_API int ob3d_view_obsv_focal_length(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_focal_length_view *out);
OB3D_API int ob3d_view_obsv_aperture(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_aperture_view *out);
OB3D_API int ob3d_view_obsv_stop_number(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_stop_number_view *out);
OB3D_API int ob3d_view_obsv_shutter_speed(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_shutter_speed_view *out);
OB3D_API int ob3d_view_obsv_separation(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_separation_view *out);
OB3D_API int ob3d_view_disp_window_parms(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_disp_window_parms_view *out);
OB3D_API int ob3d_view_disp_view_status(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_disp_view_status_view *out);
OB3D_API int ob3d_view_disp_frame_rate(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_disp_frame_rate_view *out);
OB3D_API int ob3d_view_back_ground_texture(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_back_ground_texture_view *out);
OB3D_API int ob3d_view_back_sky_texture(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_back_sky_texture_view *out);
OB3D_API int ob3d_view_back_enviro_texture(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_back_enviro_texture_view *out);
OB3D_API int ob3d_view_attr_colour_size(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_colour_size_view *out);
OB3D_API int ob3d_view_attr_diffuse(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_diffuse_view *out);
OB3D_API int ob3d_view_attr_reflect(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_reflect_view *out);
OB3D_API int ob3d_view_attr_transmit(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_transmit_view *out);
OB3D_API int ob3d_view_attr_ambient(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_ambient_view *out);
OB3D_API int ob3d_view_attr_illumin(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_illumin_view *out);
OB3D_API int ob3d_view_attr_opacity(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_opacity_view *out);
OB3D_API int ob3d_view_attr_index_refract(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_index_refract_view *out);
OB3D_API int ob3d_view_attr_spec_high_light(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_spec_high_light_view *out);
OB3D_API int ob3d_view_attr_phong_high_light(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_phong_high_light_view *out);
OB3D_API int ob3d_view_attr_highlight_colour(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_highlight_colour_view *out);
OB3D_API int ob3d_view_attr_light_intensity(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_light_intensity_view *out);
OB3D_API int ob3d_view_attr_light_direction(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_light_direction_view *out);
OB3D_API int ob3d_view_attr_cone_light(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_cone_light_view *out);
OB3D_API int ob3d_view_attr_area_light(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_area_light_view *out);
OB3D_API int ob3d_view_attr_fog(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_fog_view *out);
OB3D_API int ob3d_view_attr_depth_cue(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_depth_cue_view *out);
OB3D_API int ob3d_view_attr_environ_illumin(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_environ_illumin_view *out);
OB3D_API int ob3d_view_attr_env_index_refract(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_env_index_refract_view *out);
OB3D_API int ob3d_view_txtr_default(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_default_view *out);
OB3D_API int ob3d_view_txtr_render_type(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_render_type_view *out);
OB3D_API int ob3d_view_txtr_space(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_space_view *out);
OB3D_API int ob3d_view_txtr_bounding_box(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_bounding_box_view *out);
OB3D_API int ob3d_view_txtr_center(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_center_view *out);
OB3D_API int ob3d_view_txtr_bit_map(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_bit_map_view *out);
OB3D_API int ob3d_view_txtr_checker(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_checker_view *out);
OB3D_API int ob3d_view_txtr_gradient(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_gradient_view *out);
OB3D_API int ob3d_view_txtr_brick(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_brick_view *out);
OB3D_API int ob3d_view_txtr_wood(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_wood_view *out);
OB3D_API int ob3d_view_txtr_wave(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_wave_view *out);
OB3D_API int ob3d_view_txtr_bump_map(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_bump_map_view *out);
/* A digest of every value of a file, in order, read through a view or from
 * a decoded document: the same file gives the same digest both ways. */
OB3D_API uint64_t ob3d_view_digest(const ob3d_view *v);
OB3D_API uint64_t ob3d_doc_digest(const ob3d_doc *doc);

/* ------------------------------------------------------------ validation */

/* One meaning-level finding (docs/validate.md): a rule a file breaks and
 * still decodes, such as an index past its chunk's records (R22). */
typedef struct ob3d_finding {
    const char *severity; /* "error" or "warning" */
    const char *rule;     /* an erratum id and a short name: "R22 index" */
    uint64_t offset;      /* of the tag, record or chunk it concerns */
    char *path;           /* its OB3D-JSON pointer: "/chunks/3/records/0/tags/1/parent" */
    char *message;
} ob3d_finding;

typedef struct ob3d_findings {
    size_t count;
    ob3d_finding *items; /* sorted by offset */
} ob3d_findings;

/* The findings of a decoded document, as every codec reports them; 0, or
 * nonzero with err set (out of memory). Free them with ob3d_findings_free. */
OB3D_API int ob3d_validate(const ob3d_doc *doc, ob3d_findings *out, ob3d_error *err);
OB3D_API void ob3d_findings_free(ob3d_findings *findings);
/* A finding's line: "error R22 index at offset 120: /chunks/2/...: message". */
OB3D_API int ob3d_finding_line(const ob3d_finding *finding, ob3d_buf *out);
/* Every finding's line, each ending in a newline, appended to out. */
OB3D_API int ob3d_findings_text(const ob3d_findings *findings, ob3d_buf *out);

#ifdef __cplusplus
}
#endif
#endif
