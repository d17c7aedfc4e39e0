#!/usr/bin/env bash
# Builds the JSON loaders' fuzz target (station, profile, register map, run
# manifest: fuzz_json_loaders.cpp, one binary) with clang's libFuzzer
# (+ASan/UBSan) and runs a bounded, seeded session per loader from the corpus
# in the tree (tests/fuzz/corpus/<loader>, plus the files in resources/). The
# sources compile two at a time. Exit 77 (a CTest skip) when clang, the
# libFuzzer runtime or Qt's pkg-config is missing.
#   run_fuzz_loaders.sh SOURCE_DIR WORK_DIR SECONDS_PER_LOADER
# $IMUALIGN_FUZZ_SECONDS, when set, replaces SECONDS_PER_LOADER (a longer
# session by hand: IMUALIGN_FUZZ_SECONDS=600 ctest -R fuzz_json_loaders).
set -euo pipefail
src=$1 work=$2 seconds=${IMUALIGN_FUZZ_SECONDS:-${3:-15}}
cxx=$(command -v clang++-14 || command -v clang++ || true)
if [ -z "$cxx" ]; then echo "SKIP: no clang++ for libFuzzer"; exit 77; fi
if ! qt=$(pkg-config --cflags --libs Qt6Core 2> /dev/null); then echo "SKIP: no pkg-config for Qt6Core"; exit 77; fi
mkdir -p "$work/obj"
rm -f "$work"/build*.log
flags=(-std=c++20 -O1 -gline-tables-only -fPIC -fsanitize=address,undefined -fno-sanitize-recover=undefined
       -I"$src/core/include" -I"$src/devices/include" -I/usr/include/eigen3 $(pkg-config --cflags Qt6Core))
sources=(core/profile.cpp core/profile_thermal.cpp core/thermal_soak.cpp core/errors.cpp core/input_file.cpp core/id_text.cpp core/imu_frame.cpp core/table_geometry.cpp
         devices/station_config.cpp devices/slot_stream.cpp devices/register_map.cpp devices/run_manifest.cpp
         devices/chamber_map.cpp devices/register_codec.cpp)
missing_runtime() { grep -q "libclang_rt.fuzzer" "$work"/build*.log; }
objs=()
pids=()
for s in "${sources[@]}"; do
  o="$work/obj/$(echo "$s" | tr / _).o"
  "$cxx" "${flags[@]}" -fsanitize=fuzzer-no-link -c "$src/$s" -o "$o" 2> "$work/build-$(basename "$o").log" &
  pids+=($!)
  objs+=("$o")
  if ((${#pids[@]} >= 2)); then  # two compilers at a time
    wait "${pids[0]}" || { missing_runtime && { echo "SKIP: libFuzzer runtime missing"; exit 77; }; cat "$work"/build*.log; exit 1; }
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do
  wait "$p" || { missing_runtime && { echo "SKIP: libFuzzer runtime missing"; exit 77; }; cat "$work"/build*.log; exit 1; }
done
bin="$work/fuzz_json_loaders"
if ! "$cxx" "${flags[@]}" -fsanitize=fuzzer "$src/tests/fuzz/fuzz_json_loaders.cpp" "${objs[@]}" \
      $(pkg-config --libs Qt6Core) -o "$bin" 2> "$work/build-link.log"; then
  if missing_runtime; then echo "SKIP: libFuzzer runtime missing"; exit 77; fi
  cat "$work"/build*.log; exit 1
fi
names=(station profile map manifest)
seeds=("$src/resources/stations" "$src/resources/profiles" "$src/resources/maps" "")
status=0
for k in 0 1 2 3; do
  name=${names[$k]}
  corpus="$work/corpus-$name"
  mkdir -p "$corpus"
  cp "$src/tests/fuzz/corpus/$name/"* "$corpus/" 2> /dev/null || true
  if [ -n "${seeds[$k]}" ]; then cp "${seeds[$k]}"/*.json "$corpus/"; fi
  echo "== fuzz_json_loaders, $name: $seconds s"
  IMUALIGN_FUZZ_LOADER=$name "$bin" -seed=1 -max_total_time="$seconds" -max_len=16384 -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 \
    -dict="$src/tests/fuzz/json.dict" "$corpus" || status=$?
  [ "$status" -eq 0 ] || exit "$status"
done
