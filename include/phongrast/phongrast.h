// phongrast — a CPU rasterizer that makes per-pixel Phong lighting fast.
// The one header an embedding program includes.
//
//   phongrast::PreparedScene scene(phongrast::loadScene("sphere:10000", 1920, 1080));
//   phongrast::Renderer renderer({.width = 1920, .height = 1080});
//   std::vector<std::uint32_t> pixels(1920 * 1080);
//   renderer.render(scene, phongrast::colorTarget(pixels.data(), 1920, 1080)); // RGBA8
//
// Libraries: phongrast::phongrast (everything here but the two below),
// phongrast::io (image_io.h: image files, OpenImageIO) and phongrast::pick
// (pick.h: picking, Embree). C programs include phongrast/phongrast_c.h.
#pragma once

#include "phongrast/camera_fit.h"
#include "phongrast/demo_scene.h"
#include "phongrast/error.h"
#include "phongrast/image_io.h"
#include "phongrast/load_scene.h"
#include "phongrast/pick.h"
#include "phongrast/prepared_scene.h"
#include "phongrast/procedural.h"
#include "phongrast/render.h"
#include "phongrast/renderer.h"
#include "phongrast/scene.h"
#include "phongrast/target.h"
#include "phongrast/version.h"
#include "phongrast/vertex_normals.h"
#include "phongrast/view.h"
