"""clients/python/README.md's example, run as written: the ```python block between `<!-- example -->`
and `<!-- /example -->`, with only `127.0.0.1:8080` (the README server's address) rewritten to the
test server's, run by this interpreter from the repository root."""

import os
import re
import subprocess
import sys

from conftest import ROOT

README = ROOT / "clients/python/README.md"


def blocks(text: str) -> list[str]:
    return re.findall(r"^```python\n(.*?)^```$", text, flags=re.S | re.M)


def test_the_readme_example_runs_as_written(base):
    text = README.read_text()
    section = re.search(r"^<!-- example -->\n(.*?)^<!-- /example -->$", text, flags=re.S | re.M)
    assert section, "README.md: no <!-- example --> … <!-- /example --> section"
    [example] = blocks(section.group(1))
    assert "http://127.0.0.1:8080" in example
    script = example.replace("127.0.0.1:8080", base.removeprefix("http://"))
    env = {k: v for k, v in os.environ.items() if not k.startswith("UAVPLAN_")}
    r = subprocess.run([sys.executable, "-c", script], cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    lines = r.stdout.splitlines()
    assert re.fullmatch(r"terrain [0-9a-f]{12} 60 x 60 heights \[[0-9.]+, [0-9.]+\]", lines[0]), lines
    assert re.fullmatch(r"hill succeeded \d+ m feasible: True", lines[1]), lines
    assert [x.split()[-1] for x in lines[2:5]] == ["progress", "status", "result"], lines
    assert re.fullmatch(r"farm \d+ points in its path.geojson", lines[5]), lines
    assert len(lines) == 6, lines
    assert (ROOT / "out/farm.plan").stat().st_size > 0


def test_the_other_readme_blocks_compile():
    text = README.read_text()
    for block in blocks(text):
        compile(block, str(README), "exec")
    assert len(blocks(text)) == 2
