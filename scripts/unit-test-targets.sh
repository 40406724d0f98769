#!/usr/bin/env bash
# Prints the build targets behind the `unit`-labelled tests of a configured build folder
# (a test of overtake_add_test is named after its executable; include_floors_test, a Python
# script, has none), so that `make test-sanitize` builds just what `ctest -L unit` runs.
set -euo pipefail
build=${1:?usage: scripts/unit-test-targets.sh BUILD_DIR}
targets=$(cmake --build "$build" --target help | sed -n 's/^\.\.\. \([^ ]*\).*/\1/p' | sort -u)
(cd "$build" && ctest -N -L unit) | sed -n 's/^ *Test *#[0-9]*: *//p' | sort -u | comm -12 - <(echo "$targets")
