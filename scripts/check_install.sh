#!/usr/bin/env bash
# scripts/check_install.sh BUILD_DIR: uses an installed cca-tracker as an
# outside project would. Installs BUILD_DIR into a temporary prefix P, then
#  - checks the layout (library, headers, CMake package, pkg-config file,
#    tools, Python package) and that no installed header reaches for an
#    internal one;
#  - builds examples/track_video against P alone (-DCMAKE_PREFIX_PATH=P) and
#    a one-file program through pkg-config, and configures a parent project
#    that takes the source tree in with add_subdirectory (nothing but the
#    library on by default, its build type left alone);
#  - makes a short video with P's cca-synth, tracks it with the example and
#    with P's cca-track, and compares the two;
#  - imports cca_tracker from P/lib/python3/dist-packages (and checks that it
#    loaded P's libcca_tracker, not the build tree's) and tracks the video.
# The Candide model is found by the locator (../shared/data, $CCA_CANDIDE_MODEL);
# $CCA_PYTHON is the Python with NumPy to track with (default python3).
# Registered with ctest as install_test. Exits non-zero on the first failure.
set -euo pipefail
[[ $# -eq 1 ]] || { echo "usage: scripts/check_install.sh BUILD_DIR" >&2; exit 2; }
build=$(cd "$1" && pwd)
source_dir=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/cca-check-install.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "check_install: error: $*" >&2; exit 1; }
step() { echo "check_install: $*"; }

step "installing $build into $prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log" >&2; fail "cmake --install failed"; }
libdir=$(sed -n 's/^libdir=\${prefix}\///p' "$(find "$prefix" -name cca-tracker.pc | head -1)")
[[ -n $libdir ]] || fail "no cca-tracker.pc installed"
for f in include/cca_tracker/cca_tracker.h include/cca_tracker/export.h "$libdir/libcca_tracker.so" \
         "$libdir/cmake/CcaTracker/CcaTrackerConfig.cmake" "$libdir/cmake/CcaTracker/CcaTrackerConfigVersion.cmake" \
         bin/cca-track bin/cca-synth bin/cca-eval lib/python3/dist-packages/cca_tracker/__init__.py; do
  [[ -e $prefix/$f ]] || fail "$f is not installed"
done
ls "$prefix"/lib/python3/dist-packages/cca_tracker/_core*.so >/dev/null 2>&1 || fail "the Python module is not installed"
if grep -h '#include "' "$prefix"/include/cca_tracker/*.h | grep -v '#include "cca_tracker/'; then
  fail "an installed header includes a header that is not installed"
fi
! grep -rqs "$source_dir" "$prefix/include" "$prefix/$libdir/cmake" "$prefix/$libdir/pkgconfig" ||
  fail "the installed headers or package files name the source tree"

step "building examples/track_video against $prefix alone"
cmake -S "$source_dir/examples/track_video" -B "$work/example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$work/example.log" ||
  { cat "$work/example.log" >&2; fail "configuring the example failed"; }
grep -q "^CcaTracker_DIR:PATH=$prefix/" "$work/example/CMakeCache.txt" || fail "the example did not find the package in $prefix"
cmake --build "$work/example" -j 2 >>"$work/example.log" || { cat "$work/example.log" >&2; fail "building the example failed"; }

step "building a program through pkg-config"
cat >"$work/version.cpp" <<'CPP'
#include <cca_tracker/version.h>
#include <cstdio>
int main() { std::printf("%s\n", cca_tracker::version().c_str()); }
CPP
pc_flags=$(PKG_CONFIG_PATH="$prefix/$libdir/pkgconfig" pkg-config --cflags --libs cca-tracker) || fail "pkg-config cannot read cca-tracker.pc"
# shellcheck disable=SC2086
c++ -std=c++20 "$work/version.cpp" -o "$work/version" $pc_flags -Wl,-rpath,"$prefix/$libdir" || fail "the pkg-config build failed"
"$work/version" | grep -Eq '^[0-9]+\.[0-9]+\.[0-9]+$' || fail "the pkg-config program did not print a version"

step "configuring a parent project that takes the source tree in with add_subdirectory"
mkdir -p "$work/parent"
cat >"$work/parent/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(parent LANGUAGES CXX)
add_subdirectory(${CCA_SOURCE} cca-tracker)
if(NOT TARGET CcaTracker::tracker)
  message(FATAL_ERROR "no CcaTracker::tracker")
endif()
foreach(target cca-track cca-bench cca_tracker_python api_test)
  if(TARGET ${target})
    message(FATAL_ERROR "${target} is built by default in a parent project")
  endif()
endforeach()
if(CMAKE_BUILD_TYPE)
  message(FATAL_ERROR "the build type was set to '${CMAKE_BUILD_TYPE}' for the parent")
endif()
CMAKE
cmake -S "$work/parent" -B "$work/parent/build" -G Ninja -DCCA_SOURCE="$source_dir" >"$work/parent.log" 2>&1 ||
  { cat "$work/parent.log" >&2; fail "add_subdirectory into a parent project failed"; }

step "tracking a synthetic video with the example and with cca-track"
"$prefix/bin/cca-synth" --out "$work/seq" --frames 6 --seed 3 >/dev/null 2>&1 || fail "cca-synth failed"
"$work/example/track_video" "$work/seq/video.mp4" "$work/seq/init.json" >"$work/example.txt" || fail "the example failed"
"$prefix/bin/cca-track" "$work/seq/video.mp4" --init "$work/seq/init.json" --out "$work/track.csv" 2>/dev/null ||
  fail "cca-track failed"
python3 - "$work/example.txt" "$work/track.csv" <<'PY' || fail "the example and cca-track disagree"
import csv, sys
lines = [l.split() for l in open(sys.argv[1])]
rows = list(csv.reader(open(sys.argv[2])))[1:]
assert len(lines) == len(rows) == 6, f"{len(lines)} lines printed, {len(rows)} CSV rows, 6 frames"
for line, row in zip(lines, rows):
    assert int(line[0]) == int(row[0]) and line[1] == row[2], (line[:2], row[:3])
    for printed, written in zip(line[2:], [row[3]] + row[4:19]):  # confidence, pose, animation units
        assert abs(float(printed) - float(written)) <= 1e-5 * max(1.0, abs(float(written))), (line, row)
PY

step "importing cca_tracker from $prefix"
PYTHONPATH="$prefix/lib/python3/dist-packages" python3 -c 'import cca_tracker' || fail "python3 cannot import cca_tracker"
# Tracking needs NumPy: the interpreter the build chose ($CCA_PYTHON, set by ctest).
PYTHONPATH="$prefix/lib/python3/dist-packages" "${CCA_PYTHON:-python3}" - "$prefix" "$work/seq" <<'PY' ||
  fail "the installed Python module does not work"
import os, sys
import cca_tracker
prefix, seq = sys.argv[1], sys.argv[2]
assert cca_tracker.__file__.startswith(prefix), cca_tracker.__file__
track = cca_tracker.track_video(os.path.join(seq, "video.mp4"), init=os.path.join(seq, "init.json"), backend="cpu")
assert len(track) == 6 and track.success.all(), track
libraries = [l.split()[-1] for l in open("/proc/self/maps") if "libcca_tracker.so" in l]
assert libraries and all(l.startswith(prefix) for l in libraries), libraries
PY
step "ok"
