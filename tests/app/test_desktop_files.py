"""The desktop entry and the AppStream metainfo under share/ agree with the app, and validate.

Across modules: the files under ``share/`` against ``app.qt.about`` and the
version of ``freerot``.
"""

import configparser
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

import freerot as fr

ROOT = Path(__file__).resolve().parents[2]
APP_ID = "io.github.freerot.freerot"
DESKTOP = ROOT / "share" / "applications" / f"{APP_ID}.desktop"
METAINFO = ROOT / "share" / "metainfo" / f"{APP_ID}.metainfo.xml"


def test_the_desktop_entry_runs_the_command_with_the_icon():
    entry = configparser.ConfigParser(interpolation=None)
    entry.optionxform = str
    entry.read(DESKTOP, encoding="utf-8")
    section = entry["Desktop Entry"]
    assert section["Exec"].split()[0] == "freerot"
    assert section["Icon"] == APP_ID
    assert "Education" in section["Categories"].split(";")


def test_the_metainfo_names_the_entry_the_licence_and_this_version():
    root = ET.parse(METAINFO).getroot()
    assert root.findtext("id") == APP_ID
    assert root.findtext("project_license") == "MIT"
    assert root.find("launchable").text == DESKTOP.name
    assert root.find("releases/release").get("version") == fr.__version__


def test_the_app_id_is_the_one_qt_reports():
    from app.qt import about

    assert about.APPLICATION_ID == APP_ID


@pytest.mark.parametrize(
    ("tool", "args", "path"),
    [
        ("desktop-file-validate", (), DESKTOP),
        ("appstreamcli", ("validate", "--no-net"), METAINFO),
    ],
)
def test_the_files_validate(tool, args, path):
    if shutil.which(tool) is None:
        pytest.skip(f"{tool} is not installed (scripts/system-deps.sh installs it)")
    result = subprocess.run([tool, *args, path], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stdout + result.stderr
