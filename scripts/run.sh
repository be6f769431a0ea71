#!/usr/bin/env bash
# The README's run command: installs what is missing, then runs the main job,
# `simulate` on the paper's example.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib.sh

step "cargo build --release"
cargo build --release --locked
step "orthoglide simulate --to -0.1,0.07,-0.11 (the paper's example)"
./target/release/orthoglide simulate --to -0.1,0.07,-0.11 "$@"
