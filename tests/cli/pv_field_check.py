"""ParaView's own client puts a `sedisph-post field` grid on the run's time axis.

Usage: pvpython pv_field_check.py PARAVIEW_SITE_PACKAGES FIELD.vti TIME
(the .vti's TimeValue field data is what ParaView reads as its time step)."""
import sys

sys.path.insert(0, sys.argv[1])
from paraview.simple import XMLImageDataReader  # noqa: E402

reader = XMLImageDataReader(FileName=[sys.argv[2]])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues) if reader.TimestepValues else []
want = float(sys.argv[3])
assert len(times) == 1 and abs(times[0] - want) < 1e-9, f"time steps {times}, expected [{want}]"
names = sorted(a.Name for a in reader.PointData)
for a in ["velocity", "pressure", "fluid_fraction"]:
    assert a in names, f"array {a} missing: {names}"
print(f"pvpython: field at t = {times[0]} with arrays {names}")
