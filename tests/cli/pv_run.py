"""Run a ParaView script with ParaView's own modules first on sys.path.

Usage: pvpython pv_run.py PARAVIEW_SITE_PACKAGES SCRIPT [ARGS...]
Debian's python3-vtk9 (needed by libvtk9-dev) would otherwise shadow ParaView's vtkmodules
(README: the python3-paraview packaging conflict)."""
import runpy
import sys

sys.path.insert(0, sys.argv[1])
script = sys.argv[2]
sys.argv = [script] + sys.argv[3:]
runpy.run_path(script, run_name="__main__")
