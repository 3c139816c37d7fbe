// Runs the native program under xvfb-run (Mesa llvmpipe, OpenGL ES 3.0) and returns its outputs.
import { execFile } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { ROOT } from './harness.mjs';
import { readPng } from './pixels.mjs';

export const NATIVE_BIN = path.join(ROOT, 'build/native/grass');

// args: extra program arguments. Resolves {code, stdout, stderr, image, stats}.
// bin: the program (another build, e.g. build/native-asan/grass); launcher: a command and its
// arguments that xvfb-run is run under (e.g. tests/sanitizers/run.sh, which sets sanitizer options).
export function runNative(args, { width = 320, height = 180, frames = 3, timeout = 120000, bin = NATIVE_BIN,
  launcher = [] } = {}) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'grass-native-'));
  const png = path.join(dir, 'shot.png');
  const json = path.join(dir, 'stats.json');
  const all = ['-a', '-s', '-screen 0 1280x720x24', bin, '--frames', String(frames), '--width', String(width),
    '--height', String(height), '--screenshot', png, '--stats', json, ...args];
  return new Promise((resolve) => {
    const [cmd, ...pre] = [...launcher, 'xvfb-run'];
    execFile(cmd, [...pre, ...all], { timeout, maxBuffer: 16 << 20 }, (err, stdout, stderr) => {
      const out = { code: err ? (err.code ?? 1) : 0, stdout, stderr, image: null, stats: null };
      if (fs.existsSync(png)) out.image = readPng(png);
      if (fs.existsSync(json)) out.stats = JSON.parse(fs.readFileSync(json, 'utf8'));
      fs.rmSync(dir, { recursive: true, force: true });
      resolve(out);
    });
  });
}
