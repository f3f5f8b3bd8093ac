#!/usr/bin/env bash
# TFAD's frame time against VTK's vtkFixedPointVolumeRayCastMapper, side by side in one run
# (alternating rounds; philips-s2010 and the abdomen phantom, unshaded and shaded, 512x512,
# step 0.5 mm, 2 threads). Installs and builds what it needs first. Extra arguments go to
# Testing/Benchmarks/vtk_comparison.py (--rounds N, --cases ..., --work DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --benchmarks
# Debian's VTK is built for Debian's Python, whatever python3 is first on the PATH.
exec xvfb-run -a /usr/bin/python3 Testing/Benchmarks/vtk_comparison.py --tfad build/Applications/tfad/tfad "$@"
