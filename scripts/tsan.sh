#!/usr/bin/env bash
# Builds the CPU backend, the thread pool and the multi-stream tracker with
# ThreadSanitizer into build-tsan/ and runs their tests there: the threaded
# backend against the one-thread one, whole frames over worker threads, the
# tracker and its loss recovery, trainings beside tracking. Exits non-zero
# on any build failure, failed test or data-race report.
set -euo pipefail

usage() {
  cat <<'USAGE'
usage: scripts/tsan.sh [--build-only] [CTEST_ARGS...]

Configures build-tsan/ with g++ -fsanitize=thread -O1 -g (only the tests/src
folder: no Vulkan, whose uninstrumented drivers ThreadSanitizer cannot
see into), builds the threaded tests and runs them with ctest -j 2 and
TSAN_OPTIONS=halt_on_error=1. Extra arguments go to ctest.

Environment:
  CCA_TSAN_JOBS   build jobs (default: nproc)
USAGE
}

source "$(dirname "$0")/lib/common.sh"
parse_build_and_ctest_args "$@"

cd "$(dirname "$0")/.."
build=build-tsan
tests=(thread_pool_test cpu_backend_threads_test whole_frame_test tracker_test loss_recovery_test async_training_test)
start=$SECONDS
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_FLAGS="-fsanitize=thread" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" -DCCA_WERROR="${CCA_WERROR:-ON}" \
  -DCCA_WITH_DLIB=OFF -DCCA_TEST_MODULES=src >/dev/null
cmake --build "$build" -j "${CCA_TSAN_JOBS:-$(nproc)}" --target "${tests[@]}"
built=$SECONDS
echo "tsan.sh: built in $((built - start)) s" >&2
((build_only)) && exit 0

export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
regex="^($(IFS='|'; echo "${tests[*]}"))\$"
status=0
# Every test of those executables: ctest labels each test with its executable's name.
ctest --test-dir "$build" -j 2 --output-on-failure -L "$regex" "${ctest_args[@]}" || status=$?
echo "tsan.sh: tests in $((SECONDS - built)) s, $((SECONDS - start)) s in all" >&2
exit "$status"
