#!/usr/bin/env bash
# Serves the site that build.sh made on http://127.0.0.1:PORT/ (default 8080). Usage:
#
#   crates/brdfx-web/serve.sh [SITE] [PORT]    (default SITE: target/web/site)
#
# Any static server does: the site is plain files with relative URLs (it needs .wasm served as
# application/wasm, which Python's server does).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
site=${1:-$root/target/web/site}
port=${2:-8080}
if [ ! -f "$site/index.html" ]; then
    echo "error: no site in $site: build it first with crates/brdfx-web/build.sh" >&2
    exit 1
fi
echo "serving $site on http://127.0.0.1:$port/ (Ctrl-C stops)" >&2
exec python3 -m http.server --bind 127.0.0.1 --directory "$site" "$port"
