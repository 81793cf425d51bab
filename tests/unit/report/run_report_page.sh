#!/usr/bin/env bash
# Browser check of the run report (tests/e2e/report_page.mjs; docs/report.md): makes the
# "mission" run of test_report.py (SPRITE + guidance + link, in-process), writes its report with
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
SKYFED_BIN=$skyfed SKYFED_SOURCE_DIR=$root /usr/bin/python3 tests/unit/report/test_report.py \
  make-run mission "$tmp/mission" >/dev/null
"$skyfed" report "$tmp/mission"
node tests/e2e/report_page.mjs --report "$tmp/mission/report/index.html" --chromium "$chromium" \
  --screenshot "$root/docs/img/report.png"
