// Browser test of report.html (ctest report.browser, docs/bbx-report.md "Tests"): opens the report
// in headless Chromium (Debian's, driven by playwright-core), fails on any console error or
// warning, page error, failed load or any request other than the file itself (the report must be
// self-contained), checks every section and that every plot rendered to SVG with the number of
// marks its data implies, and saves a screenshot of the first event section.
//   node browser_test.cjs NODE_MODULES REPORT.html SCREENSHOT.png EVENTS
'use strict';
const fs = require('fs');
const path = require('path');
const [nodeModules, reportPath, screenshotPath, eventsArg] = process.argv.slice(2);
const { chromium } = require(path.join(nodeModules, 'playwright-core'));

const failures = [];
const fail = (m) => failures.push(m);

(async () => {
  const browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync'],
  });
  const page = await browser.newPage({ viewport: { width: 1000, height: 1400 } });
  const url = 'file://' + path.resolve(reportPath);
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') fail(`console ${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => fail(`page error: ${e.message}`));
  page.on('requestfailed', (r) => fail(`failed load: ${r.url()}`));
  page.on('request', (r) => { if (r.url() !== url) fail(`request beyond the file: ${r.url()}`); });
  await page.goto(url);
  await page.waitForSelector('body[data-plots-done]', { timeout: 30000 });

  const result = await page.evaluate(() => {
    const sections = [...document.querySelectorAll('body > section')].map((s) => ({
      id: s.id, heading: (s.querySelector('h2') || {}).textContent || '', text: s.textContent.length }));
    const markChildren = { line: 'path', area: 'path', rect: 'path', point: 'path', rule: 'line' };
    const markClass = { line: 'mark-line', area: 'mark-area', rect: 'mark-rect', point: 'mark-symbol', rule: 'mark-rule' };
    const plots = [...document.querySelectorAll('div.chart')].map((el) => {
      const expect = JSON.parse(el.getAttribute('data-expect'));
      const svg = el.querySelector('svg');
      const layers = expect.map((x) => {
        // A multi-series line is one faceted group per series, each with its own mark group.
        const groups = svg ? [...svg.querySelectorAll(`g.${markClass[x.mark]}.role-mark.layer_${x.layer}_marks`)] : [];
        const n = groups.reduce((sum, g) => sum + g.querySelectorAll(':scope > ' + markChildren[x.mark]).length, 0);
        return { ...x, rendered: n };
      });
      const axisTitles = svg ? [...svg.querySelectorAll('g.role-axis-title text')].map((t) => t.textContent) : [];
      return { id: el.id, rendered: el.getAttribute('data-rendered'), width: svg ? svg.getBoundingClientRect().width : 0,
               layers, axisTitles };
    });
    return { sections, plots, title: document.title };
  });

  const events = Number(eventsArg);
  const expected = ['identification', 'limitations', 'status'];
  for (let i = 1; i <= events; ++i) expected.push(`event-${i}`);
  if (events === 0) expected.push('events');
  for (let i = 1; i <= events; ++i) expected.push(`precrash-${i}`);
  expected.push('track', 'orientation', 'calibration', 'appendix');
  const got = result.sections.map((s) => s.id);
  if (JSON.stringify(got) !== JSON.stringify(expected)) fail(`sections ${got} != ${expected}`);
  for (const s of result.sections) if (!s.heading.trim() || s.text < 40) fail(`section ${s.id} is empty`);
  if (result.plots.length === 0) fail('no plot');
  let marks = 0;
  for (const p of result.plots) {
    if (p.rendered !== 'svg' || p.width < 100) fail(`plot ${p.id} not rendered (${p.rendered}, width ${p.width})`);
    if (p.axisTitles.length < 2 || p.axisTitles.some((t) => !/\(.+\)/.test(t)))
      fail(`plot ${p.id}: axis titles without units: ${JSON.stringify(p.axisTitles)}`);
    for (const l of p.layers) {
      marks += l.rendered;
      if (l.rendered !== l.count) fail(`plot ${p.id} layer ${l.layer} (${l.mark}): ${l.rendered} marks, expected ${l.count}`);
    }
    if (!p.layers.some((l) => l.count > 0)) fail(`plot ${p.id} has no data`);
  }
  // Independent counts from the machine outputs beside the report (gps.csv, event.json).
  const dir = path.dirname(reportPath);
  const gpsLines = fs.readFileSync(path.join(dir, 'gps.csv'), 'utf8').split('\n').filter((l) => l && !l.startsWith('#'));
  const head = gpsLines[0].split(',');
  const gps = gpsLines.slice(1).map((l) => Object.fromEntries(l.split(',').map((v, i) => [head[i], v])));
  const valid = gps.filter((g) => g.valid_fix === '1' && g.lat_deg !== '' && g.lon_deg !== '');
  const layer = (id, i) => (result.plots.find((p) => p.id === id) || { layers: [] }).layers[i];
  const independent = [['plot-track', 1, valid.length]];
  const ev = JSON.parse(fs.readFileSync(path.join(dir, 'event.json'), 'utf8')).events;
  for (const e of ev) {
    const inWindow = valid.filter((g) => g.fix_t_s !== '' && g.speed_kmh !== '' &&
      Number(g.fix_t_s) - e.time_zero_s >= -20 && Number(g.fix_t_s) - e.time_zero_s <= 5);
    independent.push([`plot-event-${e.number}-speed`, 2, inWindow.length]);
    independent.push([`plot-event-${e.number}-dv`, e.clipped ? 1 : 0, 3]);  // long, lat, resultant
    independent.push([`plot-event-${e.number}-pulse`, e.clipped ? 1 : 0, 2]);  // design range rules
  }
  for (const [id, i, n] of independent) {
    const l = layer(id, i);
    if (!l || l.rendered !== n) fail(`${id} layer ${i}: ${l ? l.rendered : 'no layer'} marks, the machine outputs give ${n}`);
  }
  if (ev.length !== events) fail(`event.json has ${ev.length} events, expected ${events}`);
  if (events > 0) await page.locator('#event-1').screenshot({ path: screenshotPath });
  await browser.close();
  console.log(`${result.sections.length} sections, ${result.plots.length} plots, ${marks} marks; screenshot ${events > 0 ? screenshotPath : 'none'}`);
  for (const f of failures) console.error('FAIL ' + f);
  process.exit(failures.length ? 1 : 0);
})().catch((e) => { console.error('FAIL ' + e.stack); process.exit(1); });
