#!/usr/bin/env bash
# The README's test command: installs what is missing, then runs every check: fmt, clippy
# (native and wasm32), unit, property, CLI, snapshot (lavapipe), UI (egui_kittest) and
# end-to-end tests in headless Chromium on WebGPU and WebGL2 (and the offline file in Firefox ESR).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib.sh

ensure_rust_components
# Headless rendering without a GPU (Mesa's lavapipe), and the browsers for the end-to-end test:
# Firefox draws WebGL only with a display, hence Xvfb.
ensure_apt_packages mesa-vulkan-drivers libvulkan1 chromium chromium-driver firefox-esr xvfb
ensure_wasm_toolchain

step "cargo fmt --check"
cargo fmt --all -- --check

# The site and the bare eframe app build in the background, under the checks and the test build:
# their wasm profile has its own build directory (target/wasm-release, target/wasm32-*/wasm-release),
# so neither cargo waits for the other's lock, and the wasm's single-threaded link-time
# optimisation and wasm-opt leave a core to the native builds. Job control (set -m) gives the
# background its own process group, so a failing check stops all of it.
step "web/build.sh and scripts/build-minimal.sh, in the background (lines marked [web])"
set -m
( { ./web/build.sh && ./scripts/build-minimal.sh; } 2>&1 | sed -u 's/^/[web] /' ) &
web_job=$!
set +m
trap 'kill -- -"$web_job" 2>/dev/null || true' EXIT

step "cargo clippy -D warnings (native)"
cargo clippy --workspace --all-targets --locked -- -D warnings

step "cargo clippy -D warnings (wasm32)"
cargo clippy --workspace --locked --target wasm32-unknown-unknown --lib --bins -- -D warnings

step "cargo test --no-run (the test build)"
cargo test --workspace --locked --no-run

step "waiting for the site and the bare eframe app"
wait "$web_job"
trap - EXIT

step "cargo test"
cargo test --workspace --locked

step "all checks passed"
