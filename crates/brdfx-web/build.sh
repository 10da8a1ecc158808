#!/usr/bin/env bash
# Builds the explorer's web site: a static folder (index.html, brdfx_web.js, brdfx_web_bg.wasm)
# that any static host serves from any path. Usage:
#
#   crates/brdfx-web/build.sh [OUTPUT]        (default OUTPUT: target/web/site)
#
# BRDFX_WEB_PROFILE=release (default, and what CI builds: the `web` profile, then wasm-opt -Oz)
# or dev (faster to build, larger, no wasm-opt). The tools are pinned and installed once, from
# the registries, into BRDFX_TOOLS (default ~/.cache/brdfx-tools):
#   * wasm-bindgen-cli 0.2.130, the version of the wasm-bindgen crate in Cargo.lock (the two
#     must match): its `wasm-bindgen` binary alone, without default features (their TLS stack
#     serves only the test runner's webdriver downloads; 2 min 41 s to install on a 2-core VM).
#     Installed without --locked: its own lock file pins a webpki-roots the registry mirror lacks.
#   * binaryen 132's wasm-opt, from npm (tools/package-lock.json), run by node. Debian's
#     binaryen 108 writes modules that fail to load.
set -euo pipefail
web=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$web/../.." && pwd)
out=${1:-$root/target/web/site}
profile=${BRDFX_WEB_PROFILE:-release}
tools=${BRDFX_TOOLS:-$HOME/.cache/brdfx-tools}
wasm_bindgen_version=0.2.130

if ! grep -q "^version = \"$wasm_bindgen_version\"" <(grep -A1 '^name = "wasm-bindgen"$' "$root/Cargo.lock"); then
    echo "error: Cargo.lock's wasm-bindgen is not $wasm_bindgen_version; update this script with it" >&2
    exit 1
fi

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    rustup target add wasm32-unknown-unknown
fi

wasm_bindgen=$tools/wasm-bindgen-cli-$wasm_bindgen_version/bin/wasm-bindgen
if [ ! -x "$wasm_bindgen" ]; then
    echo "installing wasm-bindgen-cli $wasm_bindgen_version into $tools (once; a few minutes)" >&2
    cargo install --quiet wasm-bindgen-cli --version "$wasm_bindgen_version" \
        --no-default-features --bin wasm-bindgen --root "$tools/wasm-bindgen-cli-$wasm_bindgen_version"
fi

case $profile in
    release)
        cargo_profile=web
        built=web
        ;;
    dev)
        cargo_profile=dev
        built=debug
        ;;
    *)
        echo "error: BRDFX_WEB_PROFILE is release or dev, not '$profile'" >&2
        exit 1
        ;;
esac
cargo build --locked --target wasm32-unknown-unknown -p brdfx-web --profile "$cargo_profile" \
    --manifest-path "$root/Cargo.toml"

staging=$out.partial
rm -rf "$staging"
mkdir -p "$staging"
"$wasm_bindgen" --target web --no-typescript --out-dir "$staging" --out-name brdfx_web \
    "$root/target/wasm32-unknown-unknown/$built/brdfx_web.wasm"
if [ "$profile" = release ]; then
    binaryen=$tools/binaryen-$(sed -n 's/.*"binaryen": "\(.*\)".*/\1/p' "$web/tools/package.json" | head -1)
    if [ ! -x "$binaryen/node_modules/.bin/wasm-opt" ]; then
        mkdir -p "$binaryen"
        cp "$web/tools/package.json" "$web/tools/package-lock.json" "$binaryen/"
        (cd "$binaryen" && npm ci --no-audit --no-fund --ignore-scripts --silent)
    fi
    # The features Rust's wasm32 target emits by default.
    "$binaryen/node_modules/.bin/wasm-opt" -Oz \
        --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
        --enable-mutable-globals --enable-reference-types --enable-multivalue \
        "$staging/brdfx_web_bg.wasm" -o "$staging/brdfx_web_bg.wasm"
fi
cp "$web/site/index.html" "$staging/"
rm -rf "$out"
mv "$staging" "$out"
bytes=$(stat -c %s "$out/brdfx_web_bg.wasm")
gzipped=$(gzip -9 -c "$out/brdfx_web_bg.wasm" | wc -c)
echo "built $out ($profile): brdfx_web_bg.wasm $((bytes / 1024)) KiB, $((gzipped / 1024)) KiB gzipped" >&2
