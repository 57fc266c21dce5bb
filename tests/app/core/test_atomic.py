"""Atomic writes to hostile targets: special files, links and the longest names."""

import os
import stat
from pathlib import Path

import pytest

from app.core import atomic
from app.core.lesson import Lesson, LessonError, load_lesson, save_lesson

needs_fifo = pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="this system has no FIFOs")
needs_root = pytest.mark.skipif(
    not hasattr(os, "geteuid") or os.geteuid() != 0, reason="mknod of a device needs root"
)


def refusal(target, kind):
    return f"{target.name}: cannot be written (it is {kind}, expected a regular file or a new name)"


@needs_fifo
def test_a_fifo_is_refused_and_stays_a_fifo(tmp_path):
    fifo = tmp_path / "lesson.json"
    os.mkfifo(fifo)
    with pytest.raises(LessonError) as caught:
        save_lesson(Lesson(), fifo)
    assert str(caught.value) == refusal(fifo, "a FIFO")
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["lesson.json"]


@needs_root
def test_a_device_node_is_refused_and_stays_a_device(tmp_path):
    device = tmp_path / "lesson.json"
    os.mknod(device, stat.S_IFCHR | 0o600, os.makedev(1, 3))  # a /dev/null of its own
    with pytest.raises(LessonError) as caught:
        save_lesson(Lesson(), device)
    assert str(caught.value) == refusal(device, "a character device")
    assert stat.S_ISCHR(os.lstat(device).st_mode)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["lesson.json"]


def test_a_folder_is_refused_naming_the_path(tmp_path):
    folder = tmp_path / "lesson.json"
    folder.mkdir()
    with pytest.raises(atomic.UnsuitableTarget) as caught:
        atomic.write_atomically(folder, lambda temporary: temporary.write_text("x"))
    assert str(caught.value) == (
        f"cannot save to {folder}: it is a folder, expected a regular file or a new name"
    )
    assert folder.is_dir() and sorted(p.name for p in tmp_path.iterdir()) == ["lesson.json"]


def test_a_save_to_a_symlink_writes_the_lesson_it_leads_to(tmp_path):
    (tmp_path / "shared").mkdir()
    (tmp_path / "class").mkdir()
    real = tmp_path / "shared" / "lesson.json"
    link = tmp_path / "class" / "lesson.json"
    save_lesson(Lesson(angle=10.0), real)
    os.symlink(real, link)
    save_lesson(Lesson(angle=20.0), link)
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert load_lesson(real).angle == 20.0
    assert [p.name for p in (tmp_path / "shared").iterdir()] == ["lesson.json"]
    assert [p.name for p in (tmp_path / "class").iterdir()] == ["lesson.json"]


def test_a_symlink_to_a_new_name_makes_that_file_and_one_to_a_fifo_is_refused(tmp_path):
    dangling = tmp_path / "link.json"
    os.symlink(tmp_path / "new.json", dangling)
    save_lesson(Lesson(angle=5.0), dangling)
    assert dangling.is_symlink() and load_lesson(tmp_path / "new.json").angle == 5.0
    if hasattr(os, "mkfifo"):
        os.mkfifo(tmp_path / "pipe")
        os.symlink(tmp_path / "pipe", tmp_path / "to-pipe.json")
        with pytest.raises(LessonError, match="it is a FIFO"):
            save_lesson(Lesson(), tmp_path / "to-pipe.json")


def test_a_hard_linked_lesson_is_written_in_place_and_every_name_sees_it(tmp_path):
    first = tmp_path / "lesson.json"
    second = tmp_path / "copy for the class.json"
    save_lesson(Lesson(angle=10.0), first)
    os.link(first, second)
    os.chmod(first, 0o640)
    save_lesson(Lesson(angle=20.0, title="T" * 5000), second)
    assert os.stat(first).st_ino == os.stat(second).st_ino and os.stat(first).st_nlink == 2
    assert load_lesson(first) == Lesson(angle=20.0, title="T" * 5000)
    save_lesson(Lesson(angle=30.0), first)  # shorter: the old tail must not stay
    assert load_lesson(second) == Lesson(angle=30.0)
    assert stat.S_IMODE(os.stat(first).st_mode) == 0o640
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([first.name, second.name])


def _name_of_bytes(size, character="n", suffix=".json"):
    stem = character * ((size - len(suffix)) // len(character.encode()))
    name = stem + suffix
    assert len(name.encode()) == size
    return name


@pytest.mark.parametrize("character", ["n", "é"])
@pytest.mark.parametrize("size", [233, 234, 254, 255])
def test_a_lesson_with_a_name_of_up_to_255_bytes_is_saved(tmp_path, size, character):
    if character == "é" and (size - len(".json")) % 2:
        size -= 1
    target = tmp_path / _name_of_bytes(size, character)
    save_lesson(Lesson(angle=7.0), target)
    save_lesson(Lesson(angle=8.0), target)  # over an old file, too
    assert load_lesson(target).angle == 8.0
    assert [p.name for p in tmp_path.iterdir()] == [target.name]


def test_a_temporary_name_fits_whatever_the_target_name(tmp_path):
    for name in [_name_of_bytes(255), "x." + "s" * 253, "é" * 127, ".json", "a"]:
        prefix, suffix = atomic.temporary_affixes(tmp_path / name)
        assert len((prefix + "abcd1234" + suffix).encode()) <= 255, name
        temporary = tmp_path / (prefix + "abcd1234" + suffix)
        # Still this module's, so that a killed save's file is cleaned up.
        assert atomic._TEMPORARY.fullmatch(temporary.name), temporary.name


def test_check_writable_leaves_no_file_and_refuses_a_folder_that_takes_none(tmp_path):
    new = tmp_path / "new.xml"
    assert atomic.check_writable(new) == atomic.resolve_target(new)
    assert list(tmp_path.iterdir()) == []
    if os.path.isdir("/proc/self"):
        with pytest.raises(OSError, match=r"\[Errno \d+\]"):
            atomic.check_writable(Path("/proc/freerot-new.xml"))
