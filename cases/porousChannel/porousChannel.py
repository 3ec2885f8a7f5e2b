# ParaView state of the porous channel (cases/porousChannel, docs/coupling.md "The porous bed"):
# the wind's streamwise velocity in and above the bed, the bed's surface as the fluid fraction's
# contour, the eddy viscosity, and the grains as spheres of their own radius. Load it in ParaView
# (File > Load State..., a Python state) from this folder after ./Allrun, or render it headless:
#     xvfb-run -a pvpython porousChannel.py CASE OUT.png [WIDTHxHEIGHT]     (1600x900 by default)
# Both show the last time written.
import glob
import os
import sys

from paraview import simple as pv


def show(case, png=None, width=1600, height=900):
    """Builds the views of the case's last time; writes png when given. Returns the layout's
    two views (the flow and the eddy viscosity)."""
    foam = glob.glob(os.path.join(case, "*.foam"))
    if not foam:
        raise SystemExit("porousChannel.py: no .foam file in %s (run ./Allrun first)" % case)
    flow = pv.OpenFOAMReader(FileName=foam[0])
    flow.MeshRegions = ["internalMesh"]
    flow.CellArrays = ["U", "alpha", "nut", "k"]
    times = list(flow.TimestepValues) or [0.0]
    t = times[-1]
    grains = pv.PVDReader(FileName=os.path.join(case, "VTK", "particles.pvd"))
    # The grains and the surface's contour lie inside the flow's slab: drawn in front of it.
    flow.UpdatePipeline(t)
    x0, x1, y0, _, _, z1 = flow.GetDataInformation().GetBounds()
    grains.UpdatePipeline(t)
    d = 2.0 * grains.PointData["radius"].GetRange()[1]

    def inFront(source):
        moved = pv.Transform(Input=source)
        moved.Transform = "Transform"
        moved.Transform.Translate = [0.0, 0.0, z1 + 2 * d]
        return moved

    views = []
    for field, title in (("U", "streamwise velocity [m/s]"), ("nut", "eddy viscosity [m^2/s]")):
        view = pv.CreateRenderView()
        view.ViewSize = [width, height // 2]
        view.ViewTime = t
        view.OrientationAxesVisibility = 0
        view.UseColorPaletteForBackground = 0
        view.Background = [1.0, 1.0, 1.0]
        view.CameraParallelProjection = 1
        display = pv.Show(flow, view)
        if field == "U":
            pv.ColorBy(display, ("CELLS", "U", "X"))
        else:
            pv.ColorBy(display, ("CELLS", "nut"))
        lut = pv.GetColorTransferFunction(field)
        lut.ApplyPreset("Viridis (matplotlib)", True)
        display.RescaleTransferFunctionToDataRange(False, True)
        display.SetScalarBarVisibility(view, True)
        bar = pv.GetScalarBar(lut, view)
        bar.Title = title
        bar.ComponentTitle = ""
        bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
        # the bed's surface: fluid fraction 0.7 (half way from the bed's 0.4 to the air's 1)
        surface = inFront(pv.Contour(Input=pv.CellDatatoPointData(Input=flow),
                                     ContourBy=["POINTS", "alpha"], Isosurfaces=[0.7]))
        surfaceDisplay = pv.Show(surface, view)
        surfaceDisplay.DiffuseColor = surfaceDisplay.AmbientColor = [1.0, 1.0, 1.0]
        surfaceDisplay.LineWidth = 2.0
        pv.ColorBy(surfaceDisplay, None)
        spheres = inFront(pv.Glyph(Input=grains, GlyphType="Sphere"))
        glyphs = spheres.Input
        glyphs.ScaleArray = ["POINTS", "radius"]
        glyphs.ScaleFactor = 2.0
        glyphs.GlyphMode = "All Points"
        glyphs.GlyphType.Radius = 0.5
        grainDisplay = pv.Show(spheres, view)
        pv.ColorBy(grainDisplay, None)
        grainDisplay.DiffuseColor = grainDisplay.AmbientColor = [0.87, 0.74, 0.50]
        grainDisplay.Opacity = 0.85
        views.append(view)

    # Both views show the whole length of the bed (85 % of the width, the colour bar beside it),
    # from the mesh's bottom up as far as that width allows.
    scale = 0.5 * (x1 - x0) / 0.85 * (height / 2) / width  # half the visible height
    for view in views:
        cx, cy = 0.5 * (x0 + x1) + 0.06 * (x1 - x0), y0 + 0.98 * scale
        view.CameraPosition = [cx, cy, z1 + 10 * (x1 - x0)]
        view.CameraFocalPoint = [cx, cy, z1]
        view.CameraViewUp = [0.0, 1.0, 0.0]
        view.CameraParallelScale = scale
    layout = pv.CreateLayout("porousChannel")
    layout.SplitVertical(0, 0.5)
    layout.AssignView(1, views[0])
    layout.AssignView(2, views[1])
    if png:
        pv.SaveScreenshot(png, layout, ImageResolution=[width, height], TransparentBackground=0)
    return views


if __name__ == "__main__":
    if len(sys.argv) > 2:  # pvpython porousChannel.py CASE OUT.png [WIDTHxHEIGHT]
        w, h = (int(v) for v in (sys.argv[3] if len(sys.argv) > 3 else "1600x900").split("x"))
        show(sys.argv[1], sys.argv[2], w, h)
        print("porousChannel.py: wrote %s (%dx%d)" % (sys.argv[2], w, h))
    else:  # loaded as a state in ParaView's GUI, or pvpython porousChannel.py [CASE]
        here = os.path.dirname(os.path.abspath(__file__)) if "__file__" in globals() else os.getcwd()
        show(sys.argv[1] if len(sys.argv) > 1 and sys.argv[1] else here)
