"""The checked-in URDF is exactly what its generator writes (one source of truth)."""
import subprocess
import sys


def test_urdf_matches_generator(repo, tmp_path):
    out = tmp_path / "virtual_human.urdf"
    subprocess.run([sys.executable, str(repo / "model/urdf/build_urdf.py"), str(out)], check=True)
    checked_in = (repo / "model/urdf/virtual_human.urdf").read_text()
    assert out.read_text() == checked_in, "model/urdf/virtual_human.urdf is stale: rerun build_urdf.py"
