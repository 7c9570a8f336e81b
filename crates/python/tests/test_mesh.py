"""sample_mesh and mesh_stats: exact in 3D, on the surface, equal to the CLI's set, trimesh-
shaped input without trimesh, and bad input as ValueError naming the argument."""

import pathlib
import subprocess

import numpy as np
import pytest

import poisson_lab

BUNNY = pathlib.Path(__file__).resolve().parents[3] / "assets" / "meshes" / "bunny.obj"


def sphere(rings=40, segments=80):
    t = np.linspace(0, np.pi, rings + 1)
    p = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    tt, pp = np.meshgrid(t, p, indexing="ij")
    v = np.stack([np.sin(tt) * np.cos(pp), np.sin(tt) * np.sin(pp), np.cos(tt)], -1).reshape(-1, 3)
    faces = []
    for i in range(rings):
        for j in range(segments):
            a, b = i * segments + j, i * segments + (j + 1) % segments
            faces += [[a, a + segments, b], [b, a + segments, b + segments]]
    return v, np.array(faces)


def read_obj(path):
    v, f = [], []
    for line in path.read_text().splitlines():
        if line.startswith("v "):
            v.append([float(x) for x in line.split()[1:4]])
        elif line.startswith("f "):
            f.append([int(x.split("/")[0]) - 1 for x in line.split()[1:4]])
    return np.array(v), np.array(f)


def test_a_sphere_is_exact_on_its_triangles_and_measured():
    v, f = sphere()
    pts, face, uv = poisson_lab.sample_mesh(v, f, 0.05, seed=2, return_faces=True)
    assert pts.dtype == np.float64 and face.dtype == np.int64
    d = np.linalg.norm(pts[:, None] - pts[None], axis=-1)
    np.fill_diagonal(d, np.inf)
    assert d.min() >= 0.05
    a, b, c = (v[f[face, i]] for i in range(3))
    again = a + uv[:, :1] * (b - a) + uv[:, 1:] * (c - a)
    assert np.abs(again - pts).max() <= 1e-12
    assert (uv >= 0).all() and (uv.sum(1) <= 1).all()
    st = poisson_lab.mesh_stats(pts, v, f, 0.05, probes=100_000)
    assert st["pairs_closer_than_radius"] == 0 and st["count"] == len(pts)
    assert st["rho"] >= 0.65 and st["largest_gap"] < 0.1
    # The top pole row has two equal corners; the bottom row is slivers (sin(pi) is not 0).
    assert st["degenerate_triangles"] == 80


def test_the_set_is_the_clis_for_the_same_options(cli_exe, tmp_path):
    v, f = read_obj(BUNNY)
    out = tmp_path / "b.npy"
    subprocess.run([cli_exe, "generate", "--mesh", str(BUNNY), "--radius", "0.05", "--seed",
                    "4", "--threads", "1", "--out", str(out)], check=True, capture_output=True)
    ours = poisson_lab.sample_mesh(v, f, 0.05, seed=4, threads=2)
    np.testing.assert_array_equal(ours, np.load(out))


def test_trimesh_shaped_objects_counts_fields_and_initial_points():
    v, f = sphere(20, 40)

    class Shaped:  # what trimesh.Trimesh offers: .vertices and .faces
        vertices = v
        faces = f

    m = Shaped()
    pts = poisson_lab.sample_mesh(m, m, count=500)
    assert pts.shape == (500, 3)
    radii = 0.04 + 0.08 * (v[:, 2] > 0)
    dense = poisson_lab.sample_mesh(v, f, vertex_radii=radii)
    assert (dense[:, 2] < 0).sum() > 2 * (dense[:, 2] > 0).sum()
    start = np.array([[0.0, 0.0, 1.0]])
    kept = poisson_lab.sample_mesh(v, f, 0.1, initial=start)
    assert (kept[0] == start[0]).all()


@pytest.mark.parametrize("call, word", [
    (lambda v, f: poisson_lab.sample_mesh(v, f), "one of radius"),
    (lambda v, f: poisson_lab.sample_mesh(v, f, -1.0), "radius"),
    (lambda v, f: poisson_lab.sample_mesh(v[:, :2], f, 0.1), "vertices"),
    (lambda v, f: poisson_lab.sample_mesh(v, f + 10_000, 0.1), "uses vertex"),
    (lambda v, f: poisson_lab.sample_mesh(v, -f, 0.1), "faces"),
    (lambda v, f: poisson_lab.sample_mesh(v, f.astype(float), 0.1), "whole vertex indices"),
    (lambda v, f: poisson_lab.sample_mesh(np.full_like(v, np.nan), f, 0.1), "finite"),
    (lambda v, f: poisson_lab.sample_mesh(v, f[:0], 0.1), "no triangles"),
    (lambda v, f: poisson_lab.sample_mesh(v, f, 0.1, initial=[[0, 0, 5.0]]), "initial"),
])
def test_bad_input_names_the_argument(call, word):
    v, f = sphere(10, 20)
    with pytest.raises(ValueError, match=word):
        call(v, f)


def test_files_maximal_sets_and_surface_densities(cli_exe, tmp_path):
    # An OBJ of two quads with UVs, read as two triangles each (fans), with per-corner UVs.
    obj = tmp_path / "q.obj"
    obj.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n"
                   "vt 0 0\nvt 0.5 0\nvt 0.5 1\nvt 0 1\nvt 1 0\nvt 1 1\n"
                   "f 1/1 2/2 3/3 4/4\nf 2/2 5/5 6/6 3/3\n")
    mesh = poisson_lab.read_mesh(obj)
    assert mesh.vertices.shape == (6, 3) and mesh.faces.shape == (4, 3)
    assert mesh.uvs.shape == (4, 3, 2)
    np.testing.assert_array_equal(mesh.uvs[0], [[0, 0], [0.5, 0], [0.5, 1]])
    # The same set as the CLI's from the same file, and a maximal set of exactly n samples.
    out = tmp_path / "m.npy"
    subprocess.run([cli_exe, "generate", "--mesh", str(obj), "--count", "300", "--algorithm",
                    "maximal", "--seed", "3", "--out", str(out)], check=True,
                   capture_output=True)
    pts = poisson_lab.sample_mesh(obj, count=300, algorithm="maximal", seed=3)
    np.testing.assert_array_equal(pts, np.load(out))
    assert len(pts) == 300
    # A picture dark on the left through the UVs puts most samples on the left quad.
    picture = np.tile(np.linspace(0.0, 1.0, 32), (4, 1))
    dense = poisson_lab.sample_mesh(obj, density=picture, rmin=0.01, rmax=0.04)
    assert (dense[:, 0] < 1).mean() > 0.7
    # Face weights: the right quad (triangles 2 and 3) weighs 0 and holds no sample.
    p, face, _ = poisson_lab.sample_mesh(obj, radius=0.02, face_weights=[1, 1, 0, 0],
                                         return_faces=True)
    assert len(p) > 100 and (face < 2).all()
    v, f = sphere(30, 60)
    curved = poisson_lab.sample_mesh(v, f, density="curvature", rmin=0.02, rmax=0.06)
    assert len(curved) > 100
    with pytest.raises(ValueError, match="uvs"):
        poisson_lab.sample_mesh(v, f, density=picture, rmin=0.01, rmax=0.04)
    with pytest.raises(ValueError, match="face_weights"):
        poisson_lab.sample_mesh(obj, radius=0.02, face_weights=[1, 1, 0])
    with pytest.raises(ValueError, match="algorithm"):
        poisson_lab.sample_mesh(obj, radius=0.02, algorithm="phases")
