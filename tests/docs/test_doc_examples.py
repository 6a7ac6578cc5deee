#!/usr/bin/env python3
"""Runs the examples of README.md, docs/*.md, the user guide (docs/guide/*.md) and the scenarios'
READMEs, so that every example runs as written.

usage: test_doc_examples.py LEME_CLI SOURCE_DIR [DOC.md ...]

Python 3 standard library only. Registered with CTest as `docs.examples` (label `scenario`,
tests/docs/docs.cmake). Without DOC arguments it reads SOURCE_DIR/README.md,
SOURCE_DIR/docs/*.md, SOURCE_DIR/docs/guide/*.md and SOURCE_DIR/scenarios/**/README.md.

The conventions the docs follow (say them again in the docs when you add an example):

Which fenced blocks are run (the info string after the opening fence decides)
  ```sh, ```bash   commands. Every line whose first word is `leme-cli` (or a path ending in
                   `/leme-cli`, such as build/release/app/leme-cli) is run. Lines ending in `\`
                   continue on the next line.
  ```console       the same, but only lines starting with `$ ` are commands; the rest is output.
  ``` (plain), ```text
                   usage, contracts, output and anything with placeholders (SCENARIO, PATH,
                   [--until SECONDS], /dev/pts/N): never run. A command that cannot run as
                   written (it needs a serial device, a display, QEMU) goes in a plain block.
  ```leme          a complete scenario: written to scenarios/doc-example-K/scenario.leme in a
                   temporary copy of the repository's scenarios/ folder (each real folder
                   symlinked beside it), so `include ../common/time.leme` and
                   `include ../baseline/scenario.leme` resolve as they do in a new scenario
                   folder; `leme-cli validate` on it must exit 0.
  ```leme-fragment part of a scenario (statements that need a model around them): not checked.
  ```journal SCENARIO
                   a steering journal for SCENARIO (a folder relative to the repository root,
                   e.g. ```journal scenarios/baseline): written to a temporary file and replayed
                   with `leme-cli run SCENARIO --journal FILE --until T`, T one second after its
                   last entry; it must exit 0. A ```journal block without a scenario is an error.
  anything else (```cpp, ```python, ```ini, ...)
                   not run.

How a command line is run
  - from the repository root (so `scenarios/baseline` resolves), with the leme-cli given on
    the command line of this test in place of the one written;
  - examples write only under /tmp/: every `/tmp/` in an argument is replaced by a fresh
    temporary folder of this test, one per document, so the examples of one document share
    their files in the order written (a `branch` uses the session a `run` above it recorded)
    and nothing outside the test's folder is touched;
  - in the same sh blocks, `mkdir -p DIR...` creates those folders (under /tmp/ only) and
    `cat > FILE <<'EOF'` ... `EOF` writes FILE (under /tmp/ only) before the lines after it
    run; every other command (python3, gnuplot, leme, cmake, export, ...) is not run;
  - `| ...` after a leme-cli command is dropped (a filter for the reader) and `> FILE` sends
    its standard output to FILE (under /tmp/);
  - the command must exit 0, or N when its line ends with the comment `# exits N` (a
    breakpoint hit exits 3); each gets 300 s.

On failure it prints the document, the line, the command, the exit code and the command's
standard error, and exits 1; at the end it prints `N passed, N failed`.
"""

import decimal
import os
import re
import shlex
import subprocess
import sys
import tempfile
from pathlib import Path

# An example's time limit; CTest passes LEME_TEST_TIMEOUT_FACTOR (5 in a sanitizer build,
# tests/CMakeLists.txt), by which it is multiplied.
TIMEOUT_S = 300 * float(os.environ.get("LEME_TEST_TIMEOUT_FACTOR", "1"))
COMMAND_LANGUAGES = {"sh", "bash", "console"}
FENCE = re.compile(r"^( {0,3})(`{3,}|~{3,})(.*)$")
EXITS = re.compile(r"#\s*exits\s+(\d+)\s*$")
HEREDOC = re.compile(r"^cat\s*>\s*(\S+)\s*<<-?\s*(['\"]?)(\w+)\2\s*$")


class Block:
    def __init__(self, doc, line, language, attributes, lines):
        self.doc = doc                # path relative to the source dir, for messages
        self.line = line              # line number of the opening fence
        self.language = language
        self.attributes = attributes  # the words after the language
        self.lines = lines            # the content, one string a line


def fenced_blocks(doc, text):
    """The fenced code blocks of a Markdown text, as CommonMark delimits them."""
    blocks = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m or (m.group(2)[0] == "`" and "`" in m.group(3)):
            i += 1
            continue
        indent, fence, info = len(m.group(1)), m.group(2), m.group(3).strip()
        start = i
        content = []
        i += 1
        while i < len(lines):
            close = FENCE.match(lines[i])
            if (close and close.group(2)[0] == fence[0] and len(close.group(2)) >= len(fence)
                    and not close.group(3).strip()):
                break
            line = lines[i]
            strip = min(indent, len(line) - len(line.lstrip(" ")))
            content.append(line[strip:])
            i += 1
        words = info.split()
        language = words[0] if words else ""
        blocks.append(Block(doc, start + 1, language, words[1:], content))
        i += 1
    return blocks


class Report:
    def __init__(self):
        self.passed = 0
        self.failed = 0

    def ok(self, where, what):
        self.passed += 1
        print(f"ok    {where}: {what}", flush=True)

    def fail(self, where, what, why, stderr=""):
        self.failed += 1
        print(f"FAIL  {where}: {what}\n      {why}", flush=True)
        for line in stderr.rstrip().splitlines()[-40:]:
            print(f"      | {line}", flush=True)


class Runner:
    def __init__(self, cli, source, work):
        self.cli = str(Path(cli).resolve())
        self.source = Path(source).resolve()
        self.work = work
        self.report = Report()
        self.examples = 0
        self.mirror = None

    # --- shared helpers ----------------------------------------------------------------------

    def run(self, args, stdout=subprocess.PIPE):
        try:
            return subprocess.run(args, cwd=self.source, stdin=subprocess.DEVNULL,
                                  stdout=stdout, stderr=subprocess.PIPE, text=True,
                                  timeout=TIMEOUT_S)
        except subprocess.TimeoutExpired as e:
            stderr = e.stderr.decode(errors="replace") if isinstance(e.stderr, bytes) else (
                e.stderr or "")
            return subprocess.CompletedProcess(args, None, "", stderr)

    @staticmethod
    def relocated(word, files):
        return word.replace("/tmp/", str(files) + "/")

    @staticmethod
    def under(path, files):
        try:
            Path(path).resolve().relative_to(files.resolve())
            return True
        except ValueError:
            return False

    # --- ```sh and ```console blocks ---------------------------------------------------------

    def logical_lines(self, block):
        """(line number, text, heredoc body or None) for each command of the block."""
        out = []
        raw = block.lines
        i = 0
        while i < len(raw):
            number = block.line + 1 + i
            text = raw[i]
            if block.language == "console":
                if not text.startswith("$ "):
                    i += 1
                    continue
                text = text[2:]
            while text.endswith("\\") and i + 1 < len(raw):
                i += 1
                text = text[:-1] + " " + raw[i].strip()
            heredoc = HEREDOC.match(text.strip())
            body = None
            if heredoc:
                terminator = heredoc.group(3)
                body = []
                i += 1
                while i < len(raw) and raw[i].strip() != terminator:
                    body.append(raw[i])
                    i += 1
            out.append((number, text.strip(), body))
            i += 1
        return out

    def command_block(self, block, files):
        for number, text, body in self.logical_lines(block):
            where = f"{block.doc}:{number}"
            if not text or text.startswith("#"):
                continue
            try:
                words = shlex.split(text, comments=True)
            except ValueError as e:
                if text.split()[0].endswith("leme-cli"):
                    self.examples += 1
                    self.report.fail(where, text, f"cannot split the line: {e}")
                continue
            if not words:
                continue
            program = words[0]
            if body is not None:
                target = Path(self.relocated(HEREDOC.match(text).group(1), files))
                if not self.under(target, files):
                    self.report.fail(where, text, "examples write only under /tmp/")
                    continue
                if not target.parent.is_dir():
                    self.report.fail(where, text, f"no folder {target.parent} (mkdir -p first)")
                    continue
                target.write_text("\n".join(body) + "\n")
                continue
            if program == "mkdir":
                for word in words[1:]:
                    if word.startswith("-"):
                        continue
                    folder = Path(self.relocated(word, files))
                    if not self.under(folder, files):
                        self.report.fail(where, text, "examples write only under /tmp/")
                        break
                    folder.mkdir(parents=True, exist_ok=True)
                continue
            if program != "leme-cli" and not program.endswith("/leme-cli"):
                continue
            self.examples += 1
            self.leme_cli_line(where, text, words, files)

    def leme_cli_line(self, where, text, words, files):
        m = EXITS.search(text)
        expected = int(m.group(1)) if m else 0
        if "|" in words:
            words = words[:words.index("|")]
        for separator in ("&&", ";", "||"):
            if separator in words:
                self.report.fail(where, text, "one leme-cli command a line, please")
                return
        output = None
        if ">" in words:
            at = words.index(">")
            if at + 1 >= len(words):
                self.report.fail(where, text, "> without a file")
                return
            output = Path(self.relocated(words[at + 1], files))
            if not self.under(output, files):
                self.report.fail(where, text, "examples write only under /tmp/")
                return
            words = words[:at] + words[at + 2:]
        args = [self.cli] + [self.relocated(w, files) for w in words[1:]]
        if output:
            with open(output, "w") as sink:
                result = self.run(args, stdout=sink)
        else:
            result = self.run(args)
        if result.returncode is None:
            self.report.fail(where, text, f"still running after {TIMEOUT_S} s "
                             "(an example without --until runs for ever)", result.stderr)
        elif result.returncode != expected:
            note = "" if m else " (a breakpoint hit exits 3: end the line with `# exits 3`)"
            self.report.fail(where, text,
                             f"exit code {result.returncode}, expected {expected}"
                             + (note if result.returncode == 3 else ""),
                             result.stderr)
        else:
            self.report.ok(where, text)

    # --- ```leme blocks ----------------------------------------------------------------------

    def scenario_mirror(self):
        if self.mirror is None:
            self.mirror = self.work / "mirror" / "scenarios"
            self.mirror.mkdir(parents=True)
            for entry in sorted((self.source / "scenarios").iterdir()):
                (self.mirror / entry.name).symlink_to(entry)
        return self.mirror

    def located(self, stderr, file, block):
        """Error lines of a temporary file, given back as lines of the document."""
        pattern = re.compile(re.escape(str(file)) + r":(\d+):")
        return pattern.sub(lambda m: f"{block.doc}:{block.line + int(m.group(1))}:", stderr)

    def scenario_block(self, block, index):
        self.examples += 1
        where = f"{block.doc}:{block.line}"
        folder = self.scenario_mirror() / f"doc-example-{index}"
        folder.mkdir()
        file = folder / "scenario.leme"
        file.write_text("\n".join(block.lines) + "\n")
        result = self.run([self.cli, "validate", str(folder)])
        what = "```leme block: leme-cli validate"
        if result.returncode != 0:
            self.report.fail(where, what, f"exit code {result.returncode}, expected 0",
                             self.located(result.stderr + result.stdout, file, block))
        else:
            self.report.ok(where, what)

    # --- ```journal blocks -------------------------------------------------------------------

    def journal_block(self, block, index):
        self.examples += 1
        where = f"{block.doc}:{block.line}"
        if len(block.attributes) != 1:
            self.report.fail(where, "```journal block",
                             "name its scenario after the language: ```journal scenarios/baseline")
            return
        scenario = block.attributes[0]
        last = decimal.Decimal(0)
        for line in block.lines:
            words = line.split("#", 1)[0].split()
            if words:
                try:
                    last = max(last, decimal.Decimal(words[0]))
                except decimal.InvalidOperation:
                    pass  # leme-cli reports it with its line and column
        until = last + 1
        file = self.work / f"journal-{index}.journal"
        file.write_text("\n".join(block.lines) + "\n")
        what = f"```journal block: leme-cli run {scenario} --journal FILE --until {until}"
        result = self.run([self.cli, "run", scenario, "--journal", str(file),
                           "--until", str(until)])
        if result.returncode != 0:
            self.report.fail(where, what, f"exit code {result.returncode}, expected 0",
                             self.located(result.stderr, file, block))
        else:
            self.report.ok(where, what)

    # --- a document --------------------------------------------------------------------------

    def document(self, path):
        doc = os.path.relpath(path, self.source)
        files = self.work / ("files-" + re.sub(r"[^A-Za-z0-9]+", "-", doc))
        files.mkdir()
        for block in fenced_blocks(doc, Path(path).read_text(encoding="utf-8")):
            index = self.examples
            if block.language in COMMAND_LANGUAGES:
                self.command_block(block, files)
            elif block.language == "leme":
                self.scenario_block(block, index)
            elif block.language == "journal":
                self.journal_block(block, index)


def main(argv):
    if len(argv) < 3:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    cli, source = argv[1], Path(argv[2])
    docs = [Path(d) for d in argv[3:]] or (
        [source / "README.md"] + sorted((source / "docs").glob("*.md"))
        + sorted((source / "docs" / "guide").glob("*.md"))
        + sorted((source / "scenarios").glob("**/README.md")))
    if not Path(cli).is_file():
        print(f"test_doc_examples: no leme-cli at {cli} (build the leme-cli target)",
              file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory(prefix="leme-doc-examples-") as work:
        runner = Runner(cli, source, Path(work))
        for doc in docs:
            runner.document(doc.resolve())
        report = runner.report
        print(f"{report.passed} passed, {report.failed} failed")
        if runner.examples == 0:
            print("test_doc_examples: no examples found; is SOURCE_DIR right?", file=sys.stderr)
            return 1
        return 1 if report.failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
