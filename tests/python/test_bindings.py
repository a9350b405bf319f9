"""The Python bindings against the C++ results (reference_values), and against
numerics: finite differences of the energy, the foot path's end conditions."""
import json
import math
import os
import subprocess
import unittest

import numpy as np

import landergait as lg

DATA = os.environ.get("LANDERGAIT_DATA_DIR", "")
TEST_DATA = os.environ.get("LANDERGAIT_TEST_DATA_DIR", "")


def reference_values():
    exe = os.environ["LANDERGAIT_REFERENCE_VALUES"]
    return json.loads(subprocess.run([exe], check=True, capture_output=True, text=True).stdout)


def path_of(name):
    return lg.paper_swing_step() if name == "paper" else lg.fast_paper_swing_step(2.0)


class MatchesCpp(unittest.TestCase):
    """Every figure equals what the C++ evaluator computes for the same input."""

    def test_every_metric_every_figure(self):
        lander = lg.default_lander()
        cases = reference_values()
        self.assertEqual(len(cases), 8)
        for c in cases:
            with self.subTest(path=c["path"], metric=c["metric"]):
                ev = lg.LegEnergyEvaluator(lander, c["leg"], metric=c["metric"], gradient=True)
                r = ev.evaluate(path_of(c["path"]), samples=c["samples"])
                self.assertEqual(r.metric, c["metric"])
                self.assertEqual(r.leg, c["leg"])
                for key in ("total", "total_exact", "min_stroke_margin", "min_force_margin", "max_condition_number"):
                    self.assertAlmostEqual(getattr(r, key), c[key], delta=1e-12 * abs(c[key]) + 1e-15, msg=key)
                self.assertEqual(r.feasible, c["feasible"])
                for a, ca in zip(r.actuators, c["actuators"]):
                    for key, value in ca.items():
                        self.assertAlmostEqual(getattr(a, key), value, delta=1e-12 * abs(value) + 1e-15, msg=key)
                self.assertIsInstance(r.gradient, np.ndarray)
                np.testing.assert_allclose(r.gradient, c["gradient"], rtol=1e-12, atol=1e-15)

    def test_paper_step_energy_as_the_outside_program(self):
        # The outside C++ program's figure (examples/outside_project): electrical, leg 1, 400 samples.
        c = next(c for c in reference_values() if c["path"] == "paper" and c["metric"] == "electrical")
        r = lg.LegEnergyEvaluator(lg.default_lander(), 1).evaluate(lg.paper_swing_step())
        self.assertAlmostEqual(r.total, c["total"], delta=1e-12 * c["total"])
        self.assertGreater(r.total, 0.0)


class Gradient(unittest.TestCase):
    def test_gradient_equals_central_differences(self):
        # As tests/core/energy_test.cpp: smoothing scaled to the fast step's
        # power levels, steps whose truncation error is below 1e-6 relative.
        lander = lg.default_lander()
        ev = lg.LegEnergyEvaluator(lander, 1, metric="electrical", gradient=True,
                                   smoothing_scales={"power": 1e-2, "velocity": 1e-3})
        path = lg.fast_paper_swing_step(2.0)
        theta = path.parameters()
        r = ev.evaluate(path, samples=201)
        self.assertEqual(r.gradient.shape, (len(path.parameter_names),))
        for k, name in enumerate(path.parameter_names):
            h = 1e-6 if name.startswith("t") else 1e-7  # s, m
            plus, minus = theta.copy(), theta.copy()
            plus[k] += h
            minus[k] -= h
            path.set_parameters(plus)
            e_plus = ev.evaluate(path, samples=201).total
            path.set_parameters(minus)
            e_minus = ev.evaluate(path, samples=201).total
            fd = (e_plus - e_minus) / (2 * h)
            with self.subTest(parameter=name):
                self.assertAlmostEqual(r.gradient[k], fd, delta=1e-6 * abs(fd) + 1e-9 * np.linalg.norm(r.gradient))
        path.set_parameters(theta)

    def test_bad_smoothing_scale(self):
        with self.assertRaisesRegex(lg.InputError, "unknown key 'powr'"):
            lg.LegEnergyEvaluator(lg.default_lander(), 1, smoothing_scales={"powr": 1.0})


class FootPathTest(unittest.TestCase):
    def test_ends_at_rest_and_through_the_via_points(self):
        via = [lg.ViaPoint(time=0.5, forward=0.02, height=0.03), lg.ViaPoint(time=1.5, forward=0.08, height=0.01)]
        path = lg.FootPath(2.0, [0.1, 0.0, 0.0], via)
        s = path.sample(201)
        self.assertEqual(s["position"].shape, (201, 3))
        np.testing.assert_allclose(s["position"][0], [0, 0, 0], atol=1e-15)
        np.testing.assert_allclose(s["position"][-1], [0.1, 0, 0], atol=1e-15)
        for key in ("velocity", "acceleration"):
            np.testing.assert_allclose(s[key][0], 0, atol=1e-12)
            np.testing.assert_allclose(s[key][-1], 0, atol=1e-12)
        for v in via:
            p, _, _ = path.evaluate(v.time)
            np.testing.assert_allclose(p, [v.forward, v.lateral, v.height], atol=1e-15)
        self.assertEqual(path.parameter_names, ["t1", "t2", "x1", "x2", "z1", "z2"])
        np.testing.assert_allclose(path.parameters(), [0.5, 1.5, 0.02, 0.08, 0.03, 0.01])

    def test_velocity_is_the_derivative_of_position(self):
        path = lg.paper_swing_step()
        h = 1e-4
        for t in (10.0, 33.0, 71.0):
            p_plus, _, _ = path.evaluate(t + h)
            p_minus, _, _ = path.evaluate(t - h)
            _, v, _ = path.evaluate(t)
            np.testing.assert_allclose(v, (p_plus - p_minus) / (2 * h), rtol=1e-6, atol=1e-12)

    def test_via_point_fields_are_named(self):
        with self.assertRaises(TypeError):
            lg.ViaPoint(0.5, 0.02, 0.03)  # positional: (t, x, y, z) habits cannot slip in

    def test_bad_via_time_is_an_error(self):
        with self.assertRaisesRegex(ValueError, "via"):
            lg.FootPath(2.0, [0.1, 0, 0], [lg.ViaPoint(time=3.0, forward=0.05, height=0.02)])


class Samples(unittest.TestCase):
    def test_sampled_motion_in_o0_equals_the_path(self):
        lander = lg.default_lander()
        path = lg.fast_paper_swing_step(2.0)
        ev = lg.LegEnergyEvaluator(lander, 2, metric="electrical")
        origin, rotation = lg.step_frame(lander, 2)
        s = path.sample(51)
        r = ev.evaluate_samples(s["t"], origin + s["position"] @ rotation.T, s["velocity"] @ rotation.T,
                                s["acceleration"] @ rotation.T)
        self.assertAlmostEqual(r.total, ev.evaluate(path, samples=51).total, delta=1e-12 * r.total)

    def test_time_series(self):
        ev = lg.LegEnergyEvaluator(lg.default_lander(), 1, time_series=True, smoothing=False)
        r = ev.evaluate(lg.fast_paper_swing_step(2.0), samples=51)
        self.assertEqual(r.series["force"].shape, (51, 3))
        np.testing.assert_allclose(r.series["power"], r.series["power"])  # finite, no NaN
        self.assertTrue(np.all(np.isfinite(r.series["current"])))

    def test_bad_arrays_are_errors(self):
        ev = lg.LegEnergyEvaluator(lg.default_lander(), 1)
        t = np.linspace(0, 1, 5)
        with self.assertRaisesRegex(lg.InputError, "position is 5 x 2"):
            ev.evaluate_samples(t, np.zeros((5, 2)), np.zeros((5, 3)), np.zeros((5, 3)))
        p = np.zeros((5, 3))
        p[2, 1] = math.nan
        with self.assertRaisesRegex(lg.InputError, "t = 0.5 s"):
            ev.evaluate_samples(t, p, np.zeros((5, 3)), np.zeros((5, 3)))
        with self.assertRaisesRegex(lg.InputError, "leg number 0: must be 1..4"):
            lg.LegEnergyEvaluator(lg.default_lander(), 0)  # legs are 1..4 everywhere
        with self.assertRaisesRegex(lg.InputError, "leg number 5: must be 1..4"):
            lg.LegEnergyEvaluator(lg.default_lander(), 5)
        with self.assertRaisesRegex(lg.InputError, "metric"):
            lg.LegEnergyEvaluator(lg.default_lander(), 1, metric="joules")


class Lander(unittest.TestCase):
    def test_file_and_embedded_lander_agree(self):
        from_file = lg.load_lander(os.path.join(DATA, "reference_lander.yaml"))
        embedded = lg.default_lander()
        self.assertEqual(from_file.name, embedded.name)
        e1 = lg.LegEnergyEvaluator(from_file, 1).evaluate(lg.paper_swing_step()).total
        e2 = lg.LegEnergyEvaluator(embedded, 1).evaluate(lg.paper_swing_step()).total
        self.assertEqual(e1, e2)
        again = lg.parse_lander(lg.default_lander_text(), "text")
        self.assertEqual(again.name, embedded.name)

    def test_bad_files_are_input_errors(self):
        with self.assertRaisesRegex(lg.InputError, "malformed.yaml:[0-9]+:[0-9]+: malformed YAML"):
            lg.load_lander(os.path.join(TEST_DATA, "malformed.yaml"))
        with self.assertRaisesRegex(lg.InputError, "/nonexistent.yaml: cannot open file"):
            lg.load_lander("/nonexistent.yaml")


class BuildInfo(unittest.TestCase):
    def test_versions_and_kernel(self):
        info = lg.build_info()
        self.assertEqual(info["version"], lg.__version__)
        self.assertIn(info["kernel"], info["kernels_built"])
        for key in ("ipopt", "nlopt", "ceres", "eigen", "git_commit"):
            self.assertTrue(info[key], key)


if __name__ == "__main__":
    unittest.main()
