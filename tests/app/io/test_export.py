"""Off-screen images and animations: the same scene as the window, with no display needed."""

import os
import subprocess
import sys

import imageio.v3 as iio
import numpy as np
import pytest

import freerot as fr
from app.core.lesson import Lesson
from app.io import export

LESSON = Lesson(point=(0.2, 0.0, 0.0), direction=(1.0, 1.0, 1.0), angle=60.0)
SMALL = (320, 200)


def no_display_env():
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env.pop("VTK_DEFAULT_OPENGL_WINDOW", None)
    return env


def test_the_same_lesson_gives_the_same_pixels():
    first = export.render_image(LESSON, size=SMALL)
    second = export.render_image(LESSON, size=SMALL)
    assert first.shape == (200, 320, 3) and first.dtype == np.uint8
    np.testing.assert_array_equal(first, second)
    assert len(np.unique(first.reshape(-1, 3), axis=0)) > 50, "a scene, not a blank image"
    turned = export.render_image(LESSON.replace(angle=61.0), size=SMALL)
    assert np.any(turned != first)


def test_render_works_with_no_display_at_all(tmp_path):
    out = tmp_path / "a.png"
    command = [sys.executable, "-m", "app", "render", "--point", "0,0,0", "--direction", "1,1,1"]
    command += ["--angle", "60", "--size", "320x200", "-o", str(out)]
    result = subprocess.run(
        command, env=no_display_env(), capture_output=True, text=True, timeout=120
    )
    assert result.returncode == 0, result.stderr
    image = iio.imread(out)
    assert image.shape[:2] == (200, 320)
    assert oct(out.stat().st_mode & 0o777) != "0o600", "the file gets the usual permissions"


def test_render_imports_no_qt(tmp_path):
    code = (
        "import sys; from app.cli import main; "
        f"status = main(['render', '--direction', '0,0,1', '--angle', '30', '--size', '64x48', "
        f"'-o', r'{tmp_path / 'b.png'}']); "
        "assert status == 0; assert not [m for m in sys.modules if m.startswith('PySide6')], 'Qt'"
    )
    result = subprocess.run(
        [sys.executable, "-c", code],
        env=no_display_env(),
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 0, result.stderr


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        (
            ["--direction", "0,0,0", "--angle", "5", "-o", "x.png"],
            "--direction: expected a nonzero",
        ),
        (["--direction", "1,0,0", "-o", "x.jpg"], "-o: x.jpg: expected a file ending in .png"),
        (["--direction", "1,0,0", "--size", "800", "-o", "x.png"], "expected a size WIDTHxHEIGHT"),
        (["--direction", "1,0,0", "--step", "9", "-o", "x.png"], "--step: expected 0 to 7, got 9"),
        (
            ["--direction", "1,0,0", "--model", "cube", "-o", "x.png"],
            "--model: model: expected one",
        ),
        (["--direction", "1,0,0", "--model", "no.stl", "-o", "x.png"], "--model: no.stl: no such"),
        (
            ["--direction", "1,0,0", "--angle", "400", "-o", "x.png"],
            "--angle: expected -360 to 360",
        ),
        (["--lesson", "missing.json", "-o", "x.png"], "--lesson: missing.json: no such file"),
    ],
)
def test_bad_render_arguments_are_one_line_and_status_2(
    capsys, tmp_path, monkeypatch, arguments, message
):
    from app.cli import main

    monkeypatch.chdir(tmp_path)
    assert main(["render", *arguments]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and message in error, error
    assert not list(tmp_path.iterdir()), "nothing is written"


def test_step_frames_run_every_step_and_end_in_the_whole_rotation():
    frames = list(export.step_frames(LESSON, fps=10))
    assert (frames[0].step, frames[0].fraction) == (1, 0.0)
    assert (frames[-1].step, frames[-1].fraction) == (7, 1.0)
    assert {frame.step for frame in frames} == set(range(1, 8))
    assert len(frames) == round((7 * 1.0 + 6 * 0.3 + 1.0) * 10) + 1
    angles = list(export.angle_frames(LESSON, 0.0, 90.0, 4))
    assert [lesson.angle for lesson in angles] == [0.0, 30.0, 60.0, 90.0]


def test_a_gif_of_the_play_through(tmp_path):
    out = tmp_path / "steps.gif"
    frames = list(export.step_frames(LESSON.replace(method="frame"), fps=4))
    seen = []
    export.export_animation(
        frames, out, frames=len(frames), fps=4, size=SMALL, progress=lambda d, t: seen.append(d)
    )
    images = iio.imread(out, index=None)
    assert images.shape[1:3] == (200, 320)
    assert 2 <= len(images) <= len(frames)  # identical frames in the pauses may be merged
    assert seen == list(range(1, len(frames) + 1))
    assert [p.name for p in tmp_path.iterdir()] == ["steps.gif"]


def test_an_mp4_of_the_turn(tmp_path):
    out = tmp_path / "turn.mp4"
    frames = list(export.angle_frames(LESSON, 0.0, 60.0, 8))
    export.export_animation(frames, out, frames=8, fps=8, size=SMALL)
    import imageio.v2

    with imageio.v2.get_reader(out, format="FFMPEG") as reader:
        count = reader.count_frames()
        first = reader.get_data(0)
    assert first.shape == (200, 320, 3)
    assert count == 8


def test_a_cancelled_export_leaves_the_old_file_and_no_part(tmp_path):
    out = tmp_path / "turn.gif"
    out.write_bytes(b"old")
    frames = list(export.angle_frames(LESSON, 0.0, 60.0, 10))
    with pytest.raises(export.ExportCancelled, match="cancelled after 3 frames"):
        export.export_animation(
            frames, out, frames=10, fps=10, size=SMALL, progress=lambda d, t: d < 3
        )
    assert out.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["turn.gif"]


def test_export_refuses_bad_targets(tmp_path):
    frames = list(export.angle_frames(LESSON, 0.0, 60.0, 2))
    with pytest.raises(
        export.ExportError, match=r"expected a file ending in .gif or .mp4, got .avi"
    ):
        export.export_animation(frames, tmp_path / "a.avi", frames=2)
    with pytest.raises(
        export.ExportError, match="an MP4 needs an even width and height, got 321x200"
    ):
        export.export_animation(frames, tmp_path / "a.mp4", frames=2, size=(321, 200))
    with pytest.raises(export.ExportError, match=r"the folder .* does not exist"):
        export.render_image(LESSON, tmp_path / "none" / "a.png", size=SMALL)
    assert not list(tmp_path.iterdir())


def test_captions_name_the_step():
    from app.core.placement import caption

    assert caption(LESSON) == "Rotation by θ = 60° about the axis"
    assert caption(LESSON.replace(step=2)) == "Step 2 of 7: Rotate about X by α (45.0°)"
    assert caption(LESSON.replace(step=3, method="frame")).startswith("Step 3 of 5: Rotate about Z")
    assert fr.STEP_COUNTS["frame"] == 5


def _gif_blocks(data: bytes) -> tuple[bool, list[bool]]:
    """Whether the GIF has a global palette, and for each frame whether it has its own."""
    assert data[:6] == b"GIF89a"
    packed = data[10]
    position = 13 + (3 * 2 ** ((packed & 7) + 1) if packed & 0x80 else 0)
    local: list[bool] = []

    def skip_sub_blocks(at: int) -> int:
        while data[at]:
            at += data[at] + 1
        return at + 1

    while data[position] != 0x3B:
        if data[position] == 0x21:
            position = skip_sub_blocks(position + 2)
        else:
            assert data[position] == 0x2C, f"unexpected block {data[position]:#x}"
            flags = data[position + 9]
            local.append(bool(flags & 0x80))
            position += 10 + (3 * 2 ** ((flags & 7) + 1) if flags & 0x80 else 0)
            position = skip_sub_blocks(position + 1)
    return bool(packed & 0x80), local


def test_a_gif_has_one_palette_for_all_its_frames(tmp_path):
    out = tmp_path / "turn.gif"
    frames = list(export.angle_frames(LESSON, 0.0, 90.0, 6))
    export.export_animation(frames, out, frames=6, fps=10, size=SMALL)
    has_global, local = _gif_blocks(out.read_bytes())
    assert has_global and local == [False] * 6
    images = iio.imread(out, index=None)
    assert len(images) == 6
    assert np.abs(images[0].astype(int) - images[-1].astype(int)).mean() > 1.0, "the model turns"
    from app.io import models
    from app.scene.offscreen import OffscreenScene

    # The frame as a film draws it: a picture alone (render_image) frames its pose instead.
    with OffscreenScene(SMALL) as offscreen:
        drawn = offscreen.draw(frames[-1], models.model_mesh(frames[-1].model))
    # Mapped to the first frame's palette without dithering: near the rendered colours.
    assert np.abs(images[-1][..., :3].astype(int) - drawn.astype(int)).mean() < 6.0


def test_a_rendered_picture_frames_the_pose_it_shows_not_the_whole_film():
    from app.io import models
    from app.scene.offscreen import OffscreenScene

    lesson = Lesson(point=(6.0, 4.0, 0.0), direction=(1, 1, 1), angle=30.0, step=3)
    mesh = models.model_mesh(lesson.model)
    image = export.render_image(lesson, size=(320, 200), mesh=mesh)
    with OffscreenScene((320, 200)) as offscreen:
        alone = offscreen.draw(lesson, mesh, alone=True)
    with OffscreenScene((320, 200)) as offscreen:
        film = offscreen.draw(lesson, mesh)
    np.testing.assert_array_equal(image, alone)
    assert np.abs(image.astype(int) - film).max() > 0, "a film's frame is framed otherwise"
