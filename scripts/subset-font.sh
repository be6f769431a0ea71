#!/usr/bin/env bash
# Regenerates assets/fonts/UbuntuLight-Orthoglide.ttf: egui's Ubuntu Light cut down to the
# characters the app can show (Latin-1, Greek, punctuation, arrows, maths), renamed as the
# Ubuntu Font Licence asks of a modified version. The build uses the committed file; only this
# script needs fontTools (Debian's python3-fonttools).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib.sh

ensure_apt_packages python3-fonttools
fonts_dir=$(cargo metadata --format-version 1 --locked |
  /usr/bin/python3 -c 'import json, sys, os
packages = json.load(sys.stdin)["packages"]
path = next(p["manifest_path"] for p in packages if p["name"] == "epaint_default_fonts")
print(os.path.join(os.path.dirname(path), "fonts"))')
out=assets/fonts/UbuntuLight-Orthoglide.ttf
# Kept: ASCII, Latin-1 (degree, micro, superscripts, multiplication sign), Greek, dashes and
# quotes, per mille, super- and subscripts, the euro, mathematical operators and the
# replacement character. Dropped: Cyrillic and the extended Latin alphabets, most of the font,
# and the device-metric tables hdmx and VDMX (17 KB), which egui's font reader never opens:
# the app's snapshots come out byte for byte the same without them.
/usr/bin/python3 -m fontTools.subset "$fonts_dir/Ubuntu-Light.ttf" \
  --unicodes="U+0020-007E,U+00A0-00FF,U+0391-03C9,U+2010-2027,U+2030-203A,U+2070-209F,U+20AC,U+2200-22FF,U+FFFD" \
  --layout-features='*' --drop-tables+=hdmx,VDMX --output-file="$out"
/usr/bin/python3 - "$out" <<'PY'
import sys
from fontTools.ttLib import TTFont
path = sys.argv[1]
font = TTFont(path, recalcTimestamp=False)
# Ubuntu Font Licence 1.0, 2(c): a modified version keeps the name and appends "derivative X".
for record in font["name"].names:
    if record.nameID in (1, 3, 4, 6, 16, 18):
        text = record.toUnicode()
        suffix = "derivative Orthoglide" if record.nameID != 6 else "derivativeOrthoglide"
        if suffix not in text:
            joiner = "-" if record.nameID == 6 else " "
            record.string = f"{text}{joiner}{suffix}"
font.save(path)
PY
cp "$fonts_dir/UFL.txt" assets/fonts/UFL.txt
printf '%s: %s bytes\n' "$out" "$(stat -c %s "$out")"
