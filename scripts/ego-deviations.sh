#!/usr/bin/env bash
# The measured effect of each remaining difference between our `ego` and
# the released EGO-Planner that a parameter can switch (docs/deviations.md,
# "EGO-Planner: what differs from the released code"): both paper scenes,
# 40 trials, seed 1, one change at a time from the default configuration
# (the `quadrotor` reaction preset included). Prints a Markdown table of
# successes out of 40 per scene; deterministic, so a rerun on the same
# build prints the same table.
#   scripts/ego-deviations.sh [JOBS]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${1:-$(nproc 2>/dev/null || echo 2)}
out=$(mktemp -d /tmp/ranav-ego-deviations.XXXXXX)
trap 'rm -rf "$out"' EXIT

# name | what it puts back to the released behaviour | --set lines (space separated)
variants=(
  "default|none (our ego as committed)|"
  "pair_memory|no anchor-pair memory across replans|planner.ego.pair_memory=false"
  "inflation|inflation without the robot radius (released: point robot, 0.099 m)|planner.ego.inflate_by_robot_radius=false"
  "box|map box of +-5.5 m cleared per cloud (released)|planner.ego.map_ego_box_half_m=5.5"
  "doublings|3 collision-repair solves, lambda_c up to 2 (released)|planner.ego.max_collision_doublings=2"
  "reallocation|one time-reallocation round (released: one, non-uniform; ours stays uniform)|planner.ego.max_reallocations=1"
  "give_up|no 10 s give-up (released has none)|planner.ego.give_up_after_s=1000000"
  "fov|the released simulator's 120 deg sensor cone|sensor.fov_deg=120"
  "rate|the released simulator's 12 Hz clouds|sensor.rate_hz=12"
  "ideal|the ideal plant (robot.reaction=ideal)|robot.reaction=ideal"
)

echo "| what is put back to the released behaviour | \`--set\` | scene1_urban | scene2_outdoor |"
echo "|---|---|---:|---:|"
for v in "${variants[@]}"; do
  IFS='|' read -r name what sets <<< "$v"
  args=()
  for s in $sets; do args+=(--set "$s"); done
  build/ranav bench --scenarios scenarios/scene1_urban.json,scenarios/scene2_outdoor.json --planners ego \
    --trials 40 --jobs "$jobs" "${args[@]}" --out "$out/$name" > "$out/$name.log" 2>&1 ||
    { cat "$out/$name.log"; exit 1; }
  counts=$(python3 - "$out/$name/trials.jsonl" <<'EOF'
import json, sys
ok = {}
for line in open(sys.argv[1]):
    r = json.loads(line)
    ok.setdefault(r["scenario"], [0, 0])
    ok[r["scenario"]][0] += r["outcome"] == "success"
    ok[r["scenario"]][1] += 1
print(" | ".join(f"{ok[s][0]}/{ok[s][1]}" for s in ("scene1_urban", "scene2_outdoor")))
EOF
)
  echo "| $what | ${sets:--} | $counts |"
done
