#!/usr/bin/env bash
# Builds and runs Pinocchio's side of the tree benchmark (see README.md).
#
#   bench/trees/run.sh [rounds] [reps]
#
# Environment:
#   PIN_VENV   the venv holding pip's `pin` 4.1 and `cmeel-eigen` (created and filled with
#              pip when it has no Pinocchio headers; default ~/.cache/jacobian-bench/pinvenv,
#              outside the repository)
#   PYTHON     the interpreter that creates the venv (default python3)
#   OUT        where the binaries go (default <repo>/target/trees-bench, ignored by git)
#   BUILD_ONLY if set, build the two binaries and stop
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
venv="${PIN_VENV:-$HOME/.cache/jacobian-bench/pinvenv}"
out="${OUT:-$repo/target/trees-bench}"

site() { "$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])'; }

# (a) Pinocchio 4.1 (its shared libraries and headers, Boost, urdfdom) and the headers of
# Eigen and urdfdom-headers that pin's wheels do not pull in, all from pip's cmeel packages.
if [ ! -x "$venv/bin/python" ]; then
    "${PYTHON:-python3}" -m venv "$venv"
fi
prefix="$(site)/cmeel.prefix"
if [ ! -f "$prefix/include/pinocchio/algorithm/jacobian.hpp" ] || [ ! -f "$prefix/include/eigen3/Eigen/Core" ] \
    || [ ! -f "$prefix/include/urdfdom_headers/urdf_model/model.h" ]; then
    "$venv/bin/pip" install --quiet "pin==4.1.0" "cmeel-eigen>=3.4,<3.5" "cmeel-urdfdom-headers>=3,<4"
    prefix="$(site)/cmeel.prefix"
fi

# (b) Compile: -O3, no -march=native (the Rust bench builds for baseline x86-64 too).
# Two builds of the same source: `lib` as a CMake consumer of pinocchio::pinocchio gets it
# (PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION: the algorithms run from libpinocchio_default.so,
# compiled by the wheel's build), and `inline` with the algorithms' templates instantiated in
# the harness itself at -O3.
mkdir -p "$out"
common=(-std=c++17 -O3 -DNDEBUG
    -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30
    -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12
    -DPINOCCHIO_WITH_URDFDOM -DPINOCCHIO_URDFDOM_HEADERS_MAJOR_VERSION=3
    -DPINOCCHIO_URDFDOM_HEADERS_MINOR_VERSION=0 -DPINOCCHIO_URDFDOM_HEADERS_PATCH_VERSION=0
    -I"$prefix/include" -I"$prefix/include/eigen3" -I"$prefix/include/urdfdom_headers"
    "$here/pinocchio_bench.cpp"
    -L"$prefix/lib" -Wl,-rpath,"$prefix/lib"
    -lpinocchio_parsers -lpinocchio_default)
echo "compiling against $prefix" >&2
g++ "${common[@]}" -DPINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION -o "$out/pinocchio_bench_lib"
g++ "${common[@]}" -o "$out/pinocchio_bench_inline"

[ -n "${BUILD_ONLY:-}" ] && exit 0

# (c) Run.
echo "## lib (algorithms from libpinocchio_default.so)"
"$out/pinocchio_bench_lib" "$repo/tests/trees" "$@"
echo "## inline (algorithms compiled in the harness)"
"$out/pinocchio_bench_inline" "$repo/tests/trees" "$@"
