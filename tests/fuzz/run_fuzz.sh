#!/usr/bin/env bash
# Builds a fuzz target with clang's libFuzzer (+ASan/UBSan) and runs it for a
# bounded, seeded session. Exit 77 (a CTest skip) when clang or the libFuzzer
# runtime is missing.
#   run_fuzz.sh SOURCE_DIR WORK_DIR SECONDS [TARGET=fuzz_frame_decoder]
# ($IMUALIGN_FUZZ_SECONDS, when set, replaces SECONDS: a longer session by hand.)
# Targets: fuzz_frame_decoder (IMU stream decoders), fuzz_adev_reader (the
# Allan sample reader: text, float64, .npy, gzip; corpus in tests/fuzz/adev_corpus).
set -euo pipefail
src=$1 work=$2 seconds=${IMUALIGN_FUZZ_SECONDS:-${3:-20}} target=${4:-fuzz_frame_decoder}
cxx=$(command -v clang++-14 || command -v clang++ || true)
if [ -z "$cxx" ]; then echo "SKIP: no clang++ for libFuzzer"; exit 77; fi
mkdir -p "$work/corpus"
bin="$work/$target"
extra=()
case $target in
  fuzz_frame_decoder) sources=("$src/core/imu_frame.cpp"); extra=(-dict="$src/tests/fuzz/frame.dict") ;;
  fuzz_adev_reader) sources=("$src/core/allan_io.cpp" "$src/core/allan_io_text.cpp" "$src/core/allan_io_parallel.cpp" "$src/core/allan_io_binary.cpp"
                             "$src/core/errors.cpp" -lz) ;;
  *) echo "unknown fuzz target $target" >&2; exit 2 ;;
esac
if ! "$cxx" -std=c++20 -O1 -gline-tables-only -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
      -I"$src/core/include" -I/usr/include/eigen3 \
      "$src/tests/fuzz/$target.cpp" "${sources[@]}" -o "$bin" 2> "$work/build.log"; then
  if grep -q "libclang_rt.fuzzer" "$work/build.log"; then
    echo "SKIP: libFuzzer runtime missing (install libclang-rt-14-dev)"; exit 77
  fi
  cat "$work/build.log"; exit 1
fi
# Seed the corpus with valid input so the fuzzer starts from it.
case $target in
  fuzz_frame_decoder) printf '\xa5\x5a\x01\x28' > "$work/corpus/sync-header" ;;
  fuzz_adev_reader) cp "$src"/tests/fuzz/adev_corpus/* "$work/corpus/" ;;
esac
exec "$bin" -seed=1 -max_total_time="$seconds" -max_len=4096 -print_final_stats=1 "${extra[@]}" "$work/corpus"
