// The numbers in report.html's tables against the files bbx-event and bbx-nav wrote on the same
// dump and calibration (ctest report.tables_match; docs/bbx-report.md "Tests"). Every shown
// number must round-trip: |shown - reference| <= half a unit of the shown last digit (plus the
// reference file's own rounding). Also: no "nan" anywhere in the page's text.
//   node tables_test.cjs REPORT.html EVENT_DIR NAV.csv
'use strict';
const fs = require('fs');
const path = require('path');
const [reportPath, eventDir, navPath] = process.argv.slice(2);
const html = fs.readFileSync(reportPath, 'utf8');
const events = JSON.parse(fs.readFileSync(path.join(eventDir, 'event.json'), 'utf8')).events;
const failures = [];
let checked = 0;
const fail = (m) => failures.push(m);

const stripTags = (s) => s.replace(/<[^>]*>/g, '').replace(/&mdash;/g, '-').replace(/&plusmn;/g, '+-').trim();
const decimals = (t) => (t.includes('.') ? t.split('.')[1].length : 0);
function csv(file) {
  const lines = fs.readFileSync(file, 'utf8').split('\n').filter((l) => l && !l.startsWith('#'));
  const head = lines[0].split(',');
  return lines.slice(1).map((l) => {
    const cells = l.match(/("[^"]*"|[^,]*)(,|$)/g).map((c) => c.replace(/,$/, '').replace(/^"|"$/g, ''));
    return Object.fromEntries(head.map((h, i) => [h, cells[i]]));
  });
}
function table(id) {
  const m = html.match(new RegExp(`<table id="${id}"[^>]*>([\\s\\S]*?)</table>`));
  if (!m) return null;
  const cols = [...m[1].matchAll(/<th data-col="([^"]*)">/g)].map((x) => x[1]);
  const body = m[1].split('<tbody>')[1] || '';
  const rows = [...body.matchAll(/<tr>([\s\S]*?)<\/tr>/g)].map((r) =>
    [...r[1].matchAll(/<td[^>]*>([\s\S]*?)<\/td>/g)].map((c) => stripTags(c[1])));
  return { cols, rows };
}
// shown text vs reference number; refDecimals: digits of the reference file (rounding of both).
function near(what, shown, ref, refDecimals) {
  ++checked;
  if (ref === null || ref === undefined || ref === '') {
    if (/^-?\d/.test(shown)) fail(`${what}: shows ${shown}, reference has no value`);
    return;
  }
  const v = Number(shown);
  if (!/^-?\d+(\.\d+)?$/.test(shown) || !Number.isFinite(v)) return fail(`${what}: '${shown}' is not a number (reference ${ref})`);
  const tol = 0.5 * 10 ** -decimals(shown) + (refDecimals === undefined ? 0 : 0.5 * 10 ** -refDecimals) + 1e-9;
  if (Math.abs(v - Number(ref)) > tol) fail(`${what}: shows ${shown}, reference ${ref}`);
}

for (const ev of events) {
  const n = ev.number;
  // Summary: every <span data-k="key"> against event.json.
  const sum = html.match(new RegExp(`<table[^>]*id="event-${n}-summary"[\\s\\S]*?</table>`));
  if (!sum) { fail(`event ${n}: no summary table`); continue; }
  const spans = [...sum[0].matchAll(/<span data-k="([^"]+)">([\s\S]*?)<\/span>/g)];
  if (spans.length < 15) fail(`event ${n}: only ${spans.length} keyed numbers in the summary`);
  for (const [, key, raw] of spans) {
    const ref = key.split('.').reduce((o, k) => (o == null ? o : o[k]), ev);
    const text = stripTags(raw);
    if (Array.isArray(ref)) {
      const m = text.match(/^\[(-?[\d.]+), (-?[\d.]+)\]$/);
      if (!m) { fail(`event ${n} ${key}: '${text}' is not an interval`); continue; }
      near(`event ${n} ${key} lo`, m[1], ref[0]);
      near(`event ${n} ${key} hi`, m[2], ref[1]);
    } else if (typeof ref === 'string') {
      ++checked;
      if (text !== ref) fail(`event ${n} ${key}: '${text}' != '${ref}'`);
    } else near(`event ${n} ${key}`, text, ref);
  }
  // Delta-V table against delta_v.csv (2 decimals there).
  const dv = table(`event-${n}-dv`);
  const dvRef = csv(path.join(eventDir, 'delta_v.csv')).filter((r) => Number(r.event) === n);
  if (!dv || dv.rows.length !== dvRef.length || dv.rows.length === 0) fail(`event ${n}: delta-V table has ${dv && dv.rows.length} rows, delta_v.csv ${dvRef.length}`);
  else dv.rows.forEach((row, i) => dv.cols.forEach((c, j) => near(`event ${n} dv row ${i} ${c}`, row[j], dvRef[i][c], c === 't_ms' ? 0 : 2)));
  // Pre-crash table against precrash.csv (table 2hz_5s) and nav.csv at the shown nav t_s.
  const pc = table(`event-${n}-precrash`);
  const pcRef = csv(path.join(eventDir, 'precrash.csv')).filter((r) => Number(r.event) === n && r.table === '2hz_5s');
  if (!pc || pc.rows.length !== pcRef.length || pc.rows.length === 0) { fail(`event ${n}: pre-crash table has ${pc && pc.rows.length} rows, precrash.csv ${pcRef.length}`); continue; }
  const nav = csv(navPath);
  const navAt = new Map(nav.map((r) => [Number(r.t_s).toFixed(2), r]));
  pc.rows.forEach((row, i) => {
    const navRow = navAt.get(row[pc.cols.indexOf('nav:t_s')]);
    const expectT = Number(ev.time_zero_s) + Number(pcRef[i].t_s);
    if (!navRow || Math.abs(Number(navRow.t_s) - expectT) > 0.0051) fail(`event ${n} pre-crash row ${i}: nav row at ${row[pc.cols.indexOf('nav:t_s')]} is not time zero ${pcRef[i].t_s} s`);
    pc.cols.forEach((c, j) => {
      if (c.startsWith('nav:')) { if (navRow) near(`event ${n} pre-crash row ${i} ${c}`, row[j], navRow[c.slice(4)], decimals(navRow[c.slice(4)] || '')); }
      else if (row[j].startsWith('undefined')) { ++checked; if (pcRef[i][c] !== '') fail(`event ${n} pre-crash ${c}: flag but reference ${pcRef[i][c]}`); }
      else near(`event ${n} pre-crash row ${i} ${c}`, row[j], pcRef[i][c], decimals(pcRef[i][c] || ''));
    });
  });
}
const text = stripTags(html.split('<script type="application/json"')[0]);
if (/\bnan\b/i.test(text)) fail('the page text contains "nan"');
if (/NaN|Infinity/.test(html.split('id="bbx-plot-specs">')[1].split('</script>')[0])) fail('a plot carries NaN/Infinity');
console.log(`${events.length} event(s), ${checked} numbers compared`);
for (const f of failures) console.error('FAIL ' + f);
process.exit(failures.length || checked === 0 ? 1 : 0);
