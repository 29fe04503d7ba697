#!/usr/bin/env bash
# Each element's example launch line, as gst-inspect-1.0 prints it, must be
# the one in its source's documentation comment, and must run: gst-launch-1.0
# exits 0 and the files it names are written in full.
#   test-launch-lines.sh PLUGINS_SOURCE_DIR [ELEMENT...]
# (the ELEMENTs: those built only with an optional dependency, e.g. mcvtgpio)
set -euo pipefail
src=$1
shift
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

for element in mcvttrack mcvtoverlay mcvtresults mcvtfeatures mcvtcftrack mcvtfusion mcvtgate \
    mcvtverify mcvtupdate mcvtbin mcvtklvenc mcvtklvdec mcvtselect "$@"; do
  page=$(gst-inspect-1.0 "$element") || fail "gst-inspect-1.0 $element"
  klass=$(sed -n 's/^  Klass *//p' <<< "$page")
  description=$(sed -n 's/^  Description *//p' <<< "$page" | head -n 1)  # the element's, not the plugin's
  [ -n "$klass" ] || fail "$element: no Klass"
  [[ $description == *"Example: gst-launch-1.0 "* ]] || fail "$element: no example in the description"
  inspect_line=gst-launch-1.0\ ${description#*Example: gst-launch-1.0 }
  doc_line=$(sed -n 's/^ \* \(gst-launch-1\.0 .*\)$/\1/p' "$src/gst$element.c" | head -n 1)
  [ "$inspect_line" = "$doc_line" ] \
    || fail "$element: gst-inspect says '$inspect_line', the doc comment '$doc_line'"
  echo "$element: $inspect_line"
  (cd "$tmp" && eval "$inspect_line" > "$element.log" 2>&1) \
    || { cat "$tmp/$element.log" >&2; fail "$element: the launch line failed"; }
done

# What the lines write: 60 frames each.
[ "$(wc -l < "$tmp/ball.txt")" -eq 60 ] || fail "ball.txt has $(wc -l < "$tmp/ball.txt") lines, not 60"
[ "$(wc -l < "$tmp/ball.jsonl")" -eq 60 ] || fail "ball.jsonl does not have 60 lines"
[ "$(head -n 1 "$tmp/ball.txt")" = "135,95,50,50" ] || fail "ball.txt does not start with the init box"
[ "$(wc -l < "$tmp/ball-bin.txt")" -eq 60 ] || fail "ball-bin.txt does not have 60 lines"
# The staged tracker with its verifier follows the ball as mcvttrack does:
# every box within 5 px of mcvttrack's (the network also tracks, so the
# boxes are not the same bit for bit).
paste -d, "$tmp/ball.txt" "$tmp/ball-bin.txt" | awk -F, '
  { dx = ($1 + $3 / 2) - ($5 + $7 / 2); dy = ($2 + $4 / 2) - ($6 + $8 / 2)
    if (dx * dx + dy * dy > 25) { print "frame " NR ": " $0; bad = 1 } }
  END { exit bad }' >&2 || fail "mcvtbin's boxes are more than 5 px from mcvttrack's"
# mcvtklvenc's line writes the ball's track to a results file and as KLV
# in MPEG-TS; mcvtklvdec's gets it back from the file: the same boxes.
[ "$(wc -l < "$tmp/ball-board.txt")" -eq 60 ] || fail "ball-board.txt does not have 60 lines"
cmp "$tmp/ball-board.txt" "$tmp/ball-ground.txt" \
  || fail "the boxes mcvtklvdec read from mcvtklvenc's file are not those written before it"
# mcvtselect passes every frame to the tracker after it.
cmp "$tmp/ball.txt" "$tmp/ball-select.txt" || fail "mcvtselect's line tracks differently from mcvtresults'"
pngs=("$tmp"/ball-*.png)
[ ${#pngs[@]} -eq 60 ] || fail "${#pngs[@]} PNG frames, not 60"
echo "ok"
