"""Running a study from Python and reading its records back; the records'
energies equal the evaluator's at the same via points."""
import os
import tempfile
import unittest

import numpy as np

import landergait as lg

STUDY = """
name: python_quick
lander: embedded
problem:
  type: swing_via_points
  leg: 2
  via_points: 3
  duration: 100
  step_length: 0.1
  samples: 60
  limit_samples: 10
energy:
  metric: positive_work
solvers:
  - name: nlopt:slsqp
    max_evaluations: 60
seed: 1
jobs: 1
"""


class StudyTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(dir=os.environ.get("LANDERGAIT_TEST_WORK_DIR"))
        path = os.path.join(cls.work, "quick.yaml")
        with open(path, "w", encoding="utf-8") as f:
            f.write(STUDY)
        cls.study = lg.load_study(path)
        lg.check_study(cls.study)
        cls.out = os.path.join(cls.work, "results")
        cls.lines = []
        cls.result = lg.run_study(cls.study, cls.out, progress=cls.lines.append)
        cls.records = lg.read_runs(cls.out)

    def test_study_fields(self):
        self.assertEqual(self.study.name, "python_quick")
        self.assertEqual(self.study.leg, 2)  # the file's leg 2: 1..4 everywhere
        self.assertEqual(self.study.samples, 60)
        self.assertEqual(self.study.metric, "positive_work")
        self.assertEqual(self.study.solvers, ["nlopt:slsqp"])

    def test_run_and_records(self):
        self.assertFalse(self.result["interrupted"])
        self.assertEqual(self.result["runs_finished"], 1)
        self.assertIn("runs.json", self.result["files"])
        self.assertTrue(self.lines)
        self.assertEqual(len(self.records["runs"]), 1)
        self.assertTrue(self.records["complete"])

    def test_paper_reference_equals_the_evaluator(self):
        paper = self.records["reference_runs"][0]
        ev = lg.LegEnergyEvaluator(self.study.lander, self.study.leg, metric="positive_work", smoothing_scales=self.study.smoothing)
        r = ev.evaluate(self.study.path(np.array(paper["x"])), samples=60)
        self.assertAlmostEqual(r.total, paper["objective"], delta=1e-12 * paper["objective"])
        self.assertAlmostEqual(r.total_exact, paper["exact_energy"], delta=1e-12 * paper["exact_energy"])
        # The paper's via points are the paper's: 20, 40, 80 s; 20, 50, 20 mm.
        path = self.study.path(np.array(paper["x"]))
        np.testing.assert_allclose([v.time for v in path.via_points], [20, 40, 80], rtol=1e-12)
        np.testing.assert_allclose([v.height for v in path.via_points], [0.02, 0.05, 0.02], rtol=1e-12)

    def test_best_run_equals_the_evaluator(self):
        best = lg.best_run(self.records)
        self.assertIsNotNone(best)
        rec = best["record"]
        ev = lg.LegEnergyEvaluator(self.study.lander, self.study.leg, metric="positive_work", smoothing_scales=self.study.smoothing)
        r = ev.evaluate(self.study.path(np.array(rec["best_x"])), samples=60)
        self.assertAlmostEqual(r.total, rec["best_objective"], delta=1e-12 * rec["best_objective"])
        self.assertLess(rec["best_objective"], self.records["reference_runs"][0]["objective"])

    def test_errors(self):
        with self.assertRaisesRegex(lg.InputError, "x has 2 entries"):
            self.study.path(np.zeros(2))
        with self.assertRaisesRegex(lg.InputError, "runs.json: cannot open file"):
            lg.read_runs(self.work + "/nowhere")
        with self.assertRaisesRegex(lg.InputError, "solvers"):
            lg.check_study(lg.parse_study(STUDY.replace("nlopt:slsqp", "nlopt:nonsense"), "bad.yaml"))


if __name__ == "__main__":
    unittest.main()
