// whipple studio's page. It holds no mathematics: every number it shows
// comes from the server's JSON API (docs/studio.md); this script only
// reads inputs, posts them, and draws what comes back.
"use strict";

const SPEEDS = Array.from({ length: 1000 }, (_, i) => (10 * i) / 999); // m/s, 1000 speeds
const COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"];
const $ = (id) => document.getElementById(id);

const state = {
  catalogue: null,
  design: null, // the current design: the file format's JSON object
  name: "design",
  report: null, // the last good analysis
  sequence: 0, // the newest analysis request
  pendingSince: null,
  tab: "design",
  units: null, // the unit system the dynamics' speed inputs are in
  modesSequence: 0,
  plotsStale: false, // the design tab's plots wait for its next analysis
  modesSweep: null, // the last named eigenvalues over the speeds
  responseSequence: 0,
  map: null,
  mapCursor: null,
};
// What the browser test reads: counters and the last durations (ms).
window.studio = {
  redraws: 0, lastRedrawMs: null, maps: 0, lastMapMs: null, compares: 0, settled: false,
  modesRedraws: 0, lastModesMs: null, responses: 0, lastResponseMs: null, simulations: 0,
};

async function post(path, body) {
  const response = await fetch(path, {
    method: "POST",
    headers: { "content-type": "application/json" },
    body: JSON.stringify(body),
  });
  const json = await response.json();
  if (!response.ok) throw new Error(json.error || `HTTP ${response.status}`);
  return json;
}

// ---- tabs ----
const TABS = ["design", "modes", "response", "map", "compare"];
// The tabs shown beside the parameters, which keep updating as they change.
const BESIDE = ["design", "modes", "response"];
function selectTab(name, focus) {
  state.tab = name;
  for (const t of TABS) {
    const on = t === name;
    $(`tab-${t}`).setAttribute("aria-selected", String(on));
    $(`tab-${t}`).tabIndex = on ? 0 : -1;
    $(`panel-${t}`).hidden = !on;
  }
  $("workbench").hidden = !BESIDE.includes(name);
  $("workbench").dataset.tab = name;
  if (focus) $(`tab-${name}`).focus();
  if (name === "map") fillMapForm();
  if (name === "compare") fillCompareSlots();
  if (state.design) {
    if (name === "design" && state.plotsStale) analyse();
    refreshMotion(performance.now());
    saveAddress();
  }
}
for (const t of TABS) {
  $(`tab-${t}`).addEventListener("click", () => selectTab(t, false));
  $(`tab-${t}`).addEventListener("keydown", (e) => {
    const step = { ArrowRight: 1, ArrowLeft: -1 }[e.key];
    if (step) selectTab(TABS[(TABS.indexOf(t) + step + TABS.length) % TABS.length], true);
  });
}

// ---- designs ----
function entries() {
  const c = state.catalogue;
  return [...c.presets.map((p) => ({ ...p, kind: "preset" })), ...c.bicycles.map((b) => ({ ...b, kind: "bicycle" }))];
}
function entry(name) {
  return entries().find((e) => e.name === name);
}
function fieldsOf(design) {
  return state.catalogue.fields[design.form] || [];
}

function loadDesign(design, name, status) {
  state.design = { ...design };
  state.name = name;
  $("design-status").textContent = status || "";
  renderFields();
  analyse();
}

function renderFields() {
  const d = state.design;
  const units = d.units;
  $("form-legend").textContent = `Parameters: ${d.form} form, ${units === "si" ? "SI" : "the thesis's units"}`;
  $("form-hint").textContent = d.form === "appendix-b"
    ? "Appendix B's 17 inputs (lbm, in, degrees); the wheels enter only through C/a."
    : d.form === "benchmark" ? "Meijaard et al. (2007), SI." : "Hand's tensor components.";
  const box = $("fields");
  box.replaceChildren();
  for (const f of fieldsOf(d)) {
    const row = document.createElement("div");
    row.className = "field";
    row.dataset.field = f.name;
    const id = `field-${f.name}`;
    const value = d[f.name];
    const [lo, hi] = f.plausible[units];
    row.innerHTML = `<label for="${id}" title="${f.describe}">${f.name}</label>` +
      `<input id="${id}" name="${f.name}" inputmode="decimal" autocomplete="off" spellcheck="false">` +
      `<span class="unit">${f.unit[units]}</span>` +
      `<span class="hint">${f.describe}${f.required ? "" : " (optional)"}; plausible ${lo} to ${hi}</span>` +
      `<span class="reason" aria-live="polite"></span>`;
    const input = row.querySelector("input");
    input.value = value === undefined ? "" : String(value);
    input.addEventListener("input", () => edited(f, input));
    box.appendChild(row);
  }
}

function mark(name, kind, reason) {
  const row = document.querySelector(`.field[data-field="${name}"]`);
  if (!row) return false;
  row.classList.toggle("bad", kind === "bad");
  row.classList.toggle("warn", kind === "warn");
  row.querySelector(".reason").textContent = reason || "";
  row.querySelector("input").setAttribute("aria-invalid", String(kind === "bad"));
  return true;
}
function clearMarks() {
  for (const row of document.querySelectorAll(".field")) mark(row.dataset.field, null, "");
}

function edited(field, input) {
  state.pendingSince = performance.now();
  const text = input.value.trim();
  if (text === "" && !field.required) {
    delete state.design[field.name];
  } else {
    const v = Number(text);
    if (text === "" || !Number.isFinite(v)) {
      mark(field.name, "bad", text === "" ? `${field.name}: a value is required` : `${field.name}: "${text}" is not a finite number`);
      return; // the last good plot stays
    }
    state.design[field.name] = v;
  }
  analyse();
}

// ---- analysis ----
async function analyse() {
  const seq = ++state.sequence;
  window.studio.settled = false;
  const started = state.pendingSince ?? performance.now();
  refreshMotion(started);
  // Beside the modes or responses only the numbers show: no speeds to plot.
  const plots = state.tab === "design";
  try {
    const report = await post("/api/analyse", { design: state.design, speeds: plots ? SPEEDS : [], name: state.name });
    if (seq !== state.sequence) return; // a newer edit is on its way
    clearMarks();
    $("analysis-error").textContent = "";
    showWarnings(report.warnings);
    showNumbers(report);
    state.plotsStale = !plots;
    if (plots) {
      state.report = report;
      drawPlot($("plot"), [{ report, colour: null }]);
      drawSide(report.side_view, state.design.units);
      drawCriteria(report.criteria, report);
    }
    saveAddress();
    window.studio.redraws += 1;
    window.studio.lastRedrawMs = performance.now() - started;
    state.pendingSince = null;
  } catch (e) {
    if (seq !== state.sequence) return;
    failed(e.message);
  }
  window.studio.settled = true;
}

// A one-line reason at the field the message names; the last good plot stays.
function failed(message) {
  const line = message.split("\n")[0];
  const names = fieldsOf(state.design).map((f) => f.name).sort((a, b) => b.length - a.length);
  const named = names.find((n) => new RegExp(`(^|[^A-Za-z_])${n}([^A-Za-z_]|$)`).test(line));
  if (!(named && mark(named, "bad", line))) $("analysis-error").textContent = line;
  else $("analysis-error").textContent = "";
}

function showWarnings(warnings) {
  const list = $("warnings");
  list.replaceChildren();
  for (const w of warnings) {
    if (!mark(w.subject, "warn", w.message)) {
      const li = document.createElement("li");
      li.textContent = `${w.subject} = ${w.value}: ${w.message} (plausible: ${w.plausible})`;
      list.appendChild(li);
    }
  }
}

const ms = (v) => (v === null || v === undefined ? "none" : `${v.toFixed(4)} m/s`);
function rangeText(intervals) {
  if (!intervals.length) return "never stable";
  return intervals.map(([lo, hi]) => (hi === null ? `above ${ms(lo)}` : `${lo.toFixed(4)} to ${ms(hi)}`)).join(", ");
}
function showNumbers(r) {
  $("weave-speed").textContent = ms(r.weave_speed);
  $("capsize-speed").textContent = ms(r.capsize_speed);
  $("stable-range").textContent = rangeText(r.stable_intervals);
}

// ---- drawing ----
function prepare(canvas) {
  const ratio = window.devicePixelRatio || 1;
  const w = Math.max(200, Math.round(canvas.clientWidth || canvas.width));
  const h = Math.round((w * canvas.height) / canvas.width) || canvas.height;
  canvas.width = w * ratio;
  canvas.height = h * ratio;
  const g = canvas.getContext("2d");
  g.setTransform(ratio, 0, 0, ratio, 0, 0);
  g.clearRect(0, 0, w, h);
  g.font = "11px system-ui, sans-serif";
  return { g, w, h };
}

function axes(g, w, h, x0, x1, y0, y1, xLabel) {
  const pad = { l: 38, r: 8, t: 8, b: 26 };
  const X = (x) => pad.l + ((x - x0) / (x1 - x0)) * (w - pad.l - pad.r);
  const Y = (y) => h - pad.b - ((y - y0) / (y1 - y0)) * (h - pad.t - pad.b);
  g.strokeStyle = "#999";
  g.fillStyle = "#333";
  g.beginPath();
  g.moveTo(X(x0), Y(y0)); g.lineTo(X(x1), Y(y0));
  g.moveTo(X(x0), Y(y0)); g.lineTo(X(x0), Y(y1));
  g.stroke();
  const xStep = niceStep((x1 - x0) / 10);
  for (let x = Math.ceil(x0 / xStep) * xStep; x <= x1; x += xStep) g.fillText(String(+x.toFixed(6)), X(x) - 3, h - pad.b + 12);
  g.fillText(xLabel, w - g.measureText(xLabel).width - 4, h - 3);
  const step = niceStep((y1 - y0) / 6);
  for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
    g.fillText(String(+y.toFixed(6)), 2, Y(y) + 4);
    g.strokeStyle = "#eee";
    g.beginPath(); g.moveTo(X(x0), Y(y)); g.lineTo(X(x1), Y(y)); g.stroke();
  }
  return { X, Y };
}
function niceStep(raw) {
  const p = 10 ** Math.floor(Math.log10(raw));
  return [1, 2, 5, 10].map((k) => k * p).find((s) => s >= raw);
}

// Eigenvalues of one or more reports against speed; the first report's
// stable band is shaded and its weave and capsize speeds marked.
function drawPlot(canvas, series) {
  const { g, w, h } = prepare(canvas);
  const x0 = SPEEDS[0], x1 = SPEEDS[SPEEDS.length - 1];
  const { X, Y } = axes(g, w, h, x0, x1, -10, 10, "speed [m/s]");
  const main = series[0].report;
  if (series.length === 1) {
    g.fillStyle = "rgba(46, 160, 67, 0.15)";
    for (const [lo, hi] of main.stable_intervals) {
      const a = Math.max(lo, x0), b = Math.min(hi === null ? x1 : hi, x1);
      if (b > a) g.fillRect(X(a), Y(10), X(b) - X(a), Y(-10) - Y(10));
    }
  }
  g.strokeStyle = "#bbb";
  g.beginPath(); g.moveTo(X(x0), Y(0)); g.lineTo(X(x1), Y(0)); g.stroke();
  series.forEach(({ report, colour }) => {
    for (const part of colour ? ["re"] : ["im", "re"]) {
      g.fillStyle = colour || (part === "re" ? "#1f3b73" : "#9fb7e0");
      for (const { speed, eigenvalues } of report.eigenvalues) {
        for (const z of eigenvalues) {
          const v = z[part];
          if (v >= -10 && v <= 10) g.fillRect(X(speed) - 1, Y(v) - 1, 2, 2);
        }
      }
    }
  });
  if (series.length === 1) {
    for (const [v, label] of [[main.weave_speed, "W"], [main.capsize_speed, "C"]]) {
      if (v === null || v > x1) continue;
      g.strokeStyle = "#b7410e";
      g.beginPath(); g.moveTo(X(v), Y(10)); g.lineTo(X(v), Y(-10)); g.stroke();
      g.fillStyle = "#b7410e";
      g.fillText(`${label} ${v.toFixed(3)}`, X(v) + 3, Y(9));
    }
  }
}

function drawCriteria(criteria, report) {
  const { g, w, h } = prepare($("criteria"));
  const names = criteria.names;
  const rows = criteria.rows;
  const left = 60, top = 6, band = (h - top - 22) / names.length;
  const x0 = rows[0].speed, x1 = rows[rows.length - 1].speed;
  const X = (x) => left + ((x - x0) / (x1 - x0)) * (w - left - 8);
  const width = (w - left - 8) / rows.length + 0.5;
  names.forEach((n, k) => {
    g.fillStyle = "#333";
    g.fillText(k < 5 ? `${n} > 0` : `${n}th > 0`, 4, top + k * band + band * 0.7);
    for (const r of rows) {
      g.fillStyle = r.violated.includes(n) ? "#d64545" : "#8fd19e";
      g.fillRect(X(r.speed), top + k * band + 1, width, band - 2);
    }
  });
  g.fillStyle = "#333";
  for (let x = Math.ceil(x0); x <= x1; x += 1) g.fillText(String(x), X(x) - 3, h - 8);
  g.fillText("m/s", w - 28, h - 8);
  void report;
}

function svg(tag, attrs) {
  const e = document.createElementNS("http://www.w3.org/2000/svg", tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  return e;
}
// The side view: y forward -> right, z up -> up, one scale for both.
function drawSide(s, units) {
  const box = $("side");
  box.replaceChildren();
  const nominal = 0.33 * s.wheelbase; // drawn when the form has no radii
  const rr = s.rear_wheel.radius ?? nominal, rf = s.front_wheel.radius ?? nominal;
  const heights = s.mass_centres.map((m) => m.z + (m.ellipse ? Math.max(m.ellipse.a, m.ellipse.b) : 0));
  const top = Math.max(2 * rr, 2 * rf, ...heights) * 1.1;
  const y0 = -rr * 1.1, y1 = Math.max(s.wheelbase + rf, s.steer_axis.ground_y) * 1.1;
  const scale = Math.min(620 / (y1 - y0), 270 / top);
  const X = (y) => 10 + (y - y0) * scale, Y = (z) => 285 - z * scale;
  box.appendChild(svg("line", { x1: 0, x2: 640, y1: Y(0), y2: Y(0), stroke: "#666" }));
  for (const [wheel, r] of [[s.rear_wheel, rr], [s.front_wheel, rf]]) {
    box.appendChild(svg("circle", {
      cx: X(wheel.y), cy: Y(r), r: r * scale, fill: "none", stroke: "#333",
      "stroke-width": 2, "stroke-dasharray": wheel.radius === null ? "6 4" : "none",
    }));
  }
  const [dy, dz] = s.steer_axis.direction;
  const len = top / Math.max(dz, 0.2);
  box.appendChild(svg("line", {
    x1: X(s.steer_axis.ground_y), y1: Y(0), x2: X(s.steer_axis.ground_y + dy * len), y2: Y(dz * len),
    stroke: "#b7410e", "stroke-width": 1.5, "stroke-dasharray": "8 3",
  }));
  box.appendChild(svg("line", {
    x1: X(s.wheelbase), y1: Y(0) + 4, x2: X(s.steer_axis.ground_y), y2: Y(0) + 4, stroke: "#b7410e", "stroke-width": 4,
  }));
  const unit = units === "si" ? "m" : "in";
  const label = svg("text", { x: X(s.wheelbase), y: Y(0) + 16, "font-size": 11 });
  label.textContent = `trail ${s.trail.toPrecision(3)} ${unit}`;
  box.appendChild(label);
  for (const m of s.mass_centres) {
    if (m.ellipse) {
      const deg = (-m.ellipse.angle * 180) / Math.PI;
      box.appendChild(svg("ellipse", {
        cx: X(m.y), cy: Y(m.z), rx: m.ellipse.a * scale, ry: m.ellipse.b * scale,
        transform: `rotate(${deg} ${X(m.y)} ${Y(m.z)})`, fill: "rgba(31,119,180,0.12)", stroke: "#1f77b4",
      }));
    }
    box.appendChild(svg("circle", { cx: X(m.y), cy: Y(m.z), r: 4, fill: "#1f3b73" }));
    const t = svg("text", { x: X(m.y) + 6, y: Y(m.z) - 6, "font-size": 11 });
    t.textContent = `${m.part} ${m.mass.toPrecision(3)}`;
    box.appendChild(t);
  }
  if (s.rear_wheel.radius === null) {
    const t = svg("text", { x: 12, y: 14, "font-size": 11 });
    t.textContent = "wheel radii are not parameters of this form: drawn at a third of the wheelbase";
    box.appendChild(t);
  }
}

// ---- modes and responses ----
// Speeds are in the design's table units, as on the command line: m/s for
// SI, mph for the thesis's units. These are the inputs' ranges, not results.
const SPEED_SCALES = {
  si: { unit: "m/s", max: 10, step: 0.05, start: 5, torque: "N m", amplitude: 1, angle: "rad" },
  thesis: { unit: "mph", max: 25, step: 0.1, start: 12, torque: "lbm in^2/s^2", amplitude: 3400, angle: "deg" },
};
const SWEEP = 201; // speeds of the named eigenvalues' plot
const MODE_COLOURS = { weave: "#1f77b4", capsize: "#d62728", castor: "#2ca02c", unnamed: "#777" };

function scale() {
  return SPEED_SCALES[state.design.units] || SPEED_SCALES.si;
}
// The speed inputs start at the units' defaults whenever the unit system changes.
function syncUnits() {
  const s = scale();
  if (state.units === state.design.units) return;
  state.units = state.design.units;
  for (const id of ["modes-speed", "response-speed"]) $(id).value = String(s.start);
  $("sim-amplitude").value = String(s.amplitude);
  Object.assign($("modes-slider"), { max: s.max, step: s.step, value: s.start });
  for (const [cls, text] of [["speed-unit", s.unit], ["torque-unit", s.torque], ["angle-unit", s.angle]]) {
    for (const e of document.getElementsByClassName(cls)) e.textContent = text;
  }
}

// A control marked bad with a one-line reason, or cleared.
function markControl(id, reason) {
  const box = document.querySelector(`.control[data-control="${id}"]`);
  box.classList.toggle("bad", Boolean(reason));
  box.querySelector(".reason").textContent = reason || "";
  $(id).setAttribute("aria-invalid", String(Boolean(reason)));
}
// The number typed in a control, or null (and the control marked).
function readNumber(id, label) {
  const text = $(id).value.trim();
  const v = Number(text);
  if (text === "" || !Number.isFinite(v)) {
    markControl(id, `${label}: "${text}" is not a finite number`);
    return null;
  }
  markControl(id, "");
  return v;
}
// A server error at the control its message names, else in the status line.
function routeError(message, controls, status) {
  const line = message.split("\n")[0];
  const field = line.split(/[:\[ ]/)[0];
  const id = controls[field] && controls[field](line);
  if (id) markControl(id, line);
  else $(status).textContent = line;
}

function refreshMotion(started) {
  if (!state.design) return;
  syncUnits();
  if (state.tab === "modes") refreshModes(started);
  if (state.tab === "response") refreshResponse(started);
}

// The table at the chosen speed and, when the design changed (`sweep`),
// the named eigenvalues over the speeds; a new speed alone redraws the
// plot from the last sweep.
async function refreshModes(started, sweep = true) {
  const speed = readNumber("modes-speed", "speed");
  if (speed === null) return; // the last good table and plot stay
  const seq = ++state.modesSequence;
  if (sweep) state.modesSweep = null; // a sweep of another design is no use
  const s = scale();
  const speeds = Array.from({ length: SWEEP }, (_, i) => (s.max * i) / (SWEEP - 1));
  const ask = (speeds) => post("/api/modes", { design: state.design, speeds, name: state.name });
  try {
    const [at, over] = await Promise.all([ask([speed]), state.modesSweep || ask(speeds)]);
    if (seq !== state.modesSequence) return;
    state.modesSweep = over;
    $("modes-status").textContent = `${at.name} at ${speed} ${at.units.speed}: ${at.speeds[0].modes.map((m) => m.mode).join(", ")}`;
    drawModesTable(at.speeds[0]);
    drawModesPlot(over, speed);
    window.studio.modesRedraws += 1;
    window.studio.lastModesMs = performance.now() - started;
  } catch (e) {
    if (seq === state.modesSequence) routeError(e.message, { speeds: () => "modes-speed" }, "modes-status");
  }
}

const fixed = (v, n) => (v === null ? "–" : v.toFixed(n));
function complexText(z) {
  return `${z.re.toFixed(4)} ${z.im < 0 ? "−" : "+"} ${Math.abs(z.im).toFixed(4)}i`;
}
// The parts on lines of their own when the column is narrow, never a number split.
function complexCell(z) {
  const [re, im] = complexText(z).split(/ (?=[+−])/);
  return `<span class="whole">${re}</span> <span class="whole">${im}</span>`;
}
function drawModesTable(at) {
  const head = "<tr><th>mode</th><th>eigenvalue [1/s]</th><th>f [Hz]</th><th><abbr title=\"damping ratio\">ζ</abbr></th>" +
    "<th><abbr title=\"time to half (½) or to double (×2)\">t½, t×2</abbr> [s]</th><th>lean, steer</th></tr>";
  const rows = at.modes.map((m) => {
    const times = m.time_to_half !== null ? `½ ${fixed(m.time_to_half, 3)}` : m.time_to_double !== null ? `×2 ${fixed(m.time_to_double, 3)}` : "–";
    return `<tr data-mode="${m.mode}"><td><span class="swatch ${m.mode}">${m.mode}</span></td><td>${complexCell(m.eigenvalue)}</td>` +
      `<td>${m.frequency_hz.toFixed(4)}</td><td>${fixed(m.damping_ratio, 3)}</td><td>${times}</td><td>${phasors(m.eigenvector)}</td></tr>`;
  });
  $("modes-table").innerHTML = head + rows.join("");
}
// Lean and steer of an eigenvector as arrows from the centre (phase
// counter-clockwise), the longer one reaching the edge.
function phasors(v) {
  const parts = [["lean", "#1f3b73"], ["steer", "#e07b00"]];
  const big = Math.max(...parts.map(([k]) => v[k].magnitude)) || 1;
  const arrows = parts.map(([k, colour]) => {
    const r = (26 * v[k].magnitude) / big, a = (v[k].phase_deg * Math.PI) / 180;
    const x = 32 + r * Math.cos(a), y = 32 - r * Math.sin(a);
    return `<line x1="32" y1="32" x2="${x.toFixed(2)}" y2="${y.toFixed(2)}" stroke="${colour}" stroke-width="2.5"/>` +
      `<circle cx="${x.toFixed(2)}" cy="${y.toFixed(2)}" r="3" fill="${colour}"/>`;
  });
  const title = parts.map(([k]) => `${k} ${v[k].magnitude.toPrecision(4)} at ${v[k].phase_deg.toFixed(1)}°`).join(", ");
  return `<svg viewBox="0 0 64 64" role="img" aria-label="${title}"><title>${title}</title>` +
    `<circle cx="32" cy="32" r="27" fill="none" stroke="#dde"/>${arrows.join("")}</svg>`;
}
function drawModesPlot(over, chosen) {
  const { g, w, h } = prepare($("modes-plot"));
  const s = scale();
  const { X, Y } = axes(g, w, h, 0, s.max, -10, 10, `speed [${over.units.speed}]`);
  g.strokeStyle = "#bbb";
  g.beginPath(); g.moveTo(X(0), Y(0)); g.lineTo(X(s.max), Y(0)); g.stroke();
  for (const { speed, modes } of over.speeds) {
    for (const m of modes) {
      const colour = MODE_COLOURS[m.mode] || "#777";
      const { re, im } = m.eigenvalue;
      g.fillStyle = colour;
      if (re >= -10 && re <= 10) g.fillRect(X(speed) - 1.5, Y(re) - 1.5, 3, 3);
      g.strokeStyle = colour;
      if (im > 0 && im <= 10) g.strokeRect(X(speed) - 1.5, Y(im) - 1.5, 3, 3);
    }
  }
  if (chosen >= 0 && chosen <= s.max) {
    g.strokeStyle = "#b7410e";
    g.beginPath(); g.moveTo(X(chosen), Y(10)); g.lineTo(X(chosen), Y(-10)); g.stroke();
  }
}
$("modes-speed").addEventListener("input", () => {
  const v = Number($("modes-speed").value);
  if (Number.isFinite(v)) $("modes-slider").value = String(v);
  refreshModes(performance.now(), false);
});
$("modes-slider").addEventListener("input", () => {
  $("modes-speed").value = $("modes-slider").value;
  refreshModes(performance.now(), false);
});

const RESPONSE_CONTROLS = {
  speed: () => "response-speed",
  frequencies: () => "response-frequencies",
  duration: () => "sim-duration",
  // A torque starting after the end of the simulation is the duration's fault.
  input: (line) => (line.includes("outside") ? "sim-duration" : "sim-amplitude"),
};
async function refreshResponse(started) {
  const speed = readNumber("response-speed", "speed");
  const amplitude = readNumber("sim-amplitude", "amplitude");
  const duration = readNumber("sim-duration", "duration");
  if (speed === null) return;
  markControl("response-frequencies", "");
  const seq = ++state.responseSequence;
  const input = $("response-input").value, output = $("response-output").value;
  const base = { design: state.design, speed, name: state.name };
  const torque = $("sim-shape").value === "pulse" ? `${input}=pulse:${amplitude}:0.1:0.3` : `${input}=step:${amplitude}:0.1`;
  const asks = [post("/api/response", { ...base, input, output, frequencies: $("response-frequencies").value.trim() })];
  if (amplitude !== null && duration !== null) asks.push(post("/api/simulate", { ...base, duration, samples: 501, input: torque }));
  const [response, simulation] = await Promise.allSettled(asks);
  if (seq !== state.responseSequence) return;
  $("response-status").textContent = "";
  if (response.status === "fulfilled") {
    drawBode(response.value);
    listRoots(response.value);
    window.studio.responses += 1;
    window.studio.lastResponseMs = performance.now() - started;
  } else {
    routeError(response.reason.message, RESPONSE_CONTROLS, "response-status");
  }
  if (simulation && simulation.status === "fulfilled") {
    drawSimulation(simulation.value);
    window.studio.simulations += 1;
  } else if (simulation) {
    routeError(simulation.reason.message, RESPONSE_CONTROLS, "response-status");
  }
}
for (const id of ["response-input", "response-output", "sim-shape"]) $(id).addEventListener("change", () => refreshResponse(performance.now()));
for (const id of ["response-speed", "response-frequencies", "sim-amplitude", "sim-duration"]) $(id).addEventListener("input", () => refreshResponse(performance.now()));

// Frequency (log) against `values`, with decades marked and W at the weave frequency.
function logPlot(canvas, points, key, label, weave) {
  const { g, w, h } = prepare(canvas);
  const f0 = points[0].frequency_hz, f1 = points[points.length - 1].frequency_hz;
  const ys = points.map((p) => p[key]).filter(Number.isFinite);
  let lo = Math.min(...ys), hi = Math.max(...ys);
  if (!(hi > lo)) { lo -= 1; hi += 1; }
  const pad = { l: 42, r: 8, t: 8, b: 24 };
  const X = (f) => pad.l + (Math.log10(f / f0) / Math.log10(f1 / f0)) * (w - pad.l - pad.r);
  const Y = (y) => h - pad.b - ((y - lo) / (hi - lo)) * (h - pad.t - pad.b);
  g.fillStyle = "#333";
  const step = niceStep((hi - lo) / 5);
  for (let y = Math.ceil(lo / step) * step; y <= hi; y += step) {
    g.strokeStyle = "#eee";
    g.beginPath(); g.moveTo(pad.l, Y(y)); g.lineTo(w - pad.r, Y(y)); g.stroke();
    g.fillText(String(+y.toFixed(6)), 2, Y(y) + 4);
  }
  for (let d = Math.ceil(Math.log10(f0) - 1e-9); d <= Math.log10(f1) + 1e-9; d += 1) {
    const x = X(10 ** d);
    g.strokeStyle = "#eee";
    g.beginPath(); g.moveTo(x, pad.t); g.lineTo(x, h - pad.b); g.stroke();
    g.fillText(String(+(10 ** d).toPrecision(1)), x - 6, h - pad.b + 12);
  }
  g.fillText(label, w - g.measureText(label).width - 4, h - 3);
  g.strokeStyle = "#1f3b73";
  g.lineWidth = 1.5;
  g.beginPath();
  points.forEach((p, k) => (k ? g.lineTo : g.moveTo).call(g, X(p.frequency_hz), Y(p[key])));
  g.stroke();
  g.lineWidth = 1;
  if (weave !== null && weave >= f0 && weave <= f1) {
    g.strokeStyle = "#b7410e";
    g.beginPath(); g.moveTo(X(weave), pad.t); g.lineTo(X(weave), h - pad.b); g.stroke();
    g.fillStyle = "#b7410e";
    g.fillText(`W ${weave.toFixed(3)} Hz`, X(weave) + 3, pad.t + 10);
  }
}
function drawBode(r) {
  logPlot($("bode-magnitude"), r.bode, "magnitude_db", "|G| [dB] against f [Hz]", r.weave_frequency_hz);
  logPlot($("bode-phase"), r.bode, "phase_deg", "phase [deg]", r.weave_frequency_hz);
}
function listRoots(r) {
  const same = (a, b) => a.re === b.re && a.im === b.im;
  const items = [
    `<li>${r.input} to ${r.output} at ${r.speed} ${r.units.speed}; dc gain ${r.dc_gain === null ? "infinite (a pole at zero)" : r.dc_gain.toPrecision(6)}; ` +
      `weave ${r.weave_frequency_hz === null ? "not oscillatory here" : r.weave_frequency_hz.toFixed(4) + " Hz"}</li>`,
    ...r.poles.map((z) => `<li>pole ${complexText(z)}</li>`),
    ...(r.zeros.length ? [] : ["<li>no zeros</li>"]),
    ...r.zeros.map((z) => r.right_half_plane_zeros.some((q) => same(q, z))
      ? `<li class="rhp">zero ${complexText(z)}: right half plane, non-minimum phase (the response first goes the wrong way)</li>`
      : `<li>zero ${complexText(z)}</li>`),
  ];
  $("response-roots").innerHTML = items.join("");
}
function drawSimulation(sim) {
  const run = sim.runs[0];
  const { g, w, h } = prepare($("sim-plot"));
  const ys = [...run.lean, ...run.steer];
  let lo = Math.min(...ys), hi = Math.max(...ys);
  if (!(hi > lo)) { lo -= 1; hi += 1; }
  const t1 = run.time[run.time.length - 1];
  const { X, Y } = axes(g, w, h, 0, t1, lo, hi, "time [s]");
  for (const [key, colour] of [["lean", "#1f3b73"], ["steer", "#e07b00"]]) {
    g.strokeStyle = colour;
    g.lineWidth = 1.5;
    g.beginPath();
    run.time.forEach((t, k) => (k ? g.lineTo : g.moveTo).call(g, X(t), Y(run[key][k])));
    g.stroke();
  }
  g.lineWidth = 1;
}

// ---- the address ----
function saveAddress() {
  const params = new URLSearchParams({ design: JSON.stringify(state.design), name: state.name });
  if (state.tab !== "design") params.set("tab", state.tab);
  history.replaceState(null, "", `?${params}`);
}
function fromAddress() {
  const params = new URLSearchParams(location.search);
  const name = params.get("preset") || params.get("bicycle");
  if (name) {
    const e = entry(name);
    if (e) return [e.design, e.name, `${e.kind} ${e.name}: ${e.source}`];
    $("design-status").textContent = `no preset or bicycle named ${name}`;
  }
  if (params.get("design")) {
    try {
      return [JSON.parse(params.get("design")), params.get("name") || "design", "the design in the address"];
    } catch (e) {
      $("design-status").textContent = `the address's design is not JSON: ${e.message}`;
    }
  }
  const e = entry("benchmark");
  return [e.design, e.name, `preset ${e.name}: ${e.source}`];
}

// ---- start, upload, download ----
function fillStart() {
  const select = $("start");
  for (const [label, list] of [["Presets (thesis, benchmark)", state.catalogue.presets], ["BicycleParameters bicycles", state.catalogue.bicycles]]) {
    const group = document.createElement("optgroup");
    group.label = label;
    for (const e of list) group.appendChild(new Option(e.name, e.name));
    select.appendChild(group);
  }
  select.addEventListener("change", () => {
    const e = entry(select.value);
    loadDesign(e.design, e.name, `${e.source}`);
  });
}
$("upload").addEventListener("change", async () => {
  const file = $("upload").files[0];
  if (!file) return;
  try {
    const parsed = await post("/api/parse", { name: file.name, text: await file.text() });
    loadDesign(parsed.design, file.name.replace(/\.[^.]*$/, ""), `from ${file.name}${parsed.notes.length ? ": " + parsed.notes.join("; ") : ""}`);
  } catch (e) {
    $("design-status").textContent = e.message;
  }
});
$("download").addEventListener("click", () => {
  const blob = new Blob([JSON.stringify(state.design, null, 2) + "\n"], { type: "application/json" });
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = `${state.name}.json`;
  a.click();
  URL.revokeObjectURL(a.href);
});

// ---- map ----
function fillMapForm() {
  const names = fieldsOf(state.design).map((f) => f.name);
  for (const [id, pick] of [["map-x", 0], ["map-y", 1]]) {
    const select = $(id);
    const keep = names.includes(select.value) ? select.value : null;
    select.replaceChildren(...names.map((n) => new Option(n, n)));
    select.value = keep || defaultAxis(names, pick);
    fillRange(id);
  }
}
function defaultAxis(names, pick) {
  const preferred = [["c_f", "c"], ["lambda", "lam"]][pick];
  return preferred.find((n) => names.includes(n)) || names[pick];
}
function fillRange(id) {
  const v = state.design[$(id).value] ?? 0;
  const span = Math.abs(v) > 0 ? Math.abs(v) * 0.5 : 1;
  $(`${id}-from`).value = +(v - span).toPrecision(4);
  $(`${id}-to`).value = +(v + span).toPrecision(4);
}
$("map-x").addEventListener("change", () => fillRange("map-x"));
$("map-y").addEventListener("change", () => fillRange("map-y"));
$("map-form").addEventListener("submit", async (event) => {
  event.preventDefault();
  const n = $("map-n").value.trim();
  const axis = (id) => `${$(id).value}=${$(`${id}-from`).value}:${$(`${id}-to`).value}:${n}`;
  const started = performance.now();
  $("map-status").textContent = "computing…";
  try {
    const map = await post("/api/map", { design: state.design, x: axis("map-x"), y: axis("map-y"), metric: $("map-metric").value });
    state.map = map;
    state.mapCursor = null;
    drawMap();
    window.studio.maps += 1;
    window.studio.lastMapMs = performance.now() - started;
    $("map-status").textContent = `${map.x.values.length} × ${map.y.values.length} designs: ${map.tally.stable} stable somewhere, ${map.tally.never_stable} never, ${map.tally.blank} blank${map.note ? "; " + map.note : ""}. Click a cell (or use the arrow keys and Enter) to load its design.`;
  } catch (e) {
    $("map-status").textContent = e.message;
  }
});

// Colour ramp (dark blue, teal, yellow) from a value's place in the range.
function ramp(t) {
  const stops = [[68, 1, 84], [33, 145, 140], [253, 231, 37]];
  const k = Math.min(1, Math.max(0, t)) * 2, i = Math.min(1, Math.floor(k)), f = k - i;
  return stops[i].map((c, j) => Math.round(c + (stops[i + 1][j] - c) * f));
}
function drawMap() {
  const map = state.map, canvas = $("map");
  const nx = map.x.values.length, ny = map.y.values.length;
  canvas.width = nx; canvas.height = ny;
  const g = canvas.getContext("2d");
  const image = g.createImageData(nx, ny);
  const finite = map.values.filter((v) => v !== null);
  const lo = Math.min(...finite), hi = Math.max(...finite);
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const v = map.values[j * nx + i];
      const rgb = v === null ? [200, 200, 200] : ramp(hi > lo ? (v - lo) / (hi - lo) : 0.5);
      const p = ((ny - 1 - j) * nx + i) * 4; // y up
      image.data.set([...rgb, 255], p);
    }
  }
  g.putImageData(image, 0, 0);
  if (state.mapCursor) {
    const [i, j] = state.mapCursor;
    g.strokeStyle = "#f00";
    g.strokeRect(i - 1.5, ny - 1 - j - 1.5, 4, 4);
  }
  $("map-legend").textContent = finite.length
    ? `${map.describe}: ${lo.toFixed(3)} (dark) to ${hi.toFixed(3)} (yellow) ${map.unit}; grey: none. x: ${map.x.parameter} → , y: ${map.y.parameter} ↑`
    : `no design of the map has a ${map.describe}`;
}
function loadCell(i, j) {
  const map = state.map;
  const design = { ...map.design, [map.x.parameter]: map.x.values[i], [map.y.parameter]: map.y.values[j] };
  state.mapCursor = [i, j];
  drawMap();
  loadDesign(design, `${state.name} (${map.x.parameter}=${map.x.values[i].toPrecision(5)}, ${map.y.parameter}=${map.y.values[j].toPrecision(5)})`, "from the map");
  $("map-status").textContent = `loaded ${map.x.parameter} = ${map.x.values[i]}, ${map.y.parameter} = ${map.y.values[j]}`;
}
$("map").addEventListener("click", (e) => {
  if (!state.map) return;
  const r = $("map").getBoundingClientRect();
  const nx = state.map.x.values.length, ny = state.map.y.values.length;
  const i = Math.min(nx - 1, Math.floor(((e.clientX - r.left) / r.width) * nx));
  const j = Math.min(ny - 1, ny - 1 - Math.floor(((e.clientY - r.top) / r.height) * ny));
  loadCell(i, j);
});
$("map").addEventListener("keydown", (e) => {
  if (!state.map) return;
  const nx = state.map.x.values.length, ny = state.map.y.values.length;
  const [i, j] = state.mapCursor || [nx >> 1, ny >> 1];
  const moves = { ArrowRight: [1, 0], ArrowLeft: [-1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
  if (moves[e.key]) {
    e.preventDefault();
    state.mapCursor = [Math.min(nx - 1, Math.max(0, i + moves[e.key][0])), Math.min(ny - 1, Math.max(0, j + moves[e.key][1]))];
    drawMap();
  } else if (e.key === "Enter") {
    loadCell(i, j);
  }
});

// ---- compare ----
function fillCompareSlots() {
  const box = $("compare-slots");
  if (box.children.length) return;
  for (let k = 0; k < 4; k++) {
    const label = document.createElement("label");
    label.textContent = `Bicycle ${k + 1} `;
    const select = document.createElement("select");
    select.id = `compare-${k}`;
    select.appendChild(new Option("(none)", ""));
    select.appendChild(new Option("the current design", "@current"));
    for (const e of entries()) select.appendChild(new Option(e.name, e.name));
    select.value = ["@current", "benchmark", "", ""][k];
    label.appendChild(select);
    box.appendChild(label);
  }
}
$("compare-go").addEventListener("click", async () => {
  const picks = [0, 1, 2, 3].map((k) => $(`compare-${k}`).value).filter((v) => v);
  try {
    const reports = await Promise.all(picks.map((p) => {
      const [design, name] = p === "@current" ? [state.design, state.name] : [entry(p).design, p];
      return post("/api/analyse", { design, speeds: SPEEDS, name });
    }));
    drawPlot($("compare-plot"), reports.map((report, k) => ({ report, colour: COLOURS[k] })));
    const rows = reports.map((r, k) => `<tr><td style="color:${COLOURS[k]}">■ ${r.name}</td><td>${ms(r.weave_speed)}</td><td>${ms(r.capsize_speed)}</td><td>${rangeText(r.stable_intervals)}</td></tr>`);
    $("compare-table").innerHTML = `<tr><th>bicycle</th><th>weave</th><th>capsize</th><th>stable speeds</th></tr>${rows.join("")}`;
    $("compare-status").textContent = `real parts of the eigenvalues of ${reports.length} bicycles`;
    window.studio.compares += 1;
  } catch (e) {
    $("compare-status").textContent = e.message;
  }
});

// ---- start ----
(async function start() {
  const response = await fetch("/api/catalogue");
  state.catalogue = await response.json();
  fillStart();
  const [design, name, status] = fromAddress();
  if (entry(name)) $("start").value = name;
  const tab = new URLSearchParams(location.search).get("tab");
  if (TABS.includes(tab)) selectTab(tab, false);
  loadDesign(design, name, status);
})();
