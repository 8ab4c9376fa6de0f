#!/usr/bin/env bash
# IMT-060..IMT-062: `imitfilm replay --action-override` replays a flight flown with substitute action
# networks (closed-loop's scratch baseline): with the blobs it flew, 0 mismatches and exit 0; without
# them, exit 2 and a message that says how to replay it (the log names them by CRC-32, FAPP-052); a
# missing file, a blob that is not an action network, an empty name, or a log of another app: exit 2
# with a message that names the problem.
# Run by ctest as: cli_replay_override_test.sh <imitfilm binary> <work folder>
set -u
IMITFILM="$1"
WORK="$2"
rm -rf "$WORK"
mkdir -p "$WORK"
failures=0

# expect RC TEXT ARGS...: `imitfilm replay ARGS` exits RC and prints TEXT (stdout or stderr).
expect() {
  local want="$1" text="$2"
  shift 2
  local out rc
  out=$("$IMITFILM" replay "$@" 2>&1)
  rc=$?
  if [ "$rc" -ne "$want" ]; then
    echo "FAIL replay $*: exit $rc (expected $want): $out"; failures=$((failures + 1)); return
  fi
  if ! grep -qF -- "$text" <<<"$out"; then
    echo "FAIL replay $*: output does not say '$text': $out"; failures=$((failures + 1)); return
  fi
  echo "ok   exit $rc: $(tail -n 2 <<<"$out" | head -c 240)"
}

# One short orbiting demo, flown by the shipped network and by a scratch network (50 steps).
"$IMITFILM" closed-loop --scenes 1 --styles orbiting --duration 6 --mixed 0 --baseline-single \
  --baseline-steps 50 --out "$WORK/cl" >/dev/null 2>&1 || { echo "FAIL: closed-loop did not run"; exit 1; }
B="$WORK/cl/orbiting_0/baseline"
[ -s "$B/flight.log" ] && [ -s "$B/scratch_segment0.imfb" ] || { echo "FAIL: no baseline flight"; exit 1; }

# IMT-060: with the networks it flew, the baseline flight replays exactly.
expect 0 "mismatches 0," "$B/flight.log" --action-override "$B/scratch_segment0.imfb"
# IMT-061: without them it is refused before any output (the log names the blobs it flew), and says
# how to replay it.
expect 2 "replay it with --action-override" "$B/flight.log"
# IMT-062: bad --action-override values are refused before anything is replayed.
expect 2 "cannot read action network" "$B/flight.log" --action-override "$B/none.imfb"
expect 2 "--action-override refused" "$B/flight.log" --action-override "$B/flight.log"
expect 2 "empty file name" "$B/flight.log" --action-override ","
"$IMITFILM" runtime --ticks 100 --log "$WORK/synthetic.log" >/dev/null 2>&1 \
  || { echo "FAIL: the synthetic runtime did not write a log"; exit 1; }
expect 2 "applies to flight logs of the film app" "$WORK/synthetic.log" --action-override "$B/scratch_segment0.imfb"
# IMT-103: --models naming a folder without models is refused before anything is replayed; the
# proposed flight (the shipped models) replays with no --models.
expect 2 "cannot read the models" "$WORK/cl/orbiting_0/flight.log" --models "$WORK/none"
expect 0 "mismatches 0," "$WORK/cl/orbiting_0/flight.log"

[ "$failures" -eq 0 ] || { echo "$failures check(s) failed"; exit 1; }
echo "all replay --action-override checks passed"
