#!/usr/bin/env bash
# ctest helper: bytes that are not printable ASCII in a command line (an option, a value, a
# command, a file name) reach the terminal as \xNN, never raw, and the exit code is still the
# one for its kind of error (2 a bad command line, 3 a bad input file).
# usage: raw_bytes_test.sh STITCHSIM
set -u
stitchsim=$1
fail() { echo "raw_bytes_test: $*" >&2; exit 1; }
check() {  # check EXPECTED_EXIT ARGS...: stderr has \xFF and no byte outside printable ASCII
  local want=$1
  shift
  local err rc
  err=$("$stitchsim" "$@" 2>&1 >/dev/null)
  rc=$?
  [[ $rc -eq $want ]] || fail "exit $rc, expected $want: $*"
  [[ $err == *'\xFF'* ]] || fail "no \\xFF in: $err"
  if LC_ALL=C grep -q '[^[:print:][:space:]]' <<<"$err"; then fail "raw bytes in: $err"; fi
}
check 2 verify $'--ca\xffse'
check 2 verify --case $'x\xff'
check 2 $'ver\xffify'
check 3 run $'/nonexistent/\xff.toml' --out "${TMPDIR:-/tmp}/raw_bytes_out"
echo "raw_bytes_test: all messages printable"
