#!/usr/bin/env python3
"""Every example in README.md and docs/ runs, or says visibly why it does not.

  docs_examples.py --source SRC --build BUILD [FILE.md ...]

Without files, every README.md and docs/**/*.md of SRC is read, so a new page
is picked up as soon as it exists. The rules (docs/architecture.md, "Examples
that run"):

- Every fenced block names its language. ```sh, ```bash and ```shell blocks
  are run; ```console blocks too, where a line starting with "$ " is a command
  and the other lines are output that must appear in what it prints (its
  stdout and stderr; its exit status is not checked, as the output may show
  an error on purpose; an expected line ending in "..." is matched up to
  there, for a line abridged on the page); ```yaml
  blocks are checked with the program (below); ```json blocks must parse.
  Any other language (text, csv, cpp, cmake, ...) is shown, not run.
- A block that cannot run here is preceded by a visible line
      *no-run: the reason*
  (the nearest non-blank line above the fence), and is listed as skipped
  with its reason. A no-run line with no block after it is an error.
- Commands run as written, with bash -e -o pipefail, from the root of a
  fresh copy of the repository (SRC without its build folders, out/ and
  .git) whose build/ holds links to BUILD's contents and whose out/ is empty,
  as after tools/setup.sh, with build/bin first on PATH: `monocle ...` and `build/bin/monocle ...` are the same program, and
  paths like config/ontology.yaml or tests/data/sample/ are the repository's.
  The copy's parent holds a link `shared` to SRC/../shared when that exists
  (the clips CI has beside the clone). `/tmp` in a command, or in the output
  a console block expects, means a temporary folder of the run's own. HOME
  and XDG_DATA_HOME are the run's own too, so no user plugin folder leaks in.
- One copy per page: the blocks of a page run in order, each in a shell of
  its own starting at the root, so a later block may use what an earlier one
  made, as a reader following the page would.
- A ```yaml block is, by its top-level keys: an ontology (version, host,
  camera, danger, agents; a fragment is merged into config/ontology.yaml)
  checked with `monocle check`; a confidence calibration file (format,
  fitted_on, agents) checked as the shipped ontology's calibration with
  `monocle check`; an evaluation manifest (clips, include) loaded by
  `monocle eval` (every key and include checked, no clip run: the clips a
  page shows need not exist); anything else fails.

Every problem is reported as FILE:LINE: what, with the program's output; the
exit code is 1 when there was one.
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

RUN_LANGUAGES = {"sh", "bash", "shell"}
NO_RUN = re.compile(r"^\*no-run: (.+)\*\s*$")
FENCE = re.compile(r"^(\s*)(```+)(.*)$")
BLOCK_TIMEOUT_S = 300
ONTOLOGY_KEYS = {"version", "host", "camera", "danger", "agents"}
CALIBRATION_KEYS = {"format", "command", "fitted_on", "fused_bias", "agents"}
MANIFEST_KEYS = {"clips", "include"}


class Block:
    def __init__(self, path, line, language, text, no_run):
        self.path, self.line, self.language, self.text, self.no_run = (
            path, line, language, text, no_run)

    def where(self, source):
        return f"{self.path.relative_to(source)}:{self.line}"


def read_blocks(path, problems, source):
    """The fenced blocks of one page, with their no-run reasons."""
    lines = path.read_text(encoding="utf-8").splitlines()
    blocks = []
    pending_no_run = None  # (line, reason) of a no-run line not yet used
    i = 0
    while i < len(lines):
        match = FENCE.match(lines[i])
        if not match:
            if NO_RUN.match(lines[i].strip()):
                if pending_no_run:
                    problems.append(f"{path.relative_to(source)}:{pending_no_run[0]}: "
                                    "a no-run line with no fenced block right after it")
                pending_no_run = (i + 1, NO_RUN.match(lines[i].strip()).group(1))
            elif lines[i].strip() and pending_no_run:
                problems.append(f"{path.relative_to(source)}:{pending_no_run[0]}: "
                                "a no-run line with no fenced block right after it")
                pending_no_run = None
            i += 1
            continue
        indent, fence, language = match.group(1), match.group(2), match.group(3).strip()
        start = i + 1
        body = []
        i += 1
        while i < len(lines) and not (lines[i].strip().startswith(fence)
                                      and lines[i].strip().strip("`") == ""):
            body.append(lines[i][len(indent):] if lines[i].startswith(indent) else lines[i])
            i += 1
        if i == len(lines):
            problems.append(f"{path.relative_to(source)}:{start}: a fenced block that never ends")
        i += 1
        if not language:
            problems.append(f"{path.relative_to(source)}:{start}: a fenced block without a "
                            "language: name it (```sh to run, ```yaml to check, ```text for "
                            "output and diagrams, ...)")
        blocks.append(Block(path, start, language.split()[0] if language else "",
                            "\n".join(body) + "\n", pending_no_run[1] if pending_no_run else None))
        pending_no_run = None
    if pending_no_run:
        problems.append(f"{path.relative_to(source)}:{pending_no_run[0]}: "
                        "a no-run line with no fenced block right after it")
    return blocks


class Sandbox:
    """A fresh copy of the repository root for one page (the rules above)."""

    def __init__(self, source, build):
        self.top = Path(tempfile.mkdtemp(prefix="monocle-docs-"))
        self.root = self.top / "repo"
        self.tmp = self.top / "tmp"
        self.home = self.top / "home"

        def skipped(folder, names):
            if Path(folder) != source:
                return []
            return [n for n in names if n.startswith("build") or n in (".git", "out")]

        shutil.copytree(source, self.root, ignore=skipped, symlinks=True)
        (self.root / "build").mkdir()
        (self.root / "out").mkdir()  # as tools/setup.sh leaves it
        for entry in build.iterdir():
            (self.root / "build" / entry.name).symlink_to(entry)
        shared = source.parent / "shared"
        if shared.exists():
            (self.top / "shared").symlink_to(shared.resolve())
        self.tmp.mkdir()
        (self.home / ".local" / "share").mkdir(parents=True)
        self.env = dict(os.environ)
        self.env.update({
            "PATH": f"{self.root / 'build' / 'bin'}:{os.environ.get('PATH', '/usr/bin:/bin')}",
            "HOME": str(self.home),
            "XDG_DATA_HOME": str(self.home / ".local" / "share"),
            "MONOCLE_PLUGIN_PATH": "",
            "TMPDIR": str(self.tmp),
        })

    def localise(self, text):
        """/tmp in a command means the run's own temporary folder."""
        return re.sub(r"(?<![\w./-])/tmp(?=/|\b)", str(self.tmp), text)

    def run(self, script, cwd=None):
        started = time.monotonic()
        try:
            done = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", script],
                                  cwd=cwd or self.root, env=self.env, stdin=subprocess.DEVNULL,
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                  timeout=BLOCK_TIMEOUT_S, text=True, errors="replace")
            return done.returncode, done.stdout, time.monotonic() - started
        except subprocess.TimeoutExpired as expired:
            output = expired.stdout or ""
            if isinstance(output, bytes):
                output = output.decode(errors="replace")
            return None, output, time.monotonic() - started

    def remove(self):
        shutil.rmtree(self.top, ignore_errors=True)


def tail(output, lines=25):
    kept = output.rstrip().splitlines()[-lines:]
    return "\n".join("    | " + line for line in kept)


def run_commands(block, sandbox):
    code, output, seconds = sandbox.run(sandbox.localise(block.text))
    if code is None:
        return f"did not finish in {BLOCK_TIMEOUT_S} s\n{tail(output)}", seconds
    if code != 0:
        return f"exited {code}\n{tail(output)}", seconds
    return None, seconds


def run_console(block, sandbox):
    """$ lines are commands; the lines after one must appear in its output."""
    steps = []  # [command, expected lines]
    continued = False
    for line in block.text.splitlines():
        if continued:
            steps[-1][0] += "\n" + line
        elif line.startswith("$ "):
            steps.append([line[2:], []])
        elif line.strip() and steps:
            steps[-1][1].append(line.strip())
        continued = line.endswith("\\") and bool(steps)
    if not steps:
        return "a console block with no '$ ' command", 0.0
    total = 0.0
    for command, expected in steps:
        # The status is the output's to tell: a console block may show an error.
        code, output, seconds = sandbox.run(sandbox.localise(command) + "\n")
        total += seconds
        if code is None:
            return f"'{command}' did not finish in {BLOCK_TIMEOUT_S} s", total
        for line in expected:
            wanted = sandbox.localise(line.removesuffix("...").rstrip())
            if wanted not in output:
                return f"'{command}' did not print\n    {line}\n  but\n{tail(output)}", total
    return None, total


def merged(base, fragment):
    """The fragment's keys over the base's, mappings merged key by key."""
    result = dict(base)
    for key, value in fragment.items():
        if isinstance(value, dict) and isinstance(result.get(key), dict):
            result[key] = merged(result[key], value)
        else:
            result[key] = value
    return result


def check_yaml(block, sandbox):
    try:
        document = yaml.safe_load(block.text)
    except yaml.YAMLError as error:
        return f"does not parse as YAML: {error}", 0.0
    if not isinstance(document, dict):
        return "is not a YAML mapping", 0.0
    keys = set(document)
    stem = f"doc-{block.path.stem}-{block.line}"
    config = sandbox.root / "config"
    if keys & MANIFEST_KEYS:
        return check_manifest(block, sandbox, stem)
    if "format" in keys and keys <= CALIBRATION_KEYS:
        (config / f"{stem}.calibration.yaml").write_text(block.text)
        ontology = merged(yaml.safe_load((config / "ontology.yaml").read_text()),
                          {"host": {"calibration": f"{stem}.calibration.yaml"}})
        (config / f"{stem}.yaml").write_text(yaml.safe_dump(ontology, sort_keys=False))
        return checked(sandbox, config / f"{stem}.yaml")
    if keys <= ONTOLOGY_KEYS:
        if {"version", "agents"} <= keys:
            (config / f"{stem}.yaml").write_text(block.text)
        else:
            ontology = merged(yaml.safe_load((config / "ontology.yaml").read_text()), document)
            (config / f"{stem}.yaml").write_text(yaml.safe_dump(ontology, sort_keys=False))
        return checked(sandbox, config / f"{stem}.yaml")
    return (f"top-level keys {sorted(keys)} are none of an ontology, a calibration file or a "
            "manifest: mark it no-run with the reason, or teach tests/docs_examples.py"), 0.0


def checked(sandbox, ontology):
    code, output, seconds = sandbox.run(f"monocle check --config '{ontology}'")
    if code != 0:
        return f"monocle check --config {ontology.name} exited {code}\n{tail(output)}", seconds
    return None, seconds


def check_manifest(block, sandbox, stem):
    """monocle eval loads the whole manifest (every key, every include)
    before it picks the clips of --set; a set no clip is in then stops it
    with its own message, before any clip is opened. The clips a page shows
    are examples that need not exist."""
    manifest = sandbox.root / "eval" / f"{stem}.yaml"
    manifest.write_text(block.text)
    code, output, seconds = sandbox.run(
        f"monocle eval --manifest '{manifest}' --out '{sandbox.tmp}/{stem}' "
        "--set docs-check-no-such-set")
    if code == 2 and "--set docs-check-no-such-set: no clip of the manifest is in that set" in output:
        return None, seconds
    return f"monocle eval --manifest {manifest.name} exited {code}\n{tail(output)}", seconds


def check_json(block):
    try:
        json.loads(block.text)
    except json.JSONDecodeError as error:
        return f"does not parse as JSON: {error}", 0.0
    return None, 0.0


def pages(source, given):
    if given:
        return [Path(page).resolve() for page in given]
    return sorted([source / "README.md"] + list((source / "docs").rglob("*.md")))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--source", required=True, type=Path)
    parser.add_argument("--build", required=True, type=Path)
    parser.add_argument("pages", nargs="*")
    args = parser.parse_args()
    source, build = args.source.resolve(), args.build.resolve()
    problems, counts, slowest = [], {"ran": 0, "checked": 0, "no-run": 0, "shown": 0}, []
    for page in pages(source, args.pages):
        blocks = read_blocks(page, problems, source)
        active = [b for b in blocks if b.no_run is None and
                  b.language in RUN_LANGUAGES | {"console", "yaml", "json"}]
        for block in blocks:
            if block.no_run is not None:
                counts["no-run"] += 1
                print(f"no-run  {block.where(source)} ({block.language}): {block.no_run}")
            elif block not in active:
                counts["shown"] += 1
        if not active:
            continue
        sandbox = Sandbox(source, build)
        try:
            for block in active:
                if block.language in RUN_LANGUAGES:
                    problem, seconds = run_commands(block, sandbox)
                    counts["ran"] += 1
                elif block.language == "console":
                    problem, seconds = run_console(block, sandbox)
                    counts["ran"] += 1
                elif block.language == "yaml":
                    problem, seconds = check_yaml(block, sandbox)
                    counts["checked"] += 1
                else:
                    problem, seconds = check_json(block)
                    counts["checked"] += 1
                slowest.append((seconds, block.where(source)))
                status = "FAIL" if problem else "ok"
                print(f"{status:7} {block.where(source)} ({block.language}, {seconds:.1f} s)",
                      flush=True)
                if problem:
                    problems.append(f"{block.where(source)}: the {block.language} block {problem}")
        finally:
            sandbox.remove()
    slowest.sort(reverse=True)
    print(f"\n{counts['ran']} blocks run, {counts['checked']} checked, {counts['no-run']} "
          f"marked no-run, {counts['shown']} shown only; slowest: "
          + ", ".join(f"{where} {seconds:.0f} s" for seconds, where in slowest[:3]))
    for problem in problems:
        print(f"error: {problem}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
