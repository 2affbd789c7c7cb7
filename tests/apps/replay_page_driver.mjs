// Opens a replay page in Debian's headless Chromium in real time (driven by playwright-core from
// apps/viewer/node_modules; --dump-dom's virtual time delivers almost no animation frames after
// load, so a page cannot play there), waits until its self-check (#braver-check) holds the
// results of the page's "#act=" test steps, and prints that JSON on stdout.
//   node tests/apps/replay_page_driver.mjs PAGE.html 'HASH' [TIMEOUT_S]
// Exit 0 with the JSON; 1 with the reason on stderr (no check, a timeout). The browser is closed
// whatever happens (finally; and on SIGTERM, which the C++ test sends before SIGKILL).
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const { chromium } = await import(pathToFileURL(path.resolve(here, '../../apps/viewer/node_modules/playwright-core/index.mjs')).href);
const [page_path, hash, timeout_s] = process.argv.slice(2);
const timeout = 1000 * Number(timeout_s || 60);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true, timeout,
  args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--disable-dev-shm-usage'],
});
process.on('SIGTERM', () => { browser.close().finally(() => process.exit(1)); });
let rc = 1;
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(pathToFileURL(path.resolve(page_path)).href + '#' + hash, { timeout });
  await page.waitForFunction(() => {
    const e = document.getElementById('braver-check');
    if (!e) return false;
    const c = JSON.parse(e.textContent);
    return c.ok === false || c.actions !== undefined;
  }, null, { timeout, polling: 100 });
  process.stdout.write(await page.textContent('#braver-check'));
  rc = 0;
} catch (e) {
  process.stderr.write(`replay_page_driver: ${e.message}\n`);
} finally {
  await browser.close();
}
process.exit(rc);
