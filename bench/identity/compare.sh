#!/usr/bin/env bash
# Pixel-for-pixel image identity between two builds of `shadelab`:
#   bench/identity/compare.sh OLD_SHADELAB NEW_SHADELAB
# Renders every line of cases.txt once with OLD, and with NEW under SHADELAB_ISA=sse2, avx2 and
# the CPU's best, on 1 and 3 threads; renders `shadelab gallery` with both. Prints one line per
# difference and exits 1 if there is any. A refactoring that "changes no pixel" passes this.
# Files whose bytes differ but whose pixels do not (same_pixels.py) are counted apart: the
# encoder's bytes changed once (0943f4a) without changing a pixel.
# With KEEP=DIR, each differing pair is copied into DIR for a look.
set -euo pipefail
cd "$(dirname "$0")/../.."
old=$(realpath "$1")
new=$(realpath "$2")
BUNNY=/usr/share/glmark2/models/bunny.obj
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

differences=0
compared=0
same_pixels=0
# differs OLD NEW: whether the two PNG files hold different pixels (counting byte-only changes).
differs() {
  cmp -s "$1" "$2" && return 1
  if bench/identity/same_pixels.py "$1" "$2"; then
    same_pixels=$((same_pixels + 1))
    return 1
  fi
  return 0
}
while read -r name args; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  args=${args//\$BUNNY/$BUNNY}
  eval "set -- $args"
  "$old" render "$@" -o "$work/$name.old.png"
  for isa in sse2 avx2 best; do
    for threads in 1 3; do
      out="$work/$name.$isa.$threads.png"
      if [ "$isa" = best ]; then
        env -u SHADELAB_ISA "$new" render "$@" --threads "$threads" -o "$out"
      else
        SHADELAB_ISA=$isa "$new" render "$@" --threads "$threads" -o "$out"
      fi
      compared=$((compared + 1))
      if differs "$work/$name.old.png" "$out"; then
        echo "DIFFERENT: $name (SHADELAB_ISA=$isa, $threads threads)"
        differences=$((differences + 1))
        if [ -n "${KEEP:-}" ]; then
          mkdir -p "$KEEP"
          cp "$work/$name.old.png" "$out" "$KEEP/"
        fi
      fi
    done
  done
done < bench/identity/cases.txt

"$old" gallery -o "$work/gallery.old" >"$work/gallery.log" 2>&1 || { cat "$work/gallery.log"; exit 1; }
"$new" gallery -o "$work/gallery.new" >"$work/gallery.log" 2>&1 || { cat "$work/gallery.log"; exit 1; }
for f in "$work"/gallery.old/*; do
  compared=$((compared + 1))
  other="$work/gallery.new/$(basename "$f")"
  if [[ "$f" == *.png ]]; then
    differs "$f" "$other" && different=1 || different=0
  else
    cmp -s "$f" "$other" && different=0 || different=1
  fi
  if [ "$different" -eq 1 ]; then
    echo "DIFFERENT: gallery/$(basename "$f")"
    differences=$((differences + 1))
  fi
done

echo "$compared images compared, $differences different ($same_pixels more with other bytes, same pixels)"
[ "$differences" -eq 0 ]
