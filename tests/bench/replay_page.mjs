// Benchmark of the replay page (run by `./braver bench viewer`, or
// `node tests/bench/replay_page.mjs [BRAVER] [OUT_DIR]`; OUT_DIR is kept, and its walks are
// reused by the next run with the same OUT_DIR):
//   - page size (MB) for walks of 10, 30 and 120 s (`braver run walk --duration S`);
//   - load time of the 30 s page in headless Chromium (Debian's, driven by playwright-core from
//     apps/viewer/node_modules): navigation start to the first rendered frame, as the page's
//     self-check reports it (performance.now()), and wall time from goto() to that report;
//   - frames per second while it plays at 1x for 5 s, after 1 s of warm-up (the page's own frame
//     count, #bench=5; headless Chromium renders WebGL in software, SwiftShader, so this is the
//     CPU's frame rate, not a GPU's), and the CPU time per frame of all the browser's processes
//     over those 5 s (/proc/PID/stat; less sensitive to other load than the frame rate itself);
//   - the load's phases as the page measures them (page_ms: reading and parsing the HTML up to
//     the script; then the libraries' start-up, JSON, base64, inflate, unpack, scene, plots,
//     first render).
// Median of REPEATS page loads. Real time, not virtual: the machine's load shows in the numbers
// (the load average is printed with them).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const { chromium } = await import(pathToFileURL(path.join(root, 'apps/viewer/node_modules/playwright-core/index.mjs')).href);
const braver = process.argv[2] || path.join(root, 'build/apps/braver');
const out = process.argv[3] || mkdtempSync(path.join(tmpdir(), 'braver-replay-bench-'));
const REPEATS = 3;
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

// CPU seconds (user + system) of every process descending from this one (the browser and its
// renderer, GPU and utility processes).
function treeCpuSeconds() {
  const procs = new Map();
  for (const d of readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    try {
      const st = readFileSync(`/proc/${d}/stat`, 'utf8');
      const f = st.slice(st.lastIndexOf(')') + 2).split(' ');
      procs.set(d, { ppid: f[1], s: (Number(f[11]) + Number(f[12])) / 100 });
    } catch { /* the process ended meanwhile */ }
  }
  let total = 0;
  for (const [pid, p] of procs) {
    let q = p.ppid;
    for (let k = 0; k < 8 && q && q !== '0'; ++k, q = procs.get(q)?.ppid) if (q === String(process.pid)) { total += p.s; break; }
    void pid;
  }
  return total;
}

const pages = {};
for (const s of [10, 30, 120]) {
  const dir = path.join(out, `walk${s}`);
  // A walk already in OUT_DIR is reused (its page remade by braver view, so it is the current page).
  if (existsSync(path.join(dir, 'log.csv'))) execFileSync(braver, ['view', dir], { stdio: 'ignore' });
  else execFileSync(braver, ['run', 'walk', '--duration', String(s), '--out', dir], { stdio: 'ignore' });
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
  const loads = [], firsts = [], walls = [], fps = [], cpus = [], loadCpus = [];
  for (let i = 0; i < REPEATS; ++i) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    const t0 = Date.now(), loadCpu0 = treeCpuSeconds();
    await page.goto(pathToFileURL(pages[30]).href + '#bench=5', { timeout: 60000 });
    await page.waitForFunction(() => { const e = document.getElementById('braver-check'); return e && JSON.parse(e.textContent).load_ms !== undefined; }, null, { timeout: 60000 });
    walls.push(Date.now() - t0);
    loadCpus.push((treeCpuSeconds() - loadCpu0) * 1000);
    // The frames are counted from 1 s after load for 5 s: the CPU time over the same window.
    await page.waitForFunction(() => performance.now() > JSON.parse(document.getElementById('braver-check').textContent).load_ms + 1000, null, { timeout: 60000, polling: 20 });
    const cpu0 = treeCpuSeconds();
    await page.waitForFunction(() => JSON.parse(document.getElementById('braver-check').textContent).bench, null, { timeout: 60000, polling: 20 });
    const cpuPerFrame = (treeCpuSeconds() - cpu0) * 1000;
    const check = JSON.parse(await page.textContent('#braver-check'));
    cpus.push(cpuPerFrame / check.bench.frames);
    if (!check.ok || check.errors.length) throw new Error(`the page reported a problem: ${JSON.stringify(check.errors || check.fatal)}`);
    loads.push(check.load_ms);
    firsts.push(check.first_frame_ms);
    fps.push(check.bench.fps);
    const phases = Object.entries(check.phases).map(([k, v]) => `${k.replace(/_ms$/, '')} ${v.toFixed(0)}`).join(', ');
    console.log(`  phases (ms): ${phases}; while playing: the page's render() ${check.bench.render_ms_per_frame.toFixed(1)} ms/frame, all of Chromium ${cpus[i].toFixed(0)} ms CPU/frame`);
    console.log(`  run ${i + 1}: load ${check.load_ms.toFixed(0)} ms (first frame ${check.first_frame_ms.toFixed(0)} ms, goto to report ${walls[i]} ms, ${loadCpus[i].toFixed(0)} ms CPU of all of Chromium), ${check.bench.frames} frames in ${check.bench.seconds.toFixed(2)} s = ${check.bench.fps.toFixed(1)} fps (load average ${loadavg()[0].toFixed(1)})`);
    await page.close();
  }
  console.log(`30 s page (15,000 rows), median of ${REPEATS}: load ${median(loads).toFixed(0)} ms (scene's first frame ${median(firsts).toFixed(0)} ms, goto to report ${median(walls)} ms, ${median(loadCpus).toFixed(0)} ms CPU), ${median(fps).toFixed(1)} fps playing at 1x, ${median(cpus).toFixed(0)} ms CPU/frame (load average ${loadavg()[0].toFixed(1)} on ${readFileSync('/proc/cpuinfo', 'utf8').split('\nprocessor').length} cores)`);
} finally {
  await browser.close();
  if (!process.argv[3]) rmSync(out, { recursive: true, force: true });
}
