"""The docs check itself: it accepts a correct fixture doc and reports every
problem of a broken one (a missing file, a missing link target, an unknown
option, an unknown subcommand, a missing script), each with its line."""
import os
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
BUILD = os.environ["LANDERGAIT_BUILD_DIR"]


def check(doc):
    p = subprocess.run([sys.executable, os.path.join(HERE, "check_docs.py"), "--root", ROOT, "--build", BUILD,
                        os.path.join(HERE, "fixtures", doc)], capture_output=True, text=True, timeout=300)
    return p.returncode, [l for l in p.stdout.splitlines() if not l.startswith("docs check:")]


class DocsCheck(unittest.TestCase):
    def test_a_correct_doc_passes(self):
        code, problems = check("good.md")
        self.assertEqual(problems, [])
        self.assertEqual(code, 0)

    def test_every_problem_of_a_broken_doc_is_reported(self):
        code, problems = check("bad.md")
        self.assertEqual(code, 1)
        where = "tests/docs/fixtures/bad.md"
        # The subcommands lander-gait has (other branches add some): listed in the message, study among them.
        # A command whose subcommand has --check is also run with it (study does).
        self.assertRegex(problems[2] if len(problems) > 2 else "", r"\(it has: [a-z, -]*\bstudy\b[a-z, -]*\)$")
        SUBCOMMANDS = problems[2].rsplit("(it has: ", 1)[1][:-1]
        self.assertEqual(problems, [
            f"{where}:3: 'lander-gait study data/studies/default.yaml --frobnicate --check' exits with 2: "
            "lander-gait: error: The following argument was not expected: --frobnicate (see --help)",
            f"{where}:3: 'lander-gait study' has no option '--frobnicate' (see its --help)",
            f"{where}:4: lander-gait has no subcommand 'frobnicate' (it has: {SUBCOMMANDS})",
            f"{where}:5: 'lander-gait study data/studies/no_such_study.yaml --check' exits with 2: "
            "lander-gait: error: data/studies/no_such_study.yaml: cannot open file",
            f"{where}:5: names 'data/studies/no_such_study.yaml', which is not in the repository",
            f"{where}:6: 'lander-gait study' has no option '--bogus-flag' (see its --help)",
            f"{where}:7: 'scripts/no_such_script.sh' is not in the repository",
            f"{where}:9: names 'problems/src/no_such_file.cpp', which is not in the repository",
            f"{where}:9: links to 'no_such_guide.md', which is not in the repository",
        ])


if __name__ == "__main__":
    unittest.main()
