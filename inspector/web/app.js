// The teamd inspector's page: one WebSocket (/ws), a view per tab; the server sends what
// the open tab shows (docs/inspector.md). No library, no build step.
"use strict";
const $ = (s) => document.querySelector(s);
const el = (tag, attrs = {}, ...children) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v; else if (k === "text") e.textContent = v; else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
};
const svg = (tag, attrs = {}) => {
  const e = document.createElementNS("http://www.w3.org/2000/svg", tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  return e;
};

const state = { view: "mas", agent: "", control: false, mas: null, previous: null, mind: {}, history: null,
                plans: null, team: null, robots: null, ended: false };
window.inspector = state;  // for tests and the curious

let socket;
function connect() {
  socket = new WebSocket(`ws://${location.host}/ws${location.search}`);
  socket.onopen = () => { $("#status").textContent = "connected"; subscribe(); };
  socket.onclose = () => {
    if (state.exit !== undefined) return;  // "ended" said how
    state.ended = true;
    const s = $("#status");
    s.textContent = state.mas && state.mas.stopping ? "the MAS has ended" : "disconnected (the MAS ended?)";
    s.className = "ended";
  };
  socket.onmessage = (m) => receive(JSON.parse(m.data));
}
const send = (o) => { if (socket && socket.readyState === 1) socket.send(JSON.stringify(o)); };
const subscribe = () => send({ view: state.view === "controls" ? "mas" : state.view, agent: state.agent });

function receive(m) {
  switch (m.type) {
    case "hello":
      state.control = m.control;
      $("#controls-tab").hidden = !m.control;
      break;
    case "mas": {
      m.at = performance.now();
      state.mas = m;
      // Rates against the newest snapshot at least a second old (snapshots can come close together).
      state.samples = (state.samples || []).filter((x) => m.at - x.at < 3000);
      state.samples.push(m);
      const old = state.samples.filter((x) => m.at - x.at >= 1000);
      state.previous = old.length ? old[old.length - 1] : state.samples[0];
      renderMas();
      break;
    }
    case "mind":
      if (!m.delta || state.mind.agent !== m.agent) state.mind = { agent: m.agent };
      for (const k of ["beliefs", "events", "intentions", "mailbox", "cycle"]) if (k in m) state.mind[k] = m[k];
      if (state.history === null || state.historyAt === null) renderMind(state.mind);
      break;
    case "history": state.history = m.minds; showHistory(); break;
    case "plans": state.plans = m; renderPlans(); break;
    case "team": state.team = m; renderTeam(); break;
    case "robots": state.robots = m.robots; renderRobots(); break;
    case "control": $("#control-reply").textContent = `${m.control} ${m.agent || "(whole MAS)"}: ok`; break;
    case "ended": {
      state.ended = true; state.exit = m.status;
      const s = $("#status");
      s.textContent = `the MAS has ended (exit status ${m.status})`;
      s.className = "ended";
      break;
    }
    case "error": $("#control-reply").textContent = m.message; console.warn(m.message); break;
  }
}

// ---- tabs ----
function show(view) {
  state.view = view || "mas";
  for (const a of document.querySelectorAll("#tabs a")) a.classList.toggle("active", a.dataset.view === state.view);
  for (const s of document.querySelectorAll(".view")) s.hidden = s.id !== `view-${state.view}`;
  subscribe();
}
window.addEventListener("hashchange", () => show(location.hash.slice(1)));

// ---- MAS ----
function rate(name, field) {
  const now = state.mas, before = state.previous;
  if (!before) return "";
  const a = before.agents.find((x) => x.name === name), b = now.agents.find((x) => x.name === name);
  const dt = (now.at - before.at) / 1000;
  if (!a || !b || dt < 0.2) return "";
  return ((b[field] - a[field]) / dt).toFixed(1);
}
function renderMas() {
  const m = state.mas;
  const body = $("#agents tbody");
  body.replaceChildren(...m.agents.map((a) => {
    const link = el("a", { href: "#mind", text: a.name });
    link.onclick = () => { state.agent = a.name; syncAgentSelect(); };
    return el("tr", { "data-agent": a.name },
      el("td", {}, link), el("td", { class: `state-${a.state}`, text: a.state }),
      el("td", { class: "num", text: a.cycles }), el("td", { class: "num", text: rate(a.name, "cycles") }),
      el("td", { class: "num", text: a.events }), el("td", { class: "num", text: a.intentions }),
      el("td", { class: "num", text: a.mailbox }),
      el("td", { class: "num", text: rate(a.name, "messages_in") }), el("td", { class: "num", text: rate(a.name, "messages_out") }),
      el("td", { class: "num", text: a.messages_in }), el("td", { class: "num", text: a.messages_out }));
  }));
  $("#status").textContent = `mission ${(m.mission_ms / 1000).toFixed(1)} s` + (m.paused ? " · PAUSED" : "") +
    (m.stopping ? " · stopping" : "");
  syncAgentSelect();
  renderControls();
}

// ---- Mind ----
function syncAgentSelect() {
  const select = $("#mind-agent");
  const names = state.mas ? state.mas.agents.map((a) => a.name) : [];
  if (!state.agent && names.length) state.agent = names[0];
  if (select.options.length !== names.length) select.replaceChildren(...names.map((n) => el("option", { value: n, text: n })));
  if (select.value !== state.agent) select.value = state.agent;
}
$("#mind-agent").onchange = (e) => {
  state.agent = e.target.value; state.mind = {}; state.history = null; state.historyAt = null; state.plans = null;
  $("#plans").replaceChildren(); subscribe();
};
$("#belief-filter").oninput = () => renderMind(currentMind());
$("#plan-filter").oninput = () => renderPlans();
const currentMind = () => (state.history && state.historyAt !== null ? state.history[state.historyAt] : state.mind);

function renderMind(mind) {
  if (!mind) return;
  $("#mind-cycle").textContent = mind.cycle !== undefined ? `cycle ${mind.cycle} · mailbox ${mind.mailbox}` : "";
  const filter = $("#belief-filter").value.trim().toLowerCase();
  const groups = new Map();
  for (const b of mind.beliefs || []) {
    if (filter && !b.text.toLowerCase().includes(filter) && !b.key.toLowerCase().includes(filter)) continue;
    if (!groups.has(b.key)) groups.set(b.key, []);
    groups.get(b.key).push(b);
  }
  $("#beliefs").replaceChildren(...[...groups.entries()].sort().map(([key, list]) =>
    el("div", { class: "group", "data-key": key }, el("div", { class: "key", text: `${key} (${list.length})` }),
      ...list.map((b) => el("div", { class: "belief", text: b.text, title: "sources: " + b.sources.join(", ") })))));
  $("#events").replaceChildren(...(mind.events || []).map((e) =>
    el("li", { text: e.trigger + (e.internal ? `  (intention ${e.intention})` : "") })));
  $("#intentions").replaceChildren(...(mind.intentions || []).map((i) =>
    el("div", { class: "intention" }, el("div", { text: `intention ${i.id}: ${i.state}` }),
      ...i.stack.map((m) => renderMeans(m)))));
}
function renderMeans(m) {
  const pre = el("pre");
  const at = m.step ? m.plan.indexOf(m.step) : -1;
  if (at >= 0) pre.append(m.plan.slice(0, at), el("span", { class: "step", text: m.step }), m.plan.slice(at + m.step.length));
  else pre.textContent = m.plan;
  return el("div", { class: "means" },
    el("div", {}, el("code", { text: m.label }), "  ", el("code", { text: m.trigger })),
    el("div", { class: "where", text: `${m.file}:${m.line}` + (m.step ? ` — next: ${m.step}` : " — body done") }),
    pre, el("div", { class: "where", text: "bindings " + m.bindings }));
}
$("#plans-load").onclick = () => send({ get: "plans", agent: state.agent });
function renderPlans() {
  if (!state.plans || state.plans.agent !== state.agent) return;
  const filter = $("#plan-filter").value.trim().toLowerCase();
  $("#plans").replaceChildren(...state.plans.plans.filter((p) => !filter || p.text.toLowerCase().includes(filter)).map((p) =>
    el("div", { class: "plan" }, el("div", { class: "where", text: `${p.file}:${p.line}` }), el("pre", { text: p.text }))));
}
$("#history-load").onclick = () => send({ get: "history", agent: state.agent });
$("#history-live").onclick = () => { state.history = null; state.historyAt = null; showHistory(); renderMind(state.mind); };
$("#history-slider").oninput = (e) => { state.historyAt = Number(e.target.value); showHistory(); renderMind(currentMind()); };
function showHistory() {
  const slider = $("#history-slider");
  if (!state.history || !state.history.length) {
    slider.disabled = true; $("#history-at").textContent = state.history ? "no cycles kept yet" : "live"; return;
  }
  slider.disabled = false; slider.max = state.history.length - 1;
  if (state.historyAt === null || state.historyAt === undefined) state.historyAt = state.history.length - 1;
  slider.value = state.historyAt;
  $("#history-at").textContent = `cycle ${state.history[state.historyAt].cycle} (${state.historyAt + 1} of ${state.history.length})`;
  renderMind(currentMind());
}

// ---- Team ----
function renderTeam() {
  const t = state.team;
  $("#tasks").replaceChildren(...t.tasks.map((task) => {
    const claim = (a, i) => task.claims.find((c) => c.action === a && c.item === i);
    const outcome = (a, i) => task.outcomes.find((o) => o.action === a && o.item === i);
    const items = [...task.items];
    for (const c of task.claims) if (!items.includes(c.item)) items.push(c.item);
    const table = el("table", { class: "outcomes" },
      el("tr", {}, el("th", { text: "item" }), ...task.actions.map((a) => el("th", { text: a }))),
      ...items.map((i) => el("tr", { "data-item": i }, el("th", { text: i }), ...task.actions.map((a) => {
        const o = outcome(a, i), c = claim(a, i);
        if (o) return el("td", { class: "done", text: o.value });
        if (c && c.holder !== "none") return el("td", { class: "claimed", text: `claimed by ${c.holder}` });
        return el("td", { text: "" });
      }))));
    const claims = el("ul", { class: "claims" }, ...task.claims.map((c) =>
      el("li", { "data-claim": `${c.action} ${c.item}`, text: `${c.action} on ${c.item}: ${c.holder}` })));
    return el("div", { class: "task", "data-task": task.task },
      el("h2", { text: `task ${task.task} · plan ${task.plan} · ${task.status || "running"}` }),
      el("div", { text: `initiator ${task.initiator} · team ${task.team.join(", ")}` +
        (task.exhausted.length ? ` · exhausted: ${task.exhausted.map((e) => `${e.action} by ${e.member}`).join(", ")}` : "") }),
      el("h2", { text: "Outcomes (rows: items; columns: actions)" }), table,
      el("h2", { text: "Claims" }), claims,
      task.lost.length ? el("div", { class: "timeline-lost", text: "lost: " + task.lost.map((l) => `${l.agent} (${l.why})`).join(", ") }) : "");
  }));
  $("#timeline").replaceChildren(...t.timeline.map((e) =>
    el("li", { class: `timeline-${e.kind}`, text: `${(e.ms / 1000).toFixed(1)} s  ${e.task}: ${e.text}` })));
}

// ---- Robots ----
const colours = { Red: "#e53935", Navy: "#1a237e", Green: "#43a047", Blue: "#1e88e5", Yellow: "#fdd835", Black: "#222" };
const palette = ["#d81b60", "#1e88e5", "#43a047", "#fb8c00", "#8e24aa"];
function renderRobots() {
  const robots = state.robots || [];
  $("#robots tbody").replaceChildren(...robots.map((r) => el("tr", { "data-robot": r.name },
    el("td", { text: r.name }), el("td", { text: r.agent }), el("td", { class: `link-${r.link}`, text: r.link }),
    el("td", { text: r.profile }), el("td", { class: "num", text: `${r.commands_done}/${r.commands_failed} of ${r.commands}` }),
    el("td", { class: "num", text: r.sent }), el("td", { class: "num", text: r.acked }),
    el("td", { class: "num", text: r.resent }), el("td", { class: "num", text: r.outstanding }),
    el("td", { class: "num", text: r.heartbeat_rtt_ms >= 0 ? `${r.heartbeat_rtt_ms.toFixed(1)} ms` : "—" }))));
  const area = $("#arena");
  const world = robots.find((r) => r.fake);
  const w = world ? world.fake.width : 200, h = world ? world.fake.height : 240;
  area.setAttribute("viewBox", `-5 -5 ${w + 10} ${h + 10}`);
  const g = svg("g", { transform: `translate(0 ${h}) scale(1 -1)` });
  g.append(svg("rect", { x: 0, y: 0, width: w, height: h, fill: "#f5f5f5", stroke: "#999" }));
  const showFake = $("#layer-fake").checked, showBridge = $("#layer-bridge").checked;
  if (world && showFake) {
    const layer = svg("g", { class: "layer-fake" });
    for (const b of world.fake.obstacles) layer.append(svg("rect", { x: b[0], y: b[1], width: b[2] - b[0], height: b[3] - b[1], fill: "#8d6e63" }));
    for (const s of world.fake.sheets) layer.append(svg("rect", { x: s.x - s.w / 2, y: s.y - s.h / 2, width: s.w, height: s.h,
      fill: colours[s.colour] || "#999", "fill-opacity": s.removed ? 0.15 : 0.45, stroke: "#555", "stroke-dasharray": s.removed ? "2 2" : "" }));
    robots.forEach((r, i) => {
      if (!r.fake) return;
      if (r.fake.track.length) layer.append(svg("polyline", { points: r.fake.track.map((p) => p.join(",")).join(" "),
        fill: "none", stroke: palette[i % palette.length], "stroke-opacity": 0.35, "stroke-width": 1, "stroke-dasharray": "3 2" }));
      layer.append(svg("circle", { class: "robot-truth", cx: r.fake.truth.x, cy: r.fake.truth.y, r: 10, fill: "none",
        stroke: palette[i % palette.length], "stroke-dasharray": "3 2" }));
    });
    g.append(layer);
  }
  if (showBridge) {
    const layer = svg("g", { class: "layer-bridge" });
    robots.forEach((r, i) => {
      const colour = palette[i % palette.length];
      if (r.track.length) layer.append(svg("polyline", { points: r.track.map((p) => p.join(",")).join(" "), fill: "none", stroke: colour, "stroke-width": 1.5 }));
      for (const f of r.found) layer.append(svg("circle", { class: "found", cx: f.x, cy: f.y, r: 4, fill: colours[f.colour] || "#999", stroke: "#000" }));
      if (r.pose) {
        const rad = (r.pose.heading * Math.PI) / 180;
        const robot = svg("g", { class: "robot", "data-robot": r.name });
        robot.append(svg("circle", { cx: r.pose.x, cy: r.pose.y, r: 10, fill: colour, "fill-opacity": 0.8 }),
          svg("line", { x1: r.pose.x, y1: r.pose.y, x2: r.pose.x + 14 * Math.cos(rad), y2: r.pose.y + 14 * Math.sin(rad), stroke: "#000", "stroke-width": 2 }));
        layer.append(robot);
      }
    });
    g.append(layer);
  }
  const labels = svg("g");
  robots.forEach((r) => {
    if (!r.pose) return;
    const t = svg("text", { x: r.pose.x + 12, y: h - r.pose.y - 12, "font-size": 9 });
    t.textContent = r.name;
    labels.append(t);
  });
  area.replaceChildren(g, labels);
}
$("#layer-fake").onchange = renderRobots;
$("#layer-bridge").onchange = renderRobots;

// ---- Controls ----
for (const b of document.querySelectorAll("[data-control]")) b.onclick = () => send({ control: b.dataset.control, agent: "" });
function renderControls() {
  if (!state.control || !state.mas) return;
  $("#agent-controls tbody").replaceChildren(...state.mas.agents.map((a) => {
    const button = (c) => { const b = el("button", { text: c }); b.onclick = () => send({ control: c, agent: a.name }); return b; };
    return el("tr", { "data-agent": a.name }, el("td", { text: a.name }), el("td", { class: `state-${a.state}`, text: a.state }),
      el("td", { class: "num", text: a.cycles }), el("td", {}, button("pause"), button("step"), button("resume")));
  }));
}

show(location.hash.slice(1));
connect();
