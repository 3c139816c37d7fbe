// Reads the numeric bounds that test runs logged (tests/lib/bounds.mjs appends one JSON line per
// check to build/test-bounds.jsonl) and lists the tightest: for each bound (engine, file, label),
// over the runs, the value's range, how far it sat from its bound at the closest (the margin, in
// the bound's units), the margin's run-to-run spread, and their ratio. A bound whose closest margin
// is under twice its spread fails now and then by chance.
//   node scripts/margins.mjs [--top 15] [--min-runs 2] [--markdown] [FILE.jsonl ...]
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
let top = 15, minRuns = 1, markdown = false;
const files = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--top') top = Number(args[++i]);
  else if (args[i] === '--min-runs') minRuns = Number(args[++i]);
  else if (args[i] === '--markdown') markdown = true;
  else if (args[i].startsWith('--')) { console.error(`[margins] unknown option ${args[i]}`); process.exit(2); }
  else files.push(args[i]);
}
if (!Number.isFinite(top) || top < 1 || !Number.isFinite(minRuns) || minRuns < 1) {
  console.error('[margins] --top and --min-runs take a positive number');
  process.exit(2);
}
if (files.length === 0) files.push(path.join(root, 'build', 'test-bounds.jsonl'));

const margin = (r) => (r.op === '<' || r.op === '<=' ? r.limit - r.value : r.op === '>' || r.op === '>=' ? r.value - r.limit : -Math.abs(r.value - r.limit));
const groups = new Map();
for (const f of files) {
  if (!fs.existsSync(f)) { console.error(`[margins] ${f}: no such file (run some tests first)`); process.exit(1); }
  for (const [n, line] of fs.readFileSync(f, 'utf8').split('\n').entries()) {
    if (!line.trim()) continue;
    let r;
    try { r = JSON.parse(line); } catch { console.error(`[margins] ${f}:${n + 1}: not JSON, skipped`); continue; }
    if (r.op === '==') continue;  // exact checks have no margin to speak of
    const key = `${r.engine}|${r.file}|${r.label}`;
    if (!groups.has(key)) groups.set(key, { engine: r.engine, file: r.file, label: r.label, op: r.op, runs: [] });
    groups.get(key).runs.push(r);
  }
}

const fmt = (x) => (Math.abs(x) >= 100 ? x.toFixed(1) : Math.abs(x) >= 1 ? x.toFixed(2) : x.toPrecision(3));
const rows = [];
let exact = 0;
for (const g of groups.values()) {
  if (g.runs.length < minRuns) continue;
  // A whole count held to an inclusive bound it meets exactly in every run (at most one warning per
  // bad value, 16 programs for the default frame) is a specification, not a measurement: no margin.
  if ((g.op === '<=' || g.op === '>=') && g.runs.every((r) => Number.isInteger(r.value) && r.value === r.limit)) {
    ++exact;
    continue;
  }
  const m = g.runs.map(margin), v = g.runs.map((r) => r.value), l = g.runs.map((r) => r.limit);
  const closest = Math.min(...m), spread = Math.max(...m) - Math.min(...m);
  rows.push({
    ...g, n: g.runs.length, closest, spread, failed: g.runs.filter((r) => !r.ok).length,
    ratio: spread > 0 ? closest / spread : Infinity,
    relative: closest / Math.max(Math.abs(Math.min(...l)), Math.abs(Math.max(...l)), 1e-9),
    value: [Math.min(...v), Math.max(...v)], limit: [Math.min(...l), Math.max(...l)],
  });
}
// Tightest first: the margin against the spread where there is a spread, else against the bound.
rows.sort((a, b) => (a.ratio - b.ratio) || (a.relative - b.relative));
const range = ([a, b]) => (a === b ? fmt(a) : `${fmt(a)}..${fmt(b)}`);
const shown = rows.slice(0, top);
if (markdown) {
  console.log('| engine | file | bound | runs | value | op | limit | closest margin | spread | margin / spread |');
  console.log('| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |');
  for (const r of shown)
    console.log(`| ${r.engine} | ${path.basename(r.file)} | ${r.label} | ${r.n} | ${range(r.value)} | ${r.op} | ${range(r.limit)} | ` +
      `${fmt(r.closest)} (${(r.relative * 100).toFixed(0)} %) | ${fmt(r.spread)} | ${Number.isFinite(r.ratio) ? r.ratio.toFixed(1) : '-'} |`);
} else {
  for (const r of shown)
    console.log(`${r.engine} ${path.basename(r.file)} "${r.label}": ${r.n} runs, value ${range(r.value)} ${r.op} ${range(r.limit)}, ` +
      `closest margin ${fmt(r.closest)} (${(r.relative * 100).toFixed(0)} % of the bound), spread ${fmt(r.spread)}, ` +
      `margin/spread ${Number.isFinite(r.ratio) ? r.ratio.toFixed(1) : '-'}${r.failed ? `, FAILED ${r.failed}x` : ''}`);
}
const under = rows.filter((r) => r.ratio < 2);
console.log(`[margins] ${rows.length} bounds (and ${exact} whole counts met exactly, left out); ` +
  `${under.length} with a closest margin under twice the spread`);
