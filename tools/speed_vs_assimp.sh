#!/usr/bin/env bash
# Whole-process speed and memory of hal info / hal convert against Assimp's
# `assimp info` (assimp-utils), and of a batch hal analyze, as
# docs/performance.md describes. Run from the repository's root after a
# Release build:
#   bash tools/speed_vs_assimp.sh [BUILD_DIR] [RUNS]      (defaults: build, 5)
# Files: a generated 77 MB BVH (CMU 10_01 repeated to 60,000 frames × 132
# channels, by tools/make_long_bvh.sh, in a temporary folder deleted at the
# end), the largest corpus BVH (10_01) and the largest corpus AMC (135_04).
# Each command runs RUNS times, the commands taking turns (hal info, assimp
# info, hal convert, ... then again), after one warm-up round; per command it
# prints the median wall time, MB/s of input (10^6 bytes per second),
# the median of the run-by-run ratios assimp/hal (how many times faster hal
# is), the largest max RSS of its runs (/usr/bin/time -v's "Maximum resident
# set size") and the memory bound 1.2 × (frames × channels × 8 bytes + the
# file's size). Then hal analyze of a corpus folder (every .amc below it, one
# job): samples (frames × channels, summed) per CPU second (user + system).
# Needs bash 5 (EPOCHREALTIME), GNU time as /usr/bin/time, awk; assimp is
# optional (no ratio without it). The machine is shared: read medians and
# ratios, not single runs.
set -euo pipefail
build=${1:-build}
runs=${2:-5}
hal="$build/hal"
mocap=${HAL_MOCAP_DIR:-../shared/mocap}
assimp=$(command -v assimp || true)
[ -x "$hal" ] || { echo "no $hal: build first" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "needs GNU time as /usr/bin/time (Debian: time)" >&2; exit 2; }
[ -n "${EPOCHREALTIME:-}" ] || { echo "needs bash 5 (EPOCHREALTIME)" >&2; exit 2; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
long="$tmp/long_60000.bvh"
bash "$(dirname "$0")/make_long_bvh.sh" "$mocap/cmu-bvh/daz-friendly/10/10_01.bvh" 60000 "$long"
amc="$mocap/cmu-amc/135/135_04.amc"
files=("$long" "$mocap/cmu-bvh/daz-friendly/10/10_01.bvh" "$amc")

# The commands run on a file, by label: hal info, hal convert to BVH (and to
# AMC for an AMC), assimp info (BVH only: Assimp reads no AMC).
commands_for() {
    case $1 in
        *.bvh) echo "hal_info hal_convert_bvh${assimp:+ assimp_info}" ;;
        *.amc) echo "hal_info hal_convert_bvh hal_convert_amc" ;;
    esac
}
command_line() {  # LABEL FILE: sets cmd to the command
    case $1 in
        hal_info) cmd=("$hal" info "$2") ;;
        hal_convert_bvh) cmd=("$hal" convert "$2" -o "$tmp/out.bvh") ;;
        hal_convert_amc) cmd=("$hal" convert "$2" -o "$tmp/out.amc") ;;
        assimp_info) cmd=("$assimp" info "$2") ;;
    esac
}

# One run: appends "FILE_INDEX LABEL ROUND WALL_SECONDS CPU_SECONDS
# MAX_RSS_KB" to $tmp/runs. The wall time is taken around /usr/bin/time, so
# it includes starting the process (as a user waits for it); the CPU time
# (user + system) is the process's own, less moved by the machine's load.
measure() {
    local index=$1 label=$2 round=$3
    command_line "$label" "${files[$index]}"
    local start=$EPOCHREALTIME
    if ! /usr/bin/time -f '%U %S %M' -o "$tmp/rss" "${cmd[@]}" >/dev/null 2>"$tmp/err"; then
        echo "failed: ${cmd[*]}" >&2
        cat "$tmp/err" >&2
        exit 1
    fi
    local end=$EPOCHREALTIME
    echo "$index $label $round $(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.6f", b - a }') $(tail -n 1 "$tmp/rss" | awk '{ printf "%.2f %d", $1 + $2, $3 }')" >> "$tmp/runs"
}

: > "$tmp/runs"
for round in $(seq 0 "$runs"); do  # round 0 is the warm-up, not counted
    for index in "${!files[@]}"; do
        for label in $(commands_for "${files[$index]}"); do measure "$index" "$label" "$round"; done
    done
done

# frames × channels of a file, from hal info --format=json
samples_of() {
    "$hal" info --format=json "$1" | awk '{
        match($0, /"frames":[0-9]+/); f = substr($0, RSTART + 9, RLENGTH - 9)
        match($0, /"channel_count":[0-9]+/); c = substr($0, RSTART + 16, RLENGTH - 16)
        print f * c }'
}

echo "whole-process figures: medians of $runs runs, the commands taking turns; $(nproc) cores"
echo "wall: elapsed; cpu: user + system; x assimp: median of the run-by-run ratios assimp / hal"
echo "baseline RSS (hal --help): $(/usr/bin/time -f '%M' "$hal" --help 2>&1 >/dev/null | tail -n 1 | awk '{ printf "%.1f MB", $1 / 1024 }')"
printf '%-16s %7s  %-16s %8s %7s %7s %7s %8s %8s %9s %9s\n' file "MB" command "wall s" "MB/s" "cpu s" "MB/s" "x assimp" "(cpu)" "maxRSS MB" "bound MB"
for index in "${!files[@]}"; do
    file=${files[$index]}
    size=$(stat -c %s "$file")
    samples=$(samples_of "$file")
    for label in $(commands_for "$file"); do
        awk -v index_="$index" -v label="$label" -v size="$size" -v samples="$samples" -v name="$(basename "$file")" '
            function median(a, n,   i, j, t) {
                for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
                return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
            }
            function ratio(column,   k, p, m, r) {
                m = 0
                for (k in wall) {
                    split(k, p, " ")
                    if (p[2] == label && ((p[1] " assimp_info") in wall))
                        r[++m] = column == "wall" ? wall[p[1] " assimp_info"] / wall[k] : cpu[p[1] " assimp_info"] / cpu[k]
                }
                return m > 0 ? sprintf("%.1f", median(r, m)) : "-"
            }
            $1 == index_ && $3 > 0 {
                wall[$3 " " $2] = $4; cpu[$3 " " $2] = $5 > 0.005 ? $5 : 0.005
                if ($2 == label) { n++; w[n] = $4; c[n] = $5; if ($6 > rss) rss = $6 }
            }
            END {
                t = median(w, n); u = median(c, n)
                bound = 1.2 * (samples * 8 + size) / 1e6
                cpu_rate = u > 0 ? sprintf("%.0f", size / 1e6 / u) : "-"
                wall_ratio = "-"; cpu_ratio = "-"
                if (label != "assimp_info") { wall_ratio = ratio("wall"); cpu_ratio = ratio("cpu") }
                printf "%-16s %7.1f  %-16s %8.3f %7.0f %7.2f %7s %8s %8s %9.1f %9.1f\n", name, size / 1e6, label, t,
                       size / 1e6 / t, u, cpu_rate, wall_ratio, cpu_ratio, rss / 1024, bound
            }' "$tmp/runs"
    done
done

# hal analyze of a corpus folder, one job: samples per CPU second
folder="$mocap/cmu-amc"
total=0
while IFS= read -r -d '' file; do
    total=$((total + $(samples_of "$file")))
done < <(find "$folder" -name '*.amc' -print0)
: > "$tmp/analyze_runs"
for round in $(seq 0 "$runs"); do  # round 0 is the warm-up
    rm -rf "$tmp/scripts"
    /usr/bin/time -f '%U %S %e %M' -o "$tmp/analyze" "$hal" analyze "$folder" -o "$tmp/scripts" --jobs 1 --quiet >/dev/null 2>&1
    if [ "$round" -gt 0 ]; then cat "$tmp/analyze" >> "$tmp/analyze_runs"; fi
done
awk -v samples="$total" -v folder="$folder" '
    function median(a, n,   i, j, t) {
        for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
        return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
    }
    { cpu[NR] = $1 + $2; wall[NR] = $3 }
    END {
        c = median(cpu, NR); w = median(wall, NR)
        printf "hal analyze %s (one job): %d samples (frames x channels); median %.3f CPU s, %.3f s wall:\n", folder, samples, c, w
        printf "  %.1f M samples per CPU second, %.1f M samples per second of wall time\n", samples / c / 1e6, samples / w / 1e6
    }' "$tmp/analyze_runs"
