#!/usr/bin/env bash
# Quick start: installs what is missing, builds post's examples, and runs the main example, the
# seed's Example 1: the projected gradient method maximizes the burnout weight of POST's sample
# ascent from a far guess, printing its iteration summary, and writes the iterations, the optimal
# profile (CSV) and plots (PNG) into out/ascent_optimization/. Then the sample ascent with POST's
# optimal pitch rates into out/sample_ascent/.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-dependencies.sh
cmake --preset examples >/dev/null
cmake --build --preset examples
build/examples/examples/ascent_optimization --output-dir out/ascent_optimization
echo
build/examples/examples/sample_ascent --output-dir out/sample_ascent
