"""The gait-cycle bindings against the C++ results (reference_values cycle
GAIT), and the exact gradient against central differences."""
import json
import os
import subprocess
import unittest

import numpy as np

import landergait as lg

DATA = os.environ.get("LANDERGAIT_DATA_DIR", "")
CRAWL = os.path.join(DATA, "gaits", "crawl.yaml")


def reference_cycle():
    exe = os.environ["LANDERGAIT_REFERENCE_VALUES"]
    return json.loads(subprocess.run([exe, "cycle", CRAWL], check=True, capture_output=True, text=True).stdout)


class CycleMatchesCpp(unittest.TestCase):
    """Every figure of the cycle equals what C++ computes for the same gait file, to 1e-12."""

    @classmethod
    def setUpClass(cls):
        cls.lander = lg.default_lander()
        cls.gait = lg.load_gait(CRAWL, cls.lander)
        cls.cycle = lg.GaitCycleEvaluator(cls.lander, cls.gait)
        cls.result = cls.cycle.evaluate()
        cls.cpp = reference_cycle()

    def close(self, actual, expected, what):
        np.testing.assert_allclose(np.asarray(actual, dtype=float), np.asarray(expected, dtype=float),
                                   rtol=1e-12, atol=1e-12, err_msg=what)

    def test_every_metric(self):
        self.assertEqual(sorted(self.result.energy), sorted(lg.METRICS))
        for name, e in self.result.energy.items():
            c = self.cpp["energy"][name]
            with self.subTest(metric=name):
                self.assertEqual(e.metric, name)
                for key in ("total", "per_metre", "dimensionless", "per_phase", "per_leg", "per_actuator"):
                    self.close(getattr(e, key), c[key], f"{name}.{key}")
                self.assertEqual(e.per_actuator.shape, (4, 3))
                self.assertAlmostEqual(e.per_actuator.sum(), e.total, delta=1e-9 * abs(e.total))

    def test_cycle_figures(self):
        r = self.result
        for key in ("duration", "distance", "mass", "min_stability_margin"):
            self.close(getattr(r, key), self.cpp[key], key)
        self.assertEqual(len(r.phases), self.cpp["phases"])
        self.assertIsNone(r.phases[0].swing_leg)
        self.assertEqual(r.phases[1].swing_leg, self.gait.swing_order[0])

    def test_per_sample_report(self):
        s = self.result.samples
        c = self.cpp["samples"]
        n = len(c["time"])
        self.assertEqual(s["time"].shape, (n,))
        self.assertEqual(s["foot_force"].shape, (n, 4, 3))
        self.assertEqual(s["normal_force"].shape, (n, 4))
        self.assertEqual(s["actuator_force"].shape, (n, 4, 3))
        self.assertEqual(s["margins"].shape, (n, 4, len(lg.margin_names())))
        np.testing.assert_array_equal(s["stance"], np.array(c["stance"], dtype=bool))
        for key in ("time", "foot_force", "normal_force", "friction_margin", "actuator_force", "stability_margin"):
            self.close(s[key], c[key], key)
        # The swing foot carries nothing and has no contact margins.
        swing = ~s["stance"]
        self.assertTrue(swing.any())
        self.assertEqual(np.abs(s["foot_force"][swing]).max(), 0.0)
        self.assertEqual(np.abs(s["normal_force"][swing]).max(), 0.0)
        # Physics: the normal force is the foot force along the ground normal
        # (level ground: z), and the friction margin is mu F_n - |F_t|.
        stance = s["stance"]
        self.close(s["normal_force"][stance], s["foot_force"][stance][:, 2], "F_n = F . z")
        ft = np.linalg.norm(s["foot_force"][stance][:, :2], axis=1)
        self.close(s["friction_margin"][stance], 0.8 * s["normal_force"][stance] - ft, "mu F_n - |F_t| (mu = 0.8)")
        # The actuator force is the drive force plus friction.
        self.close(s["actuator_force"], s["drive_force"] + s["friction"], "f = drive + friction")

    def test_contact_flags(self):
        flags = self.result.contact_flags
        self.assertEqual(len(flags), len(self.cpp["contact_flags"]))
        for f, c in zip(flags, self.cpp["contact_flags"]):
            self.assertEqual((f.leg, f.pulling, f.slipping), (c["leg"], c["pulling"], c["slipping"]))
            self.close([f.time, f.friction_margin], [c["time"], c["friction_margin"]], "flag")

    def test_gradient_as_cpp(self):
        g = self.cycle.energy_gradient("electrical")
        c = self.cpp["gradient"]
        self.assertEqual(g.names, c["names"])
        self.assertEqual(g.names, self.gait.parameter_names)
        self.close(g.value, c["value"], "value")
        self.close(g.gradient, c["gradient"], "gradient")


class CycleGradient(unittest.TestCase):
    def test_timing_gradient_equals_central_differences(self):
        # As tests/core/gait_cycle_test.cpp: a coarse cycle, h = 1e-6 (1 + |theta|).
        lander = lg.default_lander()
        with open(CRAWL, encoding="utf-8") as f:
            text = f.read().replace("samples_per_phase: 40", "samples_per_phase: 8")
        coarse = lg.parse_gait(text, "crawl (8 samples a phase)", lander)
        self.assertEqual(coarse.samples_per_phase, 8)
        theta = coarse.parameters()
        for metric in ("electrical", "positive_work"):
            g = lg.GaitCycleEvaluator(lander, coarse).energy_gradient(metric)
            self.assertAlmostEqual(g.value, lg.GaitCycleEvaluator(lander, coarse).smoothed_energy(metric),
                                   delta=1e-9 * abs(g.value))
            scale = np.abs(g.gradient).max()
            timing = [k for k, n in enumerate(g.names) if n.startswith(("shift_duration", "swing_duration"))]
            self.assertEqual(len(timing), 8)
            for k in timing:
                h = 1e-6 * (1.0 + abs(theta[k]))
                plus, minus = theta.copy(), theta.copy()
                plus[k] += h
                minus[k] -= h
                ep = lg.GaitCycleEvaluator(lander, coarse.with_parameters(plus)).smoothed_energy(metric)
                em = lg.GaitCycleEvaluator(lander, coarse.with_parameters(minus)).smoothed_energy(metric)
                fd = (ep - em) / (2 * h)
                with self.subTest(metric=metric, parameter=g.names[k]):
                    self.assertAlmostEqual(g.gradient[k], fd, delta=1e-6 * scale + 1e-6 * abs(fd))
                    self.assertGreater(abs(g.gradient[k]), 1e-6 * scale)  # every duration matters


class CycleBadInput(unittest.TestCase):
    def test_errors(self):
        lander = lg.default_lander()
        with self.assertRaisesRegex(lg.InputError, "no_such_gait.yaml"):
            lg.load_gait("no_such_gait.yaml", lander)
        gait = lg.load_gait(CRAWL, lander)
        with self.assertRaisesRegex(lg.InputError, "expected %d" % len(gait.parameter_names)):
            gait.with_parameters(np.zeros(3))
        with self.assertRaisesRegex(lg.InputError, "unknown energy metric"):
            lg.GaitCycleEvaluator(lander, gait).energy_gradient("kinetic")
        with self.assertRaisesRegex(lg.InputError, "smoothing_scales"):
            lg.GaitCycleEvaluator(lander, gait).smoothed_energy("electrical", smoothing_scales={"speed": 1.0})


if __name__ == "__main__":
    unittest.main()
