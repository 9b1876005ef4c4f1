# ClusterFuzzLite (and, with homepage, main_repo and contacts added when the project
# is public, OSS-Fuzz's projects/ob3d/): the C and Rust codecs' libFuzzer targets.
# C is the language OSS-Fuzz builds with its C/C++ tools; the image has Rust too.
language: c++
sanitizers:
  - address
  - undefined
