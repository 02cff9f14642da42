#!/usr/bin/env python3
"""Lines of code (non-blank, not comment-only) of our planar-geometry pieces and of src/glue.rs per
piece (the "LoC" columns of docs/design.md, "Planar geometry: georust or our own"). A file's inline
`#[cfg(test)] mod tests {` and everything after it count as tests. Run from anywhere."""
import os
import re

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")


def code_lines(lines):
    return sum(1 for l in lines if l.strip() and not l.strip().startswith("//"))


def split(path):
    lines = open(os.path.join(ROOT, path)).read().splitlines()
    for i, l in enumerate(lines):
        if l.strip() == "#[cfg(test)]" and i + 1 < len(lines) and re.match(r"\s*mod tests\s*\{", lines[i + 1]):
            return code_lines(lines[:i]), code_lines(lines[i:])
    return code_lines(lines), 0


POLY = "crates/core/src/coverage/polygon/"
OFFSET = "crates/outputs/src/export/offset/"
pieces = {
    "coverage/polygon (rings, validation, chords, spans)": (
        [POLY + f for f in ["mod.rs", "ring.rs", "frame.rs", "spans.rs"]], [POLY + "tests.rs"]),
    "export/offset (buffer outline)": ([OFFSET + "mod.rs"], [OFFSET + "tests.rs", OFFSET + "reference.rs"]),
    "crossings (segment grid)": (["crates/core/src/crossings.rs"], []),
    "scenario/airspace/geojson": (["crates/planner/src/scenario/airspace/geojson.rs"], []),
}
for name, (code, tests) in pieces.items():
    c = t = 0
    for f in code:
        a, b = split(f)
        c += a
        t += b
    for f in tests:
        a, b = split(f)
        t += a + b
    print(f"{name}: code {c}, tests {t}")

# check_ring and its self-intersection test (scenario/airspace/mod.rs, from `check_ring` on)
text = open(os.path.join(ROOT, "crates/planner/src/scenario/airspace/mod.rs")).read()
tail = text[text.find("/// Checks that `v` is a simple polygon"):]
print(f"scenario/airspace check_ring + self_intersection: code {code_lines(tail.splitlines())}")

# glue per piece
cur, counts = "header (imports)", {}
for l in open(os.path.join(HERE, "src", "glue.rs")).read().splitlines():
    m = re.match(r"// == (piece|variant): (\S+)", l)
    if m:
        cur = m.group(2) if m.group(1) == "piece" else "variant " + m.group(2)
        continue
    if l.startswith("// == end"):
        cur = "after end"
        continue
    counts[cur] = counts.get(cur, 0) + code_lines([l])
for k, v in counts.items():
    print(f"glue {k}: {v}")
