// Episode viewer of the llmdp report. Trace text is untrusted (game and LLM output): it is only
// ever put into the page as text nodes (textContent), never parsed as HTML.
(function () {
  "use strict";
  const data = JSON.parse(document.getElementById("llmdp-data").textContent);
  const select = document.getElementById("episode-select");
  const failedOnly = document.getElementById("failed-only");
  const head = document.getElementById("episode-head");
  const timeline = document.getElementById("timeline");
  const view = document.getElementById("step-view");
  const counter = document.getElementById("step-counter");
  const prev = document.getElementById("prev");
  const next = document.getElementById("next");
  const KNOWN = new Set(["kind", "step", "action", "pddl_action", "observation", "replanned",
    "beliefs", "worlds", "plans", "chosen", "llm_calls", "thought"]);
  let current = null; // {run, index, episode}
  let step = 0;

  function el(tag, className, ...children) {
    const node = document.createElement(tag);
    if (className) node.className = className;
    for (const child of children) {
      if (child === null || child === undefined) continue;
      node.append(child instanceof Node ? child : document.createTextNode(String(child)));
    }
    return node;
  }

  function text(value) {
    if (value === null || value === undefined) return "";
    return typeof value === "string" ? value : JSON.stringify(value);
  }

  function table(header, rows, rowClass) {
    const t = el("table", "small");
    const tr = el("tr");
    for (const h of header) tr.append(el("th", null, h));
    t.append(el("thead", null, tr));
    const body = el("tbody");
    rows.forEach((cells, i) => {
      const row = el("tr", rowClass ? rowClass(i) : null);
      for (const c of cells) row.append(el("td", null, c));
      body.append(row);
    });
    t.append(body);
    return t;
  }

  function section(title, ...content) {
    return el("div", "part", el("h4", null, title), ...content);
  }

  function episodeLabel(ep) {
    const mark = ep.success ? "\u2713" : (ep.error ? "\u26a0" : "\u2717");
    return `${mark} ${ep.task_type} \u00b7 ${ep.game}`;
  }

  function fillSelect() {
    const keep = current ? `${current.run}:${current.index}` : null;
    select.replaceChildren();
    data.runs.forEach((run, r) => {
      const group = document.createElement("optgroup");
      group.label = `${run.label} \u2014 seed ${run.seed === null ? "?" : run.seed} (${run.name})`;
      run.episodes.forEach((ep, i) => {
        if (failedOnly.checked && ep.success) return;
        const option = el("option", null, episodeLabel(ep));
        option.value = `${r}:${i}`;
        group.append(option);
      });
      if (group.children.length) select.append(group);
    });
    if (keep && [...select.options].some((o) => o.value === keep)) select.value = keep;
  }

  function steps() {
    return current && current.episode.trace ? current.episode.trace.steps : [];
  }

  function showEpisode(run, index, atStep) {
    const episode = data.runs[run].episodes[index];
    current = { run, index, episode };
    select.value = `${run}:${index}`;
    const trace = episode.trace || {};
    const info = trace.episode || {};
    const outcome = episode.success
      ? `won in ${episode.steps} steps`
      : `not won after ${episode.steps} steps`;
    head.replaceChildren(
      el("p", "task", el("strong", null, "Task: "), info.task || "(no trace)"),
      el("p", episode.success ? "outcome won" : "outcome lost",
        `${episode.success ? "\u2713" : "\u2717"} ${outcome}`,
        ` \u00b7 ${episode.task_type} \u00b7 ${episode.llm_tokens} LLM tokens`,
        typeof episode.score === "number" ? ` \u00b7 score ${episode.score}` : "",
        typeof episode.wall_s === "number" ? ` \u00b7 ${episode.wall_s.toFixed(1)} s` : "",
        episode.error ? el("span", "error", ` \u00b7 error: ${episode.error}`) : null),
      el("p", "game", `${data.runs[run].label} \u00b7 seed ${data.runs[run].seed} \u00b7 `,
        el("code", null, episode.game)),
    );
    timeline.replaceChildren();
    const start = el("li", null, "start: the scene and the task");
    start.dataset.step = "0";
    timeline.append(start);
    steps().forEach((s, i) => {
      const item = el("li", null, el("span", "num", `${s.step ?? i + 1}`), " ", text(s.action));
      item.dataset.step = String(i + 1);
      if (s.replanned) item.append(el("span", "tag", "replan"));
      timeline.append(item);
    });
    if (!episode.trace) timeline.append(el("li", "muted", "no trace was recorded for this episode"));
    showStep(atStep || 0);
  }

  function showStep(n) {
    const all = steps();
    step = Math.max(0, Math.min(n, all.length));
    counter.textContent = `step ${step} / ${all.length}`;
    prev.disabled = step === 0;
    next.disabled = step >= all.length;
    for (const item of timeline.children) {
      item.classList.toggle("current", item.dataset.step === String(step));
    }
    view.replaceChildren(step === 0 ? startView() : stepView(all[step - 1]));
    view.dataset.step = String(step);
    try {
      const params = new URLSearchParams({ run: current.run, game: current.episode.game, step });
      history.replaceState(null, "", "#" + params.toString());
    } catch (e) { /* file:// pages may refuse; the view still works */ }
  }

  function startView() {
    const info = (current.episode.trace || {}).episode || {};
    const parts = [el("h3", null, "Start")];
    if (info.scene) parts.push(section("Scene", el("pre", null, info.scene)));
    if (info.task) parts.push(section("Task", el("pre", null, info.task)));
    if (info.goal) parts.push(section("PDDL goal", el("pre", null, text(info.goal))));
    const end = (current.episode.trace || {}).end;
    if (end) parts.push(section("End of episode", el("pre", null, JSON.stringify(end, null, 1))));
    if (parts.length === 1) parts.push(el("p", "muted", "no trace was recorded for this episode"));
    return el("div", null, ...parts);
  }

  function stepView(s) {
    const parts = [el("h3", null, `Step ${s.step ?? step}: `, el("code", "action", text(s.action)))];
    if (s.pddl_action) parts.push(el("p", "muted", "as PDDL: ", el("code", null, text(s.pddl_action))));
    if (s.replanned !== undefined) {
      parts.push(el("p", "muted", s.replanned ? "replanned before this action" : "kept the current plan"));
    }
    if (s.thought) parts.push(section("Thought", el("pre", "thought", text(s.thought))));
    parts.push(section("Saw", el("pre", "observation", text(s.observation))));
    if (s.beliefs && typeof s.beliefs === "object") {
      const entries = Object.entries(s.beliefs);
      parts.push(section("Believed (unknown object \u2192 places it may still be)",
        entries.length
          ? table(["unknown", "candidates"], entries.map(([k, v]) => [k, text(v)]))
          : el("p", "muted", "nothing unknown: every object the goal needs has been seen")));
    }
    const chosen = s.chosen && typeof s.chosen === "object" ? s.chosen : null;
    if (Array.isArray(s.worlds) && s.worlds.length) {
      // plans follow the worlds' order; "world" names the index when present
      const plansByWorld = new Map((s.plans || []).map((p, i) => [p.world ?? i, p]));
      parts.push(section("Sampled worlds", table(
        ["world", "assumes", "plan", "length", "ms"],
        s.worlds.map((w, i) => {
          const p = plansByWorld.get(i) || {};
          const assumes = w && typeof w === "object"
            ? Object.entries(w).map(([k, v]) => `${k} = ${text(v)}`).join(", ")
            : text(w);
          return [String(i), assumes, text(p.status), text(p.length), text(p.ms)];
        }),
        (i) => (chosen && chosen.world === i ? "chosen" : null))));
    }
    if (Array.isArray(s.plans) && s.plans.length) {
      const list = el("div", "plans");
      s.plans.forEach((p, i) => {
        const world = p.world ?? i;
        const isChosen = chosen && chosen.world === world;
        const box = el("details", isChosen ? "plan chosen" : "plan",
          el("summary", null, `world ${text(world)}: ${text(p.status)}`,
            p.length !== undefined ? `, ${text(p.length)} steps` : "",
            isChosen ? " \u2190 chosen" : ""),
          el("ol", null, ...(Array.isArray(p.plan) ? p.plan : []).map((a) => el("li", null, text(a)))));
        if (p.message) box.append(el("p", "muted", text(p.message)));
        if (isChosen) box.open = true;
        list.append(box);
      });
      parts.push(section("Plans found", list));
    }
    if (chosen) {
      parts.push(section("Chose", el("p", null,
        chosen.world !== undefined && chosen.world !== null ? `world ${text(chosen.world)}: ` : "",
        text(chosen.reason))));
    }
    if (Array.isArray(s.llm_calls) && s.llm_calls.length) {
      parts.push(section("LLM calls", table(["purpose", "prompt", "completion", "cached"],
        s.llm_calls.map((c) => [text(c.purpose), text(c.prompt_tokens), text(c.completion_tokens),
          c.cached ? "yes" : "no"]))));
    }
    const other = Object.fromEntries(Object.entries(s).filter(([k]) => !KNOWN.has(k)));
    if (Object.keys(other).length) {
      parts.push(section("Other fields", el("pre", null, JSON.stringify(other, null, 1))));
    }
    return el("div", null, ...parts);
  }

  function openEpisode(r, index, stepNumber) {
    if (failedOnly.checked && data.runs[r].episodes[index].success) {
      failedOnly.checked = false;
      fillSelect();
    }
    showEpisode(r, index, stepNumber);
    return true;
  }

  function fromHash() {
    const params = new URLSearchParams(location.hash.slice(1));
    const run = Number(params.get("run") || 0);
    const runs = data.runs;
    const stepNumber = Number(params.get("step") || 0);
    if (!params.has("game")) {  // "#run=1&step=3": that run's first game
      return params.has("run") && runs[run] && runs[run].episodes.length > 0
        ? openEpisode(run, 0, stepNumber) : false;
    }
    const candidates = runs[run] ? [run] : runs.map((_, i) => i);
    for (const r of candidates) {
      const index = runs[r].episodes.findIndex((ep) => ep.game === params.get("game"));
      if (index >= 0) return openEpisode(r, index, stepNumber);
    }
    return false;
  }

  select.addEventListener("change", () => {
    const [run, index] = select.value.split(":").map(Number);
    showEpisode(run, index, 0);
  });
  failedOnly.addEventListener("change", () => {
    fillSelect();
    if (select.value && select.value !== `${current.run}:${current.index}`) {
      select.dispatchEvent(new Event("change"));
    }
  });
  prev.addEventListener("click", () => showStep(step - 1));
  next.addEventListener("click", () => showStep(step + 1));
  timeline.addEventListener("click", (event) => {
    const item = event.target.closest("li[data-step]");
    if (item) showStep(Number(item.dataset.step));
  });
  document.addEventListener("keydown", (event) => {
    if (event.target instanceof HTMLSelectElement || event.target instanceof HTMLInputElement) return;
    if (event.key === "ArrowLeft") showStep(step - 1);
    if (event.key === "ArrowRight") showStep(step + 1);
  });
  window.addEventListener("hashchange", () => {
    const params = new URLSearchParams(location.hash.slice(1));
    const same = current && (params.get("game") ?? data.runs[current.run].episodes[0].game) ===
      current.episode.game && Number(params.get("run") || 0) === current.run;
    if (same) {
      if (Number(params.get("step") || 0) !== step) showStep(Number(params.get("step") || 0));
    } else fromHash();
  });

  fillSelect();
  if (!fromHash() && select.options.length) {
    const [run, index] = select.options[0].value.split(":").map(Number);
    showEpisode(run, index, 0);
  }
  document.body.dataset.viewer = "ready";
})();
