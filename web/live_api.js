// web/live_api.js - kick live's JavaScript API (docs/live.md), appended to
// kick-live.js after emscripten's module factory KickLive (--extern-post-js).
// Everything it reports is kick's own C (src/cli/live.c): the parser and its
// messages, the simulation, summary.txt and steps.csv; this file only moves
// text in and out and reads the two files into objects.
//
//   await kick.run(lessonText, runName[, {name}])
//     -> the run's summary.txt as an object, every key under its own name
//        (steps, outcome, reason, t_end, distance, speed, ...; numbers as
//        numbers), or {errors: [{line, message, text}, ...]} for a lesson with
//        errors (line 0: the whole file; text: the line as `kick check`
//        prints it), or {errors: [{line: 0, message}]} when the run could not
//        be made (no such run, the solver failed).
//   await kick.results(lessonText, runName[, {name}])
//     -> {summary, summaryText, steps: {columns, rows}, stepsText} or {errors}
//   await kick.check(lessonText[, {name}]) -> {errors: [...]} (empty: good)
//   await kick.edit(lessonText, edits) -> {text}: the text edited as the
//     overrides EDITS (`[RUN.]SECTION.KEY=VALUE`, a suggested edit's) say,
//     or {errors: [{line: 0, message}]}
//
// name is the lesson's file name (default "lesson.lesson"): the messages
// start with it and summary.txt's `lesson` key gives it, as the command line
// says the path it was given.
(function () {
  'use strict';
  const factory = KickLive; // emscripten's, above
  let ready = null;
  const instance = () => ready || (ready = factory());
  const DIR = '/kick-live';
  let runs = 0;

  function unescape(v) {
    // summary.txt escapes control characters and the backslash (io/results.c)
    return v.replace(/\\(x[0-9a-f]{2}|n|r|t|\\)/g, (m, e) =>
      e === 'n' ? '\n' : e === 'r' ? '\r' : e === 't' ? '\t' : e === '\\' ? '\\'
        : String.fromCharCode(parseInt(e.slice(1), 16)));
  }
  const NUMBER = /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^[-+]?(inf|nan)$/i;
  function number(v) {
    if (/^[-+]?inf$/i.test(v)) return v[0] === '-' ? -Infinity : Infinity;
    return /nan$/i.test(v) ? NaN : Number(v);
  }
  // summary.txt: `key = value` lines; a value that is a number becomes one
  // (not the lesson's SHA-256, which is text whatever its digits)
  function parseSummary(text) {
    const out = {};
    for (const line of text.split('\n')) {
      const at = line.indexOf(' = ');
      if (at < 0) continue;
      const key = line.slice(0, at), value = unescape(line.slice(at + 3));
      out[key] = NUMBER.test(value) && !/sha256$/.test(key) ? number(value) : value;
    }
    return out;
  }
  function parseCsv(text) {
    const lines = text.split('\n').filter((l) => l.length);
    const columns = lines.length ? lines[0].split(',') : [];
    const rows = lines.slice(1).map((l) => l.split(',').map(number));
    return {columns, rows};
  }
  // kick check's lines `NAME:LINE: message` / `NAME: message`
  function parseMessages(name, text) {
    const errors = [];
    for (const line of text.split('\n')) {
      if (!line) continue;
      let rest = line.startsWith(name + ':') ? line.slice(name.length + 1) : line;
      const m = /^(\d+): ([\s\S]*)$/.exec(rest);
      if (m) errors.push({line: Number(m[1]), message: m[2], text: line});
      else errors.push({line: 0, message: rest.replace(/^ /, ''), text: line});
    }
    return errors;
  }
  function call(M, name, text, run, dir) {
    const rc = M.ccall('kick_live_run', 'number', ['string', 'string', 'string', 'string'],
      [name, text, run, dir]);
    return {rc, messages: M.ccall('kick_live_messages', 'string', [], [])};
  }
  function nameOf(opts) {
    return (opts && opts.name) || 'lesson.lesson';
  }

  async function results(lessonText, runName, opts) {
    const M = await instance();
    const name = nameOf(opts);
    if (typeof runName !== 'string' || !runName) throw new TypeError('kick.results: a run name');
    const dir = DIR + '-' + (++runs);
    const {rc, messages} = call(M, name, String(lessonText), runName, dir);
    if (rc !== 0) {
      if (rc > 0) return {errors: parseMessages(name, messages)};
      return {errors: [{line: 0, message: messages.startsWith(name + ': ')
        ? messages.slice(name.length + 2) : messages, text: messages}]};
    }
    const read = (f) => M.FS.readFile(dir + '/' + f, {encoding: 'utf8'});
    const summaryText = read('summary.txt'), stepsText = read('steps.csv');
    for (const f of M.FS.readdir(dir)) if (f !== '.' && f !== '..') M.FS.unlink(dir + '/' + f);
    M.FS.rmdir(dir);
    return {summary: parseSummary(summaryText), summaryText,
      steps: parseCsv(stepsText), stepsText};
  }
  async function run(lessonText, runName, opts) {
    const r = await results(lessonText, runName, opts);
    return r.errors ? {errors: r.errors} : r.summary;
  }
  // the lesson's text edited as the overrides say ([RUN.]SECTION.KEY=VALUE,
  // a suggested edit's), by kick's C (lesson/edit.c): {text} or {errors}
  async function edit(lessonText, edits) {
    const M = await instance();
    const at = M.ccall('kick_live_edit', 'number', ['string', 'string'],
      [String(lessonText), [].concat(edits).join('\n')]);
    if (!at) return {errors: [{line: 0, message: M.ccall('kick_live_messages', 'string', [], [])}]};
    return {text: M.UTF8ToString(at)};
  }
  async function check(lessonText, opts) {
    const M = await instance();
    const name = nameOf(opts);
    const {rc, messages} = call(M, name, String(lessonText), null, '');
    return {errors: rc > 0 ? parseMessages(name, messages) : []};
  }

  const api = {run, results, check, edit, parseSummary, parseCsv, ready: () => instance().then(() => api)};
  if (typeof window !== 'undefined') window.kick = api;
  else if (typeof self !== 'undefined') self.kick = api;
  if (typeof module === 'object' && module.exports) module.exports = api;
})();
