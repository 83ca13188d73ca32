#!/usr/bin/python3
"""Runs every command of the README's shell blocks and checks the figures their comments quote.

  tests/docs/readme_commands.py SOURCE_DIR BUILD_DIR [DOCUMENT ...]

Each ```sh block of each document (default: README.md) is run line by line, in order, in one
fresh folder in which `build/` is BUILD_DIR and `scenarios/` and `tools/` are the source tree's,
so that every command runs as the document writes it. A line's comment may quote output between
backticks (`# agent7 stops: \\`3 contacts\\``): each quoted fragment must appear in what the command
printed. Every command must exit 0. A block right after `<!-- not run: REASON -->` is skipped
(the set-up commands, which CI runs anyway). Prints one line per failure and exits 1.
"""

import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

BLOCK = re.compile(r"(<!-- not run: [^>]*-->\n+)?```sh\n(.*?)```", re.S)
QUOTED = re.compile(r"`([^`]+)`")


def commands(text):
    """(line number, command, quoted fragments) of every command in the runnable blocks."""
    for m in BLOCK.finditer(text):
        if m.group(1):
            continue
        first = text.count("\n", 0, m.start(2)) + 1
        pending, start = "", None
        for i, line in enumerate(m.group(2).splitlines()):
            if start is None:
                start = first + i
            if line.rstrip().endswith("\\") and "#" not in line:
                pending += line.rstrip()[:-1] + " "
                continue
            line = pending + line
            pending = ""
            code, _, comment = line.partition("  #")
            if code.strip():
                yield start, code.strip(), QUOTED.findall(comment)
            start = None


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    source, build = pathlib.Path(argv[1]).resolve(), pathlib.Path(argv[2]).resolve()
    documents = argv[3:] or ["README.md"]
    failures = 0
    for document in documents:
        text = (source / document).read_text()
        work = pathlib.Path(tempfile.mkdtemp(prefix="wfsim-readme-"))
        try:
            (work / "build").symlink_to(build)
            (work / "scenarios").symlink_to(source / "scenarios")
            (work / "tools").symlink_to(source / "tools")
            ran = 0
            for line, command, quoted in commands(text):
                done = subprocess.run(["bash", "-c", command], cwd=work, capture_output=True,
                                      text=True, timeout=600)
                ran += 1
                output = done.stdout + done.stderr
                where = f"{document}:{line}"
                if done.returncode != 0:
                    failures += 1
                    last = (output.strip().splitlines() or [""])[-1]
                    print(f"{where}: `{command}` exited {done.returncode}: {last}")
                    continue
                for fragment in quoted:
                    if fragment not in output:
                        failures += 1
                        print(f"{where}: `{command}` printed no `{fragment}`")
            if ran == 0:
                failures += 1
                print(f"{document}: no command to run")
            print(f"{document}: {ran} commands run")
        finally:
            shutil.rmtree(work, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
