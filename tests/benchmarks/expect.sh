#!/usr/bin/env bash
# Runs a command and passes only when it exits with the status expected AND its output says
# what is expected: ctest's PASS_REGULAR_EXPRESSION alone ignores the exit status, so a program
# whose own checks fail (exit 1) after printing the expected line would pass.
# Usage: expect.sh [--exit N] [--skip N] [--match ERE]... [--reject ERE]... -- COMMAND [ARG...]
#   --exit N      the status expected (default 0; a refusal of bad input is 2)
#   --skip N      the command exiting N means "skipped": expect.sh exits N too, for ctest's
#                 SKIP_RETURN_CODE
#   --match ERE   a line of the output (stdout and stderr together) must match (grep -E)
#   --reject ERE  no line of the output may match
# The command's output is passed through, then one line says why the test failed.
set -u
want=0 skip="" matches=() rejects=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --exit) want="$2"; shift 2 ;;
    --skip) skip="$2"; shift 2 ;;
    --match) matches+=("$2"); shift 2 ;;
    --reject) rejects+=("$2"); shift 2 ;;
    --) shift; break ;;
    *) echo "expect.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[[ $# -gt 0 ]] || { echo "expect.sh: no command after --" >&2; exit 2; }
# The output is held in a variable, not a file: the test must not depend on TMPDIR.
out=$("$@" 2>&1)
status=$?
printf '%s\n' "$out"
[[ -n "$skip" && "$status" == "$skip" ]] && exit "$skip"
ok=0
if [[ "$status" != "$want" ]]; then
  echo "expect.sh: exit status $status, expected $want: $*"
  ok=1
fi
for re in "${matches[@]+"${matches[@]}"}"; do
  printf '%s\n' "$out" | grep -Eq -- "$re" || { echo "expect.sh: no line matches '$re'"; ok=1; }
done
for re in "${rejects[@]+"${rejects[@]}"}"; do
  if printf '%s\n' "$out" | grep -Eq -- "$re"; then
    echo "expect.sh: a line matches '$re', which must not appear"
    ok=1
  fi
done
exit "$ok"
