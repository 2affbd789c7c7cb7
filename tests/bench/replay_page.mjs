// Benchmark of the replay page (run by `./braver bench viewer`, or
// `node tests/bench/replay_page.mjs [BRAVER] [OUT_DIR]`):
//   - page size (MB) for walks of 10, 30 and 120 s (`braver run walk --duration S`);
//   - load time of the 30 s page in headless Chromium (Debian's, driven by playwright-core from
//     apps/viewer/node_modules): navigation start to the first rendered frame, as the page's
//     self-check reports it (performance.now()), and wall time from goto() to that report;
//   - frames per second while it plays at 1x for 5 s, after 1 s of warm-up (the page's own frame
//     count, #bench=5; headless Chromium renders WebGL in software, SwiftShader, so this is the
//     CPU's frame rate, not a GPU's).
// Median of REPEATS page loads. Real time, not virtual: the machine's load shows in the numbers.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const { chromium } = await import(pathToFileURL(path.join(root, 'apps/viewer/node_modules/playwright-core/index.mjs')).href);
const braver = process.argv[2] || path.join(root, 'build/apps/braver');
const out = process.argv[3] || mkdtempSync(path.join(tmpdir(), 'braver-replay-bench-'));
const REPEATS = 3;
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const pages = {};
for (const s of [10, 30, 120]) {
  const dir = path.join(out, `walk${s}`);
  execFileSync(braver, ['run', 'walk', '--duration', String(s), '--out', dir], { stdio: 'ignore' });
  pages[s] = path.join(dir, 'replay.html');
  console.log(`page size, ${s} s walk (${s * 500} rows): ${(statSync(pages[s]).size / 1e6).toFixed(2)} MB (log.csv ${(statSync(path.join(dir, 'log.csv')).size / 1e6).toFixed(2)} MB)`);
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  timeout: 60000,
  args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--disable-dev-shm-usage'],
});
try {
  const loads = [], walls = [], fps = [];
  for (let i = 0; i < REPEATS; ++i) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    const t0 = Date.now();
    await page.goto(pathToFileURL(pages[30]).href + '#bench=5', { timeout: 60000 });
    await page.waitForFunction(() => { const e = document.getElementById('braver-check'); return e && JSON.parse(e.textContent).load_ms !== undefined; }, null, { timeout: 60000 });
    walls.push(Date.now() - t0);
    await page.waitForFunction(() => JSON.parse(document.getElementById('braver-check').textContent).bench, null, { timeout: 60000 });
    const check = JSON.parse(await page.textContent('#braver-check'));
    if (!check.ok || check.errors.length) throw new Error(`the page reported a problem: ${JSON.stringify(check.errors || check.fatal)}`);
    loads.push(check.load_ms);
    fps.push(check.bench.fps);
    console.log(`  phases (ms): ${JSON.stringify(check.phases)}, render ${check.bench.render_ms_per_frame.toFixed(1)} ms/frame while playing`);
    console.log(`  run ${i + 1}: load ${check.load_ms.toFixed(0)} ms (goto to report ${walls[i]} ms), ${check.bench.frames} frames in ${check.bench.seconds.toFixed(2)} s = ${check.bench.fps.toFixed(1)} fps`);
    await page.close();
  }
  console.log(`30 s page (15,000 rows), median of ${REPEATS}: load ${median(loads).toFixed(0)} ms (goto to report ${median(walls)} ms), ${median(fps).toFixed(1)} fps playing at 1x`);
} finally {
  await browser.close();
  if (!process.argv[3]) rmSync(out, { recursive: true, force: true });
}
