#!/usr/bin/env bash
# Builds the frame-rate yardstick (examples/minimal_eframe.rs: a bare eframe app with the same
# crates and wasm profile as the app) into target/minimal-site/, for the end-to-end test that
# measures both side by side. Not part of the product site.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib.sh

ensure_wasm_toolchain

# With the WebGL2 site's features, the build it is measured against: its dependencies are then
# the ones web/build.sh compiled, and only the example and the link are left.
step "cargo build --profile wasm-release --target wasm32-unknown-unknown --example minimal_eframe --no-default-features --features webgl"
cargo build --locked --profile wasm-release --target wasm32-unknown-unknown --example minimal_eframe \
  --no-default-features --features webgl

site=target/minimal-site
rm -rf "$site"
mkdir -p "$site"
"$WASM_BINDGEN" --target web --no-typescript --out-dir "$site" --out-name minimal \
  target/wasm32-unknown-unknown/wasm-release/examples/minimal_eframe.wasm
# The page is laid out like the app's: one canvas filling the window.
cat > "$site/index.html" <<'HTML'
<!doctype html>
<html lang="en">
<head>
  <meta charset="utf-8">
  <title>A bare eframe app</title>
  <link rel="icon" href="data:,">
  <style>
    html, body { margin: 0; height: 100%; overflow: hidden; }
    #minimal_canvas { position: absolute; inset: 0; width: 100%; height: 100%; }
  </style>
</head>
<body>
  <canvas id="minimal_canvas"></canvas>
  <script type="module">
    import init from "./minimal.js";
    init();
  </script>
</body>
</html>
HTML
step "$site ready"
