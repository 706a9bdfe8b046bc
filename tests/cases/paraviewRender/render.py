"""ParaView real-client check of a fiber case (run with pvpython under xvfb-run).

    pvpython render.py <case dir> <out.png> <expected segments or -1>

Opens <case>/case.foam with ParaView's own OpenFOAM reader, reads the
lagrangian cloud 'fiberCloud' at the latest time, checks its point count,
and renders the mesh outline (black) plus the fiber segments as large points
in pure red on white. Prints 'POINTS <n>'.
"""
import sys

from paraview.simple import (OpenFOAMReader, ExtractBlock, Outline, Show,
                             GetActiveViewOrCreate, ResetCamera, SaveScreenshot,
                             MergeBlocks, UpdatePipeline)

case, png, expected = sys.argv[1], sys.argv[2], int(sys.argv[3])
open(f"{case}/case.foam", "w").close()

reader = OpenFOAMReader(FileName=f"{case}/case.foam")
reader.UpdatePipelineInformation()
if "lagrangian/fiberCloud" not in reader.MeshRegions.Available:
    print(f"NOTE: the reader lists no lagrangian/fiberCloud region: {list(reader.MeshRegions.Available)}")
reader.MeshRegions = ["internalMesh", "lagrangian/fiberCloud"]
reader.CellArrays = []
# TimestepValues is a list, a single float, or empty
try:
    times = [float(v) for v in reader.TimestepValues]
except TypeError:
    times = [float(reader.TimestepValues)]
t = times[-1] if times else 0.0
reader.UpdatePipeline(t)

# The lagrangian block alone
cloud = MergeBlocks(Input=ExtractBlock(Input=reader, Selectors=["/Root/lagrangian/fiberCloud"]))
UpdatePipeline(time=t, proxy=cloud)
n = cloud.GetDataInformation().GetNumberOfPoints()
print(f"POINTS {n}")

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [640, 360]
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0
view.ViewTime = t
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass

outline = Show(Outline(Input=reader), view)
outline.AmbientColor = outline.DiffuseColor = [0, 0, 0]
outline.ColorArrayName = [None, ""]

fibers = Show(cloud, view)
fibers.SetRepresentationType("Points")
fibers.ColorArrayName = [None, ""]
fibers.AmbientColor = fibers.DiffuseColor = [1, 0, 0]
fibers.PointSize = 12
fibers.Ambient, fibers.Diffuse = 1.0, 0.0     # flat colour: pixels are pure red

# The same camera for every case: fit the mesh, not the cloud
view.CameraPosition = [0.001, 0.0005, 0.006]
view.CameraFocalPoint = [0.001, 0.0005, 0.0005]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 0.0007
SaveScreenshot(png, view, ImageResolution=[640, 360])

if expected >= 0 and n != expected:
    print(f"FAIL: {n} points, expected {expected}")
    sys.exit(1)
