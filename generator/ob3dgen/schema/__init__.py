"""The schema layer: YAML with locations, the loader's passes, the typed model,
count expressions, and the differ between two versions."""
