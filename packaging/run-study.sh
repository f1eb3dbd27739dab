#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the full study on
# the embedded default project, writing its report to study-default/.
# With a display, it then opens the desktop application on the default
# project, where Study > Run (F5) runs the same study interactively.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/packaging/install-deps.sh"
"$root/packaging/build.sh" build
out="$root/study-default"
"$root/build/app/cli/tmsarch-cli" study --out "$out"
echo "report: $out/report.html and $out/report.pdf" >&2
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -x "$root/build/app/gui/tmsarch" ]; then
  exec "$root/build/app/gui/tmsarch"
fi
