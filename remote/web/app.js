// The Leme browser client (docs/remote.md): plain JavaScript over the server's WebSocket.
"use strict";

const params = new URLSearchParams(location.search);
const token = params.get("token") || "";
const wsUrl = (location.protocol === "https:" ? "wss://" : "ws://") + location.host +
    "/ws?token=" + encodeURIComponent(token);
const $ = (id) => document.getElementById(id);

let socket = null;
let fields = [];             // metadata, from "fields"
const rows = new Map();      // path -> value element in the tree
const latest = new Map();    // path -> latest value
const openInstances = new Set();
let selected = null;         // metadata of the field in the steering card
const plotted = [];          // {path, element, points: [[t, v]]}
let nextId = 1;
const pending = new Map();   // id -> what it was, for the answer

function send(message) {
    if (socket && socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify(message));
}

function steer(action, path, value) {
    const id = nextId++;
    pending.set(id, action + " " + path);
    const message = { type: "steer", id, action, path };
    if (value !== undefined) message.value = value;
    send(message);
}

function control(action) { send({ type: "control", id: nextId++, action }); }

// --- Connection ---

function connect() {
    socket = new WebSocket(wsUrl);
    socket.onopen = () => send({ type: "hello", protocol: 1,
                                 name: params.get("name") || "browser" });
    socket.onclose = (e) => {
        $("connection").textContent = "closed (" + e.code + (e.reason ? ": " + e.reason : "") +
            ")";
    };
    socket.onmessage = (e) => receive(JSON.parse(e.data));
}

function receive(m) {
    if (m.type === "welcome") {
        $("connection").textContent = m.name + (m.readOnly ? " (read-only)" : "");
        send({ type: "list", id: nextId++ });
    } else if (m.type === "fields") {
        fields = m.fields;
        buildTree();
        fillPadChoices();
        subscribe();
    } else if (m.type === "frame") {
        showFrame(m);
    } else if (m.type === "answer") {
        const what = pending.get(m.id);
        pending.delete(m.id);
        if (what !== undefined || !m.ok) {
            $("answer").textContent = m.ok ? "applied: " + what : "refused: " + m.error;
            $("answer").className = m.ok ? "applied" : "refused";
        }
    } else if (m.type === "error") {
        $("answer").textContent = "error: " + m.error;
        $("answer").className = "refused";
    } else if (m.type === "log") {
        for (const entry of m.entries) {
            const li = document.createElement("li");
            li.textContent = entry.time.toFixed(3) + " " + entry.level + " " + entry.source + ": " +
                entry.message;
            $("log").prepend(li);
        }
        while ($("log").children.length > 100) $("log").lastChild.remove();
    }
}

// The fields of open instances, the chosen one, the plotted ones and the pads' targets.
function subscribe() {
    const wanted = new Set();
    for (const f of fields) {
        if (openInstances.has(instanceOf(f.path))) wanted.add(f.path);
    }
    if (selected) wanted.add(selected.path);
    for (const p of plotted) wanted.add(p.path);
    for (const id of ["sun-field", "torque-field", "attitude-field"]) {
        if ($(id).value) wanted.add($(id).value);
    }
    send({ type: "subscribe", id: nextId++, fields: [...wanted], rate: 20 });
}

// --- The field tree ---

function instanceOf(path) { return path.slice(0, path.lastIndexOf(".")); }

function format(value) {
    if (Array.isArray(value)) return "[" + value.map(format).join(", ") + "]";
    if (typeof value === "number") return Number.isInteger(value) ? String(value)
                                                                  : value.toPrecision(6);
    return String(value);
}

function buildTree() {
    const tree = $("tree");
    tree.replaceChildren();
    rows.clear();
    const filter = $("filter").value.toLowerCase();
    const byInstance = new Map();
    for (const f of fields) {
        if (filter && !f.path.toLowerCase().includes(filter)) continue;
        const instance = instanceOf(f.path);
        if (!byInstance.has(instance)) byInstance.set(instance, []);
        byInstance.get(instance).push(f);
    }
    for (const [instance, list] of byInstance) {
        const details = document.createElement("details");
        details.open = openInstances.has(instance);
        const summary = document.createElement("summary");
        summary.textContent = instance;
        details.append(summary);
        details.addEventListener("toggle", () => {
            if (details.open) openInstances.add(instance); else openInstances.delete(instance);
            subscribe();
        });
        for (const f of list) {
            const row = document.createElement("div");
            row.className = "field";
            row.title = f.type + (f.unit ? " [" + f.unit + "] " : " ") + f.kind + ": " +
                f.description;
            row.dataset.path = f.path;
            const name = document.createElement("span");
            name.textContent = f.path.slice(instance.length + 1);
            const value = document.createElement("span");
            value.className = "value";
            value.textContent = latest.has(f.path) ? format(latest.get(f.path)) : "…";
            row.append(name, value);
            row.addEventListener("click", () => choose(f));
            details.append(row);
            rows.set(f.path, value);
        }
        tree.append(details);
    }
}

function choose(f) {
    selected = f;
    $("selected").textContent = f.path;
    $("selected-meta").textContent = f.type + (f.unit ? " [" + f.unit + "]" : "") + " " + f.kind +
        (f.enum ? " {" + f.enum.join(", ") + "}" : "");
    for (const row of document.querySelectorAll(".field")) {
        row.classList.toggle("chosen", row.dataset.path === f.path);
    }
    subscribe();
}

// The box takes the journal's words for a value ("[1,0,0]", "true", "TRIAD"): sent as text,
// so the kernel converts it exactly as it converts a journal line.
function boxValue() {
    const text = $("steer-value").value.trim();
    try { return JSON.parse(text); } catch (e) { return text; }
}

// --- Frames ---

function showFrame(m) {
    $("clock").textContent = "t = " + m.time.toFixed(3) + " s";
    $("state").textContent = m.state;
    const forced = new Set(m.forced);
    for (const [path, value] of Object.entries(m.values)) {
        latest.set(path, value);
        const cell = rows.get(path);
        if (cell) {
            cell.textContent = format(value);
            cell.classList.toggle("forced", forced.has(path));
        }
    }
    if (selected && selected.path in m.values) {
        $("selected-value").textContent = format(m.values[selected.path]) +
            (forced.has(selected.path) ? " (forced)" : "");
    }
    for (const p of plotted) {
        const v = m.values[p.path];
        const y = Array.isArray(v) ? v[p.element] : v;
        if (typeof y === "number" || typeof y === "boolean") {
            p.points.push([m.time, Number(y)]);
            if (p.points.length > 600) p.points.shift();
        }
    }
    drawPlot();
}

const colours = ["#e63946", "#457b9d", "#2a9d8f", "#f4a261", "#6a4c93", "#1d3557"];

function drawPlot() {
    const canvas = $("plot");
    const g = canvas.getContext("2d");
    g.clearRect(0, 0, canvas.width, canvas.height);
    const all = plotted.flatMap((p) => p.points);
    if (all.length < 2) return;
    let [t0, t1, y0, y1] = [Infinity, -Infinity, Infinity, -Infinity];
    for (const [t, y] of all) {
        t0 = Math.min(t0, t); t1 = Math.max(t1, t); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
    }
    if (t1 === t0) t1 = t0 + 1;
    if (y1 === y0) { y0 -= 1; y1 += 1; }
    const x = (t) => 40 + (t - t0) / (t1 - t0) * (canvas.width - 50);
    const y = (v) => canvas.height - 20 - (v - y0) / (y1 - y0) * (canvas.height - 30);
    g.fillStyle = "#555";
    g.fillText(format(y1), 2, 12);
    g.fillText(format(y0), 2, canvas.height - 22);
    g.fillText(t0.toFixed(1) + " s", 40, canvas.height - 5);
    g.fillText(t1.toFixed(1) + " s", canvas.width - 60, canvas.height - 5);
    plotted.forEach((p, i) => {
        g.strokeStyle = colours[i % colours.length];
        g.beginPath();
        p.points.forEach(([t, v], k) => (k ? g.lineTo(x(t), y(v)) : g.moveTo(x(t), y(v))));
        g.stroke();
    });
}

function addPlot(f) {
    const count = f.type === "bool" || f.type === "int32" || f.type === "int64" ||
        f.type === "double" ? 1 : f.count;
    if (f.type === "string" || f.type === "enum") return;
    for (let e = 0; e < count; ++e) {
        if (!plotted.some((p) => p.path === f.path && p.element === e)) {
            plotted.push({ path: f.path, element: e, points: [] });
        }
    }
    $("legend").replaceChildren(...plotted.map((p, i) => {
        const s = document.createElement("span");
        s.style.color = colours[i % colours.length];
        s.textContent = p.path + (count > 1 || p.element ? "[" + p.element + "]" : "");
        return s;
    }));
    subscribe();
}

// --- Touch controls ---

// Sends at most every 50 ms, always the newest value (a drag makes many).
function throttled(sendValue) {
    let waiting = null, timer = null;
    return (value) => {
        waiting = value;
        if (timer) return;
        sendValue(waiting);
        waiting = null;
        timer = setTimeout(function flush() {
            timer = null;
            if (waiting !== null) { sendValue(waiting); waiting = null; timer = setTimeout(flush, 50); }
        }, 50);
    };
}

// A pad gives the touch's position in the unit disc: x right, y up.
function pad(canvas, onMove, onEnd) {
    const at = (e) => {
        const r = canvas.getBoundingClientRect();
        let u = (e.clientX - r.left) / r.width * 2 - 1, v = 1 - (e.clientY - r.top) / r.height * 2;
        const n = Math.hypot(u, v);
        if (n > 1) { u /= n; v /= n; }
        return [u, v];
    };
    const draw = (p) => {
        const g = canvas.getContext("2d");
        g.clearRect(0, 0, canvas.width, canvas.height);
        g.strokeStyle = "#aaa";
        g.beginPath(); g.moveTo(canvas.width / 2, 0); g.lineTo(canvas.width / 2, canvas.height);
        g.moveTo(0, canvas.height / 2); g.lineTo(canvas.width, canvas.height / 2); g.stroke();
        if (!p) return;
        g.fillStyle = "#e63946";
        g.beginPath();
        g.arc((p[0] + 1) / 2 * canvas.width, (1 - p[1]) / 2 * canvas.height, 8, 0, 2 * Math.PI);
        g.fill();
    };
    let dragging = false;
    canvas.addEventListener("pointerdown", (e) => {
        dragging = true; canvas.setPointerCapture(e.pointerId); draw(at(e)); onMove(at(e));
    });
    canvas.addEventListener("pointermove", (e) => { if (dragging) { draw(at(e)); onMove(at(e)); } });
    const end = () => { if (dragging) { dragging = false; draw(null); if (onEnd) onEnd(); } };
    canvas.addEventListener("pointerup", end);
    canvas.addEventListener("pointercancel", end);
    draw(null);
}

function fillPadChoices() {
    const choices = [["sun-field", "vector3", "Sun.Sun_Y_Direction_J"],
                     ["torque-field", "vector3", "SCDynamics.SCDyn_U_PerturbationTorque_B"],
                     ["attitude-field", "quaternion", "SCDynamics.SCDyn_Y_Attitude_J"]];
    for (const [id, type, preferred] of choices) {
        const select = $(id);
        select.replaceChildren(...fields.filter((f) => f.type === type).map((f) => {
            const o = document.createElement("option");
            o.value = o.textContent = f.path;
            return o;
        }));
        if (fields.some((f) => f.path === preferred)) select.value = preferred;
        select.onchange = subscribe;
    }
}

// The Sun where the finger is, on the hemisphere facing the viewer.
const sendSun = throttled((v) => steer("force", $("sun-field").value, v));
pad($("sun-pad"), ([u, v]) => sendSun([u, v, Math.sqrt(Math.max(0, 1 - u * u - v * v))]));

// Torque about x and y while touched; zero when let go.
const sendTorque = throttled((v) => steer("set", $("torque-field").value, v));
pad($("torque-pad"), ([u, v]) => {
    const max = Number($("torque-max").value) || 0;
    sendTorque([u * max, v * max, 0]);
}, () => setTimeout(() => steer("set", $("torque-field").value, [0, 0, 0]), 60));

// W3C DeviceOrientation: the device frame from the Earth frame by Z(alpha) X(beta) Y(gamma), as
// the quaternion x, y, z, w (docs/conventions.md), the device standing for the body.
function orientationQuaternion(alpha, beta, gamma) {
    const d = Math.PI / 360;
    const [cx, sx] = [Math.cos(beta * d), Math.sin(beta * d)];
    const [cy, sy] = [Math.cos(gamma * d), Math.sin(gamma * d)];
    const [cz, sz] = [Math.cos(alpha * d), Math.sin(alpha * d)];
    return [sx * cy * cz - cx * sy * sz, cx * sy * cz + sx * cy * sz,
            cx * cy * sz + sx * sy * cz, cx * cy * cz - sx * sy * sz];
}
const sendAttitude = throttled((q) => steer("force", $("attitude-field").value, q));
window.addEventListener("deviceorientation", (e) => {
    if (!$("orientation-on").checked || e.alpha === null) return;
    const q = orientationQuaternion(e.alpha, e.beta, e.gamma);
    $("orientation-value").textContent = format(q);
    sendAttitude(q);
});
$("orientation-on").addEventListener("change", async () => {
    // iOS asks the user first.
    if ($("orientation-on").checked && typeof DeviceOrientationEvent !== "undefined" &&
        DeviceOrientationEvent.requestPermission) {
        await DeviceOrientationEvent.requestPermission();
    }
    if (!$("orientation-on").checked) steer("unforce", $("attitude-field").value);
});

// --- Buttons ---

$("run").onclick = () => control("run");
$("hold").onclick = () => control("hold");
$("step").onclick = () => control("step");
$("set").onclick = () => selected && steer("set", selected.path, boxValue());
$("force").onclick = () => selected && steer("force", selected.path, boxValue());
$("unforce").onclick = () => selected && steer("unforce", selected.path);
$("plot-add").onclick = () => selected && addPlot(selected);
$("filter").oninput = buildTree;

connect();
