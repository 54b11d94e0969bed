#!/bin/sh
# tools/bench-inflation.sh - docs/bench/inflation.md: the Pareto front on a
# ROS map (5 cm cells, metres) with the safety layers spread over
# --inflation-radius D (docs/model.md, "Safety in map units"), for D from
# today's three cells to 1 m, over seeds 1..N.
#
# Usage: tools/bench-inflation.sh PLAN MAP OUT [SEEDS]
#   PLAN   the imoabc-plan binary
#   MAP    a ROS map .yaml (the task below is for smoothers_world)
#   OUT    the Markdown page to write
#   SEEDS  number of seeds, default 10
# Writes the PNG of seed 1 for D = 0.15 and 0.5 beside OUT.
set -eu
plan=$1
map=$2
out=$3
seeds=${4:-10}
task="--start 2.5,1.5 --goal 14,12"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT INT TERM
dir=$(dirname "$out")

# One row of the seed-1 table and one line of per-seed numbers per run.
for d in 0.15 0.3 0.5 1.0; do
    s=1
    while [ "$s" -le "$seeds" ]; do
        png=""
        if [ "$s" -eq 1 ] && { [ "$d" = 0.15 ] || [ "$d" = 0.5 ]; }; then
            png="--png $dir/inflation-$d.png"
        fi
        # shellcheck disable=SC2086
        "$plan" --map "$map" $task --seed "$s" --inflation-radius "$d" \
            --front-csv "$work/f.csv" $png > "$work/sum.txt"
        hv=$(awk '$1 == "Hv" { print $2 }' "$work/sum.txt")
        awk -F, -v d="$d" -v s="$s" -v hv="$hv" '
            NR > 1 { n++; L[n] = $2; S[n] = $3; if ($4 == 1) k = n }
            END {
                spread = 0
                for (i = 2; i <= n; i++)
                    if (L[i] > L[1] + 0.05 && S[i] < 0.9 * S[1]) spread++
                printf "%s %d %d %s %.2f %.2f %.2f %.2f %.2f %.2f %d\n", d, s, n, hv,
                    L[1], S[1], L[k], S[k], L[n], S[n], spread
            }' "$work/f.csv" >> "$work/runs.txt"
        s=$((s + 1))
    done
done

# Medians over seeds of: members, spread, length range, safest / shortest safety.
med() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

{
    echo "## Safety layers in metres (bench-inflation)"
    echo
    echo "imoabc-plan on the ROS map smoothers_world (300 x 300 cells of 0.05 m), task"
    echo "$task, point robot, IMO-ABC defaults; the layers spread over"
    echo "--inflation-radius D (docs/model.md): D = 0.15 m is today's three cells, byte for byte."
    echo "*Spread*: members more than 5 cm longer and 10 % safer than the shortest, the choices"
    echo "a user really has. Hv is against the nadir each run freezes (ROS maps carry none), so"
    echo "it compares runs of one D, not D with D."
    echo
    echo "Seed 1:"
    echo
    echo "| D (m) | layers | members | spread | Hv | shortest (length, safety) | knee | safest |"
    echo "|---|---|---|---|---|---|---|---|"
    awk '$2 == 1 {
        layers = int($1 / 0.05 + 0.5)
        printf "| %s | %d | %d | %d | %s | %s, %s | %s, %s | %s, %s |\n", $1, layers, $3, $11, $4,
            $5, $6, $7, $8, $9, $10 }' "$work/runs.txt"
    echo
    echo "Medians over seeds 1..$seeds:"
    echo
    echo "| D (m) | members | spread | length range (m) | safest / shortest safety | Hv |"
    echo "|---|---|---|---|---|---|"
    for d in 0.15 0.3 0.5 1.0; do
        m=$(awk -v d="$d" '$1 == d { print $3 }' "$work/runs.txt" | med)
        sp=$(awk -v d="$d" '$1 == d { print $11 }' "$work/runs.txt" | med)
        lr=$(awk -v d="$d" '$1 == d { printf "%.2f\n", $9 - $5 }' "$work/runs.txt" | med)
        ra=$(awk -v d="$d" '$1 == d { printf "%.3f\n", $10 / $6 }' "$work/runs.txt" | med)
        hv=$(awk -v d="$d" '$1 == d { print $4 }' "$work/runs.txt" | med)
        echo "| $d | $m | $sp | $lr | $ra | $hv |"
    done
    echo
    echo "Seed 1, D = 0.15 m (today) and D = 0.5 m:"
    echo
    echo "![D = 0.15 m](inflation-0.15.png) ![D = 0.5 m](inflation-0.5.png)"
} > "$out"
