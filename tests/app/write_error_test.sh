#!/usr/bin/env bash
# ctest helper: a write error during a run (here a file-size limit, as a full disk would give)
# stops `stitchsim run` at once with exit 3, names the file, and leaves only complete files:
# history.csv ends with a complete line and has as many fields on every line as its header, no
# .tmp file is left, and the .pvd lists only frames that exist.
# usage: write_error_test.sh STITCHSIM SCENE WORKDIR
set -u
stitchsim=$1 scene=$2 work=$3
mkdir -p "$work"
fail() { echo "write_error_test: $*" >&2; exit 1; }
# 4 KB: the first VTK frame fails; 16 KB: history.csv fails after some frames.
for limit in 4 16; do
  out="$work/limit$limit"
  rm -rf "$out"
  (
    trap '' XFSZ  # the signal a write past the limit raises; ignored, the write fails (EFBIG)
    ulimit -f "$limit"
    exec "$stitchsim" run "$scene" --out "$out" --quiet
  ) >"$work/limit$limit.log" 2>&1
  rc=$?
  [[ $rc == 3 ]] || fail "limit $limit KB: exit $rc, expected 3 ($(tail -2 "$work/limit$limit.log"))"
  grep -q "failed" "$work/limit$limit.log" || fail "limit $limit KB: no write error reported"
  [[ ! -e "$out/summary.json" ]] || fail "limit $limit KB: summary.json written after the error"
  [[ -z $(find "$out" -name '*.tmp') ]] || fail "limit $limit KB: a .tmp file was left"
  [[ $(tail -c1 "$out/history.csv" | od -An -c | tr -d ' ') == '\n' ]] ||
    fail "limit $limit KB: history.csv ends mid-line"
  fields=$(head -1 "$out/history.csv" | awk -F, '{print NF}')
  awk -F, -v n="$fields" 'NF != n { exit 1 }' "$out/history.csv" ||
    fail "limit $limit KB: a history.csv line has another field count than the header"
  for f in $(grep -o 'file="[^"]*"' "$out"/*.pvd 2>/dev/null | sed 's/.*file="//; s/"$//'); do
    [[ -f "$out/$f" ]] || fail "limit $limit KB: the .pvd lists $f, which is missing"
  done
done
grep -q "history.csv' failed at step" "$work/limit16.log" ||
  fail "the 16 KB run did not stop on history.csv ($(tail -1 "$work/limit16.log"))"
echo "write_error_test: write errors stop the run with exit 3, outputs complete"
