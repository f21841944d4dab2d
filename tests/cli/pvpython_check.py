"""ParaView's own client opens a SediSPH run: the time series and the point arrays.

Usage: pvpython pvpython_check.py PARAVIEW_SITE_PACKAGES RUN_DIR
(the site path goes first on sys.path: Debian's python3-vtk9 modules must not shadow
ParaView's own vtkmodules)."""
import sys

sys.path.insert(0, sys.argv[1])
from paraview.simple import PVDReader  # noqa: E402

run = sys.argv[2]
reader = PVDReader(FileName=run + "/run.pvd")
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
assert len(times) == 4, f"expected 4 time steps, got {len(times)}"
assert abs(times[-1] - 0.03) < 1e-9, times
reader.UpdatePipeline(times[-1])
names = sorted(a.Name for a in reader.PointData)
for want in ["density", "id", "kind", "mass", "phase", "pressure", "velocity"]:
    assert want in names, f"array {want} missing: {names}"
vel = reader.PointData["velocity"]
assert vel.GetNumberOfComponents() == 3
info = reader.GetDataInformation()
assert info.GetNumberOfPoints() > 1000, info.GetNumberOfPoints()
print(f"pvpython: {len(times)} time steps, arrays {names}, {info.GetNumberOfPoints()} points")
