"""``python -m freerot``: the app's command line, or one line saying how to install it."""

import subprocess
import sys


def _run(*code_or_args):
    return subprocess.run(
        [sys.executable, *code_or_args], capture_output=True, text=True, timeout=120
    )


def test_python_m_freerot_is_the_command_line():
    result = _run("-m", "freerot", "matrix", "--direction", "0,0,1", "--angle", "90")
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip()


def test_without_the_app_it_says_what_to_install_and_exits_with_2():
    # The app's package made unimportable, as in a library-only install.
    code = (
        "import runpy, sys\n"
        "sys.modules['app'] = None\n"
        "runpy.run_module('freerot', run_name='__main__')\n"
    )
    result = _run("-c", code)
    assert result.returncode == 2
    lines = result.stderr.splitlines()
    assert len(lines) == 1, result.stderr
    assert "the command line is missing (app" in lines[0]
    assert "pip install 'freerot[app]'" in lines[0]
