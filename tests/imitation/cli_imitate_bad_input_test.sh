#!/usr/bin/env bash
# IMT-030..IMT-038, IMT-103, IMT-104: `imitfilm imitate` refuses bad input with a non-zero exit and a message on
# stderr that names the problem, and never flies (no flight.log, nothing in --out).
# Run by ctest as: cli_imitate_bad_input_test.sh <imitfilm binary> <work folder>
set -u
IMITFILM="$1"
WORK="$2"
rm -rf "$WORK"
mkdir -p "$WORK"
failures=0

# expect_fail WHAT TEXT ARGS...: non-zero exit, TEXT on stderr, no flight in $WORK/out-WHAT.
expect_fail() {
  local what="$1" text="$2"
  shift 2
  local out="$WORK/out-${what// /-}"
  local err rc
  err=$("$IMITFILM" imitate "$@" --scene-seed 1 --out "$out" 2>&1 >/dev/null)
  rc=$?
  if [ "$rc" -eq 0 ]; then
    echo "FAIL $what: exit 0 (expected non-zero)"; failures=$((failures + 1)); return
  fi
  if ! grep -qF -- "$text" <<<"$err"; then
    echo "FAIL $what: stderr does not say '$text': $err"; failures=$((failures + 1)); return
  fi
  if [ -e "$out/flight.log" ] || [ -e "$out/flight.log.partial" ]; then
    echo "FAIL $what: a flight log was written"; failures=$((failures + 1)); return
  fi
  if [ -d "$out" ] && [ -n "$(ls -A "$out")" ]; then
    echo "FAIL $what: files were written: $(ls -A "$out")"; failures=$((failures + 1)); return
  fi
  echo "ok   $what (exit $rc): $(head -c 200 <<<"$err")"
}

# A good demo (orbiting, exact frames) and its style file.
"$IMITFILM" render --style orbiting --seed 3 --duration 4 --out "$WORK/demo.avi" >/dev/null 2>&1 \
  || { echo "FAIL: cannot render the demo"; exit 1; }
"$IMITFILM" style --labels "$WORK/demo.json" --out "$WORK/good.style" >/dev/null 2>&1 \
  || { echo "FAIL: cannot extract the demo's style"; exit 1; }
[ -s "$WORK/good.style" ] || { echo "FAIL: no style file written"; exit 1; }

# put_byte FILE OFFSET VALUE(0..255)
put_byte() { printf "\\x$(printf '%02x' "$3")" | dd of="$1" bs=1 seek="$2" conv=notrunc status=none; }
get_byte() { od -An -tu1 -j"$2" -N1 "$1" | tr -d ' '; }

# IMT-030: a missing style file.
expect_fail "missing style file" "cannot read the style file" --style-file "$WORK/none.style"
# IMT-031: one flipped byte inside a segment's style feature: only the CRC can tell.
cp "$WORK/good.style" "$WORK/crc.style"
put_byte "$WORK/crc.style" 60 $(( $(get_byte "$WORK/crc.style" 60) ^ 0xFF ))
cmp -s "$WORK/good.style" "$WORK/crc.style" && { echo "FAIL: the byte flip did nothing"; exit 1; }
expect_fail "bad crc" "CRC mismatch" --style-file "$WORK/crc.style"
# IMT-032: another format version (byte 8, the u16 version's low byte).
cp "$WORK/good.style" "$WORK/version.style"
put_byte "$WORK/version.style" 8 $(( $(get_byte "$WORK/version.style" 8) + 5 ))
expect_fail "other version" "another format version" --style-file "$WORK/version.style"
# IMT-033: a demo video that does not exist, and one that is not a video.
expect_fail "missing video" "cannot read the video" --demo "$WORK/none.avi" --box 100,100,40,80
echo "this is not a video" > "$WORK/junk.avi"
expect_fail "unreadable video" "cannot read the video" --demo "$WORK/junk.avi" --box 100,100,40,80
# IMT-034: a demo shorter than one snippet (1 s at 4 fps: 4 frames, a snippet takes 8).
"$IMITFILM" render --style orbiting --seed 1 --duration 1 --out "$WORK/short.avi" >/dev/null 2>&1 \
  || { echo "FAIL: cannot render the short demo"; exit 1; }
expect_fail "demo shorter than a snippet (labels)" "at least one snippet" --demo "$WORK/short.json"
expect_fail "demo shorter than a snippet (video)" "at least one snippet" --demo "$WORK/short.avi" --box 280,180,60,120
# IMT-035: a box outside the image.
expect_fail "box outside the image" "does not lie inside the 640x480 image" --demo "$WORK/demo.avi" --box 600,400,100,100
expect_fail "box negative" "does not lie inside the 640x480 image" --demo "$WORK/demo.avi" --box -5,10,40,80
expect_fail "box under 1.5 px wide" "under 1.5 px" --demo "$WORK/demo.avi" --box 300,200,1,40
# IMT-036: a demo video without a box.
expect_fail "video without box" "--box" --demo "$WORK/demo.avi"
# IMT-038: a detector's boxes that are not boxes, or a file that is not there.
printf '0,300,200,20\n' > "$WORK/bad.det"
expect_fail "bad detections" "bad.det:1: not five numbers" --demo "$WORK/demo.avi" --box 280,180,60,120 --detections "$WORK/bad.det"
expect_fail "missing detections" "cannot read the detections file" --demo "$WORK/demo.avi" --detections "$WORK/none.det"
# IMT-037: an unknown source for the demo camera's initial actions.
expect_fail "unknown demo actions" "wants labels or estimated" --demo "$WORK/demo.json" --demo-motion guessed
# IMT-103: --models naming a folder without models, or one whose quant.imfb is not a model blob.
expect_fail "models folder without models" "cannot read the models" --style-file "$WORK/good.style" --models "$WORK/no-models"
mkdir -p "$WORK/junk-models"
echo "not a blob" > "$WORK/junk-models/quant.imfb"
expect_fail "models that are not a blob" "not a usable quantised model blob" --style-file "$WORK/good.style" --models "$WORK/junk-models"
# IMT-104: a cut penalty or least p that is not a number in range.
expect_fail "cut penalty not a number" "--cut-penalty' wants a finite number" --demo "$WORK/demo.json" --cut-penalty lots
expect_fail "cut penalty out of range" "--cut-penalty wants a number in 0..1000" --demo "$WORK/demo.json" --cut-penalty 2000
expect_fail "least p out of range" "--least-p wants a number in 0..1" --demo "$WORK/demo.json" --least-p 1.5

if [ "$failures" -ne 0 ]; then
  echo "$failures bad-input case(s) failed"
  exit 1
fi
echo "all bad-input cases refused"
