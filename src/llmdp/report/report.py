"""The self-contained HTML report of `llmdp report --html`: tables, plots and an episode viewer.

The HTML file needs no network: styles, script, plots (matplotlib rendered to inline SVG) and
every trace are inside it. Trace text comes from games and LLMs, so it is treated as untrusted:
the server-side parts are HTML-escaped, the traces are embedded as JSON with `<`, `>` and `&`
escaped, the viewer writes them only as text nodes, and a Content-Security-Policy lets no
script run but the report's own (by hash) and nothing load from anywhere.
"""

from __future__ import annotations

import base64
import hashlib
import html
import io
import json
import re
import textwrap
from collections.abc import Sequence
from importlib import resources
from pathlib import Path
from urllib.parse import urlencode

from llmdp.files import write_text_atomically
from llmdp.report.specs import all_specs
from llmdp.report.tables import (
    ReportError,
    Row,
    RunFigures,
    Summary,
    TableSpec,
    fmt_clock,
    fmt_tokens,
)
from llmdp.run.records import EpisodeResult
from llmdp.run.run_folder import RunFolder

# matplotlib's tab10: distinct, colour-blind friendly enough, and what people expect.
PALETTE = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
           "#7f7f7f", "#bcbd22", "#17becf")


# ---------------------------------------------------------------- traces


def _run_traces(run_path: Path | None, results: Sequence[EpisodeResult]) -> dict[str, dict]:
    """Each game's trace as the runner wrote it (hashed name, or the older plain one)."""
    folder = RunFolder(run_path) if run_path is not None else None
    if folder is None or not folder.has_traces():
        return {}
    traces: dict[str, dict] = {}
    for result in results:
        trace = folder.read_trace(result.game)
        if trace is not None:
            traces[result.game] = trace
    return traces


def _plain(text: str) -> str:
    """Text matplotlib shows as written: a `$` would start mathtext (and `$\\foo$` fail)."""
    return text.replace("$", r"\$")


# ---------------------------------------------------------------- plots


def _matplotlib():
    try:
        import matplotlib
        from matplotlib.figure import Figure
    except ImportError:
        raise ReportError(
            "--html needs matplotlib for its plots: `pip install matplotlib` in llmdp's "
            "environment (the tables alone work without it)"
        ) from None
    return matplotlib, Figure


def _svg(fig, salt: str) -> str:
    """A figure as inline SVG: real text (small, searchable), stable ids, no XML prolog."""
    matplotlib, _ = _matplotlib()
    buffer = io.StringIO()
    with matplotlib.rc_context({"svg.fonttype": "none", "svg.hashsalt": salt}):
        fig.savefig(buffer, format="svg", metadata={"Date": None}, bbox_inches="tight")
    text = buffer.getvalue()
    return text[text.index("<svg"):]


def _new_axes(figsize=(7.0, 3.2)):
    _, Figure = _matplotlib()
    fig = Figure(figsize=figsize, dpi=100)
    ax = fig.subplots()
    ax.spines[["top", "right"]].set_visible(False)
    ax.grid(axis="y", alpha=0.3)
    ax.set_axisbelow(True)
    return fig, ax


def _grouped_bars(rows: Sequence[Row], columns: Sequence[str], metric: str, title: str,
                  ylabel: str, ylim=None) -> str:
    fig, ax = _new_axes()
    width = 0.8 / max(len(rows), 1)
    for i, row in enumerate(rows):
        stats = [getattr(row, metric)[c] for c in columns]
        xs = [x + (i - (len(rows) - 1) / 2) * width for x in range(len(columns))]
        means = [s.mean if s.mean is not None else float("nan") for s in stats]
        sds = [s.sd or 0.0 for s in stats]
        ax.bar(xs, means, width * 0.95, color=PALETTE[i % len(PALETTE)],
               yerr=sds if any(sds) else None,
               error_kw={"ecolor": "#333333", "elinewidth": 1, "capsize": 2})
    ax.set_xticks(range(len(columns)), [_plain(c) for c in columns])
    ax.set_title(title, fontsize=11)
    ax.set_ylabel(ylabel)
    if ylim:
        ax.set_ylim(*ylim)
    return _svg(fig, f"llmdp-{metric}")


def _steps_distribution(rows: Sequence[Row]) -> str:
    fig, ax = _new_axes()
    steps_max = max((r.steps for row in rows for f in row.runs for r in f.run.results), default=50)
    bins = list(range(0, max(steps_max, 10) + 3, 2))
    for i, row in enumerate(rows):
        won = [r.steps for f in row.runs for r in f.run.results if r.success]
        if won:
            color = PALETTE[i % len(PALETTE)]
            ax.hist(won, bins=bins, histtype="stepfilled", alpha=0.25, color=color)
            ax.hist(won, bins=bins, histtype="step", linewidth=1.8, color=color)
    ax.set_title("Steps per won episode (seeds pooled)", fontsize=11)
    ax.set_xlabel("steps")
    ax.set_ylabel("episodes")
    return _svg(fig, "llmdp-steps-hist")


def _tokens(rows: Sequence[Row]) -> str:
    fig, ax = _new_axes(figsize=(7.0, 0.9 + 0.55 * len(rows)))
    ax.grid(axis="y", alpha=0)
    ax.grid(axis="x", alpha=0.3)
    ys = list(range(len(rows)))[::-1]
    means = [row.tokens_per_episode.mean or 0.0 for row in rows]
    sds = [row.tokens_per_episode.sd or 0.0 for row in rows]
    ax.barh(ys, means, 0.6, color=[PALETTE[i % len(PALETTE)] for i in range(len(rows))],
            xerr=sds if any(sds) else None,
            error_kw={"ecolor": "#333333", "elinewidth": 1, "capsize": 2})
    ax.set_yticks(ys, [_plain(textwrap.fill(row.label, 34)) for row in rows], fontsize=8)
    top = max(means, default=0.0)
    for y, mean, row in zip(ys, means, rows, strict=True):
        total = row.tokens.mean or 0.0
        ax.text(mean + top * 0.01, y, f" {fmt_tokens(mean)}/episode ({fmt_tokens(total)} per run)",
                va="center", fontsize=8)
    if top == 0:
        ax.text(0.5, 0.5, "no LLM tokens: the offline language module", transform=ax.transAxes,
                ha="center", va="center", color="#66707c")
        ax.set_xlim(0, 1)
    else:
        ax.set_xlim(0, top * 1.45)
    ax.set_title("LLM tokens per episode (mean ± sd over seeds)", fontsize=11)
    return _svg(fig, "llmdp-tokens")


def plots(summary: Summary) -> list[tuple[str, str]]:
    """(caption, inline SVG) for each plot of the report."""
    rows = summary.rows
    return [
        ("Success rate per task type (mean ± sd over seeds).",
         _grouped_bars(rows, summary.columns, "success", "Success rate", "success", (0, 1.05))),
        *(_score_plot(summary) if summary.scored else []),
        ("Average steps of won episodes per task type (mean ± sd over seeds).",
         _grouped_bars(rows, summary.columns, "steps", "Episode length (won episodes)",
                       "steps")),
        ("How many steps the won episodes took.", _steps_distribution(rows)),
        ("LLM tokens (prompt + completion) per episode, and per run in brackets.", _tokens(rows)),
    ]


def _score_plot(summary: Summary) -> list[tuple[str, str]]:
    means = [s.mean for row in summary.rows for s in row.score.values() if s.mean is not None]
    low = min(0.0, min(means, default=0.0) * 1.05)  # a wrong `focus on` scores -100
    return [("The game's final score per task type (mean ± sd over seeds).",
             _grouped_bars(summary.rows, summary.columns, "score", "Score", "score", (low, 105)))]


# ---------------------------------------------------------------- HTML parts

_e = html.escape


def _html_table(spec: TableSpec) -> str:
    head = "".join(f"<th>{_e(h)}</th>" for h in spec.header)
    body = []
    for label, note, cells in zip(spec.labels, spec.notes, spec.cells, strict=True):
        tds = "".join(
            f"<td>{_e(value)}" + (f'<span class="sd">± {_e(sd)}</span>' if sd else "") + "</td>"
            for value, sd in cells
        )
        body.append(f'<tr><td class="label">{_e(label)}<span class="note">{_e(note)}</span>'
                    f"</td>{tds}</tr>")
    return (f'<h3>{_e(spec.title)}</h3>\n<div class="scroll"><table class="paper"><thead><tr>'
            f"{head}</tr></thead><tbody>{''.join(body)}</tbody></table></div>\n"
            f'<p class="caption">{_e(spec.caption)}</p>')


def _viewer_link(run_index: int, game: str, text: str) -> str:
    query = urlencode({"run": run_index, "game": game, "step": 0})
    return f'<a href="#{_e(query)}">{_e(text)}</a>'


def _runs_html(runs: Sequence[tuple[int, RunFigures]], scored: bool = False) -> str:
    head = ("<tr><th>row</th><th>folder</th><th>seed</th><th>episodes</th><th>won</th>"
            "<th>success</th><th>steps (won)</th><th>LLM tokens</th><th>errors</th>"
            "<th>wall time</th></tr>")
    lines = []
    for row_index, figures in runs:
        run = figures.run
        steps = figures.steps["overall"]
        lines.append(
            "<tr>"
            f'<td><span class="swatch" style="background:{PALETTE[row_index % len(PALETTE)]}">'
            f"</span>{row_index + 1}</td>"
            f"<td><code>{_e(str(run.path) if run.path else run.name)}</code></td>"
            f"<td>{_e(str(run.seed))}</td><td>{figures.episodes['overall']}</td>"
            f"<td>{figures.won['overall']}</td><td>{figures.success['overall']:.3f}</td>"
            f"<td>{'—' if steps is None else f'{steps:.2f}'}</td>"
            f"<td>{_e(fmt_tokens(figures.tokens))}</td><td>{figures.errors}</td>"
            f"<td>{fmt_clock(sum(r.wall_s for r in run.results), hours=True)}</td></tr>"
        )
    table = (f'<div class="scroll"><table class="small"><thead>{head}</thead><tbody>'
             f'{"".join(lines)}</tbody></table></div>')
    lost = []
    for index, (_, figures) in enumerate(runs):
        for result in figures.run.results:
            if result.success:
                continue
            score = "—" if result.score is None else f"{result.score:g}"
            lost.append(
                f"<tr><td>{_e(figures.run.name)}</td><td>{_e(result.task_type)}</td>"
                f"<td>{_viewer_link(index, result.game, result.game)}</td><td>{result.steps}</td>"
                + (f"<td>{score}</td>" if scored else "") +
                f"<td>{_e(result.error or '')}</td></tr>"
            )
    if lost:
        table += (
            f"<h3>Episodes not won ({len(lost)})</h3>"
            '<table class="small"><thead><tr><th>run</th><th>type</th><th>game</th>'
            f"<th>steps</th>{'<th>score</th>' if scored else ''}<th>error</th></tr></thead>"
            f"<tbody>{''.join(lost)}</tbody></table>"
        )
    return table


def script_json(data: object) -> str:
    """JSON safe inside <script type="application/json">: no `<`, `>` or `&` left to end it."""
    text = json.dumps(data, ensure_ascii=False, separators=(",", ":"))
    for char, escaped in (("&", "\\u0026"), ("<", "\\u003c"), (">", "\\u003e"),
                          ("\u2028", "\\u2028"), ("\u2029", "\\u2029")):
        text = text.replace(char, escaped)
    return text


def _viewer_data(summary: Summary, runs: Sequence[tuple[int, RunFigures]]) -> dict:
    entries = []
    for row_index, figures in runs:
        run = figures.run
        traces = _run_traces(run.path, run.results)
        entries.append({
            "row": row_index,
            "label": summary.rows[row_index].label,
            "seed": run.seed,
            "name": run.name,
            "episodes": [
                {"game": r.game, "task_type": r.task_type, "success": r.success,
                 "steps": r.steps, "score": r.score, "llm_tokens": r.llm_tokens, "error": r.error,
                 "wall_s": r.wall_s, "trace": traces.get(r.game)}
                for r in run.results
            ],
        })
    return {"runs": entries}


def _template(name: str) -> str:
    return resources.files("llmdp.report").joinpath("templates", name).read_text(encoding="utf-8")


def build_html(summary: Summary) -> str:
    """The whole report as one HTML document."""
    runs = [(i, figures) for i, row in enumerate(summary.rows) for figures in row.runs]
    js = _template("report.js")
    script_hash = base64.b64encode(hashlib.sha256(js.encode("utf-8")).digest()).decode()
    csp = ("default-src 'none'; img-src data:; style-src 'unsafe-inline'; "
           f"script-src 'sha256-{script_hash}'; base-uri 'none'; form-action 'none'")
    legend = "".join(
        f'<span class="swatch" style="background:{PALETTE[i % len(PALETTE)]}"></span>'
        f"{_e(row.label)} <span class=\"muted\">({_e(row.seed_note)})</span>"
        for i, row in enumerate(summary.rows)
    )
    figures = "\n".join(
        f'<figure class="plot">{svg}<figcaption>{_e(caption)}</figcaption></figure>'
        for caption, svg in plots(summary)
    )
    splits = ", ".join(summary.splits)
    from llmdp.registry import ENVIRONMENTS

    envs = " and ".join(ENVIRONMENTS.get(e).title if e in ENVIRONMENTS else e
                        for e in summary.envs)
    subtitle = (f"{len(runs)} run{'s' if len(runs) != 1 else ''} in {len(summary.rows)} "
                f"row{'s' if len(summary.rows) != 1 else ''}" + (f" · {splits}" if splits else "")
                + f" · LLM-DP, the LLM Dynamic Planner on {envs}")
    parts = {
        "csp": _e(csp),
        "title": "llmdp report",
        "subtitle": _e(subtitle),
        "css": _template("report.css"),
        "tables": "\n".join([*(f'<p class="muted">warning: {_e(w)}</p>' for w in summary.warnings),
                             *(_html_table(spec) for spec in all_specs(summary))]),
        "legend": legend,
        "plots": figures,
        "runs": _runs_html(runs, summary.scored),
        "data": script_json(_viewer_data(summary, runs)),
        "js": js,
    }
    # One pass, so text inserted for one marker is never scanned for another.
    return re.sub(r"<!--@(\w+)@-->", lambda m: parts[m.group(1)], _template("report.html"))


def write_html(summary: Summary, path: Path) -> Path:
    """Write the HTML report; returns the path."""
    write_text_atomically(Path(path), build_html(summary))
    return Path(path)
