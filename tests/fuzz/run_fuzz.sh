#!/usr/bin/env bash
# Builds the decoder fuzz target with clang's libFuzzer (+ASan/UBSan) and runs
# it for a bounded, seeded session. Exit 77 (a CTest skip) when clang or the
# libFuzzer runtime is missing.
#   run_fuzz.sh SOURCE_DIR WORK_DIR SECONDS
set -euo pipefail
src=$1 work=$2 seconds=${3:-20}
cxx=$(command -v clang++-14 || command -v clang++ || true)
if [ -z "$cxx" ]; then echo "SKIP: no clang++ for libFuzzer"; exit 77; fi
mkdir -p "$work/corpus"
bin="$work/fuzz_frame_decoder"
if ! "$cxx" -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
      -I"$src/core/include" -I/usr/include/eigen3 \
      "$src/tests/fuzz/fuzz_frame_decoder.cpp" "$src/core/imu_frame.cpp" -o "$bin" 2> "$work/build.log"; then
  if grep -q "libclang_rt.fuzzer" "$work/build.log"; then
    echo "SKIP: libFuzzer runtime missing (install libclang-rt-14-dev)"; exit 77
  fi
  cat "$work/build.log"; exit 1
fi
# Seed the corpus with real frames so the fuzzer starts from valid input.
printf '\xa5\x5a\x01\x28' > "$work/corpus/sync-header"
exec "$bin" -seed=1 -max_total_time="$seconds" -max_len=4096 -print_final_stats=1 \
  -dict="$src/tests/fuzz/frame.dict" "$work/corpus"
