# The ParaView state of cases/porousChannel (porousChannel.py) on a porous run: it loads the flow
# and the grains, renders the two views to a PNG, and the PNG has the size asked for and shows the
# flow (many colours of its colour map, little background) with the grains in front.
# usage: xvfb-run -a pvpython tests/paraview/checkPorousView.py ROOT CASE OUT.png
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

root, case, png = sys.argv[1], sys.argv[2], sys.argv[3]
sys.path.insert(0, os.path.join(root, "cases", "porousChannel"))
import porousChannel  # noqa: E402  (the state under test)

width, height = 1200, 800
porousChannel.show(case, png, width, height)
reader = vtkPNGReader()
reader.SetFileName(png)
reader.Update()
image = reader.GetOutput()
w, h, _ = image.GetDimensions()
pixels = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3]
colours = np.unique(pixels, axis=0)
background = np.all(pixels == 255, axis=1).mean()
# the grains' sand colour, shaded: red over green over blue, warm and bright (the colour map's
# viridis and the white background are neither)
r, g, b = (pixels[:, k].astype(int) for k in range(3))
sand = ((r > g) & (g > b) & (r - b > 40) & (r > 120) & (r < 250)).mean()
print("checkPorousView: %s %dx%d, %d colours, %.0f %% background, %.1f %% sand-coloured"
      % (png, w, h, len(colours), 100 * background, 100 * sand))
failures = []
if (w, h) != (width, height):
    failures.append("the image is %dx%d, asked %dx%d" % (w, h, width, height))
if len(colours) < 50:
    failures.append("%d colours: the flow's colour map is not drawn" % len(colours))
if background > 0.5:
    failures.append("%.0f %% background: the channel does not fill the views" % (100 * background))
if sand < 0.01:
    failures.append("no grains drawn in front of the flow")
if failures:
    print("checkPorousView: FAIL: " + "; ".join(failures))
    sys.exit(1)
print("checkPorousView: PASS")
