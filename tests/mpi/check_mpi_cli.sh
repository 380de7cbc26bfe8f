#!/usr/bin/env bash
# phongrast-mpi as a user runs it:
#   check_mpi_cli.sh PHONGRAST_MPI PHONGRAST SAME_PIXELS SOURCE_DIR MPIEXEC [FLAGS...]
# - its colour, depth and id files hold `phongrast render`'s pixels bit for
#   bit (PNG colour, float EXR colour, EXR depth, TIFF ids) at 2, 3 and 4
#   ranks; the PNG files are equal as bytes too (TIFF and EXR files hold the
#   time they were written, so those are compared by their pixels);
# - each rank holds only its share of a procedural scene (--stats);
# - a file missing or corrupt on one rank only (MPMD: that rank is given
#   another SCENE), ranks that load different scenes, a bad option and an
#   output that cannot be written each end every rank with the message and a
#   non-zero status, well within a timeout (a hang fails the test).
set -uo pipefail
mpi_cli="$1" cli="$2" same_pixels="$3" src="$4"
shift 4
mpiexec=("$@")
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

json="$src/tests/data/mpi_several_meshes.json"
# Same files as one process.
same_files() { # ranks scene args...
    local ranks="$1" scene="$2"
    shift 2
    local tag="np${ranks}_$(echo "$scene $*" | md5sum | cut -c1-8)"
    "$cli" render "$scene" "$@" -o "$work/one_$tag.png" --depth "$work/one_$tag.exr" --ids "$work/one_$tag.tif" \
        2>"$work/one.err" || { fail "phongrast render $scene $*: $(cat "$work/one.err")"; return; }
    timeout 120 "${mpiexec[@]}" -np "$ranks" "$mpi_cli" "$scene" "$@" -o "$work/mpi_$tag.png" \
        --depth "$work/mpi_$tag.exr" --ids "$work/mpi_$tag.tif" >/dev/null 2>"$work/mpi.err" ||
        { fail "phongrast-mpi -np $ranks $scene $*: $(cat "$work/mpi.err")"; return; }
    local before=$failures
    cmp -s "$work/one_$tag.png" "$work/mpi_$tag.png" || fail "-np $ranks $scene $*: the PNG differs as bytes"
    for ext in png exr tif; do
        "$same_pixels" "$work/one_$tag.$ext" "$work/mpi_$tag.$ext" ||
            fail "-np $ranks $scene $*: the .$ext image differs from phongrast render's"
    done
    [ "$failures" -eq "$before" ] && echo "ok   -np $ranks $scene $*: colour, depth and id images identical"
}
same_files 3 "$json" --allow-any-path --size 317x211
same_files 2 sphere:200000 --size 320x240 --shading gouraud
same_files 4 quads:16 --size 211x317 --shading flat --threads 1
# Each rank makes only its share of a procedural scene: --stats reports the
# triangles held by the busiest and the idlest rank, ceil(T/P) and floor(T/P).
held_share() { # ranks scene
    local ranks="$1" scene="$2"
    timeout 120 "${mpiexec[@]}" -np "$ranks" "$mpi_cli" "$scene" --size 64x48 --threads 1 --stats \
        -o "$work/held.png" >"$work/held.json" 2>"$work/held.err" || { fail "--stats $scene: $(cat "$work/held.err")"; return; }
    python3 - "$ranks" "$scene" "$work/held.json" <<'PY' && echo "ok   -np $ranks $scene: each rank held only its share" || fail "-np $ranks $scene: a rank held more than its share"
import json, sys
ranks, scene, path = int(sys.argv[1]), sys.argv[2], sys.argv[3]
s = json.load(open(path))
t = s["sceneTriangles"]
print(f"     {scene}: {t} triangles, held per rank {s['trianglesHeldMin']} .. {s['trianglesHeldMax']}, "
      f"vertices at most {s['verticesHeldMax']}, loaded whole: {s['loadedWhole']}")
sys.exit(0 if not s["loadedWhole"] and s["trianglesHeldMax"] == -(-t // ranks) and s["trianglesHeldMin"] == t // ranks
         else 1)
PY
}
held_share 4 sphere:200000
held_share 3 torus:30000
# Float colour (linear, unclamped) travels as 12 bytes a pixel.
"$cli" render "$json" --allow-any-path --size 160x120 -o "$work/one_float.exr" 2>/dev/null
timeout 120 "${mpiexec[@]}" -np 3 "$mpi_cli" "$json" --allow-any-path --size 160x120 -o "$work/mpi_float.exr" \
    2>/dev/null >/dev/null
"$same_pixels" "$work/one_float.exr" "$work/mpi_float.exr" && echo "ok   float colour (.exr) identical" ||
    fail "float colour .exr differs"

# An error on some ranks: non-zero, the message, no hang. $1: what it is;
# $2: a text the message must hold; the rest: the mpirun arguments.
fails_cleanly() {
    local what="$1" expect="$2"
    shift 2
    timeout 60 "${mpiexec[@]}" "$@" >"$work/out" 2>"$work/err"
    local status=$?
    if [ "$status" -eq 124 ]; then fail "$what: still running after 60 s (a hang)"; return; fi
    if [ "$status" -eq 0 ]; then fail "$what: exit status 0"; return; fi
    if ! grep -q -- "$expect" "$work/err"; then fail "$what: no '$expect' in: $(cat "$work/err")"; return; fi
    echo "ok   $what: status $status, $(grep -m1 -- "$expect" "$work/err")"
}
out=(-o "$work/never.png" --size 64x48)
fails_cleanly "a file missing on rank 2 of 3" "rank 2: .*missing.ply" \
    -np 2 "$mpi_cli" sphere:2000 "${out[@]}" : -np 1 "$mpi_cli" "$work/missing.ply" "${out[@]}"
fails_cleanly "a corrupt file on rank 1 of 4" "rank 1: .*truncated_le.ply" \
    -np 1 "$mpi_cli" "$src/tests/data/tetra_le.ply" "${out[@]}" : \
    -np 1 "$mpi_cli" "$src/tests/data/truncated_le.ply" "${out[@]}" : \
    -np 2 "$mpi_cli" "$src/tests/data/tetra_le.ply" "${out[@]}"
fails_cleanly "ranks given different scenes" "different scenes" \
    -np 1 "$mpi_cli" sphere:2000 "${out[@]}" : -np 2 "$mpi_cli" sphere:3000 "${out[@]}"
fails_cleanly "an unknown option on rank 1" "unknown option '--bogus'" \
    -np 1 "$mpi_cli" sphere:2000 "${out[@]}" : -np 1 "$mpi_cli" sphere:2000 --bogus "${out[@]}"
fails_cleanly "an output directory that does not exist" "$work/no/such/dir" \
    -np 3 "$mpi_cli" sphere:2000 --size 64x48 -o "$work/no/such/dir/x.png"
[ -e "$work/never.png" ] && fail "an image was written by a run that failed"

[ "$failures" -eq 0 ] && echo "check_mpi_cli: all passed" || echo "check_mpi_cli: $failures failed"
[ "$failures" -eq 0 ]
