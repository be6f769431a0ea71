#!/usr/bin/env bash
# The README's test command: installs what is missing, then runs every check: fmt, clippy
# (native and wasm32), unit, property, CLI, snapshot (lavapipe), UI (egui_kittest) and
# end-to-end tests in headless Chromium on WebGPU and WebGL2.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib.sh

ensure_rust_components
# Headless rendering without a GPU (Mesa's lavapipe), and the browser for the end-to-end test.
ensure_apt_packages mesa-vulkan-drivers libvulkan1 chromium chromium-driver
ensure_wasm_toolchain

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy -D warnings (native)"
cargo clippy --all-targets --locked -- -D warnings

step "cargo clippy -D warnings (wasm32)"
cargo clippy --locked --target wasm32-unknown-unknown --lib --bins -- -D warnings

step "web/build.sh (the site the end-to-end test serves)"
./web/build.sh

step "cargo test"
cargo test --locked

step "all checks passed"
