#!/usr/bin/env python3
"""The repository's docs stand alone: every relative link resolves to a file
inside the repository, no path points outside it, and no doc speaks of how or
by whom it was written (sessions, engineers). Exits 1 listing each offence."""
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(sys.argv[1]).resolve()
WORDING = re.compile(r"\b(this|previous|earlier|last|next) sessions?\b|other engineers|"
                     r"\bthe (coordinator|helpers?)\b", re.IGNORECASE)
OUTSIDE = re.compile(r"(\.\./shared|/work/|\.\./\.library)")
LINK = re.compile(r"\]\(([^)#\s]+)(?:#[^)]*)?\)")


def docs():
    out = subprocess.run(["git", "-C", str(ROOT), "ls-files", "*.md"], check=True,
                         capture_output=True, text=True).stdout.split()
    return [ROOT / p for p in out]


def main():
    problems = []
    files = docs()
    if not files:
        problems.append(f"no Markdown files tracked under {ROOT}")
    for path in files:
        rel = path.relative_to(ROOT)
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if OUTSIDE.search(line):
                problems.append(f"{rel}:{n}: points outside the repository: {line.strip()}")
            if WORDING.search(line):
                problems.append(f"{rel}:{n}: speaks of who or when it was written: {line.strip()}")
            for target in LINK.findall(line):
                if re.match(r"^[a-z]+:", target):
                    continue  # http:, https:, mailto:
                resolved = (path.parent / target).resolve()
                if ROOT not in resolved.parents and resolved != ROOT:
                    problems.append(f"{rel}:{n}: link leaves the repository: {target}")
                elif not resolved.exists():
                    problems.append(f"{rel}:{n}: broken link: {target}")
    for p in problems:
        print(p)
    print(f"{len(files)} docs read, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
