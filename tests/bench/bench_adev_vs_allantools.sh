#!/usr/bin/env bash
# imualign adev against AllanTools on the same 10^7-line text file, side by
# side in one run (issue 17). Not a CTest test: the machine is shared, read
# the ratios, not the absolute times.
#
#   ALLANTOOLS_DIR=/path/to/allantools tests/bench/bench_adev_vs_allantools.sh [BUILD_DIR] [RUNS=5] [LINES=10000000]
#
# Whole command: `imualign adev FILE --kind oadev --taus octave --csv` against
# a Python process doing np.loadtxt + allantools.oadev(taus='octave') and
# printing the curve. Compute only: phase build + octave sweep, both after
# the data is in memory (bench_adev_compute against allantools.oadev).
# Needs numpy (Debian: python3-numpy) and a checkout of
# github:aewallin/allantools (never copied into this repository); PYTHON
# picks the interpreter (default /usr/bin/python3). The data file (seed
# 20261216, white rate noise at 2460 Hz, '%.10g') is generated once into
# $WORK (default /tmp/imualign-bench-adev).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=${1:-$here/../../build}
runs=${2:-5}
lines=${3:-10000000}
py=${PYTHON:-/usr/bin/python3}
work=${WORK:-/tmp/imualign-bench-adev}
: "${ALLANTOOLS_DIR:?set ALLANTOOLS_DIR to a checkout of github:aewallin/allantools}"
export ALLANTOOLS_DIR
imualign=$build/bin/imualign
compute=$build/bin/bench_adev_compute
for b in "$imualign" "$compute"; do
  [ -x "$b" ] || { echo "missing $b: cmake --build $build --target imualign bench_adev_compute" >&2; exit 2; }
done
mkdir -p "$work"
data=$work/rate_$lines.txt
if [ ! -s "$data" ]; then
  "$py" -c "
import numpy as np, sys
rng = np.random.default_rng(20261216)
np.savetxt(sys.argv[1], 0.2 + rng.normal(0.0, 0.005 * np.sqrt(2460.0), int(sys.argv[2])), fmt='%.10g')" "$data.part" "$lines"
  mv "$data.part" "$data"
fi
exec "$py" "$here/adev_allantools.py" bench "$data" 2460 "$runs" "$imualign" "$compute"
