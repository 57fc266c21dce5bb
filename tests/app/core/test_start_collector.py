import gc
import re
from pathlib import Path

import pytest

from app.core.start_collector import collect_after_start, paused_until_start

APP = Path(__file__).resolve().parents[3] / "app"


def _start_that_fails(seen):
    with paused_until_start():
        seen.append(gc.isenabled())
        raise RuntimeError("the window never opened")


def test_the_collector_is_on_again_after_a_start_that_fails():
    assert gc.isenabled()
    seen = []
    with pytest.raises(RuntimeError, match="the window never opened"):
        _start_that_fails(seen)
    assert seen == [False]
    assert gc.isenabled()


def test_after_the_start_what_it_made_is_frozen_and_the_collector_is_on():
    frozen = gc.get_freeze_count()
    try:
        with paused_until_start():
            made = [[] for _ in range(1000)]
            collect_after_start()
            assert gc.isenabled()
        assert gc.get_freeze_count() >= frozen + len(made)
    finally:
        gc.unfreeze()


def test_no_other_module_of_the_app_switches_the_collector():
    switch = re.compile(r"\bgc\.(disable|enable|freeze|unfreeze)\(")
    switching = sorted(
        str(path.relative_to(APP))
        for path in APP.rglob("*.py")
        if switch.search(path.read_text(encoding="utf-8"))
    )
    assert switching == ["core/start_collector.py"]
