"""The Python binding: run by ctest (`python_binding`) with PYTHONPATH at build/python, PCSD_CLI the
command-line program and PCSD_SOURCE the source tree."""
import os
import subprocess

import numpy as np
import pytest

import pcsd

CLI = os.environ.get("PCSD_CLI", "build/pcsd")
SOURCE = os.environ.get("PCSD_SOURCE", ".")
DEFAULT = os.path.join(SOURCE, "configs", "default.yaml")


def icosphere(levels=3):
    """A unit sphere mesh: an icosahedron subdivided `levels` times, vertices pushed to the sphere."""
    t = (1 + 5 ** 0.5) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
         (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
         (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5),
         (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    verts = [np.array(p, float) / np.linalg.norm(p) for p in v]
    for _ in range(levels):
        mid, faces = {}, []

        def middle(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                p = verts[a] + verts[b]
                verts.append(p / np.linalg.norm(p))
                mid[key] = len(verts) - 1
            return mid[key]

        for a, b, c in f:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            faces += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = faces
    return np.array(verts), np.array(f, dtype=np.int64)


@pytest.fixture(scope="module")
def sphere():
    V, F = icosphere(4)
    clean = pcsd.sample(V, F, 2000, seed=1)
    noisy = pcsd.noise(clean, 0.01, seed=2, relative=True)
    return V, F, noisy


def knn_laplacian(points, k=10, bandwidth=1.0):
    """The built-in knn_graph Laplacian, in numpy: Gaussian weights on the symmetrised k-NN graph."""
    d2 = ((points[:, None, :] - points[None, :, :]) ** 2).sum(-1)
    kk = min(k + 1, len(points))
    nbrs = np.argsort(d2, axis=1, kind="stable")[:, :kk]
    rows = np.repeat(np.arange(len(points)), kk)
    cols = nbrs.ravel()
    keep = rows != cols
    rows, cols = rows[keep], cols[keep]
    h = bandwidth * np.sqrt(d2[rows, cols]).mean()
    w = np.exp(-d2[rows, cols] / (2 * h * h))
    W = np.zeros_like(d2)
    W[rows, cols] = w
    W = np.maximum(W, W.T)
    return np.diag(W.sum(1)) - W


def test_read_write_round_trip(tmp_path, sphere):
    _, _, noisy = sphere
    for ext in ("ply", "xyz", "off"):
        path = tmp_path / f"c.{ext}"
        pcsd.write(path, noisy)
        back = pcsd.read(path)
        assert back.shape == noisy.shape and back.dtype == np.float64
        assert np.array_equal(back, noisy), ext  # float64 PLY, shortest round-trip text otherwise


def test_version():
    assert pcsd.__version__.count(".") == 2


def test_read_mesh_gives_triangles():
    V, F = pcsd.read_mesh(os.path.join(SOURCE, "data", "meshes", "fandisk.off"))
    assert V.shape == (6475, 3) and F.shape[1] == 3 and F.dtype == np.int64
    assert F.min() == 0 and F.max() == len(V) - 1


def test_denoise_reduces_error_on_a_noisy_sphere(sphere):
    V, F, noisy = sphere
    out, summary = pcsd.denoise(noisy, threads=2)
    assert out.shape == noisy.shape and np.isfinite(out).all()
    before = pcsd.evaluate(noisy, V, F)["mse"]
    after = pcsd.evaluate(out, V, F)["mse"]
    assert after < 0.3 * before, (before, after)
    assert summary["points_out"] == len(noisy) and "(estimated)" in summary["sigma"]
    assert not out.flags["OWNDATA"]  # the library's buffer, handed over without a copy


def test_identical_to_the_cli_for_the_same_input_config_and_seed(tmp_path, sphere):
    _, _, noisy = sphere
    src, dst = tmp_path / "in.ply", tmp_path / "out.ply"
    pcsd.write(src, noisy)
    subprocess.run([CLI, "denoise", str(src), "-o", str(dst), "--config", DEFAULT, "--seed", "3",
                    "--set", "patch.radius=3", "--threads", "2", "--quiet"], check=True)
    cli = pcsd.read(dst)
    from_file, _ = pcsd.denoise(pcsd.read(src), config=DEFAULT, seed=3, threads=1)
    from_dict, _ = pcsd.denoise(noisy, config={"extends": DEFAULT, "patch": {"radius": 3.0}}, seed=3, threads=2)
    from_file_r3, _ = pcsd.denoise(noisy, config={"extends": DEFAULT, "seed": 3, "patch": {"radius": 3}}, threads=1)
    assert np.array_equal(from_dict, cli)
    assert np.array_equal(from_file_r3, cli)
    assert not np.array_equal(from_file, cli)  # patch.radius is honoured


def test_a_python_laplacian_is_called_with_its_parameters(sphere):
    V, F, noisy = sphere
    calls = []

    @pcsd.register_laplacian("numpy_knn", "the knn_graph Laplacian in numpy")
    def numpy_knn(points, k=10, bandwidth=1.0):
        calls.append((len(points), k, bandwidth))
        return knn_laplacian(points, k, bandwidth)

    assert "numpy_knn" in pcsd.registry()["laplacian"]
    cfg = {"laplacian": {"type": "numpy_knn", "k": 10, "bandwidth": 1.0}, "pipeline": {"phases": 1}}
    out, summary = pcsd.denoise(noisy, config=cfg, threads=2)
    builtin, _ = pcsd.denoise(noisy, config={"laplacian": {"type": "knn_graph"}, "pipeline": {"phases": 1}}, threads=2)
    assert len(calls) == summary["phase1.groups"] - summary["phase1.boundary_groups"] > 0
    assert all(c[1:] == (10, 1.0) for c in calls)
    assert summary["phase1.failed_groups"] == 0
    # The same operator up to summation order: most points agree to round-off. A hard threshold that
    # round-off tips changes its group's estimate, and the groups that share its points, by a fraction
    # of σ (measured: median 1.6e-14, 401 of 2000 points beyond 1e-10, max 2.4e-4 = 0.012σ); another
    # operator would move nearly every point.
    sigma = 0.01 * 2.0  # the fixture's noise: 1% of the unit sphere's diameter
    d = np.abs(out - builtin).max(axis=1)
    assert np.median(d) < 1e-10 and d.max() < 0.05 * sigma, (np.median(d), d.max())
    e_py, e_builtin = pcsd.evaluate(out, V, F)["mse"], pcsd.evaluate(builtin, V, F)["mse"]
    assert abs(e_py - e_builtin) < 1e-3 * e_builtin

    calls.clear()
    pcsd.denoise(noisy, config={"laplacian": {"type": "numpy_knn", "k": 6}}, threads=1)
    assert calls and all(c[1] == 6 for c in calls)


def test_a_python_laplacian_may_return_coo_and_masses(sphere):
    _, _, noisy = sphere
    masses = []

    @pcsd.register_laplacian("numpy_coo")
    def numpy_coo(points):
        L = knn_laplacian(points)
        r, c = np.nonzero(L)
        m = np.full(len(points), 2.0)
        masses.append(m)
        return (r, c, L[r, c]), m

    out, summary = pcsd.denoise(noisy, config={"laplacian": "numpy_coo"}, threads=2)
    assert masses and np.isfinite(out).all()
    assert summary["phase1.failed_groups"] == 0


def test_plugin_errors_reach_the_caller(sphere):
    _, _, noisy = sphere

    @pcsd.register_laplacian("broken")
    def broken(points):
        raise ZeroDivisionError("from the plug-in")

    with pytest.raises(ZeroDivisionError, match="from the plug-in"):
        pcsd.denoise(noisy, config={"laplacian": "broken"}, threads=2)

    @pcsd.register_laplacian("broken")  # re-registering a plug-in's name replaces it
    def wrong_shape(points):
        return np.eye(3)

    with pytest.raises(ValueError, match="laplacian 'broken' returned something that is not an \\(n, n\\) array"):
        pcsd.denoise(noisy, config={"laplacian": "broken"}, threads=1)

    @pcsd.register_laplacian("broken")
    def asymmetric(points):
        L = knn_laplacian(points)
        L[0, 1] += 1.0
        return L

    with pytest.raises(ValueError, match="not symmetric"):
        pcsd.denoise(noisy, config={"laplacian": "broken"}, threads=1)

    with pytest.raises(pcsd.ConfigError, match="'knn_graph' is already registered"):
        pcsd.register_laplacian("knn_graph")(lambda points: None)
    with pytest.raises(TypeError, match="needs a default"):
        pcsd.register_laplacian("no_default")(lambda points, k: None)
    with pytest.raises(TypeError, match="'k' is positional-only"):
        exec("def positional(points, k=1, /): pass", globals())
        pcsd.register_laplacian("positional")(globals()["positional"])


def test_config_errors_raise_with_the_library_message(sphere, tmp_path):
    _, _, noisy = sphere
    with pytest.raises(pcsd.ConfigError, match=r"patch.radius: must be > 0, got -1"):
        pcsd.denoise(noisy, config={"patch": {"radius": -1}})
    with pytest.raises(pcsd.ConfigError, match=r"laplacian.type: unknown laplacian type 'cotan' \(registered: belkin, .*knn_graph"):
        pcsd.denoise(noisy, config={"laplacian": {"type": "cotan"}})
    with pytest.raises(pcsd.ConfigError, match=r"mls.radiuss.*unknown key \(did you mean 'radius'\?\)"):
        pcsd.denoise(noisy, config={"mls": {"radiuss": 2}})
    with pytest.raises(pcsd.ConfigError, match="extends: expected the path of a config file"):
        pcsd.denoise(noisy, config={"extends": [1]})
    with pytest.raises(pcsd.ConfigError, match="cannot open it"):
        pcsd.denoise(noisy, config=str(tmp_path / "missing.yaml"))
    with pytest.raises(pcsd.ConfigError, match=r"laplacian.k.*unknown key"):
        pcsd.register_laplacian("strict")(lambda points, j=1: knn_laplacian(points))
        pcsd.denoise(noisy, config={"laplacian": {"type": "strict", "k": 3}})
    with pytest.raises(pcsd.ConfigError, match=r"laplacian.j.*expected an integer"):
        pcsd.denoise(noisy, config={"laplacian": {"type": "strict", "j": "many"}})
    with pytest.raises(pcsd.ConfigError, match="has no YAML form"):
        pcsd.denoise(noisy, config={"patch": {"radius": object()}})
    with pytest.raises(ValueError, match="threads: must be 1 to 4096, got 0"):
        pcsd.denoise(noisy, threads=0)
    assert "radius: 3" in pcsd.resolved_config({"patch": {"radius": 3}})


def test_inputs_are_validated(sphere):
    _, _, noisy = sphere
    with pytest.raises(pcsd.InputError, match=r"points: expected shape \(N, 3\), got \(2000, 2\)"):
        pcsd.denoise(noisy[:, :2])
    with pytest.raises(pcsd.InputError, match=r"points: expected a numpy array of shape \(N, 3\), got list"):
        pcsd.denoise([[0.0, 0.0, 0.0]])
    with pytest.raises(pcsd.InputError, match="expected real numbers, got dtype complex128"):
        pcsd.denoise(noisy.astype(complex))
    bad = noisy.copy()
    bad[17, 1] = np.nan
    with pytest.raises(pcsd.InputError, match=r"points\[17\]: non-finite coordinate"):
        pcsd.denoise(bad)
    with pytest.raises(pcsd.InputError, match="no points"):
        pcsd.denoise(np.zeros((0, 3)))
    V, F = icosphere(1)
    with pytest.raises(pcsd.InputError, match=r"mesh_faces\[0\]: vertex index 99 outside"):
        pcsd.evaluate(noisy, V, np.array([[0, 1, 99]]))
    with pytest.raises(pcsd.InputError, match="cannot open"):
        pcsd.read("missing.ply")
    # Any layout and real type is accepted (converted), with the same result as float64 in C order.
    fortran = np.asfortranarray(noisy)
    a, _ = pcsd.denoise(fortran, config={"method": "mls"}, threads=1)
    b, _ = pcsd.denoise(noisy, config={"method": "mls"}, threads=1)
    assert np.array_equal(a, b)


def test_ctrl_c_stops_a_run(sphere):
    import signal
    import threading
    import time

    _, _, noisy = sphere
    t0 = time.time()
    pcsd.denoise(noisy, threads=2)
    full = time.time() - t0
    timer = threading.Timer(0.25 * full, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    t0 = time.time()
    with pytest.raises(KeyboardInterrupt):
        pcsd.denoise(noisy, threads=2)
    stopped = time.time() - t0
    timer.join()
    assert stopped < 0.75 * full, (stopped, full)


def test_an_experiment_ablates_a_python_laplacian(tmp_path):
    calls = []

    @pcsd.register_laplacian("numpy_knn_exp")
    def numpy_knn_exp(points, k=10):
        calls.append(len(points))
        return knn_laplacian(points, k)

    spec = tmp_path / "exp.yaml"
    spec.write_text(
        "name: python_swap\ndescription: a Python Laplacian against the built-in\n"
        f"models:\n  - {{mesh: {os.path.join(SOURCE, 'data', 'meshes', 'elephant.off')}}}\n"
        "noise: {kinds: [gaussian], levels: [0.01], units: relative}\nseeds: [1]\n"
        f"ablations:\n  base: {DEFAULT}\n"
        "  swaps:\n    - {name: numpy, set: {laplacian.type: numpy_knn_exp}, note: the numpy kNN Laplacian}\n"
        "render: false\n")
    out = tmp_path / "out"
    plan = pcsd.run_experiment(spec, out, plan=True)
    assert plan["runs_done"] == 0 and not calls
    done = pcsd.run_experiment(spec, out, threads=2)
    assert done["runs_done"] == 3 and calls  # the noisy input's row, the base, the swap
    rows = {r["method"]: r for r in done["results"] if r["method"] != "noisy"}
    assert set(rows) == {"base", "numpy"}, rows.keys()
    noisy = next(r for r in done["results"] if r["method"] == "noisy")
    assert rows["numpy"]["mse"] < noisy["mse"] and isinstance(rows["numpy"]["mse"], float)
    # The same operator: the same error up to round-off (here within 2%, one seed).
    assert abs(rows["numpy"]["mse"] - rows["base"]["mse"]) < 0.02 * rows["base"]["mse"]
    again = pcsd.run_experiment(spec, out, threads=2)  # resumes: nothing left to do
    assert again["runs_done"] == 0
