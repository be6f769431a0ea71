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

staging=dist.partial
rm -rf "$staging"
mkdir -p "$staging"

# One build of the app: cargo, and the JS glue named NAME.js beside NAME_bg.wasm.
compile_variant() {
  local name=$1
  shift
  step "cargo build --profile wasm-release --target wasm32-unknown-unknown $*"
  cargo build --locked --profile wasm-release --target wasm32-unknown-unknown --bin orthoglide "$@"
  step "wasm-bindgen --target web ($name)"
  "$WASM_BINDGEN" --target web --no-typescript --out-dir "$staging" --out-name "$name" \
    target/wasm32-unknown-unknown/wasm-release/orthoglide.wasm
}
# wasm-opt on NAME_bg.wasm.
optimise_variant() {
  local name=$1
  step "wasm-opt -Oz ($name)"
  # The features the wasm uses (rustc's defaults for wasm32, and SIMD from .cargo/config.toml).
  "$wasm_opt" -Oz --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
    --enable-mutable-globals --enable-reference-types --enable-multivalue --enable-simd \
    --strip-debug --strip-producers \
    "$staging/${name}_bg.wasm" -o "$staging/${name}_bg.wasm"
}
# One build per browser backend, each without the other's code: index.html loads the WebGPU
# one where the browser offers an adapter, the WebGL2 one elsewhere (and in the offline file).
# The first one's wasm-opt runs while the second compiles. That pays in an incremental build,
# whose compile is mostly fat LTO in one codegen unit on one core (5.4 -> 3.7 min here); from a
# fresh clone both cores compile dependencies and the overlap bought nothing measurable.
compile_variant orthoglide --no-default-features --features webgl
optimise_variant orthoglide &
optimising=$!
compile_variant orthoglide-webgpu --no-default-features --features webgpu
wait "$optimising"
# And the second's while the offline file, which holds the first, is put together.
optimise_variant orthoglide-webgpu &
optimising=$!
cp index.html web/style.css web/manifest.webmanifest web/icon.svg "$staging/"
# The model document, linked from the app's Explain panel.
cp docs/model.md "$staging/model.md"

# The WebGL2 wasm's gzip twin first: the offline file carries it (below), and the twins' step
# then leaves it as it is. zopfli writes ordinary gzip, 4 % smaller than gzip -9.
ensure_apt_packages brotli zopfli
step "zopfli orthoglide_bg.wasm"
zopfli --i1 "$staging/orthoglide_bg.wasm"

step "orthoglide-offline.html (one file: style, glue and wasm inside)"
# index.html with the style sheet inlined and the module's import replaced by the glue itself,
# which then instantiates the wasm from its gzip twin embedded as base64: no fetch, so file://
# works. Gzipped, the file is 2.3 MB instead of 5.7, and the browser unpacks it as it compiles.
offline="$staging/orthoglide-offline.html"
choosing=false
while IFS= read -r line; do
  # Nor a build to choose: the file holds the WebGL2 one, which any current browser runs.
  if $choosing; then
    [[ "$line" == *'</script>'* ]] && choosing=false
    continue
  fi
  case "$line" in
    *'<script id="choose-build">'*) choosing=true ;;
    # Nor other files to fetch ahead: the glue and the wasm are inside.
    *'<link rel="modulepreload"'*|*'<link rel="preload"'*) ;;
    *'<link rel="stylesheet" href="style.css">'*)
      printf '  <style>\n'; cat web/style.css; printf '  </style>\n' ;;
    *'const { default: init } = await import(await window.orthoglideGlue);'*)
      # The glue's closing export would make nothing importable from an inline module anyway.
      grep -v '^export { initSync, __wbg_init as default };$' "$staging/orthoglide.js"
      printf 'const WASM_GZIP_BASE64 = "'
      base64 -w0 "$staging/orthoglide_bg.wasm.gz"
      printf '";\n'
      cat <<'JS'
const init = () => {
  const text = atob(WASM_GZIP_BASE64);
  const packed = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) {
    packed[i] = text.charCodeAt(i);
  }
  // The browser's own gunzip, streamed into an asynchronous compile: nothing is fetched.
  const unpacked = new Blob([packed]).stream().pipeThrough(new DecompressionStream("gzip"));
  const wasm = new Response(unpacked, { headers: { "Content-Type": "application/wasm" } });
  return __wbg_init({ module_or_path: wasm });
};
JS
      ;;
    *) printf '%s\n' "$line" ;;
  esac
done < index.html > "$offline"
# Every reference to another file must be gone, or the file would fail from disk.
if ! grep -q 'const WASM_GZIP_BASE64' "$offline" \
  || grep -qE 'href="style.css"|rel="manifest"|rel="(module)?preload"|orthoglideGlue|orthoglide-webgpu|^export \{' "$offline"; then
  echo "index.html or the glue no longer has the lines the offline file replaces" >&2
  exit 1
fi
wait "$optimising"
# The service worker's cache is named after the build, so an update never serves old files.
build=$(sha256sum "$staging"/orthoglide*_bg.wasm "$staging"/orthoglide*.js index.html web/style.css \
  docs/model.md web/manifest.webmanifest web/icon.svg | sha256sum | cut -c1-16)
sed "s/@BUILD@/$build/" web/sw.js > "$staging/sw.js"
# Precompressed twins: `orthoglide serve` sends the brotli one to browsers that take it (the
# WebGL2 wasm travels as 1.4 MB instead of 4.2) and the gzip one to the others. A twin is never
# older than its original, which the server checks. The two run side by side: brotli -q 11
# takes half a minute over the site.
step "brotli and gzip (zopfli) twins"
twins=()
for file in "$staging"/*; do
  case "$file" in
    *.wasm | *.js | *.html | *.css | *.md | *.webmanifest | *.svg) twins+=("$file") ;;
  esac
done
brotli -q 11 -k -f "${twins[@]}" &
brotli_job=$!
gzip_twins=()
for file in "${twins[@]}"; do
  if [[ "$file" -nt "$file.gz" ]]; then
    gzip_twins+=("$file")
  fi
done
zopfli --i1 "${gzip_twins[@]}"
wait "$brotli_job"
# brotli copies the original's mtime to the microsecond, which leaves the twin a few hundred
# nanoseconds older than the original, and the server would take it as stale.
touch "${twins[@]/%/.br}"
rm -rf dist
mv "$staging" dist

raw=$(stat -c %s dist/orthoglide_bg.wasm)
gz=$(stat -c %s dist/orthoglide_bg.wasm.gz)
br=$(stat -c %s dist/orthoglide_bg.wasm.br)
webgpu_gz=$(stat -c %s dist/orthoglide-webgpu_bg.wasm.gz)
offline_size=$(stat -c %s dist/orthoglide-offline.html)
offline_gz=$(stat -c %s dist/orthoglide-offline.html.gz)
step "dist/ ready: orthoglide_bg.wasm $((raw / 1024)) KiB, $((gz / 1024)) KiB gzipped, $((br / 1024)) KiB brotli (WebGPU: $((webgpu_gz / 1024)) KiB gzipped); orthoglide-offline.html $((offline_size / 1024)) KiB ($((offline_gz / 1024)) KiB gzipped)"
