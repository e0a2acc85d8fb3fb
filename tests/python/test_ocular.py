"""Tests of the Python module `ocular` (cli/python/ocular_python.cpp), run by CTest with
Debian's python3 and PYTHONPATH at build/python. The areas and selections are checked
against the `ocular` command line on the same files (OCULAR_BINARY)."""
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import ocular

ROOT = os.environ.get("OCULAR_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("OCULAR_BINARY", "ocular")
UBQ = os.path.join(ROOT, "scenes", "structures", "1ubq.pdb")
CRN = os.path.join(ROOT, "scenes", "structures", "1crn.pdb")


def cli_json(*args):
    out = subprocess.run([BINARY, *args, "--json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


class StructureTest(unittest.TestCase):
    def test_arrays_and_selection(self):
        s = ocular.load_structure(UBQ)
        self.assertEqual(len(s), 660)
        self.assertEqual(s.positions.shape, (660, 3))
        self.assertEqual(s.positions.dtype, np.float64)
        info = cli_json("info", UBQ)
        self.assertEqual(int(s.select("protein").sum()), info["atoms"]["protein"])
        self.assertEqual(int(s.select("water").sum()), info["atoms"]["water"])
        mask = s.select("chain A & resi 10-20")
        ids = s.residue_ids[mask]
        self.assertTrue(((ids >= 10) & (ids <= 20)).all())
        self.assertEqual(len(set(ids)), 11)
        self.assertEqual(s.chain_ids[0], "A")
        self.assertEqual(s.atom_names[1], "CA")
        self.assertEqual(s.residue_names[0], "MET")
        with self.assertRaises(ValueError):  # ocular.InputError is a ValueError
            s.select("chain A &")
        with self.assertRaises(ocular.InputError):
            ocular.load_structure(os.path.join(ROOT, "no-such-file.pdb"))


class AreaTest(unittest.TestCase):
    def test_equals_the_command_line(self):
        for surface in ("sas", "vdw", "ses"):
            a = ocular.area(CRN, surface=surface, per_atom=True)
            j = cli_json("area", CRN, "--surface", surface)
            self.assertAlmostEqual(a["total_area_A2"], j["total_area_A2"], delta=1e-9 * j["total_area_A2"])
            self.assertEqual(len(a["atoms"]), j["atoms"])
            self.assertAlmostEqual(float(a["per_atom_A2"].sum()), a["total_area_A2"], delta=1e-9 * a["total_area_A2"])
        self.assertGreater(ocular.area(CRN, surface="ses")["volume_A3"], 0)
        self.assertIsNone(ocular.area(CRN)["volume_A3"])

    def test_md_frame_coordinates(self):
        s = ocular.load_structure(CRN)
        moved = s.with_positions(s.positions + np.array([1e4, -3e3, 7.5]))
        a0, a1 = ocular.area(s)["total_area_A2"], ocular.area(moved)["total_area_A2"]
        self.assertAlmostEqual(a0, a1, delta=1e-9 * a0)  # a rigid move changes nothing
        squeezed = s.with_positions(s.positions * 0.9)
        self.assertNotAlmostEqual(ocular.area(squeezed)["total_area_A2"], a0, delta=1.0)
        with self.assertRaises(ValueError):
            s.with_positions(np.zeros((3, 3)))
        bad = s.positions.copy()
        bad[5, 1] = np.nan
        with self.assertRaises(ValueError):
            s.with_positions(bad)


class RenderTest(unittest.TestCase):
    def test_planes_and_determinism(self):
        s = ocular.load_structure(UBQ)
        f = ocular.render(s, size=(64, 48), spp=2, seed=3)
        self.assertEqual((f.width, f.height), (64, 48))
        self.assertEqual(f.rgba.shape, (48, 64, 4))
        self.assertEqual(f.normal.shape, (48, 64, 3))
        self.assertEqual(f.atom_id.dtype, np.int32)
        hit = f.atom_id >= 0
        self.assertGreater(hit.mean(), 0.2)
        self.assertTrue(np.isinf(f.z[~hit]).all())
        self.assertTrue((f.atom_id[hit] < 602).all())  # waters left out by default
        self.assertTrue(np.isfinite(f.rgba).all())
        g = ocular.render(s, size=(64, 48), spp=2, seed=3)
        np.testing.assert_array_equal(f.rgba, g.rgba)
        with self.assertRaises(ValueError):
            ocular.render(s, selection="resid 1000", size=(8, 8), spp=1)
        with self.assertRaises(ValueError):
            ocular.render(s, backend="vulkan")

    def test_save_writes_what_the_command_line_reads(self):
        f = ocular.render(CRN, size=(32, 24), spp=1, color="skyblue")
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "crn.exr")
            f.save(path)
            self.assertTrue(os.path.getsize(path) > 0 and os.path.getsize(os.path.join(d, "crn.png")) > 0)
            m = cli_json("compare", path, path)
            self.assertEqual(m["coverage_iou"], 1.0)
            self.assertEqual(m["shared_px"], int((f.atom_id >= 0).sum()))


class ExampleTest(unittest.TestCase):
    def test_example_runs(self):
        example = os.path.join(ROOT, "cli", "python", "example.py")
        with tempfile.TemporaryDirectory() as d:
            out = subprocess.run([os.environ.get("OCULAR_PYTHON", "python3"), example, UBQ, os.path.join(d, "ubq.exr")],
                                 check=True, capture_output=True, text=True).stdout
            self.assertIn("SAS", out)
            self.assertTrue(os.path.exists(os.path.join(d, "ubq.png")))


if __name__ == "__main__":
    unittest.main()
