// The operator's page of semmem serve: the live scene, the knowledge graph, an instruction
// box, the robot's open questions and the history. Everything the memory says is put on the
// page as text (textContent, canvas labels): never as markup.
"use strict";

(() => {
  const SVG = "http://www.w3.org/2000/svg";
  const COLOUR = /^#[0-9a-fA-F]{6}$/;
  const MAX_LABELLED = 60; // objects named in the scene view; beyond it, on hover
  const HISTORY_SHOWN = 20;
  const READABLE_ZOOM = 0.55; // below it a box's text is too small to read
  const params = new URLSearchParams(window.location.search);
  if (params.get("token")) {
    sessionStorage.setItem("semmem-token", params.get("token"));
    params.delete("token");
    const rest = params.toString();
    window.history.replaceState(null, "", window.location.pathname + (rest ? "?" + rest : ""));
  }
  const token = sessionStorage.getItem("semmem-token");
  const pageId = Math.random().toString(36).slice(2, 10);
  let runNumber = 0;

  const state = {
    objects: [], robots: {}, revision: null, colors: {}, figure: null, episode: null,
    questions: new Map(), changes: [], cy: null, viewed: false,
  };
  window.semmem = state; // for people and tests looking at the page from its console

  // ------------------------------------------------------------------ helpers
  const $ = (id) => document.getElementById(id);

  function el(tag, props, ...children) {
    const node = document.createElement(tag);
    for (const [key, value] of Object.entries(props || {})) {
      if (key === "class") node.className = value;
      else if (key === "dataset") Object.assign(node.dataset, value);
      else if (key.startsWith("on")) node.addEventListener(key.slice(2), value);
      else node.setAttribute(key, value);
    }
    for (const child of children) {
      if (child === null || child === undefined) continue;
      node.append(typeof child === "string" ? document.createTextNode(child) : child);
    }
    return node;
  }

  function svg(tag, attrs, text) {
    const node = document.createElementNS(SVG, tag);
    for (const [key, value] of Object.entries(attrs || {})) node.setAttribute(key, String(value));
    if (text !== undefined) node.textContent = text;
    return node;
  }

  function swatch(colour) {
    const box = el("span", { class: "swatch" });
    if (COLOUR.test(colour || "")) box.style.backgroundColor = colour;
    return box;
  }

  function authHeaders(extra) {
    const headers = Object.assign({}, extra || {});
    if (token) headers.Authorization = "Bearer " + token;
    return headers;
  }

  async function api(method, path, body) {
    const init = { method, headers: authHeaders(body === undefined ? {} : { "Content-Type": "application/json" }) };
    if (body !== undefined) init.body = JSON.stringify(body);
    let response;
    try {
      response = await fetch(path, init);
    } catch (error) {
      return { ok: false, status: 0, data: { status: "error", message: "the service cannot be reached: " + error } };
    }
    let data = null;
    try { data = await response.json(); } catch (error) { data = null; }
    return { ok: response.ok, status: response.status, data };
  }

  function errorText(data, status) {
    if (data && typeof data.message === "string") return data.message + (data.hint ? " (" + data.hint + ")" : "");
    return "the service answered HTTP " + status;
  }

  function clear(node) { while (node.firstChild) node.removeChild(node.firstChild); }

  // ------------------------------------------------------------------ the scene's top view
  function bounds(objects) {
    let xs = [0, 0.6], ys = [-0.3, 0.3];
    for (const o of objects) {
      const [x, y] = o.position;
      xs.push(x); ys.push(y);
    }
    const pad = 0.06;
    return { x0: Math.min(...xs) - pad, x1: Math.max(...xs) + pad, y0: Math.min(...ys) - pad, y1: Math.max(...ys) + pad };
  }

  function drawScene() {
    const view = $("scene-view");
    clear(view);
    const objects = state.objects;
    const b = bounds(objects);
    // screen x = -y (the robot's left is on the left), screen y = -x (away from the robot is up); mm
    const left = -b.y1 * 1000, top = -b.x1 * 1000;
    const width = (b.y1 - b.y0) * 1000, height = (b.x1 - b.x0) * 1000;
    view.setAttribute("viewBox", `${left} ${top} ${width} ${height}`);
    const font = Math.max(width, height) / 45;
    for (let gx = Math.ceil(b.y0 * 10); gx <= Math.floor(b.y1 * 10); gx++) {
      view.append(svg("line", { x1: -gx * 100, x2: -gx * 100, y1: top, y2: top + height, stroke: "#ddd6c6", "stroke-width": font / 10 }));
    }
    for (let gy = Math.ceil(b.x0 * 10); gy <= Math.floor(b.x1 * 10); gy++) {
      view.append(svg("line", { x1: left, x2: left + width, y1: -gy * 100, y2: -gy * 100, stroke: "#ddd6c6", "stroke-width": font / 10 }));
    }
    const robotNames = Object.keys(state.robots);
    const robot = svg("g", { class: "robot" });
    robot.append(svg("circle", { cx: 0, cy: 0, r: font * 1.2, fill: "#233a5e" }));
    robot.append(svg("text", { x: font * 1.6, y: -font * 0.3, "font-size": font }, robotNames.map((n) => n + " (" + state.robots[n] + ")").join(", ") || "robot base"));
    view.append(robot);
    const labelled = objects.length <= MAX_LABELLED;
    for (const o of objects) {
      const [x, y] = o.position;
      const dims = o.dimensions || [0.02, 0.02, 0.02];
      const yaw = (o.orientation || [0, 0, 0])[2] || 0;
      const g = svg("g", { class: "object", "data-name": o.name, "data-type": o.type, "data-color": o.color || "", transform: `translate(${-y * 1000} ${-x * 1000})` });
      const fill = COLOUR.test(state.colors[o.color] || "") ? state.colors[o.color] : "#bbbbbb";
      // the object's x runs up the screen at yaw 0; a positive yaw turns it to the robot's left
      g.append(svg("rect", {
        x: -dims[1] * 500, y: -dims[0] * 500, width: dims[1] * 1000, height: dims[0] * 1000,
        fill, stroke: o.type === "NewObject" ? "#c0392b" : "#333", "stroke-width": font / 8,
        transform: `rotate(${-yaw * 180 / Math.PI})`,
      }));
      g.append(svg("title", {}, `${o.name}: ${o.type}${o.color ? ", " + o.color : ""}${o.label ? " (" + o.label + ")" : ""}`));
      if (labelled) {
        g.append(svg("text", { x: dims[1] * 500 + font * 0.3, y: -font * 0.1, "font-size": font }, o.name));
        g.append(svg("text", { class: "type", x: dims[1] * 500 + font * 0.3, y: font * 0.95, "font-size": font * 0.85, fill: "#555" }, o.type + (o.color ? ", " + o.color : "")));
      }
      g.addEventListener("click", () => showObject(o));
      view.append(g);
    }
    $("scene-count").textContent = `(${objects.length} object${objects.length === 1 ? "" : "s"})`;
    const list = $("scene-list");
    clear(list);
    for (const o of objects.slice(0, 500)) {
      list.append(el("li", { dataset: { name: o.name, type: o.type } }, swatch(state.colors[o.color]), `${o.name}: ${o.type}`,
        o.color ? `, ${o.color}` : "", o.size ? `, ${o.size}` : "", o.label ? ` \u201c${o.label}\u201d` : ""));
    }
    if (objects.length > 500) list.append(el("li", {}, `\u2026 and ${objects.length - 500} more`));
  }

  function applyScene(data) {
    if (Array.isArray(data.objects)) state.objects = data.objects;
    if (data.robots) state.robots = data.robots;
    state.revision = data.revision || state.revision;
    drawScene();
    state.changes.push({ kind: "scene", revision: state.revision, at: Date.now(), count: state.objects.length });
  }

  // ------------------------------------------------------------------ the knowledge graph
  const FILLS = { type: "#dbe8f6", quality: "#e4f2dc", action: "#efe0f7", skill: "#f7f1c9", individual: "#fbe3c8", unknown: "#f6d0d0", group: "#fbe3c8", episode: "#ffffff" };
  const EDGE_COLOURS = { is: "#3b5f96", has: "#4c7d33", actor: "#7a3fa0", object: "#7a3fa0", destination: "#7a3fa0", skill: "#8a6d00", "instance-of": "#b0601c", relation: "#555555" };

  function figureQuery() {
    const query = new URLSearchParams({ view: $("graph-view").value, format: "json" });
    const focus = $("graph-type").value.trim();
    if (focus) query.set("type", focus);
    const depth = $("graph-depth").value.trim();
    if (depth) query.set("depth", depth);
    if (state.episode) query.set("episode", state.episode);
    return query;
  }

  let figureTimer = null;
  function scheduleFigure() {
    clearTimeout(figureTimer);
    figureTimer = setTimeout(loadFigure, 20);
  }

  async function loadFigure() {
    const answer = await api("GET", "/figure?" + figureQuery().toString());
    if (!answer.ok) {
      $("graph-status").textContent = "the graph cannot be drawn: " + errorText(answer.data, answer.status);
      return;
    }
    state.figure = answer.data;
    state.colors = Object.assign({}, answer.data.colors || {});
    drawFigure(answer.data);
    drawScene();
    state.changes.push({ kind: "figure", at: Date.now(), nodes: answer.data.nodes.length });
  }

  function nodeLabel(node) {
    return [node.title, ...(node.mark ? [node.mark] : []), ...node.rows.map((r) => r.text)].join("\n");
  }

  function drawFigure(figure) {
    if (typeof window.cytoscape !== "function") {
      $("graph-status").textContent = "the graph library did not load";
      return;
    }
    const elements = [];
    for (const node of figure.nodes) {
      const item = { group: "nodes", data: { id: node.id, label: nodeLabel(node), kind: node.kind, mark: node.mark || "", w: node.width || 120, h: node.height || 40 } };
      if (figure.laid_out && node.x !== undefined) item.position = { x: node.x, y: node.y };
      elements.push(item);
    }
    for (const edge of figure.edges) {
      elements.push({ group: "edges", data: { id: edge.id, source: edge.source, target: edge.target, label: edge.label, kind: edge.kind, mark: edge.mark || "" } });
    }
    const keepView = state.cy && state.viewed;
    const zoom = keepView ? state.cy.zoom() : null, pan = keepView ? state.cy.pan() : null;
    if (state.cy) state.cy.destroy();
    state.cy = window.cytoscape({
      container: $("graph"), elements, minZoom: 0.05, maxZoom: 4,
      layout: figure.laid_out ? { name: "preset" } : { name: "breadthfirst", directed: true, spacingFactor: 1.1 },
      style: [
        { selector: "node", style: {
          shape: "round-rectangle", label: "data(label)", "text-wrap": "wrap", "text-valign": "center", "text-halign": "center",
          "font-size": 11, "font-family": "DejaVu Sans, sans-serif", width: "data(w)", height: "data(h)", "text-max-width": "data(w)",
          "background-color": (n) => FILLS[n.data("kind")] || "#fff", "border-width": 1, "border-color": "#555" } },
        { selector: "node[mark != '']", style: { "border-width": 3, "border-color": "#c0392b" } },
        { selector: "node:selected", style: { "border-width": 3, "border-color": "#1f6fd1" } },
        { selector: "edge", style: {
          "curve-style": "bezier", width: 1.2, "line-color": (e) => EDGE_COLOURS[e.data("kind")] || "#333",
          "target-arrow-shape": "triangle", "target-arrow-color": (e) => EDGE_COLOURS[e.data("kind")] || "#333",
          label: "data(label)", "font-size": 10, color: (e) => EDGE_COLOURS[e.data("kind")] || "#333",
          "text-background-color": "#fff", "text-background-opacity": 0.85, "text-background-padding": 1 } },
        { selector: "edge[kind = 'instance-of'], edge[kind = 'relation']", style: { "line-style": "dashed" } },
        { selector: "edge[label = 'next to']", style: { "target-arrow-shape": "none" } },
        { selector: "edge[mark != '']", style: { width: 3, "line-color": "#c0392b", "target-arrow-color": "#c0392b" } },
      ],
    });
    state.cy.on("tap", "node", (event) => showNode(event.target.id()));
    state.cy.on("viewport", () => { state.viewed = true; });
    if (keepView) {
      state.cy.zoom(zoom); state.cy.pan(pan); state.viewed = true;
    } else {
      state.cy.fit(undefined, 20);
      if (state.cy.zoom() < READABLE_ZOOM) { // too small to read: the scene's part, readable
        const scene = state.cy.nodes("[kind = 'individual'], [kind = 'unknown'], [kind = 'group'], [kind = 'episode']");
        state.cy.zoom(READABLE_ZOOM);
        state.cy.center(scene.length ? scene : undefined);
      }
      state.viewed = false;
    }
    const notes = [figure.title, ...(figure.notes || [])];
    if (!figure.laid_out) notes.push("(Graphviz is not installed on the service: laid out by the page)");
    $("graph-status").textContent = notes.join(" \u2014 ");
    $("graph-episode").hidden = !state.episode;
    $("graph-now").hidden = !state.episode;
    $("graph-episode").textContent = state.episode ? "episode " + state.episode : "";
  }

  function list(title, items) {
    return [el("dt", {}, title), el("dd", {}, items && items.length ? items.join(", ") : "none")];
  }

  function showNode(id) {
    const node = (state.figure && state.figure.nodes.find((n) => n.id === id)) || null;
    const box = $("details");
    clear(box);
    if (!node) return;
    const d = node.data || {};
    const dl = el("dl", { dataset: { node: node.id } });
    dl.append(el("dt", {}, node.title), el("dd", {}, node.kind + (node.mark ? ", " + node.mark + " in the episode" : "")));
    if (node.kind === "type") {
      dl.append(...list("is a kind of", d.parents), ...list("kinds of it", d.children), ...list("has", d.has),
        ...list("instances", d.instances), ...list("actions", d.actions));
    } else if (node.kind === "action") {
      dl.append(...list("skill", [d.skill]), ...list("robot types", d.actor_types), ...list("object type", [d.object_type]),
        ...list("destination types", d.destination_types));
    } else if (node.kind === "group") {
      dl.append(...list(`${d.count} individuals`, d.names));
    } else {
      for (const [key, value] of Object.entries(d)) {
        if (value !== null && typeof value !== "object") dl.append(el("dt", {}, key), el("dd", {}, String(value)));
        else if (Array.isArray(value)) dl.append(el("dt", {}, key), el("dd", {}, value.map((v) => typeof v === "object" ? JSON.stringify(v) : String(v)).join(", ")));
      }
    }
    for (const row of node.rows) dl.append(el("dd", {}, swatch(row.swatch), row.text));
    box.append(dl);
  }

  function showObject(o) {
    if (state.cy && state.cy.getElementById("obj:" + o.name).length) {
      state.cy.$(":selected").unselect();
      state.cy.getElementById("obj:" + o.name).select();
      showNode("obj:" + o.name);
    }
  }

  // ------------------------------------------------------------------ instructions and results
  function showResult(result, status) {
    const box = $("result");
    clear(box);
    state.changes.push({ kind: "result", at: Date.now(), status: result && result.status });
    if (!result || typeof result !== "object") {
      box.append(el("p", { class: "error" }, "the service answered HTTP " + status));
      return;
    }
    if (result.status === "error") {
      box.append(el("p", { class: "error" }, "not run: " + errorText(result, status)));
      return;
    }
    box.append(el("p", {}, el("span", { class: "status" }, String(result.status)), " \u2014 ", String(result.instruction || "")));
    for (const step of result.steps || []) {
      box.append(el("p", {}, `${step.action} ${step.target} by ${step.actor} [${step.action_individual}, skill ${step.skill}]: ${step.executed ? (step.success ? "done" : "failed") : "planned, not executed"}`));
    }
    for (const fact of result.learned || []) box.append(el("p", {}, "learned: " + fact));
    if (result.message) box.append(el("p", {}, String(result.message)));
    if (result.question && result.status !== "done") box.append(el("p", {}, "unanswered: " + result.question));
  }

  async function runInstruction(event) {
    event.preventDefault();
    const text = $("instruction").value;
    if (!text.trim()) {
      showResult({ status: "error", message: "type an instruction first, e.g. 'YuMi, pick the green nut!'" }, 0);
      return;
    }
    runNumber += 1;
    const runId = `page-${pageId}-${runNumber}`;
    clear($("result"));
    $("result").append(el("p", { class: "hint" }, "running \u2026 (questions appear below)"));
    const answer = await api("POST", "/run", { instruction: text, ask: true, run_id: runId });
    showResult(answer.data, answer.status);
  }

  // ------------------------------------------------------------------ questions
  function drawQuestions() {
    const box = $("questions");
    clear(box);
    if (!state.questions.size) {
      box.append(el("p", { class: "hint" }, "No open question."));
      return;
    }
    for (const q of state.questions.values()) {
      const proposals = el("div", { class: "proposals" });
      for (const p of q.proposals || []) {
        proposals.append(el("button", { type: "button", class: "proposal", title: p.reason || "", dataset: { answer: p.answer }, onclick: () => answerQuestion(q.id, p.answer) }, p.answer));
      }
      const input = el("input", { class: "free-answer", autocomplete: "off", placeholder: "or type an answer, e.g. 'sprocket is a part'", "aria-label": "answer" });
      const form = el("form", { onsubmit: (event) => { event.preventDefault(); answerQuestion(q.id, input.value); } }, input, el("button", { type: "submit" }, "Answer"));
      const note = el("p", { class: "hint note" });
      box.append(el("div", { class: "question", dataset: { id: q.id, kind: q.kind || "" } }, el("p", {}, String(q.question)), proposals, form, note));
    }
  }

  async function answerQuestion(id, text) {
    if (!String(text).trim()) return;
    const answer = await api("POST", "/questions/" + encodeURIComponent(id), { answer: String(text) });
    if (!answer.ok) {
      const box = document.querySelector(`.question[data-id="${CSS.escape(id)}"] .note`);
      if (box) box.textContent = "not taken: " + errorText(answer.data, answer.status);
      return;
    }
    state.questions.delete(id);
    drawQuestions();
  }

  // ------------------------------------------------------------------ history
  let historyTimer = null;
  function scheduleHistory() {
    clearTimeout(historyTimer);
    historyTimer = setTimeout(loadHistory, 20);
  }

  async function loadHistory() {
    const answer = await api("GET", "/history?last=" + HISTORY_SHOWN);
    const box = $("history");
    if (!answer.ok) {
      clear(box);
      box.append(el("li", { class: "error" }, errorText(answer.data, answer.status)));
      return;
    }
    clear(box);
    for (const e of [...answer.data.episodes].reverse()) {
      const time = String(e.time || "").replace("T", " ").slice(0, 19);
      const what = e.kind === "instruction" ? `${e.status}: \u201c${e.instruction}\u201d` : (e.facts || []).join("; ");
      const item = el("li", { dataset: { id: e.id, kind: e.kind } }, el("span", { class: "kind" }, `${time} ${e.kind} `), what, " ",
        el("button", { type: "button", title: "mark what it did on the graph", onclick: () => { state.episode = e.id; loadFigure(); } }, "show"));
      for (const fact of e.kind === "instruction" ? e.facts || [] : []) item.append(el("div", { class: "hint" }, "learned: " + fact));
      box.append(item);
    }
    state.changes.push({ kind: "history", at: Date.now(), episodes: answer.data.episodes.length });
  }

  // ------------------------------------------------------------------ the event stream
  function connect() {
    const source = new EventSource("/events" + (token ? "?token=" + encodeURIComponent(token) : ""));
    source.onopen = () => { $("connection").dataset.state = "live"; $("connection").textContent = "live"; };
    source.onerror = () => { $("connection").dataset.state = "lost"; $("connection").textContent = "reconnecting"; };
    const on = (kind, handler) => source.addEventListener(kind, (event) => {
      let data;
      try { data = JSON.parse(event.data); } catch (error) { return; }
      handler(data);
    });
    on("scene", (data) => {
      if (!Array.isArray(data.objects) && !data.initial) {
        api("GET", "/scene").then((a) => { if (a.ok) applyScene({ objects: a.data, robots: data.robots, revision: data.revision }); });
      } else {
        applyScene(data);
      }
      if (!data.initial) scheduleFigure();
    });
    on("question", (q) => { state.questions.set(q.id, q); drawQuestions(); });
    on("answered", (a) => { state.questions.delete(a.id); drawQuestions(); });
    on("run", () => scheduleHistory());
    on("learned", () => { scheduleFigure(); scheduleHistory(); });
    on("lagged", () => { scheduleFigure(); scheduleHistory(); });
    return source;
  }

  async function start() {
    $("instruction-form").addEventListener("submit", runInstruction);
    $("graph-view").addEventListener("change", loadFigure);
    $("graph-type").addEventListener("change", loadFigure);
    $("graph-depth").addEventListener("change", loadFigure);
    $("graph-fit").addEventListener("click", () => { if (state.cy) { state.cy.fit(undefined, 20); state.viewed = false; } });
    $("graph-now").addEventListener("click", () => { state.episode = null; loadFigure(); });
    const health = await api("GET", "/health");
    if (health.ok) $("where").textContent = `cell ${health.data.cell} \u2014 ${health.data.memory}`;
    const questions = await api("GET", "/questions");
    if (questions.ok) for (const q of questions.data) state.questions.set(q.id, q);
    drawQuestions();
    connect();
    await Promise.all([loadFigure(), loadHistory()]);
  }

  start();
})();
