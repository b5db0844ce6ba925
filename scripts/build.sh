#!/usr/bin/env bash
# Configures and builds a preset (default: release) within the machine's 2 cores.
# Further arguments are targets (e.g. `apps`: the CLI, the Studio and the plugins).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
shift || true
cmake --preset "$preset" >/dev/null
if (($# > 0)); then cmake --build --preset "$preset" --target "$@"
else cmake --build --preset "$preset"; fi
