"""3-D scenes in and out: the scene model, OB3D documents to scenes and back,
glTF, OBJ with MTL, side files beside an input, and the preview renderer."""
