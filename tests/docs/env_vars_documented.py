#!/usr/bin/env python3
"""Every environment variable the programs read is a row of README.md's table
of environment variables. Read from the sources: getenv("NAME") and the
constants `kXxxEnvVar[] = "NAME"` in the C++ of the programs, and
${HEXSWARM_NAME:-...} in the host tools under deploy/. Exits 1 listing each
variable the table lacks (and each row naming a variable nothing reads)."""
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(sys.argv[1]).resolve()
PROGRAM_DIRS = ["app", "drone_agent", "ground_world", "scenario", "deploy"]
CXX = re.compile(r'\bgetenv\(\s*"([A-Za-z_][A-Za-z0-9_]*)"|'
                 r'\bk\w*EnvVar\[\]\s*=\s*"([A-Za-z_][A-Za-z0-9_]*)"')
SHELL = re.compile(r"\$\{(HEXSWARM_[A-Z0-9_]+):?-")
HEADING = "## Environment variables"
ROW = re.compile(r"^\|\s*`([A-Za-z_][A-Za-z0-9_]*)`\s*\|")


def tracked(patterns):
    out = subprocess.run(["git", "-C", str(ROOT), "ls-files", "--cached", "--others",
                          "--exclude-standard", "--", *patterns], check=True,
                         capture_output=True, text=True).stdout.split()
    return [ROOT / p for p in out]


def read_by_programs():
    found = {}
    for path in tracked(PROGRAM_DIRS):
        if path.suffix in (".cc", ".h", ".in"):
            pattern = CXX
        elif path.suffix == ".sh" or path.parent.name in ("hosts", "podman"):
            pattern = SHELL
        else:
            continue
        try:
            text = path.read_text(encoding="utf-8")
        except (UnicodeDecodeError, FileNotFoundError):
            continue
        for m in pattern.finditer(text):
            name = next(g for g in m.groups() if g)
            found.setdefault(name, str(path.relative_to(ROOT)))
    return found


def documented():
    lines = (ROOT / "README.md").read_text(encoding="utf-8").splitlines()
    if HEADING not in lines:
        return None
    rows = set()
    for line in lines[lines.index(HEADING) + 1:]:
        if line.startswith("## "):
            break
        m = ROW.match(line)
        if m:
            rows.add(m.group(1))
    return rows


def main():
    found = read_by_programs()
    rows = documented()
    problems = []
    if rows is None:
        problems.append(f"README.md has no '{HEADING}' section")
        rows = set()
    if not found:
        problems.append("no environment variable found in the sources (the patterns are stale)")
    for name, where in sorted(found.items()):
        if name not in rows:
            problems.append(f"{name} (read in {where}) is not in README.md's table")
    for name in sorted(rows - set(found)):
        problems.append(f"README.md's table names {name}, which no program reads")
    for p in problems:
        print(p)
    print(f"{len(found)} variables read, {len(rows)} documented, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
