// Numeric bounds in tests: bound(label, value, op, limit) asserts `value op limit` and prints the
// value beside its bound, every run, pass or fail. Each check is also appended as one JSON line to
// build/test-bounds.jsonl (GRASS_BOUNDS_LOG names another file), so that the margins of many runs
// can be read side by side: `node scripts/margins.mjs` lists the tightest, with each bound's
// run-to-run spread (docs/TESTING.md).
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const logFile = process.env.GRASS_BOUNDS_LOG || path.join(root, 'build', 'test-bounds.jsonl');
// The test file this process runs (node --test runs each file in a process of its own).
const testFile = process.argv[1] ? path.relative(root, process.argv[1]) : '?';
const engine = testFile.startsWith('tests/native/') ? 'native' : (process.env.GRASS_ENGINE || 'chromium');

const OPS = {
  '<': (v, l) => v < l,
  '<=': (v, l) => v <= l,
  '>': (v, l) => v > l,
  '>=': (v, l) => v >= l,
  '==': (v, l) => v === l,
};

const fmt = (x) => (Number.isInteger(x) ? String(x) : Math.abs(x) >= 100 ? x.toFixed(1) : x.toPrecision(4));

// How far `value` sits inside its bound, in the bound's units (negative: outside).
export function margin(value, op, limit) {
  if (op === '<' || op === '<=') return limit - value;
  if (op === '>' || op === '>=') return value - limit;
  return -Math.abs(value - limit);
}

// Asserts `value op limit` ('<', '<=', '>', '>=', '=='); `detail` (a string) is added to the
// failure message, for the numbers the value was made of.
export function bound(label, value, op, limit, detail = '') {
  const check = OPS[op];
  if (!check) throw new Error(`bound '${label}': unknown comparison '${op}' (< <= > >= ==)`);
  if (typeof value !== 'number' || typeof limit !== 'number')
    throw new Error(`bound '${label}': value ${value} and limit ${limit} must be numbers`);
  const ok = Number.isFinite(value) && check(value, limit);
  console.log(`[bound] ${label}: ${fmt(value)} ${op} ${fmt(limit)}${ok ? '' : '  FAILED'}`);
  try {
    fs.mkdirSync(path.dirname(logFile), { recursive: true });
    fs.appendFileSync(logFile, JSON.stringify({
      run: process.env.GRASS_RUN || '', engine, file: testFile, label, value, op, limit, ok,
      at: new Date().toISOString(),
    }) + '\n');
  } catch (e) {
    console.log(`[bound] could not append to ${logFile}: ${e.message}`);
  }
  assert.ok(ok, `${label}: ${fmt(value)} is not ${op} ${fmt(limit)}${detail ? ` (${detail})` : ''}`);
}

// The seconds a run of frames stepped the walk, the turns and the clocks by: each frame's time
// (ms) counted at most 0.25 s, as the program and the element clamp a frame's step
// (scene::kTrailMaxDt).
export function steppedSeconds(frameTimes) {
  return frameTimes.reduce((sum, ms) => sum + Math.min(ms, 250), 0) / 1000;
}
