"""The HTML report in headless Chromium: tables and plots render, the episode viewer steps
through a trace, and hostile trace text stays text."""

from __future__ import annotations

import io
import json
import re
import subprocess
from pathlib import Path
from urllib.parse import urlencode

import pytest
from PIL import Image

from llmdp.report import report
from llmdp.report.report import PALETTE
from llmdp.report.tables import summarize
from tests.report.conftest import (
    CHROMIUM_FLAGS,
    LLMDP_RUNS,
    PAYLOAD,
    REACT_RUN,
    chromium_or_skip,
    hostile_run,
)

HEAT = "valid_train/pick_heat_then_place_in_recep-Apple-None-Fridge-6/trial_T20190908_153841_522662"
STATE = """({
  counter: document.getElementById('step-counter').textContent,
  step: document.getElementById('step-view').dataset.step,
  title: document.querySelector('#step-view h3').textContent,
  saw: document.querySelector('#step-view pre.observation')?.textContent ?? null,
  thought: document.querySelector('#step-view pre.thought')?.textContent ?? null,
  chosen: document.querySelector('#step-view tr.chosen')?.textContent ?? null,
  current: document.querySelector('#timeline li.current')?.dataset.step ?? null,
  task: document.querySelector('#episode-head .task')?.textContent ?? null,
  nextDisabled: document.getElementById('next').disabled,
  hash: decodeURIComponent(location.hash),
})"""


@pytest.fixture(scope="module")
def report_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("report") / "report.html"
    report.write_html(summarize([*LLMDP_RUNS, REACT_RUN]), out)
    return out


def url(path: Path, **params) -> str:
    return path.as_uri() + ("#" + urlencode(params) if params else "")


def trace_steps(run: Path, game: str) -> list[dict]:
    lines = (run / "traces" / (game.replace("/", "__") + ".jsonl")).read_text().splitlines()
    return [record for record in map(json.loads, lines) if record["kind"] == "step"]


def hex_rgb(color: str) -> tuple[int, int, int]:
    return tuple(int(color[i:i + 2], 16) for i in (1, 3, 5))


def count_near(image: Image.Image, box, rgb, tolerance: int = 6) -> int:
    x, y, w, h = (int(round(v)) for v in box)
    crop = image.crop((x, y, x + w, y + h))
    return sum(
        n for n, pixel in crop.getcolors(maxcolors=w * h + 1)
        if all(abs(a - b) <= tolerance for a, b in zip(pixel, rgb, strict=True))
    )


def dark_pixels(image: Image.Image, box) -> int:
    x, y, w, h = (int(round(v)) for v in box)
    crop = image.crop((x, y, x + w, y + h))
    return sum(n for n, pixel in crop.getcolors(maxcolors=w * h + 1) if sum(pixel) < 300)


def no_page_errors(page) -> None:
    assert page.events("Runtime.exceptionThrown") == []
    errors = [e["params"]["entry"] for e in page.events("Log.entryAdded")
              if e["params"]["entry"]["level"] == "error"]
    assert errors == []  # a CSP refusal of the report's own script would show here
    assert page.events("Page.javascriptDialogOpening") == []


def test_tables_and_plots_render(chromium, report_file: Path) -> None:
    page = chromium.open(url(report_file, run=0, game=HEAT, step=3))
    try:
        assert page.eval("document.body.dataset.viewer") == "ready"
        tables = page.eval("""[...document.querySelectorAll('table.paper')].map(t => {
            const r = t.getBoundingClientRect(); return [[r.x, r.y, r.width, r.height],
            t.rows.length, t.innerText]; })""")
        plots = page.eval("""[...document.querySelectorAll('figure.plot svg')].map(s => {
            const r = s.getBoundingClientRect(); return [r.x, r.y, r.width, r.height]; })""")
        image = Image.open(io.BytesIO(page.screenshot())).convert("RGB")
        no_page_errors(page)
    finally:
        page.close()
    assert len(tables) == 2 and [rows for _, rows, _ in tables] == [3, 3]
    accuracy_box, _, accuracy_text = tables[0]
    assert "LLM-DP (gpt-3.5-turbo-0613, random, n=3)" in accuracy_text and "0.83" in accuracy_text
    assert accuracy_box[2] > 400 and accuracy_box[3] > 60
    assert dark_pixels(image, accuracy_box) > 1500  # the text is drawn
    assert len(plots) == 4 and all(w > 300 and h > 120 for _, _, w, h in plots)
    success_plot = plots[0]
    assert count_near(image, success_plot, hex_rgb(PALETTE[0])) > 3000  # LLM-DP's bars
    assert count_near(image, success_plot, hex_rgb(PALETTE[1])) > 1500  # ReAct's bars
    assert count_near(image, plots[3], hex_rgb(PALETTE[1])) > 1000  # ReAct's tokens
    assert len(image.getcolors(maxcolors=1 << 20)) > 50  # not a blank page


def test_viewer_steps_through_a_trace(chromium, report_file: Path) -> None:
    steps = trace_steps(LLMDP_RUNS[0], HEAT)
    page = chromium.open(url(report_file, run=0, game=HEAT, step=3))
    try:
        state = page.eval(STATE)
        assert state["counter"] == f"step 3 / {len(steps)}" and state["current"] == "3"
        assert steps[2]["action"] in state["title"] and state["saw"] == steps[2]["observation"]
        world = ", ".join(f"{k} = {v}" for k, v in steps[2]["worlds"][0].items())
        assert world in state["chosen"] and state["task"] == "Task: put a hot apple in fridge."
        box = page.eval("(() => { const r = document.getElementById('step-view')"
                        ".getBoundingClientRect(); return [r.x, r.y, r.width, r.height]; })()")
        before = _crop(page, box)

        page.eval("document.getElementById('next').click()")
        state = page.eval(STATE)
        assert state["counter"] == f"step 4 / {len(steps)}" and state["step"] == "4"
        assert steps[3]["action"] in state["title"] and state["saw"] == steps[3]["observation"]
        assert _crop(page, box) != before  # the screen changed, not just the DOM

        page.eval("document.getElementById('prev').click(); document.getElementById('prev')"
                  ".click()")
        state = page.eval(STATE)
        assert state["step"] == "2" and steps[1]["action"] in state["title"]
        assert f"game={HEAT}" in state["hash"] and state["hash"].endswith("step=2")

        for _ in range(len(steps)):
            page.eval("document.getElementById('next').click()")
        state = page.eval(STATE)
        assert state["counter"] == f"step {len(steps)} / {len(steps)}" and state["nextDisabled"]
        assert state["saw"] == steps[-1]["observation"]

        # pick another episode: a ReAct game with thoughts
        react_game = json.loads((REACT_RUN / "results.jsonl").read_text().splitlines()[0])["game"]
        react_steps = trace_steps(REACT_RUN, react_game)
        page.eval("const s = document.getElementById('episode-select'); s.value = '3:0';"
                  "s.dispatchEvent(new Event('change'))")
        state = page.eval(STATE)
        assert state["counter"] == f"step 0 / {len(react_steps)}" and state["title"] == "Start"
        page.eval("document.getElementById('next').click()")
        state = page.eval(STATE)
        assert state["thought"] == react_steps[0]["thought"] and state["thought"]
        assert f"game={react_game}" in state["hash"]
        no_page_errors(page)
    finally:
        page.close()


def test_a_link_opens_the_episode_at_its_step(report_file: Path, tmp_path: Path) -> None:
    """Without DevTools: Chromium's --dump-dom on report.html#...&step=5 shows step 5."""
    binary = chromium_or_skip()
    steps = trace_steps(LLMDP_RUNS[0], HEAT)
    result = subprocess.run(
        [binary, *CHROMIUM_FLAGS, f"--user-data-dir={tmp_path / 'profile'}", "--dump-dom",
         url(report_file, run=0, game=HEAT, step=5)],
        capture_output=True, text=True, timeout=60, stdin=subprocess.DEVNULL,
    )
    assert result.returncode == 0, result.stderr[-2000:]
    assert re.search(r'<div id="step-view" data-step="5">', result.stdout)
    assert f"step 5 / {len(steps)}" in result.stdout
    assert f'<code class="action">{steps[4]["action"]}</code>' in result.stdout


HANDLERS_FIRED = """new Promise(done => {
    const control = document.createElement("img");
    control.addEventListener("error", () => { control.remove(); done(true); });
    control.src = "data:image/png;base64,AAAA";  // allowed by the CSP, not an image
    document.body.appendChild(control);
})"""


def test_hostile_trace_text_stays_text(chromium, run_copy, tmp_path: Path) -> None:
    run = hostile_run(run_copy)
    out = tmp_path / "hostile.html"
    report.write_html(summarize([run]), out)
    game = json.loads((run / "results.jsonl").read_text().splitlines()[0])["game"]
    page = chromium.open(url(out, run=0, game=game, step=1))
    try:
        # Wait until the handler of an image that fails to load, added now, has fired: a
        # payload's handler (an image, queued at load, earlier) would have run by then.
        assert page.eval(HANDLERS_FIRED) is True
        assert page.eval("typeof window.pwned") == "undefined"
        view = page.eval("document.getElementById('step-view').textContent")
        assert PAYLOAD in view and "<img src=x onerror" in view and "<iframe src=" in view
        assert "<script>window.pwned='world'</script>" in view
        assert "<svg onload=" in view and "<a href=\"javascript:" in view
        assert "<i>timed out</i>" in view
        chosen = page.eval("document.querySelector('#step-view tr.chosen').textContent")
        assert chosen.startswith("0") and "window.pwned='world'" in chosen
        assert "world 0: solved, 7 steps ← chosen" in page.eval(
            "document.querySelector('details.plan.chosen summary').textContent")
        injected = ("#step-view script, #step-view img, #step-view iframe, #step-view svg, "
                    "#step-view a, #episode-head img, table.paper b, svg b")
        assert page.eval(f"document.querySelectorAll({json.dumps(injected)}).length") == 0
        assert "<img src=x" in page.eval("document.querySelector('#episode-head .task')"
                                         ".textContent")
        page.eval("document.getElementById('prev').click()")
        assert "</script><script>window.pwned='scene'</script>" in page.eval(
            "document.getElementById('step-view').textContent")
        assert "<b>model</b>" in page.eval("document.querySelector('table.paper td.label')"
                                           ".textContent")
        assert page.eval("document.scripts.length") == 2
        assert page.eval("typeof window.pwned") == "undefined"
        no_page_errors(page)
    finally:
        page.close()


def _crop(page, box) -> bytes:
    image = Image.open(io.BytesIO(page.screenshot())).convert("RGB")
    x, y, w, h = (int(round(v)) for v in box)
    return image.crop((x, y, x + w, y + h)).tobytes()


def test_a_link_without_a_game_opens_the_runs_first_game(report_file: Path,
                                                          tmp_path: Path) -> None:
    """`#run=1&step=3` (no game=): run 1's first game at step 3, not the page's default."""
    binary = chromium_or_skip()
    data = json.loads(re.search(r'<script type="application/json" id="llmdp-data">(.*?)</script>',
                                report_file.read_text(), re.S).group(1))
    first = data["runs"][1]["episodes"][0]["game"]
    assert data["runs"][1]["seed"] != data["runs"][0]["seed"]  # the seed shows which run
    result = subprocess.run(
        [binary, *CHROMIUM_FLAGS, f"--user-data-dir={tmp_path / 'profile'}", "--dump-dom",
         url(report_file, run=1, step=3)],
        capture_output=True, text=True, timeout=60, stdin=subprocess.DEVNULL,
    )
    assert result.returncode == 0, result.stderr[-2000:]
    assert re.search(r'<div id="step-view" data-step="3">', result.stdout)
    assert f"seed {data['runs'][1]['seed']} · <code>{first}</code>" in result.stdout
