#!/usr/bin/env bash
# Builds the whole project with AddressSanitizer and UndefinedBehaviorSanitizer
# into build-asan/ and runs the whole ctest suite there (CPU and lavapipe).
# Exits non-zero on any build failure, failed test or sanitizer report.
set -euo pipefail

usage() {
  cat <<'USAGE'
usage: scripts/sanitize.sh [--build-only] [CTEST_ARGS...]

Configures build-asan/ with g++ -fsanitize=address,undefined
-fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1 (line tables: the
reports name file and line, the build is ~10% faster than with -g), test
files and tools' main.cpp at -O0 (CCA_FRONT_END_FLAGS: argument parsing and
checks, half the build time, none of the run time), assertions on and
-Wno-maybe-uninitialized (GCC's false positives under ASan), builds every
target and runs `ctest -j 2` there with LP_NUM_THREADS=1, one entry per
test executable (<folder>/<executable>: `-R vk/` or `-L tracker_test` pick
them; a process under the sanitizers costs seconds to start and end). The one file
that is dlib's detector instantiated from its headers
(src/detect/dlib_detector.cpp) is third-party code and is compiled without
the sanitizers, at -O2.
Extra arguments go to ctest, e.g. `scripts/sanitize.sh -R vk/` .

Leaks inside the uninstrumented Vulkan loader, its layers, lavapipe and LLVM
are suppressed by tests/sanitizers/lsan.supp (with dlclose made a no-op by
tests/sanitizers/no_dlclose.c so those libraries can be named at exit), and
one overflow inside the validation layer by tests/sanitizers/asan.supp;
anything else is a failure.

Environment:
  CCA_ASAN_JOBS   build jobs (default: nproc)
  CMAKE_CXX_COMPILER_LAUNCHER  e.g. ccache (passed to the configure step)
USAGE
}

source "$(dirname "$0")/lib/common.sh"
parse_build_and_ctest_args "$@"

cd "$(dirname "$0")/.."
root=$(pwd)
build=build-asan
# GCC 12's -Wmaybe-uninitialized misfires under -fsanitize=address (its
# documentation warns of false positives; here in std::optional moves in
# src/detect at -O1), so it is off in this build only: the Release build
# keeps it, with -Werror.
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -Wno-maybe-uninitialized"
launcher=()
[[ -n "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ]] && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER="$CMAKE_CXX_COMPILER_LAUNCHER")

start=$SECONDS
# No Python module and no GStreamer element here: they would load the ASan
# runtime into an uninstrumented interpreter or gst-launch-1.0 (python_test,
# install_test and the gst tests run in the Release suite).
# RelWithDebInfo with its flags replaced: -O1 -g1 and no -DNDEBUG.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCCA_THIRD_PARTY_TEMPLATE_FLAGS="-fno-sanitize=all;-O2" -DCCA_FRONT_END_FLAGS=-O0 -DCCA_TEST_PER_CASE=OFF \
  -DCCA_WERROR="${CCA_WERROR:-ON}" -DCCA_TEST_MODULES= -DCCA_BUILD_PYTHON=OFF -DCCA_BUILD_GSTREAMER=OFF "${launcher[@]}" >/dev/null
cmake --build "$build" -j "${CCA_ASAN_JOBS:-$(nproc)}"
built=$SECONDS
echo "sanitize.sh: built in $((built - start)) s" >&2
((build_only)) && exit 0

# Keeps dlopen'ed Vulkan layers and drivers mapped until exit, so that their
# leaks carry a library name that lsan.supp can match (see no_dlclose.c).
cc -shared -fPIC -O1 -o "$build/libno_dlclose.so" tests/sanitizers/no_dlclose.c
export LD_PRELOAD="$root/$build/libno_dlclose.so${LD_PRELOAD:+:$LD_PRELOAD}"
# halt_on_error makes a report fail the test even in a tool that a CLI test
# runs as a child process (it inherits these variables).
# verify_asan_link_order=0: the preloaded library comes before the runtime.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1:verify_asan_link_order=0:suppressions=$root/tests/sanitizers/asan.supp"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LP_NUM_THREADS=1
status=0
ctest --test-dir "$build" -j 2 --output-on-failure "${ctest_args[@]}" || status=$?
echo "sanitize.sh: tests in $((SECONDS - built)) s, $((SECONDS - start)) s in all" >&2
exit "$status"
