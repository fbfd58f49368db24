"""blue.mass: mass properties of meshes the test writes, against closed forms (a box and a
right tetrahedron), and the design's bodies against `blue mass --json`."""
import numpy as np
import pytest

import blue


def write_ascii_stl(path, triangles):
    """Writes facets (each three vertices, counter-clockwise seen from outside) as ASCII STL."""
    lines = ["solid test"]
    for a, b, c in triangles:
        n = np.cross(np.subtract(b, a), np.subtract(c, a))
        n = n / np.linalg.norm(n)
        lines.append(f"facet normal {n[0]:.9g} {n[1]:.9g} {n[2]:.9g}")
        lines.append("outer loop")
        for v in (a, b, c):
            lines.append(f"vertex {v[0]:.17g} {v[1]:.17g} {v[2]:.17g}")
        lines.append("endloop")
        lines.append("endfacet")
    lines.append("endsolid test")
    path.write_text("\n".join(lines) + "\n")


def box_triangles(lo, size):
    """The 12 outward triangles of the box [lo, lo + size]."""
    x0, y0, z0 = lo
    x1, y1, z1 = (lo[i] + size[i] for i in range(3))
    v = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
         (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (0, 4, 7, 3)]
    tris = []
    for a, b, c, d in quads:
        tris += [(v[a], v[b], v[c]), (v[a], v[c], v[d])]
    return tris


def test_box_has_the_closed_form_mass_properties(tmp_path):
    # A 20 x 30 x 40 mm box with its corner at (10, -5, 3) mm, density 1250 kg/m^3.
    lo_mm, size_mm, rho = (10.0, -5.0, 3.0), (20.0, 30.0, 40.0), 1250.0
    path = tmp_path / "box.stl"
    write_ascii_stl(path, box_triangles(lo_mm, size_mm))
    r = blue.mass(str(path), density=rho)  # the file is in mm (the default)
    a, b, c = (s * 1e-3 for s in size_mm)
    volume = a * b * c
    m = rho * volume
    assert r["volume_m3"] == pytest.approx(volume, rel=1e-12)
    assert r["mass_kg"] == pytest.approx(m, rel=1e-12)
    assert r["area_m2"] == pytest.approx(2 * (a * b + b * c + a * c), rel=1e-12)
    np.testing.assert_allclose(r["com_m"], [(lo_mm[i] + size_mm[i] / 2) * 1e-3 for i in range(3)], rtol=1e-12)
    # I = m/12 diag(b^2 + c^2, a^2 + c^2, a^2 + b^2) about the centre, no products.
    expected = m / 12 * np.diag([b * b + c * c, a * a + c * c, a * a + b * b])
    np.testing.assert_allclose(r["inertia_com_kg_m2"], expected, rtol=1e-10, atol=1e-14 * m)
    assert r["closed"] and r["check"]["closed"] and r["check"]["outward"]
    assert r["triangles"] == 12
    # density as a str with units, and the unit of the file's coordinates
    r2 = blue.mass(str(path), density="1.25 g/cm^3")
    assert r2["mass_kg"] == pytest.approx(m, rel=1e-12)
    r3 = blue.mass(str(path), density=rho, units="m")
    assert r3["mass_kg"] == pytest.approx(m * 1e9, rel=1e-12)


def test_tetrahedron_has_the_closed_form_mass_properties(tmp_path):
    # The right tetrahedron O, a e1, b e2, c e3: V = abc/6, centroid (a, b, c)/4, and about the
    # centroid Ixx = 3m(b^2 + c^2)/80, Ixy = +m ab/80 in tensor form (-∫ x' y' dm), from
    # ∫x^2 dV = V a^2/10 and ∫xy dV = V ab/20 about O.
    a, b, c, rho = 0.03, 0.05, 0.07, 1000.0
    o, pa, pb, pc = (0, 0, 0), (a, 0, 0), (0, b, 0), (0, 0, c)
    path = tmp_path / "tet.stl"
    write_ascii_stl(path, [(o, pb, pa), (o, pa, pc), (o, pc, pb), (pa, pb, pc)])
    r = blue.mass(path, density=rho, units="m")
    v = a * b * c / 6
    m = rho * v
    assert r["volume_m3"] == pytest.approx(v, rel=1e-12)
    assert r["mass_kg"] == pytest.approx(m, rel=1e-12)
    np.testing.assert_allclose(r["com_m"], [a / 4, b / 4, c / 4], rtol=1e-12)
    expected = np.array([
        [3 * m * (b * b + c * c) / 80, m * a * b / 80, m * a * c / 80],
        [m * a * b / 80, 3 * m * (a * a + c * c) / 80, m * b * c / 80],
        [m * a * c / 80, m * b * c / 80, 3 * m * (a * a + b * b) / 80],
    ])
    np.testing.assert_allclose(r["inertia_com_kg_m2"], expected, rtol=1e-10)
    # principal moments: the eigenvalues of that tensor, ascending
    np.testing.assert_allclose(r["principal_moments_kg_m2"], np.linalg.eigvalsh(expected), rtol=1e-9)


def test_printed_infill_scales_the_density(tmp_path, run_blue):
    path = tmp_path / "box.stl"
    write_ascii_stl(path, box_triangles((0, 0, 0), (10, 10, 10)))
    solid = blue.mass(str(path), material="pla")
    half = blue.mass(str(path), material="pla", infill="50 %")
    assert half["mass_kg"] == pytest.approx(0.5 * solid["mass_kg"], rel=1e-12)
    # the same numbers as the program
    code, doc = run_blue("mass", str(path), "--material", "pla", "--infill", "50%")
    assert code == 0
    assert half["mass_kg"] == pytest.approx(doc["mass_kg"], rel=1e-12)
    assert half["density_kg_m3"] == pytest.approx(doc["files"][0]["density_kg_m3"], rel=1e-12)


def test_open_mesh_is_refused_with_input_error(tmp_path, run_blue):
    path = tmp_path / "open.stl"
    write_ascii_stl(path, box_triangles((0, 0, 0), (10, 10, 10))[:-1])
    code, doc = run_blue("mass", str(path), "--density", "1000 kg/m^3")
    assert code == 2
    with pytest.raises(blue.InputError) as e:
        blue.mass(str(path), density=1000.0)
    assert str(e.value) == doc["error"]["message"]
    with pytest.raises(ValueError, match="infill = 1.5"):
        blue.mass(str(path), density=1000.0, infill=1.5)


def test_design_bodies_match_the_program(run_blue):
    r = blue.mass()
    code, doc = run_blue("mass")
    assert r["total_mass_kg"] == pytest.approx(doc["total_mass_kg"], rel=1e-12)
    assert [b["name"] for b in r["bodies"]] == [b["name"] for b in doc["bodies"]]
    for mine, theirs in zip(r["bodies"], doc["bodies"]):
        assert mine["mass_kg"] == pytest.approx(theirs["mass_kg"], rel=1e-12)
        np.testing.assert_allclose(mine["com_m"], theirs["com_m"], rtol=1e-12, atol=1e-15)
    assert sum(b["mass_kg"] for b in r["bodies"]) == pytest.approx(r["total_mass_kg"], rel=1e-12)
