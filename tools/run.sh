#!/usr/bin/env bash
# Sets up (Debian packages), builds in Release and runs the main job with its built-in defaults:
# tune the paper's MISMC with the modified cuckoo search on the 1 m step (tuner-report.json).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
./build/bin/tuner "$@"
