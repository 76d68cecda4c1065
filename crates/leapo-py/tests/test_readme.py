"""The README's and docs/python.md's Python examples run as written: every ```python block is
executed, and the asserts inside it must hold."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]

BLOCK = re.compile(r"^```python\n(.*?)^```$", re.MULTILINE | re.DOTALL)


def python_blocks(path="README.md"):
    """The source of each ```python block of `path` (from the repository root), in order."""
    return BLOCK.findall((ROOT / path).read_text(encoding="utf-8"))


def test_the_readme_has_a_python_example():
    blocks = python_blocks()
    assert blocks, "README.md has no ```python block"
    assert any("leapo.Navigator" in b for b in blocks)


@pytest.mark.parametrize("index", range(len(python_blocks())))
def test_readme_python_block_runs(index):
    source = python_blocks()[index]
    namespace = {"__name__": f"readme_block_{index}"}
    # A failing assert in the block raises AssertionError here and fails the test.
    exec(compile(source, f"README.md python block {index}", "exec"), namespace)
    assert "leapo" in namespace, "the block does not import leapo"


def test_the_python_guide_runs_as_one_session():
    # docs/python.md's blocks build on each other (the first imports numpy and leapo).
    namespace = {"__name__": "python_guide"}
    for index, source in enumerate(python_blocks("docs/python.md")):
        exec(compile(source, f"docs/python.md python block {index}", "exec"), namespace)


def test_the_readme_stays_short():
    # The README is for users: at most 200 lines; results and details live in docs/.
    lines = (ROOT / "README.md").read_text(encoding="utf-8").count("\n")
    assert lines <= 200, f"README.md has {lines} lines; move detail to docs/"
