"""The README's library example runs as written."""

import contextlib
import io
import pathlib
import re

README = pathlib.Path(__file__).resolve().parents[1] / "README.md"


def test_library_example_runs():
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(encoding="utf-8"), flags=re.S)
    assert blocks, "the README has no Python example"
    namespace: dict = {}
    with contextlib.redirect_stdout(io.StringIO()) as output:
        exec(blocks[0], namespace)
    assert namespace["M"].shape == (4, 4)
    assert namespace["moved"].shape == (2, 3)
    assert output.getvalue().count("\n") == 7
