#!/usr/bin/env bash
# The web manual in a real browser (ctest web_manual): exports the press example the way the
# demo does (generate, preprocess, plan, export --html), then drives the page in headless
# Chromium (manual_test.mjs). Exit 77 (ctest SKIP) only where node, Chromium or playwright-core
# are missing.
#   run_web_test.sh UNBOLT_CLI WORK_DIR
set -euo pipefail

cli=$1
work=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
modules=$(cd "$here/../../resources/web" && pwd)/node_modules
chromium=${UNBOLT_CHROMIUM:-/usr/bin/chromium}

skip() {
  echo "web_manual: skipped: $1"
  exit 77
}
command -v node >/dev/null || skip "no node"
[ -x "$chromium" ] || skip "no Chromium at $chromium"
[ -f "$modules/playwright-core/package.json" ] || skip "no playwright-core (run npm ci in resources/web)"

rm -rf "$work"
mkdir -p "$work"
"$cli" generate press -o "$work/press.glb"
"$cli" preprocess "$work/press.glb" -o "$work/press.unbolt"
# Exit status 3: the press's rack and pinion stay stuck; the rest is planned and saved.
"$cli" plan "$work/press.unbolt" --save >/dev/null || [ $? -eq 3 ]
"$cli" export "$work/press.unbolt" --manual-title "Press" --html "$work/manual"
node "$here/manual_test.mjs" "$modules" "$chromium" "$work/manual" "$here/references" "$work/screenshots"
