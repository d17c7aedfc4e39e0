#!/usr/bin/env bash
# The Debian package, checked (docs/install.md, "The package's test").
#   tst_package.sh build BUILD SOURCE WORK   cpack from the configured build into WORK/out, check the
#                                            control fields and contents, run lintian (no error; every
#                                            warning must be listed in docs/install.md)
#   tst_package.sh run BUILD SOURCE WORK     extract WORK/out/*.deb with dpkg-deb -x into a scratch root
#                                            and run its programs with the build and source trees hidden
#                                            (a private mount namespace lays empty tmpfs over both)
# Exit 0 passed, 1 failed.
set -euo pipefail

mode=$1 build=$(realpath -m "$2") src=$(realpath -m "$3") work=$(realpath -m "$4")

fail() { echo "tst_package: FAIL: $*" >&2; exit 1; }
need() { command -v "$1" >/dev/null || fail "$1 is missing (scripts/setup installs $2)"; }

build_package() {
  need cpack cmake; need dpkg-deb dpkg; need dpkg-shlibdeps dpkg-dev; need lintian lintian
  rm -rf "$work"; mkdir -p "$work/out"
  # The installed tree of the programs already built: no rebuild, no reconfigure.
  cpack --config "$build/CPackConfig.cmake" -B "$work/out" >"$work/cpack.log" 2>&1 || { cat "$work/cpack.log" >&2; fail "cpack"; }
  local deb; deb=$(ls "$work"/out/imualign_*_amd64.deb)
  echo "package: $deb ($(stat -c %s "$deb") bytes)"

  local depends; depends=$(dpkg-deb -f "$deb" Depends)
  echo "Depends: $depends"
  # dpkg-shlibdeps ran (Qt, libmodbus, zlib from the binaries) and the plugins' packages are there.
  for p in libqt6core6 libqt6widgets6 libmodbus5 zlib1g libqt6sql6-sqlite qt6-qpa-plugins; do
    grep -q "\b$p\b" <<<"$depends" || fail "Depends lacks $p"
  done

  dpkg-deb -c "$deb" | awk '{print $6}' >"$work/contents"
  for f in ./usr/bin/imualign ./usr/bin/imualign-gui ./usr/bin/imualign-sim ./usr/libexec/imualign-render \
           ./usr/share/imualign/profiles/short.json ./usr/share/imualign/stations/sim.json \
           ./usr/share/imualign/maps/imualign-sim.json ./usr/share/imualign/orientation/plus-z.png \
           ./usr/share/imualign/db/sqlite/0001_initial.sql ./usr/share/imualign/db/postgres/0001_initial.sql \
           ./usr/share/imualign/translations/imualign-gui_de.qm ./usr/share/imualign/translations/imualign-gui_zh_CN.qm \
           ./usr/share/applications/imualign-gui.desktop \
           ./usr/share/icons/hicolor/scalable/apps/imualign-gui.svg ./usr/share/man/man1/imualign.1.gz \
           ./usr/share/man/man1/imualign-gui.1.gz ./usr/share/man/man1/imualign-sim.1.gz \
           ./lib/systemd/system/imualign-sync.service ./usr/share/doc/imualign/copyright \
           ./usr/share/doc/imualign/changelog.gz ./usr/share/doc/imualign/examples/stations/coil-table-example.json \
           ./usr/share/doc/imualign/examples/maps/coil-table-example.json ./usr/share/doc/imualign/examples/central.json.example; do
    grep -qxF "$f" "$work/contents" || fail "the package lacks $f"
  done
  # Not enabled by default: no maintainer script (nothing runs systemctl enable).
  dpkg-deb --ctrl-tarfile "$deb" | tar -t | grep -E 'postinst|preinst|prerm|postrm' && fail "the package has maintainer scripts"

  # lintian: errors fail; warnings fail unless docs/install.md lists them with a reason.
  lintian --display-info "$deb" >"$work/lintian.txt" 2>&1 || true
  grep -v '^running with root privileges' "$work/lintian.txt" || true
  if grep -q '^E: ' "$work/lintian.txt"; then fail "lintian reports errors"; fi
  local tag
  for tag in $(awk '/^W: /{print $3}' "$work/lintian.txt" | sort -u); do
    grep -q "\`$tag\`" "$src/docs/install.md" || fail "lintian warning $tag is not listed in docs/install.md"
  done
  echo "tst_package build: passed"
}

# Runs inside the private mount namespace: the trees are hidden before this starts.
run_extracted() {
  local root=$1 scratch=$2 trees=$3
  if [ "$trees" = hidden ]; then
    [ ! -e "$src/CMakeLists.txt" ] || fail "the source tree is still visible"
    [ ! -e "$build/CMakeCache.txt" ] || fail "the build tree is still visible"
    echo "the build tree $build and the source tree $src are hidden"
  fi
  export HOME=$scratch/home PATH=/usr/bin:/bin LANG=C.UTF-8
  unset XDG_CONFIG_HOME XDG_DATA_HOME XDG_RUNTIME_DIR LD_LIBRARY_PATH QT_PLUGIN_PATH
  mkdir -p "$HOME"; cd "$scratch"
  local bin=$root/usr/bin

  local version; version=$("$bin/imualign" --version)
  echo "$version"
  grep -q '^imualign [0-9]' <<<"$version" || fail "--version: no version line"
  grep -qxF "data: $root/usr/share/imualign" <<<"$version" || fail "--version: not the extracted data directory"

  # The GUI finds its translations in the extracted tree: --help in German (core/data_dir.h, ui/translations.cpp).
  QT_QPA_PLATFORM=offscreen "$bin/imualign-gui" --lang de --help >gui-help-de.txt 2>&1 || fail "imualign-gui --lang de --help"
  grep -q 'Stationskonfiguration' gui-help-de.txt || { cat gui-help-de.txt >&2; fail "imualign-gui --lang de: no German (the .qm not found)"; }

  "$bin/imualign" budget --imu-misalignment-deg 1 --ledge-height-tol-mm 0.2 --package-width-mm 44 --ledge-width-mm 6 \
    --hole-diameter-mm 2.85 --screw-diameter-mm 2 --hole-spacing-mm 39.6,42.6 >budget.txt
  diff -u "$scratch/budget-built.txt" budget.txt || fail "budget: the extracted program prints otherwise than the build's"
  grep -q 'psi_T = .*1\.3043 deg' budget.txt || fail "budget: not Example 1's total (docs/cli.md: 1.3043 deg)"

  # imualign hands --plot to the extracted ../libexec/imualign-render (app/cli/render_exec.cpp).
  seq 1 400 | sed 's/$/.5/' >rate.txt
  "$bin/imualign" adev rate.txt --rate-hz 100 --plot plot.png >adev.txt || fail "adev --plot: the extracted renderer failed"
  [ "$(head -c 4 plot.png | od -An -c | tr -d ' ')" = '211PNG' ] || fail "adev --plot wrote no PNG"

  # --profile short reads the extracted data directory: its copy, marked here, is the one recorded.
  local rc=0
  "$bin/imualign" run --simulate --profile short --units PKG1,PKG2 --db "$scratch/results.sqlite" --json >run.json 2>run.err || rc=$?
  # Exit 1 with a result is a unit's verdict (on a loaded machine a simulated stream may drop
  # frames beyond the short profile's limit): the package ran the whole calibration. Anything
  # else (bad input 2, station fault 3, a crash, no result) is the package's failure.
  local result; result=$(grep '"event":"result"' run.json | tail -n 1 || true)
  [ "$rc" -le 1 ] && [ -n "$result" ] || { cat run.err >&2; fail "run --simulate --profile short exited $rc, result: ${result:0:400}"; }
  if [ "$rc" -eq 0 ]; then
    grep -q '"status":"passed"' <<<"$result" || fail "exit 0 but not passed: ${result:0:400}"
  else
    grep -q '"status":"failed"' <<<"$result" || fail "exit 1 but not failed: ${result:0:400}"
    echo "tst_package: NOTE: a unit failed its limits: $(grep -o '"failure_codes":\[[^]]*\]' <<<"$result" | head -n 1) (uptime: $(uptime))" >&2
  fi
  grep -q '"table_stopped":true' <<<"$result" || fail "the table was not stopped at the end: ${result:0:400}"
  "$bin/imualign" db history PKG1 --db "$scratch/results.sqlite" --json >history.json
  grep -q '"profile_version": "1.0.0+extracted"' history.json || fail "the run did not use the extracted profiles/short.json"
  echo "run --simulate --profile short: exit $rc, profile from $root/usr/share/imualign/profiles/short.json"
}

run_package() {
  local deb; deb=$(ls "$work"/out/imualign_*_amd64.deb 2>/dev/null) || fail "no package in $work/out (tst_package_build first)"
  scratch=$(mktemp -d /tmp/imualign-pkg.XXXXXX)
  trap 'rm -rf "$scratch"' EXIT
  dpkg-deb -x "$deb" "$scratch/root"
  sed -i 's/"profile_version": "1.0.0"/"profile_version": "1.0.0+extracted"/' "$scratch/root/usr/share/imualign/profiles/short.json"
  # The reference output, from the build tree, before it is hidden.
  "$build/bin/imualign" budget --imu-misalignment-deg 1 --ledge-height-tol-mm 0.2 --package-width-mm 44 --ledge-width-mm 6 \
    --hole-diameter-mm 2.85 --screw-diameter-mm 2 --hole-spacing-mm 39.6,42.6 >"$scratch/budget-built.txt"
  cp "${BASH_SOURCE[0]}" "$scratch/tst_package.sh"
  local ns=(unshare --mount --propagation private)
  [ "$(id -u)" -eq 0 ] || ns=(unshare --map-root-user --mount --propagation private)
  if command -v unshare >/dev/null && "${ns[@]}" true 2>/dev/null; then
    "${ns[@]}" bash -c 'set -e; mount -t tmpfs none "$2"; mount -t tmpfs none "$1"; shift 2; exec bash "$@"' _ \
      "$src" "$build" "$scratch/tst_package.sh" inside "$build" "$src" "$work" "$scratch/root" "$scratch" hidden
  else
    # No mount namespace (a container without CAP_SYS_ADMIN): the trees stay visible, and
    # the data directory line and the marked profile still show what the programs read.
    echo "tst_package: NOTE: no mount namespace here (${ns[*]}): the build and source trees stay visible" >&2
    bash "$scratch/tst_package.sh" inside "$build" "$src" "$work" "$scratch/root" "$scratch" visible
  fi
  echo "tst_package run: passed"
}

case $mode in
  build) build_package ;;
  run) run_package ;;
  inside) run_extracted "$5" "$6" "$7" ;;
  *) fail "unknown mode $mode" ;;
esac
