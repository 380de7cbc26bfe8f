// The kernels of raster/kernel_table.h, written once over the width W and
// compiled once per instruction set: each kernels.<isa>.cpp includes its ISA
// header (which opens namespace phongrast::<isa>) and then this file, which
// gathers the stages' SIMD forms, each beside its scalar definition:
//   geometry/vertex_stage_simd.h      vertex stage (geometry/vertex_stage.h)
//   geometry/triangle_setup_simd.h    triangle set-up (geometry/triangle_setup.h)
//   raster/coverage_simd.h            coverage (edgeAt)
//   raster/depth_simd.h               depth and the tile's depth bound (depthAt)
//   raster/draw_bin_simd.h            a tile's bin, in its visit order
//   raster/visibility_simd.h          the visibility pass
//   raster/forward_shading_simd.h     coverage, depth and lighting in one pass
//   shade/shade_inputs_simd.h         a pixel's colour from its triangle (reference_renderer.cpp)
//   shade/deferred_shading_simd.h     deferred lighting of a tile
//   frame/tile_writeout_simd.h        the write-out into render targets (render_target.cpp)
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before raster/kernels_impl.h"
#endif

#include "frame/tile_writeout_simd.h"
#include "geometry/triangle_setup_simd.h"
#include "geometry/vertex_stage_simd.h"
#include "raster/forward_shading_simd.h"
#include "raster/kernel_table.h"
#include "raster/visibility_simd.h"
#include "shade/deferred_shading_simd.h"

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

template<int W> constexpr KernelTable makeKernelTable(Isa isa, const char* name)
{
    return {isa, name, W, &rasterizeVisibility<W>, &shadeTile<W>, &rasterizeAndShade<W>, &packColorFloat<W>,
            &packColor8<W>, &packIds<W>, &setupTriangles<W>, &transformVertices<W>};
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE
