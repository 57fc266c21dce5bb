"""The exported web page, opened in a real headless chromium with the network cut off."""

import io
import json
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest
import pyvista as pv

import freerot as fr
from app.cli import main
from app.core.lesson import Lesson
from app.io import models, web_export
from app.io.web_export import WebExportError, build_page, export_html

CHROMIUM = Path("/usr/bin/chromium")
# Debian's chromium; playwright's own browser download is not needed.
BROWSER_ARGS = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox"]
HOSTILE_TITLE = '</script><script>window.hacked = 1</script><img src=x onerror="window.hacked=2">'


@pytest.fixture(scope="module")
def browser():
    if not CHROMIUM.exists():
        pytest.skip("chromium is not installed (scripts/system-deps.sh installs it)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        chromium = playwright.chromium.launch(executable_path=str(CHROMIUM), args=BROWSER_ARGS)
        yield chromium
        chromium.close()


class Page:
    """An exported page open in the browser, with everything it logged or asked for."""

    def __init__(self, browser, path):
        self.context = browser.new_context(viewport={"width": 900, "height": 600}, offline=True)
        self.messages = []
        self.requests = []
        self.page = self.context.new_page()
        self.page.on("console", lambda m: self.messages.append((m.type, m.text)))
        self.page.on("pageerror", lambda e: self.messages.append(("pageerror", str(e))))
        self.page.on("request", lambda r: self.requests.append(r.url))
        self.page.goto(path.as_uri())
        self.wait_until("window.freerot && window.freerot.ready")

    def js(self, expression, *args):
        return self.page.evaluate(expression, *args)

    def wait_until(self, expression, seconds=10.0):
        # Polled from here: playwright's wait_for_function evaluates strings, which the
        # page's Content-Security-Policy (no 'unsafe-eval') rightly refuses.
        for _ in range(int(seconds / 0.05)):
            if self.js(expression):
                return
            self.page.wait_for_timeout(50)
        raise AssertionError(f"the page never came to {expression}")

    def set_slider(self, degrees):
        self.js(
            """(value) => { const s = document.getElementById('angle');
               s.value = String(value); s.dispatchEvent(new Event('input')); }""",
            degrees,
        )

    def canvas_image(self):
        self.js("window.freerot.renderNow()")
        return iio.imread(io.BytesIO(self.page.locator("#canvas").screenshot()))


@pytest.fixture(scope="module")
def lesson():
    return Lesson(
        point=(0.4, -0.2, 0.3), direction=(1.0, 2.0, 3.0), angle=60.0, title=HOSTILE_TITLE
    )


@pytest.fixture(scope="module")
def page(browser, lesson, tmp_path_factory):
    path = tmp_path_factory.mktemp("web") / "lesson.html"
    export_html(lesson, path)
    opened = Page(browser, path)
    yield opened
    opened.context.close()


def test_the_page_loads_offline_without_errors_and_draws_with_webgl(page):
    assert page.js("window.freerot.webgl") is True
    assert [m for m in page.messages if m[0] in ("error", "warning", "pageerror")] == []
    # The page itself and nothing else: no script, font or image is fetched.
    assert [url for url in page.requests if not url.startswith("file://")] == []
    assert len(page.requests) == 1


def test_a_hostile_title_is_shown_as_text_and_runs_nothing(page):
    assert page.js("window.hacked") is None
    assert page.js("document.getElementById('title').textContent") == HOSTILE_TITLE


def test_the_slider_gives_freerots_r_and_m(page, lesson):
    for degrees in (-360.0, -270.0, -180.0, -90.0, -37.3, 0.0, 12.5, 90.0, 180.0, 271.1, 360.0):
        page.set_slider(degrees)
        shown = page.js("window.freerot.shown")
        assert page.js("window.freerot.state.angle") == degrees
        expected = fr.matrix_from_axis_angle(lesson.direction, degrees, degrees=True)
        np.testing.assert_allclose(shown["rotation"], expected, rtol=0, atol=1e-12)
        whole = fr.transform_about_axis(lesson.axis, degrees, degrees=True)
        np.testing.assert_allclose(shown["matrix"], whole, rtol=0, atol=1e-12)


ANGLES = (-200.0, -90.0, 0.0, 45.0, 180.0, 300.0)
FRACTIONS = (0.0, 0.3, 0.5, 1.0)
# Every step part-way and every product, for each angle, in one call to the page.
PAGE_STEPS = """([method, angles, fractions]) => angles.map((d) =>
    window.freerot.data.methods[method].map((_, i) => fractions.map((t) => [
        window.freerot.stepAt(method, i + 1, t, d),
        window.freerot.product(method, i + 1, t, d),
    ])))"""


@pytest.mark.parametrize("method", fr.DECOMPOSITIONS)
def test_every_step_part_way_is_freerots_step_at(page, lesson, method):
    got = page.js(PAGE_STEPS, [method, ANGLES, FRACTIONS])
    for degrees, per_step in zip(ANGLES, got, strict=True):
        decomposition = fr.decompose(lesson.axis, degrees, method, degrees=True)
        for k, (step, per_t) in enumerate(zip(decomposition.steps, per_step, strict=True), start=1):
            for t, (at, product) in zip(FRACTIONS, per_t, strict=True):
                np.testing.assert_allclose(at, step.at(t), rtol=0, atol=1e-12)
                np.testing.assert_allclose(product, decomposition.product(k, t), rtol=0, atol=1e-12)
            np.testing.assert_allclose(product, step_product(decomposition, k), rtol=0, atol=1e-12)


def step_product(decomposition, k):
    matrix = np.eye(4)
    for step in decomposition.steps[:k]:
        matrix = step.matrix @ matrix
    return matrix


def test_next_and_previous_carry_the_scene_through_the_steps(page, lesson):
    page.js("window.freerot.set({angle: 60, method: 'composite', step: 0, fraction: 1})")
    decomposition = fr.decompose(lesson.axis, 60.0, "composite", degrees=True)
    page.page.click("#next")
    page.wait_until("window.freerot.state.step === 1 && window.freerot.state.fraction === 1")
    np.testing.assert_allclose(
        page.js("window.freerot.shown.matrix"), decomposition.steps[0].matrix, atol=1e-12
    )
    page.js("window.freerot.set({step: 3, fraction: 1})")
    page.page.click("#next")
    page.wait_until("window.freerot.state.step === 4 && window.freerot.state.fraction === 1")
    np.testing.assert_allclose(
        page.js("window.freerot.shown.matrix"), decomposition.product(4), atol=1e-12
    )
    assert (
        page.js("document.getElementById('caption').textContent")
        == "Step 4 of 7: Rotate about Z by θ (60.0°)"
    )
    page.page.click("#previous")
    page.wait_until("window.freerot.state.step === 3 && window.freerot.state.fraction === 1")
    np.testing.assert_allclose(
        page.js("window.freerot.shown.matrix"), decomposition.product(3), atol=1e-12
    )
    page.js("window.freerot.set({step: 0, fraction: 1})")


def test_the_picture_is_not_blank_and_changes_with_the_angle(page):
    page.js("window.freerot.set({step: 0, fraction: 1})")
    page.set_slider(30.0)
    first = page.canvas_image()
    page.set_slider(150.0)
    second = page.canvas_image()
    for image in (first, second):
        colours = np.unique(image[..., :3].reshape(-1, 3), axis=0)
        assert len(colours) > 200
        not_white = np.any(image[..., :3] < 235, axis=-1).mean()
        assert 0.03 < not_white < 0.8
    changed = np.any(np.abs(first.astype(int) - second.astype(int)) > 40, axis=-1).mean()
    assert changed > 0.01


def test_a_mouse_drag_and_a_finger_drag_turn_the_view(page):
    box = page.page.locator("#canvas").bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    start = page.js("window.freerot.camera()")
    page.page.mouse.move(x, y)
    page.page.mouse.down()
    page.page.mouse.move(x + 120, y + 30, steps=6)
    page.page.mouse.up()
    by_mouse = page.js("window.freerot.camera()")
    assert np.linalg.norm(np.subtract(by_mouse, start)) > 0.1
    # One finger on a touch screen: the browser sends pointer events of type "touch".
    touch = page.context.new_cdp_session(page.page)
    for kind, dx in (("touchStart", 0), ("touchMove", 40), ("touchMove", 80), ("touchEnd", 80)):
        points = [] if kind == "touchEnd" else [{"x": x + dx, "y": y}]
        touch.send("Input.dispatchTouchEvent", {"type": kind, "touchPoints": points})
    by_finger = page.js("window.freerot.camera()")
    assert np.linalg.norm(np.subtract(by_finger, by_mouse)) > 0.1
    # The view turns about the model: the model's matrices stay as they were.
    np.testing.assert_allclose(
        page.js("window.freerot.shown.rotation"),
        fr.matrix_from_axis_angle(
            (1.0, 2.0, 3.0), page.js("window.freerot.state.angle"), degrees=True
        ),
        atol=1e-12,
    )


@pytest.fixture(scope="module")
def degenerate_page(browser, tmp_path_factory):
    # Along −Z: the composite's α is 0 and β a half turn; A is not the identity.
    lesson = Lesson(point=(1.0, 0.0, 0.0), direction=(0.0, 0.0, -2.0), angle=90.0, model="die")
    path = tmp_path_factory.mktemp("web") / "die.html"
    export_html(lesson, path)
    opened = Page(browser, path)
    yield opened, lesson
    opened.context.close()


@pytest.mark.parametrize("method", fr.DECOMPOSITIONS)
def test_steps_agree_for_an_axis_along_minus_z(degenerate_page, method):
    page, lesson = degenerate_page
    assert [m for m in page.messages if m[0] in ("error", "warning", "pageerror")] == []
    decomposition = fr.decompose(lesson.axis, 90.0, method, degrees=True)
    for k, step in enumerate(decomposition.steps, start=1):
        for t in (0.5, 1.0):
            got = page.js("([m, k, t]) => window.freerot.stepAt(m, k, t, 90)", [method, k, t])
            np.testing.assert_allclose(got, step.at(t), rtol=0, atol=1e-12)


def test_a_large_model_is_decimated_and_the_page_says_so(tmp_path):
    sphere = pv.Sphere(theta_resolution=100, phi_resolution=52).triangulate()
    assert sphere.n_cells == 10_000
    path = tmp_path / "big.html"
    page = export_html(Lesson(), path, mesh=sphere, limit=2_000)
    assert page.decimated and page.model_triangles == 10_000
    assert 1_500 <= page.triangles <= 2_000
    data = page_data_of(path)
    assert data["model"]["triangles"] == page.triangles
    assert data["model"]["model_triangles"] == 10_000
    assert page.size == path.stat().st_size


def page_data_of(path):
    text = path.read_text(encoding="utf-8")
    start = text.index('type="application/json">') + len('type="application/json">')
    return json.loads(text[start : text.index("</script>", start)])


def test_a_bad_target_or_limit_is_an_error_and_the_old_file_stays(tmp_path):
    old = tmp_path / "lesson.html"
    old.write_text("the old page", encoding="utf-8")
    with pytest.raises(WebExportError, match="expected a whole number of at least 100, got 5"):
        export_html(Lesson(), old, limit=5)
    assert old.read_text(encoding="utf-8") == "the old page"
    with pytest.raises(WebExportError, match=r"expected a .html file, got .png"):
        export_html(Lesson(), tmp_path / "lesson.png")
    (tmp_path / "folder.html").mkdir()
    with pytest.raises(WebExportError, match="expected a file, got a folder"):
        export_html(Lesson(), tmp_path / "folder.html")


def test_the_page_inlines_three_and_its_licence_is_vendored():
    vendor = Path(web_export.__file__).parent / "web" / "vendor"
    assert "MIT License" in (vendor / "three-LICENSE").read_text(encoding="utf-8")
    page = build_page(Lesson(model="letter F"))
    assert "http://" not in page.split("three.js", 1)[0]  # nothing before the bundle links out
    assert page.count("<script") == 3 and "src=" not in page.split("<script", 1)[1][:40]


def test_the_command_writes_the_page(tmp_path, capsys):
    target = tmp_path / "die.html"
    status = main(
        [
            "export-html",
            "--direction",
            "1,1,1",
            "--angle",
            "-45",
            "--model",
            "die",
            "-o",
            str(target),
        ]
    )
    assert status == 0
    out = capsys.readouterr().out
    assert out.startswith(f"{target}: 0.") and "1,052 triangles" in out
    data = page_data_of(target)
    assert data["angle"] == -45.0 and data["model_name"] == "die"


def test_the_command_reports_a_bad_target_in_one_line(tmp_path, capsys):
    status = main(["export-html", "--direction", "1,1,1", "-o", str(tmp_path / "a.png")])
    assert status == 2
    err = capsys.readouterr().err
    assert err == "freerot export-html: error: -o: a.png: expected a .html file, got .png\n"
    status = main(
        [
            "export-html",
            "--direction",
            "1,1,1",
            "--max-triangles",
            "3",
            "-o",
            str(tmp_path / "a.html"),
        ]
    )
    assert status == 2
    assert "--max-triangles: expected at least 100, got 3" in capsys.readouterr().err


def test_the_command_reports_a_missing_model_in_one_line(tmp_path, capsys):
    missing = tmp_path / "gone.stl"
    status = main(
        [
            "export-html",
            "--direction",
            "1,1,1",
            "--model",
            str(missing),
            "-o",
            str(tmp_path / "a.html"),
        ]
    )
    assert status == 2
    err = capsys.readouterr().err
    assert err.startswith("freerot export-html: error: --model: gone.stl") and err.count("\n") == 1
    assert not (tmp_path / "a.html").exists()


def test_the_command_reads_a_saved_lesson(tmp_path, capsys):
    from app.core.lesson import save_lesson

    saved = tmp_path / "lesson.json"
    save_lesson(Lesson(direction=(0.0, 1.0, 0.0), angle=120.0, method="frame", step=2), saved)
    target = tmp_path / "out.html"
    assert main(["export-html", str(saved), "-o", str(target)]) == 0
    data = page_data_of(target)
    assert (data["method"], data["step"], data["angle"]) == ("frame", 2, 120.0)


def test_the_page_draws_in_the_palette_it_is_given():
    from app.core.palette import CLASSIC, DEFAULT

    mesh = pv.Cube().triangulate()
    lesson = Lesson(point=(0.0, 0.0, 0.0), direction=(0.0, 0.0, 1.0), angle=30.0)
    assert web_export.page_data(lesson, mesh)["palette"]["world"] == list(DEFAULT.world)
    classic = web_export.page_data(lesson, mesh, colours=CLASSIC)["palette"]
    assert classic["world"] == list(CLASSIC.world) and classic["frame"] == list(CLASSIC.frame)
    assert classic["axis"] == CLASSIC.axis and classic["orbit"] == CLASSIC.orbit


@pytest.fixture(scope="module")
def app_scene(lesson):
    """The app's own scene, off-screen, for the matrices its actors are drawn with."""
    from app.scene.scene import Scene

    plotter = pv.Plotter(off_screen=True, window_size=(320, 240))
    scene = Scene(plotter)
    scene.show(lesson, models.builtin_model(lesson.model), render=False)
    yield scene
    plotter.close()


def _app_transforms(scene, lesson):
    scene.show(lesson, render=False)
    actors = scene.actors
    return {
        "model": actors["model"].user_matrix,
        "moving": actors["orbit_marker"].user_matrix,
        "carried": actors["axis"].user_matrix,
        "frame": actors["frame_a"].user_matrix,
    }


@pytest.mark.parametrize("method", fr.DECOMPOSITIONS)
def test_the_page_draws_every_step_with_the_apps_matrices_the_triad_not_turned_by_theta(
    page, lesson, app_scene, method
):
    page.js("window.freerot.set({angle: 60, step: 0, fraction: 1})")
    page.page.select_option("#method", method)
    page.wait_until(f"window.freerot.state.method === '{method}'")
    count = len(fr.decompose(lesson.axis, 60.0, method, degrees=True).steps)
    shown = lesson.replace(angle=60.0, method=method)
    for step in range(count + 1):
        if step:
            page.page.click("#next")
            page.wait_until(
                f"window.freerot.state.step === {step} && window.freerot.state.fraction === 1"
            )
        drawn = page.js("window.freerot.transforms()")
        expected = _app_transforms(app_scene, shown.replace(step=step, fraction=1.0))
        for name, matrix in expected.items():
            np.testing.assert_allclose(
                np.reshape(drawn[name], (4, 4)), matrix, atol=1e-6, err_msg=f"{name} at {step}"
            )
    # The frame triad is frame A carried by the steps: after the last it is A again.
    np.testing.assert_allclose(np.reshape(drawn["frame"], (4, 4)), np.eye(4), atol=1e-6)
    # Part-way through the turn by θ, as a play shows it.
    turn = 4 if method == "composite" else 3
    page.js(f"window.freerot.set({{step: {turn}, fraction: 0.5}})")
    drawn = page.js("window.freerot.transforms()")
    expected = _app_transforms(app_scene, shown.replace(step=turn, fraction=0.5))
    for name, matrix in expected.items():
        np.testing.assert_allclose(np.reshape(drawn[name], (4, 4)), matrix, atol=1e-6)
    page.js("window.freerot.set({method: 'composite', step: 0, fraction: 1})")


# The common mistakes on the page: the same wrong matrices as the app, at the slider's θ.

from app.core import mistakes  # noqa: E402
from tests.app.core.paper_factors import independent_wrong  # noqa: E402

MISTAKE_LESSON = Lesson(point=(0.4, -0.2, 0.3), direction=(1.0, 2.0, 3.0), angle=50.0)
ONE_TURN_MISTAKES = [m.name for m in mistakes.MISTAKES if not m.second_turn]


@pytest.fixture(scope="module")
def mistake_page(browser, tmp_path_factory):
    path = tmp_path_factory.mktemp("web") / "mistake.html"
    export_html(MISTAKE_LESSON.replace(mistake="ry-sign"), path)
    opened = Page(browser, path)
    yield opened
    opened.context.close()


def test_the_page_builds_every_mistake_as_the_app_and_the_papers_factors(mistake_page):
    lesson = MISTAKE_LESSON
    for degrees in (-200.0, -37.3, 50.0, 90.0, 300.0):
        turn = mistakes.Turn(lesson.point, lesson.direction, degrees)
        for name in ONE_TURN_MISTAKES:
            got = mistake_page.js("([n, d]) => window.freerot.mistakeMatrix(n, d)", [name, degrees])
            expected = independent_wrong(name, lesson.point, lesson.direction, degrees)
            np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9, err_msg=name)
            np.testing.assert_allclose(
                got, mistakes.wrong_matrix(name, turn), rtol=0, atol=1e-9, err_msg=name
            )


def test_the_mistakes_ghost_is_drawn_with_its_matrix_and_its_entries_marked(mistake_page):
    mistake_page.set_slider(50.0)
    assert [m for m in mistake_page.messages if m[0] in ("error", "pageerror")] == []
    reading = mistakes.read_mistake("ry-sign", mistakes.Turn((0.4, -0.2, 0.3), (1, 2, 3), 50.0))
    drawn = mistake_page.js("window.freerot.transforms()")["mistake"]
    np.testing.assert_allclose(np.reshape(drawn, (4, 4)), reading.wrong, rtol=0, atol=1e-6)
    assert mistake_page.js("window.freerot.mistakeGhostShown()") is True
    shown = mistake_page.js("window.freerot.shown")
    assert [tuple(entry) for entry in shown["mistake_differing"]] == list(reading.differing)
    marked = mistake_page.js("document.querySelectorAll('#mistake-wrong td.differs').length")
    assert marked == len(reading.differing) > 0
    text = mistake_page.js("document.getElementById('mistake').innerText")
    assert "the sine signs in R_y flipped" in text and "wrong W =" in text


def test_a_mistake_that_is_right_for_this_axis_says_so_and_draws_no_ghost(browser, tmp_path):
    path = tmp_path / "same.html"
    # u on the line through the origin along c: leaving T out changes nothing.
    export_html(Lesson(point=(2.0, 4.0, 6.0), direction=(1, 2, 3), mistake="origin"), path)
    opened = Page(browser, path)
    try:
        assert opened.js("window.freerot.mistakeGhostShown()") is False
        text = opened.js("document.getElementById('mistake-same').textContent")
        assert text.startswith("For this axis this mistake gives the right matrix: u lies on")
        assert opened.js("document.getElementById('mistake-matrices').hidden") is True
    finally:
        opened.context.close()


def test_a_page_without_a_mistake_or_with_two_turns_shows_none():
    assert web_export.mistake_data(Lesson()) is None
    assert web_export.mistake_data(Lesson(mistake="turn-order")) is None
    data = web_export.mistake_data(Lesson(mistake="inverse"))
    assert data is not None and data["name"] == "inverse"


# The view in the URL's fragment: a copied link reopens it, and a hostile one changes nothing.

from types import SimpleNamespace  # noqa: E402

LINK_LESSON = Lesson(
    point=(0.4, -0.2, 0.3), direction=(1.0, 2.0, 3.0), angle=60.0, mistake="ry-sign"
)
# What the page shows of its state: its own numbers and what its controls display.
SHOWN_STATE = """() => ({
    angle: window.freerot.state.angle, method: window.freerot.state.method,
    step: window.freerot.state.step, fraction: window.freerot.state.fraction,
    mistake: window.freerot.state.mistake,
    slider: Number(document.getElementById('angle').value),
    methodShown: document.getElementById('method').value,
    mistakeShown: document.getElementById('mistake-choice').value,
    mistakeTitle: document.getElementById('mistake-details').hidden
        ? null : document.getElementById('mistake-title').textContent,
    currentStep: [...document.querySelectorAll('#steps button')].findIndex(
        (b) => b.classList.contains('current')),
    u: window.freerot.data.point, c: window.freerot.data.direction_given,
    ghost: window.freerot.mistakeGhostShown(),
})"""


@pytest.fixture(scope="module")
def link_path(tmp_path_factory):
    path = tmp_path_factory.mktemp("web") / "link.html"
    export_html(LINK_LESSON, path)
    return path


def open_link(browser, url):
    return Page(browser, SimpleNamespace(as_uri=lambda: url))


def test_a_link_reopens_the_view_set_with_the_pages_controls(browser, link_path):
    first = Page(browser, link_path)
    try:
        entries = first.js("history.length")
        first.set_slider(-37.25)
        first.js("""() => { const m = document.getElementById('method');
                   m.value = 'frame'; m.dispatchEvent(new Event('change')); }""")
        first.page.locator("#steps button").nth(3).click()
        first.page.select_option("#mistake-choice", "inverse")
        first.wait_until("window.freerot.fragmentWritten()")
        url = first.js("location.href")
        # Replaced, not pushed: a slider's ticks are not a trail of back-button stops.
        assert first.js("history.length") == entries
        before = first.js(SHOWN_STATE)
    finally:
        first.context.close()
    fragment = url.partition("#")[2]
    assert "theta=-37.25" in fragment and "mistake=inverse" in fragment
    assert before["angle"] == -37.25 and before["method"] == "frame" and before["step"] == 3
    assert before["mistake"] == "inverse"
    second = open_link(browser, url)
    try:
        after = second.js(SHOWN_STATE)
        assert after == before
        assert after["u"] == [0.4, -0.2, 0.3] and after["c"] == [1.0, 2.0, 3.0]
        assert after["mistakeTitle"] == mistakes.mistake("inverse").title
        assert second.js("document.getElementById('notice').hidden") is True
    finally:
        second.context.close()


HOSTILE_FRAGMENTS = (
    "theta=1e400",
    "u=nan,0,0",
    "c=0,0,0",
    "theta=" + "9" * 40_000,
    "mistake=<script>window.hacked=1</script>",
    "mistake=%3Cimg%20src%3Dx%20onerror%3D%22window.hacked%3D2%22%3E",
    "method=constructor",
    "method=__proto__",
    "step=99",
    "u=1,2,3",
    # Many fields, each wrong, within the length the page reads: the notice names a few.
    "&".join(f"k{n}=<i>{n}</i>" for n in range(60)),
)


@pytest.mark.parametrize("fragment", HOSTILE_FRAGMENTS, ids=lambda f: f[:24])
def test_a_malformed_or_hostile_fragment_loads_the_pages_own_view_with_a_notice(
    browser, link_path, fragment
):
    opened = open_link(browser, link_path.as_uri() + "#" + fragment)
    try:
        state = opened.js(SHOWN_STATE)
        assert state["angle"] == 60.0 and state["slider"] == 60.0
        assert state["step"] == 0 and state["method"] == "composite"
        assert state["mistake"] == "ry-sign" and state["ghost"] is True
        notice = opened.js("document.getElementById('notice')")
        assert notice is not None
        assert opened.js("document.getElementById('notice').hidden") is False
        text = opened.js("document.getElementById('notice').textContent")
        assert "were not used" in text and len(text) < 600
        # Shown as text: nothing the fragment holds becomes an element or runs.
        assert opened.js("window.hacked") is None
        assert opened.js("document.querySelectorAll('#notice *').length") == 0
        assert [m for m in opened.messages if m[0] in ("error", "pageerror")] == []
    finally:
        opened.context.close()


def test_a_fragment_field_the_page_can_use_is_used_beside_one_it_cannot(browser, link_path):
    opened = open_link(browser, link_path.as_uri() + "#theta=nan&step=4&mistake=origin")
    try:
        state = opened.js(SHOWN_STATE)
        assert state["angle"] == 60.0 and state["step"] == 4 and state["mistake"] == "origin"
        assert "“theta”" in opened.js("document.getElementById('notice').textContent")
    finally:
        opened.context.close()


# The practice page: freerot quiz --format web, checked in the browser as the app checks.

import os  # noqa: E402
import sys  # noqa: E402

from app.core import practice  # noqa: E402

PRACTICE_SEED = 7


@pytest.fixture(scope="module")
def quiz_paths(tmp_path_factory):
    folder = tmp_path_factory.mktemp("quiz")
    paths = {kind: folder / f"{kind}.html" for kind in ("matrix", "angles", "land", "step")}
    for kind, path in paths.items():
        assert main(["quiz", "--format", "web", "--kind", kind, "--count", "4",
                     "--seed", str(PRACTICE_SEED), "-o", str(path)]) == 0  # fmt: skip
    return paths


@pytest.fixture(scope="module")
def quiz_page(browser, quiz_paths):
    opened = Page(browser, quiz_paths["matrix"])
    yield opened
    opened.context.close()


def exercises_of(kind):
    return practice.exercise_set(kind, 4, PRACTICE_SEED)


def type_and_check(page, texts):
    for index, text in enumerate(texts):
        page.page.fill(f"#blank-{index}", text)
    page.page.click("#practice-check")
    return page.js(
        """() => ({
        marks: [...document.querySelectorAll('#practice-blanks .mark')].map((m) => m.textContent),
        messages: [...document.querySelectorAll('#practice-messages li')].map((l) => l.textContent),
        verdicts: window.freerot.practice.verdicts[window.freerot.practice.index],
        })"""
    )


def test_a_right_answer_and_a_known_slip_get_the_apps_verdicts_and_words(quiz_page):
    exercise = exercises_of("matrix")[0]
    rotation = exercise.rotation
    slips = practice.matrix_slips(exercise)
    texts = [["", "", ""], ["", "", ""], ["", "", ""]]
    texts[0][0] = f"{rotation[0, 0]:.4f}"
    # r12 with the sine term's sign flipped: r21's value, the classic slip.
    texts[0][1] = f"{slips[0][1][0][0]:.6f}"
    # r13 from c not made unit.
    texts[0][2] = f"{slips[0][2][-1][0]:.6f}"
    texts[1][0] = "1/2 + x"
    shown = type_and_check(quiz_page, [text for row in texts for text in row])
    expected = practice.check_matrix(exercise, texts)
    assert [v["correct"] for v in shown["verdicts"]] == [v.correct for v in expected]
    assert [v["message"] for v in shown["verdicts"]] == [v.message for v in expected]
    assert shown["marks"][:3] == ["✓", "✗", "✗"]
    assert shown["messages"] == [v.message for v in expected if not v.correct]
    assert "The sign of the sin θ term is flipped" in shown["messages"][0]
    assert "c was not made unit length" in shown["messages"][1]


def test_the_angles_are_judged_a_whole_turn_apart_and_with_the_apps_slips(browser, quiz_paths):
    opened = Page(browser, quiz_paths["angles"])
    try:
        # The first exercise whose β is not 0, so that its sign can be flipped.
        number, exercise = next(
            (n, e) for n, e in enumerate(exercises_of("angles")) if abs(e.alignment_angles[1]) > 1
        )
        for _ in range(number):
            opened.page.click("#practice-next")
        alpha, beta = exercise.alignment_angles
        texts = [f"{alpha + 360:.3f}°", f"{-beta:.3f}"]
        shown = type_and_check(opened, texts)
        expected = practice.check_angles(exercise, *texts)
        assert [v["correct"] for v in shown["verdicts"]] == [v.correct for v in expected]
        assert [v["message"] for v in shown["verdicts"]] == [v.message for v in expected]
        assert expected[0].correct and "The sign is flipped" in shown["messages"][0]
    finally:
        opened.context.close()


def test_previous_and_next_go_through_the_set_and_the_link_keeps_the_exercise(browser, quiz_paths):
    opened = Page(browser, quiz_paths["matrix"])
    try:
        statements = [exercise.statement() for exercise in exercises_of("matrix")]
        assert (
            opened.js("document.getElementById('practice-statement').textContent")
            == (statements[0])
        )
        opened.page.click("#practice-next")
        opened.page.click("#practice-next")
        assert (
            opened.js("document.getElementById('practice-statement').textContent")
            == (statements[2])
        )
        # The scene shows the exercise's axis and turn.
        assert opened.js("window.freerot.data.direction_given") == [
            float(v) for v in exercises_of("matrix")[2].direction
        ]
        opened.wait_until("window.freerot.fragmentWritten()")
        url = opened.js("location.href")
    finally:
        opened.context.close()
    theta = exercises_of("matrix")[2].angle
    assert url.endswith(f"#seed={PRACTICE_SEED}&exercise=3&theta={theta:g}")
    reopened = open_link(browser, url)
    try:
        assert (
            reopened.js("document.getElementById('practice-statement').textContent")
            == (statements[2])
        )
        assert reopened.js("document.getElementById('practice-heading').textContent") == (
            "Exercise 3 of 4"
        )
        assert reopened.js("document.getElementById('notice').hidden") is True
    finally:
        reopened.context.close()


@pytest.mark.parametrize("fragment", ["seed=8&exercise=2", "exercise=9", "exercise=<b>1</b>"])
def test_another_sets_seed_or_a_missing_exercise_opens_the_first_with_a_notice(
    browser, quiz_paths, fragment
):
    opened = open_link(browser, quiz_paths["matrix"].as_uri() + "#" + fragment)
    try:
        heading = opened.js("document.getElementById('practice-heading').textContent")
        expected = "Exercise 2 of 4" if "exercise=2" in fragment else "Exercise 1 of 4"
        assert heading == expected
        assert opened.js("document.getElementById('notice').hidden") is False
        assert opened.js("document.querySelectorAll('#notice *').length") == 0
    finally:
        opened.context.close()


def test_the_same_seed_gives_the_same_bytes(tmp_path, quiz_paths):
    again = tmp_path / "again.html"
    assert main(["quiz", "--format", "web", "--count", "4",
                 "--seed", str(PRACTICE_SEED), "-o", str(again)]) == 0  # fmt: skip
    assert again.read_bytes() == quiz_paths["matrix"].read_bytes()
    other = tmp_path / "other.html"
    web_export.export_practice("matrix", 4, PRACTICE_SEED + 1, other)
    assert other.read_bytes() != again.read_bytes()


def test_the_quiz_command_reports_bad_input_in_one_line_with_status_2(tmp_path, capsys):
    fifo = tmp_path / "pipe.html"
    os.mkfifo(fifo)
    cases = {
        "--count 0": (["--count", "0", "-o", str(tmp_path / "a.html")], "--count"),
        "a FIFO": (["-o", str(fifo)], "pipe.html"),
        "no folder": (["-o", str(tmp_path / "none" / "a.html")], "does not exist"),
        "a folder": (["-o", str(tmp_path)], "expected a .html file"),
        "not html": (["-o", str(tmp_path / "a.xml")], "expected a .html file, got .xml"),
    }
    if Path("/sys/kernel").is_dir():
        # A folder no one may write in, not even root: Linux's sysfs.
        cases["unwritable"] = (["-o", "/sys/freerot.html"], "cannot be written")
    for name, (arguments, words) in cases.items():
        status = main(["quiz", "--format", "web", *arguments])
        err = capsys.readouterr().err
        assert status == 2, name
        assert err.count("\n") == 1 and words in err, (name, err)
    assert not (tmp_path / "a.html").exists()


# The page's reader of typed answers against the app's, on the same table of inputs.

PYTHON_SPACES = "".join(c for c in map(chr, range(sys.maxunicode + 1)) if c.isspace())
PARSE_INPUTS = [
    "1/2",
    "√3/2",
    "-0.5",
    "0,5",
    "1e400",
    "nan",
    "",
    "9" * 40_000,
    "x" * 40_000,
    "x" * 100,
    "½",
    "−1/2",
    "sqrt(3)/2",
    "1/√2",
    "2√3",
    "√ 3",
    "√30°",
    "cos(pi/3)",
    "cos(60°)",
    "cos(60 deg)",
    "cos(60degree)",
    "(1/2)°",
    "2/3 - 1/9",
    "１/２",
    "sqrt（3）",
    "3²",
    "2³",
    "⅓",
    "⅞",
    "¾",
    "π/4",
    "ℼ",
    "0x10",
    "0o7",
    "0b11",
    "1_000",
    "1__0",
    "01",
    "00",
    "01.5",
    "1e",
    "1.e5",
    ".5",
    "5.",
    "1_0.5",
    "1.5.5",
    "2pi",
    "1if 1 else 2",
    "1j",
    "1/0",
    "0/0",
    "1/(1/0)",
    "1/1e400",
    "1e400*0",
    "1e300*1e300",
    "1e300**2",
    "(-8)**(1/3)",
    "(-8)**3",
    "2**9",
    "2**8",
    "2**-1",
    "-2**2",
    "2**3**2",
    "2**2**3",
    "0**-1",
    "1**nan",
    "sqrt(-1)",
    "sqrt(-0.0)",
    "sin(1e400)",
    "(sqrt)(3)",
    "sqrt(3,)",
    "sqrt(3)(2)",
    "sqrt()",
    "sqrt(1,2)",
    "sqrt(x=1)",
    "1 # a note",
    "(1\n+2)",
    "1\n+2",
    "1\r+2",
    "1 \\\n+ 2",
    "1\x0b+2",
    "1\x0c+2",
    "1\x00",
    "True",
    "None",
    "__import__('os')",
    "pi",
    "__degree__",
    "'x'",
    '"',
    "1,5,3",
    "1,5",
    "(1,2)",
    "[1]",
    "1//2",
    "1%2",
    "~1",
    "--1",
    "+-+1",
    "2*-3",
    "1<2",
    "é" * 50,
    "\t1\t",
    "1\x1c",
    "\x851",
    "\u3000１\u3000",
    "cos(1)*sin(2)",
    "sin(cos(2)) + cos(1)",
    "cos(0x1e)",
    "cos(1e1)",
    "cos(1e16)",
    "cos(1.5e-7)",
    "cos(-30)",
    "cos(+30)",
    "tan(45)",
    "2*cos(60)",
    "cos(30)+cos(30)",
    "sin(30deg)",
    "45°",
    "35.26 deg",
    "-30 °",
    "30deg°",
    "1e-5",
    "123456789012345678901234567890",
    "0." + "0" * 98,
    "<script>alert(1)</script>",
    "\U0001f600",
    "a\u200bb",
    "1\u2028",
    "'\"",
] + [space + "1" + space for space in PYTHON_SPACES]


def python_reading(text, degrees):
    examples = "45, −30 or 35.26 (degrees)" if degrees else "0.5, 1/2 or sqrt(3)/2"
    try:
        value = practice.parse_number(text, "r11", examples, degrees=degrees)
    except ValueError as error:
        return [None, str(error)]
    return [value, ""]


PAGE_READING = """([texts, degrees]) => texts.map((text) => {
    const examples = degrees ? "45, −30 or 35.26 (degrees)" : "0.5, 1/2 or sqrt(3)/2";
    let reading;
    try { reading = [window.freerot.parseNumber(text, "r11", examples, degrees), ""]; }
    catch (error) { reading = [null, error.message]; }
    return [reading, window.freerot.normalised(text.slice(0, 200), degrees),
            degrees ? null : window.freerot.degreesMeant(text)];
})"""


@pytest.mark.parametrize("degrees", [False, True])
def test_the_page_reads_typed_answers_as_the_app_does(quiz_page, degrees):
    got = quiz_page.js(PAGE_READING, [PARSE_INPUTS, degrees])
    for text, (reading, cleaned, meant) in zip(PARSE_INPUTS, got, strict=True):
        expected = python_reading(text, degrees)
        label = repr(text[:40])
        assert reading[1] == expected[1], label
        if expected[0] is None:
            assert reading[0] is None, label
        else:
            # The same arithmetic in the same order; sin and cos may differ in the last bit.
            assert reading[0] == pytest.approx(expected[0], rel=4e-16, abs=4e-16), label
        assert cleaned == practice.normalised(text[:200], degrees), label
        if not degrees:
            python_meant = practice.degrees_meant(text)
            if python_meant is None:
                assert meant is None, label
            else:
                assert meant[1] == python_meant[1], label
                assert meant[0] == pytest.approx(python_meant[0], rel=4e-16, abs=4e-16), label


# Two neighbouring steps swapped, carried from the lesson or --swap into the page.

import re  # noqa: E402

from app.core import step_order  # noqa: E402

SWAP_LESSON = Lesson(point=(0.4, -0.2, 0.3), direction=(1.0, 2.0, 3.0), angle=60.0, swapped=3)


def apps_swap_words(lesson, degrees):
    """The Steps panel's sentence, as the window shows it, without its markup."""
    from app.qt.controls.step_swap import verdict

    decomposition = fr.decompose(lesson.axis, degrees, lesson.method, degrees=True)
    return re.sub(
        r"<[^>]+>", "", verdict(step_order.swapped_order(decomposition, lesson.swapped), degrees)
    )


@pytest.fixture(scope="module")
def swap_page(browser, tmp_path_factory):
    path = tmp_path_factory.mktemp("web") / "swap.html"
    export_html(SWAP_LESSON, path)
    opened = Page(browser, path)
    yield opened
    opened.context.close()


@pytest.mark.parametrize("degrees", [60.0, -360.0, 0.0, 180.0, 37.0, -125.0])
def test_the_swapped_steps_matrix_and_sentence_are_the_apps(swap_page, degrees):
    swap_page.set_slider(degrees)
    lesson = SWAP_LESSON.replace(angle=degrees)
    decomposition = fr.decompose(lesson.axis, degrees, lesson.method, degrees=True)
    expected = step_order.swapped_product(decomposition, 3)
    np.testing.assert_allclose(swap_page.js("window.freerot.shown.swapped"), expected, atol=1e-12)
    drawn = np.reshape(swap_page.js("window.freerot.transforms()")["swapped"], (4, 4))
    np.testing.assert_allclose(drawn, step_order.swapped_matrix(lesson), atol=1e-6)
    assert swap_page.js("window.freerot.swapGhostShown()") is True
    words = swap_page.js("document.getElementById('swap-verdict').textContent")
    assert words == apps_swap_words(lesson, degrees)
    marked = swap_page.js("document.querySelectorAll('#swap-matrix td.differs').length")
    assert marked == int(np.sum(np.abs(expected - decomposition.matrix) > 1e-9))


def test_the_sentence_says_whether_it_is_still_the_rotation(swap_page, browser, tmp_path):
    swap_page.set_slider(60.0)
    assert "Not the rotation by θ about the axis" in swap_page.js(
        "document.getElementById('swap-verdict').textContent"
    )
    # Steps 1 and 7 are translations: with u on the origin they are the identity, and commute.
    path = tmp_path / "commute.html"
    assert main(["export-html", "--direction", "1,2,3", "--swap", "6", "-o", str(path)]) == 0
    opened = Page(browser, path)
    try:
        text = opened.js("document.getElementById('swap-verdict').textContent")
        assert text.startswith("Still the rotation by θ about the axis")
        assert text == apps_swap_words(Lesson(direction=(1.0, 2.0, 3.0), swapped=6), 60.0)
    finally:
        opened.context.close()


def test_the_swap_is_in_the_link_and_can_be_turned_off(browser, tmp_path):
    path = tmp_path / "swap.html"
    assert main(["export-html", "--direction", "1,2,3", "--point", "0.4,-0.2,0.3",
                 "--swap", "3", "-o", str(path)]) == 0  # fmt: skip
    opened = Page(browser, path)
    try:
        assert opened.js("window.freerot.swapGhostShown()") is True
        opened.page.click("#swap-on")
        assert opened.js("window.freerot.swapGhostShown()") is False
        assert opened.js("document.getElementById('swap-details').hidden") is True
        opened.wait_until("window.freerot.fragmentWritten()")
        url = opened.js("location.href")
    finally:
        opened.context.close()
    assert "swap=0" in url
    for link, shown in ((url, False), (url.replace("swap=0", "swap=3"), True)):
        reopened = open_link(browser, link)
        try:
            assert reopened.js("window.freerot.swapGhostShown()") is shown
            assert reopened.js("document.getElementById('notice').hidden") is True
        finally:
            reopened.context.close()
    bad = open_link(browser, url.replace("swap=0", "swap=5"))
    try:
        assert bad.js("window.freerot.swapGhostShown()") is True
        assert "“swap”: expected 0 or 3" in bad.js("document.getElementById('notice').textContent")
    finally:
        bad.context.close()


def test_a_bad_swap_is_refused_in_one_line(tmp_path, capsys):
    status = main(
        ["export-html", "--method", "frame", "--swap", "5", "-o", str(tmp_path / "a.html")]
    )
    assert status == 2
    assert capsys.readouterr().err == (
        "freerot export-html: error: --swap: expected 0 (the paper's order) or a step from 1 "
        "to 4, swapped with the next, got 5\n"
    )


# How the pages look: the dark scheme's scene, and a practice page that fits a projector.


def test_the_scene_follows_a_dark_scheme_as_the_apps_dark_theme(browser, link_path):
    context = browser.new_context(
        viewport={"width": 1024, "height": 768}, offline=True, color_scheme="dark"
    )
    try:
        page = context.new_page()
        page.goto(link_path.as_uri())
        page.wait_for_function("() => window.freerot && window.freerot.ready")
        page.evaluate("window.freerot.renderNow()")
        image = iio.imread(io.BytesIO(page.locator("#canvas").screenshot()))
        corner = image[5, 5, :3]
        assert tuple(int(v) for v in corner) == (0x1F, 0x22, 0x26)
    finally:
        context.close()


@pytest.mark.parametrize("width", [1024, 1366])
def test_a_practice_page_fits_a_projector_without_scrolling_sideways(browser, quiz_paths, width):
    context = browser.new_context(viewport={"width": width, "height": 768}, offline=True)
    try:
        page = context.new_page()
        page.goto(quiz_paths["matrix"].as_uri())
        page.wait_for_function("() => window.freerot && window.freerot.ready")
        page.fill("#blank-2", "1/2")
        page.click("#practice-check")
        sizes = page.evaluate(
            """() => { const a = document.querySelector('aside');
                return [a.scrollWidth, a.clientWidth, a.scrollLeft]; }"""
        )
        assert sizes[0] <= sizes[1] and sizes[2] == 0
        # Previous and Next are in sight at the top, whatever the verdicts below them.
        box = page.locator("#practice-next").bounding_box()
        assert box is not None and box["y"] + box["height"] <= 768
    finally:
        context.close()


# The paper run backwards on the page: where p lands, judged by distance, and which step is wrong.

from app.core import backwards  # noqa: E402


def first_with_a_mistake_landing():
    """The first landing exercise of the set that a gallery mistake sends somewhere else."""
    return next(
        (number, exercise)
        for number, exercise in enumerate(exercises_of("land"))
        if backwards.mistake_landings(exercise)
    )


def judged_on_the_page(page, texts):
    shown = type_and_check(page, texts)
    shown["summary"] = page.js("document.getElementById('practice-summary').textContent")
    shown["angle"] = page.js("window.freerot.state.angle")
    return shown


def assert_the_apps_judgement(shown, judgement):
    for verdict in shown["verdicts"]:
        assert verdict["correct"] == judgement.correct
        assert verdict["message"] == judgement.message
        assert verdict["mistake"] == judgement.mistake
    assert shown["messages"] == ([] if judgement.correct else [judgement.message])


def test_a_landing_is_judged_by_its_distance_with_the_apps_words(browser, quiz_paths):
    number, exercise = first_with_a_mistake_landing()
    landing = exercise.landing()
    name, where = backwards.mistake_landings(exercise)[0]
    opened = Page(browser, quiz_paths["land"])
    try:
        for _ in range(number):
            opened.page.click("#practice-next")
        # Before Check the model is at rest and no panel shows R or M.
        assert opened.js("window.freerot.state.angle") == 0.0
        assert opened.page.locator("#model-matrix").is_visible() is False
        wrong = [f"{v + 0.05:.4f}" for v in landing]
        shown = judged_on_the_page(opened, wrong)
        judgement = backwards.check_landing(exercise, wrong)
        assert not judgement.correct and judgement.mistake is None
        assert_the_apps_judgement(shown, judgement)
        assert shown["verdicts"][0]["distance"] == pytest.approx(judgement.distance, abs=1e-12)
        assert "your point is 0.087 from where it lands" in shown["messages"][0]
        assert shown["marks"] == ["✗", "✗", "✗"] and shown["angle"] == 0.0
        slipped = [f"{v:.6f}" for v in where]
        shown = judged_on_the_page(opened, slipped)
        judgement = backwards.check_landing(exercise, slipped)
        assert judgement.mistake == name
        assert_the_apps_judgement(shown, judgement)
        assert mistakes.mistake(name).title in shown["messages"][0]
        right = [f"{v:.3f}" for v in landing]
        shown = judged_on_the_page(opened, right)
        judgement = backwards.check_landing(exercise, right)
        assert judgement.correct
        assert_the_apps_judgement(shown, judgement)
        assert shown["marks"] == ["✓", "✓", "✓"]
        assert shown["summary"].startswith("Right: your point is ")
        # Once found, the page turns the model, and p with it, to where it lands.
        assert shown["angle"] == exercise.angle
    finally:
        opened.context.close()


def test_the_marked_point_moves_with_the_model_as_the_slider_turns_it(browser, quiz_paths):
    exercise = exercises_of("land")[0]
    opened = Page(browser, quiz_paths["land"])
    try:
        assert opened.js("window.freerot.data.marked") == list(exercise.marked)
        at_rest = np.reshape(opened.js("window.freerot.transforms().marked"), (4, 4))
        np.testing.assert_allclose(at_rest, np.eye(4), atol=1e-12)
        opened.set_slider(exercise.angle)
        moved = np.reshape(opened.js("window.freerot.transforms().marked"), (4, 4))
        np.testing.assert_allclose(moved, exercise.transform(), atol=1e-6)
        np.testing.assert_allclose(
            (moved @ [*exercise.marked, 1.0])[:3], exercise.landing(), atol=1e-6
        )
    finally:
        opened.context.close()


def test_which_step_is_wrong_is_judged_with_the_apps_words(browser, quiz_paths):
    exercise = exercises_of("step")[0]
    opened = Page(browser, quiz_paths["step"])
    try:
        shown = opened.js(
            "[...document.querySelectorAll('#practice-steps table')].map((t) =>"
            " [...t.rows].map((r) => [...r.cells].map((c) => c.textContent)))"
        )
        assert len(shown) == backwards.STEP_COUNT
        changed = exercise.wrong_step - 1
        assert shown[changed] != shown[changed - 1 if changed else 1]
        other = 1 if exercise.wrong_step != 1 else 2
        # Picked with the step's own button, then checked.
        opened.page.click(f"#pick-{other}")
        opened.page.click("#practice-check")
        verdicts = opened.js("window.freerot.practice.verdicts[0]")
        judgement = backwards.check_step(exercise, str(other))
        assert not judgement.correct
        assert verdicts[0]["message"] == judgement.message
        assert opened.js(
            "[...document.querySelectorAll('#practice-messages li')].map((l) => l.textContent)"
        ) == [judgement.message]
        for typed in (str(exercise.wrong_step), " ３ ", "8", "x", "1" * 40):
            result = judged_on_the_page(opened, [typed])
            assert_the_apps_judgement(result, backwards.check_step(exercise, typed))
        assert judged_on_the_page(opened, [str(exercise.wrong_step)])["summary"] == "Right."
    finally:
        opened.context.close()


@pytest.mark.parametrize("kind", ["land", "step"])
def test_a_backwards_set_of_the_same_seed_gives_the_same_bytes(tmp_path, quiz_paths, kind):
    again = tmp_path / "again.html"
    web_export.export_practice(kind, 4, PRACTICE_SEED, again)
    assert again.read_bytes() == quiz_paths[kind].read_bytes()
    other = tmp_path / "other.html"
    web_export.export_practice(kind, 4, PRACTICE_SEED + 1, other)
    assert other.read_bytes() != again.read_bytes()


def test_the_pages_fixed_decimals_are_pythons_half_to_even(quiz_page):
    values = [0.0625, 0.0635, 0.1235, 2.5e-4, 0.0005, 1.0005, 12.34567, 0.9995, 1e22, 0.0]
    got = quiz_page.js("(values) => values.map((v) => window.freerot.pyFixed(v, 3))", values)
    assert got == [f"{v:.3f}" for v in values]


@pytest.mark.parametrize("kind", ["land", "step"])
def test_an_exercises_view_holds_the_model_at_rest_and_turned(browser, quiz_paths, kind):
    opened = Page(browser, quiz_paths[kind])
    try:
        for number, exercise in enumerate(exercises_of(kind)):
            if number:
                opened.page.click("#practice-next")
            data = opened.js("window.freerot.data")
            rest, turned = data["placement"]["centre"], data["turned_centre"]
            np.testing.assert_allclose(turned, (exercise.transform() @ [*rest, 1.0])[:3], atol=1e-9)
            seen = [opened.js("(p) => window.freerot.onCanvas(p)", p) for p in (rest, turned)]
            assert all(abs(v) < 0.8 for xy in seen for v in xy), (number, seen)
            # Centred between the two, not on the model at rest with the turned one at an edge.
            middle = np.mean(seen, axis=0)
            assert np.all(np.abs(middle) < 0.25), (number, seen)
    finally:
        opened.context.close()


# Two turns, first M₁ (the lesson's, on the slider) then M₂: the composite and the turn-order
# mistake, M₁·M₂ written for M₂·M₁.

from tests.app.core.paper_factors import right as papers_turn  # noqa: E402

TWO_TURNS_LESSON = Lesson(
    point=(0.4, -0.2, 0.3), direction=(1.0, 2.0, 3.0), angle=50.0, mistake="turn-order"
)
SECOND_TURN = mistakes.Turn((1.0, 0.0, -0.5), (0.0, 1.0, 1.0), 70.0)


@pytest.fixture(scope="module")
def two_turns_page(browser, tmp_path_factory):
    path = tmp_path_factory.mktemp("web") / "two-turns.html"
    export_html(TWO_TURNS_LESSON, path, second_turn=SECOND_TURN)
    opened = Page(browser, path)
    yield opened
    opened.context.close()


def test_the_turn_order_ghost_is_m1_times_m2_from_the_papers_factors(two_turns_page):
    m2 = papers_turn(SECOND_TURN.point, SECOND_TURN.direction, SECOND_TURN.degrees)
    for degrees in (50.0, -123.5):
        two_turns_page.set_slider(degrees)
        m1 = papers_turn(TWO_TURNS_LESSON.point, TWO_TURNS_LESSON.direction, degrees)
        drawn = two_turns_page.js("window.freerot.transforms()")
        np.testing.assert_allclose(np.reshape(drawn["mistake"], (4, 4)), m1 @ m2, rtol=0, atol=1e-9)
        # The model after both turns, as the two-turns view draws it in green.
        np.testing.assert_allclose(np.reshape(drawn["product"], (4, 4)), m2 @ m1, rtol=0, atol=1e-9)
        assert two_turns_page.js("window.freerot.mistakeGhostShown()") is True
        assert two_turns_page.js("window.freerot.productShown()") is True
        shown = two_turns_page.js("window.freerot.shown")
        np.testing.assert_allclose(shown["mistake_right"], m2 @ m1, rtol=0, atol=1e-9)
        reading = mistakes.read_mistake(
            "turn-order", mistakes.Turn(TWO_TURNS_LESSON.point, (1, 2, 3), degrees), SECOND_TURN
        )
        assert [tuple(entry) for entry in shown["mistake_differing"]] == list(reading.differing)
        marked = two_turns_page.js("document.querySelectorAll('#mistake-wrong td.differs').length")
        assert marked == len(reading.differing) > 0
    text = two_turns_page.js("document.getElementById('mistake').innerText")
    assert "W = M₁·M₂" in text and "M = M₂·M₁" in text
    assert two_turns_page.js("document.getElementById('second-turn').hidden") is False
    assert [m for m in two_turns_page.messages if m[0] in ("error", "pageerror")] == []


def test_the_menu_offers_turn_order_only_with_a_second_turn(two_turns_page, mistake_page):
    options = "[...document.querySelectorAll('#mistake-choice option')].map((o) => o.value)"
    assert "turn-order" in two_turns_page.js(options)
    assert "turn-order" not in mistake_page.js(options)
    assert mistake_page.js("document.getElementById('second-turn').hidden") is True
    assert mistake_page.js("window.freerot.productShown()") is False


@pytest.mark.parametrize(
    ("second", "case"),
    [
        # About the lesson's own line: another u on it, and c reversed.
        (mistakes.Turn((1.4, 1.8, 3.3), (-2.0, -4.0, -6.0), 40.0), "same axis"),
        (mistakes.Turn((1.0, 0.0, -0.5), (0.0, 1.0, 1.0), 0.0), "identity"),
    ],
)
def test_turns_that_commute_say_so_in_the_apps_words_and_draw_no_ghost(
    browser, tmp_path, second, case
):
    path = tmp_path / "commute.html"
    export_html(TWO_TURNS_LESSON, path, second_turn=second)
    opened = Page(browser, path)
    try:
        turn = mistakes.Turn(TWO_TURNS_LESSON.point, TWO_TURNS_LESSON.direction, 50.0)
        assert mistakes.turn_order_case(turn, second) == case
        assert opened.js("window.freerot.turnOrderCase(50)") == case
        assert opened.js("window.freerot.mistakeGhostShown()") is False
        assert opened.js("window.freerot.productShown()") is True
        text = opened.js("document.getElementById('mistake-same').textContent")
        reason = mistakes.same_when_text("turn-order", turn, second)
        assert text == web_export.TURN_ORDER_SAME + reason
        assert opened.js("document.getElementById('mistake-matrices').hidden") is True
    finally:
        opened.context.close()


def test_export_html_refuses_turn_order_without_a_second_turn_in_one_line(tmp_path, capsys):
    target = tmp_path / "refused.html"
    status = main(["export-html", "--direction", "1,2,3", "--mistake", "turn-order",
                   "-o", str(target)])  # fmt: skip
    err = capsys.readouterr().err
    assert status == 2 and len(err.strip().splitlines()) == 1
    assert "--second-direction" in err and "--second-angle" in err
    assert not target.exists()


def test_the_command_writes_the_second_turn_and_a_link_reopens_turn_order(
    browser, tmp_path, capsys
):
    target = tmp_path / "two.html"
    status = main(["export-html", "--point", "0.4,-0.2,0.3", "--direction", "1,2,3",
                   "--angle", "50", "--second-point", "1,0,-0.5", "--second-direction", "0,1,1",
                   "--second-angle", "70", "-o", str(target)])  # fmt: skip
    assert status == 0, capsys.readouterr().err
    first = Page(browser, target)
    try:
        assert first.js("window.freerot.state.mistake") is None
        np.testing.assert_allclose(
            first.js("window.freerot.data.second.matrix"), SECOND_TURN.matrix, atol=1e-12
        )
        first.set_slider(-20.5)
        first.page.select_option("#mistake-choice", "turn-order")
        first.wait_until("window.freerot.fragmentWritten()")
        url = first.js("location.href")
    finally:
        first.context.close()
    assert "mistake=turn-order" in url.partition("#")[2]
    second = open_link(browser, url)
    try:
        assert second.js("window.freerot.state.mistake") == "turn-order"
        assert second.js("window.freerot.state.angle") == -20.5
        assert second.js("window.freerot.mistakeGhostShown()") is True
        assert second.js("document.getElementById('notice').hidden") is True
    finally:
        second.context.close()


def test_a_practice_page_of_find_the_turn_is_refused_and_nothing_is_written(tmp_path):
    from app.io.web_export import WebExportError, export_practice

    target = tmp_path / "turn.html"
    with pytest.raises(WebExportError, match=r"kind: expected one the page checks \(matrix, "):
        export_practice("turn", 3, 7, target)
    assert not target.exists()
