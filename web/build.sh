#!/usr/bin/env bash
# Builds the self-contained static site in dist/: the app compiled to WebAssembly, the JS glue
# from wasm-bindgen-cli (exactly the version in Cargo.lock), optimised with binaryen's wasm-opt
# (from the npm registry).
# Any static file server can host dist/; `orthoglide serve dist` is one.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib.sh

ensure_wasm_toolchain
wasm_opt=$(ensure_wasm_opt)

step "cargo build --profile wasm-release --target wasm32-unknown-unknown"
cargo build --locked --profile wasm-release --target wasm32-unknown-unknown --bin orthoglide

staging=dist.partial
rm -rf "$staging"
mkdir -p "$staging"
step "wasm-bindgen --target web"
wasm-bindgen --target web --no-typescript --out-dir "$staging" --out-name orthoglide \
  target/wasm32-unknown-unknown/wasm-release/orthoglide.wasm
step "wasm-opt -Oz"
# The features the wasm uses (rustc's defaults for wasm32, and SIMD from .cargo/config.toml).
"$wasm_opt" -Oz --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
  --enable-mutable-globals --enable-reference-types --enable-multivalue --enable-simd \
  --strip-debug --strip-producers \
  "$staging/orthoglide_bg.wasm" -o "$staging/orthoglide_bg.wasm"
cp index.html web/style.css "$staging/"
# The model document, linked from the app's Explain panel.
cp docs/model.md "$staging/model.md"
rm -rf dist
mv "$staging" dist

raw=$(stat -c %s dist/orthoglide_bg.wasm)
gz=$(gzip -9 -c dist/orthoglide_bg.wasm | wc -c)
step "dist/ ready: orthoglide_bg.wasm $((raw / 1024)) KiB, $((gz / 1024)) KiB gzipped"
