#!/usr/bin/env bash
# The README's main command: sets up (packages, build) if needed, then flies the default mission
# (deploy/scenarios/sprite-survey.yaml) as fast as possible and writes its report; extra
# arguments go to `skyfed run` (e.g. --realtime for the rehearsal with the web ground station).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SKYFED_BUILD_DIR:-$root/build}
"$root/scripts/setup.sh"
scenario=${SKYFED_SCENARIO:-$root/deploy/scenarios/sprite-survey.yaml}
exec "$build/bin/skyfed" run "$scenario" --report "$@"
