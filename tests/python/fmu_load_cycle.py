"""Creates and frees FMU2Slave instances of VirtualHuman.fmu one after the other in this process,
as fmpy does (each FMU2Slave loads the shared library, freeInstance unloads it), and prints the
growth of the resident set in bytes as JSON. Run by tests/python/test_fmu_binaries.py in a fresh
interpreter; by hand:

    .venv/bin/python tests/python/fmu_load_cycle.py build/fmu/VirtualHuman.fmu [--count 200]
        [--warmup 10] [--extract-each]

Every instance goes through instantiate, setupExperiment, enter/exitInitializationMode, one
doStep, terminate and freeInstance. By default the FMU is extracted once and every instance loads
the library from that directory; --extract-each gives every instance its own extracted copy
(removed after the instance is freed), so that no two loads share a file.
"""
from __future__ import annotations

import argparse
import json
import shutil
import tempfile
from pathlib import Path

import fmpy
from fmpy.fmi2 import FMU2Slave


def resident_bytes() -> int:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) * 1024
    raise RuntimeError("no VmRSS in /proc/self/status")


def cycle(md, unzipdir: str, index: int) -> None:
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=f"cycle{index}")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    slave.terminate()
    slave.freeInstance()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("fmu")
    parser.add_argument("--count", type=int, default=200)
    parser.add_argument("--warmup", type=int, default=10,
                        help="instances before the first measurement (imports, caches)")
    parser.add_argument("--extract-each", action="store_true")
    args = parser.parse_args()

    md = fmpy.read_model_description(args.fmu)
    work = Path(tempfile.mkdtemp(prefix="vh_load_cycle_"))
    try:
        shared = str(work / "shared")
        fmpy.extract(args.fmu, shared)

        def run(index: int) -> None:
            if not args.extract_each:
                cycle(md, shared, index)
                return
            own = str(work / f"copy{index}")
            fmpy.extract(args.fmu, own)
            cycle(md, own, index)
            shutil.rmtree(own)

        for i in range(args.warmup):
            run(i)
        before = resident_bytes()
        for i in range(args.count):
            run(args.warmup + i)
        after = resident_bytes()
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print(json.dumps({"count": args.count, "extract_each": args.extract_each,
                      "rss_before": before, "rss_after": after, "growth": after - before}))


if __name__ == "__main__":
    main()
