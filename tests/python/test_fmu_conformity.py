"""fmu-manipulation-toolbox's conformity and semantic checks (fmutool -check) pass for both FMUs:
VirtualHuman.fmu against FMI 2.0, VirtualHuman-fmi3.fmu against FMI 3.0."""
import subprocess
import sys
from pathlib import Path

import pytest


@pytest.mark.parametrize("which, version", [("fmu_file", "2.0"), ("fmu3_file", "3.0")])
def test_fmutool_check_reports_no_error(which, version, request):
    fmu = request.getfixturevalue(which)
    fmutool = Path(sys.executable).parent / "fmutool"
    done = subprocess.run([str(fmutool), "-input", str(fmu), "-check"], capture_output=True,
                          text=True, timeout=120)
    text = done.stdout + done.stderr
    print(text)
    assert done.returncode == 0, text
    assert f"This FMU seems to be compliant with FMI-{version}." in text, text
    assert f"No semantic error against the FMI-{version[0]} standard." in text, text
    assert not any(level in line for line in text.splitlines()
                   for level in ("ERROR", "WARNING")), text
