#!/usr/bin/env bash
# Rebuilds docs/decisions.md from the per-area decision files (docs/decisions/*.md).
set -euo pipefail
cd "$(dirname "$0")/.."
{
  echo "# Design decisions"
  echo
  echo "One short paragraph per non-obvious choice, with the measurement behind it. Measurements"
  echo "are from the project's 2-core development machine unless a paragraph says otherwise."
  for part in core qp rounding sim experiments benchmarks python tooling; do
    f="docs/decisions/$part.md"
    [ -f "$f" ] || continue
    echo
    # Each part's top heading becomes a section.
    sed -e '1s/^# /## /' -e '2,$s/^## /### /' "$f"
  done
} > docs/decisions.md
