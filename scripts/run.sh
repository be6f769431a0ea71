#!/usr/bin/env bash
# The README's run command: installs what is missing, builds the static site (web/build.sh)
# and serves it on 127.0.0.1, printing the URL. PORT=... picks another port.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib.sh

./web/build.sh
step "cargo build --release (the server)"
cargo build --release --locked --bin orthoglide
step "serving the app; open the URL below in a browser (Ctrl-C stops)"
exec ./target/release/orthoglide serve dist --port "${PORT:-8080}"
