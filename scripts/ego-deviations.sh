#!/usr/bin/env bash
# The measured effect of each difference between our local planners and the
# released EGO-Planner that a parameter can switch (docs/deviations.md,
# "EGO-Planner: what differs from the released code"): both paper scenes,
# 40 trials, seed 1, one change at a time from the default configuration
# (the released behaviour and the `quadrotor` reaction preset). The first
# rows put one released behaviour back to this project's former choice, the
# later ones change what stays different from the released code. Prints a
# Markdown table of successes out of 40 per planner and scene;
# deterministic, so a rerun on the same build prints the same table.
#   scripts/ego-deviations.sh [JOBS] [PLANNERS]   (PLANNERS: comma list, default ego,ranav)
#   ROWS=default,occlusion scripts/ego-deviations.sh ...   (only the rows named)
# A key's "{bounds}" is each scene's bounds ("xmin,ymin,xmax,ymax"): such a
# row flies the scenes one at a time.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${1:-$(nproc 2>/dev/null || echo 2)}
planners=${2:-ego,ranav}
out=$(mktemp -d /tmp/ranav-ego-deviations.XXXXXX)
trap 'rm -rf "$out"' EXIT

# The former choices, one --set key each, as the ablation row
# ablation/ego_reimplementation of `ranav reproduce` sets them: read from
# ego_reimplementation_sets() in src/app/cmd_reproduce.cpp, so that the two
# cannot drift apart.
former=$(python3 - <<'PY'
import re
src = open("src/app/cmd_reproduce.cpp").read()
body = re.search(r"ego_reimplementation_sets\(\) \{(.*?)\n\}", src, re.S).group(1)
print(" ".join(re.findall(r'"([a-z_0-9]+=[^"]*)"', body)))
PY
)
[[ -n "$former" ]] || { echo "ego-deviations.sh: no former keys in src/app/cmd_reproduce.cpp" >&2; exit 2; }
nformer=$(wc -w <<< "$former")

# name | what changes from the default | planner keys (set for every planner) | other --set lines
variants=(
  "default|none (the released behaviour, as committed)||"
  "attempts|one replan attempt instead of three|replan_attempts=1|"
  "restart|a failed replan plans afresh from the robot's state|failed_replan=restart|"
  "acc|a fresh plan starts from the measured acceleration|fresh_start_acceleration=measured|"
  "remainder|no safety check of the last third|safety_check_remainder=false|"
  "outside|outside the map is free for the safety check|safety_outside_map_blocked=false|"
  "braking|no safety check while braking|safety_in_every_state=false|"
  "trigger|rebound test at every evaluation|rebound_trigger=every_evaluation|"
  "segmentation|runs of control points, not polygon edges|segmentation=control_points|"
  "guide|a missing guide path fails the plan|guide_failure=fail_plan|"
  "doublings|four repair solves, lambda_c up to 4|max_collision_doublings=3|"
  "uniform|time stretched uniformly, not by lengthenTime|reallocation_stretch=uniform|"
  "rounds|three reallocation rounds|max_reallocations=3|"
  "target|v_max at the local target|target_velocity=v_max|"
  "memory|anchor-pair memory across replans|pair_memory=true|"
  "line_target|the local target on the start-goal line, moved out of obstacles|local_target=line|"
  "brake|a braking stop at a_max instead of holding the position|emergency_stop=brake|"
  "same_call|the replan in the call that triggers it|replan_in=same_call|"
  "pin|Q0..Q2 pinned to the exact start state|pin_start=true|"
  "short|2 sqrt(d/a) for a short fresh plan|short_plan_duration=trapezoid|"
  "straight|a straight replan path to the target|replan_path=straight|"
  "linesearch|20 line-search trials instead of liblbfgs' 40|lbfgs_max_linesearch=20|"
  "post_check|the examined part checked, repaired even on a hit in the first knot interval|post_check=examined|"
  "solver_error|a solver error ignored (the best point kept)|solver_error=keep_best|"
  "new_pairs|rebound and repair pairs for the new points only, at the first crossing|new_pairs=new_points|"
  "two_quintics|the random retry as two quintics timed by the detour|random_retry_path=two_quintics|"
  "safety_step|the safety check's samples 0.05 m / v_max apart|safety_sample_step_s=0|"
  "failure_count|every failure counted for the random retry|failure_count=every_failure|"
  "nocedal_wright|LBFGS++'s Nocedal-Wright line search instead of Moré-Thuente|lbfgs_line_search=nocedal_wright|"
  "at_evaluation|a found obstacle ends the solve at the evaluation that finds it|rebound_stop=at_evaluation|"
  "no_corner_cutting|the guide A* does not cut corners|guide_corner_cutting=false|"
  "keep_runs|a run without a guide path goes without pairs, the other runs kept|rebound_runs=keep|"
  "shared_ends|a free point between two runs paired by both, the rebound's scan going on after a run|run_ends=shared|"
  "nearest_copies|points without a crossing copy the nearest pair; a one-edge run's ends on the surface|pair_copies=nearest|"
  "fraction_end|the last examined point floor(2N/3)|examined_end=fraction|"
  "scan_from_q3|the rebound's scan from Q3, a run starting at the point before its first blocked one|rebound_scan_start=free_points|"
  "march_from_point|p on samples a whole number of cells from the control point|pair_march=from_point|"
  "former|all of the above: this project's former choices|$former|"
  "more_thuente_paper|Moré-Thuente with the paper's third-case bound|lbfgs_line_search=more_thuente_paper|"
  "hull|EGO's per-axis hull test for reallocation (released)|reallocation_check=hull_per_axis|"
  "inflation|inflation without the robot radius (released: point robot, 0.099 m)|inflate_by_robot_radius=false|"
  "box|map box of +-5.5 m cleared per cloud (released)|map_ego_box_half_m=5.5|"
  "give_up|no 10 s give-up (released has none)|give_up_after_s=1000000|"
  "fov|the released simulator's 120 deg sensor cone||sensor.fov_deg=120"
  "rate|the released simulator's 12 Hz clouds||sensor.rate_hz=12"
  "ideal|the ideal plant||robot.reaction=ideal"
  "occlusion|the released simulator's cloud, which sees through walls||sensor.occlusion=false"
  "kept_map|the released map: the 5.5 m box cleared per cloud, marks outside it kept (a 50 m window)|map_ego_box_half_m=5.5 map_window_m=50|"
  "wait_target|WAIT_TARGET after a trajectory flown to its end (released)|trajectory_end=wait_target|"
  "requeue|the guide A* does not re-queue (released)|guide_requeue=false|"
  "fresh_sampling|a fresh polynomial sampled every ts, ts shrunk by 1.5 to 0.6 m (released)|fresh_sampling=released|"
  "map_bounds|a fixed map, outside it occupied, at each scene's bounds (released)|map_bounds={bounds}|"
)
scenes=(scenarios/scene1_urban.json scenarios/scene2_outdoor.json)
bounds_of() {
  python3 -c 'import json,sys; b=json.load(open(sys.argv[1]))["bounds"]; print(",".join(f"{v:g}" for v in b["min"]+b["max"]))' "$1"
}

IFS=',' read -r -a plist <<< "$planners"
header="| what changes from the default | \`--set\` (per planner) |"
rule="|---|---|"
for p in "${plist[@]}"; do header+=" \`$p\` scene1 | \`$p\` scene2 |"; rule+="---:|---:|"; done
echo "$header"
echo "$rule"
for v in "${variants[@]}"; do
  IFS='|' read -r name what keys sets <<< "$v"
  [[ -n "${ROWS:-}" && ",$ROWS," != *",$name,"* ]] && continue
  groups=("$(IFS=,; echo "${scenes[*]}")")
  [[ "$keys" == *"{bounds}"* ]] && groups=("${scenes[@]}")
  records=()
  for g in "${groups[@]}"; do
    args=()
    for p in "${plist[@]}"; do
      for k in $keys; do
        # The box row measures ego's box alone; kept_map sets it for every planner.
        if [[ "$name" == box && "$p" != ego ]]; then continue; fi
        [[ "$k" == *"{bounds}"* ]] && k=${k//\{bounds\}/$(bounds_of "$g")}
        args+=(--set "planner.$p.$k")
      done
    done
    for s in $sets; do args+=(--set "$s"); done
    dir="$out/$name-${#records[@]}"
    build/ranav bench --scenarios "$g" --planners "$planners" --trials 40 --jobs "$jobs" "${args[@]}" \
      --out "$dir" > "$dir.log" 2>&1 || { cat "$dir.log"; exit 1; }
    records+=("$dir/trials.jsonl")
  done
  counts=$(python3 - "$planners" "${records[@]}" <<'PY'
import json, sys
ok = {}
for path in sys.argv[2:]:
    for line in open(path):
        r = json.loads(line)
        k = (r["planner"], r["scenario"])
        ok.setdefault(k, [0, 0])
        ok[k][0] += r["outcome"] == "success"
        ok[k][1] += 1
cells = []
for p in sys.argv[1].split(","):
    for s in ("scene1_urban", "scene2_outdoor"):
        cells.append(f"{ok[(p, s)][0]}/{ok[(p, s)][1]}")
print(" | ".join(cells))
PY
)
  shown=${keys:-$sets}
  [[ -n "$keys" && -n "$sets" ]] && shown="$keys $sets"
  [[ "$name" == former ]] && shown="(the $nformer keys of ablation/ego_reimplementation)"
  echo "| $what | ${shown:--} | $counts |"
done
