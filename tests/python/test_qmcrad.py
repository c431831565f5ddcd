"""The Python module against the tools: the same settings must give the same numbers.

Run by ctest (tests/python/CMakeLists.txt) with PYTHONPATH at the module and the tools'
paths in QMCRAD_SEQ, QMCRAD_PREPROCESS, QMCRAD_RENDER; QMCRAD_DATA is the repository's
data/, QMCRAD_FIXTURES tests/scene/fixtures/.
"""

import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import qmcrad

SEQ, PRE, REN = (os.environ[k] for k in ("QMCRAD_SEQ", "QMCRAD_PREPROCESS", "QMCRAD_RENDER"))
DATA, FIXTURES = os.environ["QMCRAD_DATA"], os.environ["QMCRAD_FIXTURES"]
BOX = os.path.join(DATA, "scenes", "cornell-box", "scene.toml")
CUBE = os.path.join(DATA, "scenes", "cube", "scene.toml")


def tool(*args):
    return subprocess.run(args, check=True, capture_output=True, text=True).stdout


def tool_points(*args):
    # qmcrad-seq prints %.17g, which reads back to the same double.
    return np.array([[float(x) for x in line.split()] for line in tool(SEQ, *args).splitlines()])


class Sequences(unittest.TestCase):
    CASES = [  # name, count, dims, start, seed
        ("sobol", 257, 6, 0, 0),
        ("sobol-owen", 300, 5, 11, 5),
        ("sobol-shift", 64, 3, 0, 9),
        ("halton", 200, 8, 1000, 0),
        ("halton-owen", 128, 4, 3, 2),
        ("faure-perm", 125, 5, 0, 4),
        ("hammersley", 100, 3, 0, 0),
        ("lcg", 50, 4, 7, 3),
        ("random", 64, 7, 0, 1),
    ]

    def test_points_equal_qmcrad_seq_bit_for_bit(self):
        for name, count, dims, start, seed in self.CASES:
            with self.subTest(name=name):
                args = ["--sequence", name, "--count", str(count), "--dims", str(dims), "--start", str(start)]
                if seed:
                    args += ["--seed", str(seed)]
                ours = qmcrad.sequence(name, count, dims, start=start, seed=seed)
                self.assertEqual(ours.shape, (count, dims))
                self.assertEqual(ours.dtype, np.float64)
                self.assertTrue(np.array_equal(ours, tool_points(*args)), name)

    def test_discrepancy_equals_qmcrad_seq(self):
        for kind, count in (("l2star", 1000), ("star", 64)):
            with self.subTest(kind=kind):
                pts = qmcrad.sequence("halton", count, 2)
                expected = float(tool(SEQ, "--sequence", "halton", "--count", str(count), "--dims", "2", "--discrepancy", kind))
                self.assertEqual(qmcrad.discrepancy(pts, kind), expected)

    def test_refusals_name_the_setting(self):
        with self.assertRaisesRegex(ValueError, "unknown sequence 'sobolx'"):
            qmcrad.sequence("sobolx", 4, 2)
        with self.assertRaisesRegex(ValueError, "seed needs a randomised sequence"):
            qmcrad.sequence("sobol", 4, 2, seed=1)
        with self.assertRaisesRegex(ValueError, "l2star or star"):
            qmcrad.discrepancy(np.zeros((4, 2)), "l1")
        self.assertIn("sobol-owen", [s["name"] for s in qmcrad.sequences()])


class Scenes(unittest.TestCase):
    def test_arrays(self):
        s = qmcrad.load_scene(BOX)
        t = s.triangle_count
        self.assertEqual(s.triangles.shape, (t, 3))
        self.assertEqual(s.triangle_material.shape, (t,))
        self.assertEqual(s.vertices.shape[1], 3)
        self.assertLess(int(s.triangles.max()), s.vertices.shape[0])
        # The triangles' areas from the arrays equal the scene's own.
        v = s.vertices[s.triangles]
        area = 0.5 * np.linalg.norm(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]), axis=1)
        self.assertTrue(np.allclose(area, s.area, rtol=1e-12, atol=0))
        emitting = [i for i, m in enumerate(s.materials) if max(m["emission"]) > 0]
        self.assertTrue(emitting)
        self.assertTrue(all(s.triangle_material[k] in emitting for k in s.emissive_triangles))
        self.assertEqual(s.cameras[0]["name"], "main")
        self.assertEqual(s.lights[0]["kind"], "surfaces")

    def test_light_sources(self):
        s = qmcrad.load_scene(os.path.join(DATA, "scenes", "office-downlights", "scene.toml"))
        self.assertTrue(s.light_sources)
        self.assertEqual({l["kind"] for l in s.light_sources}, {"goniometric"})

    def test_read_photometric(self):
        files = os.path.join(FIXTURES, "photometric", "files")
        b = qmcrad.read_photometric(os.path.join(files, "type_b_symmetric.ies"))
        self.assertEqual((b["type"], b["symmetry"], b["format"]), ("B", "lateral", "IES LM-63-2002"))
        self.assertEqual(b["candela"].shape, (len(b["c"]), len(b["gamma"])))
        self.assertAlmostEqual(b["lor"], b["flux_lm"] / 1000)
        sets = qmcrad.read_photometric(os.path.join(files, "two_sets.ldt"))
        self.assertEqual((sets["type"], sets["symmetry"], sets["lamp_set_lumens"]), ("C", "rotational", [2000.0, 2400.0]))
        with self.assertRaisesRegex(qmcrad.SceneError, r"type_a\.ies:8: type A horizontal angles from -60 to 90"):
            qmcrad.read_photometric(os.path.join(files, "broken", "type_a.ies"))

    def test_a_broken_file_raises_with_its_line(self):
        with self.assertRaisesRegex(qmcrad.SceneError, r"no_version_bad_index\.ply:13: vertex index 5 out of range"):
            qmcrad.load_scene(os.path.join(FIXTURES, "users", "no_version_bad_index.ply"))
        with self.assertRaisesRegex(qmcrad.SceneError, "cannot open"):
            qmcrad.load_scene(os.path.join(FIXTURES, "no such file.obj"))


class SolveAndRender(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.box = qmcrad.load_scene(BOX)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.tmp.name, name)

    def test_the_furnace_equals_qmcrad_preprocess(self):
        # The paper's test: rho = L0 = 1/2 everywhere, so L = L0 / (1 - rho) = 1 exactly.
        cube = qmcrad.load_scene(CUBE)
        ours = qmcrad.solve(cube, paths=1 << 16, analytic=True, refine="none", sequence="sobol-owen", seed=3, threads=2)
        out = self.path("cube.qrs")
        figures = json.loads(tool(PRE, CUBE, "--analytic", "--paths", str(1 << 16), "--refine", "none", "--sequence",
                                  "sobol-owen", "--seed", "3", "--threads", "1", "-o", out, "--json"))
        theirs = qmcrad.read_solution(out)
        for name in ("area", "emitted", "reflected", "radiance", "illuminance"):
            self.assertTrue(np.array_equal(getattr(ours, name), getattr(theirs, name)), name)
        # Every figure of the run but its times and threads, and the tool's own keys.
        tool_only = {"scene", "solution", "setup_seconds", "load_seconds", "bvh_seconds", "memory_mb", "ranks"}
        timed = {"seconds", "rays_per_second", "paths_per_second", "threads"}
        self.assertEqual(set(ours.figures), set(figures) - tool_only)
        for key in set(ours.figures) - timed:
            self.assertEqual(ours.figures[key], figures[key], key)
        errors = ours.errors()
        # 2^16 Owen-scrambled paths on the 4 x 4 cube's 96 triangles: about 1% per triangle.
        self.assertLess(errors["rmse_area"], 0.02)
        self.assertTrue(np.all(np.abs(ours.radiance - 1) < 0.1))

    def test_render_equals_qmcrad_render(self):
        sol = qmcrad.solve(self.box, paths=100000)
        self.assertEqual(sol.figures["refine"]["mode"], "auto")
        sol.save(self.path("box.qrs"))
        tool(PRE, BOX, "--paths", "100000", "-o", self.path("tool.qrs"))
        self.assertTrue(np.array_equal(qmcrad.read_solution(self.path("tool.qrs")).radiance, sol.radiance))
        image, stats = qmcrad.render(self.box, sol, spp=4, light_choice="local", smooth=True)
        self.assertEqual(image.shape, (256, 256, 3))
        self.assertEqual(stats["light_choice"], "local")
        tool(REN, BOX, self.path("box.qrs"), "--spp", "4", "--light-choice", "local", "--smooth",
             "-o", self.path("tool.exr"))
        # Both through the same half-float EXR writer: equal to the bit.
        qmcrad.write_image(image, self.path("ours.exr"))
        self.assertTrue(np.array_equal(qmcrad.read_image(self.path("ours.exr")), qmcrad.read_image(self.path("tool.exr"))))
        # A PNG is metered as the tool meters it, +1 EV and absolute as the tool's options.
        for extra, kw in (([], {}), (["--exposure", "1"], {"exposure": 1}), (["--exposure-absolute"], {"absolute": True})):
            tool(REN, BOX, self.path("box.qrs"), "--spp", "4", "--light-choice", "local", "--smooth",
                 "-o", self.path("tool.png"), *extra)
            qmcrad.write_image(image, self.path("ours.png"), **kw)
            self.assertTrue(np.array_equal(qmcrad.read_image(self.path("ours.png")), qmcrad.read_image(self.path("tool.png"))),
                            kw)
        self.assertAlmostEqual(qmcrad.metered_exposure(4 * image), qmcrad.metered_exposure(image) - 2, places=9)

    def test_quality_levels_and_choices_are_the_tools(self):
        # quality= sets what qmcrad-preprocess and qmcrad-render --quality set, a setting
        # given still wins; the choices are the tools' catalogues.
        self.assertEqual(list(qmcrad.CHOICES["quality"]), ["low", "medium", "high"])
        self.assertEqual(list(qmcrad.CHOICES["light_choice"]), ["auto", "all", "local", "stratified", "permutation"])
        self.assertIn("owen-sobol", qmcrad.CHOICES["pixel_samples"])
        sol = qmcrad.solve(self.box, quality="low", refine="none")
        self.assertEqual(sol.figures["paths"], 100000)
        self.assertEqual(qmcrad.solve(self.box, quality="low", paths=2000, refine="none").figures["paths"], 2000)
        sol.save(self.path("q.qrs"))
        image, stats = qmcrad.render(self.box, sol, quality="low", width=32, height=32, threads=2)
        tool(REN, BOX, self.path("q.qrs"), "--quality", "low", "--width", "32", "--height", "32", "--threads", "2",
             "-o", self.path("q.exr"))
        qmcrad.write_image(image, self.path("ours-q.exr"))
        self.assertTrue(np.array_equal(qmcrad.read_image(self.path("ours-q.exr")), qmcrad.read_image(self.path("q.exr"))))
        self.assertGreater(stats["max_spp"], 4)  # adaptive: low's cap is 64
        with self.assertRaisesRegex(ValueError, "unknown quality level 'best' \\(known: low, medium, high\\)"):
            qmcrad.render(self.box, sol, quality="best")
        with self.assertRaisesRegex(ValueError, "unknown light choice 'some'"):
            qmcrad.render(self.box, sol, light_choice="some")
        with self.assertRaisesRegex(ValueError, "quality sets the paths"):
            qmcrad.solve(self.box, quality="low", replicates=2)

    def test_clusters_are_the_tools(self):
        # At 2000 paths the box's triangles share clusters by default, as the tool's do;
        # cluster=0 is --cluster off; the power is the same, only regrouped.
        clustered = qmcrad.solve(self.box, paths=2000, refine="none", threads=2)
        alone = qmcrad.solve(self.box, paths=2000, refine="none", cluster=0, threads=2)
        self.assertGreater(clustered.figures["clusters"]["clusters"], 0)
        self.assertEqual(alone.figures["clusters"]["clusters"], 0)
        for args, ours in (([], clustered), (["--cluster", "off"], alone)):
            out = self.path("c.qrs")
            tool(PRE, BOX, "--paths", "2000", "--refine", "none", "-o", out, *args)
            self.assertTrue(np.array_equal(qmcrad.read_solution(out).radiance, ours.radiance), args)
        # A cluster is of one material: sum of area x L_A = sum of rho Psi / pi either way.
        power = [np.sum(s.area[:, None] * s.reflected) for s in (clustered, alone)]
        self.assertAlmostEqual(power[0] / power[1], 1, places=9)
        with self.assertRaisesRegex(ValueError, "cluster: the hits a cluster holds"):
            qmcrad.solve(self.box, paths=10, cluster=300)

    def test_refusals(self):
        with self.assertRaisesRegex(ValueError, "termination"):
            qmcrad.solve(self.box, paths=10, termination="forever")
        sol = qmcrad.solve(self.box, paths=1000, refine="none")
        with self.assertRaisesRegex(ValueError, "no camera 'side'.*cameras: main"):
            qmcrad.render(self.box, sol, "side")
        with self.assertRaises(qmcrad.SolutionError):
            qmcrad.render(qmcrad.load_scene(CUBE), sol)


if __name__ == "__main__":
    unittest.main()
