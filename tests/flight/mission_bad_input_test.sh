#!/bin/sh
# FLT-001: `imitfilm-flight --board NAME --style FILE` checks the style file and every device before
# anything flies: each problem is a non-zero exit with a message that names it, and no flight log.
set -eu
flight="$1"
imitfilm="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$imitfilm" render --style orbiting --seed 3 --duration 8 --out "$work/demo.avi" > /dev/null
"$imitfilm" style --labels "$work/demo.json" --out "$work/demo.style" > /dev/null
cp "$work/demo.style" "$work/bad.style"
printf 'X' | dd of="$work/bad.style" bs=1 seek=40 conv=notrunc 2> /dev/null
mkdir "$work/log"

expect() {  # expect STATUS PATTERN -- command...
  want="$1"; pattern="$2"; shift 3
  set +e
  "$@" > "$work/out" 2> "$work/err"
  got=$?
  set -e
  if [ "$got" != "$want" ] || ! grep -q "$pattern" "$work/err"; then
    echo "FAILED: $* -> exit $got (want $want), stderr:"; cat "$work/err"; exit 1
  fi
  if [ -e "$work/log/flight.log" ]; then echo "FAILED: $* wrote a flight log"; exit 1; fi
}
expect 2 "unknown board" -- "$flight" --board nope --style "$work/demo.style" --log "$work/log"
expect 2 "give --board" -- "$flight" --board tx2-m100 --log "$work/log"
expect 3 "cannot read the style file" -- "$flight" --board tx2-m100 --style "$work/missing.style" --log "$work/log"
expect 2 "CRC" -- "$flight" --board tx2-m100 --style "$work/bad.style" --log "$work/log"
expect 2 "not a usable style file" -- "$flight" --board host-sim --style "$work/demo.json" --log "$work/log"
# This machine has no TX2 UART and no simulator on the pty: the DJI link is checked first.
expect 3 "DJI link is not there" -- "$flight" --board tx2-m100 --style "$work/demo.style" --dji "$work/no-tty" --log "$work/log"
expect 3 "imitfilm sim-fc" -- "$flight" --board host-sim --style "$work/demo.style" --dji "$work/no-pty" --camera "$work/demo.y8" --log "$work/log"
echo "mission_bad_input: ok"
