#!/usr/bin/env bash
# The default test suite: unit and verification tests (the stability and
# long verification runs carry their own labels and run on demand:
#   ctest --test-dir build -L stability).
set -euo pipefail
cd "$(dirname "$0")/.."
ctest --test-dir build -L "unit|verification" -LE "long" --output-on-failure --timeout 900
