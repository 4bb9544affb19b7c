#!/usr/bin/env bash
# README's test command: configure (warnings as errors), build and run every
# test (unit, validation, CLI cases, slow ones included) with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
cmake -S . -B "$BUILD" -DBD_WERROR=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo ${BD_CMAKE_ARGS:-}
cmake --build "$BUILD" -j"$(nproc)"
ctest --test-dir "$BUILD" --output-on-failure -j"$(nproc)" ${BD_CTEST_ARGS:-}
