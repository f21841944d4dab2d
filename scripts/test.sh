#!/usr/bin/env bash
# Build and run the whole SediSPH test suite (unit, regression, CLI, ParaView client).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build
ctest --test-dir build --output-on-failure -j2
