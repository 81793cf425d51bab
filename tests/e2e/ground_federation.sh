#!/usr/bin/env bash
# Runs the browser test of the ground federate in a realtime federation (tests/e2e/ground_federation.mjs):
# exit 77 (skipped) when node or Debian's chromium is absent; installs the pinned npm packages when
# node_modules lacks them. Arg 1: the skyfed command; arg 2: real | standin (the onboard side).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
skyfed=${1:?usage: ground_federation.sh path/to/skyfed [real|standin]}
vehicle=${2:-standin}
chromium=${SKYFED_CHROMIUM:-$(command -v chromium || command -v chromium-browser || true)}
if ! command -v node >/dev/null; then
  echo "SKIP: node is not installed (apt-get install -y nodejs npm)"; exit 77
fi
if [ -z "$chromium" ]; then
  echo "SKIP: chromium is not installed (apt-get install -y chromium)"; exit 77
fi
cd "$root"
if [ ! -f node_modules/playwright-core/package.json ] || [ ! -f node_modules/uplot/dist/uPlot.iife.min.js ]; then
  echo "e2e: installing the pinned npm packages (npm ci)"
  npm ci --no-audit --no-fund
fi
exec node tests/e2e/ground_federation.mjs --skyfed "$skyfed" --root "$root" --chromium "$chromium" \
  --vehicle "$vehicle" --screenshot "$root/docs/img/ground_federation.png"
