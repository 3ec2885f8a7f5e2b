# Renders a bed written by entrainFoam (VTK/particles.pvd, VTK/bonds.pvd) with ParaView: grains as
# spheres of their own radius coloured by group (sand, crust), intact bonds as white lines drawn in
# front of the grains. Used by the ParaView test (checkSeries.py) and for docs/paraview-bed.png.
#
# usage: xvfb-run -a pvpython tests/paraview/renderBed.py CASE OUT.png [WIDTHxHEIGHT] [TIME]
#   (defaults: 1600x640, the first time of the series)
import os
import sys

from paraview import simple as pv

SAND = [0.87, 0.74, 0.50]  # RGB of group 0
CRUST = [0.55, 0.27, 0.10]  # RGB of group 1
BOND = [1.0, 1.0, 1.0]


def render(case, png, width=1600, height=640, time=None):
    """Writes png (width x height pixels) of the case's bed at time (None: the series' first)."""
    grains = pv.PVDReader(FileName=os.path.join(case, "VTK", "particles.pvd"))
    bonds = pv.PVDReader(FileName=os.path.join(case, "VTK", "bonds.pvd"))
    times = list(grains.TimestepValues) or [0.0]
    t = times[0] if time is None else time

    view = pv.CreateRenderView()
    view.ViewSize = [width, height]
    view.ViewTime = t
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.CameraParallelProjection = 1

    # Sphere glyphs of diameter 1 scaled by 2 x radius: each grain at its own size.
    spheres = pv.Glyph(Input=grains, GlyphType="Sphere")
    spheres.ScaleArray = ["POINTS", "radius"]
    spheres.ScaleFactor = 2.0
    spheres.GlyphMode = "All Points"
    spheres.GlyphType.Radius = 0.5
    spheres.GlyphType.ThetaResolution = 24
    spheres.GlyphType.PhiResolution = 16
    grainDisplay = pv.Show(spheres, view)
    pv.ColorBy(grainDisplay, ("POINTS", "group"))
    lut = pv.GetColorTransferFunction("group")
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = ["0", "sand", "1", "crust"]
    lut.IndexedColors = SAND + CRUST
    grainDisplay.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = ""
    bar.LabelColor = [0.1, 0.1, 0.1]
    bar.WindowLocation = "Any Location"
    bar.Position = [0.905, 0.25]
    bar.TextPosition = "Ticks left/bottom, annotations right/top"
    bar.ScalarBarLength = 0.5

    # The bonds join grain centres, inside the spheres: moved towards the camera (+z) by more than
    # the largest radius so that they are drawn over the grains.
    data = grains.GetDataInformation()
    zmax = data.GetBounds()[5]
    rmax = grains.PointData["radius"].GetRange()[1]
    lifted = pv.Transform(Input=bonds)
    lifted.Transform = "Transform"
    lifted.Transform.Translate = [0.0, 0.0, zmax + 2.0 * rmax]
    bondDisplay = pv.Show(lifted, view)
    bondDisplay.ColorArrayName = ["CELLS", ""]
    bondDisplay.AmbientColor = BOND
    bondDisplay.DiffuseColor = BOND
    bondDisplay.LineWidth = 2.5
    bondDisplay.RenderLinesAsTubes = 1

    # Looking down -z at the whole bed: the bed fills the left 88 % of the width (the legend is on
    # the right) or the height, whichever is tighter.
    spheres.UpdatePipeline(t)
    x0, x1, y0, y1, _, _ = spheres.GetDataInformation().GetBounds()
    scale = max(0.52 * (y1 - y0), 0.5 * (x1 - x0) / 0.88 * height / width)
    seen = 2.0 * scale * width / height  # [m] visible width
    cx, cy = x0 - 0.015 * seen + 0.5 * seen, 0.5 * (y0 + y1)
    view.CameraFocalPoint = [cx, cy, 0.0]
    view.CameraPosition = [cx, cy, 10.0 * max(x1 - x0, y1 - y0)]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelScale = scale
    pv.SaveScreenshot(png, view, ImageResolution=[width, height], TransparentBackground=0,
                      CompressionLevel="9")
    for proxy in (lifted, spheres, bonds, grains):
        pv.Delete(proxy)
    pv.Delete(view)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit("usage: renderBed.py CASE OUT.png [WIDTHxHEIGHT] [TIME]")
    w, h = (int(v) for v in (sys.argv[3] if len(sys.argv) > 3 else "1600x640").split("x"))
    render(sys.argv[1], sys.argv[2], w, h, float(sys.argv[4]) if len(sys.argv) > 4 else None)
    print("renderBed: wrote %s (%dx%d)" % (sys.argv[2], w, h))
