#include "cli/commands.h"

namespace phongrast::cli {

const char* const kUsage = R"(phongrast — a CPU rasterizer for per-pixel Phong lighting

Usage:
  phongrast                       render the built-in demo scene to phongrast-demo.png
  phongrast demo [options]        the same, with render options
  phongrast view SCENE [options]  a window showing SCENE: orbit, pan, zoom, switch modes, save
  phongrast render SCENE [options]
  phongrast pick SCENE --at X,Y [--at X,Y ...] [--rect X0,Y0,X1,Y1] [--size WxH] [--threads N]
                  [--max-triangles N] [--max-memory BYTES] [--allow-any-path] [camera options]

SCENE is one of
  sphere:N  torus:N  quads:K      the procedural benchmark scenes (BENCH_SCENES.md)
  FILE.json                       a scene file (docs/SCENE_FORMAT.md)
  FILE.obj FILE.ply FILE.gltf FILE.glb   a mesh, drawn with the quick-look camera and lights

Render options:
  --size WxH            image size (default 1920x1080, at most 16384 a side)
  --shading flat|gouraud|phong   override every mesh's shading
  -o, --output FILE     colour image; the extension picks the format (.png, .jpg, .tif,
                        .exr for float). Default: render.png (demo: phongrast-demo.png)
  --depth FILE          window depth in [0, 1] (float in .exr/.tif, else 16-bit)
  --ids FILE            triangle id + 1 and object id + 1 as 32-bit channels (.tif or .exr)
                        In every file name, %d is the frame number, %0Nd the same with N
                        digits (%04d: 0000, 0001, ...), %% a literal %; a single image is
                        frame 0 (-o f_%d.png writes f_0.png)
  --frames N            benchmark: render the one image N times, print median/min/max ms
  --turntable N         animation: N images of one turn of the camera about its target
                        and its up axis (the quick-look camera: about the scene's centre
                        and +Y), image k at k/N of the turn in --orbit's sense (the scene
                        seems to spin clockwise seen from above); -o needs a frame number
                        when N > 1 (-o frames/%04d.png). A progress bar on stderr if a terminal
  --stats[=text|json]   print frame counters and times on stdout (a turntable's frame by
                        frame: a JSON array); nothing else goes to stdout
  --threads N           worker threads (default: the CPUs this process may use)
  --tile WxH|auto       screen tile size, multiples of 8 (default auto: 64x64 or 128x128,
                        chosen each frame from the one before; the image is the same)
  --isa scalar|sse4|avx2|avx512|auto   cap the kernels' instruction set (default auto)
  --reference           draw with the scalar reference renderer instead
  --cull none|back|front  face culling (default none)
  --linear              screen-space (not perspective-correct) interpolation

Camera (render, demo and pick; any subset, the rest from the scene's camera, or else the
quick-look camera, which looks at the centre c of the scene's bounding sphere):
  --eye X,Y,Z --target X,Y,Z --up X,Y,Z   look-at camera; moving eye or target refits
                        the near and far not given to enclose the bounding sphere
  --fov DEG             vertical field of view, 0 < DEG < 180 (perspective cameras)
  --near D --far D      clipping distances along the view direction, 0 < near < far
  --orbit AZ,EL         the quick-look camera moved on its sphere about c, at its
                        distance, in degrees: eye = c + d (cos EL sin AZ, sin EL, cos EL cos AZ),
                        up +Y. AZ turns about +Y from +Z towards +X (counter-clockwise
                        seen from above); EL, in (-90, 90), raises the eye above the
                        horizontal plane. --orbit 0,0 is the quick-look camera. Replaces
                        the scene's camera; not with --eye, --target or --up

Loading (render and pick):
  --max-triangles N     the scene's budget of triangles, over all its meshes (default 100000000)
  --max-memory BYTES    the scene's budget of memory: 12 bytes per position, normal and triangle,
                        plus the files being read; K, M, G, T suffixes (1024-based). Default 4G
  --allow-any-path      let the scene read files outside the directory of the file naming them
                        (absolute paths, "..", symbolic links leading out)
  --strict              what a loader would ignore or repair (a texture, a zero normal, a
                        self-intersecting polygon; printed as warnings) is an error instead
  --gltf-camera N|quick-look  a glTF file's camera N (camera nodes in hierarchy order, from 0;
                        default 0, the first) or the quick-look camera; files without cameras
                        use the quick-look camera

  -h, --help            this text
  --version             the library's version

Pick options (JSON on stdout):
  --at X,Y              pick pixel (X, Y) through its centre; fractions allowed
  --rect X0,Y0,X1,Y1    every pixel of [X0,X1) x [Y0,Y1): the objects seen and their pixel counts
  --size WxH            the image the coordinates refer to (default 1920x1080)

View options (a window through SDL2; README, Viewer):
  --size WxH            the window's first size (default 1280x720); it may be resized
  --shading flat|gouraud|phong|own   --cull none|back|front   --isa ...   --threads N
  --reference           the starting switches (own: each mesh's shading; isa and threads
                        default to this machine's best and all CPUs); also the load options
  --script FILE         replay the input steps of FILE instead of waiting for a user, then
                        exit (headless: xvfb-run -a phongrast view SCENE --script FILE).
                        One step a line: orbit DX DY, pan DX DY, zoom N, key NAME,
                        key shift+NAME, resize W H, save PATH, quit; # comments
  Mouse: left drag orbits (the model turns with the pointer), right or middle drag or
  Shift + left drag pans, the wheel zooms. Keys: arrows orbit, Shift + arrows pan,
  + / - zoom, R resets the view; F G P O (or 1 2 3 0) flat, Gouraud, Phong, the scene's
  own shading; C culling none/back/front; I the next instruction set this CPU has;
  T the next thread count; X the reference renderer on/off; S saves the frame as
  phongrast-view-NNNN.png and prints the `phongrast render` command that writes the
  same image; H prints the keys; Q or Escape quits. The title shows the frame's time,
  fps, instruction set, threads and triangles.

Examples:
  phongrast render sphere:10000 --shading phong -o sphere.png
  phongrast render /usr/share/assimp/models/PLY/Wuson.ply --size 800x600 --stats
  phongrast render quads:16 --frames 20 --threads 2
  phongrast render /usr/share/assimp/models/PLY/Wuson.ply --orbit 180,20 -o wuson.png
  phongrast render torus:20000 --orbit 0,30 --turntable 36 -o frames/%04d.png
  phongrast pick sphere:10000 --at 960,540 --rect 900,500,1020,580
)";

} // namespace phongrast::cli
