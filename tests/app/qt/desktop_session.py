"""A desktop of its own for a test: Xvfb, openbox, the window, and real keys from xdotool.

Focus, full screen and the scene's redraws depend on a window manager and on
key events that come through the X server as a user's do, not on events a
test posts into Qt. A :class:`Desktop` starts a private X screen of a given
size, openbox on it, and :mod:`tests.app.qt.desktop_driver` in it; keys go
in with ``xdotool key`` and the window answers questions on a pipe.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
#: The longest a test waits for the window to do what the keys asked, in seconds.
PATIENCE = 20.0


def missing_programs() -> list[str]:
    """The programs a desktop needs that are not installed."""
    return [name for name in ("Xvfb", "openbox", "xdotool", "xprop") if shutil.which(name) is None]


class Desktop:
    """An X screen with openbox and the freerot window on it.

    Parameters
    ----------
    width, height : int
        The screen's size in pixels.
    folder : Path
        Where the window's settings file is kept.
    scale : str
        ``QT_SCALE_FACTOR`` for the window.
    """

    def __init__(self, width: int, height: int, folder: Path, scale: str = "1") -> None:
        self._processes: list[subprocess.Popen[str]] = []
        read, write = os.pipe()
        server = subprocess.Popen(
            [
                "Xvfb",
                "-displayfd",
                str(write),
                "-screen",
                "0",
                f"{width}x{height}x24",
                "-nolisten",
                "tcp",
            ],
            pass_fds=(write,),
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            text=True,
        )
        os.close(write)
        self._processes.append(server)
        with os.fdopen(read) as pipe:
            number = pipe.readline().strip()
        if not number:
            self.close()
            raise RuntimeError("Xvfb did not start")
        self.environment = {
            **os.environ,
            "DISPLAY": f":{number}",
            "QT_QPA_PLATFORM": "xcb",
            "QT_SCALE_FACTOR": scale,
            "LIBGL_ALWAYS_SOFTWARE": "1",
        }
        self.environment.pop("WAYLAND_DISPLAY", None)
        try:
            self._manager_log = folder / "openbox.log"
            self._wait_for_manager()
            self.window = self._start(
                [sys.executable, "-m", "tests.app.qt.desktop_driver", str(folder / "settings.ini")]
            )
            self.wait_for(
                lambda state: state["active"] and state["scene_colours"] > 2, "a shown scene"
            )
        except BaseException:
            self.close()
            raise

    def _start(self, command: list[str], quiet: bool = False) -> subprocess.Popen[str]:
        sink = subprocess.DEVNULL if quiet else subprocess.PIPE
        process = subprocess.Popen(
            command,
            cwd=ROOT,
            env=self.environment,
            stdin=subprocess.PIPE if not quiet else subprocess.DEVNULL,
            stdout=sink,
            stderr=subprocess.DEVNULL,
            text=True,
        )
        self._processes.append(process)
        return process

    def _wait_for_manager(self) -> None:
        # The window must be mapped after the manager runs and says what it supports,
        # which Qt reads once, when it connects; else it stays unmanaged.
        deadline = time.monotonic() + PATIENCE
        manager: subprocess.Popen[str] | None = None
        while time.monotonic() < deadline:
            if manager is None or manager.poll() is not None:
                # An openbox that ended at once (its display not yet taking clients) is
                # started again.
                with open(self._manager_log, "a") as log:
                    manager = subprocess.Popen(
                        ["openbox"], env=self.environment, stdout=log, stderr=log, text=True
                    )
                self._processes.append(manager)
            supported = subprocess.run(
                ["xprop", "-root", "_NET_SUPPORTED"],
                env=self.environment,
                capture_output=True,
                text=True,
            ).stdout
            if "_NET_WM_STATE_FULLSCREEN" in supported:
                return
            time.sleep(0.1)
        raise RuntimeError(f"openbox did not start: {self._manager_log.read_text()[-2000:]}")

    def ask(self, question: str) -> object:
        """Ask the window a question (see :mod:`tests.app.qt.desktop_driver`)."""
        assert self.window.stdin is not None and self.window.stdout is not None
        self.window.stdin.write(question + "\n")
        self.window.stdin.flush()
        line = self.window.stdout.readline()
        if not line:
            raise RuntimeError(f"the window ended with status {self.window.wait(5)}")
        return json.loads(line)

    def report(self) -> dict:
        """Where the focus is, the lesson, and the scene as shown now."""
        answer = self.ask("report")
        assert isinstance(answer, dict)
        return answer

    def wait_for(self, condition: Callable[[dict], bool], what: str = "") -> dict:
        """The first report for which ``condition`` holds; fails after :data:`PATIENCE` s."""
        deadline = time.monotonic() + PATIENCE
        state = self.report()
        while not condition(state):
            if time.monotonic() > deadline:
                raise AssertionError(f"waited in vain for {what or condition}: {state}")
            time.sleep(0.05)
            state = self.report()
        return state

    def key(self, *keys: str, delay_ms: int = 60) -> None:
        """Press and release each key in turn, ``delay_ms`` apart, as a keyboard would."""
        command = ["xdotool", "key", "--delay", str(delay_ms), *keys]
        subprocess.run(command, env=self.environment, check=True)

    def type(self, text: str) -> None:
        """Type ``text`` as a keyboard would."""
        subprocess.run(["xdotool", "type", "--delay", "60", text], env=self.environment, check=True)

    def click(self, name: str) -> None:
        """Click a named control (see :func:`tests.app.qt.desktop_driver.controls`)."""
        answer = self.ask(f"where {name}")
        assert isinstance(answer, list)
        x, y = answer
        subprocess.run(
            ["xdotool", "mousemove", "--sync", str(x), str(y), "click", "1"],
            env=self.environment,
            check=True,
        )

    def shot(self, path: Path) -> Path:
        """The whole screen saved at ``path``."""
        self.ask(f"shot {path}")
        return path

    def close(self) -> None:
        """End the window, openbox and the X server, last started first."""
        for process in reversed(self._processes):
            if process.stdin is not None:
                process.stdin.close()  # the window ends when its questions do
            else:
                process.terminate()
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                process.terminate()
                try:
                    process.wait(timeout=5)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.wait()
            if process.stdout is not None:
                process.stdout.close()

    def __enter__(self) -> Desktop:
        return self

    def __exit__(self, *_: object) -> None:
        self.close()
