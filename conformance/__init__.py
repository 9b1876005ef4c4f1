"""ob3d_conformance: the construct oracle, the corpus and the runners."""
