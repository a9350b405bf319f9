#!/usr/bin/env python3
"""The docs check (docs/development.md, "The docs check"): every command shown
in a Markdown file's code blocks parses, and every repository file it names
exists.

- Commands: a code-block line whose program is lander-gait, a program of the
  build tree (build*/examples/..., build*/benchmarks/..., build*/tests/...),
  a repository script (scripts/*.sh, examples/python/*.py) or cmake. The
  program must exist (built, or a script in the repository); its subcommand
  and every option it is given must appear in its `--help` (which must exit
  with 0), and every repository path among its arguments must exist. A
  synopsis line (with [optional], a|b or PLACEHOLDER arguments) has its
  options checked only.
- Files: every path beginning with a source folder of the repository (core/,
  docs/, data/, tests/, ...) in a code block or an inline code span, and
  every relative Markdown link, must exist (globs and <placeholders> match
  any name).

Usage: check_docs.py --root REPO --build BUILD [FILE.md ...]
(default: README.md, docs/*.md, benchmarks/README.md, examples/*/README.md).
Prints one line per problem, "file:line: what is wrong", and exits with 1 if
there is any.
"""
import argparse
import glob
import os
import re
import shlex
import subprocess
import sys

# Top-level folders of the repository's sources: a path starting with one of
# these names a file that must exist. Build and results folders are not here.
SOURCE_DIRS = ("core", "optim", "problems", "fitting", "tests", "examples", "scripts", "data", "docs",
               "benchmarks", "python", "fuzz", "cmake")
# Options whose value is a file the command writes (not checked for existence).
OUTPUT_OPTIONS = {"-o", "--output", "--out", "-B", "--build"}
# Programs that only prefix another command.
PREFIXES = {"nice", "mpirun", "env", "time", "sudo"}
PREFIX_OPTIONS_WITH_VALUE = {"-n", "-np"}
HELP_TIMEOUT_S = 30
# Words the docs use for "any name" in a path (fuzz/NAME_fuzzer.cpp).
PLACEHOLDERS = ("NAME", "FILE", "DIR", "SUITE")


class Checker:
    def __init__(self, root, build, python, verbose=False):
        self.python = python
        self.verbose = verbose
        self.root = os.path.abspath(root)
        self.build = os.path.abspath(build)
        self.problems = []
        self.help_cache = {}
        self.commands = 0
        self.paths = 0
        self.written = set()  # output folders of the file's earlier commands

    def fail(self, where, what):
        self.problems.append(f"{where}: {what}")

    # ---- files ------------------------------------------------------------------
    def repo_path_exists(self, path, base=None):
        """A repository path (globs and <placeholders> match anything)."""
        path = re.sub(r"<[^>]*>", "*", path)
        path = re.sub(r"(?<![A-Za-z])(%s)(?![A-Za-z])" % "|".join(PLACEHOLDERS), "*", path)
        full = os.path.join(base or self.root, path)
        return bool(glob.glob(full)) or os.path.exists(full)

    def check_path_token(self, token, where):
        token = token.strip("`'\",;()")
        token = re.sub(r":\d+(-\d+)?$", "", token)  # file.cpp:27 or :18-33
        token = re.sub(r"[.:]$", "", token)
        if not re.match(r"^(%s)/[\w.*<>/@+-]*$" % "|".join(SOURCE_DIRS), token):
            return
        self.paths += 1
        if not self.repo_path_exists(token):
            self.fail(where, f"names '{token}', which is not in the repository")

    # ---- commands ---------------------------------------------------------------
    def program(self, word):
        """(kind, executable or script path) for a command's first word, or None."""
        if word in ("lander-gait",) or re.match(r"^(\./)?build[\w-]*/problems/lander-gait$", word):
            return "built", os.path.join(self.build, "problems", "lander-gait")
        m = re.match(r"^(\./)?build[\w-]*/(.+)$", word)
        if m:
            return "built", os.path.join(self.build, m.group(2))
        if re.match(r"^(scripts|examples|tests)/[\w./-]+\.(sh|py)$", word):
            return "script", os.path.join(self.root, word)
        if word == "cmake":
            return "cmake", None
        return None

    def help_options(self, argv, where):
        """Options and words listed by `argv --help`; None when it does not run."""
        key = tuple(argv)
        if key not in self.help_cache:
            env = dict(os.environ, PYTHONPATH=os.path.join(self.build, "python"))
            try:
                p = subprocess.run(list(argv) + ["--help"], capture_output=True, text=True, timeout=HELP_TIMEOUT_S,
                                   env=env, cwd=self.root)
                text = p.stdout + p.stderr
                self.help_cache[key] = (p.returncode, text)
            except subprocess.TimeoutExpired:
                self.help_cache[key] = (None, "")
            except OSError as e:
                self.help_cache[key] = (-1, str(e))
        code, text = self.help_cache[key]
        shown = " ".join(os.path.relpath(a, self.root) if os.path.isabs(a) else a for a in argv)
        if code is None:
            self.fail(where, f"'{shown} --help' did not end within {HELP_TIMEOUT_S} s (it should print usage and exit)")
            return None
        if code != 0:
            self.fail(where, f"'{shown} --help' exits with {code}: {text.strip().splitlines()[-1] if text.strip() else ''}")
            return None
        return text

    @staticmethod
    def options_in(help_text):
        return set(re.findall(r"(?<![\w-])(--?[A-Za-z][\w-]*)", help_text))

    @staticmethod
    def subcommands_in(help_text):
        m = re.search(r"^Subcommands:\n((?:[ \t]+\S.*\n?)+)", help_text, re.M)
        return {line.split()[0] for line in m.group(1).splitlines()} if m else set()

    def check_commands(self, code, where):
        """Each command of a shell line (split at &&, ||, ;, |); False for a line that is no command."""
        if not any(self.program(w) or w in PREFIXES or w in ("bash", "python3") or w.endswith("/python3")
                   for w in code.split()[:1] + [w for w in code.split() if "=" not in w][:1]):
            return False  # not a command line (a tree, C++ code)
        lexer = shlex.shlex(code, posix=True, punctuation_chars=";&")
        lexer.whitespace_split = True
        lexer.commenters = "#"
        try:
            tokens = list(lexer)
        except ValueError as e:
            self.fail(where, f"cannot split the command: {e}")
            return True
        command = []
        for t in tokens + [";"]:
            if t and set(t) <= set(";&|"):  # ;, &&, ||, and a pipe standing alone
                if command:
                    self.check_command(command, where)
                command = []
            else:
                command.append(t)
        return True

    def check_command(self, words, where):
        line = " ".join(words)
        synopsis = bool(re.search(r"\[|\||\.\.\.|\b[A-Z][A-Z_]{1,}\b", line))
        while words and re.match(r"^[A-Z_][A-Z0-9_]*=", words[0]):  # VAR=value prefixes
            words.pop(0)
        if words and words[0] == "bash" and len(words) > 1:
            words.pop(0)
        while words and os.path.basename(words[0]) in PREFIXES:
            words.pop(0)
            while words and words[0].startswith("-"):
                opt = words.pop(0)
                if opt in PREFIX_OPTIONS_WITH_VALUE and words:
                    words.pop(0)
        if words and os.path.basename(words[0]).startswith("python3"):
            words.pop(0)
            if not words or words[0] == "-c" or words[0] == "-m":
                return
        if not words:
            return
        prog = self.program(words[0])
        if prog is None:
            return
        kind, path = prog
        self.commands += 1
        if self.verbose:
            print(f"{where}: {'synopsis' if synopsis else 'command'}: {line}")
        args = words[1:]
        if kind == "cmake":
            targets = False
            for i, a in enumerate(args):
                if a == "-S" and i + 1 < len(args) and not self.repo_path_exists(args[i + 1]):
                    self.fail(where, f"cmake -S '{args[i + 1]}': no such folder in the repository")
                if a.startswith("-"):
                    targets = a == "--target"
                elif targets and not self.built_elsewhere(a):
                    self.fail(where, f"cmake --target '{a}': no such target in any CMakeLists")
            return
        if kind == "script":
            if not os.path.exists(path):
                self.fail(where, f"'{words[0]}' is not in the repository")
                return
            if not path.endswith(".py"):
                return  # shell scripts do the work when run: existence only
            argv = [self.python, path]
        else:
            if not os.path.exists(path):
                name = os.path.basename(path)
                if self.built_elsewhere(name):
                    return  # a target of another build (fuzzers, a Debug tree): not in this build
                self.fail(where, f"'{words[0]}': no program '{name}' in the build or any CMakeLists")
                return
            argv = [path]
        help_text = self.help_options(argv, where)
        if help_text is None:
            return
        # lander-gait SUBCOMMAND: its own --help lists its options.
        command_argv = argv
        name = os.path.basename(path)
        if os.path.basename(path) == "lander-gait" and args and not args[0].startswith("-"):
            sub = args[0]
            if not re.match(r"^[a-z][a-z-]*$", sub):
                return  # "lander-gait 0.1.0 (commit ...)": output shown in a block, not a command
            if sub not in self.subcommands_in(help_text):
                self.fail(where, f"lander-gait has no subcommand '{sub}' (it has: {', '.join(sorted(self.subcommands_in(help_text)))})")
                return
            command_argv = argv + [sub]
            name += " " + sub
            help_text = self.help_options(command_argv, where)
            if help_text is None:
                return
            args = args[1:]
        known = self.options_in(help_text)
        # Inputs an earlier command of the same file writes (friction_rig -o rig, then --data rig/...)
        # do not exist here: such a command is parsed only.
        made_earlier = any(a.rstrip("/") in self.written or a.split("/", 1)[0] in self.written for a in args)
        outputs = [args[i + 1].rstrip("/") for i, a in enumerate(args[:-1]) if a in OUTPUT_OPTIONS]
        if not synopsis and "--check" in known and os.path.basename(path) == "lander-gait" and not made_earlier:
            self.check_runs(command_argv + args + ["--check"], where)
        self.written.update(outputs)
        previous = ""
        for a in args:
            for alternative in re.split(r"[|\[\]]", a) if synopsis else [a]:
                opt = alternative.split("=", 1)[0]
                if re.match(r"^--?[A-Za-z]", opt) and opt not in known:
                    self.fail(where, f"'{name}' has no option '{opt}' (see its --help)")
            if not synopsis and previous not in OUTPUT_OPTIONS:
                self.check_path_token(a, where)
            previous = a.split("=", 1)[0]

    def check_runs(self, argv, where):
        """A command's own parse-only mode must accept it."""
        p = subprocess.run(argv, capture_output=True, text=True, timeout=HELP_TIMEOUT_S, cwd=self.root)
        if p.returncode != 0:
            shown = " ".join([os.path.basename(argv[0])] + argv[1:])
            self.fail(where, f"'{shown}' exits with {p.returncode}: {(p.stdout + p.stderr).strip()[-300:]}")

    def built_elsewhere(self, name):
        """Whether some CMake file of the repository defines a program called `name`."""
        stem = re.sub(r"_fuzzer$", "", name)
        for cm in glob.glob(os.path.join(self.root, "**", "CMakeLists.txt"), recursive=True) + \
                glob.glob(os.path.join(self.root, "cmake", "*.cmake")):
            if "/build" in os.path.relpath(cm, self.root).split(os.sep)[0]:
                continue
            text = open(cm, encoding="utf-8").read()
            if re.search(r"\b(%s|%s)\b" % (re.escape(name), re.escape(stem)), text):
                return True
        return False

    # ---- Markdown -------------------------------------------------------------------
    def check_file(self, md):
        rel = os.path.relpath(md, self.root)
        self.written = set()
        lines = open(md, encoding="utf-8").read().split("\n")
        in_fence = False
        pending = ""
        previous_blank = True
        in_indented = False
        for n, raw in enumerate(lines, 1):
            where = f"{rel}:{n}"
            if raw.lstrip().startswith("```"):
                in_fence = not in_fence
                continue
            indented = raw.startswith("    ") and (previous_blank or in_indented) and not raw.lstrip().startswith(("-", "*", "|"))
            in_indented = indented or (in_indented and not raw.strip())
            previous_blank = not raw.strip()
            if in_fence or indented:
                code = raw.strip()
                if code.endswith("\\"):
                    pending += code[:-1] + " "
                    continue
                code = pending + code
                pending = ""
                if not self.check_commands(code, where):  # a command checks its own paths
                    for token in code.split():
                        self.check_path_token(token, where)
                continue
            pending = ""
            for span in re.findall(r"`([^`]+)`", raw):
                for token in span.split():
                    self.check_path_token(token, where)
            for target in re.findall(r"\]\(([^)\s]+)\)", raw):
                if re.match(r"^(https?:|mailto:|#)", target):
                    continue
                target = target.split("#", 1)[0]
                self.paths += 1
                if not self.repo_path_exists(target, os.path.dirname(md)):
                    self.fail(where, f"links to '{target}', which is not in the repository")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", required=True, help="the repository")
    ap.add_argument("--build", required=True, help="the build tree (programs are looked up in it)")
    ap.add_argument("--python", default=sys.executable, help="the interpreter for the docs' Python scripts")
    ap.add_argument("--verbose", action="store_true", help="print every command checked")
    ap.add_argument("files", nargs="*", help="Markdown files (default: the repository's docs)")
    a = ap.parse_args()
    files = a.files or sorted([os.path.join(a.root, "README.md")] + glob.glob(os.path.join(a.root, "docs", "*.md")) +
                              glob.glob(os.path.join(a.root, "benchmarks", "README.md")) +
                              glob.glob(os.path.join(a.root, "examples", "*", "README.md")))
    c = Checker(a.root, a.build, a.python, a.verbose)
    for f in files:
        c.check_file(os.path.abspath(f))
    for p in c.problems:
        print(p)
    print(f"docs check: {len(files)} files, {c.commands} commands, {c.paths} paths, {len(c.problems)} problems")
    return 1 if c.problems else 0


if __name__ == "__main__":
    sys.exit(main())
