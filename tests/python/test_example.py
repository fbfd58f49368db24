"""examples/sweep_link_length.py runs (a reduced sweep) and writes its figure and numbers."""
import csv
import math
import os
import subprocess
import sys


def test_sweep_example_writes_a_png_and_finite_numbers(tmp_path, source_dir):
    out = tmp_path / "sweep.png"
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, str(source_dir / "examples" / "sweep_link_length.py"),
                        "--femur", "180mm", "220mm", "--out", str(out)],
                       capture_output=True, text=True, env=env, check=False)
    assert p.returncode == 0, p.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with open(out.with_suffix(".csv")) as f:
        rows = list(csv.DictReader(f))
    assert [float(r["femur_m"]) for r in rows] == [0.18, 0.22]
    for r in rows:
        assert math.isfinite(float(r["total_mass_kg"])) and float(r["total_mass_kg"]) > 0
        assert math.isfinite(float(r["worst_utilisation"])) and float(r["worst_utilisation"]) > 0
        assert r["worst_check"]
    # a longer femur is a heavier robot (its plates are written from the femur's length)
    assert float(rows[1]["total_mass_kg"]) > float(rows[0]["total_mass_kg"])
    assert len(p.stdout.strip().splitlines()) == 3
