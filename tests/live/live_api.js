// tests/live/live_api.js KICK_LIVE_JS JOBS.json - runs each job of JOBS
// ({text, run, name}; run null: kick.check) through kick-live.js's API
// (web/live_api.js) under node and prints, as JSON, one result a job: what
// kick.run returns (summary), kick.results' summaryText and stepsText, and the
// milliseconds it took. tests/live/live_api.py compares them with native kick.
const kick = require(process.argv[2]);
const jobs = JSON.parse(require('fs').readFileSync(process.argv[3], 'utf8'));
(async () => {
  const out = [];
  await kick.ready();
  for (const j of jobs) {
    const t0 = performance.now();
    if (j.run === null) {
      out.push({check: await kick.check(j.text, {name: j.name})});
      continue;
    }
    const r = await kick.results(j.text, j.run, {name: j.name});
    const ms = performance.now() - t0;
    const summary = await kick.run(j.text, j.run, {name: j.name});
    out.push({summary, summaryText: r.summaryText, stepsText: r.stepsText,
      steps: r.steps, errors: r.errors, ms});
  }
  process.stdout.write(JSON.stringify(out));
})().catch((e) => { console.error(e); process.exit(1); });
