// The browser engine the tests run in, chosen by GRASS_ENGINE (chromium, the default; firefox;
// webkit), one engine per node process: scripts/browser-tests.sh runs the browser tests once per
// engine. Test files never import a browser client: they use tests/lib/harness.mjs, which opens
// pages through the engine's module in tests/lib/drivers/:
//   chromium.mjs  playwright-core, /usr/bin/chromium headless (ANGLE on llvmpipe)
//   firefox.mjs   puppeteer-core over WebDriver BiDi, /usr/bin/firefox-esr under Xvfb
//   webkit.mjs    selenium-webdriver over classic WebDriver, WebKitWebDriver + MiniBrowser under Xvfb
//
// What every engine's page offers (playwright's signatures):
//   page.evaluate(fn, arg)                   fn may be async; arg and the result go through JSON
//   page.waitForFunction(fn, arg, {timeout}) until fn(arg) is truthy (a promise is awaited)
//   page.click(selector), page.textContent(selector)
//   page.reload(), page.goto(url)            wait for the load event
//   page.setViewportSize({width, height})
//   page.keyboard.down/up/press(key), page.keyboard.type(text)   key: 'KeyW', 'ArrowUp', 'Shift', ...
//   page.mouse.move(x, y), down(), up(), click(x, y), wheel(dx, dy)
// and openPage's result, besides {page, messages, close}:
//   download(trigger)  runs trigger() and resolves {name, data: Buffer} of the file the browser saved
//   background(ms)     the page out of sight (hidden or frozen) for ms milliseconds, then back:
//                      where caps.background is true (Chromium, Firefox)
//   cpuThrottle(rate)  the page's CPU slowed down rate times (1: off): where caps.cpuThrottle is
//                      true (Chromium)
// caps.touch: whether the page has touch(type, points) (type touchStart, touchMove or touchEnd;
// points [{x, y, id}], the fingers down after the call); caps.mobile: whether openPage's `mobile`
// emulates a phone (a coarse pointer from the start).
// caps.webglWarnings: whether `messages` also gets the warnings the browser's WebGL writes itself
// (INVALID_OPERATION and the like), as Chromium's console does; WebKit's driver sees only what
// scripts log, Firefox's not all of them (grass.glErrors() reports GL errors in every engine).
// In Chromium `page` is playwright's Page itself and the result also has `context`; a test that
// uses more than the list above runs in Chromium only.
export const ENGINES = ['chromium', 'firefox', 'webkit'];

export const engine = process.env.GRASS_ENGINE || 'chromium';
if (!ENGINES.includes(engine)) throw new Error(`GRASS_ENGINE=${engine}: expected one of ${ENGINES.join(', ')}`);

const impl = await import(`./drivers/${engine}.mjs`);

// What the engine's driver can do beyond the list above; a test that needs it skips where it is
// false, with the reason written in the test.
export const caps = Object.freeze({ ...impl.caps });
export const launch = impl.launch;
export const newPage = impl.newPage;
// Paths the tests' server answers and HTML it adds for this engine (WebKit's host page and
// preload scripts), or null.
export const serverHooks = impl.serverHooks || null;
export const chromiumArgs = impl.chromiumArgs || (() => { throw new Error('chromiumArgs: Chromium only'); });
