// phongrast — a CPU rasterizer that makes per-pixel Phong lighting fast.
// The one header an embedding program includes.
//
//   phongrast::Scene scene = phongrast::loadScene("sphere:10000", 1920, 1080);
//   phongrast::Renderer renderer({.width = 1920, .height = 1080});
//   phongrast::Framebuffer fb;
//   renderer.render(scene, fb);
//   phongrast::writeColorImage(fb, "out.png");
#pragma once

#include "phongrast/error.h"
#include "phongrast/pick.h"
#include "phongrast/render.h"
#include "phongrast/renderer.h"
#include "phongrast/scene.h"
#include "io/image_io.h"
#include "scene/load_scene.h"
#include "scene/procedural.h"
#include "scene/vertex_normals.h"
