#!/usr/bin/env bash
# Builds the JSON loaders' fuzz targets (station, profile, register map, run
# manifest: fuzz_json_loaders.cpp) with clang's libFuzzer (+ASan/UBSan) and
# runs each for a bounded, seeded session from the corpus in the tree
# (tests/fuzz/corpus/<loader>, plus the files in resources/). Exit 77 (a
# CTest skip) when clang, the libFuzzer runtime or Qt's pkg-config is missing.
#   run_fuzz_loaders.sh SOURCE_DIR WORK_DIR SECONDS_PER_TARGET
set -euo pipefail
src=$1 work=$2 seconds=${3:-15}
cxx=$(command -v clang++-14 || command -v clang++ || true)
if [ -z "$cxx" ]; then echo "SKIP: no clang++ for libFuzzer"; exit 77; fi
if ! qt=$(pkg-config --cflags --libs Qt6Core 2> /dev/null); then echo "SKIP: no pkg-config for Qt6Core"; exit 77; fi
mkdir -p "$work/obj"
flags=(-std=c++20 -O1 -g -fPIC -fsanitize=address,undefined -fno-sanitize-recover=undefined
       -I"$src/core/include" -I"$src/devices/include" -I/usr/include/eigen3 $(pkg-config --cflags Qt6Core))
sources=(core/profile.cpp core/profile_thermal.cpp core/thermal_soak.cpp core/errors.cpp core/input_file.cpp core/id_text.cpp core/imu_frame.cpp core/table_geometry.cpp
         devices/station_config.cpp devices/slot_stream.cpp devices/register_map.cpp devices/run_manifest.cpp
         devices/chamber_map.cpp devices/register_codec.cpp)
objs=()
for s in "${sources[@]}"; do
  o="$work/obj/$(echo "$s" | tr / _).o"
  if ! "$cxx" "${flags[@]}" -fsanitize=fuzzer-no-link -c "$src/$s" -o "$o" 2>> "$work/build.log"; then
    if grep -q "libclang_rt.fuzzer" "$work/build.log"; then echo "SKIP: libFuzzer runtime missing"; exit 77; fi
    cat "$work/build.log"; exit 1
  fi
  objs+=("$o")
done
names=(station profile map manifest)
seeds=("$src/resources/stations" "$src/resources/profiles" "$src/resources/maps" "")
status=0
for k in 0 1 2 3; do
  name=${names[$k]}
  bin="$work/fuzz_${name}_loader"
  if ! "$cxx" "${flags[@]}" -fsanitize=fuzzer -DFUZZ_LOADER=$k "$src/tests/fuzz/fuzz_json_loaders.cpp" "${objs[@]}" \
        $(pkg-config --libs Qt6Core) -o "$bin" 2>> "$work/build.log"; then
    if grep -q "libclang_rt.fuzzer" "$work/build.log"; then echo "SKIP: libFuzzer runtime missing"; exit 77; fi
    cat "$work/build.log"; exit 1
  fi
  corpus="$work/corpus-$name"
  mkdir -p "$corpus"
  cp "$src/tests/fuzz/corpus/$name/"* "$corpus/" 2> /dev/null || true
  if [ -n "${seeds[$k]}" ]; then cp "${seeds[$k]}"/*.json "$corpus/"; fi
  echo "== fuzz_${name}_loader: $seconds s"
  "$bin" -seed=1 -max_total_time="$seconds" -max_len=16384 -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 \
    -dict="$src/tests/fuzz/json.dict" "$corpus" || status=$?
  [ "$status" -eq 0 ] || exit "$status"
done
