"""pytest set-up of the unit tests of utilities/entrain: the package on sys.path, and OpenFOAM's
run-time environment for foamDictionary."""
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "utilities"))
os.environ.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
