# The build image: OSS-Fuzz's base builder with Rust (cargo-fuzz, nightly) and clang.
# The generated codecs are checked in, so building the fuzzers needs no Python.
FROM gcr.io/oss-fuzz-base/base-builder-rust
RUN apt-get update && apt-get install -y --no-install-recommends zip
COPY . $SRC/ob3d
WORKDIR $SRC/ob3d
COPY .clusterfuzzlite/build.sh $SRC/
