#!/usr/bin/env bash
# Instructions per frame in phongrast's own code, counted by valgrind's
# callgrind: stable where timings on a shared machine are not, so that two
# builds can be compared change by change (README, Performance).
#
# For each scene and shading, `phongrast render` runs one frame and three
# under callgrind; (three - one) / 2 is one frame's count without the work
# done once (scene generation, validation, first allocations). Only
# functions in namespace phongrast count (not libc, oneTBB or the kernel's
# page clearing). With a second build directory, both builds are counted,
# their ratio printed, and their images compared byte for byte.
#
#   scripts/callgrind_counts.sh [options] BUILD_DIR [BASE_BUILD_DIR]
#     --isa ISA         scalar, sse4 or avx2 (default avx2: valgrind has no AVX-512)
#     --threads N       default 1
#     --scenes LIST     comma-separated scene arguments (default
#                       sphere:10000,quads:16 and Wuson.ply when installed)
#     --shadings LIST   default flat,gouraud,phong
#
# sphere:1000000 takes a few minutes a run under valgrind: name it in --scenes.
set -euo pipefail
shopt -s inherit_errexit # a failed run inside $(...) stops the script

isa=avx2
threads=1
wuson=/usr/share/assimp/models/PLY/Wuson.ply
scenes="sphere:10000,quads:16"
[ -f "$wuson" ] && scenes="$scenes,$wuson"
shadings="flat,gouraud,phong"
builds=()
while [ $# -gt 0 ]; do
    case "$1" in
    --isa) isa=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --scenes) scenes=$2; shift 2 ;;
    --shadings) shadings=$2; shift 2 ;;
    -h | --help) sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "callgrind_counts: unknown option $1" >&2; exit 2 ;;
    *) builds+=("$1"); shift ;;
    esac
done
if [ ${#builds[@]} -lt 1 ] || [ ${#builds[@]} -gt 2 ]; then
    echo "usage: scripts/callgrind_counts.sh [options] BUILD_DIR [BASE_BUILD_DIR] (--help)" >&2
    exit 2
fi
case "$isa" in scalar | sse4 | avx2) ;; *) echo "callgrind_counts: --isa must be scalar, sse4 or avx2 (valgrind runs no AVX-512)" >&2; exit 2 ;; esac
for tool in valgrind callgrind_annotate; do
    command -v "$tool" >/dev/null || { echo "callgrind_counts: $tool not found (Debian: apt-get install valgrind)" >&2; exit 1; }
done
for b in "${builds[@]}"; do
    [ -x "$b/phongrast" ] || { echo "callgrind_counts: no phongrast executable in $b (build it first)" >&2; exit 1; }
done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# count BUILD SCENE SHADING FRAMES TAG: phongrast's instructions in that run.
count() {
    local out="$work/$5.out"
    valgrind --tool=callgrind --callgrind-out-file="$out" "$1/phongrast" render "$2" --shading "$3" \
        --isa "$isa" --threads "$threads" --frames "$4" -o "$work/$5.png" >/dev/null 2>"$work/$5.log" || {
        echo "callgrind_counts: $1/phongrast render $2 --shading $3 failed:" >&2
        grep -v '^==[0-9]*==' "$work/$5.log" >&2 # phongrast's message, not valgrind's summary
        exit 1
    }
    callgrind_annotate --threshold=100 --show-percs=no "$out" |
        awk '/phongrast::/ { gsub(",", "", $1); if ($1 ~ /^[0-9]+$/) s += $1 } END { printf "%d\n", s }'
}

# perFrame BUILD SCENE SHADING TAG: (three frames - one frame) / 2.
perFrame() {
    local one three
    one=$(count "$1" "$2" "$3" 1 "$4.1")
    three=$(count "$1" "$2" "$3" 3 "$4.3")
    echo $(((three - one) / 2))
}

echo "instructions per frame in phongrast's functions (callgrind, $isa, $threads thread(s))"
if [ ${#builds[@]} -eq 2 ]; then
    printf '%-22s %-8s %14s %14s %8s  %s\n' scene shading "${builds[0]}" "${builds[1]}" ratio image
else
    printf '%-22s %-8s %14s\n' scene shading "${builds[0]}"
fi
IFS=, read -r -a sceneList <<<"$scenes"
IFS=, read -r -a shadingList <<<"$shadings"
for scene in "${sceneList[@]}"; do
    for shading in "${shadingList[@]}"; do
        a=$(perFrame "${builds[0]}" "$scene" "$shading" a)
        if [ ${#builds[@]} -eq 2 ]; then
            b=$(perFrame "${builds[1]}" "$scene" "$shading" b)
            same=$(cmp -s "$work/a.3.png" "$work/b.3.png" && echo "same bytes" || echo "DIFFERENT bytes")
            ratio=$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.4f", (b > 0 ? a / b : 0) }')
            printf '%-22s %-8s %14d %14d %8s  %s\n' "$(basename "$scene")" "$shading" "$a" "$b" "$ratio" "$same"
        else
            printf '%-22s %-8s %14d\n' "$(basename "$scene")" "$shading" "$a"
        fi
    done
done
