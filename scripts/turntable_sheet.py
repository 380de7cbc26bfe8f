#!/usr/bin/python3
"""A contact sheet of turntables: one row per shading, one column per frame.

    scripts/turntable_sheet.py [--phongrast build/phongrast] [--scene SCENE] [--frames N]
                               [--size WxH] [--orbit AZ,EL] [--out FILE.png]

Renders `phongrast render SCENE --shading S --orbit AZ,EL --turntable N` for flat, Gouraud
and Phong into a temporary directory and lays the frames out in a grid (rows top to
bottom: flat, Gouraud, Phong), so that the shadings are seen side by side, turning. The README's turntable
image is made by it (defaults). Uses Debian's python3-matplotlib for reading and writing
the PNGs; the pixels are phongrast's, unscaled.
"""

import argparse
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import numpy as np  # noqa: E402

SHADINGS = ["flat", "gouraud", "phong"]


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--phongrast", default=os.path.join(root, "build", "phongrast"))
    p.add_argument("--scene", default="torus:1200")
    p.add_argument("--frames", type=int, default=6)
    p.add_argument("--size", default="200x150")
    p.add_argument("--orbit", default="0,35", help="the first frame's camera (phongrast's --orbit)")
    p.add_argument("--out", default=os.path.join(root, "docs", "images", "turntable.png"))
    a = p.parse_args()
    if a.frames < 1 or a.frames > 64:
        raise SystemExit("turntable_sheet.py: --frames must be 1 to 64")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for shading in SHADINGS:
            pattern = os.path.join(tmp, f"{shading}_%02d.png")
            cmd = [a.phongrast, "render", a.scene, "--shading", shading, "--size", a.size, "--orbit", a.orbit,
                   "--turntable", str(a.frames), "-o", pattern]
            done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            if done.returncode != 0:
                raise SystemExit(f"turntable_sheet.py: {' '.join(cmd)} failed:\n{done.stderr}")
            frames = [mpimg.imread(pattern % k) for k in range(a.frames)]
            rows.append(np.concatenate([f[..., :3] for f in frames], axis=1))
    gap = np.ones((4, rows[0].shape[1], 3), dtype=rows[0].dtype)
    sheet = np.concatenate([x for r in rows for x in (r, gap)][:-1], axis=0)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    mpimg.imsave(a.out, sheet)
    print(f"wrote {a.out}: rows {', '.join(SHADINGS)}; {a.frames} frames of {a.scene} at {a.size}", file=sys.stderr)


if __name__ == "__main__":
    main()
