#!/bin/bash -eu
# Build every fuzz target of the generated codecs into $OUT, each with a seed corpus
# of the conformance corpus, as OSS-Fuzz and ClusterFuzzLite call it: with $CC, $CXX,
# $CFLAGS, $CXXFLAGS, $LIB_FUZZING_ENGINE and $OUT set (and cargo on nightly with the
# sanitizer flags in RUSTFLAGS). Tested by tests/codecs/test_ossfuzz.py with those variables.
#
#   ob3d_c_decode      generated/c/fuzz/fuzz_decode.c: decode, encode, re-decode, validate,
#                      stream and view must agree on any input
#   ob3d_rust_decode   generated/rust/fuzz/fuzz_targets/decode.rs: the same for the Rust crate
cd "$(dirname "$0")/.."
C=generated/c

# the seed corpus: every file of the conformance corpus, valid and invalid
seeds=$(mktemp -d)
find conformance/corpus -name '*.ob3d' -exec cp {} "$seeds/" \;

objects=()
for src in "$C"/src/*.c "$C"/fuzz/fuzz_decode.c; do
  obj="$WORK/$(basename "$src" .c).o"
  $CC $CFLAGS -std=c99 -I"$C/include" -I"$C/src" -c "$src" -o "$obj"
  objects+=("$obj")
done
$CXX $CXXFLAGS "${objects[@]}" $LIB_FUZZING_ENGINE -lm -o "$OUT/ob3d_c_decode"
(cd "$seeds" && zip -q -r "$OUT/ob3d_c_decode_seed_corpus.zip" .)

# cargo fuzz puts the target under its target directory, for the host's triple
(cd generated/rust/fuzz && cargo fuzz build -O)
target="${CARGO_TARGET_DIR:-generated/rust/fuzz/target}"
cp "$target/x86_64-unknown-linux-gnu/release/decode" "$OUT/ob3d_rust_decode"
cp "$OUT/ob3d_c_decode_seed_corpus.zip" "$OUT/ob3d_rust_decode_seed_corpus.zip"
rm -rf "$seeds"
