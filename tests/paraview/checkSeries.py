# Opens an entrainFoam run's VTK/particles.pvd and VTK/bonds.pvd with ParaView's own readers and
# checks them against the run's JSON summaries, then renders the bed (renderBed.py) and checks the
# picture. Prints every failed check and exits 1 if there is one.
#
# usage: xvfb-run -a pvpython tests/paraview/checkSeries.py CASE OUT.png [WIDTHxHEIGHT]
import json
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

import numpy as np
from paraview import servermanager as sm
from paraview import simple as pv
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import renderBed  # noqa: E402

failures = []


def check(ok, message):
    if not ok:
        failures.append(message)
        print("checkSeries: FAIL " + message, flush=True)
    return ok


def pvdTimes(path):
    try:
        sets = ET.parse(path).getroot().findall("Collection/DataSet")
        return [float(d.get("timestep")) for d in sets]
    except (OSError, ET.ParseError, TypeError, ValueError) as e:
        sys.exit("checkSeries: FAIL cannot read the times of %s: %s" % (path, e))


def sameTimes(a, b):
    close = (math.isclose(x, y, rel_tol=1e-9, abs_tol=1e-15) for x, y in zip(a, b))
    return len(a) == len(b) and all(close)


def arrays(fields, expected, where):
    """fields: vtkFieldData; expected: {name: components}. Returns {name: numpy array}."""
    out = {}
    for name, components in expected.items():
        a = fields.GetArray(name)
        if not check(a is not None, "%s: no array '%s'" % (where, name)):
            continue
        check(a.GetNumberOfComponents() == components,
              "%s: '%s' has %d components, not %d"
              % (where, name, a.GetNumberOfComponents(), components))
        values = vtk_to_numpy(a)
        check(np.all(np.isfinite(values)), "%s: '%s' has non-finite values" % (where, name))
        out[name] = values
    return out


case, png = sys.argv[1], sys.argv[2]
width, height = (int(v) for v in (sys.argv[3] if len(sys.argv) > 3 else "1200x480").split("x"))
bed = json.load(open(os.path.join(case, "constant", "bedSummary.json")))
run = json.load(open(os.path.join(case, "postProcessing", "entrainment", "summary.json")))
text = open(os.path.join(case, "constant", "demProperties")).read()
spread = float(re.search(r"diameterSpread\s+([0-9.eE+-]+)", text).group(1))
check(bed["grains"] == run["grains"] and bed["bonds"] == run["bonds"],
      "bedSummary.json (%d grains, %d bonds) and summary.json (%d, %d) disagree"
      % (bed["grains"], bed["bonds"], run["grains"], run["bonds"]))
check(bed["bonds"] > 0, "the case has no bonds: the bond checks would prove nothing")

grains = pv.PVDReader(FileName=os.path.join(case, "VTK", "particles.pvd"))
bonds = pv.PVDReader(FileName=os.path.join(case, "VTK", "bonds.pvd"))
times = pvdTimes(os.path.join(case, "VTK", "particles.pvd"))
check(len(times) >= 2,
      "particles.pvd lists %d data sets, expected the start and later writes" % len(times))
check(sameTimes(list(grains.TimestepValues), times),
      "ParaView sees the times %s in particles.pvd, the file lists %s"
      % (list(grains.TimestepValues), times))
check(sameTimes(list(bonds.TimestepValues), pvdTimes(os.path.join(case, "VTK", "bonds.pvd"))),
      "ParaView's times of bonds.pvd differ from the file's")
check(sameTimes(list(bonds.TimestepValues), times),
      "bonds.pvd and particles.pvd list different times")

grainArrays = {"radius": 1, "velocity": 3, "angularVelocity": 3, "group": 1, "exposed": 1,
               "entrained": 1, "id": 1, "rank": 1}
bondArrays = {"force": 3, "sigmaRatio": 1, "tauRatio": 1}
firstIds = None
lineCounts = []
for t in times:
    grains.UpdatePipeline(t)
    bonds.UpdatePipeline(t)
    g = sm.Fetch(grains)
    b = sm.Fetch(bonds)
    where = "particles at t = %g" % t
    check(g.GetNumberOfPoints() == bed["grains"],
          "%s: %d points, bedSummary.json has %d grains"
          % (where, g.GetNumberOfPoints(), bed["grains"]))
    check(g.GetNumberOfVerts() == g.GetNumberOfPoints(),
          "%s: %d vertices for %d points" % (where, g.GetNumberOfVerts(), g.GetNumberOfPoints()))
    a = arrays(g.GetPointData(), grainArrays, where)
    positions = vtk_to_numpy(g.GetPoints().GetData())
    check(np.all(np.isfinite(positions)), "%s: non-finite positions" % where)
    if "radius" in a:
        r = a["radius"]
        lo, hi = 0.5 * bed["diameter"] * (1 - spread / 2), 0.5 * bed["diameter"] * (1 + spread / 2)
        check(np.all((r >= lo * (1 - 1e-9)) & (r <= hi * (1 + 1e-9))),
              "%s: radii in [%g, %g], outside d(1 +- spread/2)/2 = [%g, %g]"
              % (where, r.min(), r.max(), lo, hi))
    if "group" in a:
        check(set(np.unique(a["group"])) <= {0, 1}, "%s: groups other than 0, 1" % where)
        check(int(np.sum(a["group"] == 1)) == bed["crustGrains"],
              "%s: %d grains of group 1, bedSummary.json has %d crust grains"
              % (where, int(np.sum(a["group"] == 1)), bed["crustGrains"]))
    if "exposed" in a:
        check(np.all((a["exposed"] >= 0) & (a["exposed"] <= 1)),
              "%s: exposed outside [0, 1]" % where)
    if "entrained" in a:
        check(set(np.unique(a["entrained"])) <= {0, 1}, "%s: entrained not 0/1" % where)
    if "id" in a:
        ids = np.sort(a["id"])
        check(len(np.unique(ids)) == len(ids), "%s: repeated ids" % where)
        if firstIds is None:
            firstIds = ids
        check(np.array_equal(ids, firstIds),
              "%s: the grain ids differ from the first time's" % where)

    where = "bonds at t = %g" % t
    lines = b.GetNumberOfLines()
    lineCounts.append(lines)
    check(b.GetNumberOfCells() == lines,
          "%s: %d cells, %d of them lines" % (where, b.GetNumberOfCells(), lines))
    check(b.GetNumberOfPoints() == 2 * lines,
          "%s: %d points for %d lines" % (where, b.GetNumberOfPoints(), lines))
    c = arrays(b.GetCellData(), bondArrays, where)
    # A bond breaks when sigma > sigma_c or tau > tau_c, so the intact ones written are at most 1;
    # sigma (the largest tensile stress) is negative in a bond under compression, tau >= 0.
    for name, low in (("sigmaRatio", -math.inf), ("tauRatio", 0.0)):
        if name in c:
            check(np.all((c[name] >= low) & (c[name] <= 1 + 1e-9)),
                  "%s: %s in [%g, %g], not in [%g, 1]"
                  % (where, name, c[name].min(), c[name].max(), low))
    # The first end of each line is the first grain's centre, as in the particles of that time.
    ends = vtk_to_numpy(b.GetPoints().GetData())[0::2]
    if lines and len(positions):
        gap = np.min(np.linalg.norm(ends[:, None, :] - positions[None, :, :], axis=2), axis=1)
        check(np.all(gap <= 1e-9 * bed["diameter"]),
              "%s: a bond starts %g m from the nearest grain centre" % (where, gap.max()))

check(lineCounts[0] == bed["bonds"],
      "bonds at the wind's start: %d lines, bedSummary.json has %d bonds"
      % (lineCounts[0], bed["bonds"]))
check(all(x >= y for x, y in zip(lineCounts, lineCounts[1:])),
      "the number of intact bonds grows: %s" % lineCounts)
check(lineCounts[-1] == run["bonds"] - run["bondsBroken"],
      "bonds at the end: %d lines, summary.json has %d bonds of which %d broken"
      % (lineCounts[-1], run["bonds"], run["bondsBroken"]))

# The picture: the requested size, and a bed (not one colour, not mostly background).
if os.path.exists(png):
    os.remove(png)
renderBed.render(case, png, width, height)
if check(os.path.isfile(png), "renderBed wrote no %s" % png):
    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    check((w, h) == (width, height), "%s is %dx%d, requested %dx%d" % (png, w, h, width, height))
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3]
    colours, counts = np.unique(pixels, axis=0, return_counts=True)
    check(len(colours) >= 3, "%s has %d distinct colours: no grains drawn" % (png, len(colours)))
    background = counts[np.all(colours == 255, axis=1)].sum() / len(pixels)
    check(background < 0.5,
          "%s is %.0f %% background: the bed does not fill the view" % (png, 100 * background))
    print("checkSeries: %s %dx%d, %d colours, %.0f %% background"
          % (png, w, h, len(colours), 100 * background))

if failures:
    print("checkSeries: %d failed checks" % len(failures))
    sys.exit(1)
print("checkSeries: %d times; %d grains (%d crust), %d -> %d bonds; arrays %s | %s" % (
    len(times), bed["grains"], bed["crustGrains"], lineCounts[0], lineCounts[-1],
    " ".join(grainArrays), " ".join(bondArrays)))
