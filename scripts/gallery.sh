#!/usr/bin/env bash
# The checked-in gallery (issue 13): copies DIR/gallery.md, written by `tabvbench reproduce all
# --out DIR`, and every picture it links into results/gallery/ (relative paths kept), replacing
# what was there. Then commit results/gallery/.
#   scripts/gallery.sh DIR
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
src="${1:?usage: scripts/gallery.sh DIR (a reproduce all --out folder)}"
[ -f "$src/gallery.md" ] || { echo "gallery: $src/gallery.md: no such file (run reproduce all first)" >&2; exit 2; }
dst="$root/results/gallery"
rm -rf "$dst"; mkdir -p "$dst"
cp "$src/gallery.md" "$dst/"
# The pictures: every ](path.png) of the Markdown.
grep -o '](\([^)]*\.png\))' "$src/gallery.md" | sed 's/^](//; s/)$//' | sort -u | while read -r png; do
  mkdir -p "$dst/$(dirname "$png")"
  cp "$src/$png" "$dst/$png"
done
echo "gallery: $(find "$dst" -name '*.png' | wc -l) pictures, $(du -sh "$dst" | cut -f1) in $dst"
