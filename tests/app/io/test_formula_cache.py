"""Formula images on disk: found again by a later run, set again whenever the file is not whole."""

import os
import stat

import pytest

from app.io import formula_cache
from app.scene.formulas import FormulaError, render_formula

LATEX = r"$R = A\,R_z(\theta)\,A^{\mathsf{T}}$"
OTHER = r"$\cos\theta$"


@pytest.fixture
def folder(tmp_path):
    return tmp_path / "formulas"


@pytest.fixture
def cache(folder):
    return formula_cache.FormulaCache(folder)


def kept_files(folder):
    return sorted(path for path in folder.iterdir() if path.suffix == ".png")


def test_an_image_is_kept_and_read_back_instead_of_set_again(folder, cache):
    png = cache.png(LATEX, 14.0, "#000000", 96)
    assert png == render_formula(LATEX, 14.0, "#000000", 96)
    (kept,) = kept_files(folder)
    assert kept.read_bytes() == png
    # Another whole PNG in its place is what comes back: the file is read, not mathtext.
    other = render_formula(OTHER, 14.0, "#000000", 96)
    kept.write_bytes(other)
    assert cache.png(LATEX, 14.0, "#000000", 96) == other


def test_each_size_colour_and_resolution_is_its_own_image(folder, cache):
    shapes = ((14.0, "#000000", 96), (15.0, "#000000", 96), (14.0, "#fff", 96), (14.0, "#000", 192))
    for points, colour, dpi in shapes:
        cache.png(LATEX, points, colour, dpi)
    assert len(kept_files(folder)) == 4


@pytest.mark.parametrize(
    "content",
    [b"", b"\x89PNG\r\n\x1a\n" + b"\0" * 40, b"not a png at all", b"\x89PNG\r\n\x1a\ntruncated"],
    ids=["empty", "no end", "text", "cut short"],
)
def test_a_file_that_is_not_a_whole_png_is_set_again(folder, cache, content):
    png = cache.png(LATEX)
    (kept,) = kept_files(folder)
    kept.write_bytes(content)
    assert cache.png(LATEX) == png
    assert kept.read_bytes() == png


def test_a_fifo_or_a_folder_in_the_image_s_place_is_not_read(folder, cache):
    png = cache.png(LATEX)
    (kept,) = kept_files(folder)
    kept.unlink()
    os.mkfifo(kept)
    # Reading a FIFO would wait for a writer for ever: the image is set again in its place.
    assert cache.png(LATEX) == png
    assert stat.S_ISREG(kept.stat().st_mode) and kept.read_bytes() == png
    kept.unlink()
    kept.mkdir()
    assert cache.png(LATEX) == png


def test_a_folder_that_cannot_be_written_leaves_the_images_in_memory(tmp_path):
    blocked = tmp_path / "file"
    blocked.write_text("a file where the folder would go")
    cache = formula_cache.FormulaCache(blocked / "formulas")
    assert cache.png(LATEX) == render_formula(LATEX)
    assert blocked.read_text() == "a file where the folder would go"


def test_bad_latex_is_refused_and_not_kept(folder, cache):
    with pytest.raises(FormulaError, match="expected mathtext LaTeX"):
        cache.png(r"$\frac{1$")
    assert not folder.exists() or kept_files(folder) == []


def test_a_full_folder_is_pruned_to_three_quarters_oldest_first(tmp_path):
    for number in range(12):
        path = tmp_path / f"{number:02}.png"
        path.write_bytes(b"x")
        os.utime(path, (1000 + number, 1000 + number))
    (tmp_path / "notes.txt").write_text("not an image")
    assert formula_cache.prune(tmp_path, limit=8) == 6
    assert [path.name for path in kept_files(tmp_path)] == [f"{n:02}.png" for n in range(6, 12)]
    assert (tmp_path / "notes.txt").exists()
    assert formula_cache.prune(tmp_path, limit=8) == 0


def test_without_a_folder_nothing_is_written(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert formula_cache.FormulaCache(None).png(LATEX).startswith(b"\x89PNG")
    assert list(tmp_path.iterdir()) == []


def test_a_part_a_killed_write_left_is_removed_once_stale(tmp_path):
    stale, fresh = tmp_path / ".abc.part", tmp_path / ".def.part"
    for path in (stale, fresh):
        path.write_bytes(b"\x89PNG half")
    os.utime(stale, (1000, 1000))
    assert formula_cache.prune(tmp_path, now=1000 + formula_cache.STALE_SECONDS + 1) == 1
    assert not stale.exists() and fresh.exists()
