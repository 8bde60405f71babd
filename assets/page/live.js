/* live.js - the live panel of a kick lesson page (issue 36, docs/live.md),
 * inlined into the page after kick-live.js, which the page loads from the
 * output folder (../kick-live.js) and which defines window.kick.
 *
 * The student edits the lesson's text; on every edit, after a pause in the
 * typing, the text goes to kick's own parser and, when it is good, the
 * chosen run to kick's own simulator (kick.results: src/cli/live.c built
 * for WebAssembly); the parser's messages are shown at their lines, and the
 * run's summary.txt and steps.csv as tables. This file has no parser,
 * simulator or number of its own: it moves text to kick and results to the
 * page. The lesson's suggested edits ([lesson] try) are buttons that edit
 * the text as kick would (kick.edit: lesson/edit.c). Nothing here talks to
 * the network: downloads are made from the page's own memory.
 *
 * State on the section (data-state: off, running, ok, errors, failed;
 * data-runs: how many results were shown; data-ms: the last one's time
 * from the edit to its tables, data-compute-ms: kick's part of it), which
 * the browser tests read.
 */
(function () {
  'use strict';
  var root = document.getElementById('live');
  if (!root) return;
  var off = root.querySelector('.live-off');
  var panel = root.querySelector('.live-panel');
  var q = function (sel) { return root.querySelector(sel); };
  function sayOff(why) {
    off.textContent = 'The live panel is off: ' + why;
    off.hidden = false;
    panel.hidden = true;
    root.dataset.state = 'off';
  }
  if (!window.kick || typeof window.kick.results !== 'function') {
    sayOff('kick-live.js, the simulator this page runs, is not beside it in the output ' +
      'folder. kick writes it there when it was built with -Dlive=enabled (docs/live.md): ' +
      'build it so and run the lesson again. The pictures below are those kick made.');
    return;
  }
  if (typeof WebAssembly !== 'object') {
    sayOff('this browser has no WebAssembly, which the simulator needs. The pictures ' +
      'below are those kick made.');
    return;
  }
  var kick = window.kick;
  var text = q('.live-text'), marks = q('.live-marks'), errorsEl = q('.live-errors');
  var runSel = q('.live-run'), status = q('.live-status');
  var summaryEl = q('.live-summary'), allEl = q('.live-all'), stepsEl = q('.live-steps');
  var name = text.getAttribute('data-name') || 'lesson.lesson';
  var shipped = text.value;
  var seq = 0, shown = 0, timer = 0, editAt = 0, last = null;
  var PAUSE = 40; /* ms after a key before kick reads the text: a burst of keys is one edit */
  var MAIN = ['steps', 'outcome', 'reason', 't_end', 'distance', 'speed', 'energy_start',
    'energy_end', 'impact_loss', 'actuator_work', 'settled', 'settled_why'];

  function el(tag, cls, txt) {
    var e = document.createElement(tag);
    if (cls) e.className = cls;
    if (txt !== undefined) e.textContent = txt;
    return e;
  }
  function fmt(v) { return typeof v === 'number' ? String(v) : v; }

  /* the text again, behind the editor, with the lines that have errors marked */
  function drawMarks(errors) {
    var bad = {};
    errors.forEach(function (e) { if (e.line > 0) (bad[e.line] = bad[e.line] || []).push(e.message); });
    marks.textContent = '';
    var lines = text.value.split('\n');
    for (var i = 0; i < lines.length; i++) {
      var span = el('span', bad[i + 1] ? 'line err' : 'line', lines[i] + '\n');
      if (bad[i + 1]) span.title = bad[i + 1].join('\n');
      marks.appendChild(span);
    }
    marks.scrollTop = text.scrollTop;
    marks.scrollLeft = text.scrollLeft;
  }
  function goToLine(n) {
    var lines = text.value.split('\n'), at = 0;
    for (var i = 0; i < n - 1 && i < lines.length; i++) at += lines[i].length + 1;
    text.focus();
    text.setSelectionRange(at, at + (lines[n - 1] || '').length);
    var lh = parseFloat(getComputedStyle(text).lineHeight) || 20;
    text.scrollTop = Math.max(0, (n - 3) * lh);
  }
  function showErrors(errors) {
    errorsEl.textContent = '';
    errors.forEach(function (e) {
      var li = el('li', 'error');
      li.dataset.line = String(e.line);
      if (e.line > 0) {
        var b = el('button', 'at', 'line ' + e.line);
        b.type = 'button';
        b.addEventListener('click', function () { goToLine(e.line); });
        li.appendChild(b);
        li.appendChild(document.createTextNode(' '));
      }
      li.appendChild(el('span', 'message', e.message));
      errorsEl.appendChild(li);
    });
    errorsEl.hidden = !errors.length;
    drawMarks(errors);
  }

  function table(columns, rows, cls) {
    var t = el('table', cls), head = el('thead'), tr = el('tr');
    columns.forEach(function (c) { tr.appendChild(el('th', null, c)); });
    head.appendChild(tr);
    t.appendChild(head);
    var body = el('tbody');
    rows.forEach(function (r) {
      var row = el('tr');
      r.forEach(function (v, i) { row.appendChild(el(i === 0 && cls === 'kv' ? 'th' : 'td', null, fmt(v))); });
      body.appendChild(row);
    });
    t.appendChild(body);
    return t;
  }
  function showResults(r) {
    var s = r.summary;
    summaryEl.textContent = '';
    summaryEl.appendChild(table(['key', 'value'], MAIN.filter(function (k) { return k in s; })
      .map(function (k) { return [k, s[k]]; }), 'kv'));
    allEl.textContent = '';
    allEl.appendChild(table(['key', 'value'], Object.keys(s).map(function (k) { return [k, s[k]]; }), 'kv'));
    stepsEl.textContent = '';
    stepsEl.appendChild(table(r.steps.columns, r.steps.rows, 'steps'));
    /* summary.txt's keys as they are (in the lesson's own units) */
    status.textContent = s.steps + (s.steps === 1 ? ' step' : ' steps') + ', distance ' +
      s.distance + ', t_end ' + s.t_end + ': ' + s.reason;
  }

  function download(data, file, type) {
    var url = URL.createObjectURL(new Blob([data], {type: type}));
    var a = el('a');
    a.href = url;
    a.download = file;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(function () { URL.revokeObjectURL(url); }, 1000);
  }
  var stem = name.replace(/^.*\//, '').replace(/\.lesson$/, '');

  function go() {
    timer = 0;
    var mine = ++seq, from = editAt || performance.now(), t0 = performance.now();
    root.dataset.state = 'running';
    kick.results(text.value, runSel.value, {name: name.replace(/^.*\//, '')}).then(function (r) {
      if (mine !== seq) return; /* an edit came since */
      root.dataset.computeMs = String(Math.round((performance.now() - t0) * 10) / 10);
      if (r.errors) {
        showErrors(r.errors);
        status.textContent = r.errors.length + (r.errors.length === 1 ? ' problem' : ' problems') +
          ': the numbers below are of the last good lesson';
        root.dataset.state = 'errors';
      } else {
        showErrors([]);
        last = r;
        showResults(r);
        root.dataset.state = 'ok';
      }
      root.dataset.ms = String(Math.round((performance.now() - from) * 10) / 10);
      root.dataset.runs = String(++shown);
      editAt = 0;
    }, function (e) {
      if (mine !== seq) return;
      status.textContent = 'kick failed: ' + e;
      root.dataset.state = 'failed';
    });
  }
  function edited() {
    if (!editAt) editAt = performance.now();
    drawMarks([]);
    if (timer) clearTimeout(timer);
    timer = setTimeout(go, PAUSE);
  }

  text.addEventListener('input', edited);
  text.addEventListener('scroll', function () {
    marks.scrollTop = text.scrollTop;
    marks.scrollLeft = text.scrollLeft;
  });
  runSel.addEventListener('change', function () { editAt = performance.now(); go(); });
  q('.live-reset').addEventListener('click', function () {
    text.value = shipped;
    editAt = performance.now();
    go();
  });
  q('.live-download').addEventListener('click', function () {
    download(text.value, name.replace(/^.*\//, ''), 'text/plain');
  });
  q('.live-summary-csv').addEventListener('click', function () {
    if (last) download(last.summaryText, stem + '-' + last.summary.run + '-summary.txt', 'text/plain');
  });
  q('.live-steps-csv').addEventListener('click', function () {
    if (last) download(last.stepsText, stem + '-' + last.summary.run + '-steps.csv', 'text/csv');
  });
  Array.prototype.forEach.call(root.querySelectorAll('.live-try'), function (b) {
    b.addEventListener('click', function () {
      var edits = b.getAttribute('data-edits').split('\n');
      kick.edit(text.value, edits).then(function (r) {
        if (r.errors) { showErrors(r.errors); return; }
        text.value = r.text;
        editAt = performance.now();
        go();
      });
    });
  });

  panel.hidden = false;
  off.hidden = true;
  drawMarks([]);
  go();
})();
