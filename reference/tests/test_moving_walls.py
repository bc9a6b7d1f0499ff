"""The adapters' moving walls (reference/mapping.py, reference/liggghts_input.py, MODEL.md §7.8): a belt is
`shear` for both codes; a motion along the normal is a LIGGGHTS mesh plane moved by `fix move/mesh linear`,
refused by LAMMPS with the reason."""
import unittest

from harness.core import paths
from harness.core.errors import HarnessError
from harness.core.resolved_case import resolve
from reference import liggghts_input
from reference.mapping import mesh_motion, moving_wall_problem, wall_shear


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


class MovingWalls(unittest.TestCase):
    def setUp(self):
        self.approach = resolve(paths.CASES / "approaching_wall_hooke.yaml", [])
        self.belt = resolve(paths.CASES / "belt_sphere_hooke.yaml", [])

    def test_a_belt_is_shear_for_both_codes(self):
        w = self.belt.walls[0]
        self.assertEqual(wall_shear(w, "lammps"), ("x", 0.05))
        self.assertEqual(wall_shear(w, "liggghts"), ("x", 0.05))
        self.assertIsNone(mesh_motion(w))

    def test_a_normal_motion_is_a_liggghts_mesh_and_refused_by_lammps(self):
        w = self.approach.walls[0]
        self.assertEqual(mesh_motion(w), [0.0, 0.0, 0.2])
        self.assertIsNone(moving_wall_problem(self.approach, "liggghts"))
        self.assertIn("wiggle", moving_wall_problem(self.approach, "lammps"))
        with self.assertRaises(HarnessError):
            wall_shear(w, "lammps")

    def test_the_mesh_plane_is_the_wall_and_faces_its_normal(self):
        files = liggghts_input.mesh_files(self.approach)
        self.assertEqual(list(files), [liggghts_input.mesh_file(0)])
        vertices = []
        for line in files["wall_0.stl"].splitlines():
            f = line.split()
            if f[0] == "vertex":
                vertices.append([float(v) for v in f[1:]])
        self.assertEqual(len(vertices), 6)
        self.assertTrue(all(v[2] == 0.0 for v in vertices))  # in the plane z = 0 of the wall's point
        p = self.approach.particles[0].position
        xs, ys = [v[0] for v in vertices], [v[1] for v in vertices]
        self.assertTrue(min(xs) < p[0] < max(xs) and min(ys) < p[1] < max(ys))  # under the sphere
        for t in (vertices[0:3], vertices[3:6]):  # each facet counter-clockwise seen from +z (the normal)
            n = cross([t[1][k] - t[0][k] for k in range(3)], [t[2][k] - t[0][k] for k in range(3)])
            self.assertGreater(n[2], 0.0)
        self.assertEqual(liggghts_input.mesh_files(self.belt), {})


if __name__ == "__main__":
    unittest.main()
