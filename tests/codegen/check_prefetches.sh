#!/bin/bash
# The SIMD tile kernels keep their software prefetches (raster/draw_bin_simd.h):
# GCC deletes a __builtin_prefetch whose helper it outlines and then judges
# const, which no image or timing test shows. Each kernels.<isa>.cpp object
# must hold prefetch instructions. Arguments: the object files of the core
# library, or one ;-separated list of them (CMake's $<TARGET_OBJECTS>); the
# kernels are picked out of them. Skipped (77) without objdump.
set -euo pipefail
command -v objdump > /dev/null || { echo "objdump not found: skipped"; exit 77; }
objects=()
for arg in "$@"; do
    IFS=';' read -ra parts <<< "$arg"
    objects+=("${parts[@]}")
done
checked=0
for object in "${objects[@]}"; do
    case "$object" in
    *kernels.sse4.cpp.o | *kernels.avx2.cpp.o | *kernels.avx512.cpp.o | *kernels_scalar.cpp.o) ;;
    *) continue ;;
    esac
    # Prefetches in the functions of each pass (their names, demangled).
    read -r visibility forward < <(objdump -d -C --no-show-raw-insn "$object" | awk '
        /^[0-9a-f]+ </ { v = index($0, "rasterizeVisibility") > 0; f = index($0, "rasterizeAndShade") > 0 }
        /\tprefetch/ { if (v) nv++; if (f) nf++ }
        END { print nv + 0, nf + 0 }')
    echo "$(basename "$object"): $visibility prefetches in the visibility pass, $forward in the forward pass"
    if [ "$visibility" -eq 0 ] || [ "$forward" -eq 0 ]; then
        echo "error: $(basename "$object") lost a pass's prefetches (an outlined helper deleted by the compiler?)" >&2
        exit 1
    fi
    checked=$((checked + 1))
done
[ "$checked" -eq 4 ] || { echo "error: found $checked of the 4 kernel objects" >&2; exit 1; }
