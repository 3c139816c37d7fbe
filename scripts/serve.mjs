// A small static file server for build/web/ (or any folder): correct MIME types (application/wasm
// for streaming compilation), no directory listing, nothing outside the root. Used by `npm start`
// and by the browser tests (which mount the site under a sub-folder too, and in engines without
// init scripts have a same-origin <script> added to the page: the `inject` option).
//   node scripts/serve.mjs [root] [--port N] [--prefix /sub/folder/]
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
};

export function createServer(root, options = {}) {
  return http.createServer(createHandler(root, options));
}

// The request handler alone, for servers that answer some paths themselves first.
// inject(req): HTML to add right after <head> of an HTML page for this request, or '' (the page's
// Content-Security-Policy allows only same-origin scripts, so this is how a test runs its code
// before the page's own where the browser has no init scripts).
export function createHandler(root, { prefix = '/', inject = null } = {}) {
  const base = path.resolve(root);
  if (!prefix.endsWith('/')) prefix += '/';
  return (req, res) => {
    let url;
    try {
      url = new URL(req.url, 'http://localhost');
    } catch {
      res.writeHead(400).end('bad request');
      return;
    }
    let pathname;
    try {
      pathname = decodeURIComponent(url.pathname);
    } catch {
      res.writeHead(400).end('bad request');
      return;
    }
    if (pathname + '/' === prefix) {
      res.writeHead(301, { Location: prefix + url.search }).end();
      return;
    }
    if (!pathname.startsWith(prefix)) {
      res.writeHead(404, { 'Content-Type': 'text/plain' }).end('not found');
      return;
    }
    let rel = pathname.slice(prefix.length);
    if (rel === '' || rel.endsWith('/')) rel += 'index.html';
    const file = path.resolve(base, rel);
    if (file !== base && !file.startsWith(base + path.sep)) {
      res.writeHead(403).end('forbidden');
      return;
    }
    fs.stat(file, (err, st) => {
      if (err || !st.isFile()) {
        res.writeHead(404, { 'Content-Type': 'text/plain' }).end('not found');
        return;
      }
      const ext = path.extname(file).toLowerCase();
      const headers = {
        'Content-Type': TYPES[ext] || 'application/octet-stream',
        'Content-Length': st.size,
        'Cache-Control': 'no-cache',
        'X-Content-Type-Options': 'nosniff',
      };
      const extra = inject && ext === '.html' ? inject(req) : '';
      if (extra) {
        fs.readFile(file, 'utf8', (e, html) => {
          if (e) { res.writeHead(500).end('read error'); return; }
          const body = Buffer.from(html.replace(/<head\b[^>]*>/i, (m) => m + extra));
          res.writeHead(200, { ...headers, 'Content-Length': body.length });
          res.end(req.method === 'HEAD' ? undefined : body);
        });
        return;
      }
      res.writeHead(200, headers);
      if (req.method === 'HEAD') res.end();
      else fs.createReadStream(file).pipe(res);
    });
  };
}

const isMain = process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url);
if (isMain) {
  const args = process.argv.slice(2);
  let root = 'build/web';
  let port = Number(process.env.PORT || 8080);
  let prefix = '/';
  for (let i = 0; i < args.length; ++i) {
    if (args[i] === '--port') port = Number(args[++i]);
    else if (args[i] === '--prefix') prefix = args[++i];
    else root = args[i];
  }
  if (!Number.isInteger(port) || port < 0 || port > 65535) {
    console.error(`serve: invalid port '${port}' (PORT must be 0..65535)`);
    process.exit(2);
  }
  if (!fs.existsSync(path.join(root, 'index.html'))) {
    console.error(`serve: ${root}/index.html not found; build the site first (npm start does)`);
    process.exit(1);
  }
  const server = createServer(root, { prefix });
  server.on('error', (e) => {
    console.error(`serve: cannot listen on port ${port}: ${e.message}` + (e.code === 'EADDRINUSE' ? ' (set PORT to use another)' : ''));
    process.exit(1);
  });
  server.listen(port, '127.0.0.1', () => {
    const p = server.address().port;
    console.log(`Serving ${root} at http://localhost:${p}${prefix}  (Ctrl+C to stop)`);
  });
}
