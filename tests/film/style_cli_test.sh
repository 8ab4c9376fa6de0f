#!/bin/sh
# STY-010..013 `imitfilm style` end to end on rendered demos, and its bad-input errors.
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
# STY-012 a plain video whose subject starts far away: this fly-through's first box is 3 x 8 px
# (the subject 79 m off), which the video path takes (tools/imitation/style_extract.hpp,
# kMinDemoBoxPx) and tracks; it is read as one fly-through.
"$imitfilm" render --style fly-through --seed 105 --out "$work/far.avi" --luma none > /dev/null
far_box="$(tr -d ' \n' < "$work/far.json" | grep -o '"box":\[[^]]*\]' | head -1 | sed 's/"box":\[\(.*\)\]/\1/')"
"$imitfilm" style --video "$work/far.avi" --box "$far_box" --json > "$work/far_style.json" || { echo "the 3 px box was refused"; exit 1; }
segs="$(grep -c '"duration_s"' "$work/far_style.json")"
[ "$segs" = 1 ] && grep -q '"style": "fly-through"' "$work/far_style.json" || { echo "the far fly-through was not read as one fly-through:"; cat "$work/far_style.json"; exit 1; }
# STY-013 a detector's boxes (tools/imitation/demo_detections.hpp): the first box may come from
# them, and the JSON says how many frames took one.
printf '# time_s,x,y,w,h\n0,%s\n' "$far_box" > "$work/far.det"
"$imitfilm" style --video "$work/far.avi" --detections "$work/far.det" --json > "$work/det.json" || { echo "--detections was refused"; exit 1; }
grep -q '"frames_with_detections": 1' "$work/det.json" || { echo "the detection was not used:"; cat "$work/det.json"; exit 1; }
printf '0,1,2,3\n' > "$work/bad.det"
# Bad input: each gets exit status 2 or 3 and a message; nothing is written.
set +e
"$imitfilm" style --video "$work/missing.avi" --box 1,2,30,40 --out "$work/x.style" 2> "$work/err1"; s1=$?
"$imitfilm" style --video "$work/demo.avi" --box 630,200,40,50 2> "$work/err2"; s2=$?
"$imitfilm" render --style follow --seed 12 --duration 1.5 --out "$work/short.avi" > /dev/null
"$imitfilm" style --labels "$work/short.json" 2> "$work/err3"; s3=$?
"$imitfilm" style --labels "$work/demo.json" --demo-motion guessed 2> "$work/err4"; s4=$?
"$imitfilm" style --video "$work/far.avi" --box 285,209,1,8 2> "$work/err5"; s5=$?
"$imitfilm" style --labels "$work/demo.json" --detections "$work/far.det" 2> "$work/err6"; s6=$?
"$imitfilm" style --video "$work/far.avi" --detections "$work/none.det" 2> "$work/err7"; s7=$?
"$imitfilm" style --video "$work/far.avi" --detections "$work/bad.det" 2> "$work/err8"; s8=$?
set -e
[ "$s1" = 3 ] && grep -q "cannot read the video" "$work/err1"
[ "$s2" = 2 ] && grep -q "does not lie inside" "$work/err2"
[ "$s3" = 2 ] && grep -q "at least one snippet" "$work/err3"
[ "$s4" = 2 ] && grep -q "wants labels or estimated" "$work/err4"
[ "$s5" = 2 ] && grep -q "under 1.5 px" "$work/err5"
[ "$s6" = 2 ] && grep -q "goes with --video" "$work/err6"
[ "$s7" = 3 ] && grep -q "cannot read the detections file" "$work/err7"
[ "$s8" = 2 ] && grep -q "bad.det:1: not five numbers" "$work/err8"
test ! -e "$work/x.style"
echo "style_cli: ok"
