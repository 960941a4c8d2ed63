#!/usr/bin/env bash
# Writes the seed corpora built from the shipped files into OUT/<target>/:
#   scenario  every scenarios/*.json (the schema aside)
#   movingai  every tests/data/movingai .map, and each .map with its .scen
#             joined by the part separator "\n%%\n"
# The hand-made seeds and the regression files are committed in
# tests/fuzz/corpus/<target>/ (the results target's seeds are folders of a
# real sharded sweep there).
# Usage: tests/fuzz/make_seeds.sh OUT
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:?usage: make_seeds.sh OUT}
mkdir -p "$out/scenario" "$out/movingai" "$out/results" "$out/pointcloud"
for f in scenarios/*.json; do
  [ "$(basename "$f")" = schema.json ] || cp "$f" "$out/scenario/"
done
for m in tests/data/movingai/*.map; do
  base=$(basename "$m" .map)
  cp "$m" "$out/movingai/$base.map"
  if [ -f "${m%.map}.scen" ]; then
    { cat "$m"; printf '\n%%%%\n'; cat "${m%.map}.scen"; } > "$out/movingai/$base.map+scen"
  fi
done
