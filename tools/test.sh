#!/usr/bin/env bash
# Sets up (Debian packages), builds in Release and runs the whole test suite with ctest.
#   TUNER_CMAKE_ARGS      more cmake arguments, split on spaces (.ci/run turns the features ON
#                         with them, so a missing dependency fails the configure)
#   TUNER_REQUIRED_TESTS  ctest entries that must be registered (space-separated names): one
#                         missing (its feature dropped, its folder skipped) fails before the run
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
read -r -a extra_cmake_args <<< "${TUNER_CMAKE_ARGS:-}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${extra_cmake_args[@]}"
cmake --build build -j"$(nproc)"
registered=$(ctest --test-dir build -N)
for name in ${TUNER_REQUIRED_TESTS:-}; do
  if ! grep -Eq "Test +#[0-9]+: ${name}\$" <<< "$registered"; then
    echo "tools/test.sh: the ctest entry '${name}' is not registered (a feature's tests dropped)" >&2
    exit 1
  fi
done
ctest --test-dir build -j"$(nproc)" --output-on-failure
