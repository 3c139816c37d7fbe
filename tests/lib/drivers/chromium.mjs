// Chromium through playwright-core: the system's /usr/bin/chromium, headless, WebGL2 through ANGLE
// on Mesa llvmpipe (no display needed). The page object is playwright's own Page, so every
// playwright call works here; tests that must run in every engine use the subset that
// tests/lib/driver.mjs lists. Each page gets its own browser context (fresh storage).
import fs from 'node:fs';
import { chromium } from 'playwright-core';

export const caps = {
  background: true,   // Page.setWebLifecycleState over CDP freezes the page
  cpuThrottle: true,  // Emulation.setCPUThrottlingRate over CDP
  webglWarnings: true,      // WebGL's own warnings are console messages
  touch: true,        // Input.dispatchTouchEvent over CDP, several fingers at once
  mobile: true,       // a phone's viewport: isMobile, hasTouch (`pointer: coarse`)
};

// gl-egl: ANGLE on Mesa llvmpipe (fast here). GRASS_BROWSER_GL=swiftshader selects SwiftShader.
export function chromiumArgs(extra = []) {
  const gl = process.env.GRASS_BROWSER_GL === 'swiftshader'
    ? ['--use-angle=swiftshader', '--enable-unsafe-swiftshader']
    : ['--use-angle=gl-egl', '--ignore-gpu-blocklist'];
  return ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--no-first-run', '--disable-dev-shm-usage', ...gl, ...extra];
}

// Returns playwright's Browser itself (the benchmark scripts use its API directly).
export async function launch(extraArgs = []) {
  return chromium.launch({
    executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium',
    headless: true,
    args: chromiumArgs(extraArgs),
  });
}

// `mobile`: an emulated phone or tablet (a touch screen as the only pointer, `pointer: coarse`).
export async function newPage(browser, { url, width, height, deviceScaleFactor, init, initArg, mobile = false }) {
  const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor,
    ...(mobile ? { isMobile: true, hasTouch: true } : {}) });
  // Every engine lets the page use the clipboard (Copy link); here that is a permission.
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(url).origin });
  const page = await context.newPage();
  if (init) await page.addInitScript(init, initArg);
  const messages = [];
  page.on('console', (m) => {
    if (m.type() === 'warning' || m.type() === 'error') messages.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => messages.push(`pageerror: ${e.message}`));
  let cdp = null;
  let touchCdp = null;
  return {
    page,
    context,  // playwright's BrowserContext: Chromium only
    messages,
    close: () => context.close(),
    async background(ms) {
      const cdp = await context.newCDPSession(page);
      await cdp.send('Page.setWebLifecycleState', { state: 'frozen' });
      await new Promise((r) => setTimeout(r, ms));
      await cdp.send('Page.setWebLifecycleState', { state: 'active' });
      await cdp.detach();
    },
    async cpuThrottle(rate) {
      // Emulation lasts as long as the CDP session that set it: kept until the page closes.
      cdp ??= await context.newCDPSession(page);
      await cdp.send('Emulation.setCPUThrottlingRate', { rate });
    },
    // Touch points through the DevTools protocol (every finger its own id): type is touchStart,
    // touchMove or touchEnd; points [{x, y, id}] in CSS pixels, all fingers still down.
    async touch(type, points) {
      touchCdp ??= await context.newCDPSession(page);
      await touchCdp.send('Input.dispatchTouchEvent', { type, touchPoints: points });
    },
    async cdp(method, params) {
      touchCdp ??= await context.newCDPSession(page);
      return touchCdp.send(method, params);
    },
    async download(trigger) {
      const [d] = await Promise.all([page.waitForEvent('download'), trigger()]);
      return { name: d.suggestedFilename(), data: fs.readFileSync(await d.path()) };
    },
  };
}
