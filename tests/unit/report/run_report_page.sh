#!/usr/bin/env bash
# Browser check of the run report (tests/e2e/report_page.mjs; docs/report.md): makes a run of
# test_report.py (SPRITE + guidance + link [+ ground], in-process), writes its report with
# `skyfed report`, opens it in headless Chromium. Exit 77 (skipped) when node or chromium is
# absent. Args: skyfed binary. Keeps the screenshot at docs/img/report.png.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
skyfed=${1:?usage: run_report_page.sh path/to/skyfed}
chromium=${SKYFED_CHROMIUM:-$(command -v chromium || command -v chromium-browser || true)}
if ! command -v node >/dev/null; then
  echo "SKIP: node is not installed (apt-get install -y nodejs npm)"; exit 77
fi
if [ -z "$chromium" ]; then
  echo "SKIP: chromium is not installed (apt-get install -y chromium)"; exit 77
fi
cd "$root"
if [ ! -f node_modules/playwright-core/package.json ]; then
  echo "e2e: installing the pinned npm packages (npm ci)"
  npm ci --no-audit --no-fund
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/skyfed-report-page.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
# With the ground federate in the build (SKYFED_HAVE_GROUND=1, set by CMake) the "ground" run,
# where every section has a plot; otherwise the "mission" run (no actuators, no staleness).
scenario=mission
sections=position,attitude,speeds,demands,track,modes,link
if [ "${SKYFED_HAVE_GROUND:-0}" = 1 ]; then
  scenario=ground
  sections=$sections,actuators,staleness
fi
SKYFED_BIN=$skyfed SKYFED_SOURCE_DIR=$root /usr/bin/python3 tests/unit/report/test_report.py \
  make-run "$scenario" "$tmp/$scenario" >/dev/null
"$skyfed" report "$tmp/$scenario"
node tests/e2e/report_page.mjs --report "$tmp/$scenario/report/index.html" \
  --chromium "$chromium" --sections "$sections" --screenshot "$root/docs/img/report.png"
