"""ob3dtools: the toolkit over the compiler (ob3dgen) and the generated Python codec
(ob3d): the ``ob3d`` command, the inspectors, the scene converters and the bench."""
