#!/usr/bin/python3
"""Checks a vmsim-viewer screenshot (tests/viewer/screenshot_test.sh).

  check_screenshot.py PNG live     the machine is drawn, the first four plots have lines, status green
  check_screenshot.py PNG live --obstacle   also the red obstacle is in the 3D view
  check_screenshot.py PNG nodata   the red NO DATA banner is there, the plots are empty

Regions follow the layout of runtime/viewer/main.cpp: the 3D view is the left 58 % above the
118 px status panel, the plots the right 42 % in five equal panels.
"""
import sys

import numpy as np
from PIL import Image


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def count(region, lo, hi):
    """Pixels whose R, G, B all lie within [lo, hi]."""
    lo, hi = np.array(lo), np.array(hi)
    return int(np.all((region >= lo) & (region <= hi), axis=-1).sum())


def main():
    path, mode = sys.argv[1], sys.argv[2]
    want_obstacle = "--obstacle" in sys.argv[3:]
    img = np.asarray(Image.open(path).convert("RGB")).astype(int)
    h, w, _ = img.shape
    print(f"{path}: {w}x{h}")
    if w < 640 or h < 480:
        fail(f"image too small: {w}x{h}")
    if img.std() < 10:
        fail(f"image is (nearly) uniform: std {img.std():.1f}")
    left = int(w * 0.58)
    view = img[24:h - 120, 4:left - 4]
    status = img[h - 116:h, 0:left]
    plots_top = 24
    panel_h = (h - plots_top) // 5
    panels = [img[plots_top + k * panel_h:plots_top + (k + 1) * panel_h, left + 50:w - 10] for k in range(5)]

    orange = count(view, (170, 60, 0), (255, 160, 60))   # chassis, cab, mower head (kChassisColour lit)
    yellow = count(view, (170, 140, 0), (255, 230, 90))  # arm (kArmColour lit)
    print(f"3D view: {orange} orange (chassis) and {yellow} yellow (arm) pixels")
    # Plot lines: saturated colours (a channel far from the others) in the lower part of a panel,
    # below the legend.
    lines = []
    for p in panels:
        body = p[p.shape[0] // 2:p.shape[0] - 18]
        sat = body.max(axis=-1) - body.min(axis=-1)
        lines.append(int((sat > 90).sum()))
    print("plot line pixels per panel:", lines)
    green = count(status, (40, 200, 40), (150, 255, 150))
    # The banner sits at the top of the 3D view (main.cpp: 20 px down, twice the font size); the
    # obstacle's shaded sides have similar dark reds, so each is looked for in its own part.
    red_banner = count(view[:70], (90, 0, 0), (150, 30, 30))
    below = view[70:]
    r, g, b = below[..., 0], below[..., 1], below[..., 2]
    obstacle = int(((r >= 90) & (g <= 45) & (b <= 45) & (r >= 3 * np.maximum(g, b))).sum())  # kObstacle lit
    print(f"status: {green} green pixels; 3D view: {red_banner} dark red (NO DATA banner) pixels, "
          f"{obstacle} obstacle-red pixels below it")

    if mode == "live":
        if orange < 400:
            fail(f"the truck is not in the 3D view ({orange} orange pixels, want >= 400)")
        if yellow < 300:
            fail(f"the arm is not in the 3D view ({yellow} yellow pixels, want >= 300)")
        for k, n in enumerate(lines[:4]):
            if n < 150:
                fail(f"plot panel {k} has no lines ({n} coloured pixels, want >= 150)")
        if green < 30:
            fail("the status does not say RECEIVING (no green text)")
        if red_banner > 500:
            fail(f"the NO DATA banner is shown ({red_banner} pixels)")
        if want_obstacle and obstacle < 150:
            fail(f"the obstacle is not in the 3D view ({obstacle} red pixels, want >= 150)")
    elif mode == "nodata":
        if red_banner < 2000:
            fail(f"no NO DATA banner ({red_banner} dark red pixels, want >= 2000)")
        if max(lines) > 50:
            fail(f"plots have lines without data: {lines}")
    else:
        fail("mode must be live or nodata")
    print("OK")


if __name__ == "__main__":
    main()
