# Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
meta:
  id: ob3d
  title: FORM OB3D IFF 3-D Object Format
  file-extension: ob3d
  license: MIT
  ks-version: '0.10'
  endian: be
  encoding: ISO-8859-1
doc: |
  FORM OB3D IFF 3-D Object Format (schema 1.41), as read by the reference toolkit ob3d; every field's
  doc gives the schema's meaning, and the errata (R1..) are the toolkit's readings of the source.

  What this description cannot carry:
  - Errors: a Kaitai parser stops with its own exception (end of stream, a failed `valid`); it has none of the toolkit's error categories, offsets or messages (R25).
  - PREF: names and values are matched as written, in capitals without blanks (the toolkit also accepts any case and trims blanks, R31).
  - Float values: IEEEEXTENDED is read as its three raw parts, CHARSTRING as its text, and the integer variants as n (the value is n / TIMEBASE or n / ATTBASE); a NaN read through the Python runtime's f4 may lose its payload.
  - Record state that cannot be known (a SPLN_NURBWeights outside SPLN, a PRIM_NURBWeights with no PRIM_Points before it) fails a `valid` check instead of the toolkit's count-mismatch.
  - Meaning-level rules (R19, R22, R23: tag lists, index targets, presence and order) are validation, not parsing, and are left to `ob3d validate`.
seq:
- id: form_id
  contents: FORM
- id: len_form
  type: u4
- id: body
  type: form_body
  size: len_form
- id: after_form
  size-eos: true
  valid:
    expr: _.size == 0
  doc: nothing may follow the FORM, not even a pad byte (R1)
- id: one_pref
  size: 0
  valid:
    expr: settings.pref_count <= 1
  doc: at most one PREF chunk (R4)
instances:
  settings:
    pos: 12
    size: len_form - 4
    type: chunk_scan
  coorfloat_variant:
    value: 'settings.pref_at < 0 ? 1 : settings.chunks[settings.pref_at].body.as<pref_chunk>.pref_lines.coorfloat_variant'
    doc: 'which variant COORFLOAT selects (R6): the code of enum float_variant'
  timefloat_variant:
    value: 'settings.pref_at < 0 ? 1 : settings.chunks[settings.pref_at].body.as<pref_chunk>.pref_lines.timefloat_variant'
    doc: 'which variant TIMEFLOAT selects (R6): the code of enum float_variant'
  attfloat_variant:
    value: 'settings.pref_at < 0 ? 1 : settings.chunks[settings.pref_at].body.as<pref_chunk>.pref_lines.attfloat_variant'
    doc: 'which variant ATTFLOAT selects (R6): the code of enum float_variant'
  float_variant:
    value: 'settings.pref_at < 0 ? 1 : settings.chunks[settings.pref_at].body.as<pref_chunk>.pref_lines.float_variant'
    doc: 'which variant FLOAT selects (R6): the code of enum float_variant'
types:
  form_body:
    seq:
    - id: form_type
      contents: OB3D
    - id: chunks
      type: chunk
      repeat: eos
  chunk:
    doc: 'One IFF chunk (R1): an ID, its size, its bytes and a pad byte when the size is odd; chunks the
      schema does not define stay bytes (R3).'
    seq:
    - id: id
      type: str
      size: 4
    - id: len_body
      type: u4
    - id: body
      size: len_body
      type:
        switch-on: id
        cases:
          '"PREF"': pref_chunk
          '"MACR"': macr_chunk
          '"SBAS"': sbas_chunk
          '"TRGB"': trgb_chunk
          '"VERT"': vert_chunk
          '"EDGE"': edge_chunk
          '"SPLN"': spln_chunk
          '"PRIM"': prim_chunk
          '"HIER"': hier_chunk
          '"ATTR"': attr_chunk
          '"TXTR"': txtr_chunk
          '"BACK"': back_chunk
          '"OBSV"': obsv_chunk
          '"DISP"': disp_chunk
    - id: pad
      size: len_body % 2
  chunk_scan:
    doc: The chunk headers alone, read ahead for the PREF chunk, which governs the whole FORM (R4).
    seq:
    - id: chunks
      type: chunk_header(_index)
      repeat: eos
    instances:
      pref_at:
        value: 'chunks.size == 0 ? -1 : chunks.last.pref_at'
        doc: the PREF chunk's index, or -1
      pref_count:
        value: 'chunks.size == 0 ? 0 : chunks.last.pref_count'
  chunk_header:
    params:
    - id: idx
      type: s4
    seq:
    - id: id
      type: str
      size: 4
    - id: len_body
      type: u4
    - id: body
      size: len_body
      type:
        switch-on: id
        cases:
          '"PREF"': pref_chunk
    - id: pad
      size: len_body % 2
    instances:
      pref_at:
        value: 'id == "PREF" ? idx : idx == 0 ? -1 : _parent.chunks[idx - 1].pref_at.as<s4>'
      pref_count:
        value: '(id == "PREF" ? 1 : 0) + (idx == 0 ? 0 : _parent.chunks[idx - 1].pref_count.as<s4>)'
  pref_chunk:
    doc: Preferences for the reader code as well as any program preferences. "The character array Prefs
      consists of lines of ASCII text terminated by newlines (\n). The NumLines field tells you how many
      lines in case you want to read it in a line at a time."
    seq:
    - id: preflines
      type: u2
      doc: number of lines in Prefs (R12)
    - id: prefsize
      type: u4
      doc: number of bytes in Prefs
    - id: prefs
      type: lined_text
      size: prefsize
      doc: lines of text, each `variable=value(s)` ending in a newline (R9, R12)
    - id: prefs_lines_counted
      size: 0
      valid:
        expr: preflines == prefs.lines.size
      doc: preflines is the number of lines of Prefs (R12)
    - id: variants_known
      size: 0
      valid:
        expr: pref_lines.coorfloat_variant != 0 and pref_lines.timefloat_variant != 0 and pref_lines.attfloat_variant
          != 0 and pref_lines.float_variant != 0
      doc: every float kind's value is one of its kind's variants (R6),
    - id: leftover
      size-eos: true
      valid:
        expr: _.size == 0
      doc: nothing may follow the last record (R13)
    instances:
      pref_lines:
        pos: 6
        size: prefsize
        type: pref_text
  macr_chunk:
    doc: Stores ASCII macros such as AREXX macros or scripts. "The character array Macro consists of lines
      of ASCII text terminated by newlines (\n). The field maclines tells you how many lines of text are
      in the macro in case you want to read it one line at a time."
    seq:
    - id: num_macros
      type: u4
    - id: records
      type: macr_record
      repeat: expr
      repeat-expr: num_macros
    - id: leftover
      size-eos: true
      valid:
        expr: _.size == 0
      doc: nothing may follow the last record (R13)
  macr_record:
    seq:
    - id: namelen
      type: u2
      doc: length of name
    - id: name
      type: str
      size: namelen
      doc: name of macro (R9)
    - id: macsize
      type: u4
      doc: number of bytes in Macro
    - id: maclines
      type: u2
      doc: number of lines in Macro (R12)
    - id: macro
      type: lined_text
      size: macsize
      doc: lines of text ending in newlines (R9, R12)
    - id: macro_lines_counted
      size: 0
      valid:
        expr: maclines == macro.lines.size
      doc: maclines is the number of lines of Macro (R12)
  sbas_chunk:
    doc: Defines the basis matrix to convert the control points of the spline to coefficients for the
      cubic equation that describes the spline. "This chunk is only required if bicubic surfaces or splines
      are stored in the file. The step parameter dictates how to apply the basis matrix to splines which
      use more than 4 control points but are still cubic in nature."
    seq:
    - id: num_sba_ses
      type: u4
    - id: records
      type: sbas_record
      repeat: expr
      repeat-expr: num_sba_ses
    - id: leftover
      size-eos: true
      valid:
        expr: _.size == 0
      doc: nothing may follow the last record (R13)
  sbas_record:
    seq:
    - id: basisnum
      type: u2
      enum: sbas_basis_number_enum
      doc: basis number
    - id: step
      type: u2
      doc: point step
    - id: basis
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 16
      doc: basis matrix
  trgb_chunk:
    doc: '"This chunk is optional if all colour data is specified using the RGB colour model. For any
      other colour model, this chunk should be present in order to specify the number of components used
      for colours as well as the transformation matrix used to multiply the colours in the file to RGB."'
    seq:
    - id: num_trg_bs
      type: u4
    - id: records
      type: trgb_record
      repeat: expr
      repeat-expr: num_trg_bs
    - id: leftover
      size-eos: true
      valid:
        expr: _.size == 0
      doc: nothing may follow the last record (R13)
  trgb_record:
    seq:
    - id: num_colours
      type: u2
      doc: number of components in colour model
    - id: to_rgb
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      repeat: expr
      repeat-expr: num_colours * 3
      doc: 'transformation matrix: for each colour component, its factors for R, G and B (R14)'
  vert_chunk:
    doc: '"The VERT chunk stores all vertex information. This structure is now tag-based to allow for
      future expansion and flexibility."'
    seq:
    - id: num_ver_ts
      type: u4
    - id: records
      type: vert_record
      repeat: expr
      repeat-expr: num_ver_ts
    - id: leftover
      size-eos: true
      valid:
        expr: _.size == 0
      doc: nothing may follow the last record (R13)
  vert_record:
    seq:
    - id: num_tags
      type: u4
    - id: tags
      type: vert_tag(_index)
      repeat: expr
      repeat-expr: num_tags
  vert_tag:
    params:
    - id: idx
      type: s4
    seq:
    - id: tag
      type: u4
      enum: tag_id
      valid:
        in-enum: true
      doc: a tag the schema does not define leaves the rest of the record unreadable (R17)
    - id: body
      type:
        switch-on: tag
        cases:
          tag_id::ob3d_name: ob3d_name
          tag_id::ob3d_parent: ob3d_parent
          tag_id::ob3d_clone: ob3d_clone
          tag_id::ob3d_rel_surf: ob3d_rel_surf
          tag_id::ob3d_time_stamp: ob3d_time_stamp
          tag_id::ob3d_cycle: ob3d_cycle
          tag_id::ob3d_interpolation: ob3d_interpolation
          tag_id::ob3d_texture: ob3d_texture
          tag_id::ob3d_script: ob3d_script
          tag_id::vert_position: vert_position
          tag_id::vert_velocity: vert_velocity
          tag_id::spln_basis: spln_basis
          tag_id::spln_nurb_order: spln_nurb_order
          tag_id::spln_trim_surf: spln_trim_surf
          tag_id::spln_nurb_knots: spln_nurb_knots
          tag_id::spln_nurb_weights: spln_nurb_weights(-1)
          tag_id::prim_points: prim_points
          tag_id::prim_poly_smoothing: prim_poly_smoothing
          tag_id::prim_surf_basis: prim_surf_basis
          tag_id::prim_nurb_order: prim_nurb_order
          tag_id::prim_contours: prim_contours
          tag_id::prim_nurb_knots: prim_nurb_knots
          tag_id::prim_nurb_weights: prim_nurb_weights(prim_numpts_before)
          tag_id::prim_texture_space: prim_texture_space
          tag_id::prim_prism: prim_prism
          tag_id::prim_surface_revolution: prim_surface_revolution
          tag_id::prim_semi_infinite_space: prim_semi_infinite_space
          tag_id::prim_ri_sphere: prim_ri_sphere
          tag_id::prim_ri_cone: prim_ri_cone
          tag_id::prim_ri_disk: prim_ri_disk
          tag_id::prim_ri_cylinder: prim_ri_cylinder
          tag_id::prim_hyperboloid: prim_hyperboloid
          tag_id::prim_ri_paraboloid: prim_ri_paraboloid
          tag_id::prim_ri_torus: prim_ri_torus
          tag_id::hier_type: hier_type
          tag_id::hier_custom_type_name: hier_custom_type_name
          tag_id::hier_hier_status: hier_hier_status
          tag_id::hier_bounding_box: hier_bounding_box
          tag_id::hier_lamp_type: hier_lamp_type
          tag_id::hier_size: hier_size
          tag_id::hier_shear: hier_shear
          tag_id::hier_local_origin: hier_local_origin
          tag_id::hier_velocity: hier_velocity
          tag_id::hier_axes: hier_axes
          tag_id::hier_ypr_angles: hier_ypr_angles
          tag_id::hier_xyz_angles: hier_xyz_angles
          tag_id::hier_translate: hier_translate
          tag_id::hier_rel_ypr_angles: hier_rel_ypr_angles
          tag_id::hier_rel_xyz_angles: hier_rel_xyz_angles
          tag_id::obsv_observer_hierarchy: obsv_observer_hierarchy
          tag_id::obsv_target_hierarchy: obsv_target_hierarchy
          tag_id::obsv_observer: obsv_observer
          tag_id::obsv_target: obsv_target
          tag_id::obsv_distance: obsv_distance
          tag_id::obsv_orientation: obsv_orientation
          tag_id::obsv_tilt: obsv_tilt
          tag_id::obsv_field_of_view: obsv_field_of_view
          tag_id::obsv_recording_medium: obsv_recording_medium
          tag_id::obsv_focal_length: obsv_focal_length
          tag_id::obsv_aperture: obsv_aperture
          tag_id::obsv_stop_number: obsv_stop_number
          tag_id::obsv_shutter_speed: obsv_shutter_speed
          tag_id::obsv_separation: obsv_separation
          tag_id::disp_window_parms: disp_window_parms
          tag_id::disp_view_status: disp_view_status
          tag_id::disp_frame_rate: disp_frame_rate
          tag_id::back_ground_texture: back_ground_texture
          tag_id::back_sky_texture: back_sky_texture
          tag_id::back_enviro_texture: back_enviro_texture
          tag_id::attr_colour_size: attr_colour_size
          tag_id::attr_diffuse: attr_diffuse(cols_before)
          tag_id::attr_reflect: attr_reflect(cols_before)
          tag_id::attr_transmit: attr_transmit(cols_before)
          tag_id::attr_ambient: attr_ambient(cols_before)
          tag_id::attr_illumin: attr_illumin(cols_before)
          tag_id::attr_opacity: attr_opacity
          tag_id::attr_index_refract: attr_index_refract(cols_before)
          tag_id::attr_spec_high_light: attr_spec_high_light
          tag_id::attr_phong_high_light: attr_phong_high_light
          tag_id::attr_highlight_colour: attr_highlight_colour(cols_before)
          tag_id::attr_light_intensity: attr_light_intensity
          tag_id::attr_light_direction: attr_light_direction
          tag_id::attr_cone_light: attr_cone_light
          tag_id::attr_area_light: attr_area_light
          tag_id::attr_fog: attr_fog(cols_before)
          tag_id::attr_depth_cue: attr_depth_cue(cols_before)
          tag_id::attr_environ_illumin: attr_environ_illumin(cols_before)
          tag_id::attr_env_index_refract: attr_env_index_refract
          tag_id::txtr_default: txtr_default
          tag_id::txtr_render_type: txtr_render_type
          tag_id::txtr_space: txtr_space
          tag_id::txtr_bounding_box: txtr_bounding_box(size_before)
          tag_id::txtr_center: txtr_center(size_before)
          tag_id::txtr_bit_map: txtr_bit_map
          tag_id::txtr_checker: txtr_checker(size_before)
          tag_id::txtr_gradient: txtr_gradient(size_before)
          tag_id::txtr_brick: txtr_brick(size_before)
          tag_id::txtr_wood: txtr_wood
          tag_id::txtr_wave: txtr_wave
          tag_id::txtr_bump_map: txtr_bump_map
    instances:
      cols_after:
        value: 'tag == tag_id::attr_colour_size ? body.as<attr_colour_size>.cols : cols_before'
      cols_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].cols_after.as<s8>'
        doc: 'Number of colour components: the last ATTR_ColourSize before, else 3.'
      size_after:
        value: 'tag == tag_id::txtr_space ? body.as<txtr_space>.size : size_before'
      size_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].size_after.as<s8>'
        doc: 'Size of texture space: the last TXTR_Space before, else 3.'
      prim_numpts_after:
        value: 'tag == tag_id::prim_points ? body.as<prim_points>.numpts : prim_numpts_before'
      prim_numpts_before:
        value: 'idx == 0 ? -1 : _parent.tags[idx - 1].prim_numpts_after.as<s8>'
        doc: 'numpts of the last PRIM_Points before, else the size cannot be known. -1: not known.'
  edge_chunk:
    doc: '"The EDGE chunk stores all edges for programs that use a wireframe representation in their editors
      or renderers. Programs that do not require edges do not need to store this chunk in their files."'
    seq:
    - id: num_edg_es
      type: u4
    - id: records
      type: edge_record
      repeat: expr
      repeat-expr: num_edg_es
    - id: leftover
      size-eos: true
      valid:
        expr: _.size == 0
      doc: nothing may follow the last record (R13)
  edge_record:
    seq:
    - id: points
      type: u4
      repeat: expr
      repeat-expr: 2
      doc: index to two points of edge (R22)
    - id: num_tags
      type: u4
    - id: tags
      type: edge_tag(_index)
      repeat: expr
      repeat-expr: num_tags
      doc: hook for future tags
  edge_tag:
    params:
    - id: idx
      type: s4
    seq:
    - id: tag
      type: u4
      enum: tag_id
      valid:
        in-enum: true
      doc: a tag the schema does not define leaves the rest of the record unreadable (R17)
    - id: body
      type:
        switch-on: tag
        cases:
          tag_id::ob3d_name: ob3d_name
          tag_id::ob3d_parent: ob3d_parent
          tag_id::ob3d_clone: ob3d_clone
          tag_id::ob3d_rel_surf: ob3d_rel_surf
          tag_id::ob3d_time_stamp: ob3d_time_stamp
          tag_id::ob3d_cycle: ob3d_cycle
          tag_id::ob3d_interpolation: ob3d_interpolation
          tag_id::ob3d_texture: ob3d_texture
          tag_id::ob3d_script: ob3d_script
          tag_id::vert_position: vert_position
          tag_id::vert_velocity: vert_velocity
          tag_id::spln_basis: spln_basis
          tag_id::spln_nurb_order: spln_nurb_order
          tag_id::spln_trim_surf: spln_trim_surf
          tag_id::spln_nurb_knots: spln_nurb_knots
          tag_id::spln_nurb_weights: spln_nurb_weights(-1)
          tag_id::prim_points: prim_points
          tag_id::prim_poly_smoothing: prim_poly_smoothing
          tag_id::prim_surf_basis: prim_surf_basis
          tag_id::prim_nurb_order: prim_nurb_order
          tag_id::prim_contours: prim_contours
          tag_id::prim_nurb_knots: prim_nurb_knots
          tag_id::prim_nurb_weights: prim_nurb_weights(prim_numpts_before)
          tag_id::prim_texture_space: prim_texture_space
          tag_id::prim_prism: prim_prism
          tag_id::prim_surface_revolution: prim_surface_revolution
          tag_id::prim_semi_infinite_space: prim_semi_infinite_space
          tag_id::prim_ri_sphere: prim_ri_sphere
          tag_id::prim_ri_cone: prim_ri_cone
          tag_id::prim_ri_disk: prim_ri_disk
          tag_id::prim_ri_cylinder: prim_ri_cylinder
          tag_id::prim_hyperboloid: prim_hyperboloid
          tag_id::prim_ri_paraboloid: prim_ri_paraboloid
          tag_id::prim_ri_torus: prim_ri_torus
          tag_id::hier_type: hier_type
          tag_id::hier_custom_type_name: hier_custom_type_name
          tag_id::hier_hier_status: hier_hier_status
          tag_id::hier_bounding_box: hier_bounding_box
          tag_id::hier_lamp_type: hier_lamp_type
          tag_id::hier_size: hier_size
          tag_id::hier_shear: hier_shear
          tag_id::hier_local_origin: hier_local_origin
          tag_id::hier_velocity: hier_velocity
          tag_id::hier_axes: hier_axes
          tag_id::hier_ypr_angles: hier_ypr_angles
          tag_id::hier_xyz_angles: hier_xyz_angles
          tag_id::hier_translate: hier_translate
          tag_id::hier_rel_ypr_angles: hier_rel_ypr_angles
          tag_id::hier_rel_xyz_angles: hier_rel_xyz_angles
          tag_id::obsv_observer_hierarchy: obsv_observer_hierarchy
          tag_id::obsv_target_hierarchy: obsv_target_hierarchy
          tag_id::obsv_observer: obsv_observer
          tag_id::obsv_target: obsv_target
          tag_id::obsv_distance: obsv_distance
          tag_id::obsv_orientation: obsv_orientation
          tag_id::obsv_tilt: obsv_tilt
          tag_id::obsv_field_of_view: obsv_field_of_view
          tag_id::obsv_recording_medium: obsv_recording_medium
          tag_id::obsv_focal_length: obsv_focal_length
          tag_id::obsv_aperture: obsv_aperture
          tag_id::obsv_stop_number: obsv_stop_number
          tag_id::obsv_shutter_speed: obsv_shutter_speed
          tag_id::obsv_separation: obsv_separation
          tag_id::disp_window_parms: disp_window_parms
          tag_id::disp_view_status: disp_view_status
          tag_id::disp_frame_rate: disp_frame_rate
          tag_id::back_ground_texture: back_ground_texture
          tag_id::back_sky_texture: back_sky_texture
          tag_id::back_enviro_texture: back_enviro_texture
          tag_id::attr_colour_size: attr_colour_size
          tag_id::attr_diffuse: attr_diffuse(cols_before)
          tag_id::attr_reflect: attr_reflect(cols_before)
          tag_id::attr_transmit: attr_transmit(cols_before)
          tag_id::attr_ambient: attr_ambient(cols_before)
          tag_id::attr_illumin: attr_illumin(cols_before)
          tag_id::attr_opacity: attr_opacity
          tag_id::attr_index_refract: attr_index_refract(cols_before)
          tag_id::attr_spec_high_light: attr_spec_high_light
          tag_id::attr_phong_high_light: attr_phong_high_light
          tag_id::attr_highlight_colour: attr_highlight_colour(cols_before)
          tag_id::attr_light_intensity: attr_light_intensity
          tag_id::attr_light_direction: attr_light_direction
          tag_id::attr_cone_light: attr_cone_light
          tag_id::attr_area_light: attr_area_light
          tag_id::attr_fog: attr_fog(cols_before)
          tag_id::attr_depth_cue: attr_depth_cue(cols_before)
          tag_id::attr_environ_illumin: attr_environ_illumin(cols_before)
          tag_id::attr_env_index_refract: attr_env_index_refract
          tag_id::txtr_default: txtr_default
          tag_id::txtr_render_type: txtr_render_type
          tag_id::txtr_space: txtr_space
          tag_id::txtr_bounding_box: txtr_bounding_box(size_before)
          tag_id::txtr_center: txtr_center(size_before)
          tag_id::txtr_bit_map: txtr_bit_map
          tag_id::txtr_checker: txtr_checker(size_before)
          tag_id::txtr_gradient: txtr_gradient(size_before)
          tag_id::txtr_brick: txtr_brick(size_before)
          tag_id::txtr_wood: txtr_wood
          tag_id::txtr_wave: txtr_wave
          tag_id::txtr_bump_map: txtr_bump_map
    instances:
      cols_after:
        value: 'tag == tag_id::attr_colour_size ? body.as<attr_colour_size>.cols : cols_before'
      cols_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].cols_after.as<s8>'
        doc: 'Number of colour components: the last ATTR_ColourSize before, else 3.'
      size_after:
        value: 'tag == tag_id::txtr_space ? body.as<txtr_space>.size : size_before'
      size_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].size_after.as<s8>'
        doc: 'Size of texture space: the last TXTR_Space before, else 3.'
      prim_numpts_after:
        value: 'tag == tag_id::prim_points ? body.as<prim_points>.numpts : prim_numpts_before'
      prim_numpts_before:
        value: 'idx == 0 ? -1 : _parent.tags[idx - 1].prim_numpts_after.as<s8>'
        doc: 'numpts of the last PRIM_Points before, else the size cannot be known. -1: not known.'
  spln_chunk:
    doc: '"The SPLN chunk is used to store any spline information. By using various tags, any cubic spline
      or NURB (non-uniform rational B-spline) can be stored."'
    seq:
    - id: num_spl_ns
      type: u4
    - id: records
      type: spln_record
      repeat: expr
      repeat-expr: num_spl_ns
    - id: leftover
      size-eos: true
      valid:
        expr: _.size == 0
      doc: nothing may follow the last record (R13)
  spln_record:
    seq:
    - id: numpts
      type: u4
      doc: number of points
    - id: points
      type: u4
      repeat: expr
      repeat-expr: numpts
      doc: control pts indices (R22)
    - id: num_tags
      type: u4
    - id: tags
      type: spln_tag(_index)
      repeat: expr
      repeat-expr: num_tags
  spln_tag:
    params:
    - id: idx
      type: s4
    seq:
    - id: tag
      type: u4
      enum: tag_id
      valid:
        in-enum: true
      doc: a tag the schema does not define leaves the rest of the record unreadable (R17)
    - id: body
      type:
        switch-on: tag
        cases:
          tag_id::ob3d_name: ob3d_name
          tag_id::ob3d_parent: ob3d_parent
          tag_id::ob3d_clone: ob3d_clone
          tag_id::ob3d_rel_surf: ob3d_rel_surf
          tag_id::ob3d_time_stamp: ob3d_time_stamp
          tag_id::ob3d_cycle: ob3d_cycle
          tag_id::ob3d_interpolation: ob3d_interpolation
          tag_id::ob3d_texture: ob3d_texture
          tag_id::ob3d_script: ob3d_script
          tag_id::vert_position: vert_position
          tag_id::vert_velocity: vert_velocity
          tag_id::spln_basis: spln_basis
          tag_id::spln_nurb_order: spln_nurb_order
          tag_id::spln_trim_surf: spln_trim_surf
          tag_id::spln_nurb_knots: spln_nurb_knots
          tag_id::spln_nurb_weights: spln_nurb_weights(_parent.numpts)
          tag_id::prim_points: prim_points
          tag_id::prim_poly_smoothing: prim_poly_smoothing
          tag_id::prim_surf_basis: prim_surf_basis
          tag_id::prim_nurb_order: prim_nurb_order
          tag_id::prim_contours: prim_contours
          tag_id::prim_nurb_knots: prim_nurb_knots
          tag_id::prim_nurb_weights: prim_nurb_weights(prim_numpts_before)
          tag_id::prim_texture_space: prim_texture_space
          tag_id::prim_prism: prim_prism
          tag_id::prim_surface_revolution: prim_surface_revolution
          tag_id::prim_semi_infinite_space: prim_semi_infinite_space
          tag_id::prim_ri_sphere: prim_ri_sphere
          tag_id::prim_ri_cone: prim_ri_cone
          tag_id::prim_ri_disk: prim_ri_disk
          tag_id::prim_ri_cylinder: prim_ri_cylinder
          tag_id::prim_hyperboloid: prim_hyperboloid
          tag_id::prim_ri_paraboloid: prim_ri_paraboloid
          tag_id::prim_ri_torus: prim_ri_torus
          tag_id::hier_type: hier_type
          tag_id::hier_custom_type_name: hier_custom_type_name
          tag_id::hier_hier_status: hier_hier_status
          tag_id::hier_bounding_box: hier_bounding_box
          tag_id::hier_lamp_type: hier_lamp_type
          tag_id::hier_size: hier_size
          tag_id::hier_shear: hier_shear
          tag_id::hier_local_origin: hier_local_origin
          tag_id::hier_velocity: hier_velocity
          tag_id::hier_axes: hier_axes
          tag_id::hier_ypr_angles: hier_ypr_angles
          tag_id::hier_xyz_angles: hier_xyz_angles
          tag_id::hier_translate: hier_translate
          tag_id::hier_rel_ypr_angles: hier_rel_ypr_angles
          tag_id::hier_rel_xyz_angles: hier_rel_xyz_angles
          tag_id::obsv_observer_hierarchy: obsv_observer_hierarchy
          tag_id::obsv_target_hierarchy: obsv_target_hierarchy
          tag_id::obsv_observer: obsv_observer
          tag_id::obsv_target: obsv_target
          tag_id::obsv_distance: obsv_distance
          tag_id::obsv_orientation: obsv_orientation
          tag_id::obsv_tilt: obsv_tilt
          tag_id::obsv_field_of_view: obsv_field_of_view
          tag_id::obsv_recording_medium: obsv_recording_medium
          tag_id::obsv_focal_length: obsv_focal_length
          tag_id::obsv_aperture: obsv_aperture
          tag_id::obsv_stop_number: obsv_stop_number
          tag_id::obsv_shutter_speed: obsv_shutter_speed
          tag_id::obsv_separation: obsv_separation
          tag_id::disp_window_parms: disp_window_parms
          tag_id::disp_view_status: disp_view_status
          tag_id::disp_frame_rate: disp_frame_rate
          tag_id::back_ground_texture: back_ground_texture
          tag_id::back_sky_texture: back_sky_texture
          tag_id::back_enviro_texture: back_enviro_texture
          tag_id::attr_colour_size: attr_colour_size
          tag_id::attr_diffuse: attr_diffuse(cols_before)
          tag_id::attr_reflect: attr_reflect(cols_before)
          tag_id::attr_transmit: attr_transmit(cols_before)
          tag_id::attr_ambient: attr_ambient(cols_before)
          tag_id::attr_illumin: attr_illumin(cols_before)
          tag_id::attr_opacity: attr_opacity
          tag_id::attr_index_refract: attr_index_refract(cols_before)
          tag_id::attr_spec_high_light: attr_spec_high_light
          tag_id::attr_phong_high_light: attr_phong_high_light
          tag_id::attr_highlight_colour: attr_highlight_colour(cols_before)
          tag_id::attr_light_intensity: attr_light_intensity
          tag_id::attr_light_direction: attr_light_direction
          tag_id::attr_cone_light: attr_cone_light
          tag_id::attr_area_light: attr_area_light
          tag_id::attr_fog: attr_fog(cols_before)
          tag_id::attr_depth_cue: attr_depth_cue(cols_before)
          tag_id::attr_environ_illumin: attr_environ_illumin(cols_before)
          tag_id::attr_env_index_refract: attr_env_index_refract
          tag_id::txtr_default: txtr_default
          tag_id::txtr_render_type: txtr_render_type
          tag_id::txtr_space: txtr_space
          tag_id::txtr_bounding_box: txtr_bounding_box(size_before)
          tag_id::txtr_center: txtr_center(size_before)
          tag_id::txtr_bit_map: txtr_bit_map
          tag_id::txtr_checker: txtr_checker(size_before)
          tag_id::txtr_gradient: txtr_gradient(size_before)
          tag_id::txtr_brick: txtr_brick(size_before)
          tag_id::txtr_wood: txtr_wood
          tag_id::txtr_wave: txtr_wave
          tag_id::txtr_bump_map: txtr_bump_map
    instances:
      cols_after:
        value: 'tag == tag_id::attr_colour_size ? body.as<attr_colour_size>.cols : cols_before'
      cols_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].cols_after.as<s8>'
        doc: 'Number of colour components: the last ATTR_ColourSize before, else 3.'
      size_after:
        value: 'tag == tag_id::txtr_space ? body.as<txtr_space>.size : size_before'
      size_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].size_after.as<s8>'
        doc: 'Size of texture space: the last TXTR_Space before, else 3.'
      prim_numpts_after:
        value: 'tag == tag_id::prim_points ? body.as<prim_points>.numpts : prim_numpts_before'
      prim_numpts_before:
        value: 'idx == 0 ? -1 : _parent.tags[idx - 1].prim_numpts_after.as<s8>'
        doc: 'numpts of the last PRIM_Points before, else the size cannot be known. -1: not known.'
  prim_chunk:
    doc: '"This chunk will be used to specify primitive objects. It is tag-based, allowing for expansion
      as different primitives are supported in the future." It can store any primitive including bicubic
      surfaces, NURB surfaces or polygons.'
    seq:
    - id: num_pri_ms
      type: u4
    - id: records
      type: prim_record
      repeat: expr
      repeat-expr: num_pri_ms
    - id: leftover
      size-eos: true
      valid:
        expr: _.size == 0
      doc: nothing may follow the last record (R13)
  prim_record:
    seq:
    - id: num_tags
      type: u4
    - id: tags
      type: prim_tag(_index)
      repeat: expr
      repeat-expr: num_tags
      doc: (R10)
  prim_tag:
    params:
    - id: idx
      type: s4
    seq:
    - id: tag
      type: u4
      enum: tag_id
      valid:
        in-enum: true
      doc: a tag the schema does not define leaves the rest of the record unreadable (R17)
    - id: body
      type:
        switch-on: tag
        cases:
          tag_id::ob3d_name: ob3d_name
          tag_id::ob3d_parent: ob3d_parent
          tag_id::ob3d_clone: ob3d_clone
          tag_id::ob3d_rel_surf: ob3d_rel_surf
          tag_id::ob3d_time_stamp: ob3d_time_stamp
          tag_id::ob3d_cycle: ob3d_cycle
          tag_id::ob3d_interpolation: ob3d_interpolation
          tag_id::ob3d_texture: ob3d_texture
          tag_id::ob3d_script: ob3d_script
          tag_id::vert_position: vert_position
          tag_id::vert_velocity: vert_velocity
          tag_id::spln_basis: spln_basis
          tag_id::spln_nurb_order: spln_nurb_order
          tag_id::spln_trim_surf: spln_trim_surf
          tag_id::spln_nurb_knots: spln_nurb_knots
          tag_id::spln_nurb_weights: spln_nurb_weights(-1)
          tag_id::prim_points: prim_points
          tag_id::prim_poly_smoothing: prim_poly_smoothing
          tag_id::prim_surf_basis: prim_surf_basis
          tag_id::prim_nurb_order: prim_nurb_order
          tag_id::prim_contours: prim_contours
          tag_id::prim_nurb_knots: prim_nurb_knots
          tag_id::prim_nurb_weights: prim_nurb_weights(prim_numpts_before)
          tag_id::prim_texture_space: prim_texture_space
          tag_id::prim_prism: prim_prism
          tag_id::prim_surface_revolution: prim_surface_revolution
          tag_id::prim_semi_infinite_space: prim_semi_infinite_space
          tag_id::prim_ri_sphere: prim_ri_sphere
          tag_id::prim_ri_cone: prim_ri_cone
          tag_id::prim_ri_disk: prim_ri_disk
          tag_id::prim_ri_cylinder: prim_ri_cylinder
          tag_id::prim_hyperboloid: prim_hyperboloid
          tag_id::prim_ri_paraboloid: prim_ri_paraboloid
          tag_id::prim_ri_torus: prim_ri_torus
          tag_id::hier_type: hier_type
          tag_id::hier_custom_type_name: hier_custom_type_name
          tag_id::hier_hier_status: hier_hier_status
          tag_id::hier_bounding_box: hier_bounding_box
          tag_id::hier_lamp_type: hier_lamp_type
          tag_id::hier_size: hier_size
          tag_id::hier_shear: hier_shear
          tag_id::hier_local_origin: hier_local_origin
          tag_id::hier_velocity: hier_velocity
          tag_id::hier_axes: hier_axes
          tag_id::hier_ypr_angles: hier_ypr_angles
          tag_id::hier_xyz_angles: hier_xyz_angles
          tag_id::hier_translate: hier_translate
          tag_id::hier_rel_ypr_angles: hier_rel_ypr_angles
          tag_id::hier_rel_xyz_angles: hier_rel_xyz_angles
          tag_id::obsv_observer_hierarchy: obsv_observer_hierarchy
          tag_id::obsv_target_hierarchy: obsv_target_hierarchy
          tag_id::obsv_observer: obsv_observer
          tag_id::obsv_target: obsv_target
          tag_id::obsv_distance: obsv_distance
          tag_id::obsv_orientation: obsv_orientation
          tag_id::obsv_tilt: obsv_tilt
          tag_id::obsv_field_of_view: obsv_field_of_view
          tag_id::obsv_recording_medium: obsv_recording_medium
          tag_id::obsv_focal_length: obsv_focal_length
          tag_id::obsv_aperture: obsv_aperture
          tag_id::obsv_stop_number: obsv_stop_number
          tag_id::obsv_shutter_speed: obsv_shutter_speed
          tag_id::obsv_separation: obsv_separation
          tag_id::disp_window_parms: disp_window_parms
          tag_id::disp_view_status: disp_view_status
          tag_id::disp_frame_rate: disp_frame_rate
          tag_id::back_ground_texture: back_ground_texture
          tag_id::back_sky_texture: back_sky_texture
          tag_id::back_enviro_texture: back_enviro_texture
          tag_id::attr_colour_size: attr_colour_size
          tag_id::attr_diffuse: attr_diffuse(cols_before)
          tag_id::attr_reflect: attr_reflect(cols_before)
          tag_id::attr_transmit: attr_transmit(cols_before)
          tag_id::attr_ambient: attr_ambient(cols_before)
          tag_id::attr_illumin: attr_illumin(cols_before)
          tag_id::attr_opacity: attr_opacity
          tag_id::attr_index_refract: attr_index_refract(cols_before)
          tag_id::attr_spec_high_light: attr_spec_high_light
          tag_id::attr_phong_high_light: attr_phong_high_light
          tag_id::attr_highlight_colour: attr_highlight_colour(cols_before)
          tag_id::attr_light_intensity: attr_light_intensity
          tag_id::attr_light_direction: attr_light_direction
          tag_id::attr_cone_light: attr_cone_light
          tag_id::attr_area_light: attr_area_light
          tag_id::attr_fog: attr_fog(cols_before)
          tag_id::attr_depth_cue: attr_depth_cue(cols_before)
          tag_id::attr_environ_illumin: attr_environ_illumin(cols_before)
          tag_id::attr_env_index_refract: attr_env_index_refract
          tag_id::txtr_default: txtr_default
          tag_id::txtr_render_type: txtr_render_type
          tag_id::txtr_space: txtr_space
          tag_id::txtr_bounding_box: txtr_bounding_box(size_before)
          tag_id::txtr_center: txtr_center(size_before)
          tag_id::txtr_bit_map: txtr_bit_map
          tag_id::txtr_checker: txtr_checker(size_before)
          tag_id::txtr_gradient: txtr_gradient(size_before)
          tag_id::txtr_brick: txtr_brick(size_before)
          tag_id::txtr_wood: txtr_wood
          tag_id::txtr_wave: txtr_wave
          tag_id::txtr_bump_map: txtr_bump_map
    instances:
      cols_after:
        value: 'tag == tag_id::attr_colour_size ? body.as<attr_colour_size>.cols : cols_before'
      cols_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].cols_after.as<s8>'
        doc: 'Number of colour components: the last ATTR_ColourSize before, else 3.'
      size_after:
        value: 'tag == tag_id::txtr_space ? body.as<txtr_space>.size : size_before'
      size_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].size_after.as<s8>'
        doc: 'Size of texture space: the last TXTR_Space before, else 3.'
      prim_numpts_after:
        value: 'tag == tag_id::prim_points ? body.as<prim_points>.numpts : prim_numpts_before'
      prim_numpts_before:
        value: 'idx == 0 ? -1 : _parent.tags[idx - 1].prim_numpts_after.as<s8>'
        doc: 'numpts of the last PRIM_Points before, else the size cannot be known. -1: not known.'
  hier_chunk:
    doc: The Hierarchy chunk is used to describe the relationships between objects, paths and lamps.
    seq:
    - id: num_hiers
      type: u4
    - id: records
      type: hier_record
      repeat: expr
      repeat-expr: num_hiers
    - id: leftover
      size-eos: true
      valid:
        expr: _.size == 0
      doc: nothing may follow the last record (R13)
  hier_record:
    seq:
    - id: num_tags
      type: u4
    - id: tags
      type: hier_tag(_index)
      repeat: expr
      repeat-expr: num_tags
  hier_tag:
    params:
    - id: idx
      type: s4
    seq:
    - id: tag
      type: u4
      enum: tag_id
      valid:
        in-enum: true
      doc: a tag the schema does not define leaves the rest of the record unreadable (R17)
    - id: body
      type:
        switch-on: tag
        cases:
          tag_id::ob3d_name: ob3d_name
          tag_id::ob3d_parent: ob3d_parent
          tag_id::ob3d_clone: ob3d_clone
          tag_id::ob3d_rel_surf: ob3d_rel_surf
          tag_id::ob3d_time_stamp: ob3d_time_stamp
          tag_id::ob3d_cycle: ob3d_cycle
          tag_id::ob3d_interpolation: ob3d_interpolation
          tag_id::ob3d_texture: ob3d_texture
          tag_id::ob3d_script: ob3d_script
          tag_id::vert_position: vert_position
          tag_id::vert_velocity: vert_velocity
          tag_id::spln_basis: spln_basis
          tag_id::spln_nurb_order: spln_nurb_order
          tag_id::spln_trim_surf: spln_trim_surf
          tag_id::spln_nurb_knots: spln_nurb_knots
          tag_id::spln_nurb_weights: spln_nurb_weights(-1)
          tag_id::prim_points: prim_points
          tag_id::prim_poly_smoothing: prim_poly_smoothing
          tag_id::prim_surf_basis: prim_surf_basis
          tag_id::prim_nurb_order: prim_nurb_order
          tag_id::prim_contours: prim_contours
          tag_id::prim_nurb_knots: prim_nurb_knots
          tag_id::prim_nurb_weights: prim_nurb_weights(prim_numpts_before)
          tag_id::prim_texture_space: prim_texture_space
          tag_id::prim_prism: prim_prism
          tag_id::prim_surface_revolution: prim_surface_revolution
          tag_id::prim_semi_infinite_space: prim_semi_infinite_space
          tag_id::prim_ri_sphere: prim_ri_sphere
          tag_id::prim_ri_cone: prim_ri_cone
          tag_id::prim_ri_disk: prim_ri_disk
          tag_id::prim_ri_cylinder: prim_ri_cylinder
          tag_id::prim_hyperboloid: prim_hyperboloid
          tag_id::prim_ri_paraboloid: prim_ri_paraboloid
          tag_id::prim_ri_torus: prim_ri_torus
          tag_id::hier_type: hier_type
          tag_id::hier_custom_type_name: hier_custom_type_name
          tag_id::hier_hier_status: hier_hier_status
          tag_id::hier_bounding_box: hier_bounding_box
          tag_id::hier_lamp_type: hier_lamp_type
          tag_id::hier_size: hier_size
          tag_id::hier_shear: hier_shear
          tag_id::hier_local_origin: hier_local_origin
          tag_id::hier_velocity: hier_velocity
          tag_id::hier_axes: hier_axes
          tag_id::hier_ypr_angles: hier_ypr_angles
          tag_id::hier_xyz_angles: hier_xyz_angles
          tag_id::hier_translate: hier_translate
          tag_id::hier_rel_ypr_angles: hier_rel_ypr_angles
          tag_id::hier_rel_xyz_angles: hier_rel_xyz_angles
          tag_id::obsv_observer_hierarchy: obsv_observer_hierarchy
          tag_id::obsv_target_hierarchy: obsv_target_hierarchy
          tag_id::obsv_observer: obsv_observer
          tag_id::obsv_target: obsv_target
          tag_id::obsv_distance: obsv_distance
          tag_id::obsv_orientation: obsv_orientation
          tag_id::obsv_tilt: obsv_tilt
          tag_id::obsv_field_of_view: obsv_field_of_view
          tag_id::obsv_recording_medium: obsv_recording_medium
          tag_id::obsv_focal_length: obsv_focal_length
          tag_id::obsv_aperture: obsv_aperture
          tag_id::obsv_stop_number: obsv_stop_number
          tag_id::obsv_shutter_speed: obsv_shutter_speed
          tag_id::obsv_separation: obsv_separation
          tag_id::disp_window_parms: disp_window_parms
          tag_id::disp_view_status: disp_view_status
          tag_id::disp_frame_rate: disp_frame_rate
          tag_id::back_ground_texture: back_ground_texture
          tag_id::back_sky_texture: back_sky_texture
          tag_id::back_enviro_texture: back_enviro_texture
          tag_id::attr_colour_size: attr_colour_size
          tag_id::attr_diffuse: attr_diffuse(cols_before)
          tag_id::attr_reflect: attr_reflect(cols_before)
          tag_id::attr_transmit: attr_transmit(cols_before)
          tag_id::attr_ambient: attr_ambient(cols_before)
          tag_id::attr_illumin: attr_illumin(cols_before)
          tag_id::attr_opacity: attr_opacity
          tag_id::attr_index_refract: attr_index_refract(cols_before)
          tag_id::attr_spec_high_light: attr_spec_high_light
          tag_id::attr_phong_high_light: attr_phong_high_light
          tag_id::attr_highlight_colour: attr_highlight_colour(cols_before)
          tag_id::attr_light_intensity: attr_light_intensity
          tag_id::attr_light_direction: attr_light_direction
          tag_id::attr_cone_light: attr_cone_light
          tag_id::attr_area_light: attr_area_light
          tag_id::attr_fog: attr_fog(cols_before)
          tag_id::attr_depth_cue: attr_depth_cue(cols_before)
          tag_id::attr_environ_illumin: attr_environ_illumin(cols_before)
          tag_id::attr_env_index_refract: attr_env_index_refract
          tag_id::txtr_default: txtr_default
          tag_id::txtr_render_type: txtr_render_type
          tag_id::txtr_space: txtr_space
          tag_id::txtr_bounding_box: txtr_bounding_box(size_before)
          tag_id::txtr_center: txtr_center(size_before)
          tag_id::txtr_bit_map: txtr_bit_map
          tag_id::txtr_checker: txtr_checker(size_before)
          tag_id::txtr_gradient: txtr_gradient(size_before)
          tag_id::txtr_brick: txtr_brick(size_before)
          tag_id::txtr_wood: txtr_wood
          tag_id::txtr_wave: txtr_wave
          tag_id::txtr_bump_map: txtr_bump_map
    instances:
      cols_after:
        value: 'tag == tag_id::attr_colour_size ? body.as<attr_colour_size>.cols : cols_before'
      cols_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].cols_after.as<s8>'
        doc: 'Number of colour components: the last ATTR_ColourSize before, else 3.'
      size_after:
        value: 'tag == tag_id::txtr_space ? body.as<txtr_space>.size : size_before'
      size_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].size_after.as<s8>'
        doc: 'Size of texture space: the last TXTR_Space before, else 3.'
      prim_numpts_after:
        value: 'tag == tag_id::prim_points ? body.as<prim_points>.numpts : prim_numpts_before'
      prim_numpts_before:
        value: 'idx == 0 ? -1 : _parent.tags[idx - 1].prim_numpts_after.as<s8>'
        doc: 'numpts of the last PRIM_Points before, else the size cannot be known. -1: not known.'
  attr_chunk:
    doc: The ATTR chunk stores all information about attributes.
    seq:
    - id: num_att_rs
      type: u4
    - id: records
      type: attr_record
      repeat: expr
      repeat-expr: num_att_rs
    - id: leftover
      size-eos: true
      valid:
        expr: _.size == 0
      doc: nothing may follow the last record (R13)
  attr_record:
    seq:
    - id: num_tags
      type: u4
    - id: tags
      type: attr_tag(_index)
      repeat: expr
      repeat-expr: num_tags
  attr_tag:
    params:
    - id: idx
      type: s4
    seq:
    - id: tag
      type: u4
      enum: tag_id
      valid:
        in-enum: true
      doc: a tag the schema does not define leaves the rest of the record unreadable (R17)
    - id: body
      type:
        switch-on: tag
        cases:
          tag_id::ob3d_name: ob3d_name
          tag_id::ob3d_parent: ob3d_parent
          tag_id::ob3d_clone: ob3d_clone
          tag_id::ob3d_rel_surf: ob3d_rel_surf
          tag_id::ob3d_time_stamp: ob3d_time_stamp
          tag_id::ob3d_cycle: ob3d_cycle
          tag_id::ob3d_interpolation: ob3d_interpolation
          tag_id::ob3d_texture: ob3d_texture
          tag_id::ob3d_script: ob3d_script
          tag_id::vert_position: vert_position
          tag_id::vert_velocity: vert_velocity
          tag_id::spln_basis: spln_basis
          tag_id::spln_nurb_order: spln_nurb_order
          tag_id::spln_trim_surf: spln_trim_surf
          tag_id::spln_nurb_knots: spln_nurb_knots
          tag_id::spln_nurb_weights: spln_nurb_weights(-1)
          tag_id::prim_points: prim_points
          tag_id::prim_poly_smoothing: prim_poly_smoothing
          tag_id::prim_surf_basis: prim_surf_basis
          tag_id::prim_nurb_order: prim_nurb_order
          tag_id::prim_contours: prim_contours
          tag_id::prim_nurb_knots: prim_nurb_knots
          tag_id::prim_nurb_weights: prim_nurb_weights(prim_numpts_before)
          tag_id::prim_texture_space: prim_texture_space
          tag_id::prim_prism: prim_prism
          tag_id::prim_surface_revolution: prim_surface_revolution
          tag_id::prim_semi_infinite_space: prim_semi_infinite_space
          tag_id::prim_ri_sphere: prim_ri_sphere
          tag_id::prim_ri_cone: prim_ri_cone
          tag_id::prim_ri_disk: prim_ri_disk
          tag_id::prim_ri_cylinder: prim_ri_cylinder
          tag_id::prim_hyperboloid: prim_hyperboloid
          tag_id::prim_ri_paraboloid: prim_ri_paraboloid
          tag_id::prim_ri_torus: prim_ri_torus
          tag_id::hier_type: hier_type
          tag_id::hier_custom_type_name: hier_custom_type_name
          tag_id::hier_hier_status: hier_hier_status
          tag_id::hier_bounding_box: hier_bounding_box
          tag_id::hier_lamp_type: hier_lamp_type
          tag_id::hier_size: hier_size
          tag_id::hier_shear: hier_shear
          tag_id::hier_local_origin: hier_local_origin
          tag_id::hier_velocity: hier_velocity
          tag_id::hier_axes: hier_axes
          tag_id::hier_ypr_angles: hier_ypr_angles
          tag_id::hier_xyz_angles: hier_xyz_angles
          tag_id::hier_translate: hier_translate
          tag_id::hier_rel_ypr_angles: hier_rel_ypr_angles
          tag_id::hier_rel_xyz_angles: hier_rel_xyz_angles
          tag_id::obsv_observer_hierarchy: obsv_observer_hierarchy
          tag_id::obsv_target_hierarchy: obsv_target_hierarchy
          tag_id::obsv_observer: obsv_observer
          tag_id::obsv_target: obsv_target
          tag_id::obsv_distance: obsv_distance
          tag_id::obsv_orientation: obsv_orientation
          tag_id::obsv_tilt: obsv_tilt
          tag_id::obsv_field_of_view: obsv_field_of_view
          tag_id::obsv_recording_medium: obsv_recording_medium
          tag_id::obsv_focal_length: obsv_focal_length
          tag_id::obsv_aperture: obsv_aperture
          tag_id::obsv_stop_number: obsv_stop_number
          tag_id::obsv_shutter_speed: obsv_shutter_speed
          tag_id::obsv_separation: obsv_separation
          tag_id::disp_window_parms: disp_window_parms
          tag_id::disp_view_status: disp_view_status
          tag_id::disp_frame_rate: disp_frame_rate
          tag_id::back_ground_texture: back_ground_texture
          tag_id::back_sky_texture: back_sky_texture
          tag_id::back_enviro_texture: back_enviro_texture
          tag_id::attr_colour_size: attr_colour_size
          tag_id::attr_diffuse: attr_diffuse(cols_before)
          tag_id::attr_reflect: attr_reflect(cols_before)
          tag_id::attr_transmit: attr_transmit(cols_before)
          tag_id::attr_ambient: attr_ambient(cols_before)
          tag_id::attr_illumin: attr_illumin(cols_before)
          tag_id::attr_opacity: attr_opacity
          tag_id::attr_index_refract: attr_index_refract(cols_before)
          tag_id::attr_spec_high_light: attr_spec_high_light
          tag_id::attr_phong_high_light: attr_phong_high_light
          tag_id::attr_highlight_colour: attr_highlight_colour(cols_before)
          tag_id::attr_light_intensity: attr_light_intensity
          tag_id::attr_light_direction: attr_light_direction
          tag_id::attr_cone_light: attr_cone_light
          tag_id::attr_area_light: attr_area_light
          tag_id::attr_fog: attr_fog(cols_before)
          tag_id::attr_depth_cue: attr_depth_cue(cols_before)
          tag_id::attr_environ_illumin: attr_environ_illumin(cols_before)
          tag_id::attr_env_index_refract: attr_env_index_refract
          tag_id::txtr_default: txtr_default
          tag_id::txtr_render_type: txtr_render_type
          tag_id::txtr_space: txtr_space
          tag_id::txtr_bounding_box: txtr_bounding_box(size_before)
          tag_id::txtr_center: txtr_center(size_before)
          tag_id::txtr_bit_map: txtr_bit_map
          tag_id::txtr_checker: txtr_checker(size_before)
          tag_id::txtr_gradient: txtr_gradient(size_before)
          tag_id::txtr_brick: txtr_brick(size_before)
          tag_id::txtr_wood: txtr_wood
          tag_id::txtr_wave: txtr_wave
          tag_id::txtr_bump_map: txtr_bump_map
    instances:
      cols_after:
        value: 'tag == tag_id::attr_colour_size ? body.as<attr_colour_size>.cols : cols_before'
      cols_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].cols_after.as<s8>'
        doc: 'Number of colour components: the last ATTR_ColourSize before, else 3.'
      size_after:
        value: 'tag == tag_id::txtr_space ? body.as<txtr_space>.size : size_before'
      size_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].size_after.as<s8>'
        doc: 'Size of texture space: the last TXTR_Space before, else 3.'
      prim_numpts_after:
        value: 'tag == tag_id::prim_points ? body.as<prim_points>.numpts : prim_numpts_before'
      prim_numpts_before:
        value: 'idx == 0 ? -1 : _parent.tags[idx - 1].prim_numpts_after.as<s8>'
        doc: 'numpts of the last PRIM_Points before, else the size cannot be known. -1: not known.'
  txtr_chunk:
    doc: The TXTR chunk stores all information about textures.
    seq:
    - id: num_txt_rs
      type: u4
    - id: records
      type: txtr_record
      repeat: expr
      repeat-expr: num_txt_rs
    - id: leftover
      size-eos: true
      valid:
        expr: _.size == 0
      doc: nothing may follow the last record (R13)
  txtr_record:
    seq:
    - id: namelen
      type: u2
      doc: number of bytes in name
    - id: name
      type: str
      size: namelen
      doc: name of texture (R9)
    - id: num_tags
      type: u4
    - id: tags
      type: txtr_tag(_index)
      repeat: expr
      repeat-expr: num_tags
      doc: number of tags for texture
  txtr_tag:
    params:
    - id: idx
      type: s4
    seq:
    - id: tag
      type: u4
      enum: tag_id
      valid:
        in-enum: true
      doc: a tag the schema does not define leaves the rest of the record unreadable (R17)
    - id: body
      type:
        switch-on: tag
        cases:
          tag_id::ob3d_name: ob3d_name
          tag_id::ob3d_parent: ob3d_parent
          tag_id::ob3d_clone: ob3d_clone
          tag_id::ob3d_rel_surf: ob3d_rel_surf
          tag_id::ob3d_time_stamp: ob3d_time_stamp
          tag_id::ob3d_cycle: ob3d_cycle
          tag_id::ob3d_interpolation: ob3d_interpolation
          tag_id::ob3d_texture: ob3d_texture
          tag_id::ob3d_script: ob3d_script
          tag_id::vert_position: vert_position
          tag_id::vert_velocity: vert_velocity
          tag_id::spln_basis: spln_basis
          tag_id::spln_nurb_order: spln_nurb_order
          tag_id::spln_trim_surf: spln_trim_surf
          tag_id::spln_nurb_knots: spln_nurb_knots
          tag_id::spln_nurb_weights: spln_nurb_weights(-1)
          tag_id::prim_points: prim_points
          tag_id::prim_poly_smoothing: prim_poly_smoothing
          tag_id::prim_surf_basis: prim_surf_basis
          tag_id::prim_nurb_order: prim_nurb_order
          tag_id::prim_contours: prim_contours
          tag_id::prim_nurb_knots: prim_nurb_knots
          tag_id::prim_nurb_weights: prim_nurb_weights(prim_numpts_before)
          tag_id::prim_texture_space: prim_texture_space
          tag_id::prim_prism: prim_prism
          tag_id::prim_surface_revolution: prim_surface_revolution
          tag_id::prim_semi_infinite_space: prim_semi_infinite_space
          tag_id::prim_ri_sphere: prim_ri_sphere
          tag_id::prim_ri_cone: prim_ri_cone
          tag_id::prim_ri_disk: prim_ri_disk
          tag_id::prim_ri_cylinder: prim_ri_cylinder
          tag_id::prim_hyperboloid: prim_hyperboloid
          tag_id::prim_ri_paraboloid: prim_ri_paraboloid
          tag_id::prim_ri_torus: prim_ri_torus
          tag_id::hier_type: hier_type
          tag_id::hier_custom_type_name: hier_custom_type_name
          tag_id::hier_hier_status: hier_hier_status
          tag_id::hier_bounding_box: hier_bounding_box
          tag_id::hier_lamp_type: hier_lamp_type
          tag_id::hier_size: hier_size
          tag_id::hier_shear: hier_shear
          tag_id::hier_local_origin: hier_local_origin
          tag_id::hier_velocity: hier_velocity
          tag_id::hier_axes: hier_axes
          tag_id::hier_ypr_angles: hier_ypr_angles
          tag_id::hier_xyz_angles: hier_xyz_angles
          tag_id::hier_translate: hier_translate
          tag_id::hier_rel_ypr_angles: hier_rel_ypr_angles
          tag_id::hier_rel_xyz_angles: hier_rel_xyz_angles
          tag_id::obsv_observer_hierarchy: obsv_observer_hierarchy
          tag_id::obsv_target_hierarchy: obsv_target_hierarchy
          tag_id::obsv_observer: obsv_observer
          tag_id::obsv_target: obsv_target
          tag_id::obsv_distance: obsv_distance
          tag_id::obsv_orientation: obsv_orientation
          tag_id::obsv_tilt: obsv_tilt
          tag_id::obsv_field_of_view: obsv_field_of_view
          tag_id::obsv_recording_medium: obsv_recording_medium
          tag_id::obsv_focal_length: obsv_focal_length
          tag_id::obsv_aperture: obsv_aperture
          tag_id::obsv_stop_number: obsv_stop_number
          tag_id::obsv_shutter_speed: obsv_shutter_speed
          tag_id::obsv_separation: obsv_separation
          tag_id::disp_window_parms: disp_window_parms
          tag_id::disp_view_status: disp_view_status
          tag_id::disp_frame_rate: disp_frame_rate
          tag_id::back_ground_texture: back_ground_texture
          tag_id::back_sky_texture: back_sky_texture
          tag_id::back_enviro_texture: back_enviro_texture
          tag_id::attr_colour_size: attr_colour_size
          tag_id::attr_diffuse: attr_diffuse(cols_before)
          tag_id::attr_reflect: attr_reflect(cols_before)
          tag_id::attr_transmit: attr_transmit(cols_before)
          tag_id::attr_ambient: attr_ambient(cols_before)
          tag_id::attr_illumin: attr_illumin(cols_before)
          tag_id::attr_opacity: attr_opacity
          tag_id::attr_index_refract: attr_index_refract(cols_before)
          tag_id::attr_spec_high_light: attr_spec_high_light
          tag_id::attr_phong_high_light: attr_phong_high_light
          tag_id::attr_highlight_colour: attr_highlight_colour(cols_before)
          tag_id::attr_light_intensity: attr_light_intensity
          tag_id::attr_light_direction: attr_light_direction
          tag_id::attr_cone_light: attr_cone_light
          tag_id::attr_area_light: attr_area_light
          tag_id::attr_fog: attr_fog(cols_before)
          tag_id::attr_depth_cue: attr_depth_cue(cols_before)
          tag_id::attr_environ_illumin: attr_environ_illumin(cols_before)
          tag_id::attr_env_index_refract: attr_env_index_refract
          tag_id::txtr_default: txtr_default
          tag_id::txtr_render_type: txtr_render_type
          tag_id::txtr_space: txtr_space
          tag_id::txtr_bounding_box: txtr_bounding_box(size_before)
          tag_id::txtr_center: txtr_center(size_before)
          tag_id::txtr_bit_map: txtr_bit_map
          tag_id::txtr_checker: txtr_checker(size_before)
          tag_id::txtr_gradient: txtr_gradient(size_before)
          tag_id::txtr_brick: txtr_brick(size_before)
          tag_id::txtr_wood: txtr_wood
          tag_id::txtr_wave: txtr_wave
          tag_id::txtr_bump_map: txtr_bump_map
    instances:
      cols_after:
        value: 'tag == tag_id::attr_colour_size ? body.as<attr_colour_size>.cols : cols_before'
      cols_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].cols_after.as<s8>'
        doc: 'Number of colour components: the last ATTR_ColourSize before, else 3.'
      size_after:
        value: 'tag == tag_id::txtr_space ? body.as<txtr_space>.size : size_before'
      size_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].size_after.as<s8>'
        doc: 'Size of texture space: the last TXTR_Space before, else 3.'
      prim_numpts_after:
        value: 'tag == tag_id::prim_points ? body.as<prim_points>.numpts : prim_numpts_before'
      prim_numpts_before:
        value: 'idx == 0 ? -1 : _parent.tags[idx - 1].prim_numpts_after.as<s8>'
        doc: 'numpts of the last PRIM_Points before, else the size cannot be known. -1: not known.'
  back_chunk:
    doc: '"The BACK chunk is used to store all information required to describe the background of a rendered
      scene. As needs expand, tags can be added to accomodate additional information."'
    seq:
    - id: num_tags
      type: u4
    - id: tags
      type: back_tag(_index)
      repeat: expr
      repeat-expr: num_tags
      doc: (R11)
    - id: leftover
      size-eos: true
      valid:
        expr: _.size == 0
      doc: nothing may follow the last record (R13)
  back_tag:
    params:
    - id: idx
      type: s4
    seq:
    - id: tag
      type: u4
      enum: tag_id
      valid:
        in-enum: true
      doc: a tag the schema does not define leaves the rest of the record unreadable (R17)
    - id: body
      type:
        switch-on: tag
        cases:
          tag_id::ob3d_name: ob3d_name
          tag_id::ob3d_parent: ob3d_parent
          tag_id::ob3d_clone: ob3d_clone
          tag_id::ob3d_rel_surf: ob3d_rel_surf
          tag_id::ob3d_time_stamp: ob3d_time_stamp
          tag_id::ob3d_cycle: ob3d_cycle
          tag_id::ob3d_interpolation: ob3d_interpolation
          tag_id::ob3d_texture: ob3d_texture
          tag_id::ob3d_script: ob3d_script
          tag_id::vert_position: vert_position
          tag_id::vert_velocity: vert_velocity
          tag_id::spln_basis: spln_basis
          tag_id::spln_nurb_order: spln_nurb_order
          tag_id::spln_trim_surf: spln_trim_surf
          tag_id::spln_nurb_knots: spln_nurb_knots
          tag_id::spln_nurb_weights: spln_nurb_weights(-1)
          tag_id::prim_points: prim_points
          tag_id::prim_poly_smoothing: prim_poly_smoothing
          tag_id::prim_surf_basis: prim_surf_basis
          tag_id::prim_nurb_order: prim_nurb_order
          tag_id::prim_contours: prim_contours
          tag_id::prim_nurb_knots: prim_nurb_knots
          tag_id::prim_nurb_weights: prim_nurb_weights(prim_numpts_before)
          tag_id::prim_texture_space: prim_texture_space
          tag_id::prim_prism: prim_prism
          tag_id::prim_surface_revolution: prim_surface_revolution
          tag_id::prim_semi_infinite_space: prim_semi_infinite_space
          tag_id::prim_ri_sphere: prim_ri_sphere
          tag_id::prim_ri_cone: prim_ri_cone
          tag_id::prim_ri_disk: prim_ri_disk
          tag_id::prim_ri_cylinder: prim_ri_cylinder
          tag_id::prim_hyperboloid: prim_hyperboloid
          tag_id::prim_ri_paraboloid: prim_ri_paraboloid
          tag_id::prim_ri_torus: prim_ri_torus
          tag_id::hier_type: hier_type
          tag_id::hier_custom_type_name: hier_custom_type_name
          tag_id::hier_hier_status: hier_hier_status
          tag_id::hier_bounding_box: hier_bounding_box
          tag_id::hier_lamp_type: hier_lamp_type
          tag_id::hier_size: hier_size
          tag_id::hier_shear: hier_shear
          tag_id::hier_local_origin: hier_local_origin
          tag_id::hier_velocity: hier_velocity
          tag_id::hier_axes: hier_axes
          tag_id::hier_ypr_angles: hier_ypr_angles
          tag_id::hier_xyz_angles: hier_xyz_angles
          tag_id::hier_translate: hier_translate
          tag_id::hier_rel_ypr_angles: hier_rel_ypr_angles
          tag_id::hier_rel_xyz_angles: hier_rel_xyz_angles
          tag_id::obsv_observer_hierarchy: obsv_observer_hierarchy
          tag_id::obsv_target_hierarchy: obsv_target_hierarchy
          tag_id::obsv_observer: obsv_observer
          tag_id::obsv_target: obsv_target
          tag_id::obsv_distance: obsv_distance
          tag_id::obsv_orientation: obsv_orientation
          tag_id::obsv_tilt: obsv_tilt
          tag_id::obsv_field_of_view: obsv_field_of_view
          tag_id::obsv_recording_medium: obsv_recording_medium
          tag_id::obsv_focal_length: obsv_focal_length
          tag_id::obsv_aperture: obsv_aperture
          tag_id::obsv_stop_number: obsv_stop_number
          tag_id::obsv_shutter_speed: obsv_shutter_speed
          tag_id::obsv_separation: obsv_separation
          tag_id::disp_window_parms: disp_window_parms
          tag_id::disp_view_status: disp_view_status
          tag_id::disp_frame_rate: disp_frame_rate
          tag_id::back_ground_texture: back_ground_texture
          tag_id::back_sky_texture: back_sky_texture
          tag_id::back_enviro_texture: back_enviro_texture
          tag_id::attr_colour_size: attr_colour_size
          tag_id::attr_diffuse: attr_diffuse(cols_before)
          tag_id::attr_reflect: attr_reflect(cols_before)
          tag_id::attr_transmit: attr_transmit(cols_before)
          tag_id::attr_ambient: attr_ambient(cols_before)
          tag_id::attr_illumin: attr_illumin(cols_before)
          tag_id::attr_opacity: attr_opacity
          tag_id::attr_index_refract: attr_index_refract(cols_before)
          tag_id::attr_spec_high_light: attr_spec_high_light
          tag_id::attr_phong_high_light: attr_phong_high_light
          tag_id::attr_highlight_colour: attr_highlight_colour(cols_before)
          tag_id::attr_light_intensity: attr_light_intensity
          tag_id::attr_light_direction: attr_light_direction
          tag_id::attr_cone_light: attr_cone_light
          tag_id::attr_area_light: attr_area_light
          tag_id::attr_fog: attr_fog(cols_before)
          tag_id::attr_depth_cue: attr_depth_cue(cols_before)
          tag_id::attr_environ_illumin: attr_environ_illumin(cols_before)
          tag_id::attr_env_index_refract: attr_env_index_refract
          tag_id::txtr_default: txtr_default
          tag_id::txtr_render_type: txtr_render_type
          tag_id::txtr_space: txtr_space
          tag_id::txtr_bounding_box: txtr_bounding_box(size_before)
          tag_id::txtr_center: txtr_center(size_before)
          tag_id::txtr_bit_map: txtr_bit_map
          tag_id::txtr_checker: txtr_checker(size_before)
          tag_id::txtr_gradient: txtr_gradient(size_before)
          tag_id::txtr_brick: txtr_brick(size_before)
          tag_id::txtr_wood: txtr_wood
          tag_id::txtr_wave: txtr_wave
          tag_id::txtr_bump_map: txtr_bump_map
    instances:
      cols_after:
        value: 'tag == tag_id::attr_colour_size ? body.as<attr_colour_size>.cols : cols_before'
      cols_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].cols_after.as<s8>'
        doc: 'Number of colour components: the last ATTR_ColourSize before, else 3.'
      size_after:
        value: 'tag == tag_id::txtr_space ? body.as<txtr_space>.size : size_before'
      size_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].size_after.as<s8>'
        doc: 'Size of texture space: the last TXTR_Space before, else 3.'
      prim_numpts_after:
        value: 'tag == tag_id::prim_points ? body.as<prim_points>.numpts : prim_numpts_before'
      prim_numpts_before:
        value: 'idx == 0 ? -1 : _parent.tags[idx - 1].prim_numpts_after.as<s8>'
        doc: 'numpts of the last PRIM_Points before, else the size cannot be known. -1: not known.'
  obsv_chunk:
    doc: The OBSV chunk stores all parameters necessary to describe the view.
    seq:
    - id: num_obs_vs
      type: u4
    - id: records
      type: obsv_record
      repeat: expr
      repeat-expr: num_obs_vs
    - id: leftover
      size-eos: true
      valid:
        expr: _.size == 0
      doc: nothing may follow the last record (R13)
  obsv_record:
    seq:
    - id: num_tags
      type: u4
    - id: tags
      type: obsv_tag(_index)
      repeat: expr
      repeat-expr: num_tags
  obsv_tag:
    params:
    - id: idx
      type: s4
    seq:
    - id: tag
      type: u4
      enum: tag_id
      valid:
        in-enum: true
      doc: a tag the schema does not define leaves the rest of the record unreadable (R17)
    - id: body
      type:
        switch-on: tag
        cases:
          tag_id::ob3d_name: ob3d_name
          tag_id::ob3d_parent: ob3d_parent
          tag_id::ob3d_clone: ob3d_clone
          tag_id::ob3d_rel_surf: ob3d_rel_surf
          tag_id::ob3d_time_stamp: ob3d_time_stamp
          tag_id::ob3d_cycle: ob3d_cycle
          tag_id::ob3d_interpolation: ob3d_interpolation
          tag_id::ob3d_texture: ob3d_texture
          tag_id::ob3d_script: ob3d_script
          tag_id::vert_position: vert_position
          tag_id::vert_velocity: vert_velocity
          tag_id::spln_basis: spln_basis
          tag_id::spln_nurb_order: spln_nurb_order
          tag_id::spln_trim_surf: spln_trim_surf
          tag_id::spln_nurb_knots: spln_nurb_knots
          tag_id::spln_nurb_weights: spln_nurb_weights(-1)
          tag_id::prim_points: prim_points
          tag_id::prim_poly_smoothing: prim_poly_smoothing
          tag_id::prim_surf_basis: prim_surf_basis
          tag_id::prim_nurb_order: prim_nurb_order
          tag_id::prim_contours: prim_contours
          tag_id::prim_nurb_knots: prim_nurb_knots
          tag_id::prim_nurb_weights: prim_nurb_weights(prim_numpts_before)
          tag_id::prim_texture_space: prim_texture_space
          tag_id::prim_prism: prim_prism
          tag_id::prim_surface_revolution: prim_surface_revolution
          tag_id::prim_semi_infinite_space: prim_semi_infinite_space
          tag_id::prim_ri_sphere: prim_ri_sphere
          tag_id::prim_ri_cone: prim_ri_cone
          tag_id::prim_ri_disk: prim_ri_disk
          tag_id::prim_ri_cylinder: prim_ri_cylinder
          tag_id::prim_hyperboloid: prim_hyperboloid
          tag_id::prim_ri_paraboloid: prim_ri_paraboloid
          tag_id::prim_ri_torus: prim_ri_torus
          tag_id::hier_type: hier_type
          tag_id::hier_custom_type_name: hier_custom_type_name
          tag_id::hier_hier_status: hier_hier_status
          tag_id::hier_bounding_box: hier_bounding_box
          tag_id::hier_lamp_type: hier_lamp_type
          tag_id::hier_size: hier_size
          tag_id::hier_shear: hier_shear
          tag_id::hier_local_origin: hier_local_origin
          tag_id::hier_velocity: hier_velocity
          tag_id::hier_axes: hier_axes
          tag_id::hier_ypr_angles: hier_ypr_angles
          tag_id::hier_xyz_angles: hier_xyz_angles
          tag_id::hier_translate: hier_translate
          tag_id::hier_rel_ypr_angles: hier_rel_ypr_angles
          tag_id::hier_rel_xyz_angles: hier_rel_xyz_angles
          tag_id::obsv_observer_hierarchy: obsv_observer_hierarchy
          tag_id::obsv_target_hierarchy: obsv_target_hierarchy
          tag_id::obsv_observer: obsv_observer
          tag_id::obsv_target: obsv_target
          tag_id::obsv_distance: obsv_distance
          tag_id::obsv_orientation: obsv_orientation
          tag_id::obsv_tilt: obsv_tilt
          tag_id::obsv_field_of_view: obsv_field_of_view
          tag_id::obsv_recording_medium: obsv_recording_medium
          tag_id::obsv_focal_length: obsv_focal_length
          tag_id::obsv_aperture: obsv_aperture
          tag_id::obsv_stop_number: obsv_stop_number
          tag_id::obsv_shutter_speed: obsv_shutter_speed
          tag_id::obsv_separation: obsv_separation
          tag_id::disp_window_parms: disp_window_parms
          tag_id::disp_view_status: disp_view_status
          tag_id::disp_frame_rate: disp_frame_rate
          tag_id::back_ground_texture: back_ground_texture
          tag_id::back_sky_texture: back_sky_texture
          tag_id::back_enviro_texture: back_enviro_texture
          tag_id::attr_colour_size: attr_colour_size
          tag_id::attr_diffuse: attr_diffuse(cols_before)
          tag_id::attr_reflect: attr_reflect(cols_before)
          tag_id::attr_transmit: attr_transmit(cols_before)
          tag_id::attr_ambient: attr_ambient(cols_before)
          tag_id::attr_illumin: attr_illumin(cols_before)
          tag_id::attr_opacity: attr_opacity
          tag_id::attr_index_refract: attr_index_refract(cols_before)
          tag_id::attr_spec_high_light: attr_spec_high_light
          tag_id::attr_phong_high_light: attr_phong_high_light
          tag_id::attr_highlight_colour: attr_highlight_colour(cols_before)
          tag_id::attr_light_intensity: attr_light_intensity
          tag_id::attr_light_direction: attr_light_direction
          tag_id::attr_cone_light: attr_cone_light
          tag_id::attr_area_light: attr_area_light
          tag_id::attr_fog: attr_fog(cols_before)
          tag_id::attr_depth_cue: attr_depth_cue(cols_before)
          tag_id::attr_environ_illumin: attr_environ_illumin(cols_before)
          tag_id::attr_env_index_refract: attr_env_index_refract
          tag_id::txtr_default: txtr_default
          tag_id::txtr_render_type: txtr_render_type
          tag_id::txtr_space: txtr_space
          tag_id::txtr_bounding_box: txtr_bounding_box(size_before)
          tag_id::txtr_center: txtr_center(size_before)
          tag_id::txtr_bit_map: txtr_bit_map
          tag_id::txtr_checker: txtr_checker(size_before)
          tag_id::txtr_gradient: txtr_gradient(size_before)
          tag_id::txtr_brick: txtr_brick(size_before)
          tag_id::txtr_wood: txtr_wood
          tag_id::txtr_wave: txtr_wave
          tag_id::txtr_bump_map: txtr_bump_map
    instances:
      cols_after:
        value: 'tag == tag_id::attr_colour_size ? body.as<attr_colour_size>.cols : cols_before'
      cols_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].cols_after.as<s8>'
        doc: 'Number of colour components: the last ATTR_ColourSize before, else 3.'
      size_after:
        value: 'tag == tag_id::txtr_space ? body.as<txtr_space>.size : size_before'
      size_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].size_after.as<s8>'
        doc: 'Size of texture space: the last TXTR_Space before, else 3.'
      prim_numpts_after:
        value: 'tag == tag_id::prim_points ? body.as<prim_points>.numpts : prim_numpts_before'
      prim_numpts_before:
        value: 'idx == 0 ? -1 : _parent.tags[idx - 1].prim_numpts_after.as<s8>'
        doc: 'numpts of the last PRIM_Points before, else the size cannot be known. -1: not known.'
  disp_chunk:
    doc: The DISP chunk is to be used to save the various displays programs use.
    seq:
    - id: num_disps
      type: u4
    - id: records
      type: disp_record
      repeat: expr
      repeat-expr: num_disps
    - id: leftover
      size-eos: true
      valid:
        expr: _.size == 0
      doc: nothing may follow the last record (R13)
  disp_record:
    seq:
    - id: num_tags
      type: u4
    - id: tags
      type: disp_tag(_index)
      repeat: expr
      repeat-expr: num_tags
  disp_tag:
    params:
    - id: idx
      type: s4
    seq:
    - id: tag
      type: u4
      enum: tag_id
      valid:
        in-enum: true
      doc: a tag the schema does not define leaves the rest of the record unreadable (R17)
    - id: body
      type:
        switch-on: tag
        cases:
          tag_id::ob3d_name: ob3d_name
          tag_id::ob3d_parent: ob3d_parent
          tag_id::ob3d_clone: ob3d_clone
          tag_id::ob3d_rel_surf: ob3d_rel_surf
          tag_id::ob3d_time_stamp: ob3d_time_stamp
          tag_id::ob3d_cycle: ob3d_cycle
          tag_id::ob3d_interpolation: ob3d_interpolation
          tag_id::ob3d_texture: ob3d_texture
          tag_id::ob3d_script: ob3d_script
          tag_id::vert_position: vert_position
          tag_id::vert_velocity: vert_velocity
          tag_id::spln_basis: spln_basis
          tag_id::spln_nurb_order: spln_nurb_order
          tag_id::spln_trim_surf: spln_trim_surf
          tag_id::spln_nurb_knots: spln_nurb_knots
          tag_id::spln_nurb_weights: spln_nurb_weights(-1)
          tag_id::prim_points: prim_points
          tag_id::prim_poly_smoothing: prim_poly_smoothing
          tag_id::prim_surf_basis: prim_surf_basis
          tag_id::prim_nurb_order: prim_nurb_order
          tag_id::prim_contours: prim_contours
          tag_id::prim_nurb_knots: prim_nurb_knots
          tag_id::prim_nurb_weights: prim_nurb_weights(prim_numpts_before)
          tag_id::prim_texture_space: prim_texture_space
          tag_id::prim_prism: prim_prism
          tag_id::prim_surface_revolution: prim_surface_revolution
          tag_id::prim_semi_infinite_space: prim_semi_infinite_space
          tag_id::prim_ri_sphere: prim_ri_sphere
          tag_id::prim_ri_cone: prim_ri_cone
          tag_id::prim_ri_disk: prim_ri_disk
          tag_id::prim_ri_cylinder: prim_ri_cylinder
          tag_id::prim_hyperboloid: prim_hyperboloid
          tag_id::prim_ri_paraboloid: prim_ri_paraboloid
          tag_id::prim_ri_torus: prim_ri_torus
          tag_id::hier_type: hier_type
          tag_id::hier_custom_type_name: hier_custom_type_name
          tag_id::hier_hier_status: hier_hier_status
          tag_id::hier_bounding_box: hier_bounding_box
          tag_id::hier_lamp_type: hier_lamp_type
          tag_id::hier_size: hier_size
          tag_id::hier_shear: hier_shear
          tag_id::hier_local_origin: hier_local_origin
          tag_id::hier_velocity: hier_velocity
          tag_id::hier_axes: hier_axes
          tag_id::hier_ypr_angles: hier_ypr_angles
          tag_id::hier_xyz_angles: hier_xyz_angles
          tag_id::hier_translate: hier_translate
          tag_id::hier_rel_ypr_angles: hier_rel_ypr_angles
          tag_id::hier_rel_xyz_angles: hier_rel_xyz_angles
          tag_id::obsv_observer_hierarchy: obsv_observer_hierarchy
          tag_id::obsv_target_hierarchy: obsv_target_hierarchy
          tag_id::obsv_observer: obsv_observer
          tag_id::obsv_target: obsv_target
          tag_id::obsv_distance: obsv_distance
          tag_id::obsv_orientation: obsv_orientation
          tag_id::obsv_tilt: obsv_tilt
          tag_id::obsv_field_of_view: obsv_field_of_view
          tag_id::obsv_recording_medium: obsv_recording_medium
          tag_id::obsv_focal_length: obsv_focal_length
          tag_id::obsv_aperture: obsv_aperture
          tag_id::obsv_stop_number: obsv_stop_number
          tag_id::obsv_shutter_speed: obsv_shutter_speed
          tag_id::obsv_separation: obsv_separation
          tag_id::disp_window_parms: disp_window_parms
          tag_id::disp_view_status: disp_view_status
          tag_id::disp_frame_rate: disp_frame_rate
          tag_id::back_ground_texture: back_ground_texture
          tag_id::back_sky_texture: back_sky_texture
          tag_id::back_enviro_texture: back_enviro_texture
          tag_id::attr_colour_size: attr_colour_size
          tag_id::attr_diffuse: attr_diffuse(cols_before)
          tag_id::attr_reflect: attr_reflect(cols_before)
          tag_id::attr_transmit: attr_transmit(cols_before)
          tag_id::attr_ambient: attr_ambient(cols_before)
          tag_id::attr_illumin: attr_illumin(cols_before)
          tag_id::attr_opacity: attr_opacity
          tag_id::attr_index_refract: attr_index_refract(cols_before)
          tag_id::attr_spec_high_light: attr_spec_high_light
          tag_id::attr_phong_high_light: attr_phong_high_light
          tag_id::attr_highlight_colour: attr_highlight_colour(cols_before)
          tag_id::attr_light_intensity: attr_light_intensity
          tag_id::attr_light_direction: attr_light_direction
          tag_id::attr_cone_light: attr_cone_light
          tag_id::attr_area_light: attr_area_light
          tag_id::attr_fog: attr_fog(cols_before)
          tag_id::attr_depth_cue: attr_depth_cue(cols_before)
          tag_id::attr_environ_illumin: attr_environ_illumin(cols_before)
          tag_id::attr_env_index_refract: attr_env_index_refract
          tag_id::txtr_default: txtr_default
          tag_id::txtr_render_type: txtr_render_type
          tag_id::txtr_space: txtr_space
          tag_id::txtr_bounding_box: txtr_bounding_box(size_before)
          tag_id::txtr_center: txtr_center(size_before)
          tag_id::txtr_bit_map: txtr_bit_map
          tag_id::txtr_checker: txtr_checker(size_before)
          tag_id::txtr_gradient: txtr_gradient(size_before)
          tag_id::txtr_brick: txtr_brick(size_before)
          tag_id::txtr_wood: txtr_wood
          tag_id::txtr_wave: txtr_wave
          tag_id::txtr_bump_map: txtr_bump_map
    instances:
      cols_after:
        value: 'tag == tag_id::attr_colour_size ? body.as<attr_colour_size>.cols : cols_before'
      cols_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].cols_after.as<s8>'
        doc: 'Number of colour components: the last ATTR_ColourSize before, else 3.'
      size_after:
        value: 'tag == tag_id::txtr_space ? body.as<txtr_space>.size : size_before'
      size_before:
        value: 'idx == 0 ? 3 : _parent.tags[idx - 1].size_after.as<s8>'
        doc: 'Size of texture space: the last TXTR_Space before, else 3.'
      prim_numpts_after:
        value: 'tag == tag_id::prim_points ? body.as<prim_points>.numpts : prim_numpts_before'
      prim_numpts_before:
        value: 'idx == 0 ? -1 : _parent.tags[idx - 1].prim_numpts_after.as<s8>'
        doc: 'numpts of the last PRIM_Points before, else the size cannot be known. -1: not known.'
  ob3d_name:
    doc: name of entity (not null terminated)
    seq:
    - id: namelen
      type: u2
      doc: number of bytes in name
    - id: name
      type: str
      size: namelen
      doc: the entity's name (R9)
  ob3d_parent:
    doc: index to parent entity
    seq:
    - id: parent
      type: u4
      doc: (R22)
  ob3d_clone:
    doc: index to clone entity
    seq:
    - id: clone
      type: u4
      doc: (R29)
  ob3d_rel_surf:
    doc: index to the related surface (the source prints 'index to clone entity')
    seq:
    - id: relsurf
      type: u4
      doc: (R22)
  ob3d_time_stamp:
    doc: timestamp for tags that follow
    seq:
    - id: timestamp
      type:
        switch-on: _root.timefloat_variant
        cases:
          1: f4
          4: charstring
          7: u4
  ob3d_cycle:
    doc: start and length of cycle
    seq:
    - id: start
      type:
        switch-on: _root.timefloat_variant
        cases:
          1: f4
          4: charstring
          7: u4
    - id: length
      type:
        switch-on: _root.timefloat_variant
        cases:
          1: f4
          4: charstring
          7: u4
  ob3d_interpolation:
    doc: interpolate parameters to next key-frame
    seq:
    - id: status
      type: u4
  ob3d_texture:
    doc: index to entity's texture
    seq:
    - id: texture
      type: u4
      doc: (R22)
  ob3d_script:
    doc: name of script
    seq:
    - id: namelen
      type: u2
      doc: number of bytes in name
    - id: name
      type: str
      size: namelen
      doc: the script's name (R9)
  vert_position:
    doc: position of vertex at the indicated key-frame
    seq:
    - id: position
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 3
  vert_velocity:
    doc: velocity of vertex at the indicated key-frame
    seq:
    - id: velocity
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 3
      doc: the vertex's velocity (x, y, z) at the indicated key-frame
  spln_basis:
    doc: index to basis matrix for cubic spline
    seq:
    - id: basisnum
      type: u2
      enum: sbas_basis_number_enum
      doc: (R30)
  spln_nurb_order:
    doc: order of NURB
    seq:
    - id: order
      type: u2
      doc: order of the NURB
  spln_trim_surf:
    doc: index to surface that this spline trims
    seq:
    - id: trimsurf
      type: u4
      doc: (R22)
  spln_nurb_knots:
    doc: array of knot values for NURB
    seq:
    - id: num
      type: u2
      doc: number of knot values
    - id: knots
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      repeat: expr
      repeat-expr: num
      doc: the NURB's knot values
  spln_nurb_weights:
    doc: array of weights for control points
    params:
    - id: ctx_spln_numpts
      type: s8
    seq:
    - id: spln_numpts_known
      size: 0
      valid:
        expr: ctx_spln_numpts >= 0
      doc: numpts of the enclosing SPLN record; outside SPLN the size cannot be known. (an error when
        it cannot be known)
    - id: weights
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: ctx_spln_numpts
      doc: one weight per control point
  prim_points:
    doc: array of control point indices (for NURB and bicubic surfaces, numpts = upts*vpts where there
      are vpts rows of upts indices)
    seq:
    - id: numpts
      type: u4
      doc: number of control point indices
    - id: points
      type: u4
      repeat: expr
      repeat-expr: numpts
      doc: (R22)
  prim_poly_smoothing:
    doc: The smoothing variable describes the type of normal smoothing to use when rendering polygons.
    seq:
    - id: smoothing
      type: u2
      enum: prim_poly_smoothing_enum
  prim_surf_basis:
    doc: basis index for u and v direction
    seq:
    - id: ubasis
      type: u2
      enum: sbas_basis_number_enum
      doc: (R30)
    - id: vbasis
      type: u2
      enum: sbas_basis_number_enum
      doc: (R30)
  prim_nurb_order:
    doc: order of NURB for both u and v directions
    seq:
    - id: uorder
      type: u2
      doc: order of the NURB in the u direction
    - id: vorder
      type: u2
      doc: order of the NURB in the v direction
  prim_contours:
    doc: contours for both u and v direction
    seq:
    - id: ucon
      type: u2
      doc: contours in the u direction
    - id: vcon
      type: u2
      doc: contours in the v direction
  prim_nurb_knots:
    doc: NURB knots for both u and v direction
    seq:
    - id: unum
      type: u2
      doc: number of knots in the u direction
    - id: vnum
      type: u2
      doc: number of knots in the v direction
    - id: uknots
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      repeat: expr
      repeat-expr: unum
      doc: the knots in the u direction
    - id: vknots
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      repeat: expr
      repeat-expr: vnum
      doc: the knots in the v direction
  prim_nurb_weights:
    doc: array of weights for control points (the source sizes it numupts*numvpts)
    params:
    - id: ctx_prim_numpts
      type: s8
    seq:
    - id: prim_numpts_known
      size: 0
      valid:
        expr: ctx_prim_numpts >= 0
      doc: numpts of the last PRIM_Points before, else the size cannot be known. (an error when it cannot
        be known)
    - id: weights
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: ctx_prim_numpts
      doc: one weight per control point, numupts*numvpts of them
  prim_texture_space:
    doc: Mapping limits in texture space
    seq:
    - id: umin
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: lowest u of the texture mapping
    - id: vmin
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: lowest v of the texture mapping
    - id: umax
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: highest u of the texture mapping
    - id: vmax
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: highest v of the texture mapping
  prim_prism:
    doc: 'extrusion of any contour by a specified length: index to hierarchy containing the contour and
      parent hierarchy determines the size'
    seq:
    - id: hierindex
      type: u4
      doc: (R22)
  prim_surface_revolution:
    doc: a contour spun around a specific axis
    seq:
    - id: axis
      type: u2
      enum: prim_revolution_axis_enum
      doc: 0 - X, 1 - Y, 2 - Z
    - id: anglerev
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
  prim_semi_infinite_space:
    doc: a plane whose normal (right hand rule) defines the direction in which the space extends
    seq:
    - id: vec_1
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 3
      doc: first vector spanning the plane (x, y, z); with vec2, its normal by the right-hand rule points
        where the space extends
    - id: vec_2
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 3
      doc: second vector spanning the plane (x, y, z)
  prim_ri_sphere:
    doc: sphere primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion
      by Steve Upstill, Addison Wesley)
    seq:
    - id: radius
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
    - id: zmin
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
    - id: zmax
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
    - id: thetamax
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
  prim_ri_cone:
    doc: cone primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion
      by Steve Upstill, Addison Wesley)
    seq:
    - id: radius
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
    - id: height
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
    - id: thetamax
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
  prim_ri_disk:
    doc: disk primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion
      by Steve Upstill, Addison Wesley)
    seq:
    - id: radius
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
    - id: height
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
    - id: thetamax
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
  prim_ri_cylinder:
    doc: cylinder primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan
      Companion by Steve Upstill, Addison Wesley)
    seq:
    - id: radius
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
    - id: zmin
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
    - id: zmax
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
    - id: thetamax
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
  prim_hyperboloid:
    doc: hyperboloid primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan
      Companion by Steve Upstill, Addison Wesley)
    seq:
    - id: point_1
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 3
      doc: one end of the line swept into the hyperboloid (x, y, z)
    - id: point_2
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 3
      doc: the other end of that line (x, y, z)
    - id: thetamax
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
  prim_ri_paraboloid:
    doc: paraboloid primitive ala RenderMan (the source prints 'cylinder primitive') (for details the
      source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
    seq:
    - id: radiusmax
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
    - id: zmin
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
    - id: zmax
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
    - id: thetamax
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
  prim_ri_torus:
    doc: torus primitive ala RenderMan (the source prints 'cylinder primitive') (for details the source
      refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
    seq:
    - id: majorrad
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      doc: radius of the torus's centre circle
    - id: minorrad
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      doc: radius of its tube
    - id: phimin
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      doc: where the tube's sweep starts
    - id: phimax
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      doc: where the tube's sweep ends
    - id: thetamax
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: the sweep about the z axis
  hier_type:
    doc: type of hierarchy
    seq:
    - id: type
      type: u4
      enum: hier_type_enum
  hier_custom_type_name:
    doc: name of custom hierarchy type (not null terminated)
    seq:
    - id: namelen
      type: u2
      doc: number of bytes in name
    - id: name
      type: str
      size: namelen
      doc: the custom hierarchy type's name (R9)
  hier_hier_status:
    doc: status of hierarchy
    seq:
    - id: status
      type: u4
  hier_bounding_box:
    doc: bounding box of hierarchy
    seq:
    - id: low
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      repeat: expr
      repeat-expr: 3
      doc: lowest corner of the hierarchy's bounding box (x, y, z)
    - id: high
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      repeat: expr
      repeat-expr: 3
      doc: highest corner (x, y, z)
  hier_lamp_type:
    doc: lamp type/behaviour
    seq:
    - id: lamptype
      type: u2
      enum: hier_lamp_type_enum
  hier_size:
    doc: size of axes
    seq:
    - id: size
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 3
      doc: the length of each of the node's axes (X, Y, Z; R33)
  hier_shear:
    doc: 'size of shear components: 0 - X-axis Y-component, 1 - X-axis Z-component, 2 - Y-axis X-component,
      3 - Y-axis Z-component, 4 - Z-axis X-component, 5 - Z-axis Y-component'
    seq:
    - id: shear
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 6
      doc: 'shear components: X-axis Y and Z, Y-axis X and Z, Z-axis X and Y'
  hier_local_origin:
    doc: position wrt. parent's space
    seq:
    - id: locorig
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 3
  hier_velocity:
    doc: velocity wrt. parent's space
    seq:
    - id: velocity
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 3
      doc: the node's velocity in its parent's space (x, y, z)
  hier_axes:
    doc: 'normalized axes: row 0 - X axis, row 1 - Y axis, row 2 - Z axis'
    seq:
    - id: axes
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 9
      doc: 'the node''s normalized axes in its parent''s space: row 0 X, row 1 Y, row 2 Z (R33)'
  hier_ypr_angles:
    doc: angles for yaw, pitch and roll
    seq:
    - id: yprang
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      repeat: expr
      repeat-expr: 3
  hier_xyz_angles:
    doc: angles for X, Y and Z-axis rotations in this order
    seq:
    - id: xyzang
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      repeat: expr
      repeat-expr: 3
  hier_translate:
    doc: translate last local origin using this vector
    seq:
    - id: trans
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 3
  hier_rel_ypr_angles:
    doc: relative angles for yaw, pitch and roll from last key-frame
    seq:
    - id: yprang
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      repeat: expr
      repeat-expr: 3
  hier_rel_xyz_angles:
    doc: relative angles for X, Y and Z-axis rotations in this order from last key-frame
    seq:
    - id: xyzang
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      repeat: expr
      repeat-expr: 3
  obsv_observer_hierarchy:
    doc: index to observer hierarchy
    seq:
    - id: index
      type: u4
      doc: (R22)
  obsv_target_hierarchy:
    doc: index to target hierarchy
    seq:
    - id: index
      type: u4
      doc: (R22)
  obsv_observer:
    doc: location of observer/camera
    seq:
    - id: observer
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 3
      doc: where the observer (camera) is (x, y, z)
  obsv_target:
    doc: location of target
    seq:
    - id: target
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 3
      doc: where it looks (x, y, z)
  obsv_distance:
    doc: distance to focal plane
    seq:
    - id: distance
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 3
  obsv_orientation:
    doc: angles for yaw, pitch and roll of camera
    seq:
    - id: yprang
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      repeat: expr
      repeat-expr: 3
  obsv_tilt:
    doc: tilt angle of camera
    seq:
    - id: tilt
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
  obsv_field_of_view:
    doc: field of view, in ANGLEUNITS (the source repeats OBSV_Separation's 'FLOAT separation; separation
      (for stereo)')
    seq:
    - id: fieldofview
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: (R20)
  obsv_recording_medium:
    doc: width/height of recording medium ie. 35mm film, CCD, etc.
    seq:
    - id: recwidth
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: width of the recording medium (35 mm film, a CCD...)
    - id: recheight
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: height of the recording medium
  obsv_focal_length:
    doc: 'focal length of lens : mm'
    seq:
    - id: focal_length
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: focal length of the lens, in mm
  obsv_aperture:
    doc: size of aperture in mm
    seq:
    - id: aperture
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: size of the aperture, in mm
  obsv_stop_number:
    doc: stop number
    seq:
    - id: stopnum
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: the stop number (f-number)
  obsv_shutter_speed:
    doc: shutter speed
    seq:
    - id: shutspeed
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: the shutter speed
  obsv_separation:
    doc: view separation (for stereoscopic views)
    seq:
    - id: separation
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: view separation for stereoscopic views
  disp_window_parms:
    doc: parameters of windows in virtual screen coordinates
    seq:
    - id: left
      type: s2
      doc: the window's left edge, in virtual screen coordinates
    - id: top
      type: s2
      doc: its top edge
    - id: width
      type: s2
      doc: its width
    - id: height
      type: s2
      doc: its height
  disp_view_status:
    doc: status of display
    seq:
    - id: viewstatus
      type: u4
  disp_frame_rate:
    doc: framerate in display
    seq:
    - id: framerate
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: frame rate of the display
  back_ground_texture:
    doc: index to ground texture
    seq:
    - id: texindex
      type: u4
      doc: (R22)
  back_sky_texture:
    doc: index to sky texture
    seq:
    - id: texindex
      type: u4
      doc: (R22)
  back_enviro_texture:
    doc: index to environment texture
    seq:
    - id: texindex
      type: u4
      doc: (R22)
  attr_colour_size:
    doc: number of colour components for attribute
    seq:
    - id: cols
      type: u2
      doc: number of colour components of the colours after it in the record (ctx.cols, R18)
  attr_diffuse:
    doc: diffuse colour components
    params:
    - id: ctx_cols
      type: s8
    seq:
    - id: diffuse
      type:
        switch-on: _root.attfloat_variant
        cases:
          1: f4
          4: charstring
          5: u1
          6: u2
          7: u4
      repeat: expr
      repeat-expr: ctx_cols
      doc: diffuse colour, one value per colour component (R18)
  attr_reflect:
    doc: reflected colour components
    params:
    - id: ctx_cols
      type: s8
    seq:
    - id: reflect
      type:
        switch-on: _root.attfloat_variant
        cases:
          1: f4
          4: charstring
          5: u1
          6: u2
          7: u4
      repeat: expr
      repeat-expr: ctx_cols
      doc: reflected colour, one value per colour component (R18)
  attr_transmit:
    doc: transmitted colour components
    params:
    - id: ctx_cols
      type: s8
    seq:
    - id: transmit
      type:
        switch-on: _root.attfloat_variant
        cases:
          1: f4
          4: charstring
          5: u1
          6: u2
          7: u4
      repeat: expr
      repeat-expr: ctx_cols
      doc: transmitted colour, one value per colour component (R18)
  attr_ambient:
    doc: ambient colour components
    params:
    - id: ctx_cols
      type: s8
    seq:
    - id: ambient
      type:
        switch-on: _root.attfloat_variant
        cases:
          1: f4
          4: charstring
          5: u1
          6: u2
          7: u4
      repeat: expr
      repeat-expr: ctx_cols
      doc: ambient colour, one value per colour component (R18)
  attr_illumin:
    doc: illuminated colour components
    params:
    - id: ctx_cols
      type: s8
    seq:
    - id: illumin
      type:
        switch-on: _root.attfloat_variant
        cases:
          1: f4
          4: charstring
          5: u1
          6: u2
          7: u4
      repeat: expr
      repeat-expr: ctx_cols
      doc: illuminated (self-lit) colour, one value per colour component (R18)
  attr_opacity:
    doc: opacity (the source repeats 'illuminated colour components')
    seq:
    - id: opacity
      type:
        switch-on: _root.attfloat_variant
        cases:
          1: f4
          4: charstring
          5: u1
          6: u2
          7: u4
      doc: opacity (the source repeats 'illuminated colour components' here)
  attr_index_refract:
    doc: indices of refraction for each colour components
    params:
    - id: ctx_cols
      type: s8
    seq:
    - id: indexref
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      repeat: expr
      repeat-expr: ctx_cols
      doc: index of refraction, one per colour component (R18)
  attr_spec_high_light:
    doc: parameters for specular highlights
    seq:
    - id: specularpercent
      type:
        switch-on: _root.attfloat_variant
        cases:
          1: f4
          4: charstring
          5: u1
          6: u2
          7: u4
      doc: strength of the specular highlight
    - id: roughness
      type:
        switch-on: _root.attfloat_variant
        cases:
          1: f4
          4: charstring
          5: u1
          6: u2
          7: u4
      doc: roughness of the surface for the specular highlight
  attr_phong_high_light:
    doc: parameters for Phong highlights
    seq:
    - id: phongpercent
      type:
        switch-on: _root.attfloat_variant
        cases:
          1: f4
          4: charstring
          5: u1
          6: u2
          7: u4
      doc: strength of the Phong highlight
    - id: phongsize
      type:
        switch-on: _root.attfloat_variant
        cases:
          1: f4
          4: charstring
          5: u1
          6: u2
          7: u4
      doc: size (exponent) of the Phong highlight
  attr_highlight_colour:
    doc: highlight colour components
    params:
    - id: ctx_cols
      type: s8
    seq:
    - id: highlight
      type:
        switch-on: _root.attfloat_variant
        cases:
          1: f4
          4: charstring
          5: u1
          6: u2
          7: u4
      repeat: expr
      repeat-expr: ctx_cols
      doc: highlight colour, one value per colour component (R18)
  attr_light_intensity:
    doc: intensity of light source
    seq:
    - id: intensity
      type:
        switch-on: _root.attfloat_variant
        cases:
          1: f4
          4: charstring
          5: u1
          6: u2
          7: u4
      doc: intensity of the light source
  attr_light_direction:
    doc: direction of light source
    seq:
    - id: dir
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: 3
      doc: direction of the light source (x, y, z)
  attr_cone_light:
    doc: parameters for conic light source
    seq:
    - id: coneangle
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
    - id: conedeltaangle
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
    - id: beamdistrib
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: how the beam's intensity is distributed across the cone
  attr_area_light:
    doc: sample grid size for area light source
    seq:
    - id: width
      type: u2
      doc: samples across the area light's grid
    - id: height
      type: u2
      doc: samples down the grid
  attr_fog:
    doc: 'fog parameters: fog colours and distance to start fog'
    params:
    - id: ctx_cols
      type: s8
    seq:
    - id: col
      type:
        switch-on: _root.attfloat_variant
        cases:
          1: f4
          4: charstring
          5: u1
          6: u2
          7: u4
      repeat: expr
      repeat-expr: ctx_cols
      doc: fog colour, one value per colour component (R18)
    - id: mindist
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
  attr_depth_cue:
    doc: 'depth cue parameters: min. and max. distance over which depth cueing will occur'
    params:
    - id: ctx_cols
      type: s8
    seq:
    - id: col
      type:
        switch-on: _root.attfloat_variant
        cases:
          1: f4
          4: charstring
          5: u1
          6: u2
          7: u4
      repeat: expr
      repeat-expr: ctx_cols
      doc: depth-cue colour, one value per colour component (R18)
    - id: mindist
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
    - id: maxdist
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
  attr_environ_illumin:
    doc: ambient illumination color components
    params:
    - id: ctx_cols
      type: s8
    seq:
    - id: illum
      type:
        switch-on: _root.attfloat_variant
        cases:
          1: f4
          4: charstring
          5: u1
          6: u2
          7: u4
      repeat: expr
      repeat-expr: ctx_cols
      doc: ambient illumination of the environment, one value per colour component (R18)
  attr_env_index_refract:
    doc: index of refraction of the environment
    seq:
    - id: index
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: index of refraction of the environment
  txtr_default:
    doc: 'index to default attribute: serves as a base attribute to provide defaults to values not modified
      by additional texture tags'
    seq:
    - id: attindex
      type: u4
      doc: (R22)
  txtr_render_type:
    doc: tags following this one will define textures for the specified type of rendering
    seq:
    - id: rendertype
      type: u4
  txtr_space:
    doc: the size of texture space
    seq:
    - id: size
      type: u2
      doc: dimensions of the texture space for the tags after it in the record (ctx.size, R18)
  txtr_bounding_box:
    doc: bounding box of n-dimensional texture space
    params:
    - id: ctx_size
      type: s8
    seq:
    - id: low
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: ctx_size
      doc: lowest corner of the n-dimensional texture space (R18)
    - id: high
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: ctx_size
      doc: highest corner (R18)
  txtr_center:
    doc: limits of n-dimensional texture space
    params:
    - id: ctx_size
      type: s8
    seq:
    - id: cen
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: ctx_size
      doc: limits (centre) of the n-dimensional texture space (R18)
  txtr_bit_map:
    doc: bitmap texture
    seq:
    - id: namelen
      type: u2
      doc: number of bytes in name
    - id: name
      type: str
      size: namelen
      doc: (not null terminated) (R9)
    - id: channel
      type: u2
      doc: the bitmap's channel (the source does not say more; converters write 0, R34)
  txtr_checker:
    doc: checker texture
    params:
    - id: ctx_size
      type: s8
    seq:
    - id: scale
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: ctx_size
      doc: size of a square in each dimension of texture space (R18)
    - id: att
      type: u4
      repeat: expr
      repeat-expr: 2
      doc: (R22)
  txtr_gradient:
    doc: gradient texture
    params:
    - id: ctx_size
      type: s8
    seq:
    - id: att
      type: u4
      repeat: expr
      repeat-expr: ctx_size * 2
      doc: (R18, R22)
  txtr_brick:
    doc: brick texture
    params:
    - id: ctx_size
      type: s8
    seq:
    - id: mortscale
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      doc: thickness of mortar
    - id: scale
      type:
        switch-on: _root.coorfloat_variant
        cases:
          1: f4
          2: f8
          3: ieee_extended
          4: charstring
      repeat: expr
      repeat-expr: ctx_size
      doc: size of brick (R18)
    - id: attindex
      type: u4
      repeat: expr
      repeat-expr: 2
      doc: (R22)
  txtr_wood:
    doc: 'wood texture: indices to attributes for light-coloured wood, dark-coloured wood and base attributes'
    seq:
    - id: ringscale
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: the source types it lower-case `float` (R5)
    - id: lightcolour
      type: u4
      doc: (R22)
    - id: darkcolour
      type: u4
      doc: (R22)
  txtr_wave:
    doc: wave normal mapping
    seq:
    - id: displacement
      type: s2
      doc: whether the wave displaces the surface, or only its normals (BOOL) (R5)
    - id: phase
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: phase of the wave
    - id: amplitude
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: amplitude of the wave
    - id: wavelength
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: wavelength of the wave
    - id: damping
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: damping of the wave
  txtr_bump_map:
    doc: bump map texture (requires TXTR_BitMap tag to precede it)
    seq:
    - id: minheight
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: height the bitmap's lowest value gives
    - id: maxheight
      type:
        switch-on: _root.float_variant
        cases:
          1: f4
          4: charstring
      doc: height its highest value gives
  pref_text:
    doc: PREF lines (R12), each `NAME=VALUE` and a newline; the last value of a name counts (R4).
    seq:
    - id: lines
      type: pref_line(_index)
      terminator: 10
      repeat: eos
    instances:
      coorfloat_variant:
        value: 'lines.size == 0 ? 1 : lines.last.coorfloat_variant'
      timefloat_variant:
        value: 'lines.size == 0 ? 1 : lines.last.timefloat_variant'
      attfloat_variant:
        value: 'lines.size == 0 ? 1 : lines.last.attfloat_variant'
      float_variant:
        value: 'lines.size == 0 ? 1 : lines.last.float_variant'
  pref_line:
    params:
    - id: idx
      type: s4
    seq:
    - id: name
      type: str
      terminator: 61
      eos-error: false
    - id: value
      type: str
      size-eos: true
    instances:
      coorfloat_variant:
        value: 'name == "COORFLOAT" ? (value == "IEEESINGLE" ? 1 : value == "IEEEDOUBLE" ? 2 : value ==
          "IEEEEXTENDED" ? 3 : value == "CHARSTRING" ? 4 : 0) : idx == 0 ? 1 : _parent.lines[idx - 1].coorfloat_variant.as<s4>'
      timefloat_variant:
        value: 'name == "TIMEFLOAT" ? (value == "IEEESINGLE" ? 1 : value == "CHARSTRING" ? 4 : value ==
          "ULONGINT" ? 7 : 0) : idx == 0 ? 1 : _parent.lines[idx - 1].timefloat_variant.as<s4>'
      attfloat_variant:
        value: 'name == "ATTFLOAT" ? (value == "IEEESINGLE" ? 1 : value == "CHARSTRING" ? 4 : value ==
          "UBYTE" ? 5 : value == "UWORDINT" ? 6 : value == "ULONGINT" ? 7 : 0) : idx == 0 ? 1 : _parent.lines[idx
          - 1].attfloat_variant.as<s4>'
      float_variant:
        value: 'name == "FLOAT" ? (value == "IEEESINGLE" ? 1 : value == "CHARSTRING" ? 4 : 0) : idx ==
          0 ? 1 : _parent.lines[idx - 1].float_variant.as<s4>'
  lined_text:
    doc: 'Text of lines, each ending in a newline (R12): `text` whole, and its `lines`.'
    seq:
    - id: text
      type: str
      size-eos: true
    instances:
      lines:
        pos: 0
        type: str
        terminator: 10
        repeat: eos
  ieee_extended:
    doc: The 68881 96-bit extended float (R7), kept as its three parts.
    seq:
    - id: sign_exponent
      type: u2
      doc: sign bit and 15-bit exponent (bias 16383)
    - id: spare
      type: u2
      doc: zero on write, kept as read
    - id: mantissa
      type: u8
      doc: 64 bits with an explicit integer bit
  charstring:
    doc: 'A number written in ASCII decimal (R8): its length, then its text.'
    seq:
    - id: len_text
      type: u2
    - id: text
      type: str
      size: len_text
enums:
  float_variant:
    0: not_in_the_kinds_list
    1: ieeesingle
    2: ieeedouble
    3: ieeeextended
    4: charstring
    5: ubyte
    6: uwordint
    7: ulongint
  tag_id:
    0: ob3d_name
    1: ob3d_parent
    2: ob3d_clone
    3: ob3d_rel_surf
    4: ob3d_time_stamp
    5: ob3d_cycle
    6: ob3d_interpolation
    7: ob3d_texture
    8: ob3d_script
    65536: vert_position
    65537: vert_velocity
    131072: spln_basis
    131073: spln_nurb_order
    131074: spln_trim_surf
    131075: spln_nurb_knots
    131076: spln_nurb_weights
    196608: prim_points
    196609: prim_poly_smoothing
    200704: prim_surf_basis
    200705: prim_nurb_order
    200706: prim_contours
    200707: prim_nurb_knots
    200708: prim_nurb_weights
    200709: prim_texture_space
    204800: prim_rectangular_solid
    204801: prim_ellipsoid
    204802: prim_prism
    204803: prim_surface_revolution
    204804: prim_semi_infinite_space
    204805: prim_ri_sphere
    204806: prim_ri_cone
    204807: prim_ri_disk
    204808: prim_ri_cylinder
    204809: prim_hyperboloid
    204810: prim_ri_paraboloid
    204811: prim_ri_torus
    262144: hier_type
    262145: hier_custom_type_name
    262146: hier_hier_status
    262147: hier_bounding_box
    262148: hier_lamp_type
    262149: hier_size
    262150: hier_shear
    262151: hier_local_origin
    262152: hier_velocity
    262153: hier_axes
    262154: hier_ypr_angles
    262155: hier_xyz_angles
    262156: hier_translate
    262157: hier_rel_ypr_angles
    262158: hier_rel_xyz_angles
    327680: obsv_observer_hierarchy
    327681: obsv_target_hierarchy
    327682: obsv_observer
    327683: obsv_target
    327684: obsv_distance
    327685: obsv_orientation
    327686: obsv_tilt
    327687: obsv_field_of_view
    327688: obsv_recording_medium
    327689: obsv_focal_length
    327690: obsv_aperture
    327691: obsv_stop_number
    327692: obsv_shutter_speed
    327693: obsv_separation
    393216: disp_window_parms
    393217: disp_view_status
    393218: disp_frame_rate
    458752: back_ground_texture
    458753: back_sky_texture
    458754: back_enviro_texture
    524288: attr_colour_size
    524289: attr_diffuse
    524290: attr_reflect
    524291: attr_transmit
    524292: attr_ambient
    524293: attr_illumin
    524294: attr_opacity
    524295: attr_index_refract
    528384: attr_spec_high_light
    528385: attr_phong_high_light
    528386: attr_highlight_colour
    532480: attr_light_intensity
    532481: attr_light_direction
    532482: attr_cone_light
    532483: attr_area_light
    536607: attr_fog
    536608: attr_depth_cue
    536609: attr_environ_illumin
    536610: attr_env_index_refract
    589824: txtr_default
    589825: txtr_render_type
    589826: txtr_space
    589827: txtr_bounding_box
    589828: txtr_center
    589829: txtr_bit_map
    593920: txtr_checker
    593921: txtr_gradient
    593922: txtr_brick
    593923: txtr_wood
    598016: txtr_wave
    598017: txtr_bump_map
  hier_type_enum:
    0: ht_empty
    1: ht_path
    2: ht_object
    4: ht_csgobject
    5: ht_lamp
    6: ht_custom
    10: ht_sysobjects
  hier_lamp_type_enum:
    0: directional
    1: point
    2: conical
    3: cylindrical
    4: area
  prim_poly_smoothing_enum:
    0: none
    1: phong
  prim_revolution_axis_enum:
    0: x
    1: y
    2: z
  sbas_basis_number_enum:
    0: bezier
    1: bspline
    2: catmull_rom
