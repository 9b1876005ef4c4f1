"""The Blender extension: File > Import and File > Export of FORM OB3D.

``package`` builds the extension's zip (``ob3d blender build``) from the
files in ``extension/``, which run inside Blender and import ``bpy``, the
generated Python codec and the scene mapping (``ob3dtools.scene``), both
carried in the zip as wheels, and the schema frozen as JSON.
"""
