#!/bin/sh
# FLT-002: the board binary flies the mission on the host-sim board in real time: `imitfilm sim-fc`
# serves the simulated M100 on a pseudo-terminal, `imitfilm-flight --board host-sim` activates,
# obtains control authority and sends setpoints on the real-time executor, and its flight log
# replays with 0 mismatches (whatever deadlines the loaded host missed: replay follows the log).
set -eu
flight="$1"
imitfilm="$2"
work="$(mktemp -d)"
pty="$work/fc"
cleanup() { [ -n "${fc_pid:-}" ] && kill "$fc_pid" 2> /dev/null; rm -rf "$work"; }
trap cleanup EXIT
"$imitfilm" render --style orbiting --seed 3 --duration 8 --out "$work/demo.avi" > /dev/null
"$imitfilm" style --labels "$work/demo.json" --out "$work/demo.style" > /dev/null
"$imitfilm" sim-fc --link "$pty" --duration 12 > "$work/fc.log" 2>&1 &
fc_pid=$!
for i in 1 2 3 4 5 6 7 8 9 10; do [ -e "$pty" ] && break; sleep 0.2; done
"$flight" --board host-sim --style "$work/demo.style" --dji "$pty" --camera "$work/demo.y8" --duration 4 \
  --log "$work" > "$work/flight.out" 2> "$work/flight.err"
cat "$work/flight.out"
grep -q "link flying" "$work/flight.out" || { echo "FAILED: the mission never flew"; cat "$work/flight.err"; exit 1; }
sent=$(sed -n 's/.*, \([0-9]*\) setpoints sent.*/\1/p' "$work/flight.out")
[ "${sent:-0}" -gt 50 ] || { echo "FAILED: only ${sent:-0} setpoints sent"; exit 1; }
"$flight" replay "$work/flight.log" --json > "$work/replay.json"
grep -q '"mismatches": 0,' "$work/replay.json" || { echo "FAILED: replay differs"; cat "$work/replay.json"; exit 1; }
echo "host_sim_mission: ok ($sent setpoints, replay identical)"
