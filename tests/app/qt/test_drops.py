"""Which dropped files the window opens: one local lesson or mesh, nothing else."""

from PySide6.QtCore import QMimeData, QUrl

from app.qt.drops import dropped_path


def _dropped(*urls: QUrl) -> QMimeData:
    data = QMimeData()
    data.setUrls(list(urls))
    return data


def test_one_local_lesson_or_mesh_is_opened_and_nothing_else(tmp_path):
    lesson, mesh = tmp_path / "lesson.json", tmp_path / "part.STL"
    for path in (lesson, mesh):
        path.write_text("", encoding="utf-8")
    assert dropped_path(_dropped(QUrl.fromLocalFile(str(lesson)))) == str(lesson)
    assert dropped_path(_dropped(QUrl.fromLocalFile(str(mesh)))) == str(mesh)
    both = _dropped(QUrl.fromLocalFile(str(lesson)), QUrl.fromLocalFile(str(mesh)))
    assert dropped_path(both) is None, "two files at once"
    assert dropped_path(_dropped(QUrl.fromLocalFile(str(tmp_path / "notes.txt")))) is None
    assert dropped_path(_dropped(QUrl("https://example.org/part.stl"))) is None
