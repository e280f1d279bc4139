#!/usr/bin/env bash
# ctest install_package: installs the build into a temporary prefix, builds the downstream
# project examples/cpp against it (find_package(gts COMPONENTS core)), runs it, and imports
# the Python module from the prefix. The paper step must give y(10) = 1.999505304 (1e-8).
#   check_install.sh SOURCE_DIR BUILD_DIR [PYTHON]
set -euo pipefail
src=$1 build=$2 py=${3:-python3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log"
test -f "$tmp/prefix/lib/cmake/gts/gtsConfig.cmake"
test -f "$tmp/prefix/include/gts/sim/simulate.hpp"
test -x "$tmp/prefix/bin/gts"
cmake -S "$src/examples/cpp" -B "$tmp/example" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
      -DCMAKE_BUILD_TYPE=Release > "$tmp/configure.log"
cmake --build "$tmp/example" > "$tmp/build.log"
out=$("$tmp/example/paper_step")
echo "$out"
"$py" - "$out" <<'PY'
import sys
vals = dict(line.split() for line in sys.argv[1].splitlines())
y = float(vals["y(10)"])
assert abs(y - 1.999505304) < 1e-8, f"y(10) = {y}, expected 1.999505304"
PY
site="$tmp/prefix/lib/python3/dist-packages"
PYTHONPATH="$site" "$py" -c "
import gts, os
assert os.path.dirname(gts.__file__).startswith('$tmp/prefix'), gts.__file__
r = gts.simulate('embedded:paper_fl_step_rho20')
assert abs(r.theta_l[-1] - 1.999505304) < 1e-8, r.theta_l[-1]
print('python from the prefix:', gts.__file__, 'y(10) =', '%.9f' % r.theta_l[-1])
"
echo "install_package: ok"
