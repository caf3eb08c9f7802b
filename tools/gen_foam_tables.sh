#!/usr/bin/env bash
# Regenerates data/foam/*.toml from core/materials/foam_curve.cc (needs bash and a C++20 compiler only).
# Usage: tools/gen_foam_tables.sh [output directory, default data/foam]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/data/foam}"
cxx="${CXX:-c++}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$cxx" -std=c++20 -O2 -I"$root" -o "$tmp/gen_foam_tables" "$root/tools/gen_foam_tables.cc" \
  "$root/core/materials/foam_curve.cc" "$root/core/materials/crushable_foam.cc" "$root/core/materials/ductile_damage.cc"
mkdir -p "$out"
"$tmp/gen_foam_tables" "$out"
echo "wrote $out/rohacell_51wf.toml and $out/rohacell_71rist.toml"
