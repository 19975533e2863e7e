"""Driver variant: lane-width avoidance offsets (debug only)."""

import runpy
import sys

import human_oracle.scripted as S

S.OFFSETS_M = tuple(float(v) for v in sys.argv[1].split(","))
sys.argv = ["variant.py", "none"] + sys.argv[2:]
runpy.run_path("docs/results/probes/2026-12-22/traffic_variant.py", run_name="__main__")
