"""The fibers in the gate, rendered with ParaView (run with pvpython under
xvfb-run, by Allrun):

    pvpython renderGate.py <fiber case> <flow case> <out.png>

Reads the fiber case's polylines (VTK/fibers/fiberCloud_<step>.vtp, written
by fiberPostProcess) and picks the write with the most hinges in the gate
and just past it (0 < x < 2 mm); draws them in black over the flow's
velocity magnitude (the flow case's latest time, ParaView's own OpenFOAM
reader), zoomed on the gate (x from -1.5 to 3.5 mm). Prints the file and
the time it rendered.
"""
import glob
import json
import os
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction,
                             GetScalarBar, OpenFOAMReader, SaveScreenshot, Show, Text,
                             Transform, XMLPolyDataReader)
from vtk.numpy_interface import dataset_adapter as dsa

fiberCase, flowCase, png = sys.argv[1:4]

# The write with the most hinges in 0 < x < 2 mm
series = json.load(open(f"{fiberCase}/VTK/fibers/fiberCloud.vtp.series"))
best, bestCount, bestTime = None, -1, 0.0
for entry in series["files"]:
    path = f"{fiberCase}/VTK/fibers/{entry['name']}"
    reader = XMLPolyDataReader(FileName=[path])
    pts = dsa.WrapDataObject(servermanager.Fetch(reader)).Points
    if pts is None or len(pts) == 0:
        continue
    n = int(((pts[:, 0] > 0) & (pts[:, 0] < 2e-3)).sum())
    if n > bestCount:
        best, bestCount, bestTime = path, n, float(entry["time"])
if best is None:
    sys.exit("renderGate: no polylines in " + fiberCase)

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1200, 600]
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.OrientationAxesVisibility = 0

open(f"{flowCase}/flow.foam", "w").close()
flow = OpenFOAMReader(FileName=f"{flowCase}/flow.foam")
flow.MeshRegions = ["internalMesh"]
flow.CellArrays = ["U"]
flow.UpdatePipelineInformation()
times = list(flow.TimestepValues) if hasattr(flow.TimestepValues, "__len__") \
    else [flow.TimestepValues]
view.ViewTime = float(times[-1]) if times else 0.0
shown = Show(flow, view)
ColorBy(shown, ("CELLS", "U", "Magnitude"))
lut = GetColorTransferFunction("U")
lut.ApplyPreset("Cool to Warm", True)
shown.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.Title = "velocity magnitude [m/s]"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0, 0, 0]

# The fibers lie in the slab's mid-plane: drawn in front of its face
# (moved by two slab thicknesses towards the camera)
moved = Transform(Input=XMLPolyDataReader(FileName=[best]))
moved.Transform.Translate = [0, 0, 2e-4]
fibers = Show(moved, view)
fibers.ColorArrayName = [None, ""]
fibers.AmbientColor = fibers.DiffuseColor = [0, 0, 0]
fibers.LineWidth = 3.0
fibers.Ambient, fibers.Diffuse = 1.0, 0.0

label = Show(Text(Text=f"{os.path.basename(os.path.abspath(fiberCase))}, "
                  f"t = {bestTime:.4g} s: the fibers (black) over the velocity magnitude"), view)
label.Color = [0, 0, 0]
label.FontSize = 14
label.WindowLocation = "Upper Center"

# The gate region, seen along -z
view.CameraPosition = [1e-3, 0, 0.05]   # (the slab is z in [0, 1e-4])
view.CameraFocalPoint = [1e-3, 0, 5e-5]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 1.6e-3
SaveScreenshot(png, view, ImageResolution=[1200, 600])
print(f"renderGate: {png}: {os.path.basename(best)} (t = {bestTime:.4g} s, "
      f"{bestCount} hinges in 0 < x < 2 mm)")
