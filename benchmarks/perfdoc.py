"""docs/performance.md: one section per benchmark, each headed by its title and the command
that produced it. A benchmark run with --write-doc replaces its own section, keeps the others."""
from __future__ import annotations

from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
DOC = REPO / "docs" / "performance.md"
HEADER = """# Performance

Speed and memory figures of the model and the FMU. Each section is written by the benchmark named in its
heading, run with `--write-doc`, and says the command that produced it and how loaded the
machine was; rerun the command to refresh it.
"""


def take_write_doc(argv: list[str]) -> tuple[bool, list[str]]:
    """(whether --write-doc was given, argv without it)."""
    return "--write-doc" in argv, [a for a in argv if a != "--write-doc"]


def take_option(argv: list[str], name: str, default, kind=float):
    """The value of `name VALUE` in argv converted by `kind`, or `default`; removes both from argv."""
    if name not in argv:
        return default
    i = argv.index(name)
    value = kind(argv[i + 1])
    del argv[i:i + 2]
    return value


class Lines:
    """What a benchmark prints, kept (each line after `prefix`) for its section of the doc."""

    def __init__(self, prefix: str = ""):
        self.prefix, self.lines = prefix, []

    def say(self, text: str = ""):
        print(text, flush=True)
        self.lines.append(self.prefix + text)


def write_section(title: str, command: str, lines: list[str], doc: Path = DOC):
    """Replace (or append) the section `title` of docs/performance.md: the command, then `lines`."""
    body = [title, "", "Produced by", "", f"    {command}", "", *lines, ""]
    text = doc.read_text(encoding="utf-8") if doc.exists() else HEADER
    out, skip, done = [], False, False
    for line in text.splitlines():
        if line.strip() == title:
            out.extend(body)
            skip, done = True, True
            continue
        if skip and line.startswith("## "):
            skip = False
        if not skip:
            out.append(line)
    if not done:
        out.extend(["", *body] if out and out[-1] else body)
    doc.write_text("\n".join(out).rstrip("\n") + "\n", encoding="utf-8")
    print(f"wrote the section into {doc.relative_to(REPO)}")
