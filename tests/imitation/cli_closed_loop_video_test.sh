#!/usr/bin/env bash
# IMT-080: `imitfilm closed-loop --demo-input video` reads each demo as a plain video (its MJPG
# frames and the subject's first box; the subject tracked, the camera motion and orientation
# estimated) and flies it: the report says so, the demo video is there, the flight ran and replayed.
# IMT-081: a bad --demo-input, and --demo-motion labels beside a video: exit 2 and a message.
# IMT-082: --demo-input video+detector (below).
# Run by ctest as: cli_closed_loop_video_test.sh <imitfilm binary> <work folder>
set -u
IMITFILM="$1"
WORK="$2"
rm -rf "$WORK"
mkdir -p "$WORK"
fail() { echo "FAIL: $*"; exit 1; }

"$IMITFILM" closed-loop --scenes 1 --styles follow --duration 8 --mixed 0 --no-baseline --demo-input video \
  --out "$WORK/cl" --json > "$WORK/cl.json" 2> "$WORK/cl.err" || fail "closed-loop exited $?: $(tail -3 "$WORK/cl.err")"
flat="$(tr -d ' \n' < "$WORK/cl.json")"
grep -q '"demo_input":"video"' <<<"$flat" || fail "the report does not say the demo was read from its video"
grep -q '"demo_motion":"estimated"' <<<"$flat" || fail "a video demo's motion must be estimated"
grep -q '"error":""' <<<"$flat" || fail "the flight did not run: $(grep -o '"error":"[^"]*"' <<<"$flat")"
ls "$WORK"/cl/*/demo.avi > /dev/null 2>&1 || fail "no demo video was written"
grep -q 'read from: its MJPG video' "$WORK/cl/closed_loop.md" || fail "closed_loop.md does not say what the demo was read from"

# IMT-082: --demo-input video+detector adds the simulated detector's boxes once a second, written
# beside the demo in the format of --detections, and handed to the video path.
"$IMITFILM" closed-loop --scenes 1 --styles follow --duration 8 --mixed 0 --no-baseline --demo-input video+detector \
  --out "$WORK/cld" --json > "$WORK/cld.json" 2> "$WORK/cld.err" || fail "closed-loop exited $?: $(tail -3 "$WORK/cld.err")"
flat="$(tr -d ' \n' < "$WORK/cld.json")"
grep -q '"demo_input":"video+detector"' <<<"$flat" || fail "the report does not say the demo came with detections"
grep -q '"error":""' <<<"$flat" || fail "the flight did not run: $(grep -o '"error":"[^"]*"' <<<"$flat")"
det="$(ls "$WORK"/cld/*/demo.detections 2>/dev/null | head -1)"
[ -n "$det" ] || fail "no demo.detections was written"
[ "$(grep -vc '^#' "$det")" -ge 7 ] || fail "$det holds fewer than 7 detections for an 8 s follow: $(cat "$det")"
grep -q "simulated detector's boxes" "$WORK/cld/closed_loop.md" || fail "closed_loop.md does not say the detector's boxes were used"

err="$("$IMITFILM" closed-loop --demo-input frames --out "$WORK/bad1" 2>&1 >/dev/null)"; rc=$?
[ "$rc" = 2 ] && grep -qF "wants labels, video or video+detector" <<<"$err" || fail "bad --demo-input: exit $rc, '$err'"
err="$("$IMITFILM" closed-loop --demo-input video --demo-motion labels --out "$WORK/bad2" 2>&1 >/dev/null)"; rc=$?
[ "$rc" = 2 ] && grep -qF "does not apply" <<<"$err" || fail "--demo-motion labels with a video: exit $rc, '$err'"
[ ! -e "$WORK/bad1" ] && [ ! -e "$WORK/bad2" ] || fail "a refused run wrote its folder"
echo "cli_closed_loop_video: ok"
