#!/bin/sh
# CLI-001 (DESIGN.md section 11): every command of `imitfilm --help` answers `--help` with exit 0 and
# a first line "usage: imitfilm COMMAND ...", the command named once. Usage: help_test.sh PATH/TO/imitfilm
set -eu
B="$1"
fail() { echo "FAIL: $*" >&2; exit 1; }
cmds=$("$B" --help | sed -n 's/^  \([a-z][a-z-]*\) .*/\1/p')
[ -n "$cmds" ] || fail "no commands listed by --help"
n=0
for c in $cmds; do
  first=$("$B" "$c" --help | head -n 1) || fail "$c --help exited non-zero"
  case "$first" in
    "usage: imitfilm $c imitfilm"*) fail "$c --help names the command twice: $first" ;;
    "usage: imitfilm $c"*) ;;
    *) fail "$c --help does not start with its usage line: $first" ;;
  esac
  n=$((n + 1))
done
[ "$n" -ge 10 ] || fail "only $n commands listed"
echo "ok: $n commands"
