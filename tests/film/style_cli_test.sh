#!/bin/sh
# STY-010 `imitfilm style` end to end on a rendered demo, and its bad-input errors.
set -eu
imitfilm="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$imitfilm" render --style follow --seed 11 --duration 16 --out "$work/demo.avi" > /dev/null
"$imitfilm" style --labels "$work/demo.json" --out "$work/demo.style" --json > "$work/style.json"
grep -q '"segments"' "$work/style.json"
grep -q '"style": "follow"' "$work/style.json" || { echo "the follow demo was not classified as follow:"; cat "$work/style.json"; exit 1; }
test -s "$work/demo.style"
test ! -e "$work/demo.style.partial"
grep -q '"demo_motion": "labels"' "$work/style.json" || { echo "the labels run does not say where its actions came from"; exit 1; }
# STY-011 the demo camera's initial action estimated from the motion field, as for a plain video
# (tools/imitation/demo_camera_motion.hpp): a follow camera flies forwards, so v.x (the fourth
# value) is well above 0, as the labels have it.
"$imitfilm" style --labels "$work/demo.json" --demo-motion estimated --json > "$work/est.json"
grep -q '"demo_motion": "estimated"' "$work/est.json" || { echo "no estimated actions:"; cat "$work/est.json"; exit 1; }
forward_of() { tr -d ' \n' < "$1" | sed -n 's/.*"initial_action":\[\([^]]*\)\].*/\1/p' | cut -d, -f4; }
for f in "$work/style.json" "$work/est.json"; do
  vx="$(forward_of "$f")"
  [ -n "$vx" ] && awk -v x="$vx" 'BEGIN { exit !(x > 0.5) }' || { echo "$f: initial v.x '$vx' is not forwards"; exit 1; }
done
# Bad input: each gets exit status 2 or 3 and a message; nothing is written.
set +e
"$imitfilm" style --video "$work/missing.avi" --box 1,2,30,40 --out "$work/x.style" 2> "$work/err1"; s1=$?
"$imitfilm" style --video "$work/demo.avi" --box 630,200,40,50 2> "$work/err2"; s2=$?
"$imitfilm" render --style follow --seed 12 --duration 1.5 --out "$work/short.avi" > /dev/null
"$imitfilm" style --labels "$work/short.json" 2> "$work/err3"; s3=$?
"$imitfilm" style --labels "$work/demo.json" --demo-motion guessed 2> "$work/err4"; s4=$?
set -e
[ "$s1" = 3 ] && grep -q "cannot read the video" "$work/err1"
[ "$s2" = 2 ] && grep -q "does not lie inside" "$work/err2"
[ "$s3" = 2 ] && grep -q "at least one snippet" "$work/err3"
[ "$s4" = 2 ] && grep -q "wants labels or estimated" "$work/err4"
test ! -e "$work/x.style"
echo "style_cli: ok"
