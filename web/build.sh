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

# One build of the app: cargo, the JS glue named NAME.js, and wasm-opt on NAME_bg.wasm.
build_variant() {
  local name=$1
  shift
  step "cargo build --profile wasm-release --target wasm32-unknown-unknown $*"
  cargo build --locked --profile wasm-release --target wasm32-unknown-unknown --bin orthoglide "$@"
  step "wasm-bindgen --target web ($name)"
  wasm-bindgen --target web --no-typescript --out-dir "$staging" --out-name "$name" \
    target/wasm32-unknown-unknown/wasm-release/orthoglide.wasm
  step "wasm-opt -Oz ($name)"
  # The features the wasm uses (rustc's defaults for wasm32, and SIMD from .cargo/config.toml).
  "$wasm_opt" -Oz --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
    --enable-mutable-globals --enable-reference-types --enable-multivalue --enable-simd \
    --strip-debug --strip-producers \
    "$staging/${name}_bg.wasm" -o "$staging/${name}_bg.wasm"
}
# The full build (WebGPU and WebGL2), and one without wgpu's WebGL2 path for browsers that
# offer a WebGPU adapter: index.html picks one.
build_variant orthoglide
build_variant orthoglide-webgpu --no-default-features
cp index.html web/style.css web/manifest.webmanifest web/icon.svg "$staging/"
# The service worker's cache is named after the build, so an update never serves old files.
build=$(sha256sum "$staging"/orthoglide*_bg.wasm "$staging"/orthoglide*.js index.html web/style.css \
  docs/model.md web/manifest.webmanifest web/icon.svg | sha256sum | cut -c1-16)
sed "s/@BUILD@/$build/" web/sw.js > "$staging/sw.js"
# The model document, linked from the app's Explain panel.
cp docs/model.md "$staging/model.md"

step "orthoglide-offline.html (one file: style, glue and wasm inside)"
# index.html with the style sheet inlined and the module's import replaced by the glue itself,
# which then instantiates the wasm from bytes embedded as base64: no fetch, so file:// works.
offline="$staging/orthoglide-offline.html"
choosing=false
while IFS= read -r line; do
  # Nor a build to choose: the file holds the full one.
  if $choosing; then
    [[ "$line" == *'</script>'* ]] && choosing=false
    continue
  fi
  case "$line" in
    *'<script id="choose-build">'*) choosing=true ;;
    # A file opened from disk has no manifest or service worker to offer.
    *'<link rel="manifest"'*) ;;
    # Nor other files to fetch ahead: the glue and the wasm are inside.
    *'<link rel="modulepreload"'*|*'<link rel="preload"'*) ;;
    *'<link rel="stylesheet" href="style.css">'*)
      printf '  <style>\n'; cat web/style.css; printf '  </style>\n' ;;
    *'const { default: init } = await import(await window.orthoglideGlue);'*)
      # The glue's closing export would make nothing importable from an inline module anyway.
      grep -v '^export { initSync, __wbg_init as default };$' "$staging/orthoglide.js"
      printf 'const WASM_BASE64 = "'
      base64 -w0 "$staging/orthoglide_bg.wasm"
      printf '";\n'
      cat <<'JS'
const init = () => {
  const text = atob(WASM_BASE64);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) {
    bytes[i] = text.charCodeAt(i);
  }
  // Compiled asynchronously from the bytes: nothing is fetched.
  return __wbg_init({ module_or_path: bytes });
};
JS
      ;;
    *) printf '%s\n' "$line" ;;
  esac
done < index.html > "$offline"
# Every reference to another file must be gone, or the file would fail from disk.
if ! grep -q 'const WASM_BASE64' "$offline" \
  || grep -qE 'href="style.css"|rel="manifest"|rel="(module)?preload"|orthoglideGlue|orthoglide-webgpu|^export \{' "$offline"; then
  echo "index.html or the glue no longer has the lines the offline file replaces" >&2
  exit 1
fi
# Precompressed twins: `orthoglide serve` sends them to browsers that take gzip (the wasm
# travels as 2 MB instead of 5). gzip keeps the original's mtime, which the server compares.
step "gzip -9 twins"
for file in "$staging"/*; do
  case "$file" in
    *.wasm | *.js | *.html | *.css | *.md | *.webmanifest | *.svg) gzip -9 -k -f "$file" ;;
  esac
done
rm -rf dist
mv "$staging" dist

raw=$(stat -c %s dist/orthoglide_bg.wasm)
gz=$(stat -c %s dist/orthoglide_bg.wasm.gz)
webgpu_gz=$(stat -c %s dist/orthoglide-webgpu_bg.wasm.gz)
offline_size=$(stat -c %s dist/orthoglide-offline.html)
offline_gz=$(stat -c %s dist/orthoglide-offline.html.gz)
step "dist/ ready: orthoglide_bg.wasm $((raw / 1024)) KiB, $((gz / 1024)) KiB gzipped (WebGPU-only: $((webgpu_gz / 1024)) KiB gzipped); orthoglide-offline.html $((offline_size / 1024)) KiB ($((offline_gz / 1024)) KiB gzipped)"
