"""ob3dgen: the schema loader, model, emitters and ``ob3d`` CLI of the ob3d toolkit."""

__version__ = "0.1.0"
