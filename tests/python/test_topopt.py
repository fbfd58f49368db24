"""blue.topopt: the SIMP optimizer on top88's benchmarks and the design's shin, against what the
`blue` program prints for the same arguments (`blue topopt ... --json`)."""
import numpy as np
import pytest

import blue


def test_mbb_beam_matches_the_program(run_blue):
    r = blue.topopt("mbb", nelx=30, nely=10)
    code, doc = run_blue("topopt", "2d", "--problem", "mbb", "--nelx", "30", "--nely", "10", "--quiet")
    assert code == 0
    assert r.compliance == pytest.approx(doc["compliance"], rel=1e-9)
    assert r.iterations == doc["iterations"]
    assert r.converged == doc["converged"]
    assert r.volume_fraction == pytest.approx(doc["volume_fraction"], rel=1e-9)
    # the density field: one value per element, in [0, 1], at the volume limit
    d = r.density
    assert d.shape == (10, 30) == r.shape
    assert np.all((d >= 0) & (d <= 1))
    assert d.mean() == pytest.approx(r.volume_fraction, rel=1e-12)
    # the history: one row per FE solve, ending at the reported compliance (top88's last Obj.)
    h = r.history
    assert len(h["compliance"]) == r.iterations
    np.testing.assert_array_equal(h["iteration"], np.arange(1, r.iterations + 1))
    assert h["compliance"][-1] == pytest.approx(r.compliance, rel=1e-12)
    np.testing.assert_allclose(h["compliance"], [e["compliance"] for e in doc["history"]], rtol=1e-9)
    # to_json() is the program's document without the stress analysis of the result
    j = r.to_json()
    assert j["compliance"] == pytest.approx(doc["compliance"], rel=1e-9)
    assert j["filter"] == doc["filter"] == "sensitivity"


def test_mbb_beam_with_other_settings_matches_the_program(run_blue):
    r = blue.topopt("mbb", nelx=24, nely=8, volfrac=0.4, rmin=2.0, filter="density", max_iterations=40)
    code, doc = run_blue("topopt", "2d", "--problem", "mbb", "--nelx", "24", "--nely", "8", "--volfrac", "0.4",
                         "--rmin", "2", "--ft", "2", "--max-iter", "40", "--quiet")
    assert code == 0
    assert r.compliance == pytest.approx(doc["compliance"], rel=1e-9)
    assert r.iterations == doc["iterations"]


def test_cantilever_3d_matches_the_program(run_blue):
    r = blue.topopt("cantilever", dim=3, nelx=8, nely=4, nelz=2, max_iterations=10)
    code, doc = run_blue("topopt", "3d", "--problem", "cantilever", "--nelx", "8", "--nely", "4", "--nelz", "2",
                         "--max-iter", "10", "--quiet")
    assert code == 0
    assert r.compliance == pytest.approx(doc["compliance"], rel=1e-9)
    assert r.density.shape == (2, 4, 8)


def test_shin_from_the_design_matches_the_program(run_blue):
    r = blue.topopt("shin", nelx=20, max_iterations=5)
    code, doc = run_blue("topopt", "2d", "--problem", "shin", "--nelx", "20", "--max-iter", "5", "--quiet")
    assert code == 0
    assert r.compliance == pytest.approx(doc["compliance"], rel=1e-9)
    assert r.shape == (doc["nely"], doc["nelx"])
    assert r.to_json()["filter"] == doc["filter"]
    assert r.element_size_m == pytest.approx(doc["element_size_mm"] * 1e-3, rel=1e-12)


def test_progress_is_called_once_per_iteration():
    seen = []
    r = blue.topopt("mbb", nelx=12, nely=4, max_iterations=6, progress=seen.append)
    assert [s["iteration"] for s in seen] == list(range(1, r.iterations + 1))


def test_bad_options_raise_the_program_message(run_blue):
    code, doc = run_blue("topopt", "2d", "--problem", "mbb", "--volfrac", "1.5", "--quiet")
    assert code == 2
    with pytest.raises(blue.InputError) as e:
        blue.topopt("mbb", volfrac=1.5)
    assert str(e.value) == doc["error"]["message"]
    with pytest.raises(ValueError, match="problem = beam: must be one of mbb, cantilever, shin"):
        blue.topopt("beam")
