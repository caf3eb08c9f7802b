#!/usr/bin/env bash
# ctest helper: SIGINT and SIGTERM end `stitchsim run` at the current step with exit 130 / 143,
# a summary.json whose status is "interrupted", a history.csv whose last line is complete, and
# a .pvd that lists only frames that exist.
# usage: interrupt_test.sh STITCHSIM SCENE WORKDIR
set -u
stitchsim=$1 scene=$2 work=$3
mkdir -p "$work"
fail() { echo "interrupt_test: $*" >&2; exit 1; }
for sig in INT TERM; do
  out="$work/$sig"
  rm -rf "$out"
  "$stitchsim" run "$scene" --out "$out" --quiet >"$work/$sig.log" 2>&1 &
  pid=$!
  # Wait until the run has written some history (the set-up done), then signal it.
  for _ in $(seq 100); do
    [[ -f "$out/history.csv" ]] && (($(wc -l <"$out/history.csv") > 5)) && break
    sleep 0.1
  done
  kill -"$sig" "$pid"
  wait "$pid"
  rc=$?
  want=$([[ $sig == INT ]] && echo 130 || echo 143)
  [[ $rc == "$want" ]] || fail "SIG$sig: exit $rc, expected $want ($(tail -2 "$work/$sig.log"))"
  grep -q '"status":"interrupted"' "$out/summary.json" || fail "SIG$sig: summary.json not interrupted"
  [[ $(tail -c1 "$out/history.csv" | od -An -c | tr -d ' ') == '\n' ]] ||
    fail "SIG$sig: history.csv ends mid-line"
  for f in $(grep -o 'file="[^"]*"' "$out"/*.pvd | sed 's/.*file="//; s/"$//'); do
    [[ -f "$out/$f" ]] || fail "SIG$sig: the .pvd lists $f, which is missing"
  done
  grep -q "quasi-static checks: not assessed" "$work/$sig.log" ||
    fail "SIG$sig: the early stop printed quasi-static verdicts"
done
echo "interrupt_test: SIGINT -> 130, SIGTERM -> 143, outputs valid"
