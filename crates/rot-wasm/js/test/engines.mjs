// The headless browsers the package's pages are checked (test/pack/run.mjs) and timed
// (bench/browsers.mjs) in, behind one small interface so that each check has one body:
//
//   const browser = await launch('chromium' | 'firefox');   // browser.label: "Chromium 156.0…"
//   const page = await browser.open(url);                    // navigates, collects page errors
//   await page.waitFor(() => window.result !== undefined, 15000);
//   const got = await page.evaluate(() => window.result);   // a function, no arguments; the
//                                                            // value crosses as JSON text
//   await page.screenshot(path); page.problems;              // ["pageerror: …", "console: …"]
//   await page.close(); await browser.close();
//
// Chromium: Debian's /usr/bin/chromium through playwright-core (no browser download).
// Firefox: Debian's firefox-esr through selenium-webdriver and geckodriver (playwright-core
// drives only its own patched Firefox build); page errors and console errors come from
// WebDriver BiDi's log events. Paths can be overridden with CHROMIUM, FIREFOX and GECKODRIVER.
//
// `evaluate` returns what JSON.stringify makes of the value in the page, parsed in Node, in both
// engines: exact for every finite double (-0 becomes 0, NaN null, undefined properties vanish).
// WebDriver's own number transport is not exact: geckodriver 0.37.1 returns 0.43967973954090955
// as 0.4396797395409095, one unit in the last place off, so numbers never cross as numbers.
import { execFileSync } from 'node:child_process';
import { writeFileSync } from 'node:fs';

/** Parses the JSON text of a page's value (undefined when the value had none). */
const fromJson = (text) => (text === undefined || text === null ? undefined : JSON.parse(text));

/** The engines every browser check runs in, in order. */
export const ENGINES = ['chromium', 'firefox'];

const which = (name) => {
  try {
    return execFileSync('sh', ['-c', `command -v ${name}`], { encoding: 'utf8' }).trim();
  } catch {
    return '';
  }
};

/**
 * Starts the headless browser `engine` ('chromium' or 'firefox'). `prefs` (Firefox only) are
 * extra about:config preferences. Resolves to `{ engine, label, open(url), close() }`.
 */
export async function launch(engine, { prefs = {} } = {}) {
  if (engine === 'chromium') return launchChromium();
  if (engine === 'firefox') return launchFirefox(prefs);
  throw new RangeError(`launch: unknown engine ${JSON.stringify(engine)} (expected one of ${ENGINES.join(', ')})`);
}

async function launchChromium() {
  const { chromium } = await import('playwright-core');
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
  return {
    engine: 'chromium',
    label: `Chromium ${browser.version()}`,
    async open(url) {
      const page = await browser.newPage();
      const problems = [];
      page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
      page.on('console', (m) => m.type() === 'error' && problems.push(`console: ${m.text()}`));
      await page.goto(url);
      return {
        problems,
        evaluate: async (fn) => fromJson(await page.evaluate(`JSON.stringify((${fn})())`)),
        waitFor: (fn, timeout) => page.waitForFunction(fn, null, { timeout, polling: 100 }),
        screenshot: (path) => page.screenshot({ path }),
        close: () => page.close(),
      };
    },
    close: () => browser.close(),
  };
}

async function launchFirefox(prefs) {
  const { Builder } = await import('selenium-webdriver');
  const firefox = await import('selenium-webdriver/firefox.js');
  const logInspector = (await import('selenium-webdriver/bidi/logInspector.js')).default;
  const geckodriver = process.env.GECKODRIVER || which('geckodriver');
  if (!geckodriver) throw new Error('launch: geckodriver is not on PATH (bash scripts/setup.sh installs it)');
  const options = new firefox.Options()
    .setBinary(process.env.FIREFOX || which('firefox-esr') || which('firefox'))
    .addArguments('-headless')
    .enableBidi();
  for (const [k, v] of Object.entries(prefs)) options.setPreference(k, v);
  // The service is given its executable, so Selenium Manager (which would download) never runs.
  const service = new firefox.ServiceBuilder(geckodriver).setStdio('ignore');
  const driver = await new Builder().forBrowser('firefox').setFirefoxOptions(options).setFirefoxService(service).build();
  const caps = await driver.getCapabilities();
  const problems = [];
  const logs = await logInspector(driver);
  await logs.onLog((entry) => {
    if (entry.level !== 'error') return;
    problems.push(`${entry.type === 'javascript' ? 'pageerror' : 'console'}: ${entry.text}`);
  });
  // One window: each page navigates it in turn; its problems are those logged since it opened.
  return {
    engine: 'firefox',
    label: `Firefox ${caps.get('browserVersion')}`,
    async open(url) {
      problems.length = 0;
      await driver.get(url);
      return {
        problems,
        evaluate: async (fn) => fromJson(await driver.executeScript(`return JSON.stringify((${fn})());`)),
        waitFor: (fn, timeout) => driver.wait(async () => Boolean(await driver.executeScript(fn)), timeout, `waitFor ${fn} timed out after ${timeout} ms`, 100),
        screenshot: async (path) => writeFileSync(path, Buffer.from(await driver.takeScreenshot(), 'base64')),
        close: () => driver.get('about:blank'),
      };
    },
    async close() {
      await logs.close().catch(() => {});
      await driver.quit();
    },
  };
}
