#!/usr/bin/env python3
"""Check that every citation of the physics reference and of the
verification cases resolves (standard library only).

Citation forms (docs/physics.md, "How to cite this file"):

    docs/physics.md §N               section N
    docs/physics.md §N-M             sections N to M
    docs/physics.md §N, Eq. A        equation A, labelled in section N
                                     (also "(Eq. A-B)", "Eq. A/B", "Eq. A, B",
                                     ": Eq. A", "source Eq. A")
    docs/cases.md Cn                 verification case n (also "C1/C2", "C1, C2")
    Eq. A                            bare: A is labelled somewhere in docs/physics.md

A citation may wrap onto the next comment line. Every mention of either
file must name it as docs/... (a Markdown link target such as "](cases.md)"
is a relative link and is left alone). Equations of other works are written
with a lower-case "eq." and the work's name, so that they are not read as
ours.

Scans the tracked *.h, *.cpp, *.md, *.py, *.toml, *.sh and *.txt files
(git ls-files), or the files given as arguments. Prints file:line, the
citation and what is missing for each unresolved one; exit 1 when there is
any, 2 when a reference file itself is malformed, 0 otherwise.
--self-test checks the checker on built-in good and bad samples.
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

SCANNED_SUFFIXES = (".h", ".cpp", ".md", ".py", ".toml", ".sh", ".txt")
PHYSICS = "docs/physics.md"
CASES = "docs/cases.md"

# A number that is not part of a decimal such as 4.18.
NUM = r"(?<![\d.])\d+(?!\d|\.\d)"
NUM_LIST = rf"{NUM}(?:\s*(?:[-–/]|,|and)\s*{NUM})*"

MENTION = re.compile(r"(?<![\w/.-])((?:[\w.-]+/)*)(physics|cases)\.md", re.IGNORECASE)
SECTIONS_AFTER = re.compile(rf"\s*§\s*({NUM})(?:\s*[-–]\s*§?\s*({NUM}))?")
EQUATIONS_AFTER = re.compile(rf"\s*[,:]?\s*\(?\s*(?:source\s+)?Eqs?\.\s*({NUM_LIST})")
CASES_AFTER = re.compile(r"\s*(C\d+(?:\s*(?:/|,|and)\s*C\d+)*)")
BARE_EQUATION = re.compile(rf"(?<![\w.])Eqs?\.\s*({NUM_LIST})")
# Comment markers a wrapped citation continues after.
CONTINUATION = re.compile(r"\n[ \t]*(?:/\*+|\*+|//+!?|#+|--|;+)?[ \t]*")

SECTION_HEADING = re.compile(r"^## §(\d+)\b", re.MULTILINE)
EQUATION_LABEL = re.compile(rf"\*\*Eq\. ({NUM_LIST})\*\*")
CASE_HEADING = re.compile(r"^## (C\d+)\b", re.MULTILINE)


def expand(numbers: str) -> list[int]:
    """'36-37' -> [36, 37]; '8/62' and '8, 62' -> [8, 62]."""
    out: list[int] = []
    for part in re.split(r"\s*(?:/|,|and)\s*", numbers.strip()):
        bounds = re.split(r"\s*[-–]\s*", part)
        if len(bounds) == 2 and int(bounds[0]) <= int(bounds[1]):
            out.extend(range(int(bounds[0]), int(bounds[1]) + 1))
        else:
            out.extend(int(b) for b in bounds)
    return out


@dataclass
class Reference:
    """Sections, equations (number -> section) and cases the references define."""

    sections: set[int] = field(default_factory=set)
    equations: dict[int, int] = field(default_factory=dict)
    cases: set[str] = field(default_factory=set)
    errors: list[str] = field(default_factory=list)


def read_reference(physics_text: str, cases_text: str) -> Reference:
    ref = Reference()
    headings = list(SECTION_HEADING.finditer(physics_text))
    for i, h in enumerate(headings):
        number = int(h.group(1))
        if number in ref.sections:
            ref.errors.append(f"{PHYSICS}: section §{number} defined twice")
        ref.sections.add(number)
        end = headings[i + 1].start() if i + 1 < len(headings) else len(physics_text)
        for label in EQUATION_LABEL.finditer(physics_text, h.end(), end):
            for eq in expand(label.group(1)):
                if eq in ref.equations:
                    ref.errors.append(f"{PHYSICS}: Eq. {eq} labelled twice (§{ref.equations[eq]} and §{number})")
                ref.equations[eq] = number
    if headings and EQUATION_LABEL.search(physics_text, 0, headings[0].start()):
        ref.errors.append(f"{PHYSICS}: an equation label stands before the first section")
    if not ref.sections:
        ref.errors.append(f"{PHYSICS}: no '## §N' section headings")
    for h in CASE_HEADING.finditer(cases_text):
        if h.group(1) in ref.cases:
            ref.errors.append(f"{CASES}: case {h.group(1)} defined twice")
        ref.cases.add(h.group(1))
    if not ref.cases:
        ref.errors.append(f"{CASES}: no '## Cn' case headings")
    return ref


def line_of(text: str, pos: int) -> int:
    return text.count("\n", 0, pos) + 1


def check_text(name: str, text: str, ref: Reference) -> list[str]:
    """Problems with the citations in one file's text, as 'name:line: ...'."""
    problems: list[str] = []

    def report(pos: int, cited: str, why: str) -> None:
        problems.append(f"{name}:{line_of(text, pos)}: '{' '.join(cited.split())}': {why}")

    for m in MENTION.finditer(text):
        if text[max(0, m.start() - 2) : m.start()] == "](":
            continue  # Markdown link target, relative to the linking file
        kind = m.group(2).lower()
        target = f"docs/{kind}.md"
        tail = CONTINUATION.sub(" ", text[m.end() : m.end() + 300])
        cited = m.group(0)
        if kind == "physics":
            sec = SECTIONS_AFTER.match(tail)
            if sec:
                cited += tail[: sec.end()]
                lo = int(sec.group(1))
                hi = int(sec.group(2)) if sec.group(2) else lo
                cited_sections = set(range(lo, hi + 1)) if lo <= hi else {lo, hi}
                for s in sorted(cited_sections - ref.sections):
                    report(m.start(), cited, f"no section §{s} in {PHYSICS}")
                eqs = EQUATIONS_AFTER.match(tail, sec.end())
                if eqs:
                    cited = m.group(0) + tail[: eqs.end()]
                    for eq in expand(eqs.group(1)):
                        if eq not in ref.equations:
                            report(m.start(), cited, f"no Eq. {eq} in {PHYSICS}")
                        elif ref.equations[eq] not in cited_sections:
                            report(m.start(), cited, f"Eq. {eq} is in §{ref.equations[eq]}, not in the section cited")
        else:
            case = CASES_AFTER.match(tail)
            if case:
                cited += tail[: case.end()]
                for c in re.findall(r"C\d+", case.group(1)):
                    if c not in ref.cases:
                        report(m.start(), cited, f"no case {c} in {CASES}")
        if m.group(1) + m.group(2) + ".md" != target:
            report(m.start(), cited, f"cite the file as {target}")

    for m in BARE_EQUATION.finditer(text):
        for eq in expand(m.group(1)):
            if eq not in ref.equations:
                report(m.start(), m.group(0), f"Eq. {eq} is not labelled in {PHYSICS}")
    return problems


def tracked_files(root: Path) -> list[Path]:
    try:
        out = subprocess.run(["git", "-C", str(root), "ls-files", "-z"], check=True, capture_output=True).stdout
        names = [n for n in out.decode("utf-8", "replace").split("\0") if n]
    except (OSError, subprocess.CalledProcessError):  # not a git checkout: walk the tree
        names = [
            str(p.relative_to(root))
            for p in root.rglob("*")
            if p.is_file() and not any(part.startswith((".", "build")) for part in p.relative_to(root).parts)
        ]
    return [root / n for n in sorted(names) if n.endswith(SCANNED_SUFFIXES) and (root / n).is_file()]


def read_text(path: Path) -> str:
    return path.read_bytes().decode("utf-8", "replace")


def self_test() -> int:
    physics = (
        "# x\n\n## §1 One\n\n**Eq. 5**\n\n**Eq. 8, 62**\n\n## §2 Two\n\n**Eq. 36–37**\n\n"
        "**Eq. 57**\n\n## §3 Three\n"
    )
    cases = "# y\n\n## C1 First\n\n## C2 Second\n"
    ref = read_reference(physics, cases)
    assert not ref.errors, ref.errors
    assert ref.equations == {5: 1, 8: 1, 62: 1, 36: 2, 37: 2, 57: 2}, ref.equations
    p, c = PHYSICS, CASES
    good = [
        f"// {p} §2, Eq. 57",
        f"# {p} §2 (Eq. 36-37); rho0",
        f"/// cut ({p}\n/// §1, Eq. 8/62)",
        f"{p} §1–3 and {p} §2: Eq. 57, 0.3",
        f"{p} §2, source §4.5.2",
        f"Case C2 ({c}); {c} C1/C2; {c} C1, C2",
        "Eq. 5 and Eq. 36, Eq. 8/62; (Eq. 4.18) of a textbook; eq. 3 of another work",
        "[the reference](physics.md), [cases](cases.md)",
        f"{p} quotes three figures",
    ]
    # Bad citations are written split ("physics" ".md", "Eq" ". 99") so that
    # this file itself holds no unresolved citation.
    bad = {
        f"{p} §99": "no section §99",
        f"{p} §2, Eq" ". 99": "no Eq" ". 99",
        f"{p} §2, Eq. 5": "Eq. 5 is in §1",
        f"// ({p}\n// §2 (Eq. 58))": "no Eq. 58",
        "physics" ".md §2": "cite the file as docs/physics.md",
        "Physics" ".md §2": "cite the file as docs/physics.md",
        "spec/physics" ".md §2": "cite the file as docs/physics.md",
        "cases" ".md C1": "cite the file as docs/cases.md",
        f"{c} C9": "no case C9",
        "the energy (Eq. 53)": "Eq. 53 is not labelled",
        "(Eq" ". 5-7)": "Eq" ". 6 is not labelled",
    }
    failures = []
    for text in good:
        found = check_text("good", text, ref)
        if found:
            failures.append(f"good sample {text!r} was rejected: {found}")
    for text, expected in bad.items():
        found = check_text("bad", text, ref)
        if not any(expected in f and f.startswith("bad:") for f in found):
            failures.append(f"bad sample {text!r} gave {found}, expected {expected!r}")
    broken = read_reference("## §1 A\n**Eq. 5**\n## §1 B\n**Eq. 5**\n", "## C1 a\n")
    if len(broken.errors) != 2:
        failures.append(f"duplicate section and label not both reported: {broken.errors}")
    for f in failures:
        print(f"self-test: {f}")
    print(f"self-test: {len(good)} good and {len(bad)} bad samples, {len(failures)} failure(s)")
    return 1 if failures else 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("files", nargs="*", type=Path, help="files to check (default: the tracked files)")
    parser.add_argument("--root", type=Path, default=Path(__file__).resolve().parent.parent, help="repository root")
    parser.add_argument("--self-test", action="store_true", help="check the checker on built-in samples")
    args = parser.parse_args()
    if args.self_test:
        return self_test()

    root = args.root.resolve()
    try:
        ref = read_reference(read_text(root / PHYSICS), read_text(root / CASES))
    except OSError as e:
        print(f"check_citations: cannot read the reference: {e}", file=sys.stderr)
        return 2
    if ref.errors:
        for e in ref.errors:
            print(e)
        return 2

    files = [f.resolve() for f in args.files] if args.files else tracked_files(root)
    problems: list[str] = []
    for path in files:
        try:
            name = str(path.relative_to(root))
        except ValueError:
            name = str(path)
        problems += check_text(name, read_text(path), ref)
    for p in problems:
        print(p)
    print(
        f"check_citations: {len(files)} files, {len(ref.sections)} sections, {len(ref.equations)} equations, "
        f"{len(ref.cases)} cases; {len(problems)} unresolved citation(s)"
    )
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
