// The browser engines beside Chromium, behind one small interface: Debian's
// Firefox ESR driven over WebDriver BiDi (puppeteer-core) and Debian's
// WebKitGTK MiniBrowser driven by WebKitWebDriver (selenium-webdriver).
// Neither offers WebGPU here, and Firefox offers WebGL2 only in a window, so
// both run under Xvfb (`xvfb-run`, started by `cargo xtask test`).
//
// The interface is what the engine suite needs and no more: open a page,
// run a function in it, wait for a condition, send pointer strokes (mouse,
// touch, pen where the engine can send them) and keys, and read the
// canvas's pixels from a real screenshot.
import puppeteer from 'puppeteer-core';
import { Builder, Key } from 'selenium-webdriver';
import * as input from 'selenium-webdriver/lib/input.js';
import { decodePixels, freePort } from '../harness.mjs';
import { spawn } from 'node:child_process';

const FIREFOX = process.env.FIREFOX ?? '/usr/bin/firefox-esr';
const MINIBROWSER = process.env.MINIBROWSER ?? '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';
const WEBKIT_DRIVER = process.env.WEBKIT_DRIVER ?? '/usr/bin/WebKitWebDriver';

/** The engines, as PLATE_SCULPT_ENGINE names them. */
export const ENGINE_NAMES = ['firefox', 'webkit'];

/** The engines this run tests: PLATE_SCULPT_ENGINE's one, or both. */
export function chosenEngines(name = process.env.PLATE_SCULPT_ENGINE) {
  if (!name) return ENGINE_NAMES;
  if (!ENGINE_NAMES.includes(name)) throw new Error(`PLATE_SCULPT_ENGINE=${name}: choose ${ENGINE_NAMES.join(' or ')}`);
  return [name];
}

/** Starts engine `name`; resolves to `{ name, open(url, viewport), close() }`. */
export async function launchEngine(name) {
  return name === 'firefox' ? firefox() : webkit();
}

/**
 * The WebDriver calls sent to WebKitWebDriver and not yet answered, by
 * number: what a try that hangs names (`unanswered()`).
 */
const pending = new Map();
let calls = 0;

/**
 * `promise`, the answer to the WebDriver call `what` (on session `driver`,
 * if it has one yet), counted as pending until it settles.
 */
function tracked(what, promise, driver = null) {
  const id = calls++;
  pending.set(id, { what, since: Date.now(), driver });
  return Promise.resolve(promise).finally(() => pending.delete(id));
}

/** True while a call on session `driver` is unanswered. */
const busy = (driver) => [...pending.values()].some((call) => call.driver === driver);

/** The calls still waiting for an answer, oldest first, each with its age: `["executeScript (...) for 150 s", …]`. */
export function unanswered() {
  return [...pending.values()].map(({ what, since }) => `${what} for ${((Date.now() - since) / 1000).toFixed(0)} s`);
}

/** Polls `probe()` every 100 ms until it is truthy; throws `what` after `timeout` ms. */
async function until(probe, what, timeout) {
  const end = Date.now() + timeout;
  for (;;) {
    const value = await probe();
    if (value) return value;
    if (Date.now() > end) throw new Error(`timed out after ${timeout} ms waiting for ${what}`);
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
}

/**
 * What every page offers the suite; `run(fn, arg)` is the engine's evaluate,
 * `strokeRaw(kind, points)` its pointer input, `keyRaw(key)` its keyboard,
 * `shot(selector)` a PNG of an element.
 */
function page({ run, strokeRaw, keyRaw, shot, close, strokeKinds }) {
  const self = {
    /** Runs `fn(arg)` in the page (it may return a promise); resolves to its value. */
    evaluate: run,
    /** Waits until `fn(arg)` is truthy in the page (return a boolean or a number: an element does not cross every engine's wire). */
    waitFor: (fn, arg, timeout = 30_000) => until(() => run(fn, arg), `${fn}`, timeout),
    /** The pointer kinds this engine can send as themselves: 'mouse', and 'touch' (Firefox) or 'pen' (WebKit). */
    strokeKinds,
    /**
     * A press at the first of `points` (page pixels), moves through the rest
     * and a release at the last, from a `kind` pointer ('mouse', 'touch',
     * 'pen'); a pen presses with `pressure`.
     */
    stroke: (points, kind = 'mouse', { pressure = 0.5 } = {}) => {
      if (!strokeKinds.includes(kind)) throw new Error(`this engine cannot send ${kind} input`);
      return strokeRaw(kind, points, pressure);
    },
    /** A click (press and release) at page pixel (x, y). */
    click: (x, y) => strokeRaw('mouse', [[x, y]]),
    /** Presses and releases `key` ('Enter', 'Escape', 'ArrowUp' or one character) on the focused element. */
    press: keyRaw,
    /** The element's box in page pixels: { x, y, width, height }. */
    box: (selector) => run((s) => {
      const r = document.querySelector(s).getBoundingClientRect();
      return { x: r.x, y: r.y, width: r.width, height: r.height };
    }, selector),
    /** The element's pixels from a real screenshot. */
    pixels: async (selector) => decodePixels(await shot(selector)),
    /** Errors the page reported (uncaught exceptions, console.error) since it opened. */
    problems: () => run(() => window.engineProblems ?? []),
    close,
  };
  return self;
}

// Catches what the page reports, installed as soon as the document exists:
// WebKitWebDriver has no log events to listen to.
function watchProblems() {
  if (window.engineProblems) return;
  window.engineProblems = [];
  addEventListener('error', (e) => window.engineProblems.push(`page error: ${e.message}`));
  addEventListener('unhandledrejection', (e) => window.engineProblems.push(`unhandled rejection: ${e.reason?.message ?? e.reason}`));
  const error = console.error;
  console.error = (...args) => {
    window.engineProblems.push(`console: ${args.join(' ')}`);
    error.apply(console, args);
  };
}

const SELENIUM_KEYS = { Enter: Key.ENTER, Escape: Key.ESCAPE, ArrowUp: Key.ARROW_UP, ArrowDown: Key.ARROW_DOWN, Home: Key.HOME };

async function firefox() {
  const browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: FIREFOX,
    // A window under Xvfb: headless Firefox offers no WebGL2 here.
    headless: false,
    // (Firefox ESR 140 lacks BiDi's screen-orientation override that
    // page.setViewport sends; the launch's viewport is set another way.)
    defaultViewport: { width: 1000, height: 720 },
  });
  return {
    name: 'firefox',
    async open(url) {
      const p = await browser.newPage();
      await p.evaluateOnNewDocument(watchProblems);
      await p.goto(url);
      return page({
        // Puppeteer has no pen; BiDi's touch arrives as pointerType "touch".
        strokeKinds: ['mouse', 'touch'],
        run: (fn, arg) => p.evaluate(fn, arg),
        async strokeRaw(kind, points) {
          const [[x0, y0], ...rest] = points;
          if (kind === 'touch') {
            await p.touchscreen.touchStart(x0, y0);
            for (const [x, y] of rest) await p.touchscreen.touchMove(x, y);
            await p.touchscreen.touchEnd();
            return;
          }
          await p.mouse.move(x0, y0);
          await p.mouse.down();
          for (const [x, y] of rest) await p.mouse.move(x, y);
          await p.mouse.up();
        },
        keyRaw: (key) => p.keyboard.press(key),
        shot: async (selector) => Buffer.from(await (await p.$(selector)).screenshot()),
        close: () => p.close(),
      });
    },
    close: () => browser.close(),
  };
}


async function webkit() {
  const port = await freePort();
  const service = spawn(WEBKIT_DRIVER, [`--port=${port}`], { stdio: 'ignore' });
  const exited = new Promise((resolve) => service.on('exit', resolve));
  const server = `http://127.0.0.1:${port}`;
  await until(() => fetch(`${server}/status`).then((r) => r.ok, () => false), 'WebKitWebDriver', 10_000);
  // One session (one MiniBrowser window) that page after page opens in:
  // starting a MiniBrowser ("new session") is the call WebKitWebDriver has
  // left unanswered, and one start per suite takes the place of one a test.
  // A session with a call still unanswered (a try that hung) is quit and
  // the next page gets a new one.
  const sessions = new Set();
  let current = null;
  let currentSize = null;
  const name = (fn) => String(fn).replace(/\s+/g, ' ').slice(0, 60);
  const script = (driver) => (fn, arg) => tracked(`executeScript (${name(fn)})`, driver.executeScript(`return (${fn})(arguments[0]);`, arg), driver);
  const quit = (driver) => {
    sessions.delete(driver);
    if (current === driver) current = null;
    return tracked('quit', driver.quit(), driver);
  };
  async function session(width, height) {
    if (current && busy(current)) quit(current).catch(() => {});
    if (!current) {
      const started = await tracked('new session', new Builder()
        .usingServer(server)
        .withCapabilities({
          browserName: 'MiniBrowser',
          'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation'] },
        })
        .build());
      sessions.add(started);
      // (A start that hung and answered late, after a retry's, is left to close().)
      if (!current) {
        current = started;
        currentSize = null;
      }
    }
    const driver = current;
    if (currentSize !== `${width}x${height}`) {
      const size = (rect) => tracked('setRect', driver.manage().window().setRect(rect), driver);
      await size({ width, height });
      // The viewport is the window less its frame: size the window so the page gets width × height.
      const inner = await script(driver)(() => [innerWidth, innerHeight]);
      await size({ width: 2 * width - inner[0], height: 2 * height - inner[1] });
      currentSize = `${width}x${height}`;
    }
    return driver;
  }
  return {
    name: 'webkit',
    async open(url, { width = 1000, height = 720 } = {}) {
      const driver = await session(width, height);
      const run = script(driver);
      await tracked(`get ${url}`, driver.get(url), driver);
      await run(watchProblems);
      return page({
        // WebKitGTK's driver turns touch actions into mouse events (seen:
        // pointerType "mouse"), so only the pen is its own kind here.
        strokeKinds: ['mouse', 'pen'],
        run,
        async strokeRaw(kind, points, pressure) {
          const actions = driver.actions({ async: true });
          const type = { mouse: input.Pointer.Type.MOUSE, touch: input.Pointer.Type.TOUCH, pen: input.Pointer.Type.PEN }[kind];
          const pointer = kind === 'mouse' ? actions.mouse() : new input.Pointer(`${kind}-pointer`, type);
          const force = kind === 'pen' ? pressure : 0;
          const at = ([x, y]) => pointer.move({ x: Math.round(x), y: Math.round(y), origin: input.Origin.VIEWPORT, duration: 0, pressure: force });
          const [first, ...rest] = points;
          const ticks = [at(first), pointer.press(input.Button.LEFT, 0, 0, force)];
          for (const p of rest) ticks.push(at(p));
          ticks.push(pointer.release(input.Button.LEFT));
          await tracked(`actions (${kind}, ${points.length} points)`, actions.insert(pointer, ...ticks).perform(), driver);
        },
        keyRaw: (key) => tracked(`actions (key ${key})`, driver.actions({ async: true }).sendKeys(SELENIUM_KEYS[key] ?? key).perform(), driver),
        shot: async (selector) => Buffer.from(await tracked(`screenshot ${selector}`, driver.findElement({ css: selector }).takeScreenshot(), driver), 'base64'),
        // The session stays for the next page, on a blank one (the page's
        // workers and devices go with it), unless a call on it hung.
        close: async () => {
          if (driver === current && !busy(driver)) await tracked('get about:blank', driver.get('about:blank'), driver);
          else if (sessions.has(driver)) await quit(driver);
        },
      });
    },
    async close() {
      for (const driver of sessions) await driver.quit().catch(() => {});
      service.kill();
      await exited;
    },
  };
}
