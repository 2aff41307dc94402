// The pages are small enough to live here as strings: nothing to install beside the binary.
#include "study/study_pages.hpp"

namespace hri::study {

const char* const kParticipantPage = R"html(<!doctype html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>Questionnaire</title>
<style>
body { font-family: sans-serif; margin: 1em auto; max-width: 60em; padding: 0 1em; }
section { border: 1px solid #888; border-radius: 6px; padding: 0.5em 1em; margin: 1em 0; }
.q { padding: 0.4em; margin: 0.3em 0; border-left: 4px solid transparent; }
.q.missing { border-left-color: #c00; background: #fff4f4; }
.q .st { font-size: 0.8em; margin-left: 1em; }
.q.missing .st { color: #c00; }
.scale { display: flex; flex-wrap: wrap; align-items: center; gap: 0.2em; }
.scale label { display: inline-flex; flex-direction: column; align-items: center; font-size: 0.7em; }
.scale input { width: 1.4em; height: 1.4em; margin: 0.1em; }
.pole { font-size: 0.9em; min-width: 9em; }
.pole.right { text-align: left; } .pole.left { text-align: right; }
.summary { font-weight: bold; } .summary.missing { color: #c00; }
</style></head>
<body>
<h1>Questionnaire</h1>
<p id="status">Loading&hellip;</p>
<div id="forms"></div>
<script>
"use strict";
const token = location.pathname.split('/').pop();
const api = '/api/p/' + token;
const rendered = new Set();
let questions = null;

function el(tag, attrs, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  for (const c of children) e.append(c);
  return e;
}

function question(form, item, title, choices, left, right, given) {
  const q = el('div', {class: 'q', id: 'q-' + form + '-' + item, 'data-item': item});
  const st = el('span', {class: 'st'});
  q.append(el('div', {}, el('span', {}, title), st));
  const scale = el('div', {class: 'scale'});
  if (left) scale.append(el('span', {class: 'pole left'}, left));
  for (const c of choices) {
    const input = el('input', {type: 'radio', name: form + ':' + item, value: String(c.value)});
    if (given !== undefined && Number(given) === c.value) input.checked = true;
    input.addEventListener('change', () => save(form, item, c.value, q));
    scale.append(el('label', {}, input, c.label));
  }
  if (right) scale.append(el('span', {class: 'pole right'}, right));
  q.append(scale);
  mark(q, given !== undefined ? 'saved' : 'missing');
  return q;
}

function mark(q, how, text) {
  q.classList.toggle('missing', how === 'missing' || how === 'error');
  q.querySelector('.st').textContent =
      how === 'missing' ? 'missing' : how === 'saving' ? 'saving\u2026' :
      how === 'saved' ? 'saved' : 'not saved: ' + text;
}

function updateSummary(form, missing) {
  const s = document.getElementById('summary-' + form);
  s.textContent = missing.length === 0 ? 'All answers of this part are saved.'
                                       : missing.length + ' answer(s) missing';
  s.classList.toggle('missing', missing.length > 0);
  s.setAttribute('data-missing', String(missing.length));
}

async function save(form, item, value, q) {
  mark(q, 'saving');
  try {
    const r = await fetch(api + '/answer', {method: 'POST', headers: {'Content-Type': 'application/json'},
                                           body: JSON.stringify({form, item, value})});
    const body = await r.json();
    if (!r.ok) { mark(q, 'error', body.error || r.status); return; }
    mark(q, 'saved');
    updateSummary(form, body.missing);
  } catch (e) {
    mark(q, 'error', 'no connection, choose again');
  }
}

function renderForm(f) {
  const sec = el('section', {id: 'form-' + f.form});
  sec.append(el('h2', {}, f.title));
  sec.append(el('p', {class: 'summary', id: 'summary-' + f.form}));
  if (f.form === 'weights') {
    sec.append(el('p', {}, 'For each pair, choose the one that contributed more to your workload.'));
    for (const p of questions.pairs) {
      sec.append(question(f.form, p.item, '', [p.a, p.b], null, null, f.answers[p.item]));
    }
  } else {
    sec.append(el('h3', {}, 'Workload (NASA-TLX): 0 = very low, 100 = very high' +
                            ' (performance: 0 = perfect, 100 = failure)'));
    const steps = [];
    for (let v = 0; v <= 100; v += 5) steps.push({value: v, label: String(v)});
    for (const t of questions.tlx) {
      sec.append(question(f.form, t.item, t.label, steps, null, null, f.answers[t.item]));
    }
    sec.append(el('h3', {}, 'How did you perceive the robot?'));
    const points = [];
    for (let v = 1; v <= questions.points; ++v) points.push({value: v, label: String(v)});
    for (const s of questions.semantic) {
      sec.append(question(f.form, s.item, '', points, s.left, s.right, f.answers[s.item]));
    }
  }
  document.getElementById('forms').append(sec);
  updateSummary(f.form, f.missing);
}

async function load() {
  try {
    const r = await fetch(api + '/state', {cache: 'no-store'});
    if (!r.ok) { document.getElementById('status').textContent = 'This page is not available.'; return; }
    const state = await r.json();
    questions = state.questions;
    for (const f of state.forms) {
      if (f.available && !rendered.has(f.form)) { rendered.add(f.form); renderForm(f); }
    }
    document.getElementById('status').textContent = rendered.size === 0
        ? 'The questions appear here after your first trial with the robot.'
        : 'Your answers are saved as soon as you give them.';
  } catch (e) {
    document.getElementById('status').textContent = 'No connection to the study server; retrying.';
  }
}
load();
setInterval(load, 1500);
</script></body></html>
)html";

const char* const kExperimenterPage = R"html(<!doctype html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>Study: experimenter</title>
<style>
body { font-family: sans-serif; margin: 1em; }
table { border-collapse: collapse; } td, th { border: 1px solid #aaa; padding: 0.3em 0.6em; }
.done { background: #e4f6e4; } .running { background: #fff6d0; } .failed { background: #fbdada; }
</style></head>
<body>
<h1>Experimenter</h1>
<p id="mode"></p><p id="message"></p>
<table><thead><tr><th>participant</th><th>page</th><th>trial 1</th><th>trial 2</th><th>trial 3</th>
<th>trial 4</th><th>weights</th></tr></thead><tbody id="rows"></tbody></table>
<script>
"use strict";
const key = location.pathname.split('/').pop();
const api = '/api/e/' + key;

async function start(code, slot) {
  const r = await fetch(api + '/trial', {method: 'POST', headers: {'Content-Type': 'application/json'},
                                         body: JSON.stringify({code, slot})});
  const body = await r.json();
  document.getElementById('message').textContent = r.ok ? 'started ' + code + ' trial ' + (slot + 1)
                                                        : 'not started: ' + body.error;
  load();
}

async function load() {
  const r = await fetch(api + '/state', {cache: 'no-store'});
  const s = await r.json();
  document.getElementById('mode').textContent = 'trials run in ' + s.mode + ', scenario ' +
      s.scenario + ', ' + s.duration_s + ' s' + (s.running ? '; running: ' + s.running.code +
      ' ' + s.running.condition : '');
  const rows = document.getElementById('rows');
  rows.textContent = '';
  for (const p of s.participants) {
    const tr = document.createElement('tr');
    tr.id = 'row-' + p.code;
    const td = (text, cls) => { const c = document.createElement('td'); c.textContent = text;
                                if (cls) c.className = cls; tr.append(c); return c; };
    td(p.code);
    const link = document.createElement('a'); link.href = p.url; link.textContent = 'questionnaire';
    link.id = 'page-' + p.code; td('').append(link);
    let next = true;
    p.order.forEach((o, slot) => {
      const t = p.trials[o.condition];
      const status = t ? t.status : 'planned';
      const c = td(o.behaviour + ' ' + o.label + ': ', status);
      const st = document.createElement('span'); st.id = 'status-' + p.code + '-' + slot;
      st.textContent = status + (t && t.status === 'failed' ? ' (exit ' + t.exit_code + ')' : '');
      c.append(st);
      c.append(' \u2014 missing answers: ' + p.missing[o.condition]);
      if (status !== 'done' && next) {
        next = false;
        if (!s.running) {
          const b = document.createElement('button'); b.id = 'start-' + p.code + '-' + slot;
          b.textContent = status === 'failed' ? 'run again' : 'start';
          b.onclick = () => start(p.code, slot); c.append(' ', b);
        }
      }
    });
    td('missing: ' + p.missing.weights);
    rows.append(tr);
  }
}
load();
setInterval(load, 1000);
</script></body></html>
)html";

}  // namespace hri::study
