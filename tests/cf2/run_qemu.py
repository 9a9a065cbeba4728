#!/usr/bin/env python3
"""Runs a cf2 QEMU test image and turns it into a ctest verdict.

The image prints its checks and one JSON line of measurements, and exits through semihosting
with its verdict (0 = pass). This wrapper adds what the image cannot check itself: a timeout,
that the JSON line is present with the expected keys, and a copy of the JSON for the report.
"""
import argparse
import json
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--qemu", required=True)
    ap.add_argument("--elf", required=True)
    ap.add_argument("--json-out")
    ap.add_argument("--require", action="append", default=[], help="key the JSON line must hold")
    ap.add_argument("--timeout", type=float, default=30.0)
    args = ap.parse_args()

    cmd = [args.qemu, "-M", "netduinoplus2", "-nographic", "-monitor", "none",
           "-serial", "none", "-semihosting-config", "enable=on,target=native",
           "-icount", "shift=0", "-kernel", args.elf]
    try:
        run = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout)
    except subprocess.TimeoutExpired as e:
        sys.stdout.write((e.stdout or b"").decode() if isinstance(e.stdout, bytes) else (e.stdout or ""))
        print(f"run_qemu: timed out after {args.timeout} s")
        return 1
    sys.stdout.write(run.stdout)
    sys.stderr.write(run.stderr)

    measurements = None
    # QEMU writes semihosting console output to stderr.
    for line in (run.stdout + "\n" + run.stderr).splitlines():
        line = line.strip()
        if line.startswith("{") and line.endswith("}"):
            measurements = json.loads(line)
    if measurements is None:
        print("run_qemu: the image printed no JSON line")
        return 1
    missing = [k for k in args.require if k not in measurements]
    if missing:
        print(f"run_qemu: JSON line lacks {missing}")
        return 1
    if args.json_out:
        with open(args.json_out, "w") as f:
            json.dump(measurements, f, indent=2)
            f.write("\n")
    if run.returncode != 0:
        print(f"run_qemu: image exit code {run.returncode}")
    return run.returncode


if __name__ == "__main__":
    sys.exit(main())
