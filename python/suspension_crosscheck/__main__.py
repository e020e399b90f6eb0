"""python -m suspension_crosscheck OUTDIR: FMPy over the cross-check tree
`suspension cross-check OUTDIR` wrote; exits non-zero unless every folder passed."""

import sys

from suspension_crosscheck import run

if len(sys.argv) != 2:
    sys.exit("usage: python -m suspension_crosscheck OUTDIR (a tree written by `suspension cross-check OUTDIR`)")
failed = 0
for folder, passed, deviation in run(sys.argv[1]):
    print(f"{'passed' if passed else 'FAILED'}  {deviation:.2e}  {folder}")
    failed += not passed
sys.exit(1 if failed else 0)
